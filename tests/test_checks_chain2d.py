"""ccd.check on the 2D chain: forward kinematics, compute_angle_2d, ccd_step_2d."""

import pytest
from wrong_answers import (
    angle_atan2,
    angle_degrees,
    angle_nan_for_zero,
    angle_nonzero_for_zero,
    angle_not_clipped,
    angle_not_normalised,
    angle_reversed,
    angle_right,
    angle_two_pi,
    angle_unsigned,
    fk_effector_only,
    fk_lengths_ignored,
    fk_list_of_points,
    fk_missing_root,
    fk_not_accumulated,
    fk_right,
    fk_shifted_root,
    fk_swapped,
    fk_transposed,
    step_endless,
    step_epsilon,
    step_from_root,
    step_ignores_joint,
    step_iterative,
    step_nan_angle,
    step_past_root,
    step_positions,
    step_recursive,
    step_seed_slip,
    step_single,
    step_skips_zero_turns,
    step_stale_effector,
    step_twice,
    step_unsigned_angle,
    step_wrong_sign,
)

import ccd


# ------------------------------------------------------------------ forward_kinematics_2d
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
    # the line of the step checked, then where inside the helper it calls it raised
    assert result.error is not None and result.error.line == "turn_toward(chain, target, joint)"
    assert result.error.within.function == "turn_toward"
    assert result.error.within.line == "q = chain.joint(i)"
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
