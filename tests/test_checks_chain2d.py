"""ccd.check on the 2D chain: forward kinematics, compute_angle_2d, ccd_step_2d."""

import math

import numpy as np
import pytest

import ccd


def named(name):
    def rename(function):
        function.__name__ = name
        return function
    return rename


# ------------------------------------------------------------------ forward_kinematics_2d
@named("forward_kinematics_2d")
def fk_right(lengths, thetas):
    angles = np.cumsum(thetas)
    bars = np.stack([np.cos(angles), np.sin(angles)], axis=1) * np.asarray(lengths)[:, None]
    return np.vstack([np.zeros((1, 2)), np.cumsum(bars, axis=0)])


@named("forward_kinematics_2d")
def fk_not_accumulated(lengths, thetas):
    bars = np.stack([np.cos(thetas), np.sin(thetas)], axis=1) * np.asarray(lengths)[:, None]
    return np.vstack([np.zeros((1, 2)), np.cumsum(bars, axis=0)])


@named("forward_kinematics_2d")
def fk_missing_root(lengths, thetas):
    return fk_right(lengths, thetas)[1:]


@named("forward_kinematics_2d")
def fk_lengths_ignored(lengths, thetas):
    return fk_right(np.ones(len(lengths)), thetas)


@named("forward_kinematics_2d")
def fk_transposed(lengths, thetas):
    return fk_right(lengths, thetas).T


@named("forward_kinematics_2d")
def fk_effector_only(lengths, thetas):
    return fk_right(lengths, thetas)[-1]


@named("forward_kinematics_2d")
def fk_swapped(lengths, thetas):
    return fk_right(lengths, thetas)[:, ::-1]


@named("forward_kinematics_2d")
def fk_shifted_root(lengths, thetas):
    return fk_right(lengths, thetas) + 1.0


@named("forward_kinematics_2d")
def fk_list_of_points(lengths, thetas):
    return [tuple(p) for p in fk_right(lengths, thetas)]


def test_right_forward_kinematics_passes():
    assert ccd.check(fk_right).passed


def test_a_list_of_points_is_accepted():
    assert ccd.check(fk_list_of_points).passed


@pytest.mark.parametrize("mutant, code", [
    (fk_not_accumulated, "not_accumulated"), (fk_missing_root, "missing_root"),
    (fk_lengths_ignored, "lengths_ignored"), (fk_transposed, "transposed"),
    (fk_effector_only, "effector_only"), (fk_swapped, "cos_sin_swapped"),
    (fk_shifted_root, "root_not_origin")])
def test_forward_kinematics_mistakes_get_their_hint(mutant, code):
    report = ccd.check(mutant)
    assert not report.passed
    assert report.hint_codes[0] == code


def test_expected_points_are_shown():
    result = ccd.check(fk_not_accumulated).failures[0]
    assert "(0, 0)" in result.expected and result.got


# ------------------------------------------------------------------ compute_angle_2d
@named("compute_angle_2d")
def angle_right(a, b):
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na == 0 or nb == 0:
        return 0.0
    cos = np.clip(np.dot(a, b) / (na * nb), -1.0, 1.0)
    side = a[0] * b[1] - a[1] * b[0]
    return float(np.arccos(cos) if side >= 0 else -np.arccos(cos))


@named("compute_angle_2d")
def angle_atan2(a, b):
    if not np.any(a) or not np.any(b):
        return 0.0
    return math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1])


@named("compute_angle_2d")
def angle_unsigned(a, b):
    return abs(angle_right(a, b))


@named("compute_angle_2d")
def angle_reversed(a, b):
    return angle_right(b, a)


@named("compute_angle_2d")
def angle_two_pi(a, b):
    return angle_right(a, b) % (2 * np.pi)


@named("compute_angle_2d")
def angle_degrees(a, b):
    return np.degrees(angle_right(a, b))


@named("compute_angle_2d")
def angle_nan_for_zero(a, b):
    cos = np.clip(np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b)), -1, 1)
    side = np.sign(a[0] * b[1] - a[1] * b[0]) or 1.0
    return side * np.arccos(cos)


@named("compute_angle_2d")
def angle_not_clipped(a, b):
    if not np.any(a) or not np.any(b):
        return 0.0
    cos = np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b))
    side = 1.0 if a[0] * b[1] - a[1] * b[0] >= 0 else -1.0
    return side * np.arccos(cos)


@named("compute_angle_2d")
def angle_not_normalised(a, b):
    if not np.any(a) or not np.any(b):
        return 0.0
    side = 1.0 if a[0] * b[1] - a[1] * b[0] >= 0 else -1.0
    return side * np.arccos(np.dot(a, b))


@named("compute_angle_2d")
def angle_nonzero_for_zero(a, b):
    if not np.any(a) or not np.any(b):
        return 1.0
    return angle_right(a, b)


@pytest.mark.parametrize("right", [angle_right, angle_atan2])
def test_right_compute_angle_2d_passes(right):
    assert ccd.check(right).passed


@pytest.mark.parametrize("mutant, code", [
    (angle_unsigned, "unsigned"), (angle_reversed, "sign_reversed"),
    (angle_two_pi, "out_of_range"), (angle_degrees, "degrees"),
    (angle_nan_for_zero, "nan_zero_vector"), (angle_not_clipped, "rounding_past_one"),
    (angle_not_normalised, "not_normalised"), (angle_nonzero_for_zero, "zero_vector")])
def test_compute_angle_2d_mistakes_get_their_hint(mutant, code):
    report = ccd.check(mutant)
    assert not report.passed
    assert code in report.hint_codes


def test_unsigned_and_reversed_are_told_apart():
    assert "sign_reversed" not in ccd.check(angle_unsigned).hint_codes
    assert "unsigned" not in ccd.check(angle_reversed).hint_codes


def test_the_expected_direction_is_b_s():
    result = next(r for r in ccd.check(angle_reversed).failures if r.case.inputs[1][1] == 0.8)
    assert "(0.6, 0.8)" in result.expected
    assert "(0.6, -0.8)" in result.got


# ------------------------------------------------------------------ ccd_step_2d
def turn_toward(chain, target, i, angle_function=angle_right, sign=1.0):
    q = chain.joint(i)
    chain.rotate_around(i, sign * angle_function(chain.effector - q, np.asarray(target) - q))


@named("ccd_step_2d")
def step_recursive(chain, target, joint):
    turn_toward(chain, target, joint)
    if joint > 0:
        step_recursive(chain, target, joint - 1)


@named("ccd_step_2d")
def step_iterative(chain, target, joint):
    for i in reversed(range(joint + 1)):
        turn_toward(chain, target, i)
    return chain.distance_to(target), "extra values are tolerated"


@named("ccd_step_2d")
def step_skips_zero_turns(chain, target, joint):
    for i in range(joint, -1, -1):
        q = chain.joint(i)
        angle = angle_atan2(chain.effector - q, target - q)
        if abs(angle) > 1e-12:
            chain.rotate_around(i, angle)


@named("ccd_step_2d")
def step_seed_slip(chain, target, joint):
    turn_toward(chain, target, joint)
    if joint > 1:
        step_seed_slip(chain, target, joint - 1)


@named("ccd_step_2d")
def step_single(chain, target, joint):
    turn_toward(chain, target, joint)


@named("ccd_step_2d")
def step_wrong_sign(chain, target, joint):
    for i in range(joint, -1, -1):
        turn_toward(chain, target, i, sign=-1.0)


@named("ccd_step_2d")
def step_from_root(chain, target, joint):
    for i in range(joint + 1):
        turn_toward(chain, target, i)


@named("ccd_step_2d")
def step_ignores_joint(chain, target, joint):
    for i in range(chain.n_joints - 1, -1, -1):
        turn_toward(chain, target, i)


@named("ccd_step_2d")
def step_past_root(chain, target, joint):
    turn_toward(chain, target, joint)
    step_past_root(chain, target, joint - 1)


@named("ccd_step_2d")
def step_twice(chain, target, joint):
    for i in range(joint, -1, -1):
        turn_toward(chain, target, i)
        turn_toward(chain, target, i)


@named("ccd_step_2d")
def step_positions(chain, target, joint):
    for i in range(joint, -1, -1):
        chain.rotate_around(i, angle_right(chain.effector, np.asarray(target)))


@named("ccd_step_2d")
def step_unsigned_angle(chain, target, joint):
    for i in range(joint, -1, -1):
        turn_toward(chain, target, i, angle_unsigned)


@named("ccd_step_2d")
def step_nan_angle(chain, target, joint):
    for i in range(joint, -1, -1):
        turn_toward(chain, target, i, angle_nan_for_zero)


@named("ccd_step_2d")
def step_epsilon(chain, target, joint):
    for i in range(joint, -1, -1):
        if chain.distance_to(target) < 0.1:
            return
        turn_toward(chain, target, i)


@named("ccd_step_2d")
def step_endless(chain, target, joint):
    while chain.distance_to(target) > 1e-9:
        for i in range(joint, -1, -1):
            turn_toward(chain, target, i)


@named("ccd_step_2d")
def step_stale_effector(chain, target, joint):
    effector = chain.effector  # read once, before the sweep
    for i in range(joint, -1, -1):
        q = chain.joint(i)
        chain.rotate_around(i, angle_right(effector - q, np.asarray(target) - q))


@pytest.mark.parametrize("right", [step_recursive, step_iterative, step_skips_zero_turns])
def test_right_ccd_steps_pass(right):
    report = ccd.check(right)
    assert report.passed, str(report)


@pytest.mark.parametrize("mutant, code", [
    (step_seed_slip, "root_skipped"), (step_single, "no_recursion"),
    (step_wrong_sign, "wrong_sign"), (step_from_root, "from_root"),
    (step_ignores_joint, "joint_ignored"), (step_past_root, "past_root"),
    (step_twice, "same_joint_twice"), (step_positions, "vectors_from_origin"),
    (step_nan_angle, "nan_angle"), (step_epsilon, "stopped_early"),
    (step_stale_effector, "stale_effector")])
def test_ccd_step_2d_mistakes_get_their_hint(mutant, code):
    report = ccd.check(mutant)
    assert not report.passed
    assert code in report.hint_codes, report.hint_codes


def test_a_step_with_a_wrong_angle_function_fails():
    report = ccd.check(step_unsigned_angle)
    assert not report.passed
    assert {"wrong_sign", "not_aligned"} & set(report.hint_codes)


def test_the_joint_argument_case_exists_and_catches_ignoring_it():
    report = ccd.check(step_ignores_joint)
    assert all(r.case.inputs[2] < len(r.case.inputs[0]) - 2 for r in report.failures)


def test_recursion_past_the_root_shows_the_student_line():
    result = ccd.check(step_past_root).failures[0]
    assert result.error is not None and result.error.line == "q = chain.joint(i)"
    assert result.error.line_number is not None


def test_an_endless_loop_is_stopped():
    report = ccd.check(step_endless)
    assert not report.passed
    assert "too_slow" in report.hint_codes
    assert len(report.cases) < 30 and report.notes


def test_a_step_that_never_recurses_is_told_so_on_every_case():
    report = ccd.check(step_single)
    assert report.hint_codes == ("no_recursion",)
    joint_one = next(r for r in report.failures if r.case.inputs[2] == 1)
    assert joint_one.codes == ("no_recursion",) and "q_1" in joint_one.hints[0].message


def test_the_seed_slip_keeps_its_hint_on_joint_one():
    report = ccd.check(step_seed_slip)
    assert "no_recursion" not in report.hint_codes
    joint_one = next(r for r in report.failures if r.case.inputs[2] == 1)
    assert joint_one.codes == ("root_skipped",)


def test_a_stale_effector_is_the_main_hint_and_not_blamed_on_the_right_step():
    report = ccd.check(step_stale_effector)
    assert report.main_hint.code == "stale_effector"
    assert "chain.effector" in report.main_hint.message
    assert "stale_effector" not in ccd.check(step_wrong_sign).hint_codes
