"""Checks of the 3D part (seed §1.3 and questions 6–7): ``compute_rotation_3d`` and ``ccd_step_3d``.

The rotation is checked by turning a about the returned axis by the returned
angle (Rodrigues' matrix of :mod:`ccd.geometry`) and comparing with b's direction.
"""

from __future__ import annotations

import numpy as np

from ..geometry import rotation_matrix_3d
from .formatting import fmt_angle, fmt_list, fmt_number, fmt_vector
from .properties import (
    TINY,
    aligned,
    cosine_rounds_past_one,
    direction,
    first_hint,
    hint_from,
    kind_hint,
)
from .report import Case, Hint
from .runner import Check, Verdict
from .running import as_array, as_number, describe_value
from .steps import make_step_check, step_case

SEED = 1311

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
    "opposite_axis": "For opposite vectors the angle π is right, but the axis must be "
                     "perpendicular to a (a turn of π about any such axis sends a onto -a).",
    "not_aligned": "Turning a about your axis by your angle does not give b's direction.",
}


def rotation_cases() -> list[Case]:
    """Figure 8, parallel, opposite and zero vectors, rounding traps, random pairs."""
    course = [((1, 0, 0), (0, 1, 0), "Figure 8: u = a ∧ b = Oz, a quarter turn"),
              ((0, 0, 2), (1, 0, 0), "a of length 2"), ((1, 2, 3), (2, 4, 6), "parallel: 0"),
              ((1, 0, 0), (-2, 0, 0), "opposite: π about an axis ⟂ a"),
              ((1, 2, 2), (-1, -2, -2), "opposite"), ((0, 0, 1), (0, 0, -1), "opposite, along Oz"),
              ((1, 0, 0), (-1, 0.001, 0), "nearly opposite"),
              ((0, 0, 0), (1, 2, 3), "a is zero: angle 0"), ((1, 2, 3), (0, 0, 0), "b is zero"),
              ((0, 0, 0), (0, 0, 0), "both zero")]
    course += [(a, tuple(np.array(a) * k), "parallel or opposite: rounding may pass ±1")
               for a, k in (((0.13, -1.15, -0.63), 3.8), ((0.37, -0.67, 1.75), 2.5),
                            ((-2.8, -1.88, 1.05), -2.4), ((-0.42, 1.11, -2.06), -1.7))]
    rng = np.random.default_rng(SEED)
    course += [(tuple(a), tuple(b), "random") for a, b in rng.uniform(-3, 3, (30, 2, 3)).round(2)
               if min(np.linalg.norm(a), np.linalg.norm(b)) > 0.1]
    return [Case(f"compute_rotation_3d(np.array({fmt_list(a, None)}), "
                 f"np.array({fmt_list(b, None)}))",
                 (np.array(a, dtype=float), np.array(b, dtype=float)), note)
            for a, b, note in course]


def _kind(a, b) -> str:
    if min(np.linalg.norm(a), np.linalg.norm(b)) < TINY:
        return "zero"
    return "parallel" if aligned(a, b) else "opposite" if aligned(a, -b) else "general"


def _rotation_expected(case: Case) -> str:
    a, b = case.inputs
    kind = _kind(a, b)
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


def _turns_onto(axis, angle: float, a, b) -> bool:
    return aligned(rotation_matrix_3d(axis, angle) @ a, b)


def _rotation_judge(case: Case, args: tuple, value) -> Verdict:
    a, b = case.inputs
    axis, angle, hints = _unpack(value)
    if hints:
        return Verdict(describe_value(value), hints)
    kind, length = _kind(a, b), float(np.linalg.norm(axis))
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
    onto, in_range = _turns_onto(axis, angle, a, b), -1e-9 <= angle <= np.pi + 1e-9
    if onto and in_range:
        return ()
    return first_hint([
        (hint_from(ROTATION_HINTS, "angle_out_of_range"), lambda: onto),
        (hint_from(ROTATION_HINTS, "axis_reversed"), lambda: _turns_onto(axis, -angle, a, b)),
        (hint_from(ROTATION_HINTS, "degrees"), lambda: _turns_onto(axis, np.deg2rad(angle), a, b)),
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
    rng = np.random.default_rng(SEED + 1)
    for k in range(20):
        n = int(rng.integers(2, 6))
        root = rng.uniform(-1, 1, 3).round(2) if k % 2 else np.zeros(3)
        points = _random_chain_3d(rng, n, root)
        reach = float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())
        target = (root + rng.uniform(-0.8, 0.8, 3) * reach).round(2)
        joint = n - 1 if k % 4 else int(rng.integers(0, n - 1))
        course.append((points, target, joint, "random"))
    return [step_case(np.array(p, dtype=float), t, j, note, 3) for p, t, j, note in course]


def step_check() -> Check:
    """The check of ``ccd_step_3d(chain, target, joint)``."""
    return make_step_check(step_cases_3d(), 3)
