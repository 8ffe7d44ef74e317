"""ccd.check as a whole: statuses, never raising, and what the reports show (HTML and text)."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from wrong_answers import (
    angle_crashes,
    angle_dot_only,
    angle_numpy_zero,
    forward_chatty,
    forward_right,
    forward_right_for_positive,
    forward_swapped,
    inverse_unwritten,
    named,
)

import ccd
from ccd.checks import CHECKS, CheckReport
from ccd.checks.render import SHOWN_FAILURES, hint_text, same_as_main
from ccd.palette import PALETTE


def test_an_unwritten_function_is_not_implemented_yet():
    report = ccd.check(inverse_unwritten)
    assert report.status == "not_implemented" and not report.passed
    assert report.cases == () and report.error.not_implemented
    assert "not implemented yet" in str(report) and "Traceback" not in str(report)
    assert "✘" not in report._repr_html_()


def test_the_not_implemented_report_is_calm_and_says_what_to_do():
    report = ccd.check(inverse_unwritten)
    for step in ("write the function in its cell", "run that cell", "run this check again"):
        assert step in report.headline
    html = report._repr_html_()
    assert "✎" in html and PALETTE.error not in html and PALETTE.calm in html  # not red


def test_an_exception_shows_the_student_line():
    report = ccd.check(angle_crashes)
    assert report.status == "failed"
    error = report.failures[0].error
    assert error.line == "ratio = float(a[0]) / 0  # a deliberate mistake"
    assert "zero_division" in report.hint_codes


def test_numpy_division_by_zero_is_not_an_exception_but_a_result():
    assert ccd.check(angle_numpy_zero).status == "failed"


def test_printed_text_is_hidden_and_noted(capsys):
    report = ccd.check(forward_chatty)
    assert report.passed
    assert capsys.readouterr().out == ""
    assert any("printed" in note for note in report.notes)


@pytest.mark.parametrize("value, status", [
    (42, "not_callable"), ("clock_inverse", "not_callable"), (None, "not_callable")])
def test_a_non_callable_gets_a_clear_message(value, status):
    report = ccd.check(value)
    assert report.status == status and not report.passed
    assert "check(" in report.message and "ccd.check" not in report.message


def test_passing_the_name_as_a_string_says_to_drop_the_quotes():
    assert "without quotes" in ccd.check("clock_inverse").message


def test_an_unknown_name_lists_the_names_that_can_be_checked():
    def my_angle(a, b):
        return 0.0

    report = ccd.check(my_angle)
    assert report.status == "unknown_function"
    assert all(name in report.message for name in CHECKS)
    assert "my_angle" in report.message
    assert ccd.check(lambda x: x).status == "unknown_function"


def test_every_contract_function_has_a_check():
    assert set(CHECKS) == {"clock_forward", "clock_inverse", "forward_kinematics_2d",
                           "compute_angle_2d", "ccd_step_2d", "compute_rotation_3d",
                           "ccd_step_3d", "ccd_step_2d_limited"}


def test_the_html_report_of_a_failure_shows_crosses_and_the_hint():
    report = ccd.check(forward_swapped)
    html = report._repr_html_()
    assert "✘" in html and report.main_hint.message.split(":")[0] in html
    assert "cos_sin_swapped" not in html  # the hint's words, never its code
    assert html.count("<tr>") == 1 + 5  # the header and the first failures only
    assert "more failing cases" in html and html.count("<details") == 1  # the rest, folded


def test_a_row_points_to_most_likely_only_when_it_is_that_very_hint():
    report = ccd.check(angle_dot_only)
    main, shown = report.main_hint, report.failures[:SHOWN_FAILURES]
    assert main.code == "not_normalised"
    assert any(main not in r.hints for r in shown)  # a row with another hint is shown
    for result in shown:
        texts = [hint_text(h, main) for h in result.hints]
        assert (same_as_main() in texts) == (main in result.hints)
        assert all(text == h.message for h, text in zip(result.hints, texts, strict=True)
                   if h != main)
    assert "Most likely" in same_as_main()


def test_the_html_table_wraps_long_inputs_in_fixed_columns():
    html = ccd.check(angle_dot_only)._repr_html_()
    assert "table-layout:fixed" in html and "<colgroup>" in html
    assert "overflow-wrap:anywhere" in html


def test_the_text_report_of_a_failure_shows_crosses_and_the_hint():
    text = str(ccd.check(forward_swapped))
    assert text.startswith("✘") and "cos_sin_swapped" not in text
    assert "x and y are swapped" in text
    assert "expected:" in text and "got:" in text


def test_a_passing_report_is_short_and_folds_its_cases():
    report = ccd.check(forward_right)
    html = report._repr_html_()
    assert "✔" in html and "✘" not in html and "<details" in html
    assert str(report).count("\n") == 0
    assert bool(report) and repr(report) == str(report)


def test_a_mixed_report_folds_passing_cases():
    report = ccd.check(forward_right_for_positive)
    assert report.failures and any(r.passed for r in report.cases)
    assert "<details" in report._repr_html_() and "other cases passed" in str(report)


def test_checks_are_fast():
    import time

    start = time.perf_counter()
    for name in CHECKS:
        ccd.check(named(name)(lambda *args: None))
    assert time.perf_counter() - start < 2.0


def test_checks_are_repeatable():
    first, second = ccd.check(forward_swapped), ccd.check(forward_swapped)
    assert [r.case for r in first.cases] == [r.case for r in second.cases]


GARBAGE = st.one_of(
    st.none(), st.booleans(), st.integers(), st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=5), st.complex_numbers(),
    st.lists(st.floats(allow_nan=True), max_size=7),
    st.tuples(st.floats(allow_nan=True), st.floats(allow_nan=True)),
    st.tuples(st.lists(st.floats(-10, 10), max_size=4), st.floats(allow_nan=True)),
    st.builds(lambda n, m: np.full((n, m), 0.5), st.integers(0, 7), st.integers(0, 4)),
    st.builds(object), st.dictionaries(st.text(max_size=2), st.integers(), max_size=2))


@settings(max_examples=60, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(sorted(CHECKS)), value=GARBAGE,
       exception=st.sampled_from([None, ValueError, TypeError, IndexError, ZeroDivisionError,
                                  RecursionError, KeyError, AttributeError]))
def test_check_never_raises_on_garbage(name, value, exception):
    def garbage(*args):
        if exception is not None:
            raise exception("garbage")
        return value

    report = ccd.check(named(name)(garbage))
    assert isinstance(report, CheckReport)
    assert report.status in ("passed", "failed"), report.message
    str(report), report._repr_html_()


@settings(max_examples=40)
@given(name=st.sampled_from(["ccd_step_2d", "ccd_step_3d"]),
       joints=st.lists(st.integers(-2, 6), max_size=6),
       angles=st.lists(st.one_of(st.floats(allow_nan=True), st.none()), min_size=1, max_size=3))
def test_steps_never_raise_whatever_they_do_to_the_chain(name, joints, angles):
    def wild_step(chain, target, joint):
        for k, i in enumerate(joints):
            axis = None if name == "ccd_step_2d" else (0.0, 0.0, 1.0)
            chain.rotate_around(i, angles[k % len(angles)], axis)

    report = ccd.check(named(name)(wild_step))
    assert report.status in ("passed", "failed"), report.message
