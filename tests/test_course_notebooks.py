"""The one-source build: student and teacher versions, nbgrader metadata, stale files."""

import shutil
from pathlib import Path

import nbformat
import pytest

from ccd.course.build import build, sources
from ccd.course.notebooks import (
    read_source,
    replace_solutions,
    solution_regions,
    strip_hidden_tests,
    student_version,
    teacher_version,
)

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sources(ROOT)


def test_solution_region_becomes_nbgraders_stub_with_its_indentation():
    code = "def f(x):\n    y = 1\n    ### BEGIN SOLUTION\n    return x\n    ### END SOLUTION\n"
    assert replace_solutions(code, code=True) == (
        "def f(x):\n    y = 1\n    # YOUR CODE HERE\n    raise NotImplementedError()")


def test_written_answer_becomes_your_answer_here():
    text = "**Answer:**\n### BEGIN SOLUTION\nBecause.\n### END SOLUTION"
    assert replace_solutions(text, code=False) == "**Answer:**\nYOUR ANSWER HERE"


def test_unclosed_solution_region_is_an_error():
    with pytest.raises(ValueError, match="without ### END SOLUTION"):
        replace_solutions("### BEGIN SOLUTION\nx = 1", code=True)


def test_hidden_tests_are_dropped():
    text = "a\n### BEGIN HIDDEN TESTS\nassert b\n### END HIDDEN TESTS\nc"
    assert strip_hidden_tests(text) == "a\nc"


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


def test_stale_check_notices_an_edited_source(tmp_path):
    for folder in ("notebooks", "exercises", "solutions"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    source = sorted((tmp_path / "notebooks").glob("01_*.py"))[0]
    source.write_text(source.read_text() + "\n# %%\nprint('new cell')\n")
    stale = build(tmp_path, check=True).stale
    assert any("exercises/01_" in line for line in stale)
    assert any("solutions/01_" in line for line in stale)


def test_stale_check_notices_an_unexecuted_solution(tmp_path):
    for folder in ("notebooks", "exercises", "solutions"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    path = sorted((tmp_path / "solutions").glob("01_*.ipynb"))[0]
    notebook = nbformat.read(path, as_version=4)
    next(c for c in notebook.cells if c.cell_type == "code").execution_count = None
    nbformat.write(notebook, path)
    assert build(tmp_path, check=True).stale == [f"solutions/{path.name}: not fully executed"]
