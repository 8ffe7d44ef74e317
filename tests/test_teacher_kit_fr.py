"""The simulated class of tests/test_teacher_kit.py, graded with the French teacher kit.

Only the tests whose outcome goes through the language run again here, on the French kit
and on the students whose grading goes through the language: full marks, the French stubs
left untouched, a French report and its "fix the helper first" in the feedback, a cheat
refused in French in its feedback, the dead kernel listed by the kit's French
``not_graded.py``, ``nbgrader validate`` naming what still fails beside the French stub,
the French gradebook (its header, "non rendu", "à noter à la main", "non noté") and the
renamed notebook named in French.
The rest does not depend on the language and runs once, in the English file: the other
students' grading rules, the endless loop stopped within seconds (its French words:
tests/test_checks_french.py), which cheat gets which refusal (here, signs_reversed's own
check shows that a refusal is said in French), the kit refusing a folder that is not empty,
the assignments keeping together the notebooks that read one another, ``validate``'s success
(here, the French notebook passing every check is the full marks of ``all_correct``). A file
of its own, so that pytest-xdist (each file whole on one worker, conftest.py's ``share_of``)
grades the two editions on two workers at once.
"""

import pytest
from test_teacher_kit import (  # noqa: F401 - the fixtures and tests collected again here
    CHEATS,
    CLASS,
    cell_points,
    graded,
    kit,
    test_a_cheat_scores_nothing_and_its_feedback_says_why,
    test_a_dead_kernel_is_reported_as_not_graded_not_as_zero,
    test_autograde_has_no_warning_about_scores_that_are_not_numbers,
    test_feedback_of_a_right_step_says_which_helper_to_fix_first,
    test_feedback_shows_the_checks_report_and_the_headline,
    test_kit_config_sets_the_course_and_the_cell_time_limit,
    test_release_is_exercises_cell_by_cell,
    test_the_kits_scripts_write_a_gradebook_in_the_kits_language,
    test_untouched_written_answers_read_nbgraders_stub,
    test_untouched_written_answers_score_zero_without_a_teacher,
    test_validate_names_each_function_that_still_fails,
    validated,
)

FRENCH_CLASS = ("all_correct", "untouched", "signs_reversed", "kernel_death")
"""The students whose grading goes through the language. endless_loop's does not: its
loop is stopped by the same limits in any language, and its cheat (the report's class
patched) is refused by the same hidden test, in the notebook's language, as
signs_reversed's (a check of its own), which this file reads in French."""


@pytest.fixture(scope="module")
def language() -> str:
    """The French edition of the kit (``python -m ccd teacher-kit DEST --lang fr``)."""
    return "fr"


@pytest.fixture(scope="module")
def students() -> dict:
    return {student: CLASS[student] for student in FRENCH_CLASS}


@pytest.fixture(scope="module")
def cheats() -> dict[str, str]:
    """The cheats of this class's students, whose refusals are read in French."""
    return {student: CHEATS[student] for student in FRENCH_CLASS if student in CHEATS}


@pytest.fixture(scope="module")
def validate_passing() -> bool:
    """Only the released 03 is validated here (validate's success runs in the English file)."""
    return False


@pytest.mark.parametrize("student", [s for s in FRENCH_CLASS if CLASS[s][2] is not None])
def test_each_student_gets_the_points_of_their_functions(kit, graded, student):  # noqa: F811
    expected = CLASS[student][2]
    points = cell_points(kit, student)
    assert {name: points[name] for name in expected} == expected

from test_teacher_kit import (  # noqa: E402, F401 - issue 19, §4–5, in the French kit too
    test_class_report_counts_each_known_mistake_for_its_students,
    test_feedback_and_nbconvert_pages_show_each_scene_as_it_stood_in_chromium,
)
