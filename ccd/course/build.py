"""Generate ``exercises/`` (students) and ``solutions/`` (teachers) from ``notebooks/``.

``python -m ccd build`` writes both, in both editions (English in ``exercises/`` and
``solutions/``, French in their ``fr/``, from ``notebooks/`` and ``notebooks/fr/``);
``python -m ccd build --check`` writes nothing and lists every generated notebook that is
stale (its source changed since it was built) or, for a solution, not fully executed.
A French source must be its English source cell for cell, with the same code
(:mod:`ccd.course.editions`): the build refuses it otherwise.

The build also compiles the catalogues of messages (``ccd/messages/locale/*.mo``), and
``--check`` lists what a translator has to review: each French message whose English
changed (or that is not translated), each French Markdown cell whose English cell changed
since it was stamped (:mod:`ccd.messages.catalogues`,
:func:`ccd.course.editions.untranslated_prose`), and a compiled catalogue older than its
``.po``. A plain build lists the reviews too, but does not stop on them.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path

import nbformat
from nbclient import NotebookClient
from nbconvert.preprocessors import ClearOutputPreprocessor

from .. import time_policy
from ..messages import catalogues
from .editions import TRANSLATES, differences, restamped, untranslated_prose
from .layout import (
    ENGLISH,
    EXERCISES,
    LANGUAGES,
    PACKAGE,
    SOLUTIONS,
    SOURCES,
    CourseError,
    edition,
    sources,
)
from .markers import NBVAL_CHECK
from .notebooks import read_source, student_version, teacher_version


class Departure(CourseError):
    """An edition's source missing, or departing from its English source (``build --check``
    lists it with the stale notebooks; a build stops on it)."""


@dataclass
class BuildReport:
    """What a build did, or, with ``check=True``, what it found out of date."""

    written: list[Path] = field(default_factory=list)
    stale: list[str] = field(default_factory=list)
    review: list[str] = field(default_factory=list)
    """What a translator has to review (with ``check=True``, in `stale` too)."""

    @property
    def ok(self) -> bool:
        return not self.stale


def build(root: Path, check: bool = False, execute: bool = True,
          only: str | None = None) -> BuildReport:
    """Build (or, with `check`, verify) every generated notebook of the course.

    Parameters
    ----------
    root : Path
        The repository's root (holding ``notebooks/``).
    check : bool
        Write nothing; report the stale files instead.
    execute : bool
        Execute the teacher notebooks so that they carry their outputs.
    only : str, optional
        Build only the sources whose name contains this text (at least one must).

    Raises
    ------
    CourseError
        When `root` holds no source notebook, or none matches `only`.
    """
    root = Path(root).resolve()
    report = BuildReport()
    for source in chosen_sources(root, only):
        try:
            made = generated_notebooks(root, source)
        except Departure as problem:  # a French source departing from its English one
            if not check:
                raise
            report.stale.append(str(problem))
            continue
        for path, generated in made.items():
            if check:
                report.stale.extend(_problems(path, generated, root))
            else:
                if execute and _is_solution(path, root):
                    path.parent.mkdir(parents=True, exist_ok=True)  # solutions/fr/, the first time
                    generated = execute_notebook(generated, path.parent)
                _write(path, generated)
                report.written.append(path)
        report.review += prose_to_review(root, source)
    _messages(root, check, report)
    return report


def _messages(root: Path, check: bool, report: BuildReport) -> None:
    """Compile the catalogues of messages (with `check`, list those out of date) and list
    the messages to review."""
    locale = messages_folder(root)
    if not locale.is_dir():
        return  # a copy of the notebooks alone (the tests'): no catalogue to look at
    report.review += catalogues.needing_review(locale)
    if check:
        report.stale += catalogues.stale_compiled(locale) + report.review
    else:
        report.written += catalogues.compile_all(locale)


def messages_folder(root: Path) -> Path:
    """The catalogues of messages of the clone `root`: ``ccd/messages/locale/``."""
    return root / PACKAGE / "messages" / "locale"


def prose_to_review(root: Path, source: Path) -> list[str]:
    """The Markdown cells of the editions of `source` whose English changed since they
    were stamped, one line each (none for an edition that departs from the English: the
    build reports that already)."""
    english, found = read_source(source), []
    for language in LANGUAGES[1:]:
        path = edition(root / SOURCES, language) / source.name
        translated = read_source(path) if path.exists() else None
        if translated is None or differences(english, translated, language):
            continue
        name = path.relative_to(root)
        found += [f"{name}: cell {number}: {why}: review it, then `python -m ccd messages "
                  f"stamp {name} --cell {number}`"
                  for number, why in untranslated_prose(english, translated)]
    return found


def stamp_edition(root: Path, path: Path, cells: set[int] | None = None) -> Path:
    """Stamp the Markdown cells of the edition `path` (``notebooks/fr/NN_name.py``; those
    numbered in `cells`, all without it) with the English cells they translate."""
    path = (root / path).resolve()
    english = root / SOURCES / path.name
    if not english.exists() or path.parent == (root / SOURCES).resolve():
        raise CourseError(f"{path} is not an edition of a notebook of {root / SOURCES}")
    try:
        text = restamped(read_source(english), path.read_text(encoding="utf-8"), cells)
    except ValueError as error:
        raise CourseError(f"{path}: {error}") from None
    path.write_text(text, encoding="utf-8")
    return path


def chosen_sources(root: Path, only: str | None) -> list[Path]:
    """The sources of `root` whose name contains `only` (all of them without it)."""
    found = [source for source in sources(root) if not only or only in source.stem]
    if not found:
        raise CourseError(f"no source notebook in {SOURCES}/ has {only!r} in its name")
    return found


def generated_notebooks(root: Path, source: Path) -> dict[Path, nbformat.NotebookNode]:
    """The student and the teacher notebook of every edition of `source`, by where they go."""
    english = read_source(source)
    made = {}
    for language in LANGUAGES:
        notebook = english if language == ENGLISH else translation(root, source, english,
                                                                   language)
        made.update(_editions_of(root, source, notebook, language))
    return made


def translation(root: Path, source: Path, english: nbformat.NotebookNode,
                language: str) -> nbformat.NotebookNode:
    """The source of `source` in `language`, once it is known to match the English one."""
    path = edition(root / SOURCES, language) / source.name
    if not path.exists():
        raise Departure(f"{path.relative_to(root)} is missing: every notebook of "
                          f"{SOURCES}/ has its edition in {language}")
    translated = read_source(path)
    problems = differences(english, translated, language)
    if problems:
        raise Departure(f"{path.relative_to(root)} departs from {source.relative_to(root)}: "
                          + "; ".join(problems[:3]))
    for cell in translated.cells:
        cell.metadata.pop(TRANSLATES, None)  # the stamps are the sources' alone
    return translated


def _editions_of(root: Path, source: Path, notebook: nbformat.NotebookNode,
                 language: str) -> dict[Path, nbformat.NotebookNode]:
    try:
        student = student_version(notebook, language)
    except RuntimeError as error:  # nbgrader's preprocessors on a marker left open or nested
        raise CourseError(f"{source.relative_to(root)} ({language}): {error}") from None
    name = f"{source.stem}.ipynb"
    return {
        edition(root / EXERCISES, language) / name: student,
        edition(root / SOLUTIONS, language) / name: reference_version(teacher_version(notebook)),
    }


def _is_solution(path: Path, root: Path) -> bool:
    return path.relative_to(root).parts[0] == SOLUTIONS


def reference_version(notebook: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """A copy of `notebook` whose code cells nbval compares even in lax mode."""
    tagged = copy.deepcopy(notebook)
    for cell in tagged.cells:
        tags = cell.metadata.get("tags", [])
        if cell.cell_type == "code" and NBVAL_CHECK not in tags:
            cell.metadata["tags"] = [*tags, NBVAL_CHECK]
    return tagged


def execute_notebook(notebook: nbformat.NotebookNode, cwd: Path) -> nbformat.NotebookNode:
    """Run every cell of `notebook` in a fresh kernel, in the folder `cwd` (no timings kept:
    they would change every cell at every build)."""
    client = NotebookClient(copy.deepcopy(notebook), timeout=time_policy.BUILD_CELL,
                            kernel_name="python3", record_timing=False,
                            resources={"metadata": {"path": str(cwd)}})
    executed = client.execute()
    executed.metadata.pop("widgets", None)
    executed.metadata["language_info"] = notebook.metadata.get("language_info", {})
    return executed


def without_outputs(notebook: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """A copy of `notebook` with no outputs, execution counts, timings nor widget state."""
    bare = copy.deepcopy(notebook)
    bare.metadata.pop("widgets", None)
    bare.metadata.get("language_info", {}).pop("version", None)  # the builder's Python
    clear = ClearOutputPreprocessor(remove_metadata_fields={"collapsed", "scrolled", "execution"})
    return clear.preprocess(bare, {})[0]


def _problems(path: Path, generated: nbformat.NotebookNode, root: Path) -> list[str]:
    name = str(path.relative_to(root))
    if not path.exists():
        return [f"{name}: missing"]
    on_disk = nbformat.read(path, as_version=4)
    if _text(without_outputs(on_disk)) != _text(without_outputs(generated)):
        return [f"{name}: stale (its source in {SOURCES}/ changed)"]
    if _is_solution(path, root) and not _fully_executed(on_disk):
        return [f"{name}: not fully executed"]
    return []


def _fully_executed(notebook: nbformat.NotebookNode) -> bool:
    code = [cell for cell in notebook.cells if cell.cell_type == "code"]
    ran = all(cell.execution_count is not None for cell in code)
    failed = any(output.get("output_type") == "error" for cell in code for output in cell.outputs)
    return ran and not failed


def _text(notebook: nbformat.NotebookNode) -> str:
    for index, cell in enumerate(notebook.cells):
        cell["id"] = str(index)
    return nbformat.writes(notebook)


def _write(path: Path, notebook: nbformat.NotebookNode) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    for index, cell in enumerate(notebook.cells):
        cell["id"] = f"{path.stem[:2]}-{index:03d}"
    text = nbformat.writes(notebook)
    path.write_text(text if text.endswith("\n") else text + "\n", encoding="utf-8")
