"""ccd.check on the 3D part: compute_rotation_3d and ccd_step_3d."""

import pytest
from wrong_answers import (
    rotation_degrees,
    rotation_naive,
    rotation_not_clipped,
    rotation_not_unit,
    rotation_one_value,
    rotation_opposite_any_axis,
    rotation_reversed,
    rotation_right,
    rotation_swapped,
    step_3d_ignores_joint,
    step_3d_iterative,
    step_3d_recursive,
    step_3d_reversed_axis,
    step_3d_seed_slip,
    step_3d_single,
    step_3d_stale_effector,
    step_3d_unnormalised_zero_axis,
)

import ccd


# ------------------------------------------------------------------ compute_rotation_3d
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
@pytest.mark.parametrize("right", [step_3d_recursive, step_3d_iterative])
def test_right_ccd_step_3d_passes(right):
    report = ccd.check(right)
    assert report.passed, str(report)


@pytest.mark.parametrize("mutant, code", [
    (step_3d_seed_slip, "root_skipped"), (step_3d_reversed_axis, "wrong_sign"),
    (step_3d_ignores_joint, "joint_ignored"), (step_3d_unnormalised_zero_axis, "zero_axis"),
    (step_3d_stale_effector, "stale_effector")])
def test_ccd_step_3d_mistakes_get_their_hint(mutant, code):
    report = ccd.check(mutant)
    assert not report.passed
    assert code in report.hint_codes, report.hint_codes


def test_a_planar_3d_chain_behaves_as_in_2d():
    case = next(r for r in ccd.check(step_3d_iterative).cases if "planar" in r.case.note)
    assert case.passed


def test_a_3d_step_that_never_recurses_is_told_so_on_every_case():
    assert ccd.check(step_3d_single).hint_codes == ("no_recursion",)
