"""``python -m ccd class-report``: what the class got wrong, read from the checks' records of
small graded notebooks made here (the simulated class of tests/test_teacher_kit.py is
read at its end)."""

from __future__ import annotations

import nbformat
import pytest
from matplotlib.image import imread

from ccd.checks.record import RECORD_MIME
from ccd.course.__main__ import main
from ccd.course.class_report import (
    NO_RECORD,
    NOT_WRITTEN,
    Graded,
    chart_rows,
    class_report,
    graded_notebooks,
    report_text,
)
from ccd.messages import speaking

UNSIGNED = "Your angle is never negative: acos gives its size, not its sign."
DEGREES = "Your angle is in degrees: the course uses radians."


def record(function, mistake=None, words=None, status=None):
    passed = status is None and mistake is None
    return {"function": function, "status": status or ("passed" if passed else "failed"),
            "passed": passed, "mistake": mistake, "words": words}


def check_cell(function, shown: dict | None):
    """A graded check cell whose output holds `shown` (None: the cell raised first)."""
    if shown is None:
        output = nbformat.v4.new_output("error", ename="NameError",
                                        evalue=f"name '{function}' is not defined", traceback=[])
    else:
        output = nbformat.v4.new_output("display_data", {"text/plain": "✘ …",
                                                         RECORD_MIME: shown})
    cell = nbformat.v4.new_code_cell(f"report = check({function}, show=True)", outputs=[output])
    cell.metadata["nbgrader"] = {"grade": True, "solution": False, "points": 2,
                                 "grade_id": f"check_{function}"}
    return cell


def graded(student, *cells):
    return Graded(student, "ccd", nbformat.v4.new_notebook(cells=list(cells)))


CLASS = [
    graded("ana", check_cell("compute_angle_2d", record("compute_angle_2d", "unsigned", UNSIGNED)),
           check_cell("ccd_step_2d", record("ccd_step_2d"))),
    graded("ben", check_cell("compute_angle_2d", record("compute_angle_2d", "unsigned", UNSIGNED)),
           check_cell("ccd_step_2d", record("ccd_step_2d", status="not_implemented"))),
    graded("cleo", check_cell("compute_angle_2d", record("compute_angle_2d", "degrees", DEGREES)),
           check_cell("ccd_step_2d", None)),
    graded("dan", check_cell("compute_angle_2d", record("compute_angle_2d")),
           check_cell("ccd_step_2d", record("ccd_step_2d"))),
]


def lines_of(report, function):
    return [(line.key, line.students) for line in report.functions[function].lines]


def test_each_mistake_is_counted_for_its_students_most_students_first():
    report = class_report(CLASS)
    assert report.students == ("ana", "ben", "cleo", "dan")
    assert lines_of(report, "compute_angle_2d") == [("unsigned", ("ana", "ben")),
                                                    ("degrees", ("cleo",))]
    assert report.functions["compute_angle_2d"].passed == ("dan",)


def test_an_unwritten_function_and_a_check_that_did_not_run_have_their_own_lines():
    report = class_report(CLASS)
    assert sorted(lines_of(report, "ccd_step_2d")) == [(NO_RECORD, ("cleo",)),
                                                       (NOT_WRITTEN, ("ben",))]


def test_the_mistakes_come_before_the_functions_not_written_however_many():
    unwritten = record("compute_angle_2d", status="not_implemented")
    report = class_report([graded(name, check_cell("compute_angle_2d", unwritten))
                           for name in ("eli", "fay")] + [CLASS[2]])
    assert lines_of(report, "compute_angle_2d") == [("degrees", ("cleo",)),
                                                    (NOT_WRITTEN, ("eli", "fay"))]


def test_the_text_says_the_hints_words_and_the_students_never_a_code():
    text = report_text(class_report(CLASS))
    assert "compute_angle_2d: 1 of 4 students passed its check" in text
    assert f"2 students: {UNSIGNED}\n    who: ana, ben" in text
    assert f"1 student: {DEGREES}\n    who: cleo" in text
    assert "not written yet" in text and "did not run" in text
    assert "unsigned" not in text.replace(UNSIGNED, "") and NO_RECORD not in text


def test_the_text_speaks_french(english_left):
    with speaking("fr"):
        text = report_text(class_report(CLASS))
    assert "compute_angle_2d\u202f: 1 étudiant sur 4 a réussi sa vérification" in text
    assert "2 étudiants\u202f: " in text and "qui\u202f: ana, ben" in text
    assert english_left(text.replace(UNSIGNED, "").replace(DEGREES, "")) == []


def test_the_chart_has_one_bar_per_mistake_labelled_by_its_gist():
    rows = chart_rows(class_report(CLASS))
    assert rows[:2] == [("compute_angle_2d: Your angle is never negative", 2),
                        ("compute_angle_2d: Your angle is in degrees", 1)]
    assert len(rows) == 2  # not written, did not run: in the text only


def write_class(folder, notebooks):
    for work in notebooks:
        path = folder / "autograded" / work.student / work.assignment / "03_ccd_2d.ipynb"
        path.parent.mkdir(parents=True)
        nbformat.write(work.notebook, path)


def test_the_command_reads_autograded_and_writes_the_chart(tmp_path, capsys):
    write_class(tmp_path, CLASS)
    assert [g.student for g in graded_notebooks(tmp_path)] == ["ana", "ben", "cleo", "dan"]
    assert main(["class-report", str(tmp_path), "--lang", "fr"]) == 0
    out = capsys.readouterr().out
    assert "Les erreurs de la classe\u202f: 4 étudiants notés" in out
    chart = tmp_path / "class_report.png"
    assert f"graphique écrit\u202f: {chart}" in out
    height, width, _ = imread(chart).shape
    assert width == 900 and height > 200


def test_a_course_not_yet_autograded_is_a_one_line_error(tmp_path, capsys):
    assert main(["class-report", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "run `nbgrader autograde` first" in err


@pytest.mark.parametrize("language", ["en", "fr"])
def test_a_class_without_mistakes_still_gets_a_chart(tmp_path, language):
    from ccd.course.class_report import draw_chart

    with speaking(language):
        path = draw_chart(class_report([CLASS[3]]), tmp_path / "chart.png")
    assert imread(path).shape[1] == 900
