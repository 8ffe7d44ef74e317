"""What a notebook shows of the student's functions: ``try_it`` and ``functions_from``.

Both run the student's code through the one guarded call of :mod:`ccd.sandbox`.
"""

from __future__ import annotations

import linecache
import os
import re
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import nbformat
import numpy as np

from .sandbox import Outcome, StudentError, call_student, describe_error  # noqa: F401

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


@dataclass(frozen=True)
class Status:
    """A one-line status shown in a notebook instead of a traceback.

    `calm` statuses (a function not written yet) are shown in grey, the others in red.
    """

    text: str
    calm: bool

    def __repr__(self) -> str:
        return self.text

    def _repr_html_(self) -> str:
        import html

        colour = "#5f6b7a" if self.calm else "#b03a2e"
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
    define one of `names`, in a fresh namespace: nothing else of that notebook runs.

    Parameters
    ----------
    notebook : str
        Path of the ``.ipynb`` file, e.g. ``"03_ccd_2d.ipynb"`` (same folder).
    names : str
        The functions wanted, e.g. ``"compute_angle_2d", "ccd_step_2d"``.

    Raises
    ------
    FileNotFoundError, LookupError
        When the notebook is missing, or does not define one of `names`.
    """
    with warnings.catch_warnings():  # an older notebook's missing cell ids: not the student's
        warnings.simplefilter("ignore")
        cells = nbformat.read(notebook, as_version=4).cells
    sources = [cell.source for cell in cells if cell.cell_type == "code"]
    wanted = [(k, text) for k, text in enumerate(sources)
              if any(re.search(rf"^def {n}\(", text, re.M) for n in names)]
    imports = [(k, text) for k, text in enumerate(sources) if text.strip() and all(
        line.startswith(("import ", "from ")) or not line.strip() for line in text.splitlines())]
    namespace: dict[str, Any] = {}
    for k, text in imports + wanted:
        _run_cell(text, f"{os.path.basename(notebook)}, cell {k + 1}", namespace)
    missing = [n for n in names if not callable(namespace.get(n))]
    if missing:
        raise LookupError(f"{notebook} does not define {', '.join(missing)}")
    return {n: namespace[n] for n in names}


CELL_LIMIT = 10.0
"""Seconds one cell of another notebook may take (imports included)."""


def _run_cell(source: str, name: str, namespace: dict) -> None:
    """Run a cell of another notebook in the guard; its error is raised as a LookupError."""
    outcome = call_student(exec, _compiled(source, name), namespace, limit=CELL_LIMIT)
    if not outcome.ok:
        raise LookupError(f"{name} could not run: {outcome.error.summary}")


def _compiled(source: str, name: str):
    """Compile a cell of another notebook so that tracebacks show its own lines."""
    filename = f"<{name}>"
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    return compile(source, filename, "exec")
