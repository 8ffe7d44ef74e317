"""The one-source build: student and teacher versions, nbgrader metadata, stale files."""

import shutil
import sys
from pathlib import Path

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output

from ccd.course.build import (
    build,
    generated_notebooks,
    reference_version,
    stamp_edition,
)
from ccd.course.layout import CourseError, sources
from ccd.course.markers import NBVAL_CHECK
from ccd.course.notebooks import (
    read_source,
    solution_regions,
    student_version,
    teacher_version,
)

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sources(ROOT)


KERNEL = {"name": "python3", "display_name": "Python 3", "language": "python"}


def notebook(*cells):
    return new_notebook(cells=list(cells), metadata={"kernelspec": KERNEL})


def test_solution_region_becomes_nbgraders_stub_with_its_indentation():
    code = "def f(x):\n    y = 1\n    ### BEGIN SOLUTION\n    return x\n    ### END SOLUTION\n"
    cell = student_version(notebook(new_code_cell(code))).cells[0]
    assert cell.source == (
        "def f(x):\n    y = 1\n    # YOUR CODE HERE\n    raise NotImplementedError()\n")
    assert cell.metadata["nbgrader"]["solution"] and cell.metadata["nbgrader"]["grade_id"] == "f"


def test_written_answer_becomes_your_answer_here_and_keeps_its_prompt():
    text = "**Answer:**\n### BEGIN SOLUTION\nBecause.\n### END SOLUTION"
    source = notebook(new_markdown_cell(text))
    assert student_version(source).cells[0].source == "**Answer:**\nYOUR ANSWER HERE"
    assert teacher_version(source).cells[0].source == (
        "**Answer:**\n<!-- ### BEGIN SOLUTION -->\nBecause.\n<!-- ### END SOLUTION -->")


def test_student_version_carries_nbgraders_locks_and_checksums():
    text = "show(check(f))\n### BEGIN HIDDEN TESTS\nassert False\n### END HIDDEN TESTS"
    cell = student_version(notebook(new_code_cell(text))).cells[0]
    assert cell.metadata["editable"] is False and cell.metadata["deletable"] is False
    assert len(cell.metadata["nbgrader"]["checksum"]) == 32


def test_unclosed_solution_region_stops_the_build():
    with pytest.raises(RuntimeError, match="no end solution"):
        student_version(notebook(new_code_cell("def f():\n    ### BEGIN SOLUTION\n    x = 1")))


def test_hidden_tests_are_dropped_and_the_check_cell_is_graded():
    text = "check(f)\n### BEGIN HIDDEN TESTS\nassert check(f).passed\n### END HIDDEN TESTS"
    cell = student_version(notebook(new_code_cell(text))).cells[0]
    assert cell.source == "check(f)"
    assert cell.metadata["nbgrader"]["grade_id"] == "check_f"
    assert cell.metadata["nbgrader"]["locked"] and cell.metadata["nbgrader"]["points"] == 1


def test_outputs_are_cleared_in_the_student_version():
    cell = new_code_cell("1 + 1", execution_count=3,
                         outputs=[{"output_type": "execute_result", "execution_count": 3,
                                   "data": {"text/plain": "2"}, "metadata": {}}])
    cleared = student_version(notebook(cell)).cells[0]
    assert cleared.outputs == [] and cleared.execution_count is None


def test_solutions_are_tagged_for_nbval_and_exercises_are_not():
    for path, generated in generated_notebooks(ROOT, SOURCES[1]).items():
        code = [cell for cell in generated.cells if cell.cell_type == "code"]
        tagged = [NBVAL_CHECK in cell.metadata.get("tags", []) for cell in code]
        assert tagged == [path.relative_to(ROOT).parts[0] == "solutions"] * len(code)


def test_nbval_lax_compares_the_outputs_of_a_reference_notebook_only(tmp_path, run_command):
    wrong = notebook(new_code_cell("print(1 + 1)", execution_count=1,
                                   outputs=[new_output("stream", name="stdout", text="3\n")]))
    nbformat.write(reference_version(wrong), tmp_path / "solution.ipynb")
    nbformat.write(wrong, tmp_path / "exercise.ipynb")
    result = run_command(
        [sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env", "-p",
         "no:cacheprovider", "-rf", "-q", "solution.ipynb", "exercise.ipynb"],
        cwd=tmp_path, timeout=120)
    assert "1 failed, 1 passed" in result.stdout, result.stdout
    assert "FAILED solution.ipynb::Cell 0" in result.stdout


def test_only_a_pattern_that_matches_nothing_is_an_error():
    with pytest.raises(CourseError, match="'no such notebook'"):
        build(ROOT, check=True, only="no such notebook")


def test_only_builds_the_matching_notebooks(tmp_path):
    for folder in ("notebooks", "exercises", "solutions"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    report = build(tmp_path, execute=False, only="01_")
    assert sorted(str(path.relative_to(tmp_path)) for path in report.written) == [
        "exercises/01_clock_hand.ipynb", "exercises/fr/01_clock_hand.ipynb",
        "solutions/01_clock_hand.ipynb", "solutions/fr/01_clock_hand.ipynb"]


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem)
def test_student_version_has_stubs_no_outputs_and_nbgrader_metadata(source):
    student = student_version(read_source(source))
    graded = [cell.metadata["nbgrader"] for cell in student.cells if "nbgrader" in cell.metadata]
    assert all(meta["schema_version"] == 3 for meta in graded)
    ids = [meta["grade_id"] for meta in graded]
    assert len(ids) == len(set(ids)), f"grade ids must be unique: {ids}"
    for cell in student.cells:
        assert "BEGIN SOLUTION" not in cell.source and "HIDDEN TESTS" not in cell.source
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
        if cell.metadata.get("nbgrader", {}).get("solution") and cell.cell_type == "code":
            assert "raise NotImplementedError()" in cell.source


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem)
def test_teacher_version_marks_solutions_and_checks_for_nbgrader(source):
    teacher = teacher_version(read_source(source))
    kinds = {(c.metadata["nbgrader"]["solution"], c.metadata["nbgrader"]["grade"])
             for c in teacher.cells if "nbgrader" in c.metadata}
    if solution_regions(teacher, source.stem):
        assert (True, False) in kinds or (True, True) in kinds
    for cell in teacher.cells:
        meta = cell.metadata.get("nbgrader")
        if meta and meta["grade"] and not meta["solution"]:
            assert meta["locked"] and meta["points"] > 0


def test_generated_notebooks_are_up_to_date():
    report = build(ROOT, check=True)
    assert report.ok, "stale generated notebooks:\n" + "\n".join(report.stale) + (
        "\nrun `python -m ccd build`")


def copy_of_the_course(tmp_path: Path) -> Path:
    for folder in ("notebooks", "exercises", "solutions", "ccd/messages/locale"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    return tmp_path


def test_an_english_prose_change_is_listed_for_review_until_restamped(tmp_path):
    root = copy_of_the_course(tmp_path)
    source = root / "notebooks" / "01_clock_hand.py"
    source.write_text(source.read_text().replace("the minute hand", "the long hand", 1))
    review = ("notebooks/fr/01_clock_hand.py: cell 1: its English changed since it was "
              "translated: review it, then `python -m ccd messages stamp "
              "notebooks/fr/01_clock_hand.py --cell 1`")
    assert review in build(root, check=True, only="01").stale
    stamp_edition(root, Path("notebooks/fr/01_clock_hand.py"), {1})
    assert review not in build(root, check=True, only="01").stale


def test_an_english_message_change_is_listed_for_review(tmp_path):
    root = copy_of_the_course(tmp_path)
    template = root / "ccd" / "messages" / "locale" / "ccd.pot"
    template.write_text(template.read_text().replace('msgid "random"', 'msgid "at random"'))
    stale = build(root, check=True, only="00").stale
    assert ("ccd/messages/locale/en/LC_MESSAGES/ccd.mo: stale (its catalogue changed): run "
            "`python -m ccd messages compile`") in stale
    assert any(line.startswith("ccd/messages/locale/fr/LC_MESSAGES/ccd.po: checks.case.random: "
                               "the English changed") for line in stale), stale


def test_stale_check_notices_an_edited_source_in_both_editions(tmp_path):
    root = copy_of_the_course(tmp_path)
    for source in (root / "notebooks").glob("**/01_*.py"):
        source.write_text(source.read_text() + "\n# %%\nprint('new cell')\n")
    stale = build(root, check=True).stale
    for folder in ("exercises/01_", "solutions/01_", "exercises/fr/01_", "solutions/fr/01_"):
        assert any(line.startswith(folder) and "stale" in line for line in stale), folder


def test_stale_check_notices_an_edited_translation_only(tmp_path):
    root = copy_of_the_course(tmp_path)
    source = root / "notebooks" / "fr" / "02_chains_2d.py"
    source.write_text(source.read_text().replace("chaîne", "chaine", 1))
    stale = build(root, check=True).stale
    assert [line.split(":")[0] for line in stale] == [
        "exercises/fr/02_chains_2d.ipynb", "solutions/fr/02_chains_2d.ipynb"]


def test_a_code_fix_in_one_edition_only_is_reported(tmp_path):
    root = copy_of_the_course(tmp_path)
    source = root / "notebooks" / "03_ccd_2d.py"
    source.write_text(source.read_text().replace("import numpy as np", "import numpy", 1))
    stale = build(root, check=True).stale
    assert any(line.startswith("notebooks/fr/03_ccd_2d.py departs from notebooks/03_ccd_2d.py")
               and "cell 2" in line for line in stale), stale
    with pytest.raises(CourseError, match="departs"):
        build(root, execute=False, only="03")


def test_stale_check_notices_an_unexecuted_solution(tmp_path):
    copy_of_the_course(tmp_path)
    path = sorted((tmp_path / "solutions").glob("01_*.ipynb"))[0]
    notebook = nbformat.read(path, as_version=4)
    next(c for c in notebook.cells if c.cell_type == "code").execution_count = None
    nbformat.write(notebook, path)
    assert f"solutions/{path.name}: not fully executed" in build(tmp_path, check=True).stale


def test_the_messages_commands_flag_then_confirm_a_reworded_message(tmp_path, capsys):
    from ccd.course.__main__ import main

    root = copy_of_the_course(tmp_path)
    template = root / "ccd" / "messages" / "locale" / "ccd.pot"
    template.write_text(template.read_text().replace('msgid "random"', 'msgid "at random"'))
    assert main(["messages", "update", "--root", str(root)]) == 0
    assert "fr: checks.case.random: the English changed, marked fuzzy" in capsys.readouterr().out
    assert main(["messages", "status", "--root", str(root)]) == 1
    assert "checks.case.random: fuzzy" in capsys.readouterr().err
    assert main(["messages", "confirm", "fr", "--all", "--root", str(root)]) == 0
    assert main(["messages", "status", "--root", str(root)]) == 0
