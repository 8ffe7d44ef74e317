"""Checks of the angle functions: ``compute_angle_2d`` (question 2) and
``compute_rotation_3d`` (the session's §1.3, Figure 8).

An angle is checked by turning a with it (a rotation matrix of :mod:`ccd.geometry`) and
comparing with b's direction: a property, never a copy of a solution.
"""

from __future__ import annotations

import numpy as np

from ..geometry import rotation_matrix_2d, rotation_matrix_3d
from ..messages import say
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
from .report import Case, CaseResult, Hint, random_note

SEED_2D = 1114
SEED_3D = 1311

# ------------------------------------------------------------------ compute_angle_2d
ANGLE_HINTS = "checks.angles.angle"
"""The catalogue's section of the hints of ``compute_angle_2d`` (``unsigned``,
``sign_reversed``, ``degrees``, ``out_of_range``, ``zero_vector``, ``nan_zero_vector``,
``rounding_past_one``, ``not_normalised``, ``sign_of_zero``, ``wrong_angle``)."""


def angle_cases() -> list[Case]:
    """Quarter turns, opposite and parallel vectors, zero vectors, rounding traps, random pairs."""
    notes = {name: say(f"checks.angles.note_{name}") for name in (
        "quarter_ccw", "quarter_cw", "b_unit", "length_5", "same", "opposite_pi", "opposite",
        "below_pi", "a_zero", "b_zero", "both_zero", "parallel_rounding")}
    course = [((1, 0), (0, 1), notes["quarter_ccw"]), ((1, 0), (0, -1), notes["quarter_cw"]),
              ((1, 0), (0.6, 0.8), notes["b_unit"]), ((3, 4), (-4, 3), notes["length_5"]),
              ((2, 0), (5, 0), notes["same"]), ((1, 0), (-1, 0), notes["opposite_pi"]),
              ((0, 1), (0, -3), notes["opposite"]), ((1, 0), (-1, -0.001), notes["below_pi"]),
              ((0, 0), (1, 2), notes["a_zero"]), ((1, 2), (0, 0), notes["b_zero"]),
              ((0, 0), (0, 0), notes["both_zero"])]
    course += [(a, tuple(np.array(a) * k), notes["parallel_rounding"])
               for a, k in (((0.06, 0.07), 3.1), ((2.37, -0.46), 2.4),
                            ((0.52, 2.04), -3.0), ((-0.07, -1.72), -0.7))]
    rng = np.random.default_rng(SEED_2D)
    course += [(tuple(a), tuple(b), random_note())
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
        return say("checks.angles.expected_zero")
    return say("checks.angles.expected", direction=fmt_vector(direction(b)))


def _turns_onto(theta: float, a, b) -> bool:
    return aligned(rotation_matrix_2d(theta) @ a, b)


def _angle_judge(case: Case, args: tuple, value) -> Verdict:
    a, b = case.inputs
    theta = as_number(value)
    if theta is None:
        return Verdict(describe_value(value), kind_hint(value, say("checks.angles.wanted")))
    if _is_zero_case(a, b):
        hint = "nan_zero_vector" if np.isnan(theta) else "zero_vector"
        return Verdict(fmt_angle(theta), () if theta == 0 else (hint_from(ANGLE_HINTS, hint),))
    if not np.isfinite(theta):
        return Verdict(str(theta), _nan_angle_hint(a, b))
    turned = rotation_matrix_2d(theta) @ a
    got = say("checks.angles.got", angle=fmt_angle(theta),
              direction=fmt_vector(direction(turned)))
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
ROTATION_HINTS = "checks.angles.rotation"
"""The catalogue's section of the hints of ``compute_rotation_3d`` (``wrong_return``,
``swapped_return``, ``axis_not_unit``, ``axis_zero``, ``axis_reversed``,
``angle_out_of_range``, ``degrees``, ``nan_parallel``, ``rounding_past_one``,
``nan_zero_vector``, ``zero_vector``, ``opposite_axis``, ``not_aligned``)."""


def rotation_cases() -> list[Case]:
    """A quarter turn, parallel, opposite and zero vectors, rounding traps, random pairs."""
    notes = {name: say(f"checks.angles.note_{name}") for name in (
        "3d_quarter", "a_length_2", "parallel", "3d_opposite", "opposite", "opposite_oz",
        "nearly_opposite", "3d_a_zero", "3d_b_zero", "3d_both_zero", "3d_rounding")}
    course = [((1, 0, 0), (0, 1, 0), notes["3d_quarter"]),
              ((0, 0, 2), (1, 0, 0), notes["a_length_2"]),
              ((1, 2, 3), (2, 4, 6), notes["parallel"]),
              ((1, 0, 0), (-2, 0, 0), notes["3d_opposite"]),
              ((1, 2, 2), (-1, -2, -2), notes["opposite"]),
              ((0, 0, 1), (0, 0, -1), notes["opposite_oz"]),
              ((1, 0, 0), (-1, 0.001, 0), notes["nearly_opposite"]),
              ((0, 0, 0), (1, 2, 3), notes["3d_a_zero"]),
              ((1, 2, 3), (0, 0, 0), notes["3d_b_zero"]),
              ((0, 0, 0), (0, 0, 0), notes["3d_both_zero"])]
    course += [(a, tuple(np.array(a) * k), notes["3d_rounding"])
               for a, k in (((0.13, -1.15, -0.63), 3.8), ((0.37, -0.67, 1.75), 2.5),
                            ((-2.8, -1.88, 1.05), -2.4), ((-0.42, 1.11, -2.06), -1.7))]
    rng = np.random.default_rng(SEED_3D)
    course += [(tuple(a), tuple(b), random_note())
               for a, b in rng.uniform(-3, 3, (30, 2, 3)).round(2)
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
        return say(f"checks.angles.rotation_expected_{kind}")
    return say("checks.angles.rotation_expected", direction=fmt_vector(direction(b), 3))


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
    said = {"axis": fmt_vector(axis, 3), "length": fmt_number(length, 6),
            "angle": fmt_angle(angle)}
    got = say("checks.angles.rotation_got", **said)
    if not (np.all(np.isfinite(axis)) and np.isfinite(angle)):
        return Verdict(got, (_nan_hint(kind, a, b),))
    if length < TINY:
        return Verdict(got, (hint_from(ROTATION_HINTS, "axis_zero"),))
    unit_hint = () if abs(length - 1) < 1e-6 else (hint_from(ROTATION_HINTS, "axis_not_unit"),)
    if kind == "zero":
        wrong = (hint_from(ROTATION_HINTS, "zero_vector"),)
        return Verdict(got, unit_hint if angle == 0 else wrong)
    turned = rotation_matrix_3d(axis, angle) @ a
    got = say("checks.angles.rotation_got_turned", **said,
              direction=fmt_vector(direction(turned), 3))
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
    return Hint("not_finite", say("checks.angles.rotation_not_finite"))


def rotation_check() -> Check:
    """The check of ``compute_rotation_3d(a, b)``."""
    return Check(rotation_cases(), _rotation_expected, _rotation_judge)


