"""The student handout: what a teacher gives out, with no solution in it.

``python -m ccd handout DEST`` writes the student notebooks (from ``exercises/``),
the ``ccd`` package, a student README and the install file (``pyproject.toml``).
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

from .build import EXERCISES

STUDENT_README = Path(__file__).with_name("STUDENT_README.md")
_SKIP = shutil.ignore_patterns("__pycache__", "*.pyc", ".ipynb_checkpoints")


@dataclass(frozen=True)
class Handout:
    """Where the handout was written and the files it holds (relative paths)."""

    folder: Path
    files: tuple[str, ...]
    archive: Path | None = None


def write_handout(root: Path, dest: Path, archive: bool = False) -> Handout:
    """Write the student handout of the course found in `root` into the folder `dest`.

    Parameters
    ----------
    root : Path
        The repository's root (with ``exercises/``, ``ccd/``, ``pyproject.toml``).
    dest : Path
        An empty or missing folder.
    archive : bool
        Also write ``dest.zip``.
    """
    root, dest = Path(root), Path(dest)
    if dest.exists() and any(dest.iterdir()):
        raise ValueError(f"the handout folder {dest} is not empty: choose a new one")
    exercises = sorted((root / EXERCISES).glob("*.ipynb"))
    if not exercises:
        raise FileNotFoundError(
            f"no student notebooks in {root / EXERCISES}: run `python -m ccd build`")
    (dest / "notebooks").mkdir(parents=True, exist_ok=True)
    for notebook in exercises:
        shutil.copy2(notebook, dest / "notebooks" / notebook.name)
    shutil.copytree(root / "ccd", dest / "ccd", ignore=_SKIP)
    shutil.copy2(root / "pyproject.toml", dest / "pyproject.toml")
    shutil.copy2(STUDENT_README, dest / "README.md")
    files = tuple(sorted(str(p.relative_to(dest)) for p in dest.rglob("*") if p.is_file()))
    zipped = Path(shutil.make_archive(str(dest), "zip", dest)) if archive else None
    return Handout(dest, files, zipped)
