"""The student handout: what a teacher gives out, with no solution in it.

``python -m ccd handout DEST`` writes the student notebooks (from ``exercises/``),
the ``ccd`` package, a student README and the install file (``pyproject.toml``);
``--lang fr`` writes the French edition (the notebooks of ``exercises/fr/``, the README in
French), with the same layout.
It never overwrites nor deletes a file: DEST must be new (or an empty folder) and
outside the repository and the package, ``DEST.zip`` must not exist. The handout is
written in a hidden folder beside DEST and renamed DEST once whole.
"""

from __future__ import annotations

import shutil
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path

import ccd

from .layout import ENGLISH, EXERCISES, INSTALL_FILE, PACKAGE, CourseError, course_root, edition

STUDENT_README = Path(__file__).with_name("STUDENT_README.md")


def in_language(document: Path, language: str) -> Path:
    """The edition of one of the course's documents in `language` (``NAME.fr.md`` beside
    ``NAME.md``).

    Examples
    --------
    >>> in_language(STUDENT_README, "fr").name
    'STUDENT_README.fr.md'
    """
    return document if language == ENGLISH else document.with_suffix(f".{language}.md")
REFERENCE_CCD = "ccd.py"
"""ccd/solvers/ccd.py, the package's reference CCD: the answers to notebooks 03 to 05 (and
the course's helpers that judge a step again where grading runs), so never handed out
(nothing a student's notebook runs imports it; tests/test_course_handout.py checks that no
function of the handout passes the check of an exercise)."""

SOURCES_OF_MESSAGES = ("*.po", "*.pot")
"""The translators' catalogues, left out: the package reads the compiled ones (``*.mo``)."""


def _skip(folder: str, names: list[str]) -> set[str]:
    skipped = set(shutil.ignore_patterns("__pycache__", "*.pyc", ".ipynb_checkpoints",
                                         *SOURCES_OF_MESSAGES)(folder, names))
    if Path(folder).name == "solvers" and Path(folder).parent.name == PACKAGE:
        skipped.add(REFERENCE_CCD)
    return skipped


@dataclass(frozen=True)
class Handout:
    """Where the handout was written and the files it holds (relative paths)."""

    folder: Path
    files: tuple[str, ...]
    archive: Path | None = None


def write_handout(root: Path, dest: Path, archive: bool = False,
                  language: str = ENGLISH) -> Handout:
    """Write the student handout of the course found in `root` into the folder `dest`.

    Parameters
    ----------
    root : Path
        The repository's root (with ``exercises/``, ``ccd/``, ``pyproject.toml``).
    dest : Path
        A new folder (or an empty one) outside the repository and the package.
    archive : bool
        Also write ``dest.zip``, which must not exist (it unzips into one folder, ``dest``).
    language : str
        The edition handed out: ``"en"`` (``exercises/``) or ``"fr"`` (``exercises/fr/``).

    Raises
    ------
    CourseError
        When `root` is not a clone of the course or `dest` is refused; nothing is written.
    """
    root = course_root(root, (EXERCISES, PACKAGE, INSTALL_FILE))
    dest = Path(dest).expanduser().resolve()
    zipped = dest.with_name(dest.name + ".zip") if archive else None
    notebooks = _student_notebooks(edition(root / EXERCISES, language))
    refuse(dest, zipped, root)
    made: list[Path] = []  # what this call created, and only that, is removed on failure
    try:
        files = _write_whole(dest, zipped, root, notebooks, language, made)
    except OSError as error:
        remove_made(made)
        raise CourseError(f"could not write the handout in {dest}: {error}") from error
    return Handout(dest, files, zipped)


def _write_whole(dest: Path, zipped: Path | None, root: Path, notebooks: list[Path],
                 language: str, made: list[Path]) -> tuple[str, ...]:
    """Write the handout in a hidden folder beside `dest`, zip it, then rename it `dest`."""
    staging = Path(tempfile.mkdtemp(prefix=f".{dest.name}.partial-", dir=dest.parent))
    made.append(staging)
    _fill(staging, root, notebooks, language)
    files = tuple(sorted(str(p.relative_to(staging)) for p in staging.rglob("*") if p.is_file()))
    if zipped:
        _zip(staging, files, zipped, made)
    if dest.exists():
        dest.rmdir()  # an empty folder (checked): rmdir cannot delete a file
    staging.rename(dest)
    made.remove(staging)
    return files


def remove_made(made: list[Path]) -> None:
    """Remove what a failed write made (`made`: the paths it created, in order)."""
    for path in reversed(made):
        if path.is_dir():
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)


def _student_notebooks(folder: Path) -> list[Path]:
    found = sorted(folder.glob("*.ipynb"))
    if not found:
        raise CourseError(f"no student notebooks in {folder}: run `python -m ccd build`")
    return found


def refuse(dest: Path, zipped: Path | None, root: Path, what: str = "handout") -> None:
    """Raise a `CourseError` saying why `dest` (or `zipped`) cannot take the `what`."""
    package = Path(ccd.__file__).resolve().parent
    for home, name in ((package, "the ccd package"), (root, "the course repository")):
        if dest == home or home in dest.parents:
            raise CourseError(f"{dest} is inside {name} ({home}): choose a folder outside it")
    if dest.is_file():
        raise CourseError(f"{dest} is a file: choose a new folder")
    if dest.is_dir() and any(dest.iterdir()):
        raise CourseError(f"the {what} folder {dest} is not empty: choose a new one")
    if not dest.parent.is_dir():
        raise CourseError(f"{dest.parent} is not a folder: create it first, or choose another")
    if zipped and zipped.exists():
        raise CourseError(f"{zipped} exists already: move it away, or choose another DEST")


def _fill(folder: Path, root: Path, notebooks: list[Path], language: str) -> None:
    (folder / "notebooks").mkdir()
    for notebook in notebooks:
        shutil.copy2(notebook, folder / "notebooks" / notebook.name)
    shutil.copytree(root / PACKAGE, folder / PACKAGE, ignore=_skip)
    shutil.copy2(root / INSTALL_FILE, folder / INSTALL_FILE)
    shutil.copy2(in_language(STUDENT_README, language), folder / "README.md")


def _zip(folder: Path, files: tuple[str, ...], archive: Path, made: list[Path]) -> None:
    """Write `files` of `folder` into `archive`, in one top-level folder named as the
    handout (``DEST.zip`` unzips into ``DEST/``, never scattered in the current folder);
    mode "x" fails rather than replace a file."""
    top = archive.name.removesuffix(".zip")
    with zipfile.ZipFile(archive, "x", compression=zipfile.ZIP_DEFLATED) as bundle:
        made.append(archive)
        for name in files:
            bundle.write(folder / name, f"{top}/{name}")
