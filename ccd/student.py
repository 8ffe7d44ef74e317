"""Calling the student's functions safely.

Checks and live scenes call code the student wrote. Whatever it does, they must
not crash nor hide the problem: :func:`call_student` runs a function and turns
an exception into a :class:`StudentError` that names the student's own line.
"""

from __future__ import annotations

import json
import linecache
import os
import re
import traceback
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


@dataclass(frozen=True)
class StudentError:
    """What went wrong when the student's function ran.

    Attributes
    ----------
    function : str
        The name of the student's function.
    not_implemented : bool
        True when the function still raises ``NotImplementedError`` (unwritten).
    exception : str
        The exception's type and message, e.g. ``"ZeroDivisionError: division by zero"``.
    line_number : int or None
        The line, in the student's cell, where it was raised.
    line : str
        The text of that line ("" when unknown).
    """

    function: str
    not_implemented: bool
    exception: str
    line_number: int | None = None
    line: str = ""

    @property
    def summary(self) -> str:
        """One sentence for a status line.

        Examples
        --------
        >>> StudentError("clock_forward", True, "NotImplementedError").summary
        'clock_forward is not implemented yet: write it in its cell, run the cell, then try again.'
        """
        if self.not_implemented:
            return (f"{self.function} is not implemented yet: write it in its cell, "
                    "run the cell, then try again.")
        where = f" at line {self.line_number}: {self.line}" if self.line_number else ""
        return f"{self.function} raised {self.exception}{where}"


@dataclass(frozen=True)
class Outcome:
    """The result of :func:`call_student`: a `value`, or an `error`."""

    value: Any = None
    error: StudentError | None = None

    @property
    def ok(self) -> bool:
        return self.error is None


def call_student(function: Callable, *args, **kwargs) -> Outcome:
    """Call ``function(*args, **kwargs)``; never raise because of the student's code.

    Warnings (NumPy's "invalid value encountered in arccos", …) are silenced: a check
    or a scene names the NaN they announce, instead of a red block under the cell.

    Examples
    --------
    >>> call_student(abs, -2).value
    2
    >>> def unwritten(x):
    ...     raise NotImplementedError()
    >>> call_student(unwritten, 1).error.not_implemented
    True
    """
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")  # checks and scenes report NaNs; nothing printed
            return Outcome(value=function(*args, **kwargs))
    except Exception as exc:  # the student's code may raise anything
        return Outcome(error=describe_error(function, exc))


def describe_error(function: Callable, exc: BaseException) -> StudentError:
    """Build the :class:`StudentError` for `exc`, raised while `function` ran."""
    name = getattr(function, "__name__", repr(function))
    if isinstance(exc, NotImplementedError):
        name = _raising_function(exc) or name
    number, text = _student_line(exc)
    return StudentError(
        function=name,
        not_implemented=isinstance(exc, NotImplementedError),
        exception="".join(traceback.format_exception_only(type(exc), exc)).strip(),
        line_number=number,
        line=text,
    )


def _student_line(exc: BaseException) -> tuple[int | None, str]:
    """The deepest frame of the traceback that is not in this package nor a library."""
    found: tuple[int | None, str] = (None, "")
    for frame in traceback.extract_tb(exc.__traceback__):
        if _is_student_file(frame.filename):
            text = frame.line or linecache.getline(frame.filename, frame.lineno or 0)
            found = (frame.lineno, text.strip())
    return found


def _raising_function(exc: BaseException) -> str | None:
    """The name of the function in which `exc` was raised."""
    frames = traceback.extract_tb(exc.__traceback__)
    return frames[-1].name if frames and frames[-1].name != "<module>" else None


def _is_student_file(filename: str) -> bool:
    path = os.path.abspath(filename)
    library = ("site-packages" in path or "dist-packages" in path
               or path.startswith(os.path.dirname(os.__file__)))
    return not path.startswith(_PACKAGE_DIR) and not library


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
    with open(notebook, encoding="utf-8") as file:
        cells = [c for c in json.load(file)["cells"] if c["cell_type"] == "code"]
    sources = ["".join(c["source"]) for c in cells]
    wanted = [s for s in sources if any(re.search(rf"^def {n}\(", s, re.M) for n in names)]
    imports = [s for s in sources if s.strip() and all(
        line.startswith(("import ", "from ")) or not line.strip() for line in s.splitlines())]
    namespace: dict[str, Any] = {}
    for source in imports + wanted:
        exec(_compiled(source, f"{notebook}, cell {sources.index(source) + 1}"), namespace)
    missing = [n for n in names if not callable(namespace.get(n))]
    if missing:
        raise LookupError(f"{notebook} does not define {', '.join(missing)}")
    return {n: namespace[n] for n in names}


def _compiled(source: str, name: str):
    """Compile a cell of another notebook so that tracebacks show its own lines."""
    filename = f"<{name}>"
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    return compile(source, filename, "exec")
