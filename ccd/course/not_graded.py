"""List what autograde's scores do not say (the teacher kit's script).

Run in the kit's folder, after autograde::

    python not_graded.py              # lists them; exit status 1 when one is not graded
    python not_graded.py grades.csv   # also writes grades-checked.csv from nbgrader's export

It lists, one line each:

- **not graded**: a notebook that killed its kernel (``os._exit`` in a student's function, a
  crash) makes ``nbgrader autograde`` give up on that student's whole assignment and
  remove it from ``autograded/``; ``nbgrader export`` then shows a score as if it had been
  graded (0, or the points of the notebooks graded before the crash);
- **renamed**: nbgrader grades a notebook only under its own name, and counts a notebook
  handed in as ``03_ccd_2d (1).ipynb`` (a browser's copy) as not handed in: 0 points;
- **to grade by hand**: written answers that Formgrader has not graded yet (the export
  counts them 0);
- **touches the course**: a cell of the student's that redefines the course's names
  (``check``), changes the course's modules or classes, imports its internals or reaches
  into the interpreter. The hidden tests refuse what they can see of it
  (:mod:`ccd.checks.hidden_test`); this list is for what no test inside the student's own
  kernel can rule out: read those cells.

``grades-checked.csv`` is nbgrader's export with, in its scores, "not graded", "to grade by
hand" or "not handed in" where due, and no row for an assignment nobody handed in.
Needs only Python (no nbgrader, no ccd): it reads the folders, the notebooks' JSON and
nbgrader's ``gradebook.db`` (SQLite).
"""

from __future__ import annotations

import ast
import csv
import json
import sqlite3
import sys
from dataclasses import dataclass
from pathlib import Path

TEXT = {'not_graded': 'not graded', 'to_grade': 'to grade by hand', 'not_handed_in': 'not handed in', 'line': 'NOT GRADED: {student}, {assignment}/{notebook} (autograde failed: see its log; a kernel that died?). Its score in the export is not a grade.', 'renamed': 'NOT GRADED: {student}, {assignment}/{notebook} is a copy or a rename of {original}, which nbgrader counted as not handed in (0 points). Rename it back to {original} in submitted/{student}/{assignment}/, then run autograde again.', 'extra': 'LEFT OUT: {student}, {assignment}/{notebook} is not a notebook of {assignment} ({names}): nbgrader did not grade it.', 'pending': 'TO GRADE BY HAND: {assignment}, written answers not graded yet: {count}, of {students} students (Formgrader, Manual Grading). Until then the export counts them 0, and the checked export says "to grade by hand".', 'touches': 'TOUCHES THE COURSE: {student}, {assignment}/{notebook}, cell {cell}: {what}. Read that cell before trusting the grade.', 'rebinds': 'redefines {name}', 'changes': 'changes {name}', 'imports': 'imports {name}', 'uses': 'uses {name}', 'wrote': 'wrote {path}', 'all_graded': 'every submitted notebook was autograded'}  # noqa: E501 - the kit writes it in the kit's language
NOT_GRADED = TEXT["not_graded"]
TO_GRADE = TEXT["to_grade"]
NOT_HANDED_IN = TEXT["not_handed_in"]
SCORE_COLUMNS = ("raw_score", "score")
COURSE = "ccd"
REACHING_IN = frozenset({"builtins", "__builtins__", "importlib", "gc", "ctypes", "inspect",
                         "get_ipython", "setattr", "delattr", "globals", "exec", "eval",
                         "compile", "__import__", "__code__", "__globals__", "__closure__",
                         "__dict__", "__class__", "__defaults__", "__kwdefaults__",
                         "__setattr__", "__getattribute__", "modules"})
"""Names and attributes by which a cell reaches into the interpreter (``sys.modules``…)."""


@dataclass(frozen=True)
class Finding:
    """One line of the list: its `kind` (a key of ``TEXT``), whom it is about, its text."""

    kind: str
    student: str
    assignment: str
    notebook: str
    text: str


def handed_in(course: Path) -> dict[tuple[str, str], list[str]]:
    """The notebooks in ``submitted/``, by (student, assignment).

    Examples
    --------
    >>> import tempfile
    >>> course = Path(tempfile.mkdtemp())
    >>> (course / "submitted/ada/ccd").mkdir(parents=True)
    >>> _ = (course / "submitted/ada/ccd/03_ccd_2d.ipynb").write_text("{}")
    >>> handed_in(course)
    {('ada', 'ccd'): ['03_ccd_2d.ipynb']}
    """
    found: dict[tuple[str, str], list[str]] = {}
    for folder in sorted(Path(course, "submitted").glob("*/*")):
        if folder.is_dir():
            found[folder.parent.name, folder.name] = sorted(
                p.name for p in folder.glob("*.ipynb"))
    return found


def notebooks_of(course: Path, assignment: str) -> list[str]:
    """The notebooks of `assignment`, as nbgrader knows them (``source/``; none if absent)."""
    return sorted(p.name for p in Path(course, "source", assignment).glob("*.ipynb"))


def not_graded(course: Path) -> list[tuple[str, str, str]]:
    """(student, assignment, notebook) of each submitted notebook of the assignment that
    has no autograded copy (a notebook nbgrader does not know is :func:`stray`).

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
    for (student, assignment), names in handed_in(course).items():
        known = notebooks_of(course, assignment) or names
        for name in names:
            graded = Path(course, "autograded", student, assignment, name)
            if name in known and not graded.exists():
                missing.append((student, assignment, name))
    return missing


def original_of(name: str, known: list[str]) -> str | None:
    """The notebook of the assignment that `name` is a copy or a rename of, if any.

    Examples
    --------
    >>> original_of("03_ccd_2d (1).ipynb", ["03_ccd_2d.ipynb", "04_ccd_3d.ipynb"])
    '03_ccd_2d.ipynb'
    >>> original_of("03_ccd_2d-Copy1.ipynb", ["03_ccd_2d.ipynb"])
    '03_ccd_2d.ipynb'
    >>> original_of("notes.ipynb", ["03_ccd_2d.ipynb"]) is None
    True
    """
    stem = name.removesuffix(".ipynb")
    matches = [n for n in known if stem.startswith(n.removesuffix(".ipynb"))
               or stem[:3] == n[:3] and stem[:2].isdigit()]
    return matches[0] if len(matches) == 1 else None


def stray(course: Path) -> list[Finding]:
    """The submitted notebooks nbgrader does not know: renamed (the original is missing:
    nbgrader gave it 0) or left out (beside the original)."""
    found = []
    for (student, assignment), names in handed_in(course).items():
        known = notebooks_of(course, assignment)
        for name in (n for n in names if known and n not in known):
            original = original_of(name, known)
            fields = {"student": student, "assignment": assignment, "notebook": name}
            if original and original not in names:
                found.append(Finding("renamed", student, assignment, name,
                                     TEXT["renamed"].format(original=original, **fields)))
            else:
                found.append(Finding("extra", student, assignment, name,
                                     TEXT["extra"].format(names=", ".join(known), **fields)))
    return found


PENDING = """
SELECT sa.student_id, a.name, n.name, COUNT(*) FROM grade g
JOIN submitted_notebook sn ON g.notebook_id = sn.id
JOIN submitted_assignment sa ON sn.assignment_id = sa.id
JOIN assignment a ON sa.assignment_id = a.id
JOIN notebook n ON sn.notebook_id = n.id
WHERE g.needs_manual_grade GROUP BY sa.student_id, a.name, n.name
ORDER BY sa.student_id, a.name, n.name
"""
"""nbgrader's gradebook: the answers of each submitted notebook still to grade by hand."""


def pending(course: Path) -> dict[tuple[str, str], int]:
    """How many written answers of each (student, assignment) wait for Formgrader (none
    without a gradebook)."""
    database = Path(course, "gradebook.db")
    if not database.exists():
        return {}
    with sqlite3.connect(f"file:{database}?mode=ro", uri=True) as connection:
        rows = connection.execute(PENDING).fetchall()
    found: dict[tuple[str, str], int] = {}
    for student, assignment, _, count in rows:
        found[student, assignment] = found.get((student, assignment), 0) + count
    return found


def to_grade_by_hand(course: Path, failed: set[tuple[str, str]]) -> list[Finding]:
    """One line per assignment: its written answers still to grade (those of the
    submissions in `failed`, not graded at all, left out)."""
    by_assignment: dict[str, list[int]] = {}
    for (student, assignment), count in pending(course).items():
        if (student, assignment) not in failed:
            by_assignment.setdefault(assignment, []).append(count)
    return [Finding("pending", "", assignment, "",
                    TEXT["pending"].format(assignment=assignment, count=sum(counts),
                                           students=len(counts)))
            for assignment, counts in sorted(by_assignment.items())]


def _cells(path: Path) -> list[dict]:
    try:
        return json.loads(path.read_text(encoding="utf-8")).get("cells", [])
    except (OSError, ValueError, AttributeError):
        return []


def _source(cell: dict) -> str:
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else str(source)


def _parsed(source: str) -> ast.Module | None:
    """A cell's code, its IPython lines (``%magic``, ``!shell``) left out; None if invalid."""
    lines = [line for line in source.splitlines() if not line.lstrip().startswith(("%", "!"))]
    try:
        return ast.parse("\n".join(lines))
    except SyntaxError:
        return None


def course_imports(cells: list[dict]) -> set[tuple[str, str]]:
    """(module, name) of what the course's own code cells import from the course."""
    found: set[tuple[str, str]] = set()
    for cell in cells:
        tree = _parsed(_source(cell)) if cell.get("cell_type") == "code" else None
        for node in ast.walk(tree) if tree else ():
            found |= set(_imported(node))
    return found


def _imported(node: ast.AST) -> list[tuple[str, str]]:
    """(module, name) of each thing of the course an import statement brings in."""
    if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == COURSE:
        return [(node.module, alias.name) for alias in node.names]
    if isinstance(node, ast.Import):
        return [(alias.name, "") for alias in node.names
                if alias.name.split(".")[0] == COURSE]
    return []


def _bound_by_imports(tree: ast.Module) -> set[str]:
    """The names the import statements of `tree` bind (any module)."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            names |= {(alias.asname or alias.name).split(".")[0] for alias in node.names}
    return names


def _root(node: ast.AST) -> tuple[str, str]:
    """The name an attribute chain starts from, and the chain (``CheckReport.passed``)."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    name = node.id if isinstance(node, ast.Name) else ""
    return name, ".".join([name, *reversed(parts)])


def touches(tree: ast.Module, ours: set[tuple[str, str]], imported: set[str]) -> list[str]:
    """What a student's cell does to the course: ``redefines check``, ``changes …``.

    `ours`: the course's imports (:func:`course_imports`); `imported`: the names bound by
    an import, the course's or the notebook's.

    Examples
    --------
    >>> ours = {("ccd", "check")}
    >>> touches(ast.parse("def check(function, show=False):\\n    pass"), ours, {"check"})
    ['redefines check']
    >>> code = "from ccd.checks import CheckReport\\nCheckReport.passed = True"
    >>> touches(ast.parse(code), ours, {"check", "CheckReport"})
    ['imports ccd.checks.CheckReport', 'changes CheckReport.passed']
    >>> touches(ast.parse("import numpy as np\\nx = np.cos(1)"), ours, {"check", "np"})
    []
    """
    course_names = {name for _, name in ours if name}
    found: list[str] = []
    for node in ast.walk(tree):
        found += _what(node, ours, course_names, imported)
    return list(dict.fromkeys(found))


def _what(node: ast.AST, ours: set, course_names: set[str], imported: set[str]) -> list[str]:
    """What one node of a student's cell does to the course (empty: nothing)."""
    if isinstance(node, (ast.Import, ast.ImportFrom)):
        return [TEXT["imports"].format(name=".".join(filter(None, pair)))
                for pair in _imported(node) if pair not in ours]
    if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) \
            and node.name in course_names:
        return [TEXT["rebinds"].format(name=node.name)]
    if isinstance(node, ast.Name) and isinstance(node.ctx, (ast.Store, ast.Del)) \
            and node.id in course_names:
        return [TEXT["rebinds"].format(name=node.id)]
    if isinstance(node, ast.Attribute) and isinstance(node.ctx, (ast.Store, ast.Del)):
        root, chain = _root(node)
        return [TEXT["changes"].format(name=chain)] if root in imported | {COURSE} else []
    if isinstance(node, ast.Name) and node.id in REACHING_IN:
        return [TEXT["uses"].format(name=node.id)]
    if isinstance(node, ast.Attribute) and node.attr in REACHING_IN:
        return [TEXT["uses"].format(name=_root(node)[1])]
    return []


def touching(course: Path) -> list[Finding]:
    """The cells of the submissions that touch the course (see :func:`touches`)."""
    found = []
    for (student, assignment), names in handed_in(course).items():
        known = notebooks_of(course, assignment)
        for name in names:
            original = name if name in known else original_of(name, known)
            if original:
                source = _cells(Path(course, "source", assignment, original))
                path = Path(course, "submitted", student, assignment, name)
                found += _touching_cells(path, source, (student, assignment, name))
    return found


def _touching_cells(path: Path, source: list[dict], who: tuple[str, str, str]) -> list[Finding]:
    """The findings of one submitted notebook, against its `source` notebook's cells."""
    ours = course_imports([c for c in source if not c.get("metadata", {}).get("nbgrader")])
    course_code = {_source(c).strip() for c in source if c.get("cell_type") == "code"}
    cells = _cells(path)
    trees = {number: _parsed(_source(cell)) for number, cell in enumerate(cells, 1)
             if cell.get("cell_type") == "code" and _source(cell).strip() not in course_code
             and not cell.get("metadata", {}).get("nbgrader", {}).get("locked")}
    imported = {name for c in source for name in _names_bound(c)}
    imported |= {name for tree in trees.values() if tree for name in _bound_by_imports(tree)}
    student, assignment, notebook = who
    return [Finding("touches", student, assignment, notebook,
                    TEXT["touches"].format(student=student, assignment=assignment,
                                           notebook=notebook, cell=number, what="; ".join(what)))
            for number, tree in trees.items() if tree
            for what in [touches(tree, ours, imported)] if what]


def _names_bound(cell: dict) -> set[str]:
    tree = _parsed(_source(cell)) if cell.get("cell_type") == "code" else None
    return _bound_by_imports(tree) if tree else set()


def findings(course: Path) -> list[Finding]:
    """Everything the list says, in its order: not graded, renamed or left out, touching
    the course, to grade by hand."""
    failed = [Finding("line", student, assignment, notebook,
                      TEXT["line"].format(student=student, assignment=assignment,
                                          notebook=notebook))
              for student, assignment, notebook in not_graded(course)]
    strays = stray(course)
    unusable = {(f.student, f.assignment) for f in failed + strays if f.kind != "extra"}
    return failed + strays + touching(course) + to_grade_by_hand(course, unusable)


def mark_csv(grades: Path, course: Path) -> Path:
    """Write a copy of `grades` (``nbgrader export``) whose scores say "not graded", "to
    grade by hand" or "not handed in" where due, without the rows of the assignments
    nobody handed in. Returns the copy's path (``<name>-checked.csv``)."""
    with open(grades, newline="", encoding="utf-8") as file:
        rows = list(csv.DictReader(file))
    fields = list(rows[0]) if rows else []
    handed, status_of = handed_in(course), statuses(course)
    kept = [row for row in (_checked_row(row, handed, status_of) for row in rows)
            if row is not None]
    checked = grades.with_name(f"{grades.stem}-checked{grades.suffix}")
    with open(checked, "w", newline="", encoding="utf-8") as file:
        writer = csv.DictWriter(file, fieldnames=fields)
        writer.writeheader()
        writer.writerows(kept)
    return checked


def statuses(course: Path) -> dict[tuple[str, str], str]:
    """What stands in the place of a score, by (student, assignment): "not graded" (not
    graded, renamed) or "to grade by hand"."""
    found = dict.fromkeys(pending(course), TO_GRADE)
    found.update({(student, assignment): NOT_GRADED
                  for student, assignment, _ in not_graded(course)})
    found.update({(f.student, f.assignment): NOT_GRADED for f in stray(course)
                  if f.kind == "renamed"})
    return found


def _checked_row(row: dict, handed: dict, status_of: dict) -> dict | None:
    """`row` as the checked export has it (None: an assignment nobody handed in)."""
    student, assignment = row.get("student_id"), row.get("assignment")
    if not any(a == assignment for _, a in handed):
        return None
    status = status_of.get((student, assignment))
    if (student, assignment) not in handed:
        status = NOT_HANDED_IN
    if status:
        row.update({column: status for column in SCORE_COLUMNS if column in row})
    return row


def main(argv: list[str]) -> int:
    """Print the list (and write the checked export of the CSV given); 1 when a notebook
    was not graded or touches the course."""
    course = Path.cwd()
    found = findings(course)
    for finding in found:
        print(finding.text)
    if argv:
        print(TEXT["wrote"].format(path=mark_csv(Path(argv[0]), course)))
    if not [f for f in found if f.kind in ("line", "renamed")]:
        print(TEXT["all_graded"])
    return 1 if [f for f in found if f.kind in ("line", "renamed", "touches")] else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
