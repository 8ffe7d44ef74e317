"""The teacher kit: an nbgrader course directory, ready to grade the course.

``python -m ccd teacher-kit DEST`` writes (``--lang fr``: the French edition, from
``solutions/fr/``, with French stubs, README and messages)::

    DEST/nbgrader_config.py          course id, cell time limit, the course's markers
    DEST/source/<assignment>/*.ipynb nbgrader's source notebooks (the solutions, no outputs)
    DEST/README.md                   the commands from the kit to the grades, the points
    DEST/not_graded.py               lists the submissions autograde could not grade
    DEST/gradebook.py                the class's gradebook CSV, from nbgrader's export
    DEST/students_nbgrader_config.py the exchange, for the students' environment (exchange.py)

The source notebooks are ``solutions/`` less their outputs: the same build made
``exercises/``, which nbgrader's ``generate_assignment`` releases again, cell by cell
(a test holds it). Notebooks that read one another stay in one assignment: notebook 04
reads the student's functions from ``03_ccd_2d.ipynb``. Notebook 00 has no graded cell:
it travels with the first assignment, so that the students fetch it too. Like the handout,
the kit never writes over a file: DEST must be new (or an empty folder), outside the
repository.
"""

from __future__ import annotations

import copy
import tempfile
from dataclasses import dataclass
from pathlib import Path
from string import Template

import nbformat

from .. import time_policy
from ..messages import say, speaking, template
from .exchange import COURSE_ID as COURSE_ID  # the kit's default, re-exported
from .exchange import Exchange, add_exchange
from .feedback_labels import feedback_config
from .handout import in_language, refuse, remove_made
from .layout import ENGLISH, SOLUTIONS, CourseError, course_root, edition
from .markers import NBVAL_CHECK, nbgrader_config

CELL_TIMEOUT = time_policy.GRADING_CELL
"""Seconds nbgrader lets a cell run (:mod:`ccd.time_policy`)."""
ASSIGNMENTS = {
    "clock_hand": ("00_start_here", "01_clock_hand"),
    "chains_2d": ("02_chains_2d",),
    "ccd": ("03_ccd_2d", "04_ccd_3d"),
    "beyond": ("05_beyond",),
}
"""The kit's assignments and their notebooks. 04 reads the functions of 03, so they are
handed in together; 05 reads them too, but only for its figures (its graded step is
judged with the course's angle function when the student's is missing): it stands alone."""
OPTIONAL_READS = {"05_beyond": ("03_ccd_2d",)}
"""Notebooks an assignment's notebook reads when they are there (calm notes otherwise)."""
README = Path(__file__).with_name("KIT_README.md")
NOT_GRADED = Path(__file__).with_name("not_graded.py")
GRADEBOOK = Path(__file__).with_name("gradebook.py")

CONFIG = Template('''"""$doc"""

c = get_config()  # noqa: F821 - nbgrader defines it

c.CourseDirectory.course_id = "$course_id"
$timeout_comment
c.Execute.timeout = $timeout
$markers_comment
$markers
''')


@dataclass(frozen=True)
class Kit:
    """Where the kit was written and the files it holds (relative paths)."""

    folder: Path
    files: tuple[str, ...]


def write_kit(root: Path, dest: Path, language: str = ENGLISH,
              exchange: Exchange | None = None) -> Kit:
    """Write the nbgrader course directory of the course found in `root` into `dest`, in
    the edition `language` (``"en"`` or ``"fr"``), with nbgrader's `exchange` (default:
    a hub's, :mod:`.exchange`).

    Raises
    ------
    CourseError
        When `root` is not a clone of the course (built), or `dest` is refused;
        nothing is written then.
    """
    root = course_root(root, (SOLUTIONS,))
    dest = Path(dest).expanduser().resolve()
    notebooks = kit_notebooks(root, language)
    refuse(dest, None, root, "teacher kit")
    made: list[Path] = []
    try:
        staging = Path(tempfile.mkdtemp(prefix=f".{dest.name}.partial-", dir=dest.parent))
        made.append(staging)
        with speaking(language):
            _fill(staging, notebooks, language, (exchange or Exchange()).placed(dest))
        files = tuple(sorted(str(p.relative_to(staging))
                             for p in staging.rglob("*") if p.is_file()))
        if dest.exists():
            dest.rmdir()  # an empty folder (checked): rmdir cannot delete a file
        staging.rename(dest)
    except OSError as error:
        remove_made(made)
        raise CourseError(f"could not write the teacher kit in {dest}: {error}") from error
    return Kit(dest, files)


def kit_notebooks(root: Path, language: str = ENGLISH) -> dict[str, nbformat.NotebookNode]:
    """nbgrader's source notebooks, by their path in the kit (``source/<assignment>/…``)."""
    found = {}
    for assignment, names in ASSIGNMENTS.items():
        for name in names:
            path = edition(root / SOLUTIONS, language) / f"{name}.ipynb"
            if not path.exists():
                raise CourseError(f"no {path}: run `python -m ccd build`")
            found[f"source/{assignment}/{name}.ipynb"] = source_notebook(
                nbformat.read(path, as_version=4))
    return found


def source_notebook(solution: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """A solution notebook as nbgrader's source: no outputs, no execution counts, no nbval tag."""
    notebook = copy.deepcopy(solution)
    for cell in notebook.cells:
        tags = [tag for tag in cell.metadata.get("tags", []) if tag != NBVAL_CHECK]
        if tags:
            cell.metadata["tags"] = tags
        else:
            cell.metadata.pop("tags", None)
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    return notebook


def points_table(notebooks: dict[str, nbformat.NotebookNode]) -> str:
    """The kit's Markdown table of the graded cells: assignment, notebook, cell, points."""
    rows = [say("course.kit.points_header"), "|---|---|---|---|---|"]
    for path, notebook in notebooks.items():
        _, assignment, name = path.split("/")
        for cell in notebook.cells:
            meta = cell.metadata.get("nbgrader", {})
            if meta.get("grade"):
                how = say("course.kit.by_hand" if meta["solution"] else "course.kit.autograde")
                rows.append(f"| {assignment} | {name} | `{meta['grade_id']}` | "
                            f"{meta['points']:g} | {how} |")
    return "\n".join(rows)


def _fill(folder: Path, notebooks: dict[str, nbformat.NotebookNode], language: str,
          exchange: Exchange) -> None:
    for path, notebook in notebooks.items():
        (folder / path).parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(notebook, folder / path)
    settings = {"course_id": exchange.course_id, "timeout": CELL_TIMEOUT}
    config = CONFIG.substitute(settings, markers=_markers(language),
                               **_config_comments(exchange.course_id))
    config += feedback_config(language) + "\n"
    (folder / "nbgrader_config.py").write_text(config, encoding="utf-8")
    add_exchange(folder, exchange)
    assignments = "\n".join(f"- `{name}`: {', '.join(f'`{n}.ipynb`' for n in names)}"
                            for name, names in ASSIGNMENTS.items())
    readme = Template(in_language(README, language).read_text(encoding="utf-8")).substitute(
        settings, assignments=assignments, points=points_table(notebooks))
    (folder / "README.md").write_text(readme, encoding="utf-8")
    (folder / NOT_GRADED.name).write_text(not_graded_script(), encoding="utf-8")
    (folder / GRADEBOOK.name).write_text(gradebook_script(), encoding="utf-8")


def _config_comments(course_id: str) -> dict[str, str]:
    """The docstring and comments of nbgrader_config.py, in the current language."""
    return {"doc": say("course.kit.config_doc", course_id=course_id),
            "timeout_comment": say("course.kit.config_timeout"),
            "markers_comment": say("course.kit.config_markers")}


def not_graded_script() -> str:
    """``not_graded.py`` with its words in the current language (it runs without ccd, so
    the kit writes them into it)."""
    from . import not_graded

    words = {name: template(f"course.not_graded.{name}") for name in not_graded.TEXT}
    return _script_in_language(NOT_GRADED, not_graded.TEXT, words)


def gradebook_script() -> str:
    """``gradebook.py`` (:mod:`.gradebook`, which reads ``not_graded.py`` beside it) with
    its words (its CSV's header) in the current language."""
    from . import gradebook

    words = {name: template(f"course.gradebook.{name}") for name in gradebook.TEXT}
    return _script_in_language(GRADEBOOK, gradebook.TEXT, words)


def _script_in_language(script: Path, english: dict[str, str], words: dict[str, str]) -> str:
    """The source of a kit script whose one-line ``TEXT = {...}`` dict (`english`) is
    replaced by `words`, the catalogue's in the current language."""
    source = script.read_text(encoding="utf-8")
    line = f"TEXT = {english!r}"
    if line not in source:
        raise CourseError(f"{script.name}: its TEXT must be one line of a dict")
    return source.replace(line, f"TEXT = {words!r}")


def _markers(language: str) -> str:
    """The lines of nbgrader_config.py that set :func:`~.markers.nbgrader_config`."""
    return "\n".join(f"c.{section}.{name} = {value!r}"
                     for section, values in nbgrader_config(language).items()
                     for name, value in values.items())
