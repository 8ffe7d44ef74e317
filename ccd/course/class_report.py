"""What the class got wrong: ``python -m ccd class-report COURSE_DIR [--lang fr]``.

It reads nbgrader's graded notebooks, ``COURSE_DIR/autograded/<student>/<assignment>/
*.ipynb``, and in each check cell the record the check left beside its report
(:data:`ccd.checks.record.RECORD_MIME`), never the displayed text. For each function it
counts the students behind each likely mistake, said in the hint's words, and names them;
:func:`draw_chart` draws the same counts as one PNG chart for the next lecture.

A check cell with no record is a check that did not run: the cell stopped before it (most
often the student's function was not defined: a syntax error in its cell).

Examples
--------
>>> import nbformat
>>> from ccd.checks.record import RECORD_MIME
>>> record = {"function": "clock_forward", "status": "failed", "passed": False,
...           "mistake": "cos_sin_swapped", "words": "sin and cos swapped."}
>>> cell = nbformat.v4.new_code_cell("report = check(clock_forward, show=True)", outputs=[
...     nbformat.v4.new_output("display_data", {RECORD_MIME: record})])
>>> cell.metadata["nbgrader"] = {"grade": True, "grade_id": "check_clock_forward"}
>>> report = class_report([Graded("ana", "clock_hand", nbformat.v4.new_notebook(cells=[cell]))])
>>> [(line.words, line.students) for line in report.functions["clock_forward"].lines]
[('sin and cos swapped.', ('ana',))]
"""

from __future__ import annotations

import re
import textwrap
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import nbformat

from ..checks.record import RECORD_MIME
from ..messages import counted, say
from .layout import CourseError

CHECK_PREFIX = "check_"
"""The grade id of a check cell: ``check_<function>`` (the build names them so)."""
NOT_WRITTEN, NO_RECORD, NO_HINT = "not_implemented", "no_record", "no_hint"
"""The lines of a function that are not a hint of the check."""
NOT_MISTAKES = (NOT_WRITTEN, NO_RECORD, NO_HINT)
"""Those lines come after the mistakes, in the text only: the chart shows the mistakes."""
CHART_NAME = "class_report.png"


@dataclass(frozen=True)
class Graded:
    """One graded notebook of one student."""

    student: str
    assignment: str
    notebook: nbformat.NotebookNode


@dataclass(frozen=True)
class MistakeLine:
    """The students of one function who made one mistake, in the hint's words."""

    key: str
    words: str
    students: tuple[str, ...]


@dataclass(frozen=True)
class FunctionLines:
    """One function: the students checked, those who passed, a line per mistake (most
    students first)."""

    function: str
    checked: tuple[str, ...]
    passed: tuple[str, ...]
    lines: tuple[MistakeLine, ...]


@dataclass(frozen=True)
class ClassReport:
    """Every function checked in the graded notebooks, by name, in the order met."""

    students: tuple[str, ...]
    functions: dict[str, FunctionLines]


def graded_notebooks(course: Path) -> list[Graded]:
    """The notebooks of ``course/autograded/<student>/<assignment>/``, sorted.

    Raises
    ------
    CourseError
        When the folder holds no graded notebook (autograde has not run).
    """
    folder = Path(course).expanduser() / "autograded"
    paths = sorted(folder.glob("*/*/*.ipynb"))
    if not paths:
        raise CourseError(say("course.class_report.nothing_graded", folder=folder))
    return [Graded(path.parts[-3], path.parts[-2], nbformat.read(path, as_version=4))
            for path in paths]


def check_records(notebook: nbformat.NotebookNode) -> Iterable[tuple[str, dict | None]]:
    """(function, record) for each check cell of `notebook`; None when the cell left no
    record (its check did not run)."""
    for cell in notebook.cells:
        grade_id = cell.metadata.get("nbgrader", {}).get("grade_id", "")
        if cell.cell_type != "code" or not grade_id.startswith(CHECK_PREFIX):
            continue
        records = [output["data"][RECORD_MIME] for output in cell.get("outputs", [])
                   if RECORD_MIME in output.get("data", {})]
        function = grade_id.removeprefix(CHECK_PREFIX)
        yield function, next((r for r in records if r.get("function") == function), None)


def class_report(graded: Sequence[Graded]) -> ClassReport:
    """Count, for each function, the students behind each mistake."""
    found: dict[str, dict[str, dict | None]] = defaultdict(dict)
    for work in graded:
        for function, record in check_records(work.notebook):
            found[function][work.student] = record
    students = tuple(sorted({work.student for work in graded}))
    return ClassReport(students, {name: _function_lines(name, records)
                                  for name, records in found.items()})


def _function_lines(function: str, records: dict[str, dict | None]) -> FunctionLines:
    passed = tuple(sorted(s for s, r in records.items() if r and r.get("passed")))
    students: dict[tuple[str, str], list[str]] = defaultdict(list)
    for student, record in sorted(records.items()):
        if not (record and record.get("passed")):
            students[_mistake_of(record)].append(student)
    lines = [MistakeLine(key, words, tuple(names)) for (key, words), names in students.items()]
    lines.sort(key=lambda line: (line.key in NOT_MISTAKES, -len(line.students), line.key))
    return FunctionLines(function, tuple(sorted(records)), passed, tuple(lines))


def _mistake_of(record: dict | None) -> tuple[str, str]:
    """(key, words) of the mistake a failing record names."""
    if record is None:
        return NO_RECORD, say("course.class_report.no_record")
    if record.get("status") == NOT_WRITTEN:
        return NOT_WRITTEN, say("course.class_report.not_written")
    if record.get("mistake"):
        return record["mistake"], record.get("words") or record["mistake"]
    return NO_HINT, say("course.class_report.no_hint")


def report_text(report: ClassReport) -> str:
    """The class report as text: a paragraph per function, a line per mistake."""
    lines = [counted("course.class_report.heading", len(report.students),
                     count=len(report.students))]
    for function in report.functions.values():
        lines += ["", counted("course.class_report.function", len(function.passed),
                              function=function.function, passed=len(function.passed),
                              count=len(function.checked))]
        for line in function.lines:
            lines.append("  " + counted("course.class_report.mistake", len(line.students),
                                        count=len(line.students), words=line.words))
            lines.append("    " + say("course.class_report.students",
                                      names=", ".join(line.students)))
    return "\n".join(lines)


_GIST_END = re.compile(r"\s?[:;.](\s|$)")


def gist(words: str, width: int = 60) -> str:
    """The first clause of a hint (up to its first colon or full stop), at most `width`
    characters: its label on the chart.

    Examples
    --------
    >>> gist("Your angle is never negative: acos gives the size only.")
    'Your angle is never negative'
    """
    clause = _GIST_END.split(words, maxsplit=1)[0].strip()
    return textwrap.shorten(clause, width=width, placeholder=" …")


def chart_rows(report: ClassReport) -> list[tuple[str, int]]:
    """(label, students) for each bar of the chart, function by function: each mistake a
    hint named (a function not written, a check that did not run are in the text only)."""
    return [(say("course.class_report.bar", function=function.function,
                 mistake=gist(line.words)), len(line.students))
            for function in report.functions.values() for line in function.lines
            if line.key not in NOT_MISTAKES]


def draw_chart(report: ClassReport, path: Path) -> Path:
    """One horizontal bar per mistake (its students, never their names: the chart is for
    the lecture), written to `path` as a PNG."""
    from matplotlib.figure import Figure

    from ..palette import PALETTE

    rows = chart_rows(report) or [(say("course.class_report.no_mistake"), 0)]
    labels = ["\n".join(textwrap.wrap(label, 44)) for label, _ in rows]
    figure = Figure(figsize=(9, 1.2 + 0.62 * len(rows)), layout="constrained")
    ax = figure.subplots()
    positions = range(len(rows))[::-1]
    ax.barh(list(positions), [count for _, count in rows], color=PALETTE.target, height=0.6)
    ax.set_yticks(list(positions), labels, fontsize=PALETTE.small_text)
    for y, (_, count) in zip(positions, rows, strict=True):
        ax.text(count, y, f" {count}", va="center", fontsize=PALETTE.small_text)
    ax.set_xlim(0, max(1, len(report.students)))
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel(say("course.class_report.chart_axis"))
    ax.set_title(counted("course.class_report.chart_title", len(report.students),
                         count=len(report.students)), fontsize=PALETTE.text_size)
    ax.spines[["top", "right"]].set_visible(False)
    figure.savefig(path, format="png", dpi=100)
    return path


def write_class_report(course: Path, chart: Path | None = None) -> tuple[str, Path]:
    """The class report of `course` as text, and its chart written to `chart` (by default
    ``COURSE_DIR/class_report.png``, replaced if it is there)."""
    report = class_report(graded_notebooks(course))
    chart = Path(chart) if chart else Path(course).expanduser() / CHART_NAME
    return report_text(report), draw_chart(report, chart)
