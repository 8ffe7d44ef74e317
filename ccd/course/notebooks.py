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

Both versions carry nbgrader's cell metadata (schema 3), derived from the
markers, and the points of :data:`POINTS`. The teacher version is nbgrader's source
notebook (in a written answer the markers become HTML comments: hidden when the
Markdown is shown, still found by nbgrader). The student version is what nbgrader's
``generate_assignment`` releases from it, made by the same preprocessors in the same
order (those that serve its database aside): each solution region becomes ``# YOUR
CODE HERE`` then ``raise NotImplementedError()`` (or ``YOUR ANSWER HERE`` in
Markdown), hidden tests and outputs are gone, graded cells are locked and carry
nbgrader's checksums (an untouched written answer is graded 0 automatically).
"""

from __future__ import annotations

import copy
import functools
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import jupytext
import nbformat
from nbgrader.preprocessors import (
    CheckCellMetadata,
    ClearHiddenTests,
    ClearMarkScheme,
    ClearOutput,
    ClearSolutions,
    ComputeChecksums,
    LockCells,
)
from traitlets.config import Config

from .markers import (  # noqa: F401 - the markers are read from here too
    ANSWER_POINTS,
    ANSWER_STUB,
    BEGIN_HIDDEN,
    BEGIN_SOLUTION,
    CODE_STUB,
    END_HIDDEN,
    END_SOLUTION,
    HIDDEN_MARKER,
    OTHER_POINTS,
    POINTS,
    nbgrader_config,
)

_DEF = re.compile(r"^\s*def\s+(\w+)", re.MULTILINE)
_CHECK = re.compile(r"check\(\s*(\w+)")


@dataclass(frozen=True)
class Region:
    """One solution region: the lines between the markers, and where it stands."""

    notebook: str
    cell: int
    lines: tuple[str, ...]


def read_source(path: Path) -> nbformat.NotebookNode:
    """Read a jupytext percent source into a notebook without jupytext's own metadata.

    The notebook carries the kernel's metadata in full, as ipykernel reports it (the version
    is this Python's): JupyterLab, which writes what the kernel reports into a notebook it
    opens, then finds nothing to change and does not mark the notebook modified.

    A text is parsed once (jupytext validates every cell it makes: most of a build's
    time); reading the same text again, from any file, gives a copy of that notebook.
    """
    return copy.deepcopy(_parsed_source(Path(path).read_text(encoding="utf-8")))


@functools.lru_cache(maxsize=64)
def _parsed_source(text: str) -> nbformat.NotebookNode:
    notebook = jupytext.reads(text, fmt="py:percent")
    notebook.metadata.pop("jupytext", None)
    notebook.metadata["kernelspec"] = {
        "display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3",
    }
    notebook.metadata["language_info"] = {
        "codemirror_mode": {"name": "ipython", "version": 3}, "file_extension": ".py",
        "mimetype": "text/x-python", "name": "python", "nbconvert_exporter": "python",
        "pygments_lexer": "ipython3", "version": sys.version.split()[0],
    }
    for cell in notebook.cells:
        cell.metadata.pop("lines_to_next_cell", None)
    return notebook


def teacher_version(source: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """The source with nbgrader metadata on its cells: nbgrader's source notebook.

    Code cells keep their markers, as nbgrader expects; in a written answer each marker
    line becomes an HTML comment, so that the cell reads as the model answer while
    nbgrader still replaces the region only (the prompt before it stays).

    Examples
    --------
    >>> source = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(
    ...     "**Your answer:**\\n### BEGIN SOLUTION\\nBecause.\\n### END SOLUTION")])
    >>> print(teacher_version(source).cells[0].source)
    **Your answer:**
    <!-- ### BEGIN SOLUTION -->
    Because.
    <!-- ### END SOLUTION -->
    """
    notebook = with_nbgrader_metadata(source)
    for cell in notebook.cells:
        if cell.cell_type == "markdown" and has_solution(cell):
            cell.source = "\n".join(_hidden(line) for line in cell.source.splitlines())
    return notebook


def _hidden(line: str) -> str:
    """A Markdown marker line as an HTML comment (any other line as it is)."""
    marker = line.strip()
    if marker in (BEGIN_SOLUTION, END_SOLUTION):
        return HIDDEN_MARKER.format(marker)
    return line


def student_version(source: nbformat.NotebookNode, language: str = "en"
                    ) -> nbformat.NotebookNode:
    """The source as nbgrader's ``generate_assignment`` releases its teacher version: stubs,
    no hidden tests, no outputs, locked graded cells with their checksums.

    Examples
    --------
    >>> source = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(
    ...     "def f():\\n    ### BEGIN SOLUTION\\n    return 1\\n    ### END SOLUTION")])
    >>> print(student_version(source).cells[0].source)
    def f():
        # YOUR CODE HERE
        raise NotImplementedError()
    """
    notebook = teacher_version(source)
    for preprocessor in _release_preprocessors(language):
        notebook, _ = preprocessor.preprocess(notebook, {})
    return notebook


def _release_preprocessors(language: str):
    """nbgrader's preprocessors that make the student version, configured for the course
    (its stubs in `language`).

    They run in the order of nbgrader's ``generate_assignment``, less ``SaveCells``
    (it fills the gradebook database) and ``IncludeHeaderFooter``, ``InstantiateTests``
    (the course has no header, footer nor test template). ``enforce_metadata`` stays
    on: a region outside a cell the build marked as a solution or a test is a bug of the
    build, and stops it.
    """
    config = Config(nbgrader_config(language))
    kinds = (LockCells, ClearSolutions, ClearOutput, CheckCellMetadata, ComputeChecksums,
             ClearHiddenTests, ClearMarkScheme, ComputeChecksums, CheckCellMetadata)
    return tuple(kind(config=config) for kind in kinds)


def with_nbgrader_metadata(source: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """A copy of `source` whose solution, check and written-answer cells carry nbgrader's
    metadata (schema 3), markers untouched."""
    notebook = copy.deepcopy(source)
    answers = 0
    for cell in notebook.cells:
        metadata = _nbgrader_metadata(cell, answers)
        if metadata:
            answers += metadata["grade_id"].startswith("answer")
            cell.metadata["nbgrader"] = metadata
    return notebook


def solution_regions(notebook: nbformat.NotebookNode, name: str) -> list[Region]:
    """Every solution region of `notebook` (code and written answers)."""
    regions = []
    for index, cell in enumerate(notebook.cells):
        lines, inside = [], False
        for line in cell.source.splitlines():
            if _is_marker(line, BEGIN_SOLUTION, END_SOLUTION):
                if inside:
                    regions.append(Region(name, index, tuple(lines)))
                    lines = []
                inside = BEGIN_SOLUTION in line
            elif inside:
                lines.append(line)
    return regions


def has_solution(cell) -> bool:
    """True when the cell holds a solution region."""
    return BEGIN_SOLUTION in cell.source


def _is_marker(line: str, *markers: str) -> bool:
    """True when `line` holds one of `markers` (nbgrader's rule: the marker anywhere in it)."""
    return any(marker in line for marker in markers)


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
        points = POINTS.get(checked.group(1), OTHER_POINTS) if checked else OTHER_POINTS
        return {**base, "grade": True, "grade_id": grade_id, "locked": True,
                "points": points, "solution": False}
    if cell.cell_type == "markdown" and has_solution(cell):
        return {**base, "grade": True, "grade_id": f"answer_{answers + 1}", "locked": False,
                "points": ANSWER_POINTS, "solution": True}
    return None
