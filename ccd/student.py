"""What a notebook shows of the student's functions: ``try_it`` and ``functions_from``.

Both run the student's code through the one guarded call of :mod:`ccd.sandbox`; what went
wrong is said by :attr:`StudentError.summary`, in the notebook's language (:mod:`ccd.messages`).
A function read from another notebook is checked first (:func:`ccd.check`, which calls it
through the same guard): one that fails its check says so wherever it is used.
"""

from __future__ import annotations

import ast
import functools
import json
import linecache
import os
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import time_policy
from .checks import check
from .checks.statuses import FAILED
from .messages import say
from .palette import PALETTE
from .sandbox import (  # noqa: F401
    FAILS_THERE,
    NOT_WRITTEN_THERE,
    UNREADABLE_THERE,
    Outcome,
    StudentError,
    call_student,
    describe_error,
)

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


@dataclass(frozen=True)
class Status:
    """A one-line status shown in a notebook instead of a traceback.

    `calm` statuses (a function not written yet) are shown in calm blue, the others in red.
    """

    text: str
    calm: bool

    def __repr__(self) -> str:
        return self.text

    def _repr_html_(self) -> str:
        import html

        colour = PALETTE.calm if self.calm else PALETTE.error
        return f'<span style="color:{colour}">{html.escape(self.text)}</span>'


def try_it(function: Callable, *args):
    """Call the student's `function` on `args` and show what it returns, or what went wrong.

    In a notebook, ``try_it(clock_inverse, 0, -1)`` shows the value (numpy scalars as
    plain numbers), or a friendly :class:`Status` (never a traceback) when the function
    is unwritten or raises.

    Examples
    --------
    >>> try_it(abs, np.float64(-2.5))
    2.5
    >>> def unwritten(x):
    ...     raise NotImplementedError()
    >>> try_it(unwritten, 1)
    ✎ unwritten is not implemented yet: write it in its cell, run the cell, then try again.
    """
    outcome = call_student(function, *args)
    if outcome.printed:  # what the student printed to debug, shown as they expect
        print(outcome.printed, end="" if outcome.printed.endswith("\n") else "\n")
    if outcome.ok:
        value = outcome.value
        return value.item() if isinstance(value, np.generic) else value
    calm = outcome.error.not_implemented
    return Status(("✎ " if calm else "✘ ") + outcome.error.summary, calm=calm)


def functions_from(notebook: str, *names: str) -> dict[str, Callable]:
    """Your functions `names`, as defined in another notebook of the course (as saved).

    Runs the cells of `notebook` that only import modules, then the cells that
    define one of `names`, in a fresh namespace and in the guard: nothing else of that
    notebook runs. Never raises because of that notebook: a function it cannot give (the
    file is missing, the function is not written, its cell has an error) is replaced by a
    stand-in with the same name that says so when it is called, so ``try_it`` shows a calm
    status instead of a traceback. A function that fails its check (:func:`ccd.check`)
    raises, whenever it is called, that it fails there and must be fixed there first (so
    does any function of that notebook that calls it).

    Parameters
    ----------
    notebook : str
        Path of the ``.ipynb`` file, e.g. ``"03_ccd_2d.ipynb"`` (same folder).
    names : str
        The functions wanted, e.g. ``"compute_angle_2d", "ccd_step_2d"``.

    Examples
    --------
    >>> step = functions_from("no_such_notebook.ipynb", "ccd_step_2d")["ccd_step_2d"]
    >>> try_it(step)
    ✘ no_such_notebook.ipynb was not found next to this notebook: save that notebook in this \
folder, then run the cells again from the one that reads no_such_notebook.ipynb.
    """
    file = os.path.basename(notebook)
    try:
        sources = _code_cells(notebook)
    except FileNotFoundError:
        return _stand_ins(names, "student.functions_from.not_found", file)
    except ValueError:  # not JSON, not UTF-8, or no list of cells
        return _stand_ins(names, "student.functions_from.not_a_notebook", file)
    except OSError:  # a folder, a file it may not read
        return _stand_ins(names, "student.functions_from.unreadable", file)
    namespace: dict[str, Any] = {}
    problems = [_run_cell(text, say("student.functions_from.cell", notebook=file, number=k + 1),
                          namespace)
                for k, text in _wanted_cells(sources, names)]
    problem = next((p for p in problems if p), "")
    _refuse_failing(namespace, names, file)
    return {n: _told_where(namespace[n], file, namespace) if callable(namespace.get(n))
            else _stand_in(n, (lambda: problem) if problem else functools.partial(
                say, "student.functions_from.not_written", function=n, notebook=file),
                not_written=not problem)
            for n in names}


def _refuse_failing(namespace: dict, names: tuple[str, ...], notebook: str) -> None:
    """Replace, in `namespace`, each function of `names` that fails its check by one that
    raises :class:`FailsThere` when called (all are checked before any is replaced, so
    that a step is judged with its own helper)."""
    failing = [n for n in names if callable(namespace.get(n))
               and check(namespace[n]).status == FAILED]
    for name in failing:
        namespace[name] = _refused(namespace[name], notebook)


def _refused(function: Callable, notebook: str) -> Callable:
    """`function` of `notebook`, which fails its check: calling it raises that it does."""
    name = function.__name__

    @functools.wraps(function)
    def refused(*args, **kwargs):
        raise FailsThere(say("student.functions_from.fails_check", function=name,
                             notebook=notebook))
    return refused


def _told_where(function: Callable, notebook: str, namespace: dict) -> Callable:
    """`function`, read from `notebook`, saying so when a skeleton of that notebook still
    raises ``NotImplementedError`` (its own cell is in the other notebook, not this one)."""
    @functools.wraps(function)
    def from_notebook(*args, **kwargs):
        try:
            return function(*args, **kwargs)
        except NotImplementedError as unwritten:
            if type(unwritten) is not NotImplementedError:
                raise
            name = _raised_in(unwritten, namespace) or function.__name__
            raise NotWrittenThere(say("student.functions_from.not_written", function=name,
                                      notebook=notebook)) from None
    return from_notebook


def _raised_in(error: BaseException, namespace: dict) -> str | None:
    """The name of the function of `namespace` whose frame raised `error` (the deepest)."""
    frame, found = error.__traceback__, None
    while frame is not None:
        name = frame.tb_frame.f_code.co_name
        if callable(namespace.get(name)):
            found = name
        frame = frame.tb_next
    return found


def _code_cells(notebook: str) -> list[str]:
    # Read as the JSON it is, not with nbformat: importing nbformat's validator (jsonschema)
    # and validating cost a kernel that reads another notebook (04, 05) about 0.2 s of CPU,
    # 2 s with a jsonschema that imports rfc3987-syntax (4.25 and later). Only the code
    # cells' sources are read; a file that is not a notebook is a ValueError.
    with open(notebook, encoding="utf-8") as file:
        found = json.load(file)  # json.JSONDecodeError and UnicodeDecodeError: ValueErrors
    cells = found.get("cells") if isinstance(found, dict) else None
    if not isinstance(cells, list) or not all(isinstance(cell, dict) for cell in cells):
        raise ValueError(f"{notebook}: not a notebook (no list of cells)")
    return [_joined(cell.get("source", "")) for cell in cells if cell.get("cell_type") == "code"]


def _stand_ins(names: tuple[str, ...], key: str, file: str) -> dict[str, Callable]:
    """Every function of `names` replaced by a stand-in saying message `key` of `file`."""
    problem = functools.partial(say, key, notebook=file)
    return {name: _stand_in(name, problem) for name in names}


def _joined(source: str | list[str]) -> str:
    """A cell's source, as the notebook file holds it: one string or a list of lines."""
    return source if isinstance(source, str) else "".join(source)


def _wanted_cells(sources: list[str], names: tuple[str, ...]) -> list[tuple[int, str]]:
    """The imports of every cell, then the cells that define one of `names` (index, text).

    Only the import statements of a cell run (not, say, its ``use_language("fr")``: the
    notebook that reads keeps its own language).
    """
    wanted = [(k, text) for k, text in enumerate(sources)
              if any(re.search(rf"^def {n}\(", text, re.M) for n in names)]
    imports = [(k, text) for k, text in ((k, _imports_of(text)) for k, text in
                                         enumerate(sources)) if text]
    return imports + wanted


def _imports_of(source: str) -> str:
    """The top-level import statements of a cell, as text ('' when it has none or is not
    Python)."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return ""
    found = [ast.get_source_segment(source, node) for node in tree.body
             if isinstance(node, (ast.Import, ast.ImportFrom))]
    return "\n".join(text for text in found if text)


class NotWrittenThere(NotImplementedError):
    """Raised by the stand-in of a function not written yet in the notebook it is read from:
    its message names that notebook."""

    code = NOT_WRITTEN_THERE


class UnreadableThere(LookupError):
    """Raised by the stand-in of a function whose notebook is missing or cannot be read: its
    message says which notebook, and what to do."""

    code = UNREADABLE_THERE


class FailsThere(Exception):
    """Raised by a function read from another notebook where it fails its check: its
    message names that notebook."""

    code = FAILS_THERE


def _stand_in(name: str, problem: Callable[[], str], not_written: bool = False) -> Callable:
    """A function called `name` that raises `problem()` (as not written, if so): the
    sentence is formed when it is called, in the language of that moment."""
    kind = NotWrittenThere if not_written else UnreadableThere

    def stand_in(*args, **kwargs):
        raise kind(problem())

    stand_in.__code__ = stand_in.__code__.replace(co_name=name)  # tracebacks name it so
    stand_in.__name__ = stand_in.__qualname__ = name
    return stand_in


def _run_cell(source: str, name: str, namespace: dict) -> str:
    """Run a cell of another notebook in the guard; "" or what went wrong, in one line."""
    outcome = call_student(_execute, source, name, namespace, limit=time_policy.OTHER_NOTEBOOK_CELL)
    return "" if outcome.ok else say("student.functions_from.cell_failed", cell=name,
                                     problem=outcome.error.exception)


def _execute(source: str, name: str, namespace: dict) -> None:
    exec(_compiled(source, name), namespace)


def _compiled(source: str, name: str):
    """Compile a cell of another notebook so that tracebacks show its own lines."""
    filename = f"<{name}>"
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    return compile(source, filename, "exec")
