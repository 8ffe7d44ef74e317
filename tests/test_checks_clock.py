"""ccd.check on the clock hand: a right answer passes, each typical mistake gets its hint."""

import math

import numpy as np
import pytest

import ccd


def named(name):
    """Give a mutant the contract's name, as the student's cell would."""
    def rename(function):
        function.__name__ = name
        return function
    return rename


# ------------------------------------------------------------------ clock_forward
@named("clock_forward")
def forward_right(theta):
    return np.array([math.cos(theta), math.sin(theta)])


@named("clock_forward")
def forward_swapped(theta):
    return np.array([np.sin(theta), np.cos(theta)])


@named("clock_forward")
def forward_clockwise(theta):
    return np.array([np.cos(theta), -np.sin(theta)])


@named("clock_forward")
def forward_degrees(theta):
    return np.array([np.cos(np.radians(theta)), np.sin(np.radians(theta))])


@named("clock_forward")
def forward_no_return(theta):
    np.array([np.cos(theta), np.sin(theta)])


@named("clock_forward")
def forward_scalar(theta):
    return np.cos(theta)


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
def sgn(y):
    return -1.0 if y < 0 else 1.0


@named("clock_inverse")
def inverse_right(x, y):
    return math.acos(x) * sgn(y)


@named("clock_inverse")
def inverse_arctan2(x, y):
    theta = math.atan2(y, x)
    return math.pi if theta == -math.pi else theta


@named("clock_inverse")
def inverse_reversed(x, y):
    return -math.acos(x) * sgn(y)


@named("clock_inverse")
def inverse_degrees(x, y):
    return math.degrees(math.acos(x) * sgn(y))


@named("clock_inverse")
def inverse_half_circle(x, y):
    return math.acos(x)


@named("clock_inverse")
def inverse_np_sign(x, y):
    return np.arccos(x) * np.sign(y)


@named("clock_inverse")
def inverse_sgn_zero_negative(x, y):
    return math.acos(x) * (1 if y > 0 else -1)


@named("clock_inverse")
def inverse_atan(x, y):
    return np.arctan(y / x)


@named("clock_inverse")
def inverse_two_pi(x, y):
    return math.atan2(y, x) % (2 * math.pi)


@named("clock_inverse")
def inverse_arcsin(x, y):
    return np.arcsin(y)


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
    known = {(0.0, -1.0): -math.pi / 2, (1.0, 0.0): 0.0, (-1.0, 0.0): math.pi,
             (0.0, 1.0): math.pi / 2}

    @named("clock_inverse")
    def wired(x, y):
        return known.get((x, y), 0.0)

    report = ccd.check(wired)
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
