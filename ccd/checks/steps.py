"""Checks of a CCD step, in 2D or 3D, from the rotations it made.

The student's ``ccd_step_2d`` / ``ccd_step_3d`` runs on a
:class:`~ccd.recording.RecordingChain`; the recorded rotations must turn
q_joint, q_joint−1, …, q_0 once each, in that order, each leaving q_i p_e
pointing toward q_i p_t (unless a vector is zero), never moving the effector
away from the target. A joint may be skipped only when it needed no turn; the order is
judged by :mod:`ccd.checks.sweep_order`.

Some mistakes only show on all the cases together (:func:`_refine`): a step
that never recurses turns only the joint it is given, whatever that joint is.
"""

from __future__ import annotations

from dataclasses import replace
from functools import partial

import numpy as np

from ..chain import Chain
from ..geometry import rotation_matrix_2d, rotation_matrix_3d
from ..messages import say
from ..recording import RecordingChain, Rotation
from .evidence import moved_outside, target_changed, turns_made, unchanged
from .formatting import fmt_number, fmt_points, fmt_vector
from .framework import Check, Verdict
from .judging import TINY, aligned, first_hint, hint_from
from .report import Case, CaseResult, Hint, random_note
from .sweep_order import STOPPED, expected_order, no_recursion_hint, order_hint, walk

SEED_2D = 1115
SEED_3D = 1312

REACHED = 1e-6
"""An effector this close to the target needs no more turns."""


def step_case(points, target, joint: int, note: str, dim: int) -> Case:
    """A case of ``ccd_step_{dim}d``: the chain through `points`, the `target`, the `joint`."""
    name = f"ccd_step_{dim}d"
    call = (f"{name}(Chain.from_points({fmt_points(points)}), "
            f"target={fmt_vector(target)}, joint={joint})")
    points = tuple(tuple(float(x) for x in p) for p in points)
    return Case(call, (points, tuple(float(x) for x in target), int(joint)), note)


def make_step_check(cases: list[Case], dim: int) -> Check:
    """The check of a CCD step on `cases` (built by :func:`step_case`)."""
    return Check(cases, _expected, partial(_judge, dim=dim), prepare=_prepare,
                 refine=_refine)


def _prepare(case: Case) -> tuple:
    points, target, joint = case.inputs
    return RecordingChain(np.array(points)), np.array(target), joint


def _expected(case: Case) -> str:
    return say("checks.steps.expected", order=expected_order(case.inputs[2]))


def _judge(case: Case, args: tuple, value, dim: int) -> Verdict:
    """Judge a step on the case's own inputs and on geometry recomputed here.

    The rotations the chain recorded are replayed from the case's points on a chain of
    the check's own (:func:`~ccd.recording.replayed`); the student's chain must end where
    they put it, and the target array must be unchanged.
    """
    chain, given_target, joint = args
    start, target = np.array(case.inputs[0]), np.array(case.inputs[1])
    turns = turns_made(chain, start)
    rotations, tampered = list(turns.rotations), turns.tampered
    hints = _order_hints(rotations, start, target, joint)
    hints += tuple(h for h in (_turn_hint(r, target, dim, start[-1]) for r in rotations)
                   if h is not None)
    hints += (moved_outside(),) if tampered else ()
    hints += () if unchanged(given_target, target) else (target_changed(),)
    unique = tuple({h.code: h for h in reversed(hints)}.values())[::-1]
    return Verdict(_describe(rotations, start, target), unique,
                   detail=tuple(r.joint for r in rotations))


# ------------------------------------------------------------------ order of the turns
def _order_hints(rotations: list[Rotation], start, target, joint: int) -> tuple:
    sweep = walk(start, rotations, joint, partial(_needs_no_turn, target=target))
    hint = order_hint(sweep, start, target)
    return () if hint is None else (hint,)


def _needs_no_turn(points, i: int, target) -> bool:
    to_effector, to_target = points[-1] - points[i], target - points[i]
    return (np.linalg.norm(points[-1] - target) < REACHED or _degenerate(points, i, target)
            or aligned(to_effector, to_target))


def _degenerate(points, i: int, target) -> bool:
    return min(np.linalg.norm(points[-1] - points[i]), np.linalg.norm(target - points[i])) < TINY


_step_hint = partial(hint_from, "checks.steps")
"""The hint `code` of a step, its message the catalogue's ``checks.steps.<code>``."""


def _refine(results: list[CaseResult]) -> list[CaseResult]:
    """Only the given joint ever turned: say "no recursion" on every case, joint = 1 too.

    Per case, turning only q_1 for joint = 1 looks like the session's 'if i > 1'
    (root_skipped); the cases with joint ≥ 2 tell the two mistakes apart.
    """
    stopped = [r for r in results if STOPPED & set(r.codes)]
    never_recursed = any("no_recursion" in r.codes and r.case.inputs[2] >= 2 for r in stopped)
    if not never_recursed or any(r.detail is None or len(r.detail) != 1 for r in stopped):
        return results
    ids = {id(r) for r in stopped}
    return [_as_no_recursion(r) if id(r) in ids else r for r in results]


def _as_no_recursion(result: CaseResult) -> CaseResult:
    hint = no_recursion_hint(result.case.inputs[2])
    hints = tuple(hint if h.code in STOPPED else h for h in result.hints)
    return replace(result, hints=tuple({h.code: h for h in hints}.values()))


# ------------------------------------------------------------------ each turn
def stale_effector() -> Hint:
    """The hint for p_e read once before the sweep (see :func:`_stale_effector`)."""
    return _step_hint("stale_effector")


def _turn_hint(r: Rotation, target, dim: int, start_effector) -> Hint | None:
    """The mistake of one turn about q_i, or None when it is right.

    `start_effector` is p_e before the step, to spot an angle computed from it.
    """
    i, before, after = r.joint, r.before, r.after
    if _degenerate(before, i, target):
        return None
    farther = _distance(after, target) > _distance(before, target) * (1 + 1e-9) + 1e-12
    if aligned(after[-1] - after[i], target - after[i]) and not farther:
        return None
    toward = partial(_aligns, r, target)
    angle_function = "compute_angle_2d" if dim == 2 else "compute_rotation_3d"
    check_first = say("checks.steps.check_first", function=angle_function)
    found = first_hint([
        (stale_effector(), lambda: _stale_effector(r, target, start_effector)),
        (_step_hint("wrong_sign", i=i, check_first=check_first), lambda: toward(-r.angle)),
        (_step_hint("degrees"), lambda: toward(np.deg2rad(r.angle))),
        (_step_hint("vector_reversed", i=i), lambda: aligned(after[i] - after[-1],
                                                              target - after[i])),
        (_step_hint("vectors_from_origin", i=i), lambda: _from_origin(r, target)),
        (_step_hint("distance_increased", i=i), lambda: farther),
        (_step_hint("not_aligned", i=i, check_first=check_first), lambda: True)])
    return found[0]


def _stale_effector(r: Rotation, target, start_effector) -> bool:
    """Would the student's turn have aligned q_i p_e with q_i p_t for the *initial* p_e?"""
    pivot, start_effector = r.before[r.joint], np.asarray(start_effector)
    if np.linalg.norm(r.before[-1] - start_effector) < 1e-6:
        return False  # e had not moved yet: the position was not stale
    matrix = (rotation_matrix_2d(r.angle) if r.axis is None
              else rotation_matrix_3d(r.axis, r.angle))
    return aligned(matrix @ (start_effector - pivot), target - pivot)


def _distance(points, target) -> float:
    return float(np.linalg.norm(points[-1] - target))


def _aligns(r: Rotation, target, angle: float) -> bool:
    """Would turning q_i by `angle` (about the student's axis) have aligned q_i p_e with q_i p_t?"""
    chain = Chain.from_points(r.before)
    chain.rotate_around(r.joint, float(angle), r.axis)
    pivot = chain.joint(r.joint)
    return aligned(chain.effector - pivot, target - pivot)


def _from_origin(r: Rotation, target) -> bool:
    if np.linalg.norm(r.before[r.joint]) < TINY:
        return False
    dim = len(target)
    matrix = (rotation_matrix_2d(r.angle) if dim == 2
              else rotation_matrix_3d(r.axis, r.angle))
    return aligned(matrix @ r.before[-1], target)


# ------------------------------------------------------------------ what the step did
def _describe(rotations: list[Rotation], start, target, shown: int = 6) -> str:
    if not rotations:
        return say("checks.steps.none_turned", distance=fmt_number(_distance(start, target), 3))
    turns = ", ".join(_describe_turn(r) for r in rotations[:shown])
    more = (say("checks.steps.more_turns", count=len(rotations)) if len(rotations) > shown
            else "")
    distances = [_distance(start, target)] + [_distance(r.after, target) for r in rotations]
    trail = " → ".join(fmt_number(d, 3) for d in distances[: shown + 1])
    text = say("checks.steps.turned", turns=turns, more=more, trail=trail)
    wrong = next((r for r in rotations if _misaligned(r, target)), None)
    if wrong is not None:
        i, after = wrong.joint, wrong.after
        text = say("checks.steps.turned_misaligned", described=text, i=i,
                   effector=_direction(after[-1] - after[i]),
                   target=_direction(target - after[i]))
    return text


def _describe_turn(r: Rotation) -> str:
    angle = fmt_number(r.angle, 3)
    if r.axis is None:
        return say("checks.steps.turn", joint=r.joint, angle=angle)
    return say("checks.steps.turn_about", joint=r.joint, angle=angle, axis=fmt_vector(r.axis, 3))


def _misaligned(r: Rotation, target) -> bool:
    i = r.joint
    return not _degenerate(r.before, i, target) and not aligned(r.after[-1] - r.after[i],
                                                                target - r.after[i])


def _direction(v) -> str:
    return fmt_vector(np.asarray(v) / np.linalg.norm(v), 3)


# ------------------------------------------------------------------ ccd_step_2d
def _note(name: str) -> str:
    """The label of a case of the step checks (``checks.steps.note_<name>``)."""
    return say(f"checks.steps.note_{name}")


def _random_chain_2d(rng: np.random.Generator, n: int, root) -> np.ndarray:
    lengths, thetas = rng.uniform(0.4, 1.5, n), rng.uniform(-np.pi, np.pi, n)
    return (Chain.from_angles(lengths, thetas).points + root).round(3)


def step_cases_2d() -> list[Case]:
    """Straight and bent chains, a joint argument below n − 1, degenerate chains and targets,
    random chains."""
    straight, four = [[0, 0], [1, 0], [2, 0], [3, 0]], Chain.from_angles(
        [1.0, 0.8, 0.6, 0.4], [np.pi / 6, np.pi / 4, -np.pi / 3, np.pi / 2]).points.round(3)
    folded = [[0, 0], [1, 0], [2, 0], [1, 0]]
    course = [(straight, (1.5, 1.5), 2, _note("straight_above")),
              (four, (-0.5, 1.8), 3, _note("bent_four")),
              (four, (-0.5, 1.8), 1, _note("joint_one")),
              ([[0, 0], [1, 0]], (0, -1), 0, _note("clock_hand")),
              (straight, (1.0, 0.0), 2, _note("target_on_q1")),
              (straight, (0.0, 0.0), 2, _note("target_on_root")),
              (folded, (0.5, 1.0), 2, _note("effector_on_q1")),
              (folded, (0.5, 1.0), 1, _note("joint_one_folded")),
              (straight, (5.0, 3.0), 2, _note("out_of_reach_stretch")),
              (straight, (-4.0, 0.0), 2, _note("out_of_reach_behind")),
              (straight, (3.0, 0.0), 2, _note("reached")),
              ([[0, 0], [1, 0], [0.2, 0], [1.2, 0]], (0.5, 1.0), 2, _note("folded_on_itself"))]
    rng = np.random.default_rng(SEED_2D)
    for k in range(24):
        n = int(rng.integers(2, 6))
        root = rng.uniform(-1, 1, 2).round(2) if k % 2 else np.zeros(2)
        points = _random_chain_2d(rng, n, root)
        target = (root + rng.uniform(-1.2, 1.2, 2) * Chain.from_points(points).reach).round(2)
        joint = n - 1 if k % 4 else int(rng.integers(0, n - 1))
        course.append((points, target, joint, random_note()))
    return [step_case(np.array(p, dtype=float), t, j, note, 2) for p, t, j, note in course]


def step_check_2d() -> Check:
    """The check of ``ccd_step_2d(chain, target, joint)``."""
    return make_step_check(step_cases_2d(), 2)


# ------------------------------------------------------------------ ccd_step_3d
def _random_chain_3d(rng: np.random.Generator, n: int, root) -> np.ndarray:
    directions = rng.normal(size=(n, 3))
    directions /= np.linalg.norm(directions, axis=1)[:, None]
    bars = directions * rng.uniform(0.4, 1.5, n)[:, None]
    return (root + np.concatenate([np.zeros((1, 3)), np.cumsum(bars, axis=0)])).round(3)


def step_cases_3d() -> list[Case]:
    """A planar chain, targets along Oz, on a joint, on the chain's line, out of reach; random."""
    straight = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]
    bent = [[0, 0, 0], [1, 0, 0], [1.5, 0.8, 0], [1.2, 1.5, 0.5]]
    course = [([[0, 0, 0], [1, 0, 0], [2, 0, 0]], (1.2, 1.2, 0), 1, _note("planar")),
              (straight, (1.5, 1.0, 1.0), 2, _note("straight_3d")),
              (bent, (0.0, 0.5, 1.8), 2, _note("along_oz")),
              (bent, (0.0, 0.5, 1.8), 1, _note("joint_one")),
              (straight, (5.0, 0.0, 0.0), 2, _note("on_line")),
              (straight, (-4.0, 0.0, 0.0), 2, _note("behind_opposite")),
              (straight, (1.0, 0.0, 0.0), 2, _note("target_on_q1")),
              ([[0, 0, 0], [1, 0, 0], [2, 0, 0], [1, 0, 0]], (0.5, 1.0, 0.5), 1,
               _note("joint_one_folded_3d")),
              (straight, (2.0, 2.0, 3.0), 2, _note("out_of_reach"))]
    rng = np.random.default_rng(SEED_3D)
    for k in range(20):
        n = int(rng.integers(2, 6))
        root = rng.uniform(-1, 1, 3).round(2) if k % 2 else np.zeros(3)
        points = _random_chain_3d(rng, n, root)
        reach = Chain.from_points(points).reach
        target = (root + rng.uniform(-0.8, 0.8, 3) * reach).round(2)
        joint = n - 1 if k % 4 else int(rng.integers(0, n - 1))
        course.append((points, target, joint, random_note()))
    return [step_case(np.array(p, dtype=float), t, j, note, 3) for p, t, j, note in course]


def step_check_3d() -> Check:
    """The check of ``ccd_step_3d(chain, target, joint)``."""
    return make_step_check(step_cases_3d(), 3)
