"""No solution reaches a student: not in exercises/, not in the handout."""

import re
from pathlib import Path

import pytest

from ccd.course.build import sources
from ccd.course.handout import write_handout
from ccd.course.notebooks import read_source, solution_regions

ROOT = Path(__file__).resolve().parents[1]


def solution_lines():
    """Every line of every solution region that says something (not `else:` nor `)`)."""
    lines = set()
    for source in sources(ROOT):
        for region in solution_regions(read_source(source), source.stem):
            for line in region.lines:
                text = line.strip().lstrip("#").strip()
                if len(re.sub(r"[\W_]", "", text)) >= 8:
                    lines.add(text)
    return lines


SOLUTION_LINES = solution_lines()


TEXT_FILES = {".ipynb", ".py", ".md", ".js", ".toml", ".txt", ".css"}


def leaks(folder: Path):
    found = []
    for path in sorted(folder.rglob("*")):
        if path.is_file() and path.suffix in TEXT_FILES:
            text = path.read_text(encoding="utf-8")
            found += [f"{path.relative_to(folder)}: {line}" for line in SOLUTION_LINES
                      if line in text]
    return found


def test_there_are_solutions_to_look_for():
    assert len(SOLUTION_LINES) >= 2


def test_no_solution_line_in_the_student_notebooks():
    assert leaks(ROOT / "exercises") == []


@pytest.fixture(scope="module")
def handout(tmp_path_factory):
    return write_handout(ROOT, tmp_path_factory.mktemp("handout") / "course", archive=True)


def test_handout_holds_notebooks_package_readme_and_install_file(handout):
    files = set(handout.files)
    assert {"README.md", "pyproject.toml", "ccd/__init__.py", "ccd/chain.py"} <= files
    notebooks = {f for f in files if f.startswith("notebooks/")}
    assert notebooks == {f"notebooks/{s.stem}.ipynb" for s in sources(ROOT)}
    assert not any(f.startswith(("solutions/", "tests/")) for f in files)
    assert handout.archive.exists()


def test_no_solution_line_anywhere_in_the_handout(handout):
    assert leaks(handout.folder) == []


def test_handout_refuses_a_folder_in_use(tmp_path):
    (tmp_path / "x").write_text("mine")
    with pytest.raises(ValueError, match="not empty"):
        write_handout(ROOT, tmp_path)
