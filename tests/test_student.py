import json

import numpy as np
import pytest

from ccd.chain import Chain
from ccd.messages import speaking
from ccd.offline import RUN_ALL_MENU, notice_html, notice_text
from ccd.sandbox import StudentError
from ccd.student import call_student, functions_from, try_it


def broken_step(chain, target, joint):
    chain.rotate_around(joint, float("nan"))


def unwritten_inner(x):
    raise NotImplementedError()


def calls_unwritten(x):
    return unwritten_inner(x) + 1


def test_an_exception_names_the_students_own_line_not_the_packages():
    error = call_student(broken_step, Chain.straight([1.0]), np.zeros(2), 0).error
    assert not error.not_implemented
    assert error.exception.startswith("ValueError: angle must be a finite number")
    assert error.line == 'chain.rotate_around(joint, float("nan"))'
    assert "at line" in error.summary and error.function == "broken_step"


def test_not_implemented_names_the_unwritten_function():
    error = call_student(calls_unwritten, 1).error
    assert error.not_implemented and error.function == "unwritten_inner"
    assert error.summary.startswith("unwritten_inner is not implemented yet")


def test_a_value_is_returned_untouched():
    outcome = call_student(divmod, 7, 2)
    assert outcome.ok and outcome.value == (3, 1)


def test_recursion_error_is_caught():
    def forever(n):
        return forever(n + 1)

    error = call_student(forever, 0).error
    assert error.exception.startswith("RecursionError")


def test_try_it_shows_a_status_instead_of_a_traceback():
    status = try_it(lambda: 1 / 0)
    assert "ZeroDivisionError" in repr(status) and "✘" in status._repr_html_()


def write_notebook(path, sources):
    cells = [{"cell_type": "code", "source": s, "metadata": {}, "outputs": [],
              "execution_count": None} for s in sources]
    path.write_text(json.dumps({"cells": cells, "metadata": {}, "nbformat": 4,
                                "nbformat_minor": 5}))


def test_functions_from_runs_imports_and_definitions_only(tmp_path):
    notebook = tmp_path / "other.ipynb"
    write_notebook(notebook, ["import math", "raise SystemExit('must not run')",
                              "def double(x):\n    return math.floor(2 * x)"])
    assert functions_from(str(notebook), "double")["double"](1.6) == 3


def test_functions_from_says_what_is_missing(tmp_path):
    notebook = tmp_path / "other.ipynb"
    write_notebook(notebook, ["x = 1"])
    step = functions_from(str(notebook), "ccd_step_2d")["ccd_step_2d"]
    status = try_it(step)
    assert status.calm and status.text == (
        "✎ ccd_step_2d is not written in other.ipynb yet: write it there, save that notebook, "
        "then run the cells again from the one that reads other.ipynb.")


def test_a_skeleton_read_from_another_notebook_says_which_notebook_holds_it(tmp_path):
    notebook = tmp_path / "03_ccd_2d.ipynb"
    write_notebook(notebook, ["def compute_angle_2d(a, b):\n    raise NotImplementedError()",
                              "def ccd_step_2d(chain, target, joint):\n"
                              "    return compute_angle_2d(1, 2)"])
    found = functions_from(str(notebook), "compute_angle_2d", "ccd_step_2d")
    for name, function in found.items():  # the step names the helper it calls: that one
        status = try_it(function, 1, 2) if name.startswith("compute") else try_it(function, 1, 2, 3)
        assert status.calm and status.text.startswith(
            "✎ compute_angle_2d is not written in 03_ccd_2d.ipynb yet"), status.text
    assert found["ccd_step_2d"].__name__ == "ccd_step_2d"


def test_functions_from_reports_a_broken_cell_calmly(tmp_path):
    notebook = tmp_path / "other.ipynb"
    write_notebook(notebook, ["import numpy as np", "def ccd_step_2d(chain, target, joint):\n"
                              "    return (", "def compute_angle_2d(a, b):\n    while True: pass"])
    found = functions_from(str(notebook), "ccd_step_2d", "compute_angle_2d")
    status = try_it(found["ccd_step_2d"])
    assert not status.calm and "cell 2 could not run" in status.text
    assert "SyntaxError" in status.text


def test_functions_from_a_missing_notebook_says_where_it_should_be(tmp_path):
    step = functions_from(str(tmp_path / "03_ccd_2d.ipynb"), "ccd_step_2d")["ccd_step_2d"]
    assert "03_ccd_2d.ipynb was not found next to this notebook" in try_it(step).text


@pytest.mark.parametrize("text", ["{not json", "[1, 2]", '{"cells": 3}', '{"cells": [1]}'])
def test_functions_from_a_file_that_is_not_a_notebook_says_it_could_not_be_read(tmp_path, text):
    notebook = tmp_path / "other.ipynb"
    notebook.write_text(text)
    step = functions_from(str(notebook), "ccd_step_2d")["ccd_step_2d"]
    text = try_it(step).text
    assert "other.ipynb could not be read: it is not a notebook file" in text
    assert "Error" not in text  # no class name of Python's or the course's


def test_functions_from_a_folder_in_place_of_the_notebook_says_it_could_not_be_read(tmp_path):
    (tmp_path / "other.ipynb").mkdir()
    text = try_it(functions_from(str(tmp_path / "other.ipynb"), "ccd_step_2d")["ccd_step_2d"]).text
    assert "other.ipynb could not be read (a folder, or a file you may not open)" in text


def test_an_error_in_a_function_from_another_notebook_shows_that_notebooks_line(tmp_path):
    notebook = tmp_path / "other.ipynb"
    write_notebook(notebook, ["def step(x):\n    y = 2 * x\n    return y / 0"])
    error = call_student(functions_from(str(notebook), "step")["step"], 1).error
    assert error.line == "return y / 0" and error.line_number == 3


# ------------------------------------------------------------------ the summary, in French
ERRORS = [
    StudentError("f", "not_implemented", "NotImplementedError"),
    StudentError("f", "too_slow", "TimeLimit"),
    StudentError("f", "too_slow", "TimeLimit", 3),
    StudentError("f", "too_slow", "TimeLimit", 3, "while True:"),
    StudentError("f", "raised", "ZeroDivisionError: division by zero", 2, "return 1 / 0"),
    StudentError("f", "exit", "SystemExit: 1"),
]


@pytest.mark.parametrize("error, said", list(zip(ERRORS, [
    "f n'est pas encore écrite\u202f: écrivez-la dans sa cellule, exécutez la cellule, puis "
    "réessayez.",
    "f a dépassé son temps limite et a été arrêtée (une boucle sans fin\u202f?)",
    "f a dépassé son temps limite et a été arrêtée (une boucle sans fin\u202f?) à la ligne 3",
    "f a dépassé son temps limite et a été arrêtée (une boucle sans fin\u202f?) à la ligne "
    "3\u202f: while True:",
    "f a levé ZeroDivisionError: division by zero à la ligne 2\u202f: return 1 / 0",
    "f a levé SystemExit: 1",
], strict=True)), ids=lambda e: getattr(e, "code", ""))
def test_the_summary_in_french(error, said, french, english_left):
    assert error.summary == said and english_left(said) == []


def test_try_it_speaks_french(french, english_left):
    status = try_it(unwritten_inner, 1)
    assert status.calm and status.text == (
        "✎ unwritten_inner n'est pas encore écrite\u202f: écrivez-la dans sa cellule, exécutez la "
        "cellule, puis réessayez.")
    raised = try_it(lambda: 1 / 0)
    assert not raised.calm and raised.text.startswith(
        "✘ <lambda> a levé ZeroDivisionError: division by zero à la ligne ")
    assert english_left(status.text) == english_left(raised.text) == []


def test_functions_from_speaks_french(tmp_path, french, english_left):
    missing = functions_from(str(tmp_path / "03_ccd_2d.ipynb"), "ccd_step_2d")["ccd_step_2d"]
    text = try_it(missing).text
    assert text == ("✘ 03_ccd_2d.ipynb est introuvable à côté de ce notebook\u202f: "
                    "enregistrez-le dans ce dossier, puis exécutez de nouveau les cellules à "
                    "partir de celle qui lit 03_ccd_2d.ipynb.")  # ccd_step_2d raised nothing
    notebook = tmp_path / "other.ipynb"
    write_notebook(notebook, ["x = 1", "def ccd_step_2d(chain, target, joint):\n    return ("])
    broken = try_it(functions_from(str(notebook), "ccd_step_2d")["ccd_step_2d"]).text
    assert "✘ other.ipynb, cellule 2 n'a pas pu s'exécuter\u202f: SyntaxError" in broken
    (tmp_path / "text.ipynb").write_text("{not json")
    unread = try_it(functions_from(str(tmp_path / "text.ipynb"), "ccd_step_2d")["ccd_step_2d"]).text
    assert "text.ipynb n'a pas pu être lu\u202f: ce n'est pas un fichier de notebook" in unread
    assert english_left(text) == english_left(unread) == []


def test_a_stand_in_says_what_is_missing_in_the_language_it_is_called_in(tmp_path):
    notebook = tmp_path / "other.ipynb"
    write_notebook(notebook, ["x = 1"])
    step = functions_from(str(notebook), "ccd_step_2d")["ccd_step_2d"]  # made in English
    with speaking("fr"):
        error = call_student(step).error
    assert error.exception == ("NotImplementedError: ccd_step_2d n'est pas encore écrite dans "
                               "other.ipynb\u202f: écrivez-la là-bas, enregistrez ce notebook, "
                               "puis exécutez de nouveau les cellules à partir de celle qui lit "
                               "other.ipynb.")


def test_the_offline_notice_speaks_french(french, english_left):
    assert notice_text("La montre interactive") == (
        "[La montre interactive\u202f: exécutez le notebook (Run → Run All Cells) pour "
        "l'essayer.]")
    assert "▶ La montre interactive\u202f: exécutez le notebook (<i>Run → Run All Cells</i>)" in (
        notice_html("La montre interactive"))
    assert english_left(notice_text("La montre").replace(RUN_ALL_MENU, "")) == []
