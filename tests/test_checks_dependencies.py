"""One mistake, one cell: a right step that calls a wrong helper keeps its points."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
from wrong_answers import RIGHT, UNWRITTEN, notebook

from ccd import check
from ccd.course.handout import write_handout
from ccd.messages import say, speaking

TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent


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


HANDOUT_CHECKS = """
from pathlib import Path
import ccd
from ccd import check
from wrong_answers import RIGHT, notebook
assert not Path(ccd.__file__).with_name("solvers").joinpath("ccd.py").exists()
for names in (notebook(), notebook(angle=RIGHT)):
    report = check(names["ccd_step_2d"])
    print(report.passed, list(report.notes[:1]))
"""


def test_in_the_handout_a_step_with_a_wrong_helper_is_told_to_fix_the_helper_first(tmp_path):
    """The handout has no course helper (they are answers): the step is not judged again,
    its report says which of the student's functions to fix first, and only when that
    function fails its own check."""
    handout = write_handout(ROOT, tmp_path / "course")
    done = subprocess.run([sys.executable, "-c", HANDOUT_CHECKS], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300, env={
                              **os.environ,
                              "PYTHONPATH": os.pathsep.join([str(handout.folder), str(TESTS)])})
    assert done.returncode == 0, done.stderr
    with speaking("en"):
        fix_first = say("checks.dependencies.fix_first", helper="compute_angle_2d",
                        why=say("checks.dependencies.fails", helper="compute_angle_2d"))
        note = say("checks.dependencies.check_again", fix_first=fix_first, step="ccd_step_2d")
    assert done.stdout.splitlines() == [f"False [{note!r}]", "True []"]
