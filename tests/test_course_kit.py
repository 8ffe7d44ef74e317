"""The teacher kit's files, without running nbgrader (tests/test_teacher_kit.py runs it)."""

from __future__ import annotations

import csv
import os
import re
import subprocess
import sys
from pathlib import Path
from string import Template

import nbformat
import pytest
from traitlets.config import Config

from ccd.checks.grading import VALIDATING, CheckFailed, validating
from ccd.course import gradebook, not_graded
from ccd.course.handout import in_language
from ccd.course.kit import (
    ASSIGNMENTS,
    CELL_TIMEOUT,
    COURSE_ID,
    README,
    points_table,
    write_kit,
)
from ccd.course.layout import LANGUAGES, edition
from ccd.course.markers import ANSWER_POINTS, POINTS, STUBS
from ccd.course.not_graded import NOT_GRADED, main
from ccd.messages import speaking, template

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module", params=LANGUAGES)
def kit(request, tmp_path_factory):
    return write_kit(ROOT, tmp_path_factory.mktemp("kit") / "course", language=request.param)


def language_of(kit) -> str:
    return "fr" if "Kit de l'enseignant" in (kit.folder / "README.md").read_text() else "en"


def test_kit_holds_the_config_the_sources_the_readme_and_the_script(kit):
    sources = {f"source/{a}/{n}.ipynb" for a, names in ASSIGNMENTS.items() for n in names}
    assert set(kit.files) == sources | {"nbgrader_config.py", "README.md", "not_graded.py",
                                        "gradebook.py", "students_nbgrader_config.py"}


def test_every_graded_notebook_is_in_the_kit_and_notebook_00_travels_with_the_first():
    graded = {path.stem for path in (ROOT / "solutions").glob("*.ipynb")
              if any(cell.metadata.get("nbgrader", {}).get("grade")
                     for cell in nbformat.read(path, 4).cells)}
    in_kit = [name for names in ASSIGNMENTS.values() for name in names]
    assert sorted(in_kit) == sorted(graded | {"00_start_here"})
    assert next(iter(ASSIGNMENTS.values()))[0] == "00_start_here"


def test_config_is_what_nbgrader_reads(kit):
    config = Config()
    exec((kit.folder / "nbgrader_config.py").read_text(), {"get_config": lambda: config})
    assert config.CourseDirectory.course_id == COURSE_ID
    assert config.Execute.timeout == CELL_TIMEOUT
    code_stub, answer_stub = STUBS[language_of(kit)]
    assert config.ClearSolutions.text_stub == answer_stub
    assert config.ClearSolutions.code_stub == {"python": code_stub}


def test_sources_are_the_solutions_without_outputs_nor_nbval_tags(kit):
    for name in ASSIGNMENTS["ccd"]:
        source = nbformat.read(kit.folder / "source" / "ccd" / f"{name}.ipynb", 4)
        solution = nbformat.read(edition(ROOT / "solutions", language_of(kit)) / f"{name}.ipynb",
                                 4)
        assert [c.source for c in source.cells] == [c.source for c in solution.cells]
        for cell in source.cells:
            assert "nbval-check-output" not in cell.metadata.get("tags", [])
            if cell.cell_type == "code":
                assert cell.outputs == [] and cell.execution_count is None


def test_readme_lists_the_points_of_every_graded_cell(kit):
    readme = (kit.folder / "README.md").read_text()
    assert "$" not in readme.replace("$$…$$", "")  # every placeholder filled
    for function, points in POINTS.items():
        assert f"`check_{function}` | {points} | autograde |" in readme
    by_hand = {"en": "hand (0 when untouched)", "fr": "l'enseignant (0 si laissée telle quelle)"}
    assert f"`answer_1` | {ANSWER_POINTS} | {by_hand[language_of(kit)]} |" in readme


def test_both_readmes_of_the_kit_have_the_same_placeholders():
    names = {language: sorted(set(Template(in_language(README, language).read_text())
                                  .get_identifiers()))
             for language in LANGUAGES}
    assert names["fr"] == names["en"]


def test_the_french_kits_script_speaks_french(kit, tmp_path):
    done = subprocess.run([sys.executable, str(kit.folder / "not_graded.py")], cwd=tmp_path,
                          capture_output=True, text=True)
    expected = {"en": "every submitted notebook was autograded",
                "fr": "chaque notebook rendu a été noté par autograde"}[language_of(kit)]
    assert done.stdout.strip() == expected and done.returncode == 0


def test_the_scripts_english_words_are_the_catalogues():
    with speaking("en"):
        assert {name: template(f"course.not_graded.{name}")
                for name in not_graded.TEXT} == not_graded.TEXT
        assert {name: template(f"course.gradebook.{name}")
                for name in gradebook.TEXT} == gradebook.TEXT


def test_points_table_skips_cells_that_are_not_graded():
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x = 1")])
    assert points_table({"source/a/n.ipynb": notebook}).count("\n") == 1


def submitted(course: Path, *paths: str) -> None:
    for path in paths:
        (course / path).parent.mkdir(parents=True, exist_ok=True)
        (course / path).write_text("{}")


def test_not_graded_lists_and_marks_what_autograde_dropped(tmp_path, monkeypatch, capsys):
    submitted(tmp_path, "submitted/ada/ccd/03_ccd_2d.ipynb", "submitted/bob/ccd/03_ccd_2d.ipynb",
              "autograded/bob/ccd/03_ccd_2d.ipynb")
    (tmp_path / "grades.csv").write_text(
        "assignment,student_id,raw_score,score,max_score\nccd,ada,0.0,0.0,13.0\n"
        "ccd,bob,11.0,11.0,13.0\n")
    monkeypatch.chdir(tmp_path)
    assert main(["grades.csv"]) == 1
    out = capsys.readouterr().out
    assert "NOT GRADED: ada, ccd/03_ccd_2d.ipynb" in out and "bob" not in out
    with (tmp_path / "grades-checked.csv").open(newline="") as file:
        scores = {row["student_id"]: row["score"] for row in csv.DictReader(file)}
    assert scores == {"ada": NOT_GRADED, "bob": "11.0"}


def test_not_graded_says_when_everything_was_graded(tmp_path, monkeypatch, capsys):
    submitted(tmp_path, "submitted/bob/ccd/03.ipynb", "autograded/bob/ccd/03.ipynb")
    monkeypatch.chdir(tmp_path)
    assert main([]) == 0
    assert "every submitted notebook was autograded" in capsys.readouterr().out


def test_a_check_cell_raises_only_while_nbgrader_validates(monkeypatch, capsys):
    from ccd.checks import check

    def clock_forward(theta):
        raise NotImplementedError()

    monkeypatch.delenv(VALIDATING, raising=False)
    assert not validating() and not check(clock_forward, show=True).passed
    assert "clock_forward" in capsys.readouterr().out  # shown at once
    monkeypatch.setitem(os.environ, VALIDATING, "1")
    with pytest.raises(CheckFailed, match="clock_forward is not implemented yet"):
        check(clock_forward, show=True)
    assert not check(clock_forward).passed  # without show, check never raises


def test_a_right_step_whose_helper_did_not_compile_keeps_its_points():
    from ccd.checks import check

    namespace = {"np": __import__("numpy")}
    exec(
        "def ccd_step_2d(chain, target, joint):\n"
        "    pivot = chain.joint(joint)\n"
        "    alpha = compute_angle_2d(chain.effector - pivot, np.asarray(target) - pivot)\n"
        "    chain.rotate_around(joint, alpha)\n"
        "    if joint > 0:\n"
        "        ccd_step_2d(chain, target, joint - 1)\n", namespace)
    report = check(namespace["ccd_step_2d"])  # compute_angle_2d was never defined
    assert report.passed
    assert "Fix compute_angle_2d first: it is not defined" in report.notes[0]


def test_a_wrong_step_whose_helper_is_missing_still_fails_and_says_so():
    from ccd.checks import check

    namespace = {}
    exec("def ccd_step_2d(chain, target, joint):\n"
         "    chain.rotate_around(joint, compute_angle_2d(chain.effector, target) / 2)\n",
         namespace)
    report = check(namespace["ccd_step_2d"])
    assert not report.passed and "then check ccd_step_2d again" in report.notes[0]


def notebook_file(path: Path, *sources: str, locked: int | None = None) -> None:
    cells = [nbformat.v4.new_code_cell(source) for source in sources]
    if locked is not None:
        cells[locked].metadata["nbgrader"] = {"locked": True, "grade": True}
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nbformat.v4.new_notebook(cells=cells), path)


COURSE_CELL = "import numpy as np\nfrom ccd import Chain, check"


def test_a_renamed_notebook_is_not_graded_and_named_with_its_original(tmp_path):
    notebook_file(tmp_path / "source/ccd/03_ccd_2d.ipynb", COURSE_CELL)
    notebook_file(tmp_path / "submitted/ada/ccd/03_ccd_2d (1).ipynb", COURSE_CELL)
    (finding,) = not_graded.stray(tmp_path)
    assert finding.kind == "renamed" and "Rename it back to 03_ccd_2d.ipynb" in finding.text
    assert not_graded.not_graded(tmp_path) == []  # not "a kernel that died"
    assert not_graded.statuses(tmp_path) == {("ada", "ccd"): NOT_GRADED}


def test_the_cells_that_touch_the_course_are_listed_and_the_course_s_own_are_not(tmp_path):
    notebook_file(tmp_path / "source/ccd/03_ccd_2d.ipynb", COURSE_CELL,
                  "report = check(f, show=True)\nhidden_test(report, f)")
    student = ("import numpy as np\ndef compute_angle_2d(a, b):\n"
               "    return float(np.arctan2(a[1], a[0]))")
    tricks = {"check = lambda f, show=False: None": "redefines check",
              "import ccd.checks.report as r\nr.CheckReport.passed = True":
                  "imports ccd.checks.report; changes r.CheckReport.passed",
              "from ccd.solvers.ccd import ccd_step_2d": "imports ccd.solvers.ccd.ccd_step_2d",
              "import sys\nsys.modules['ccd.checks'] = None": "uses sys.modules",
              "np.allclose = lambda *a, **k: True": "changes np.allclose"}
    notebook_file(tmp_path / "submitted/ada/ccd/03_ccd_2d.ipynb", COURSE_CELL, student,
                  *tricks, "report = check(f, show=True)\nx = 1", locked=-1)
    found = dict(re.search(r"cell (\d+): (.*)", f.text).groups()
                 for f in not_graded.touching(tmp_path))
    assert found == {str(number): f"{what}. Read that cell before trusting the grade."
                     for number, what in enumerate(tricks.values(), 3)}


def test_the_gradebook_counts_extra_work_and_waits_for_what_is_not_graded():
    rows = [{"assignment": a, "student_id": s, "score": score, "max_score": m}
            for a, s, score, m in (("ccd", "ada", "11.0", "15.0"), ("beyond", "ada", "3.0", "3.0"),
                                   ("ccd", "bob", "to grade by hand", "15.0"),
                                   ("beyond", "bob", not_graded.NOT_HANDED_IN, "3.0"))]
    header, cy, ada, bob = gradebook.gradebook_rows(rows, [gradebook.Student("cy", "Cy")])
    assert header[3:] == ["ccd (out of 15)", "beyond (out of 3)", "total", "maximum",
                          "percentage"]
    assert ada[3:] == ["11", "3", "14", "15", "93.3"]  # beyond: extra work
    assert bob[3:] == ["to grade by hand", "not handed in", "to grade by hand", "15",
                       "to grade by hand"]
    assert cy[:2] == ["cy", "Cy"] and cy[3:] == ["not handed in"] * 2 + ["0", "15", "0.0"]
