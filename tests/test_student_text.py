"""What students read: none of our own words, and every command it suggests runs as written.

Student-visible text is the notebooks (sources and generated), the README files, and every
string of the package (docstrings, check hints, scene banners, the scenes' JavaScript).
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from ccd.course.layout import LANGUAGES, edition, sources

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "ccd"
#: The document the course adapts is "the practical session": never the name of its file.
OUR_WORD = re.compile(r"\bseed(s|'s)?\b", re.IGNORECASE)
#: A command a text suggests: ``check(f)``, ``try_it(f, ...)``, ``ccd.check(f)``.
SUGGESTED = re.compile(r"\b((?:\w+\.)*(?:check|try_it))\((\{?\w+\}?)")
STUDENT_FUNCTIONS = ("clock_forward", "clock_inverse", "forward_kinematics_2d",
                     "compute_angle_2d", "ccd_step_2d", "compute_rotation_3d", "ccd_step_3d")


def docstrings(tree: ast.Module) -> set[int]:
    """The ids of the docstring nodes of a module, its classes and functions."""
    owners = [tree] + [node for node in ast.walk(tree) if isinstance(
        node, (ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))]
    firsts = [owner.body[0] for owner in owners if owner.body]
    return {id(first.value) for first in firsts
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant)}


def package_strings(with_docstrings: bool = True) -> list[tuple[str, str]]:
    """(where, text) for every string literal of the package, f-strings with ``{…}`` holes."""
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        where = str(path.relative_to(ROOT))
        tree = ast.parse(path.read_text(encoding="utf-8"))
        skipped = set() if with_docstrings else docstrings(tree)
        for node in ast.walk(tree):
            if id(node) in skipped:
                continue
            if isinstance(node, ast.JoinedStr):
                text = "".join(part.value if isinstance(part, ast.Constant) else "{x}"
                               for part in node.values)
                found.append((f"{where}:{node.lineno}", text))
            elif isinstance(node, ast.Constant) and isinstance(node.value, str):
                found.append((f"{where}:{node.lineno}", node.value))
    return found


def student_files() -> list[Path]:
    """Every file a student reads that is not Python: notebooks, READMEs, the scenes' assets."""
    files = [ROOT / "README.md", *sorted((PACKAGE / "course").glob("STUDENT_README*.md"))]
    for language in LANGUAGES:
        files += sorted(edition(ROOT / "notebooks", language).glob("*.py"))
        for generated in ("exercises", "solutions"):
            files += sorted(edition(ROOT / generated, language).glob("*.ipynb"))
    files += sorted((PACKAGE / "scenes" / "static").glob("*"))
    return [path for path in files if path.is_file()]


def test_there_is_text_to_read():
    assert len(student_files()) >= 40 and len(package_strings()) > 500


@pytest.mark.parametrize("path", student_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_no_seed_in_what_students_read(path):
    lines = path.read_text(encoding="utf-8").splitlines()
    assert [line for line in lines if OUR_WORD.search(line)] == []


def test_no_seed_in_any_string_of_the_package():
    assert [(where, text[:80]) for where, text in package_strings() if OUR_WORD.search(text)] == []


def test_the_word_test_finds_the_word():
    assert OUR_WORD.search("the seed's convention") and OUR_WORD.search("Seeds")
    assert not OUR_WORD.search("many seeded random cases")


# ------------------------------------------------------------ suggested commands


def defined_and_imported(source: Path) -> set[str]:
    """The names a notebook source defines (def, assignment) or imports."""
    names = set()
    for node in ast.walk(ast.parse(source.read_text(encoding="utf-8"))):
        if isinstance(node, ast.FunctionDef):
            names.add(node.name)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            names.update((alias.asname or alias.name).split(".")[0] for alias in node.names)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
    return names


def notebook_of(function: str) -> Path:
    """The source notebook where the student writes `function`."""
    for source in sources(ROOT):
        if re.search(rf"^def {function}\(", source.read_text(encoding="utf-8"), re.MULTILINE):
            return source
    raise AssertionError(f"no notebook defines {function}")


def unrunnable(command: str, argument: str, names: set[str]) -> bool:
    """Whether ``command(argument…)`` would raise NameError where only `names` exist."""
    needs = [command.split(".")[0]] + ([] if argument.startswith("{") else [argument])
    return not all(name in names for name in needs)


def every_source() -> list[Path]:
    """The sources of both editions."""
    return [edition(ROOT / "notebooks", language) / source.name
            for language in LANGUAGES for source in sources(ROOT)]


@pytest.mark.parametrize("source", every_source(),
                         ids=lambda p: str(p.relative_to(ROOT / "notebooks")))
def test_every_command_a_notebook_suggests_runs_in_it(source):
    names = defined_and_imported(source)
    text = source.read_text(encoding="utf-8")
    suggested = SUGGESTED.findall(text)
    assert [f"{c}({a}" for c, a in suggested if unrunnable(c, a, names)] == []


def test_every_command_a_message_suggests_runs_in_the_notebook_it_is_about():
    wrong = []
    for where, text in package_strings(with_docstrings=False):
        if where.startswith("ccd/course/"):
            continue  # the teacher's tools, not messages to students
        for command, argument in SUGGESTED.findall(text):
            about = [argument] if argument in STUDENT_FUNCTIONS else list(STUDENT_FUNCTIONS)
            for function in about:
                if unrunnable(command, argument, defined_and_imported(notebook_of(function))):
                    wrong.append(f"{where}: {command}({argument}) in {notebook_of(function).stem}")
    assert wrong == []


def test_the_command_test_catches_what_students_tripped_on():
    names = defined_and_imported(notebook_of("ccd_step_2d"))
    assert unrunnable("ccd.check", "compute_angle_2d", names)
    assert not unrunnable("check", "compute_angle_2d", names)
    assert unrunnable("check", "compute_rotation_3d", names)


# ------------------------------------------------------------ not written yet: calm


def test_figure_6_of_a_function_not_written_yet_is_a_small_calm_note():
    from matplotlib.colors import to_hex

    from ccd.figures import figure_6
    from ccd.palette import PALETTE

    def forward_kinematics_2d(lengths, thetas):
        raise NotImplementedError()

    def broken(lengths, thetas):
        return 1 / 0

    calm, wrong = figure_6(forward_kinematics_2d), figure_6(broken)
    (note,), (error,) = calm.axes[0].texts, wrong.axes[0].texts
    assert "not implemented yet" in note.get_text() and to_hex(note.get_color()) == PALETTE.calm
    assert to_hex(error.get_color()) == PALETTE.error
    assert calm.get_figheight() < 1.5  # a line of text, not a blank canvas
