"""ccd.check on the clock hand: a right answer passes, each typical mistake gets its hint."""

import re
from pathlib import Path

import numpy as np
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
    inverse_minus_pi,
    inverse_np_sign,
    inverse_reversed,
    inverse_right,
    inverse_sgn_zero_negative,
    inverse_two_pi,
    inverse_wired,
)

import ccd
from ccd.checks.clock import in_inverse_range
from ccd.course.notebooks import read_source
from ccd.messages import speaking

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"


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
    case = next(r for r in report.failures if "2:30" in r.case.note)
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


# ------------------------------------------------------------------ one rule: (-π, π]
RANGE = {"en": (r"(-\pi, \pi]", "(-π, π]", "(-pi, pi]"),
         "fr": (r"]-\pi, \pi]", "]-π, π]", "]-pi, pi]")}
"""How each edition writes the range of f⁻¹: in the notebook's maths, in a report, in code."""


def _clock_notebook(language):
    folder = NOTEBOOKS if language == "en" else NOTEBOOKS / language
    return "\n".join(cell.source for cell in read_source(folder / "01_clock_hand.py").cells)


@pytest.mark.parametrize("language", ["en", "fr"])
def test_clock_inverse_range_is_one_rule_in_the_text_the_check_and_the_report(language):
    maths, report_notation, code_notation = RANGE[language]
    text = _clock_notebook(language)
    # the text and the docstring: (-π, π] (]-π, π] in French), never the closed [-π, π]
    assert maths in text and code_notation in text
    assert not re.search(r"\[-\\pi, \\pi\]|\[-pi, pi\]", text)
    # the check: π is in, -π is not, at the one point where they are the same
    assert in_inverse_range(np.pi) and not in_inverse_range(-np.pi)
    with speaking(language):
        report = ccd.check(inverse_minus_pi)
    (only,) = report.failures
    assert only.case.inputs == (-1.0, 0.0) and only.codes == ("sgn_zero",)
    # the report's "expected" column says what the check requires
    assert report_notation in only.expected
    assert all(report_notation in result.expected for result in report.cases)


def test_pi_at_minus_one_passes_and_the_sgn_hint_says_not_minus_pi():
    assert ccd.check(inverse_right).passed  # acos(-1)·sgn(0) = π
    hint = ccd.check(inverse_minus_pi).main_hint.message
    assert "π, not -π" in hint
