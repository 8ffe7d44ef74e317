"""The simulated class of tests/test_teacher_kit.py, graded with the French teacher kit.

The same tests, collected from that module; only the edition differs, and the class: the
students whose grading goes through the language — full marks and ``nbgrader validate``'s
success, the French stubs left untouched, a French report and its "fix the helper first"
in the feedback, the endless loop stopped with a French message, the dead kernel listed by
the kit's French ``not_graded.py``. (The grading rules the other students exercise do not
depend on the language: the English kit's file grades the whole class.) A file of its own,
so that pytest-xdist (``--dist loadfile``) grades the two editions on two workers at once.
"""

import pytest
from test_teacher_kit import *  # noqa: F403 - the tests of the English kit, run again here
from test_teacher_kit import CLASS, cell_points

FRENCH_CLASS = ("all_correct", "untouched", "angle_sign", "endless_loop", "kernel_death")


@pytest.fixture(scope="module")
def language() -> str:
    """The French edition of the kit (``python -m ccd teacher-kit DEST --lang fr``)."""
    return "fr"


@pytest.fixture(scope="module")
def students() -> dict:
    return {student: CLASS[student] for student in FRENCH_CLASS}


@pytest.mark.parametrize("student", [s for s in FRENCH_CLASS if CLASS[s][2] is not None])
def test_each_student_gets_the_points_of_their_functions(kit, graded, student):
    expected = CLASS[student][2]
    points = cell_points(kit, student)
    assert {name: points[name] for name in expected} == expected
