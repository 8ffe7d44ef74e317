"""One mistake, one cell: a right step that calls a wrong helper keeps its points."""

from __future__ import annotations

import numpy as np
from wrong_answers import RIGHT, UNWRITTEN, notebook

from ccd import check


def test_a_right_step_with_a_wrong_angle_function_passes_and_says_what_to_fix_first():
    report = check(notebook()["ccd_step_2d"])
    assert report.passed
    assert "Fix compute_angle_2d first" in report.notes[0]
    assert not check(notebook()["compute_angle_2d"]).passed


def test_an_unwritten_angle_function_is_named_as_such():
    report = check(notebook(angle=UNWRITTEN)["ccd_step_2d"])
    assert report.passed and "is not written yet" in report.notes[0]


def test_a_wrong_step_still_fails_and_points_at_the_helper_too():
    report = check(notebook(turn="-alpha")["ccd_step_2d"])
    assert not report.passed
    assert report.notes[0].startswith("Fix compute_angle_2d first")


def test_a_wrong_step_with_a_right_helper_is_judged_as_it_is():
    report = check(notebook(angle=RIGHT, turn="-alpha")["ccd_step_2d"])
    assert not report.passed and "wrong_sign" in report.hint_codes
    assert not any("Fix" in note for note in report.notes)


def test_the_3d_step_with_a_wrong_rotation_function_passes():
    report = check(notebook()["ccd_step_3d"])
    assert report.passed and "compute_rotation_3d" in report.notes[0]


def test_the_students_own_functions_are_left_untouched():
    names = notebook()
    step = names["ccd_step_2d"]
    check(step)
    assert names["compute_angle_2d"](np.array([1.0, 0.0]), np.array([0.0, -1.0])) > 0
    assert names["ccd_step_2d"] is step
