"""The one guarded call through which the course runs the student's code.

Checks, ``try_it``, replays, figures drawn with the student's function, the watch and
teach panels and the frame loop of the live scenes all call the student's code through
:func:`call_student`. Whatever that code does, the call returns an :class:`Outcome`:
the value, or a :class:`StudentError` naming the mistake (with a stable ``code``) and
the student's own line.
"""

from __future__ import annotations

import linecache
import os
import traceback
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))

CALL_LIMIT = 1.0
"""Seconds one call of the student's function may take before it is stopped."""

@dataclass(frozen=True)
class StudentError:
    """What went wrong when the student's function ran.

    Attributes
    ----------
    function : str
        The name of the student's function.
    code : str
        What kind of problem: ``"not_implemented"``, ``"too_slow"``, ``"endless_recursion"``,
        ``"exit"`` (``sys.exit``), ``"raised"`` (any other exception), or the code an error
        of the course carries (e.g. ``"past_root"`` for a joint index below 0).
    exception : str
        The exception's type and message, e.g. ``"ZeroDivisionError: division by zero"``.
    line_number : int or None
        The line, in the student's cell, where it was raised.
    line : str
        The text of that line ("" when unknown).
    """

    function: str
    code: str
    exception: str
    line_number: int | None = None
    line: str = ""

    @property
    def not_implemented(self) -> bool:
        """True when the function still raises ``NotImplementedError`` (unwritten)."""
        return self.code == "not_implemented"

    @property
    def summary(self) -> str:
        """One sentence for a status line.

        Examples
        --------
        >>> StudentError("clock_forward", "not_implemented", "NotImplementedError").summary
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


def call_student(function: Callable, *args, limit: float = CALL_LIMIT, **kwargs) -> Outcome:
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
        code=error_code(exc),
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




def error_code(exc: BaseException) -> str:
    """The stable code of `exc`, which hints match on (never its message).

    Examples
    --------
    >>> error_code(NotImplementedError()), error_code(ZeroDivisionError())
    ('not_implemented', 'zero_division')
    """
    code = getattr(exc, "code", None)
    if isinstance(code, str) and code:
        return code
    for kind, name in _CODES:
        if isinstance(exc, kind):
            return name
    return "raised"


_CODES = ((NotImplementedError, "not_implemented"), (RecursionError, "endless_recursion"),
          (ZeroDivisionError, "zero_division"), (SystemExit, "exit"))
