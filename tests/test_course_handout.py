"""No solution reaches a student: not in exercises/, not in the handout."""

import functools
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import nbformat
import pytest

import ccd
from ccd.course.handout import write_handout
from ccd.course.layout import LANGUAGES, CourseError, edition, sources
from ccd.course.notebooks import read_source, solution_regions

ROOT = Path(__file__).resolve().parents[1]


@functools.cache
def solution_lines() -> frozenset[str]:
    """Every line of every solution region that says something (not `else:` nor `)`).

    Read once, when a test first needs them (not when pytest collects the file: each
    worker of pytest-xdist collects every file, and only one runs these tests)."""
    lines = set()
    editions = [edition(ROOT / "notebooks", language) for language in LANGUAGES]
    for source in (folder / english.name for english in sources(ROOT) for folder in editions):
        for region in solution_regions(read_source(source), source.stem):
            for line in region.lines:
                text = line.strip().lstrip("#").strip()
                if len(re.sub(r"[\W_]", "", text)) >= 8:
                    lines.add(text)
    return frozenset(lines)


TEXT_FILES = {".ipynb", ".py", ".md", ".js", ".toml", ".txt", ".css"}


def tracked_or_kept(folder: Path) -> list[Path]:
    """The files of `folder` that git does not ignore (all of them outside a git work tree).

    A student who runs JupyterLab in exercises/ leaves .ipynb_checkpoints/ there: git ignores
    it and so does the handout, and so must the leak test.
    """
    listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                            cwd=folder, capture_output=True, check=False)
    if listed.returncode != 0:
        return sorted(path for path in folder.rglob("*") if path.is_file())
    names = [name for name in listed.stdout.decode("utf-8").split("\0") if name]
    return sorted(path for path in (folder / name for name in names) if path.is_file())


def leaks(folder: Path):
    found = []
    for path in tracked_or_kept(folder):
        if path.suffix in TEXT_FILES:
            text = path.read_text(encoding="utf-8")
            found += [f"{path.relative_to(folder)}: {line}" for line in solution_lines()
                      if line in text]
    return found


def test_there_are_solutions_to_look_for_in_both_editions():
    assert len(solution_lines()) >= 2
    assert any("é" in line or "è" in line for line in solution_lines())  # the French answers


def test_no_solution_line_in_the_student_notebooks_of_either_edition():
    assert (ROOT / "exercises" / "fr" / "03_ccd_2d.ipynb") in tracked_or_kept(ROOT / "exercises")
    assert leaks(ROOT / "exercises") == []


def test_the_leak_test_ignores_what_git_ignores_and_nothing_else(tmp_path):
    line = next(iter(solution_lines()))
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True)
    (tmp_path / ".gitignore").write_text(".ipynb_checkpoints/\n")
    (tmp_path / ".ipynb_checkpoints").mkdir()
    (tmp_path / ".ipynb_checkpoints" / "03_ccd_2d-checkpoint.ipynb").write_text(line)
    (tmp_path / "03_ccd_2d.ipynb").write_text("# YOUR CODE HERE")
    assert leaks(tmp_path) == []
    (tmp_path / "new.md").write_text(line)  # untracked but not ignored: scanned
    assert leaks(tmp_path) == [f"new.md: {line}"]


@pytest.fixture(scope="module", params=LANGUAGES)
def handout(request, tmp_path_factory):
    return write_handout(ROOT, tmp_path_factory.mktemp("handout") / "course", archive=True,
                         language=request.param)


def test_handout_holds_notebooks_package_readme_and_install_file(handout):
    files = set(handout.files)
    assert {"README.md", "pyproject.toml", "ccd/__init__.py", "ccd/chain.py"} <= files
    notebooks = {f for f in files if f.startswith("notebooks/")}
    assert notebooks == {f"notebooks/{s.stem}.ipynb" for s in sources(ROOT)}
    assert not any(f.startswith(("solutions/", "tests/")) for f in files)
    assert handout.archive.exists()


def test_the_zip_unzips_into_one_folder_named_as_the_handout(handout, tmp_path):
    with zipfile.ZipFile(handout.archive) as bundle:
        names = bundle.namelist()
        bundle.extractall(tmp_path)
    assert sorted(names) == sorted(f"course/{name}" for name in handout.files)
    assert [p.name for p in tmp_path.iterdir()] == ["course"]
    assert (tmp_path / "course" / "README.md").read_bytes() == \
        (handout.folder / "README.md").read_bytes()


def chosen_language(notebook: Path) -> str:
    """The language the notebook's first code cell chooses."""
    cells = nbformat.read(notebook, as_version=4).cells
    first = next(cell.source for cell in cells if cell.cell_type == "code")
    return re.search(r'use_language\("(\w+)"\)', first).group(1)


def language_of(handout) -> str:
    return chosen_language(handout.folder / "notebooks" / "01_clock_hand.ipynb")


def test_the_handout_is_in_one_language_readme_included(handout):
    readme = (handout.folder / "README.md").read_text(encoding="utf-8")
    for name in (f"notebooks/{s.stem}.ipynb" for s in sources(ROOT)):
        assert chosen_language(handout.folder / name) == language_of(handout), name
    if language_of(handout) == "fr":
        assert "# VOTRE CODE ICI" in readme and "Les notebooks" in readme
    else:
        assert "# YOUR CODE HERE" in readme and "The notebooks" in readme


def test_the_handout_command_writes_the_french_edition(tmp_path, run_command):
    done = run_command([sys.executable, "-m", "ccd", "handout", str(tmp_path / "cours"),
                        "--lang", "fr", "--root", str(ROOT)])
    assert done.returncode == 0, done.stderr
    text = (tmp_path / "cours" / "notebooks" / "03_ccd_2d.ipynb").read_text(encoding="utf-8")
    assert "# VOTRE CODE ICI" in text and "YOUR CODE HERE" not in text


def test_no_solution_line_anywhere_in_the_handout(handout):
    assert leaks(handout.folder) == []


def test_handout_refuses_a_folder_in_use_and_leaves_it_as_it_was(tmp_path):
    (tmp_path / "x").write_text("mine")
    with pytest.raises(CourseError, match="not empty"):
        write_handout(ROOT, tmp_path)
    assert [p.name for p in tmp_path.iterdir()] == ["x"]
    assert (tmp_path / "x").read_text() == "mine"


def test_handout_goes_into_an_empty_folder(tmp_path):
    (tmp_path / "course").mkdir()
    handout = write_handout(ROOT, tmp_path / "course")
    assert (tmp_path / "course" / "README.md").is_file() and "README.md" in handout.files
    assert [p.name for p in tmp_path.iterdir()] == ["course"]  # no staging folder left


def test_handout_never_replaces_an_existing_zip(tmp_path):
    (tmp_path / "course.zip").write_text("last year's")
    with pytest.raises(CourseError, match="course.zip exists already"):
        write_handout(ROOT, tmp_path / "course", archive=True)
    assert (tmp_path / "course.zip").read_text() == "last year's"
    assert [p.name for p in tmp_path.iterdir()] == ["course.zip"]


def test_handout_refuses_a_file_as_its_folder(tmp_path):
    (tmp_path / "course").write_text("mine")
    with pytest.raises(CourseError, match="is a file"):
        write_handout(ROOT, tmp_path / "course")
    assert (tmp_path / "course").read_text() == "mine"


@pytest.mark.parametrize("inside", [".", "handout", "ccd/handout", "exercises"])
def test_handout_refuses_a_folder_inside_the_repository(inside):
    before = sorted(p.name for p in ROOT.iterdir())
    with pytest.raises(CourseError, match="inside the (course repository|ccd package)"):
        write_handout(ROOT, ROOT / inside, archive=True)
    assert sorted(p.name for p in ROOT.iterdir()) == before
    assert not (ROOT / "ccd" / "handout").exists()


def test_handout_refuses_a_folder_inside_the_installed_package(tmp_path):
    copy = tmp_path / "clone"
    for name in ("exercises", "ccd"):
        shutil.copytree(ROOT / name, copy / name)
    shutil.copy2(ROOT / "pyproject.toml", copy / "pyproject.toml")
    with pytest.raises(CourseError, match="inside the ccd package"):
        write_handout(copy, Path(ccd.__file__).parent / "handout")


def test_handout_needs_an_existing_parent_folder(tmp_path):
    with pytest.raises(CourseError, match="is not a folder"):
        write_handout(ROOT, tmp_path / "no" / "such" / "course")
    assert list(tmp_path.iterdir()) == []


def test_handout_outside_a_clone_of_the_course_is_an_error(tmp_path):
    with pytest.raises(CourseError, match="not a clone of the course"):
        write_handout(tmp_path, tmp_path / "course")


def test_handout_that_fails_midway_leaves_nothing_behind(tmp_path, monkeypatch):
    def full_disk(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("ccd.course.handout.shutil.copytree", full_disk)
    with pytest.raises(CourseError, match="No space left"):
        write_handout(ROOT, tmp_path / "course", archive=True)
    assert list(tmp_path.iterdir()) == []


def answers_in(run_command, folder: Path, scratch: Path, package: str = "ccd") -> list[str]:
    """What tests/handout_answers.py finds in the ``ccd`` of `folder` (or in its subpackage
    `package`): the functions that pass the check of a function the student writes. It runs
    in `scratch`, so that a function called with a check's arguments writes nothing elsewhere.
    """
    script = Path(__file__).with_name("handout_answers.py")
    done = run_command([sys.executable, str(script), package], cwd=scratch,
                       env={**os.environ, "PYTHONPATH": str(folder)})
    assert done.returncode == 0, done.stderr
    first, *found = done.stdout.splitlines()
    assert first == f"ccd from {folder / 'ccd'}"  # that folder's package, not another
    return found


def test_no_function_of_the_handout_passes_the_check_of_an_exercise(tmp_path, run_command):
    """Behaviour, not text: a helper of the checks that answers an exercise is a leak too.

    (The package is the same in both editions' handouts: one is enough.)
    """
    handout = write_handout(ROOT, tmp_path / "course")
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    assert answers_in(run_command, handout.folder, scratch) == []
    assert list(scratch.iterdir()) == []


def test_the_behavioural_leak_test_finds_the_answers_of_the_reference_ccd(tmp_path, run_command):
    """Where the answers are (the reference CCD, never handed out), the test finds them."""
    found = answers_in(run_command, ROOT, tmp_path, "ccd.solvers")
    steps = [f"ccd.solvers.ccd.{step} passes check({name})"  # the same sweep in 2D and 3D
             for step in ("ccd_step_2d", "ccd_step_3d") for name in ("ccd_step_2d", "ccd_step_3d")]
    assert sorted(found) == sorted([
        "ccd.solvers.ccd.angle_2d passes check(compute_angle_2d)",
        "ccd.solvers.ccd.rotation_3d passes check(compute_rotation_3d)",
        "ccd.solvers.ccd.ccd_step_2d_limited passes check(ccd_step_2d_limited)", *steps])


def test_the_reference_ccd_is_not_handed_out(handout):
    assert "ccd/solvers/ccd.py" not in handout.files
    assert "ccd/solvers/batch.py" in handout.files  # notebook 05's batch solver is


def test_the_handout_ships_the_compiled_catalogues_of_messages_not_their_sources(handout):
    files = set(handout.files)
    assert {f"ccd/messages/locale/{code}/LC_MESSAGES/ccd.mo" for code in LANGUAGES} <= files
    assert not any(f.endswith((".po", ".pot")) for f in files)


def test_the_handed_out_package_speaks_french_without_babel(handout):
    """The student's package reads the compiled catalogues with the standard library."""
    code = ("import sys; sys.modules['babel'] = None\n"
            "from ccd.messages import LOCALE, counted, say, speaking\n"
            "print(LOCALE)\n"
            "with speaking('fr'):\n"
            "    print(say('checks.case.random'), counted('scenes.race.frames', 0, count=0))\n")
    shown = subprocess.run([sys.executable, "-c", code], cwd=handout.folder, text=True,
                           capture_output=True, check=True)
    assert shown.stdout == f"{handout.folder / 'ccd/messages/locale'}\naléatoire 0 image\n"


def test_the_install_file_packages_every_compiled_catalogue():
    tomllib = pytest.importorskip("tomllib")
    data = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    patterns = data["tool"]["setuptools"]["package-data"]["ccd"]
    catalogues = sorted((ROOT / "ccd").glob("messages/locale/*/LC_MESSAGES/*.mo"))
    assert len(catalogues) == len(LANGUAGES)
    assert all(any(mo.relative_to(ROOT / "ccd").match(pattern) for pattern in patterns)
               for mo in catalogues)
