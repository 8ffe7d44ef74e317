"""ccd.check on the clock hand: a right answer passes, each typical mistake gets its hint."""

import pytest
from wrong_answers import (
    forward_clockwise,
    forward_degrees,
    forward_no_return,
    forward_right,
    forward_scalar,
    forward_swapped,
    inverse_arcsin,
    inverse_arctan2,
    inverse_atan,
    inverse_degrees,
    inverse_half_circle,
    inverse_np_sign,
    inverse_reversed,
    inverse_right,
    inverse_sgn_zero_negative,
    inverse_two_pi,
    inverse_wired,
)

import ccd


def test_right_clock_forward_passes():
    report = ccd.check(forward_right)
    assert report.passed and report.status == "passed" and not report.failures


@pytest.mark.parametrize("mutant, code", [
    (forward_swapped, "cos_sin_swapped"), (forward_clockwise, "clockwise"),
    (forward_degrees, "degrees"), (forward_no_return, "returned_none"),
    (forward_scalar, "wrong_type")])
def test_clock_forward_mistakes_get_their_hint(mutant, code):
    report = ccd.check(mutant)
    assert report.status == "failed"
    assert report.hint_codes[0] == code
    assert all(result.hints for result in report.failures)


# ------------------------------------------------------------------ clock_inverse
@pytest.mark.parametrize("right", [inverse_right, inverse_arctan2])
def test_right_clock_inverse_passes(right):
    assert ccd.check(right).passed


@pytest.mark.parametrize("mutant, code", [
    (inverse_reversed, "sign_reversed"), (inverse_degrees, "degrees"),
    (inverse_half_circle, "half_circle"), (inverse_np_sign, "sgn_zero"),
    (inverse_sgn_zero_negative, "sgn_zero"), (inverse_atan, "atan_quadrant"),
    (inverse_two_pi, "out_of_range"),
    (inverse_arcsin, "arcsin_left_half")])
def test_clock_inverse_mistakes_get_their_hint(mutant, code):
    report = ccd.check(mutant)
    assert not report.passed
    assert code in report.hint_codes


def test_half_circle_fails_only_below_ox():
    report = ccd.check(inverse_half_circle)
    assert all(result.case.inputs[1] < 0 for result in report.failures)
    assert report.hint_codes == ("half_circle",)


def test_answers_wired_to_the_course_examples_fail():
    report = ccd.check(inverse_wired)
    assert not report.passed
    assert any(result.passed for result in report.cases)
    assert sum(result.case.note == "random" for result in report.failures) >= 20


def test_the_2h30_case_shows_input_expected_and_got():
    report = ccd.check(inverse_reversed)
    case = next(r for r in report.failures if "2h30" in r.case.note)
    assert case.case.inputs == (0.0, -1.0)
    assert "(0, -1)" in case.expected
    assert "π/2" in case.got  # the student's θ = +π/2


def test_an_arcsin_answer_is_named_on_the_whole_left_half_and_only_there():
    report = ccd.check(inverse_arcsin)
    assert report.hint_codes == ("arcsin_left_half",)  # (-1, 0) too: not np.sign(0)
    assert all(r.case.inputs[0] < 0 for r in report.failures)
    assert "arcsin" in report.main_hint.message


def test_np_sign_alone_still_gets_the_sgn_zero_hint_at_minus_one():
    result = next(r for r in ccd.check(inverse_np_sign).failures if r.case.inputs == (-1.0, 0.0))
    assert result.codes == ("sgn_zero",)
