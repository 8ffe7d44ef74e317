"""ccd.check on the 3D part: compute_rotation_3d and ccd_step_3d."""

import numpy as np
import pytest

import ccd


def named(name):
    def rename(function):
        function.__name__ = name
        return function
    return rename


# ------------------------------------------------------------------ compute_rotation_3d
def some_perpendicular(a):
    helper = np.eye(3)[np.argmin(np.abs(a))]
    u = np.cross(a, helper)
    return u / np.linalg.norm(u)


@named("compute_rotation_3d")
def rotation_right(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na < 1e-12 or nb < 1e-12:
        return np.array([1.0, 0.0, 0.0]), 0.0
    angle = float(np.arccos(np.clip(a @ b / (na * nb), -1.0, 1.0)))
    u = np.cross(a, b)
    if np.linalg.norm(u) < 1e-12 * na * nb:
        return (some_perpendicular(a), np.pi) if a @ b < 0 else (np.array([0.0, 0, 1]), 0.0)
    return u / np.linalg.norm(u), angle


@named("compute_rotation_3d")
def rotation_not_unit(a, b):
    axis, angle = rotation_right(a, b)
    return 2.5 * axis, angle


@named("compute_rotation_3d")
def rotation_reversed(a, b):
    axis, angle = rotation_right(a, b)
    return -axis, angle


@named("compute_rotation_3d")
def rotation_naive(a, b):
    u = np.cross(a, b)
    cos = np.clip(np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b)), -1, 1)
    return u / np.linalg.norm(u), np.arccos(cos)


@named("compute_rotation_3d")
def rotation_not_clipped(a, b):
    axis, _ = rotation_right(a, b)
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    return axis, (np.arccos(np.dot(a, b) / (na * nb)) if na and nb else 0.0)


@named("compute_rotation_3d")
def rotation_degrees(a, b):
    axis, angle = rotation_right(a, b)
    return axis, np.degrees(angle)


@named("compute_rotation_3d")
def rotation_swapped(a, b):
    axis, angle = rotation_right(a, b)
    return angle, axis


@named("compute_rotation_3d")
def rotation_one_value(a, b):
    axis, angle = rotation_right(a, b)
    return axis * angle


@named("compute_rotation_3d")
def rotation_opposite_any_axis(a, b):
    axis, angle = rotation_right(a, b)
    return (np.array([1.0, 0, 0]) if angle == np.pi else axis), angle


def test_right_compute_rotation_3d_passes():
    assert ccd.check(rotation_right).passed


@pytest.mark.parametrize("mutant, code", [
    (rotation_not_unit, "axis_not_unit"), (rotation_reversed, "axis_reversed"),
    (rotation_naive, "nan_parallel"), (rotation_naive, "nan_zero_vector"),
    (rotation_not_clipped, "rounding_past_one"), (rotation_degrees, "degrees"),
    (rotation_swapped, "swapped_return"), (rotation_one_value, "wrong_return"),
    (rotation_opposite_any_axis, "opposite_axis")])
def test_compute_rotation_3d_mistakes_get_their_hint(mutant, code):
    report = ccd.check(mutant)
    assert not report.passed
    assert code in report.hint_codes, report.hint_codes


# ------------------------------------------------------------------ ccd_step_3d
def turn_toward(chain, target, i, rotation=rotation_right, sign=1.0):
    q = chain.joint(i)
    axis, angle = rotation(chain.effector - q, np.asarray(target) - q)
    chain.rotate_around(i, sign * angle, axis)


@named("ccd_step_3d")
def step_recursive(chain, target, joint):
    turn_toward(chain, target, joint)
    if joint > 0:
        step_recursive(chain, target, joint - 1)


@named("ccd_step_3d")
def step_iterative(chain, target, joint):
    for i in range(joint, -1, -1):
        turn_toward(chain, target, i)


@named("ccd_step_3d")
def step_seed_slip(chain, target, joint):
    for i in range(joint, 0, -1):
        turn_toward(chain, target, i)


@named("ccd_step_3d")
def step_reversed_axis(chain, target, joint):
    for i in range(joint, -1, -1):
        turn_toward(chain, target, i, rotation_reversed)


@named("ccd_step_3d")
def step_ignores_joint(chain, target, joint):
    for i in range(chain.n_joints - 1, -1, -1):
        turn_toward(chain, target, i)


@named("ccd_step_3d")
def step_unnormalised_zero_axis(chain, target, joint):
    for i in range(joint, -1, -1):
        q = chain.joint(i)
        a, b = chain.effector - q, target - q
        chain.rotate_around(i, rotation_right(a, b)[1], np.cross(a, b))


@named("ccd_step_3d")
def step_stale_effector(chain, target, joint):
    effector = chain.effector  # read once, before the sweep
    for i in range(joint, -1, -1):
        q = chain.joint(i)
        axis, angle = rotation_right(effector - q, np.asarray(target) - q)
        chain.rotate_around(i, angle, axis)


@named("ccd_step_3d")
def step_single(chain, target, joint):
    turn_toward(chain, target, joint)


@pytest.mark.parametrize("right", [step_recursive, step_iterative])
def test_right_ccd_step_3d_passes(right):
    report = ccd.check(right)
    assert report.passed, str(report)


@pytest.mark.parametrize("mutant, code", [
    (step_seed_slip, "root_skipped"), (step_reversed_axis, "wrong_sign"),
    (step_ignores_joint, "joint_ignored"), (step_unnormalised_zero_axis, "zero_axis"),
    (step_stale_effector, "stale_effector")])
def test_ccd_step_3d_mistakes_get_their_hint(mutant, code):
    report = ccd.check(mutant)
    assert not report.passed
    assert code in report.hint_codes, report.hint_codes


def test_a_planar_3d_chain_behaves_as_in_2d():
    case = next(r for r in ccd.check(step_iterative).cases if "planar" in r.case.note)
    assert case.passed


def test_a_3d_step_that_never_recurses_is_told_so_on_every_case():
    assert ccd.check(step_single).hint_codes == ("no_recursion",)
