"""Where things are in a clone of the course, and the one error the command line reports.

A clone holds the sources (``notebooks/NN_name.py``, their French edition in
``notebooks/fr/``), the generated student and teacher notebooks (``exercises/``,
``solutions/``, each with its ``fr/``), the package (``ccd/``) and its
install file (``pyproject.toml``). This module imports nothing heavy, so that
``python -m ccd handout`` works without the teacher extra (nbgrader).
"""

from __future__ import annotations

from pathlib import Path

from ..messages import DEFAULT, LANGUAGES

SOURCES = "notebooks"
EXERCISES = "exercises"
SOLUTIONS = "solutions"
PACKAGE = "ccd"
INSTALL_FILE = "pyproject.toml"
ENGLISH = DEFAULT
"""The sources' own language; the editions are the languages of :mod:`ccd.messages`."""


class CourseError(Exception):
    """A problem with what the user asked for, reported in one line, without a traceback."""


def course_root(root: Path, needs: tuple[str, ...]) -> Path:
    """`root` made absolute, once it is known to hold every entry of `needs`.

    Examples
    --------
    >>> course_root(Path("/nowhere"), (SOURCES,))
    Traceback (most recent call last):
    ...
    ccd.course.layout.CourseError: /nowhere is not a clone of the course (no notebooks): run \
this in the course's folder, or give --root
    """
    root = Path(root).resolve()
    missing = [name for name in needs if not (root / name).exists()]
    if missing:
        raise CourseError(f"{root} is not a clone of the course (no {', '.join(missing)}): "
                          "run this in the course's folder, or give --root")
    return root


def sources(root: Path) -> list[Path]:
    """The source notebooks of the course, in order (``notebooks/NN_name.py``, English)."""
    found = sorted((course_root(root, (SOURCES,)) / SOURCES).glob("[0-9][0-9]_*.py"))
    if not found:
        raise CourseError(f"no source notebooks (NN_name.py) in {Path(root) / SOURCES}")
    return found


def edition(folder: Path, language: str) -> Path:
    """The folder of the edition in `language` inside `folder` (``notebooks/``,
    ``exercises/`` or ``solutions/``): the folder itself for English, ``fr/`` in it for French.

    Examples
    --------
    >>> edition(Path("exercises"), "fr"), edition(Path("exercises"), "en")
    (PosixPath('exercises/fr'), PosixPath('exercises'))
    """
    if language not in LANGUAGES:
        raise CourseError(f"the course has no edition in {language!r}: choose one of "
                          f"{', '.join(LANGUAGES)}")
    return folder if language == ENGLISH else folder / language
