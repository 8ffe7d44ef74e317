"""One mistake, one cell: a right step that calls a wrong helper keeps its points."""

from __future__ import annotations

import numpy as np

from ccd import check

SOURCE = '''
def compute_angle_2d(a, b):
    {angle}

def ccd_step_2d(chain, target, joint):
    pivot = chain.joint(joint)
    alpha = compute_angle_2d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, {turn})
    if joint > 0:
        ccd_step_2d(chain, target, joint - 1)

def compute_rotation_3d(a, b):
    {rotation}

def ccd_step_3d(chain, target, joint):
    pivot = chain.joint(joint)
    axis, angle = compute_rotation_3d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, angle, axis)
    if joint > 0:
        ccd_step_3d(chain, target, joint - 1)
'''
UNSIGNED = ("return float(np.arccos(np.clip(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)), "
            "-1, 1)))")
RIGHT = ("return float(np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b)) "
         "if min(np.linalg.norm(a), np.linalg.norm(b)) > 1e-9 else 0.0")
UNWRITTEN = "raise NotImplementedError()"
NO_AXIS = "return np.cross(a, b), 0.0"


def notebook(angle=UNSIGNED, turn="alpha", rotation=NO_AXIS) -> dict:
    namespace = {"np": np}
    exec(SOURCE.format(angle=angle, turn=turn, rotation=rotation), namespace)
    return namespace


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
