"""Checks of the 2D chain (seed §1.2 and §2): forward kinematics, the signed angle, the CCD step.

Forward kinematics is compared with the chain engine (a straight chain turned
joint by joint); the angle is checked by turning a with it; the step by the
rotations it recorded (:mod:`ccd.checks.steps`).
"""

from __future__ import annotations

import numpy as np

from ..chain import Chain
from ..geometry import rotation_matrix_2d
from .formatting import fmt_angle, fmt_list, fmt_points, fmt_vector
from .properties import (
    TINY,
    aligned,
    close,
    cosine_rounds_past_one,
    direction,
    first_hint,
    hint_from,
    kind_hint,
    not_finite_hint,
)
from .report import Case, CaseResult, Hint
from .runner import Check, Verdict, relabel
from .running import as_array, as_number, describe_value
from .steps import make_step_check, step_case

SEED = 1113

# ------------------------------------------------------------------ forward_kinematics_2d
FK_HINTS = {
    "missing_root": "You returned n points, but a chain of n bars has n + 1 points: the root "
                    "q_0 = (0, 0) first, then q_1 … q_{n−1}, then the effector e.",
    "effector_only": "You returned only the effector e: return all n + 1 points q_0, …, e, "
                     "one row each.",
    "transposed": "Your array is transposed: one row per point, i.e. shape (n + 1, 2).",
    "root_not_origin": "The first point must be the root q_0, at the origin (0, 0).",
    "not_accumulated": "Each bar's direction was taken from Ox alone: θ_i is relative to the "
                       "previous bar c_{i−1}, so bar c_i points at θ_0 + θ_1 + … + θ_i.",
    "lengths_ignored": "Every bar has length 1 in your points: use the lengths.",
    "cos_sin_swapped": "x and y are swapped: a bar at angle φ goes by (cos φ, sin φ).",
    "clockwise": "Your chain turns clockwise: a positive θ turns counter-clockwise.",
    "degrees": "Degrees and radians are mixed up: the θ_i are in radians, as np.cos takes them.",
}


def _engine_points(lengths, thetas) -> np.ndarray:
    """Forward kinematics by the engine: a straight chain, then each joint q_i turned by θ_i."""
    chain = Chain.straight(lengths)
    for i, theta in enumerate(thetas):
        chain.rotate_around(i, float(theta))
    return np.array(chain.points)


def forward_kinematics_cases() -> list[Case]:
    """The clock hand, a straight and a folded chain, Figure 4's chain, then random chains."""
    course = [([1.0], [-np.pi / 2], "the clock hand at 2h30: a chain of one bar"),
              ([1.0, 1.0, 1.0], [0.0, 0.0, 0.0], "a straight chain along Ox"),
              ([1.0, 0.8, 0.6, 0.4], [np.pi / 6, np.pi / 4, -np.pi / 3, np.pi / 2],
               "a chain of four bars (Figure 4)"),
              ([1.0, 1.0], [0.0, np.pi], "folded on itself: e back on q_0"),
              ([2.0, 0.5], [np.pi / 2, -np.pi / 2], "two bars of different lengths")]
    rng = np.random.default_rng(SEED)
    for _ in range(20):
        n = int(rng.integers(1, 7))
        course.append((list(rng.uniform(0.3, 2.0, n).round(2)),
                       list(rng.uniform(-np.pi, np.pi, n).round(3)), "random"))
    return [Case(f"forward_kinematics_2d({fmt_list(ls)}, {fmt_list(ts)})",
                 (np.array(ls, dtype=float), np.array(ts, dtype=float)), note)
            for ls, ts, note in course]


def _fk_expected(case: Case) -> str:
    lengths, thetas = case.inputs
    return f"{len(lengths) + 1} points q_0, …, e: {fmt_points(_engine_points(lengths, thetas))}"


def _fk_shape_hint(value, points, n: int) -> tuple[Hint, ...]:
    shape = None if points is None else points.shape
    if value is None or shape is None:
        return kind_hint(value, f"an array of shape ({n + 1}, 2)")
    table = {(n, 2): "missing_root", (2,): "effector_only", (2, n + 1): "transposed"}
    if shape in table:
        return (hint_from(FK_HINTS, table[shape]),)
    return (Hint("wrong_shape", f"Return an array of shape (n + 1, 2) = ({n + 1}, 2): one row "
                 f"(x, y) per point q_0, …, e; yours has shape {shape}."),)


def _fk_judge(case: Case, args: tuple, value) -> Verdict:
    lengths, thetas = case.inputs
    n, points = len(lengths), as_array(value)
    if points is None or points.shape != (n + 1, 2):
        return Verdict(_fmt_any(value, points), _fk_shape_hint(value, points, n))
    if not np.all(np.isfinite(points)):
        return Verdict(fmt_points(points), not_finite_hint())
    expected = _engine_points(lengths, thetas)
    if close(points, expected):
        return Verdict(fmt_points(points))
    return Verdict(fmt_points(points), first_hint([
        (hint_from(FK_HINTS, "root_not_origin"), lambda: not close(points[0], [0, 0])),
        (hint_from(FK_HINTS, "not_accumulated"),
         lambda: close(points, _engine_points(lengths, np.diff(thetas, prepend=0.0)))),
        (hint_from(FK_HINTS, "lengths_ignored"),
         lambda: close(points, _engine_points(np.ones(n), thetas))),
        (hint_from(FK_HINTS, "cos_sin_swapped"), lambda: close(points[:, ::-1], expected)),
        (hint_from(FK_HINTS, "clockwise"), lambda: close(points * [1, -1], expected)),
        (hint_from(FK_HINTS, "degrees"), lambda: any(
            close(points, _engine_points(lengths, convert(thetas)))
            for convert in (np.deg2rad, np.rad2deg))),
        (_first_wrong_point(points, expected), lambda: True)]))


def _fmt_any(value, array) -> str:
    text = describe_value(value)
    if array is not None and 0 < array.ndim <= 2 and array.size <= 24:
        text += ": " + np.array2string(array, precision=3, separator=", ").replace("\n", "")
    return text


def _first_wrong_point(points, expected) -> Hint:
    k = next(i for i in range(len(points)) if not close(points[i], expected[i]))
    name = "the effector e" if k == len(points) - 1 else f"q_{k}"
    return Hint("wrong_point", f"The first wrong point is {name}: expected "
                f"{fmt_vector(expected[k], 3)}, yours is {fmt_vector(points[k], 3)}.")


def forward_kinematics_check() -> Check:
    """The check of ``forward_kinematics_2d(lengths, thetas)``."""
    return Check(forward_kinematics_cases(), _fk_expected, _fk_judge)


# ------------------------------------------------------------------ compute_angle_2d
ANGLE_HINTS = {
    "unsigned": "Your angle is never negative: acos of the dot product gives the size of the "
                "angle but not its sign. The sign says which way to turn: a ∧ b = "
                "a_x b_y − a_y b_x > 0 means counter-clockwise.",
    "sign_reversed": "Your angle has the wrong sign: it turns b onto a instead of a onto b.",
    "degrees": "Your angle is in degrees: the course uses radians.",
    "out_of_range": "Your angle turns a the right way but is outside (-π, π]: add or subtract "
                    "2π (e.g. 3π/2 is the same turn as -π/2).",
    "zero_vector": "When a or b is the zero vector there is no direction to turn to: return 0.",
    "nan_zero_vector": "Your angle is NaN for a zero vector (0 / 0): test whether a or b is "
                       "zero first, and return 0 then.",
    "rounding_past_one": "Your angle is NaN for (nearly) parallel vectors: a · b / (|a| |b|) "
                         "came out as 1.0000000000000002 by rounding, and acos of a number > 1 "
                         "is NaN. Clip it into [-1, 1] first (np.clip).",
    "not_normalised": "acos needs the cosine a · b / (|a| |b|): divide the dot product by the "
                      "lengths of a and b (here they are not of length 1).",
    "wrong_angle": "Turning a by your angle does not give b's direction.",
}


def angle_cases() -> list[Case]:
    """Quarter turns, opposite and parallel vectors, zero vectors, rounding traps, random pairs."""
    course = [((1, 0), (0, 1), "a quarter turn counter-clockwise: π/2"),
              ((1, 0), (0, -1), "a quarter turn clockwise: a negative angle"),
              ((1, 0), (0.6, 0.8), "b of length 1"), ((3, 4), (-4, 3), "a and b of length 5"),
              ((2, 0), (5, 0), "same direction: 0"), ((1, 0), (-1, 0), "opposite: π"),
              ((0, 1), (0, -3), "opposite"), ((1, 0), (-1, -0.001), "just below -π"),
              ((0, 0), (1, 2), "a is zero: 0"), ((1, 2), (0, 0), "b is zero: 0"),
              ((0, 0), (0, 0), "both zero: 0")]
    course += [(a, tuple(np.array(a) * k), "parallel: rounding may give a cosine above 1")
               for a, k in (((0.06, 0.07), 3.1), ((2.37, -0.46), 2.4),
                            ((0.52, 2.04), -3.0), ((-0.07, -1.72), -0.7))]
    rng = np.random.default_rng(SEED + 1)
    course += [(tuple(a), tuple(b), "random")
               for a, b in rng.uniform(-3, 3, (30, 2, 2)).round(2)
               if min(np.linalg.norm(a), np.linalg.norm(b)) > 0.1]
    return [Case(f"compute_angle_2d(np.array({fmt_list(a, None)}), np.array({fmt_list(b, None)}))",
                 (np.array(a, dtype=float), np.array(b, dtype=float)), note)
            for a, b, note in course]


def _is_zero_case(a, b) -> bool:
    return min(np.linalg.norm(a), np.linalg.norm(b)) < TINY


def _angle_expected(case: Case) -> str:
    a, b = case.inputs
    if _is_zero_case(a, b):
        return "0 (a or b is the zero vector)"
    return f"an angle in (-π, π] that turns a onto b's direction {fmt_vector(direction(b))}"


def _turns_onto(theta: float, a, b) -> bool:
    return aligned(rotation_matrix_2d(theta) @ a, b)


def _angle_judge(case: Case, args: tuple, value) -> Verdict:
    a, b = case.inputs
    theta = as_number(value)
    if theta is None:
        return Verdict(describe_value(value), kind_hint(value, "one number, the angle"))
    if _is_zero_case(a, b):
        hint = "nan_zero_vector" if np.isnan(theta) else "zero_vector"
        return Verdict(fmt_angle(theta), () if theta == 0 else (hint_from(ANGLE_HINTS, hint),))
    if not np.isfinite(theta):
        return Verdict(str(theta), _nan_angle_hint(a, b))
    turned = rotation_matrix_2d(theta) @ a
    got = f"{fmt_angle(theta)}, which turns a to the direction {fmt_vector(direction(turned))}"
    onto, in_range = aligned(turned, b), -np.pi - 1e-9 <= theta <= np.pi + 1e-9
    if onto and in_range:
        return Verdict(got)
    return Verdict(got, first_hint([
        (hint_from(ANGLE_HINTS, "out_of_range"), lambda: onto),
        (hint_from(ANGLE_HINTS, "sign_reversed" if theta < 0 else "unsigned"),
         lambda: _turns_onto(-theta, a, b)),
        (hint_from(ANGLE_HINTS, "degrees"), lambda: _turns_onto(np.deg2rad(theta), a, b)),
        (hint_from(ANGLE_HINTS, "not_normalised"),
         lambda: abs(a @ b) <= 1 and np.isclose(theta, np.arccos(a @ b))),
        (hint_from(ANGLE_HINTS, "wrong_angle"), lambda: True)]))


def _nan_angle_hint(a, b) -> tuple[Hint, ...]:
    if cosine_rounds_past_one(a, b):
        return (hint_from(ANGLE_HINTS, "rounding_past_one"),)
    if abs(a @ b) > 1:
        return (hint_from(ANGLE_HINTS, "not_normalised"),)
    return not_finite_hint()


def _angle_refine(results: list[CaseResult]) -> list[CaseResult]:
    """A wrong sign on negative answers too means reversed, not merely unsigned."""
    if any("sign_reversed" in r.codes for r in results):
        return relabel(results, "unsigned", hint_from(ANGLE_HINTS, "sign_reversed"))
    return results


def angle_check() -> Check:
    """The check of ``compute_angle_2d(a, b)``."""
    return Check(angle_cases(), _angle_expected, _angle_judge, refine=_angle_refine)


# ------------------------------------------------------------------ ccd_step_2d
def _random_chain_2d(rng: np.random.Generator, n: int, root) -> np.ndarray:
    lengths, thetas = rng.uniform(0.4, 1.5, n), rng.uniform(-np.pi, np.pi, n)
    return (_engine_points(lengths, thetas) + root).round(3)


def step_cases_2d() -> list[Case]:
    """Figure 9, a joint argument below n − 1, degenerate chains and targets, random chains."""
    straight, four = [[0, 0], [1, 0], [2, 0], [3, 0]], _engine_points(
        [1.0, 0.8, 0.6, 0.4], [np.pi / 6, np.pi / 4, -np.pi / 3, np.pi / 2]).round(3)
    folded = [[0, 0], [1, 0], [2, 0], [1, 0]]
    course = [(straight, (1.5, 1.5), 2, "a straight chain of 3 bars (Figure 9)"),
              (four, (-0.5, 1.8), 3, "the chain of Figure 4"),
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
    rng = np.random.default_rng(SEED + 2)
    for k in range(24):
        n = int(rng.integers(2, 6))
        root = rng.uniform(-1, 1, 2).round(2) if k % 2 else np.zeros(2)
        points = _random_chain_2d(rng, n, root)
        target = (root + rng.uniform(-1.2, 1.2, 2) * _lengths_sum(points)).round(2)
        joint = n - 1 if k % 4 else int(rng.integers(0, n - 1))
        course.append((points, target, joint, "random"))
    return [step_case(np.array(p, dtype=float), t, j, note, 2) for p, t, j, note in course]


def _lengths_sum(points) -> float:
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def step_check() -> Check:
    """The check of ``ccd_step_2d(chain, target, joint)``."""
    return make_step_check(step_cases_2d(), 2)
