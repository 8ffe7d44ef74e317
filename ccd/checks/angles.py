"""Checks of the angle functions: ``compute_angle_2d`` (question 2) and
``compute_rotation_3d`` (the session's §1.3, Figure 8).

An angle is checked by turning a with it (a rotation matrix of :mod:`ccd.geometry`) and
comparing with b's direction: a property, never a copy of a solution.
"""

from __future__ import annotations

import numpy as np

from ..geometry import rotation_matrix_2d, rotation_matrix_3d
from ..values import as_array, as_number, describe_value
from .formatting import fmt_angle, fmt_list, fmt_number, fmt_vector
from .framework import Check, Verdict, relabel
from .judging import (
    TINY,
    aligned,
    cosine_rounds_past_one,
    direction,
    first_hint,
    hint_from,
    kind_hint,
    not_finite_hint,
)
from .report import Case, CaseResult, Hint

SEED_2D = 1114
SEED_3D = 1311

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
    "sign_of_zero": "For opposite vectors a ∧ b = 0, and np.sign(0) is 0, so your angle "
                    "became 0. This is notebook 01's sgn again: there sgn(0) = 1. Use "
                    "`1 if cross >= 0 else -1` instead of np.sign, and opposite vectors "
                    "get π.",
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
    rng = np.random.default_rng(SEED_2D)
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
        (hint_from(ANGLE_HINTS, "sign_of_zero"), lambda: theta == 0 and aligned(a, -b)),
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



# ------------------------------------------------------------------ compute_rotation_3d
ROTATION_HINTS = {
    "wrong_return": "Return two values, the axis then the angle: `return axis, angle`, "
                    "with the axis an array of shape (3,).",
    "swapped_return": "You returned the angle first: the contract is `return axis, angle`.",
    "axis_not_unit": "Your axis is not of length 1: divide a ∧ b by its length.",
    "axis_zero": "Your axis is the zero vector (a ∧ b = 0 when a and b are parallel or one is "
                 "zero): return a unit axis anyway, any one will do when the angle is 0.",
    "axis_reversed": "Your rotation turns a away from b: the axis must be u = a ∧ b (right-hand "
                     "rule), not b ∧ a.",
    "angle_out_of_range": "Your angle is outside [0, π]: if it is negative, turn the axis "
                          "around instead (the same rotation).",
    "degrees": "Your angle is in degrees: the course uses radians.",
    "nan_parallel": "NaN for parallel or opposite vectors: a ∧ b is zero there, so dividing by "
                    "its length gives 0 / 0. Parallel: return angle 0 with any unit axis. "
                    "Opposite: angle π about any unit axis perpendicular to a.",
    "rounding_past_one": "NaN for (nearly) parallel vectors: a · b / (|a| |b|) came out as "
                         "1.0000000000000002 (or below -1) by rounding, and acos of it is NaN. "
                         "Clip it into [-1, 1] first (np.clip).",
    "nan_zero_vector": "NaN when a or b is the zero vector: test for it first and return "
                       "angle 0 (with any unit axis).",
    "zero_vector": "When a or b is the zero vector there is nothing to align: the angle must be 0.",
    "opposite_axis": "For opposite vectors the angle π is right, but your axis is not "
                     "perpendicular to a. Here a ∧ b is not exactly 0 but a rounding error "
                     "(like 2e-15), which has no reliable direction: test whether ‖a ∧ b‖ is "
                     "tiny compared with ‖a‖ ‖b‖ (say ≤ 1e-9 · ‖a‖ ‖b‖), not a ∧ b == 0, and "
                     "then take a unit axis perpendicular to a (a ∧ Ox, or a ∧ Oy when a is "
                     "along Ox).",
    "not_aligned": "Turning a about your axis by your angle does not give b's direction.",
}


def rotation_cases() -> list[Case]:
    """A quarter turn, parallel, opposite and zero vectors, rounding traps, random pairs."""
    course = [((1, 0, 0), (0, 1, 0), "a quarter turn from Ox to Oy: u = a ∧ b = Oz"),
              ((0, 0, 2), (1, 0, 0), "a of length 2"), ((1, 2, 3), (2, 4, 6), "parallel: 0"),
              ((1, 0, 0), (-2, 0, 0), "opposite: π about an axis ⟂ a"),
              ((1, 2, 2), (-1, -2, -2), "opposite"), ((0, 0, 1), (0, 0, -1), "opposite, along Oz"),
              ((1, 0, 0), (-1, 0.001, 0), "nearly opposite"),
              ((0, 0, 0), (1, 2, 3), "a is zero: angle 0"), ((1, 2, 3), (0, 0, 0), "b is zero"),
              ((0, 0, 0), (0, 0, 0), "both zero")]
    course += [(a, tuple(np.array(a) * k), "parallel or opposite: rounding may pass ±1")
               for a, k in (((0.13, -1.15, -0.63), 3.8), ((0.37, -0.67, 1.75), 2.5),
                            ((-2.8, -1.88, 1.05), -2.4), ((-0.42, 1.11, -2.06), -1.7))]
    rng = np.random.default_rng(SEED_3D)
    course += [(tuple(a), tuple(b), "random") for a, b in rng.uniform(-3, 3, (30, 2, 3)).round(2)
               if min(np.linalg.norm(a), np.linalg.norm(b)) > 0.1]
    return [Case(f"compute_rotation_3d(np.array({fmt_list(a, None)}), "
                 f"np.array({fmt_list(b, None)}))",
                 (np.array(a, dtype=float), np.array(b, dtype=float)), note)
            for a, b, note in course]


def _kind_3d(a, b) -> str:
    if min(np.linalg.norm(a), np.linalg.norm(b)) < TINY:
        return "zero"
    return "parallel" if aligned(a, b) else "opposite" if aligned(a, -b) else "general"


def _rotation_expected(case: Case) -> str:
    a, b = case.inputs
    kind = _kind_3d(a, b)
    if kind != "general":
        return {"zero": "angle 0 (a or b is the zero vector), with any unit axis",
                "parallel": "angle 0 (a and b already point the same way), with any unit axis",
                "opposite": "angle π about a unit axis perpendicular to a"}[kind]
    return ("a unit axis u and an angle in [0, π] that turn a onto b's direction "
            f"{fmt_vector(direction(b), 3)}")


def _unpack(value) -> tuple[np.ndarray | None, float | None, tuple[Hint, ...]]:
    """(axis, angle, hints) from what came back."""
    if value is None:
        return None, None, kind_hint(None, "")
    try:
        first, second = value
    except Exception:  # not two values
        return None, None, (hint_from(ROTATION_HINTS, "wrong_return"),)
    axis, angle = as_array(first, (3,)), as_number(second)
    if axis is None or angle is None:
        swapped = as_number(first) is not None and as_array(second, (3,)) is not None
        return None, None, (hint_from(ROTATION_HINTS,
                                      "swapped_return" if swapped else "wrong_return"),)
    return axis, angle, ()


def _turns_onto_3d(axis, angle: float, a, b) -> bool:
    return aligned(rotation_matrix_3d(axis, angle) @ a, b)


def _rotation_judge(case: Case, args: tuple, value) -> Verdict:
    a, b = case.inputs
    axis, angle, hints = _unpack(value)
    if hints:
        return Verdict(describe_value(value), hints)
    kind, length = _kind_3d(a, b), float(np.linalg.norm(axis))
    got = f"axis {fmt_vector(axis, 3)} (length {fmt_number(length, 6)}), angle {fmt_angle(angle)}"
    if not (np.all(np.isfinite(axis)) and np.isfinite(angle)):
        return Verdict(got, (_nan_hint(kind, a, b),))
    if length < TINY:
        return Verdict(got, (hint_from(ROTATION_HINTS, "axis_zero"),))
    unit_hint = () if abs(length - 1) < 1e-6 else (hint_from(ROTATION_HINTS, "axis_not_unit"),)
    if kind == "zero":
        wrong = (hint_from(ROTATION_HINTS, "zero_vector"),)
        return Verdict(got, unit_hint if angle == 0 else wrong)
    turned = rotation_matrix_3d(axis, angle) @ a
    got += f", which turns a to the direction {fmt_vector(direction(turned), 3)}"
    return Verdict(got, _geometry_hints(axis, angle, a, b, kind) + unit_hint)


def _geometry_hints(axis, angle: float, a, b, kind: str) -> tuple[Hint, ...]:
    onto, in_range = _turns_onto_3d(axis, angle, a, b), -1e-9 <= angle <= np.pi + 1e-9
    if onto and in_range:
        return ()
    return first_hint([
        (hint_from(ROTATION_HINTS, "angle_out_of_range"), lambda: onto),
        (hint_from(ROTATION_HINTS, "axis_reversed"),
         lambda: _turns_onto_3d(axis, -angle, a, b)),
        (hint_from(ROTATION_HINTS, "degrees"),
         lambda: _turns_onto_3d(axis, np.deg2rad(angle), a, b)),
        (hint_from(ROTATION_HINTS, "opposite_axis"),
         lambda: kind == "opposite" and abs(angle - np.pi) < 1e-6),
        (hint_from(ROTATION_HINTS, "not_aligned"), lambda: True)])


def _nan_hint(kind: str, a, b) -> Hint:
    if kind == "zero":
        return hint_from(ROTATION_HINTS, "nan_zero_vector")
    if cosine_rounds_past_one(a, b):
        return hint_from(ROTATION_HINTS, "rounding_past_one")
    if kind in ("parallel", "opposite"):
        return hint_from(ROTATION_HINTS, "nan_parallel")
    return Hint("not_finite", "Your axis or angle is NaN (not a number): look for a division "
                "by zero, or acos of a number outside [-1, 1].")


def rotation_check() -> Check:
    """The check of ``compute_rotation_3d(a, b)``."""
    return Check(rotation_cases(), _rotation_expected, _rotation_judge)


