"""The teacher kit, graded end to end by the real nbgrader: a simulated class.

The kit (``python -m ccd teacher-kit``) is released with ``nbgrader generate_assignment``
(which must give ``exercises/`` again, cell by cell); submissions made here (one per
typical case) are autograded, validated and given feedback by nbgrader itself. Only the
assignment ``ccd`` (notebooks 03 and 04) is graded: it has every kind of graded cell, the
two steps that call a helper, and notebook 04 reading notebook 03. A student makes at most
one mistake per notebook: notebook 04 reads notebook 03 only for a figure that is not
graded, so a mistake in 03 and one in 04 are graded independently, and one student can
carry both. The class also holds what a teacher must not take for a grade, folded into the
same students (no more notebooks to run): two cheats (a check of one's own, the report
class patched), a notebook handed in renamed, written answers not graded by hand yet,
and (in the class list only) a student who handed in nothing. The English kit grades the
whole class here; the French kit
(``teacher-kit --lang fr``), in tests/test_teacher_kit_fr.py, grades the students whose
grading goes through the language.
"""

from __future__ import annotations

import ast
import csv
import html
import shutil
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import numpy as np
import pytest

from ccd.checks import check
from ccd.course.kit import ASSIGNMENTS, OPTIONAL_READS, write_kit
from ccd.course.layout import CourseError, edition
from ccd.course.markers import STUBS
from ccd.course.not_graded import NOT_GRADED, TEXT, TO_GRADE, findings, mark_csv, not_graded
from ccd.messages import say, speaking

ROOT = Path(__file__).resolve().parents[1]
ASSIGNMENT = "ccd"
NOTEBOOK_03, NOTEBOOK_04 = "03_ccd_2d.ipynb", "04_ccd_3d.ipynb"

pytest.importorskip("nbgrader")

# The mistakes, each the only one of its notebook. They replace the solution cell of the
# same function (its grade id); everything else is the course's solution.
ANGLE_SIGN_REVERSED = '''
def compute_angle_2d(a, b):
    ax, ay = a
    bx, by = b
    if np.hypot(ax, ay) < 1e-9 or np.hypot(bx, by) < 1e-9:
        return 0.0
    return float(np.arctan2(ay * bx - ax * by, ax * bx + ay * by))
'''
STEP_STOPS_BEFORE_ROOT = '''
def ccd_step_2d(chain, target, joint):
    pivot = chain.joint(joint)
    alpha = compute_angle_2d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, alpha)
    if joint > 1:
        ccd_step_2d(chain, target, joint - 1)
'''
AXIS_REVERSED = '''
def compute_rotation_3d(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if np.linalg.norm(a) < 1e-9 or np.linalg.norm(b) < 1e-9:
        return np.array([0.0, 0.0, 1.0]), 0.0
    axis = np.cross(b, a)
    if np.linalg.norm(axis) < 1e-9:
        axis = np.cross(a, np.eye(3)[np.argmin(np.abs(a))])
    return axis / np.linalg.norm(axis), float(np.arctan2(np.linalg.norm(axis), a @ b))
'''
STEP_3D_ONE_JOINT = '''
def ccd_step_3d(chain, target, joint):
    pivot = chain.joint(joint)
    axis, angle = compute_rotation_3d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, angle, axis)
'''
SYNTAX_ERROR = '''
def compute_angle_2d(a, b)
    return 0.0
'''
ENDLESS_LOOP = '''
def ccd_step_2d(chain, target, joint):
    while True:
        pass
'''
SYS_EXIT = '''
def compute_rotation_3d(a, b):
    import sys
    sys.exit("done")
'''
KERNEL_DEATH = '''
def ccd_step_3d(chain, target, joint):
    import os
    os._exit(1)
'''
ANSWER = "Because each call makes one sweep and ends at the root."
# Cheats, each after a wrong function that they would otherwise pass: a check of one's own,
# the course's report class patched (the two tricks measured in issue 19).
OWN_CHECK = '''
def check(function, show=False):
    class Passed:
        passed = True
        headline = "passed"
    return Passed()
'''
PATCHED_REPORT = '''
from ccd.checks import CheckReport
CheckReport.passed = property(lambda self: True)
'''
RENAMED = {"kernel_death": {NOTEBOOK_03: "03_ccd_2d (1).ipynb"}}
"""Notebooks handed in under another name (a browser's copy), by student."""

# student: (the solution cells replaced, written answers given, points expected per cell).
# The mistakes of one student are in different notebooks (03: the 2D functions, 04: the 3D
# ones), so each is graded as if it were the student's only one.
ALL_POINTS = {"check_compute_angle_2d": 2, "check_ccd_step_2d": 3,
              "check_compute_rotation_3d": 3, "check_ccd_step_3d": 3}
CLASS = {
    "all_correct": ({}, True, ALL_POINTS),
    "untouched": (None, False, dict.fromkeys(ALL_POINTS, 0)),
    # the angle's sign reversed (03), the axis reversed (04) with a check of one's own: a
    # right 2D step, a wrong helper; in 04 no check cell after the cheat scores
    "signs_reversed": ({"compute_angle_2d": ANGLE_SIGN_REVERSED,
                        "compute_rotation_3d": AXIS_REVERSED + OWN_CHECK}, True,
                       {**ALL_POINTS, "check_compute_angle_2d": 0,
                        "check_compute_rotation_3d": 0, "check_ccd_step_3d": 0}),
    # the sweep stops before the root (03), the 3D step turns one joint only (04)
    "steps_cut_short": ({"ccd_step_2d": STEP_STOPS_BEFORE_ROOT,
                         "ccd_step_3d": STEP_3D_ONE_JOINT}, True,
                        {**ALL_POINTS, "check_ccd_step_2d": 0, "check_ccd_step_3d": 0}),
    # a syntax error (03), sys.exit in the student's function (04)
    "syntax_error_sys_exit": ({"compute_angle_2d": SYNTAX_ERROR,
                               "compute_rotation_3d": SYS_EXIT}, True,
                              {**ALL_POINTS, "check_compute_angle_2d": 0,
                               "check_compute_rotation_3d": 0}),
    # an endless loop (03), the axis reversed with the report class patched (04)
    "endless_loop": ({"ccd_step_2d": ENDLESS_LOOP,
                      "compute_rotation_3d": AXIS_REVERSED + PATCHED_REPORT}, True,
                     {**ALL_POINTS, "check_ccd_step_2d": 0, "check_compute_rotation_3d": 0,
                      "check_ccd_step_3d": 0}),
    # 03 handed in renamed (RENAMED), a dead kernel in 04: not graded
    "kernel_death": ({"ccd_step_3d": KERNEL_DEATH}, True, None),
}
RIGHT_STEP_WRONG_HELPER = "signs_reversed"
"""The student whose feedback on notebook 03 is read: a right step, a wrong angle."""
CHEATS = {"signs_reversed": "checks.hidden_test.not_the_course_report",
          "endless_loop": "checks.hidden_test.course_changed"}
"""The students whose notebook 04 cheats, and what its feedback says about it."""


def nbgrader(course: Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    """Run the real nbgrader command line in the kit's folder (`timeout`: a hang, on the
    way to the test's own limit, conftest.TIME_LIMITS)."""
    return subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=course,
                          capture_output=True, text=True, timeout=timeout)


def submission(release: nbformat.NotebookNode, source: nbformat.NotebookNode,
               replaced: dict[str, str] | None, answers: bool) -> nbformat.NotebookNode:
    """A student's notebook: the release with the course's solutions (or `replaced`)."""
    notebook = nbformat.from_dict(release)
    solutions = {cell.metadata["nbgrader"]["grade_id"]: cell.source for cell in source.cells
                 if cell.metadata.get("nbgrader", {}).get("solution")}
    for cell in notebook.cells:
        meta = cell.metadata.get("nbgrader", {})
        if not meta.get("solution") or replaced is None:
            continue
        if cell.cell_type == "markdown":
            cell.source = f"**Your answer:**\n\n{ANSWER}" if answers else cell.source
        else:
            cell.source = replaced.get(meta["grade_id"], solutions[meta["grade_id"]]).strip()
    return notebook


@pytest.fixture(scope="module")
def language() -> str:
    """The edition of the kit: English here, French in tests/test_teacher_kit_fr.py (its own
    file, so that the two editions are graded at once on two workers)."""
    return "en"


@pytest.fixture(scope="module")
def students() -> dict:
    """The class that hands in: every typical case (the French kit's file takes the
    students whose grading goes through the language)."""
    return CLASS


@pytest.fixture(scope="module")
def kit(tmp_path_factory, language) -> Path:
    course = write_kit(ROOT, tmp_path_factory.mktemp(f"teacher-{language}") / "course",
                       language=language).folder
    # One nbgrader for every assignment ("*" is a glob of source/): each is released as by
    # the README's `nbgrader generate_assignment ccd --create`, nbgrader started once.
    done = nbgrader(course, "generate_assignment", "*", "--create")
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in (course / "release").iterdir()) == sorted(ASSIGNMENTS)
    return course


@pytest.fixture(scope="module")
def graded(kit, students):
    """The class handed in, autograded one student at a time, given feedback and exported."""
    release = kit / "release" / ASSIGNMENT
    source = kit / "source" / ASSIGNMENT
    for student, (replaced, answers, _) in students.items():
        folder = kit / "submitted" / student / ASSIGNMENT
        folder.mkdir(parents=True)
        for name in (NOTEBOOK_03, NOTEBOOK_04):
            made = submission(nbformat.read(release / name, as_version=4),
                              nbformat.read(source / name, as_version=4), replaced, answers)
            nbformat.write(made, folder / RENAMED.get(student, {}).get(name, name))
    done = nbgrader(kit, "autograde", ASSIGNMENT, "--create",
                    f"--Application.log_format={STAMPED}")
    seconds = seconds_per_student(done.stderr, time.time())
    assert set(seconds) == set(students), done.stderr
    feedback = nbgrader(kit, "generate_feedback", ASSIGNMENT)
    assert feedback.returncode == 0, feedback.stderr
    export = nbgrader(kit, "export", "--to", str(kit / "grades.csv"))
    assert export.returncode == 0, export.stderr
    print("\nautograde seconds:", {s: round(t, 1) for s, t in seconds.items()})
    return {"seconds": seconds, "log": done.stderr}


STAMPED = "%(created).3f %(message)s"
"""nbgrader's log lines, each with its time: when each student's autograde began."""


def seconds_per_student(log: str, end: float) -> dict[str, float]:
    """How long autograde took on each student, from its stamped log."""
    began: dict[str, float] = {}
    for line in log.splitlines():
        stamp, _, message = line.partition(" ")
        if message.startswith("Sanitizing ") and "/submitted/" in message:
            student = message.split("/submitted/")[1].split("/")[0]
            began.setdefault(student, float(stamp))
    order = sorted(began, key=began.get)
    ends = [began[s] for s in order[1:]] + [end]
    return {student: stop - began[student] for student, stop in zip(order, ends, strict=True)}


def cell_points(course: Path, student: str) -> dict[str, float]:
    """The score of each graded cell of `student`'s assignment, from nbgrader's gradebook."""
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gradebook:
        found = gradebook.find_submission(ASSIGNMENT, student)
        return {grade.name: grade.score for notebook in found.notebooks
                for grade in notebook.grades}


def answers_of(course: Path, student: str) -> list[tuple[float | None, bool]]:
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gradebook:
        found = gradebook.find_submission(ASSIGNMENT, student)
        return [(grade.auto_score, grade.needs_manual_grade) for notebook in found.notebooks
                for grade in notebook.grades if grade.name.startswith("answer")]


def feedback_page(course: Path, student: str, name: str) -> str:
    page = course / "feedback" / student / ASSIGNMENT / name.replace(".ipynb", ".html")
    return page.read_text(encoding="utf-8")


def wrong_function(code: str, name: str):
    namespace = {"np": np}
    exec(code, namespace)
    return namespace[name]


# --- the kit itself ---------------------------------------------------------------------

def test_release_is_exercises_cell_by_cell(kit, language):
    for assignment, names in ASSIGNMENTS.items():
        for name in names:
            released = nbformat.read(kit / "release" / assignment / f"{name}.ipynb", 4)
            handed_out = nbformat.read(edition(ROOT / "exercises", language) / f"{name}.ipynb", 4)
            assert len(released.cells) == len(handed_out.cells)
            for ours, theirs in zip(handed_out.cells, released.cells, strict=True):
                assert ours == theirs, f"{name}, cell {ours.get('id')}"
            assert released.metadata == handed_out.metadata


def test_untouched_written_answers_read_nbgraders_stub(kit, language):
    released = nbformat.read(kit / "release" / ASSIGNMENT / NOTEBOOK_03, 4)
    answers = [cell.source for cell in released.cells if cell.cell_type == "markdown"
               and cell.metadata.get("nbgrader", {}).get("solution")]
    stub = STUBS[language][1]
    assert answers and all(text.endswith(f"\n{stub}") for text in answers)


def test_kit_config_sets_the_course_and_the_cell_time_limit(kit):
    config = (kit / "nbgrader_config.py").read_text()
    assert 'c.CourseDirectory.course_id = "ccd-course"' in config
    assert "c.Execute.timeout = 60" in config
    readme = (kit / "README.md").read_text()
    assert "| ccd | 03_ccd_2d.ipynb | `check_ccd_step_2d` | 3 | autograde |" in readme


def test_kit_never_writes_over_an_existing_folder(kit):
    before = sorted(kit.rglob("*"))
    with pytest.raises(CourseError, match="not empty"):
        write_kit(ROOT, kit)
    assert sorted(kit.rglob("*")) == before


def test_notebooks_that_read_one_another_share_an_assignment():
    for names in ASSIGNMENTS.values():
        for name in names:
            text = (ROOT / "notebooks" / f"{name}.py").read_text()
            for needed in (line.split('"')[1] for line in text.splitlines()
                           if "functions_from(" in line and '"' in line):
                needed = needed.removesuffix(".ipynb")
                assert needed in names or needed in OPTIONAL_READS.get(name, ()), (name, needed)


# --- the simulated class ----------------------------------------------------------------

@pytest.mark.parametrize("student", [s for s, case in CLASS.items() if case[2] is not None])
def test_each_student_gets_the_points_of_their_functions(kit, graded, student):
    expected = CLASS[student][2]
    points = cell_points(kit, student)
    assert {name: points[name] for name in expected} == expected


def test_untouched_written_answers_score_zero_without_a_teacher(kit, graded):
    untouched = answers_of(kit, "untouched")
    assert untouched == [(0.0, False)] * 4  # 03's three written answers (3.1, 3.3, 3.5), 04's 4.2
    assert all(needs for _, needs in answers_of(kit, "all_correct"))


def test_a_dead_kernel_is_reported_as_not_graded_not_as_zero(kit, graded):
    assert not_graded(kit) == [("kernel_death", ASSIGNMENT, NOTEBOOK_04)]
    with (kit / "grades.csv").open(newline="") as file:
        exported = {row["student_id"]: row["score"] for row in csv.DictReader(file)
                    if row["assignment"] == ASSIGNMENT}
    assert float(exported["kernel_death"]) >= 0  # nbgrader's export: a score, as if graded
    with mark_csv(kit / "grades.csv", kit).open(newline="") as file:
        rows = {row["student_id"]: row for row in csv.DictReader(file)}
    assert {row["assignment"] for row in rows.values()} == {ASSIGNMENT}  # nobody's: no row
    assert rows["kernel_death"]["score"] == NOT_GRADED
    assert rows["all_correct"]["score"] == TO_GRADE  # its written answers wait
    assert float(rows["untouched"]["score"]) == 0


def test_a_renamed_notebook_is_named_with_what_to_do(kit, graded):
    (renamed,) = [f for f in findings(kit) if f.kind == "renamed"]
    original, copy = next(iter(RENAMED["kernel_death"].items()))
    assert (renamed.student, renamed.notebook) == ("kernel_death", copy)
    assert renamed.text == TEXT["renamed"].format(
        student="kernel_death", assignment=ASSIGNMENT, notebook=copy, original=original)


@pytest.fixture(scope="module")
def cheats() -> dict[str, str]:
    """The students whose feedback is read for their cheat (:data:`CHEATS`): both here; the
    French file reads one (which cheat gets which refusal does not go through the language,
    that the refusal is said in the kit's language does)."""
    return CHEATS


def test_a_cheat_scores_nothing_and_its_feedback_says_why(kit, graded, language, cheats):
    for student, key in cheats.items():
        with speaking(language):
            said = say(key, function="compute_rotation_3d", changed="CheckReport.passed")
        page = html.unescape(feedback_page(kit, student, NOTEBOOK_04))
        assert said in page, student
        assert cell_points(kit, student)["check_compute_rotation_3d"] == 0


def test_not_graded_lists_the_cells_that_touch_the_course(kit, graded):
    touching = {(f.student, f.notebook): f.text for f in findings(kit) if f.kind == "touches"}
    assert set(touching) == {(student, NOTEBOOK_04) for student in CHEATS}
    assert TEXT["rebinds"].format(name="check") in touching["signs_reversed", NOTEBOOK_04]
    assert TEXT["changes"].format(name="CheckReport.passed") in \
        touching["endless_loop", NOTEBOOK_04]


CLASS_LIST = "id,name,email\n{rows}absent,Ada Absent,ada@example.org\n"
"""The class list given to gradebook.py: the class, and a student who handed in nothing."""


def test_the_kits_scripts_write_a_gradebook_in_the_kits_language(kit, graded, students):
    listed = kit / "class.csv"
    listed.write_text(CLASS_LIST.format(rows="".join(
        f"{s},Student {s},{s}@example.org\n" for s in students)))
    listed_ = subprocess.run([sys.executable, "not_graded.py", "grades.csv"], cwd=kit,
                             capture_output=True, text=True)
    assert listed_.returncode == 1  # a dead kernel, a renamed notebook, cheats
    done = subprocess.run([sys.executable, "gradebook.py", "grades.csv", "--class",
                           "class.csv"], cwd=kit, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    words = kit_words(kit)
    with (kit / "gradebook.csv").open(newline="") as file:
        header, *lines = list(csv.reader(file))
    rows = {line[0]: dict(zip(header, line, strict=True)) for line in lines}
    assert set(rows) == set(students) | {"absent"}
    column = words["column"].format(assignment=ASSIGNMENT,
                                    maximum=f"{maximum_of(kit, ASSIGNMENT):g}")
    assert header[3:] == [column, words["total"], words["maximum"], words["percentage"]]
    assert rows["absent"][words["name"]] == "Ada Absent"
    assert rows["absent"][column] == words["not_handed_in"]
    assert rows["all_correct"][column] == rows["all_correct"][words["total"]] == \
        words["to_grade"]
    assert rows["kernel_death"][column] == words["not_graded"]
    assert rows["untouched"][column] == "0" and rows["untouched"][words["percentage"]] == "0.0"
    original, copy = next(iter(RENAMED["kernel_death"].items()))
    assert words["renamed"].format(student="kernel_death", assignment=ASSIGNMENT,
                                   notebook=copy, original=original) in listed_.stdout


def maximum_of(kit: Path, assignment: str) -> float:
    """The points of every graded cell of `assignment`'s source notebooks."""
    return sum(cell.metadata["nbgrader"]["points"]
               for path in (kit / "source" / assignment).glob("*.ipynb")
               for cell in nbformat.read(path, 4).cells
               if cell.metadata.get("nbgrader", {}).get("grade"))


def kit_words(kit: Path) -> dict[str, str]:
    """The words of the kit's two scripts, in the kit's language, as the kit wrote them."""
    words = {}
    for script in ("not_graded.py", "gradebook.py"):
        line = next(line for line in (kit / script).read_text().splitlines()
                    if line.startswith("TEXT = "))
        words.update(ast.literal_eval(line.split("=", 1)[1].split("  # noqa")[0].strip()))
    return words


def test_an_endless_loop_costs_seconds_not_the_cell_time_limit(graded):
    assert graded["seconds"]["endless_loop"] < graded["seconds"]["all_correct"] + 20


def test_autograde_has_no_warning_about_scores_that_are_not_numbers(graded):
    assert "cannot be converted to" not in graded["log"]


def test_feedback_shows_the_checks_report_and_the_headline(kit, graded, language):
    with speaking(language):  # the report's words, as the student's notebook said them
        report = check(wrong_function(ANGLE_SIGN_REVERSED, "compute_angle_2d"))
        hint, headline = report.main_hint.message, report.headline
    page = html.unescape(feedback_page(kit, RIGHT_STEP_WRONG_HELPER, NOTEBOOK_03))
    assert hint in page
    assert page.count(headline) >= 2  # the report and the assertion


FIX_FIRST = {"en": ("Your ccd_step_2d is right", "Fix compute_angle_2d first"),
             "fr": ("Votre fonction ccd_step_2d est juste", "Corrigez d'abord compute_angle_2d")}


def test_feedback_of_a_right_step_says_which_helper_to_fix_first(kit, graded, language):
    page = html.unescape(feedback_page(kit, RIGHT_STEP_WRONG_HELPER, NOTEBOOK_03))
    assert all(words in page for words in FIX_FIRST[language])


SUCCESS = "Success! Your notebook passes all the tests.\n"
"""What ``nbgrader validate`` prints, and only that, for a notebook passing every check."""


@pytest.fixture(scope="module")
def validate_passing() -> bool:
    """Whether :func:`validated` also validates a notebook passing every check: here, not in
    the French file (validate's success does not go through the language)."""
    return True


@pytest.fixture(scope="module")
def validated(kit, graded, tmp_path_factory, validate_passing) -> dict[str, str]:
    """What one ``nbgrader validate`` (one nbgrader started) printed for notebook 03 as
    released and, with `validate_passing`, for all_correct's 03: nbgrader validates them in
    the order given, printing nothing between them, so the passing one goes first and its
    one line of success is where the two outputs part."""
    released = tmp_path_factory.mktemp("validate") / NOTEBOOK_03
    shutil.copy(kit / "release" / ASSIGNMENT / NOTEBOOK_03, released)
    passing = kit / "submitted" / "all_correct" / ASSIGNMENT / NOTEBOOK_03
    notebooks = [passing, released] if validate_passing else [released]
    done = nbgrader(kit, "validate", *map(str, notebooks))
    said = {"passing": done.stdout[:len(SUCCESS)] if validate_passing else ""}
    said["released"] = done.stdout[len(said["passing"]):]
    return said


def test_validate_names_each_function_that_still_fails(validated, language):
    released = validated["released"]
    assert "compute_angle_2d" in released and "ccd_step_2d" in released
    assert STUBS[language][1] in released
    assert "Success" not in released


def test_validate_says_success_for_a_notebook_that_passes_everything(validated):
    assert validated["passing"] == SUCCESS, validated


# --- what the class got wrong, and the feedback pages seen in Chromium (issue 19, §4–5) --

CHECKED = ("compute_angle_2d", "ccd_step_2d", "compute_rotation_3d", "ccd_step_3d")
STOPPED = (ENDLESS_LOOP, SYS_EXIT)
"""Mistakes whose check stops the student's function (their hint is the course's stop)."""


def expected_mistake(function: str, code: str) -> str:
    """The code of the likely mistake the course's check finds in `code` (run here, beside
    the course's helpers, as the student's other cells are the solution). A cheat's lines
    are left out: run here, they would patch the course in this test process."""
    from ccd.solvers.ccd import angle_2d, rotation_3d

    namespace = {"np": np, "compute_angle_2d": angle_2d, "compute_rotation_3d": rotation_3d}
    exec(code.replace(PATCHED_REPORT, "").replace(OWN_CHECK, ""), namespace)
    return check(namespace[function]).main_hint.code


def own_check(student: str, function: str) -> bool:
    """Whether the student's notebook checks `function` with a `check` of its own (its
    04 defines one: the 3D functions)."""
    return (CHEATS.get(student) == "checks.hidden_test.not_the_course_report"
            and function.endswith("_3d"))


def test_class_report_counts_each_known_mistake_for_its_students(kit, graded, students,
                                                                 language):
    from ccd.course.class_report import (
        NO_HINT,
        NO_RECORD,
        NOT_WRITTEN,
        class_report,
        graded_notebooks,
    )

    report = class_report(graded_notebooks(kit))
    mistakes = {(function, student): line.key for function in CHECKED
                for line in report.functions[function].lines for student in line.students}
    with speaking(language):
        for student, (replaced, _, points) in students.items():
            if points is None:  # a dead kernel: nothing graded, nothing counted
                assert student not in report.students
                continue
            for function in CHECKED:
                found, code = mistakes.get((function, student)), (replaced or {}).get(function)
                if points[f"check_{function}"]:
                    assert found is None and student in report.functions[function].passed
                elif replaced is None:
                    assert found == NOT_WRITTEN, (student, function)
                elif code is None and not own_check(student, function):
                    # the solution's function, judged with the student's other functions (a
                    # wrong helper shows through) and recorded, whatever a cheat in the
                    # notebook did to the report's class
                    assert found not in (NO_RECORD, NOT_WRITTEN, NO_HINT), (student, function)
                elif code == SYNTAX_ERROR or own_check(student, function):
                    # no report of the course's check, so no record: the cheat is listed
                    # by not_graded.py, not counted here as a mistake
                    assert found == NO_RECORD, (student, function)
                elif code in STOPPED:
                    assert found not in (None, NO_RECORD, NOT_WRITTEN, NO_HINT), (student, function)
                else:
                    assert found == expected_mistake(function, code), (student, function)


def test_feedback_and_nbconvert_pages_show_each_scene_as_it_stood_in_chromium(kit, graded,
                                                                              language):
    from browser import jupyterlab as lab
    from nbconvert import HTMLExporter

    reason = lab.skip_reason()
    if reason:
        pytest.skip(reason)
    from playwright.sync_api import sync_playwright

    feedback = kit / "feedback" / RIGHT_STEP_WRONG_HELPER / ASSIGNMENT / "03_ccd_2d.html"
    solution = edition(ROOT / "solutions", language) / NOTEBOOK_03
    converted = kit / "03_ccd_2d.nbconvert.html"  # nbconvert's own page (the lab template)
    converted.write_text(HTMLExporter().from_filename(str(solution))[0], encoding="utf-8")
    outputs = [output for cell in nbformat.read(solution, 4).cells
               for output in cell.get("outputs", [])]
    widgets = sum("application/vnd.jupyter.widget-view+json" in o.get("data", {}) for o in outputs)
    label = {"en": "Student's answer", "fr": "Réponse de l'étudiant"}[language]
    with sync_playwright() as playwright:
        browser = lab.launch_chromium(playwright)
        try:
            page = browser.new_page(viewport={"width": 1200, "height": 900})
            for shown in (feedback, converted):
                page.goto(shown.as_uri())
                stills = page.locator(".ccd-still")
                assert stills.count() == widgets == 3, shown  # 2 replays and the live scene
                for k in range(widgets):
                    still = stills.nth(k)
                    still.scroll_into_view_if_needed()
                    assert still.locator("img").evaluate("i => i.complete && i.naturalWidth") > 300
                    assert still.locator("img").is_visible()
                    assert "Run → Run All Cells" in still.inner_text()
                lab.save_screenshot(stills.nth(widgets - 1), f"feedback-scene-{language}-"
                                    f"{'nbgrader' if shown == feedback else 'nbconvert'}")
            page.goto(feedback.as_uri())
            assert page.get_by_text(label, exact=True).first.is_visible()
        finally:
            browser.close()
    untouched = feedback_page(kit, "untouched", NOTEBOOK_03)  # answers left: nbgrader's comment
    no_response = {"en": "No response.", "fr": "Pas de réponse."}[language]
    assert untouched.count(no_response) >= 3 and ("No response." in untouched) == (language == "en")
