"""The class's gradebook: one row per student, a column per assignment (the kit's script).

Run in the kit's folder, after ``nbgrader export --to grades.csv``::

    python gradebook.py grades.csv                      # writes gradebook.csv
    python gradebook.py grades.csv --class class.csv    # names and emails from a class list
    python gradebook.py grades.csv --not-handed-in 0    # what to write for work not handed in

Each row: the student's id, name and email, then the score of each assignment somebody
handed in (its column says its maximum), and the total, its maximum and the percentage.
Where a score is not a grade, the cell says why instead: "not handed in", "to grade by
hand" (written answers Formgrader has not graded), "not graded" (autograde gave up, or a
renamed notebook: ``not_graded.py`` says which). The total and the percentage wait for
every counted assignment to be graded; work not handed in counts 0 in them. An optional
assignment (:data:`OPTIONAL`, the notebooks beyond the practical session) is extra work:
its points are added to the total, its maximum is not.

The class list (``--class``) is a CSV with a header: ``id`` (the students' folder names in
``submitted/``), ``name`` (or ``first_name`` and ``last_name``) and ``email``; a student of
the list who handed in nothing gets a row too. Needs only Python, beside ``not_graded.py``.
"""

from __future__ import annotations

import argparse
import csv
import sys
from dataclasses import dataclass
from pathlib import Path

try:
    from .not_graded import NOT_HANDED_IN, mark_csv
except ImportError:  # the kit's script, run beside the kit's not_graded.py
    from not_graded import NOT_HANDED_IN, mark_csv

TEXT = {'student_id': 'student_id', 'name': 'name', 'email': 'email', 'column': '{assignment} (out of {maximum})', 'total': 'total', 'maximum': 'maximum', 'percentage': 'percentage', 'wrote': 'wrote {path} (students: {students}, assignments: {assignments})'}  # noqa: E501 - the kit writes it in the kit's language
OPTIONAL = ("beyond",)
"""Assignments graded as extra work: their maximum is not in the total's."""


@dataclass(frozen=True)
class Student:
    """A student of the class: the id of their folder, their name and email."""

    id: str
    name: str = ""
    email: str = ""


def class_list(path: Path) -> list[Student]:
    """The students of a class list CSV (``id``, ``name`` or ``first_name``/``last_name``,
    ``email``).

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "class.csv"
    >>> _ = path.write_text("id,name,email\\nada,Ada Lovelace,ada@example.org\\n")
    >>> class_list(path)
    [Student(id='ada', name='Ada Lovelace', email='ada@example.org')]
    """
    with open(path, newline="", encoding="utf-8-sig") as file:
        rows = list(csv.DictReader(file))
    if rows and "id" not in rows[0]:
        raise SystemExit(f"{path}: its first line must name the columns id, name, email")
    return [Student(row["id"].strip(), _name(row), (row.get("email") or "").strip())
            for row in rows if row.get("id", "").strip()]


def _name(row: dict) -> str:
    given = row.get("name") or " ".join(filter(None, (row.get("first_name"),
                                                       row.get("last_name"))))
    return (given or "").strip()


def students_of(rows: list[dict], listed: list[Student]) -> list[Student]:
    """The class list's students, then those of the export it does not have."""
    found = {student.id: student for student in listed}
    for row in rows:
        if row["student_id"] not in found:
            name = " ".join(filter(None, (row.get("first_name"), row.get("last_name"))))
            found[row["student_id"]] = Student(row["student_id"], name, row.get("email", ""))
    return list(found.values())


def _number(text: str) -> float | None:
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def maxima(rows: list[dict]) -> dict[str, float]:
    """The maximum of each assignment of the (checked) export, in its order."""
    found: dict[str, float] = {}
    for row in rows:
        found.setdefault(row["assignment"], _number(row.get("max_score")) or 0.0)
    return found


def total(scores: dict[str, str], maximum: dict[str, float]) -> tuple[str, str]:
    """The total and the percentage of one student's `scores` (a status while one counted
    assignment is not graded yet).

    Examples
    --------
    >>> total({"ccd": "11", "beyond": "3"}, {"ccd": 22.0, "beyond": 3.0})
    ('14', '63.6')
    >>> total({"ccd": "to grade by hand"}, {"ccd": 22.0})
    ('to grade by hand', 'to grade by hand')
    """
    points, counted = 0.0, 0.0
    for assignment, score in scores.items():
        value = 0.0 if score == NOT_HANDED_IN else _number(score)
        if value is None and assignment not in OPTIONAL:
            return score, score
        points += value or 0.0
        counted += 0.0 if assignment in OPTIONAL else maximum[assignment]
    percentage = f"{100 * points / counted:.1f}" if counted else ""
    return f"{points:g}", percentage


def gradebook_rows(rows: list[dict], listed: list[Student],
                   not_handed_in: str = NOT_HANDED_IN) -> list[list[str]]:
    """The gradebook's lines (its header first) from the checked export's `rows`."""
    maximum = maxima(rows)
    score = {(row["student_id"], row["assignment"]): row["score"] for row in rows}
    header = [TEXT["student_id"], TEXT["name"], TEXT["email"]]
    header += [TEXT["column"].format(assignment=a, maximum=f"{m:g}") for a, m in maximum.items()]
    header += [TEXT["total"], TEXT["maximum"], TEXT["percentage"]]
    counted = sum(m for a, m in maximum.items() if a not in OPTIONAL)
    lines = [header]
    for student in students_of(rows, listed):
        scores = {a: _shown(score.get((student.id, a), NOT_HANDED_IN)) for a in maximum}
        cells = [not_handed_in if s == NOT_HANDED_IN else s for s in scores.values()]
        points, percentage = total(scores, maximum)
        lines.append([student.id, student.name, student.email, *cells,
                      points, f"{counted:g}", percentage])
    return lines


def _shown(score: str) -> str:
    value = _number(score)
    return score if value is None else f"{value:g}"


def main(argv: list[str]) -> int:
    """Write ``gradebook.csv`` beside the export given."""
    parser = argparse.ArgumentParser(prog="gradebook.py", description=__doc__.split("\n")[0])
    parser.add_argument("grades", type=Path, help="nbgrader's export (nbgrader export --to)")
    parser.add_argument("--class", dest="listed", type=Path, help="the class list (CSV)")
    parser.add_argument("--not-handed-in", default=NOT_HANDED_IN)
    arguments = parser.parse_args(argv)
    checked = mark_csv(arguments.grades, Path.cwd())
    with open(checked, newline="", encoding="utf-8") as file:
        rows = list(csv.DictReader(file))
    listed = class_list(arguments.listed) if arguments.listed else []
    lines = gradebook_rows(rows, listed, arguments.not_handed_in)
    written = arguments.grades.with_name("gradebook.csv")
    with open(written, "w", newline="", encoding="utf-8") as file:
        csv.writer(file).writerows(lines)
    print(TEXT["wrote"].format(path=written, students=len(lines) - 1,
                               assignments=len(maxima(rows))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
