"""List the submissions nbgrader's autograde could not grade (the teacher kit's script).

When a notebook kills its kernel (``os._exit`` in a student's function, a crash),
``nbgrader autograde`` gives up on that student's whole assignment: it removes it from
``autograded/``, and ``nbgrader export`` then shows a score as if it had been graded (0,
or the points of the notebooks graded before the crash). Run in the kit's folder, after
autograde::

    python not_graded.py              # lists them; exit status 1 when there is one
    python not_graded.py grades.csv   # also writes grades-checked.csv: "not graded" in
                                      # the score of each of them

Needs only Python (no nbgrader, no ccd).
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

TEXT = {'not_graded': 'not graded', 'line': 'NOT GRADED: {student}, {assignment}/{notebook} (autograde failed: see its log; a kernel that died?). Its score in the export is not a grade.', 'wrote': 'wrote {path}', 'all_graded': 'every submitted notebook was autograded'}  # noqa: E501 - the kit writes it in the kit's language
NOT_GRADED = TEXT["not_graded"]
SCORE_COLUMNS = ("raw_score", "score")


def not_graded(course: Path) -> list[tuple[str, str, str]]:
    """(student, assignment, notebook) of each submitted notebook with no autograded copy.

    Examples
    --------
    >>> import tempfile
    >>> course = Path(tempfile.mkdtemp())
    >>> for folder in ("submitted/ada/ccd", "submitted/bob/ccd", "autograded/bob/ccd"):
    ...     (course / folder).mkdir(parents=True)
    >>> for path in ("submitted/ada/ccd/03.ipynb", "submitted/bob/ccd/03.ipynb",
    ...              "autograded/bob/ccd/03.ipynb"):
    ...     _ = (course / path).write_text("{}")
    >>> not_graded(course)
    [('ada', 'ccd', '03.ipynb')]
    """
    missing = []
    for notebook in sorted(Path(course, "submitted").glob("*/*/*.ipynb")):
        assignment = notebook.parent
        student = assignment.parent
        graded = Path(course, "autograded", student.name, assignment.name, notebook.name)
        if not graded.exists():
            missing.append((student.name, assignment.name, notebook.name))
    return missing


def mark_csv(grades: Path, missing: list[tuple[str, str, str]]) -> Path:
    """Write a copy of `grades` (``nbgrader export``) whose scores of `missing` say so."""
    failed = {(student, assignment) for student, assignment, _ in missing}
    with open(grades, newline="", encoding="utf-8") as file:
        rows = list(csv.DictReader(file))
    fields = list(rows[0]) if rows else []
    for row in rows:
        if (row.get("student_id"), row.get("assignment")) in failed:
            row.update({column: NOT_GRADED for column in SCORE_COLUMNS if column in row})
    checked = grades.with_name(f"{grades.stem}-checked{grades.suffix}")
    with open(checked, "w", newline="", encoding="utf-8") as file:
        writer = csv.DictWriter(file, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)
    return checked


def main(argv: list[str]) -> int:
    """List what was not graded (and mark it in the CSV given); 1 when something was not."""
    missing = not_graded(Path.cwd())
    for student, assignment, notebook in missing:
        print(TEXT["line"].format(student=student, assignment=assignment, notebook=notebook))
    if argv:
        print(TEXT["wrote"].format(path=mark_csv(Path(argv[0]), missing)))
    if not missing:
        print(TEXT["all_graded"])
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
