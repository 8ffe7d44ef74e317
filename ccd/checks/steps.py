"""Checks of a CCD step, in 2D or 3D, from the rotations it made.

The student's ``ccd_step_2d`` / ``ccd_step_3d`` runs on a
:class:`~ccd.recording.RecordingChain`; the recorded rotations must turn
q_joint, q_joint−1, …, q_0 once each, in that order, each leaving q_i p_e
pointing toward q_i p_t (unless a vector is zero), never moving the effector
away from the target. A joint may be skipped only when it needed no turn.

Some mistakes only show on all the cases together (:func:`_refine`): a step
that never recurses turns only the joint it is given, whatever that joint is.
"""

from __future__ import annotations

from dataclasses import replace
from functools import partial

import numpy as np

from ..chain import Chain
from ..geometry import rotation_matrix_2d, rotation_matrix_3d
from ..recording import RecordingChain, Rotation
from .evidence import MOVED_OUTSIDE, TARGET_CHANGED, turns_made, unchanged
from .formatting import fmt_number, fmt_points, fmt_vector
from .framework import Check, Verdict
from .judging import TINY, aligned, first_hint
from .report import Case, CaseResult, Hint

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
                 refine=partial(_refine, dim=dim))


def _prepare(case: Case) -> tuple:
    points, target, joint = case.inputs
    return RecordingChain(np.array(points)), np.array(target), joint


def _expected(case: Case) -> str:
    joint = case.inputs[2]
    order = ", ".join(f"q_{i}" for i in range(joint, -1, -1))
    return (f"{order} turned once each, in this order; each turn about q_i makes q_i p_e "
            "point toward q_i p_t")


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
    hints = _order_hints(rotations, start, target, joint, dim)
    hints += tuple(h for h in (_turn_hint(r, target, dim, start[-1]) for r in rotations)
                   if h is not None)
    hints += (MOVED_OUTSIDE,) if tampered else ()
    hints += () if unchanged(given_target, target) else (TARGET_CHANGED,)
    unique = tuple({h.code: h for h in reversed(hints)}.values())[::-1]
    return Verdict(_describe(rotations, start, target), unique,
                   detail=tuple(r.joint for r in rotations))


# ------------------------------------------------------------------ order of the turns
def _order_hints(rotations: list[Rotation], start, target, joint: int, dim: int) -> tuple:
    turned = [r.joint for r in rotations]
    wanted = list(range(joint, -1, -1))
    if turned == wanted or _skips_harmless(rotations, start, target, wanted):
        return ()
    return (_order_hint(turned, rotations, start, target, joint, dim),)


def _skips_harmless(rotations: list[Rotation], start, target, wanted: list[int]) -> bool:
    turned = [r.joint for r in rotations]
    if any(j not in wanted for j in turned) or turned != sorted(set(turned), reverse=True):
        return False
    for j in set(wanted) - set(turned):
        earlier = [r for r in rotations if r.joint > j]
        points = earlier[-1].after if earlier else start
        if not _needs_no_turn(points, j, target):
            return False
    return True


def _needs_no_turn(points, i: int, target) -> bool:
    to_effector, to_target = points[-1] - points[i], target - points[i]
    return (np.linalg.norm(points[-1] - target) < REACHED or _degenerate(points, i, target)
            or aligned(to_effector, to_target))


def _degenerate(points, i: int, target) -> bool:
    return min(np.linalg.norm(points[-1] - points[i]), np.linalg.norm(target - points[i])) < TINY


def _order_hint(turned, rotations, start, target, joint: int, dim: int) -> Hint:
    name = f"ccd_step_{dim}d"
    wanted = list(range(joint, -1, -1))
    mine, theirs = _joint_list(turned), _joint_list(wanted)
    if not turned:
        return Hint("nothing_turned", "Your step turned no joint: call chain.rotate_around "
                    f"for each joint, from q_{joint} down to q_0.")
    if max(turned) > joint:
        return Hint("joint_ignored", f"Your step started at q_{turned[0]}, but joint = {joint}: "
                    "start at the joint you are given (it is not always n − 1).")
    if len(set(turned)) < len(turned):
        return Hint("same_joint_twice", f"A joint turned more than once ({mine}): in one step, "
                    f"each of {theirs} turns exactly once.")
    if joint > 0 and turned == wanted[::-1]:
        return Hint("from_root", f"Your step goes from the root up ({mine}): CCD starts at the "
                    f"joint next to the effector and goes down to the root ({theirs}).")
    if turned == wanted[: len(turned)]:
        return _stopped_hint(turned, rotations, joint, name, float(np.sum(_lengths(start))), target)
    return Hint("wrong_order", f"Your step turned {mine}; it should turn {theirs}, in this order.")


def _stopped_hint(turned, rotations, joint, name, reach, target) -> Hint:
    if np.linalg.norm(rotations[-1].after[-1] - target) < 0.05 * reach:
        return Hint("stopped_early", "Your step stopped before q_0 because the effector was close "
                    "to the target: here a step always turns every joint down to q_0 (no ε "
                    "test is needed: see the stop condition ε in notebook 03).")
    if turned == list(range(joint, 0, -1)):
        return Hint("root_skipped", "The root q_0 never turned: the practical session's test "
                    "'if i > 1' stops one joint too early. The course turns q_0 too: go on "
                    "while joint > 0, with joint − 1.")
    if len(turned) == 1:
        return _no_recursion_hint(joint, name)
    return Hint("missing_joints", f"Your step turned only {_joint_list(turned)}; it must go on "
                "down to q_0.")


def _no_recursion_hint(joint: int, name: str) -> Hint:
    return Hint("no_recursion", f"Only q_{joint} turned: then go on with joint − 1 "
                f"({name}(chain, target, joint - 1)), down to q_0.")


STOPPED = frozenset({"root_skipped", "stopped_early", "missing_joints", "no_recursion"})
"""The codes of a step that turned q_joint, q_joint−1, … but stopped before q_0."""


def _refine(results: list[CaseResult], dim: int) -> list[CaseResult]:
    """Only the given joint ever turned: say "no recursion" on every case, joint = 1 too.

    Per case, turning only q_1 for joint = 1 looks like the session's 'if i > 1'
    (root_skipped); the cases with joint ≥ 2 tell the two mistakes apart.
    """
    stopped = [r for r in results if STOPPED & set(r.codes)]
    never_recursed = any("no_recursion" in r.codes and r.case.inputs[2] >= 2 for r in stopped)
    if not never_recursed or any(r.detail is None or len(r.detail) != 1 for r in stopped):
        return results
    ids = {id(r) for r in stopped}
    return [_as_no_recursion(r, dim) if id(r) in ids else r for r in results]


def _as_no_recursion(result: CaseResult, dim: int) -> CaseResult:
    hint = _no_recursion_hint(result.case.inputs[2], f"ccd_step_{dim}d")
    hints = tuple(hint if h.code in STOPPED else h for h in result.hints)
    return replace(result, hints=tuple({h.code: h for h in hints}.values()))


def _joint_list(joints) -> str:
    return ", ".join(f"q_{j}" for j in joints) or "nothing"


def _lengths(points) -> np.ndarray:
    return np.linalg.norm(np.diff(np.asarray(points), axis=0), axis=1)


# ------------------------------------------------------------------ each turn
STALE_EFFECTOR = Hint("stale_effector", "Your angles were computed with the effector's position "
                      "from before the step, but each turn moves e. Read chain.effector (and "
                      "chain.joint(i)) again just before each rotation, not once before the loop.")
"""The hint for p_e read once before the sweep (see :func:`_stale_effector`)."""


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
    check_first = f"(Check {angle_function} first: check({angle_function}).)"
    found = first_hint([
        (STALE_EFFECTOR, lambda: _stale_effector(r, target, start_effector)),
        (Hint("wrong_sign", f"Turning q_{i} moved the effector away from the target: the turn "
              f"goes the wrong way (it turns q_{i} p_t onto q_{i} p_e instead of q_{i} p_e onto "
              f"q_{i} p_t). {check_first}"), lambda: toward(-r.angle)),
        (Hint("degrees", "The angle given to chain.rotate_around seems to be in degrees; it "
              "takes radians."), lambda: toward(np.deg2rad(r.angle))),
        (Hint("vector_reversed", f"After turning q_{i}, q_{i} p_e points exactly away from the "
              f"target: one of your vectors is reversed (q_{i} p_e = p_e − p_{i}, "
              f"q_{i} p_t = p_t − p_{i})."), lambda: aligned(after[i] - after[-1],
                                                              target - after[i])),
        (Hint("vectors_from_origin", f"Your angle for q_{i} was computed between the positions "
              f"p_e and p_t (arrows from the origin), not between the vectors q_{i} p_e and "
              f"q_{i} p_t (arrows from the joint)."), lambda: _from_origin(r, target)),
        (Hint("distance_increased", f"Turning q_{i} moved the effector farther from the target: "
              f"|p_e p_t| must never grow."), lambda: farther),
        (Hint("not_aligned", f"After turning q_{i}, q_{i} p_e does not point toward q_{i} p_t "
              f"(see what your step did). {check_first}"), lambda: True)])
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
        return f"no joint turned; |p_e p_t| stayed {fmt_number(_distance(start, target), 3)}"
    turns = ", ".join(_describe_turn(r) for r in rotations[:shown])
    more = f", … ({len(rotations)} turns in all)" if len(rotations) > shown else ""
    distances = [_distance(start, target)] + [_distance(r.after, target) for r in rotations]
    trail = " → ".join(fmt_number(d, 3) for d in distances[: shown + 1])
    text = f"turned {turns}{more}; |p_e p_t|: {trail}"
    wrong = next((r for r in rotations if _misaligned(r, target)), None)
    if wrong is not None:
        i, after = wrong.joint, wrong.after
        text += (f"; after turning q_{i}, q_{i} p_e points {_direction(after[-1] - after[i])} "
                 f"but q_{i} p_t points {_direction(target - after[i])}")
    return text


def _describe_turn(r: Rotation) -> str:
    axis = "" if r.axis is None else f" about {fmt_vector(r.axis, 3)}"
    return f"q_{r.joint} by {fmt_number(r.angle, 3)}{axis}"


def _misaligned(r: Rotation, target) -> bool:
    i = r.joint
    return not _degenerate(r.before, i, target) and not aligned(r.after[-1] - r.after[i],
                                                                target - r.after[i])


def _direction(v) -> str:
    return fmt_vector(np.asarray(v) / np.linalg.norm(v), 3)


# ------------------------------------------------------------------ ccd_step_2d
def _random_chain_2d(rng: np.random.Generator, n: int, root) -> np.ndarray:
    lengths, thetas = rng.uniform(0.4, 1.5, n), rng.uniform(-np.pi, np.pi, n)
    return (Chain.from_angles(lengths, thetas).points + root).round(3)


def step_cases_2d() -> list[Case]:
    """Straight and bent chains, a joint argument below n − 1, degenerate chains and targets,
    random chains."""
    straight, four = [[0, 0], [1, 0], [2, 0], [3, 0]], Chain.from_angles(
        [1.0, 0.8, 0.6, 0.4], [np.pi / 6, np.pi / 4, -np.pi / 3, np.pi / 2]).points.round(3)
    folded = [[0, 0], [1, 0], [2, 0], [1, 0]]
    course = [(straight, (1.5, 1.5), 2, "a straight chain of 3 bars, the target above it"),
              (four, (-0.5, 1.8), 3, "a bent chain of four bars"),
              (four, (-0.5, 1.8), 1, "joint = 1: only q_1 and q_0 turn"),
              ([[0, 0], [1, 0]], (0, -1), 0, "one bar, the clock hand: set it to 2h30"),
              (straight, (1.0, 0.0), 2, "the target on the joint q_1"),
              (straight, (0.0, 0.0), 2, "the target on the root q_0"),
              (folded, (0.5, 1.0), 2, "the effector on the joint q_1 (a folded chain)"),
              (folded, (0.5, 1.0), 1, "joint = 1 with the effector on q_1"),
              (straight, (5.0, 3.0), 2, "a target out of reach: the chain stretches toward it"),
              (straight, (-4.0, 0.0), 2, "a target out of reach, behind the root"),
              (straight, (3.0, 0.0), 2, "the target already reached"),
              ([[0, 0], [1, 0], [0.2, 0], [1.2, 0]], (0.5, 1.0), 2, "a chain folded on itself")]
    rng = np.random.default_rng(SEED_2D)
    for k in range(24):
        n = int(rng.integers(2, 6))
        root = rng.uniform(-1, 1, 2).round(2) if k % 2 else np.zeros(2)
        points = _random_chain_2d(rng, n, root)
        target = (root + rng.uniform(-1.2, 1.2, 2) * Chain.from_points(points).reach).round(2)
        joint = n - 1 if k % 4 else int(rng.integers(0, n - 1))
        course.append((points, target, joint, "random"))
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
    course = [([[0, 0, 0], [1, 0, 0], [2, 0, 0]], (1.2, 1.2, 0), 1, "a planar chain, as in 2D"),
              (straight, (1.5, 1.0, 1.0), 2, "a straight chain, the target above"),
              (bent, (0.0, 0.5, 1.8), 2, "the target moved along Oz (keys V and B)"),
              (bent, (0.0, 0.5, 1.8), 1, "joint = 1: only q_1 and q_0 turn"),
              (straight, (5.0, 0.0, 0.0), 2, "out of reach, on the chain's line: nothing to turn"),
              (straight, (-4.0, 0.0, 0.0), 2, "out of reach, behind the root: opposite vectors"),
              (straight, (1.0, 0.0, 0.0), 2, "the target on the joint q_1"),
              ([[0, 0, 0], [1, 0, 0], [2, 0, 0], [1, 0, 0]], (0.5, 1.0, 0.5), 1,
               "joint = 1 with the effector on q_1 (a folded chain)"),
              (straight, (2.0, 2.0, 3.0), 2, "a target out of reach")]
    rng = np.random.default_rng(SEED_3D)
    for k in range(20):
        n = int(rng.integers(2, 6))
        root = rng.uniform(-1, 1, 3).round(2) if k % 2 else np.zeros(3)
        points = _random_chain_3d(rng, n, root)
        reach = Chain.from_points(points).reach
        target = (root + rng.uniform(-0.8, 0.8, 3) * reach).round(2)
        joint = n - 1 if k % 4 else int(rng.integers(0, n - 1))
        course.append((points, target, joint, "random"))
    return [step_case(np.array(p, dtype=float), t, j, note, 3) for p, t, j, note in course]


def step_check_3d() -> Check:
    """The check of ``ccd_step_3d(chain, target, joint)``."""
    return make_step_check(step_cases_3d(), 3)
