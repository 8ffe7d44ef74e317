"""From one source notebook to a student and a teacher notebook.

A source is a jupytext "percent" text file in ``notebooks/``. Its solutions
stand between nbgrader's markers::

    def clock_forward(theta):
        ### BEGIN SOLUTION
        ...
        ### END SOLUTION

and check cells may end with hidden tests (``### BEGIN HIDDEN TESTS`` …
``### END HIDDEN TESTS``), kept for the teacher and for nbgrader's autograder.
In a Markdown cell, the markers enclose a written answer.

The student version replaces each solution region by nbgrader's stub
(``# YOUR CODE HERE`` then ``raise NotImplementedError()``, or
``YOUR ANSWER HERE`` in Markdown) and drops hidden tests and outputs. Both
versions carry nbgrader's cell metadata (schema 3), derived from the markers.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass
from pathlib import Path

import jupytext
import nbformat

BEGIN_SOLUTION = "### BEGIN SOLUTION"
END_SOLUTION = "### END SOLUTION"
BEGIN_HIDDEN = "### BEGIN HIDDEN TESTS"
END_HIDDEN = "### END HIDDEN TESTS"
CODE_STUB = ("# YOUR CODE HERE", "raise NotImplementedError()")
ANSWER_STUB = "YOUR ANSWER HERE"
POINTS = 1

_DEF = re.compile(r"^\s*def\s+(\w+)", re.MULTILINE)
_CHECK = re.compile(r"check\(\s*(\w+)")


@dataclass(frozen=True)
class Region:
    """One solution region: the lines between the markers, and where it stands."""

    notebook: str
    cell: int
    lines: tuple[str, ...]


def read_source(path: Path) -> nbformat.NotebookNode:
    """Read a jupytext percent source into a notebook without jupytext's own metadata."""
    notebook = jupytext.read(path, fmt="py:percent")
    notebook.metadata.pop("jupytext", None)
    notebook.metadata["kernelspec"] = {
        "display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3",
    }
    notebook.metadata["language_info"] = {"name": "python"}
    for cell in notebook.cells:
        cell.metadata.pop("lines_to_next_cell", None)
    return notebook


def teacher_version(source: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """The source with nbgrader metadata on its cells.

    Code cells keep their markers, as nbgrader expects; a written answer loses them (it
    reads as the model answer, and nbgrader replaces a whole Markdown solution cell).
    """
    notebook = _copy(source)
    answers = 0
    for cell in notebook.cells:
        metadata = _nbgrader_metadata(cell, answers)
        if metadata:
            answers += metadata["grade_id"].startswith("answer")
            cell.metadata["nbgrader"] = metadata
        if cell.cell_type == "markdown" and has_solution(cell):
            cell.source = "\n".join(line for line in cell.source.splitlines()
                                    if line.strip() not in (BEGIN_SOLUTION, END_SOLUTION))
    return notebook


def student_version(source: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """The teacher version with every solution replaced by a stub, hidden tests dropped,
    no outputs."""
    notebook = teacher_version(source)
    for cell, original in zip(notebook.cells, source.cells, strict=True):
        if cell.cell_type == "code":
            cell.source = strip_hidden_tests(replace_solutions(cell.source, code=True))
            cell.outputs = []
            cell.execution_count = None
        elif cell.cell_type == "markdown":
            cell.source = replace_solutions(original.source, code=False)
    return notebook


def replace_solutions(text: str, code: bool) -> str:
    """Replace each region between the solution markers by the student stub.

    Examples
    --------
    >>> print(replace_solutions("def f():\\n    ### BEGIN SOLUTION\\n    return 1\\n"
    ...                         "    ### END SOLUTION", code=True))
    def f():
        # YOUR CODE HERE
        raise NotImplementedError()
    """
    out: list[str] = []
    inside = False
    for line in text.splitlines():
        if line.strip() == BEGIN_SOLUTION:
            inside = True
            indent = line[: len(line) - len(line.lstrip())]
            out.extend(indent + stub for stub in (CODE_STUB if code else (ANSWER_STUB,)))
        elif line.strip() == END_SOLUTION:
            inside = False
        elif not inside:
            out.append(line)
    if inside:
        raise ValueError(f"{BEGIN_SOLUTION} without {END_SOLUTION} in:\n{text}")
    return "\n".join(out)


def strip_hidden_tests(text: str) -> str:
    """Drop the regions between the hidden-test markers.

    Examples
    --------
    >>> strip_hidden_tests("### BEGIN HIDDEN TESTS\\nassert ok\\n### END HIDDEN TESTS\\ncheck(f)")
    'check(f)'
    """
    out, inside = [], False
    for line in text.splitlines():
        if line.strip() in (BEGIN_HIDDEN, END_HIDDEN):
            inside = line.strip() == BEGIN_HIDDEN
        elif not inside:
            out.append(line)
    return "\n".join(out)


def solution_regions(notebook: nbformat.NotebookNode, name: str) -> list[Region]:
    """Every solution region of `notebook` (code and written answers)."""
    regions = []
    for index, cell in enumerate(notebook.cells):
        lines, inside = [], False
        for line in cell.source.splitlines():
            if line.strip() in (BEGIN_SOLUTION, END_SOLUTION):
                if inside:
                    regions.append(Region(name, index, tuple(lines)))
                    lines = []
                inside = line.strip() == BEGIN_SOLUTION
            elif inside:
                lines.append(line)
    return regions


def has_solution(cell) -> bool:
    """True when the cell holds a solution region."""
    return any(line.strip() == BEGIN_SOLUTION for line in cell.source.splitlines())


def _nbgrader_metadata(cell, answers: int) -> dict | None:
    """nbgrader's schema-3 metadata for a solution, check or written-answer cell."""
    base = {"schema_version": 3, "task": False}
    if cell.cell_type == "code" and has_solution(cell):
        name = _DEF.search(cell.source)
        grade_id = name.group(1) if name else f"code_{answers}"
        return {**base, "grade": False, "grade_id": grade_id, "locked": False, "solution": True}
    if cell.cell_type == "code" and BEGIN_HIDDEN in cell.source:
        checked = _CHECK.search(cell.source)
        grade_id = f"check_{checked.group(1)}" if checked else f"test_{answers}"
        return {**base, "grade": True, "grade_id": grade_id, "locked": True,
                "points": POINTS, "solution": False}
    if cell.cell_type == "markdown" and has_solution(cell):
        return {**base, "grade": True, "grade_id": f"answer_{answers + 1}", "locked": False,
                "points": POINTS, "solution": True}
    return None


def _copy(notebook: nbformat.NotebookNode) -> nbformat.NotebookNode:
    return copy.deepcopy(notebook)
