"""The check of ``ccd_step_2d_limited(chain, target, joint, lower, upper)`` (notebook 05).

The student's step runs on a :class:`~ccd.recording.RecordingChain`; its rotations are
replayed from the case's own points on a chain of the check's own
(:func:`~ccd.recording.replayed`). For each turn about q_i the check recomputes, on that
replayed geometry, the angle α that turns q_i p_e onto q_i p_t and the relative angle θ_i,
and asks the property of the contract: the turn is ``clip(θ_i + α, lower[i], upper[i]) − θ_i``
(up to a whole turn), so that θ_i stays within its limits. That is the simplest rule; the
better one, which turns the other way round when that ends nearer the target
(:func:`~ccd.geometry.nearest_within`), is right too: a better answer never fails. The
joints turn q_joint, …, q_0 once each, in this order; a joint may be skipped only when its
limited turn is 0 (the order is judged by :mod:`ccd.checks.sweep_order`).

A wrong turn is matched against the typical mistakes, each a hint with a stable code:
``limits_ignored`` (the turn is α), ``limits_on_alpha`` (clip(α, lower, upper)),
``absolute_direction`` (the limits applied to the direction of bar c_i from Ox),
``wrong_index`` (the limits or the angle of another joint) and ``degrees``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np

from ..chain import Chain
from ..geometry import nearest_within, turn_angles
from ..messages import say
from ..recording import RecordingChain, Rotation
from .evidence import moved_outside, target_changed, turns_made, unchanged
from .formatting import fmt_list, fmt_number, fmt_points, fmt_vector
from .framework import Check, Verdict
from .judging import TOLERANCE, hint_from
from .report import Case, Hint, random_note
from .sweep_order import expected_order, order_hint, walk

SEED = 2005
NAME = "ccd_step_2d_limited"
TURN_TOLERANCE = 1e-6
"""How far a turn may be from the limited turn (radians, up to a whole turn)."""

HINTS = ("limits_ignored", "limits_on_alpha", "absolute_direction", "wrong_index", "degrees",
         "wrong_turn", "limits_changed")
"""The codes of the hints on a limited turn (their messages: ``checks.limits.<code>``)."""


def _hint(code: str, i: int = 0) -> Hint:
    """The hint `code` about the joint q_i (its message may name q_i and the bar c_(i-1))."""
    return hint_from("checks.limits", code, i=i, i_1=i - 1)


# ------------------------------------------------------------------ the turn asked for
@dataclass(frozen=True)
class Turn:
    """What the check recomputes before a turn about q_i: α, θ_i, and the limited turn."""

    joint: int
    alpha: float
    thetas: tuple[float, ...]
    direction: float
    limited: float

    @property
    def theta(self) -> float:
        """θ_i before the turn."""
        return self.thetas[self.joint]


def limited_turn(points, target, i: int, lower, upper) -> Turn:
    """α, θ_i and the turn ``clip(θ_i + α, lower[i], upper[i]) − θ_i`` about q_i.

    Examples
    --------
    >>> turn = limited_turn([[0, 0], [1, 0], [2, 0]], [1.0, 1.0], 1, [-1, -0.5], [1, 0.5])
    >>> round(turn.alpha, 6), turn.theta, turn.limited
    (1.570796, 0.0, 0.5)
    """
    points, target = np.asarray(points, dtype=float), np.asarray(target, dtype=float)
    chain = Chain.from_points(points)
    thetas = tuple(float(t) for t in chain.thetas)
    a, b = points[-1] - points[i], target - points[i]
    alpha = float(turn_angles(complex(*a), complex(*b)))  # the CCD turn
    limited = float(np.clip(thetas[i] + alpha, lower[i], upper[i]) - thetas[i])
    return Turn(i, alpha, thetas, float(np.sum(thetas[: i + 1])), limited)


def same_turn(a: float, b: float, tolerance: float = TURN_TOLERANCE) -> bool:
    """True when turning by `a` and by `b` is the same rotation (up to a whole turn).

    Examples
    --------
    >>> same_turn(0.5, 0.5 + 2 * math.pi), same_turn(0.5, -0.5)
    (True, False)
    """
    return abs(math.remainder(a - b, 2 * math.pi)) <= tolerance


def allowed_turns(turn: Turn, lower, upper) -> list[float]:
    """The right turns: the limited one, the better one (the angle within the limits
    nearest the target, :func:`~ccd.geometry.nearest_within`), and for α = ±π (opposite
    vectors) both signs.

    Examples
    --------
    >>> turn = limited_turn([[0, 0], [1, 0]], [np.cos(-3.0), np.sin(-3.0)], 0, [-0.1], [3.0])
    >>> [round(t, 6) for t in allowed_turns(turn, [-0.1], [3.0])]
    [-0.1, 3.0]
    """
    i = turn.joint
    turns = [turn.limited, nearest_within(turn.theta + turn.alpha, lower[i], upper[i]) - turn.theta]
    if abs(abs(turn.alpha) - math.pi) < 1e-9:
        turns.append(float(np.clip(turn.theta - turn.alpha, lower[turn.joint],
                                   upper[turn.joint]) - turn.theta))
    return turns


# ------------------------------------------------------------------ the mistakes
def _mistakes(turn: Turn, lower, upper) -> list[tuple[str, Callable[[float], bool]]]:
    """(code, does the student's angle match this mistake?) for one turn, in order."""
    i, alpha, theta, phi = turn.joint, turn.alpha, turn.theta, turn.direction
    lo, hi, n = lower[i], upper[i], len(lower)

    def others(angle: float) -> bool:
        thetas = turn.thetas
        return any(same_turn(angle, c) for j in range(-1, n) if j % n != i for c in (
            np.clip(theta + alpha, lower[j], upper[j]) - theta,
            np.clip(thetas[j] + alpha, lo, hi) - thetas[j],
            np.clip(thetas[j] + alpha, lower[j], upper[j]) - thetas[j]))

    def degrees(angle: float) -> bool:
        return any(same_turn(angle, c, 1e-4) for c in (
            math.degrees(turn.limited), math.degrees(alpha),
            np.clip(theta + alpha, math.radians(lo), math.radians(hi)) - theta,
            np.clip(math.degrees(theta + alpha), lo, hi) - math.degrees(theta)))

    return [("limits_ignored", lambda a: same_turn(a, alpha)),
            ("limits_on_alpha", lambda a: same_turn(a, np.clip(alpha, lo, hi))),
            ("absolute_direction", lambda a: same_turn(a, np.clip(phi + alpha, lo, hi) - phi)),
            ("wrong_index", others), ("degrees", degrees)]


def turn_hint(rotation: Rotation, target, lower, upper) -> Hint | None:
    """The mistake of one recorded turn (replayed geometry), or None when it is right."""
    turn = limited_turn(rotation.before, target, rotation.joint, lower, upper)
    if any(same_turn(rotation.angle, t) for t in allowed_turns(turn, lower, upper)):
        return None
    for code, matches in _mistakes(turn, lower, upper):
        if matches(rotation.angle):
            return _hint(code, turn.joint)
    return _hint("wrong_turn", turn.joint)


# ------------------------------------------------------------------ the order of the turns
def needs_no_turn(points, j: int, target, lower, upper) -> bool:
    """True when q_j's limited turn is 0 on `points`: the step may leave q_j out."""
    turn = limited_turn(points, target, j, lower, upper)
    return any(same_turn(0.0, t) for t in allowed_turns(turn, lower, upper))


# ------------------------------------------------------------------ the judge
def _judge(case: Case, args: tuple, value) -> Verdict:
    """Judge the step on the case's own inputs and on geometry replayed here."""
    chain, given_target, joint, given_lower, given_upper = args
    start, target, _, lower, upper = (np.array(x, dtype=float) if k != 2 else x
                                      for k, x in enumerate(case.inputs))
    turns = turns_made(chain, start)
    rotations, tampered = list(turns.rotations), turns.tampered
    found = walk(start, rotations, joint,
                 partial(needs_no_turn, target=target, lower=lower, upper=upper))
    hints = [order_hint(found, start, target)]
    hints += [turn_hint(r, target, lower, upper) for r in found.matched]
    hints += [moved_outside()] if tampered else []
    hints += [] if unchanged(given_target, target) else [target_changed()]
    hints += [] if unchanged(given_lower, lower) and unchanged(given_upper, upper) else [
        _hint("limits_changed")]
    unique = {h.code: h for h in reversed([h for h in hints if h is not None])}
    return Verdict(_describe(rotations, start, target), tuple(unique.values())[::-1],
                   detail=tuple(r.joint for r in rotations))


def _describe(rotations: list[Rotation], start, target, shown: int = 5) -> str:
    if not rotations:
        return say("checks.limits.none_turned")
    turns = ", ".join(_describe_turn(r) for r in rotations[:shown])
    more = (say("checks.steps.more_turns", count=len(rotations)) if len(rotations) > shown
            else "")
    before = float(np.linalg.norm(start[-1] - target))
    after = float(np.linalg.norm(rotations[-1].after[-1] - target))
    return say("checks.limits.turned", turns=turns, more=more, before=fmt_number(before, 3),
               after=fmt_number(after, 3))


def _describe_turn(r: Rotation) -> str:
    theta = Chain.from_points(r.after).thetas[r.joint]
    return say("checks.limits.turn", joint=r.joint, angle=fmt_number(r.angle, 3),
               theta=fmt_number(theta, 3))


def _expected(case: Case) -> str:
    return say("checks.limits.expected", order=expected_order(case.inputs[2]))


def _prepare(case: Case) -> tuple:
    points, target, joint, lower, upper = case.inputs
    return (RecordingChain(np.array(points)), np.array(target), joint, np.array(lower),
            np.array(upper))


# ------------------------------------------------------------------ the cases
def limits_case(points, target, joint: int, lower, upper, note: str) -> Case:
    """A case: the chain through `points` (within its limits), the target, the joint, limits."""
    points = tuple(tuple(float(x) for x in p) for p in np.round(points, 3))
    lower, upper = (tuple(float(x) for x in np.round(v, 4)) for v in (lower, upper))
    call = (f"{NAME}(Chain.from_points({fmt_points(points)}), target={fmt_vector(target)}, "
            f"joint={joint}, lower=np.array({fmt_list(lower)}), "
            f"upper=np.array({fmt_list(upper)}))")
    return Case(call, (points, tuple(float(x) for x in target), int(joint), lower, upper), note)


def _course_cases() -> list[Case]:
    straight, quarter = [[0, 0], [1, 0], [2, 0], [3, 0]], np.full(3, np.pi / 4)
    bent = Chain.from_angles([1.0, 0.8, 0.6], [0.3, 0.5, 0.4]).points
    one_side = ([0.1, 0.2, 0.0], [1.2, 1.0, 0.8])
    def note(name: str) -> str:
        return say(f"checks.limits.note_{name}")

    return [
        limits_case(straight, (1.5, 1.5), 2, -quarter, quarter, note("straight")),
        limits_case(straight, (1.5, 1.5), 2, [-3.0] * 3, [3.0] * 3, note("wide")),
        limits_case(straight, (-2.0, 0.5), 2, [-1.5] * 3, [1.5] * 3, note("behind")),
        limits_case(straight, (1.0, 1.8), 2, [-1.0, 0.0, -1.0], [1.0, 0.0, 1.0],
                    note("locked")),
        limits_case(bent, (1.0, -1.5), 2, *one_side, note("one_side")),
        limits_case(bent, (-0.5, 1.5), 1, *one_side, note("joint_one")),
        limits_case(straight, (0.0, 2.5), 2, [-0.3, -2.0, -2.0], [0.3, 2.0, 2.0],
                    note("root_limit")),
        limits_case(straight, (1.0, 0.0), 2, -quarter, quarter, note("target_on_q1")),
        limits_case(straight, (3.0, 0.0), 2, -quarter, quarter, note("reached")),
    ]


def _random_case(rng: np.random.Generator, k: int) -> Case:
    n = int(rng.integers(2, 6))
    lower, upper = -rng.uniform(0.1, 2.8, n), rng.uniform(0.1, 2.8, n)
    thetas = rng.uniform(lower + 0.05, upper - 0.05)
    points = Chain.from_angles(rng.uniform(0.4, 1.5, n), thetas).points
    target = (rng.uniform(-1.2, 1.2, 2) * points.shape[0] * 0.7).round(2)
    joint = n - 1 if k % 4 else int(rng.integers(0, n - 1))
    return limits_case(points, target, joint, lower, upper, random_note())


def limits_cases() -> list[Case]:
    """The course's cases, then seeded random chains, limits and targets."""
    rng = np.random.default_rng(SEED)
    return _course_cases() + [_random_case(rng, k) for k in range(24)]


def limits_check() -> Check:
    """The check of ``ccd_step_2d_limited(chain, target, joint, lower, upper)``."""
    return Check(limits_cases(), _expected, _judge, prepare=_prepare)


__all__ = ["HINTS", "Turn", "allowed_turns", "limited_turn", "limits_cases", "limits_check",
           "needs_no_turn", "same_turn", "turn_hint", "TOLERANCE"]
