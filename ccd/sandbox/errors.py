"""Error description: the :class:`~ccd.sandbox.StudentError` of what the student's code
raised, or of a call stopped by its limit, with a stable ``code`` and the student's line.

Hints match on the code, never on a message. The student's line is the deepest frame of
the traceback that is neither in this package nor in a library.
"""

from __future__ import annotations

import builtins
import linecache
import os
import traceback
from collections.abc import Callable

from ..messages import say
from .wording import TEXT_LIMIT, StudentError, bounded

_PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
"""The ``ccd`` package: no line of it is the student's."""


class TimeLimit(BaseException):
    """Raised inside the student's code when it runs past its time limit.

    A ``BaseException``, like ``KeyboardInterrupt``: ``except Exception`` does not
    catch it, and it is sent again until the student's code stops.
    """

    code = "too_slow"


def describe_error(function: Callable, exc: BaseException) -> StudentError:
    """Build the :class:`StudentError` for `exc`, raised while `function` ran.

    Examples
    --------
    >>> describe_error(abs, ZeroDivisionError("division by zero")).exception
    'ZeroDivisionError: division by zero'
    """
    name = getattr(function, "__name__", None)
    name = name if isinstance(name, str) else type(function).__name__
    if isinstance(exc, NotImplementedError):
        name = _raising_function(exc) or name
    number, text = deepest_student_line(traceback.extract_tb(exc.__traceback__))
    return StudentError(function=name, code=error_code(exc), exception=_exception_text(exc),
                        line_number=number, line=text)


def error_code(exc: BaseException) -> str:
    """The stable code of `exc`, which hints match on (never its message).

    An error of the course (e.g. :class:`ccd.chain.JointIndexError`) carries its own
    ``code``; Python's exceptions get one by their type.

    Examples
    --------
    >>> error_code(NotImplementedError()), error_code(ZeroDivisionError())
    ('not_implemented', 'zero_division')
    """
    code = getattr(type(exc), "code", None)
    if isinstance(code, str) and code and type(exc).__module__.startswith("ccd."):
        return code
    for kind, name in _CODES:
        if isinstance(exc, kind):
            return name
    return "raised"


_CODES = ((NotImplementedError, "not_implemented"), (RecursionError, "endless_recursion"),
          (ZeroDivisionError, "zero_division"), (SystemExit, "exit"),
          (KeyboardInterrupt, "interrupted"), (TimeLimit, "too_slow"))


def too_slow(function: Callable, where: tuple[int | None, str] | None) -> StudentError:
    """The error of a call of `function` stopped by its limit, at `where` (line, text).

    Examples
    --------
    >>> too_slow(abs, (3, "while True:")).code
    'too_slow'
    """
    number, text = where or (None, "")
    name = getattr(function, "__name__", None)
    return StudentError(function=name if isinstance(name, str)
                        else say("checks.sandbox.your_function"), code="too_slow",
                        exception=f"TimeLimit: {say('checks.sandbox.time_limit')}",
                        line_number=number, line=text)


def line_of(function: Callable, number: int) -> str:
    """The text of line `number` of the file `function` was defined in ("" if unknown)."""
    code = getattr(function, "__code__", None)
    filename = getattr(code, "co_filename", "")
    return bounded(linecache.getline(filename, number).strip(), TEXT_LIMIT) if filename else ""


def _exception_text(exc: BaseException) -> str:
    """``"Type: message"``, bounded; a message that cannot be made is said so.

    The course's own errors show as the Python exception they are (``ValueError``,
    ``NotImplementedError``), the name a student knows.
    """
    kind = type(exc).__name__
    if type(exc).__module__.startswith("ccd."):  # the Python exception it is a kind of
        kind = next(k.__name__ for k in type(exc).__mro__ if k.__module__ == "builtins")
    not_shown = say("checks.sandbox.message_not_shown")
    try:
        message = str(exc) if type(exc).__str__ in _SAFE_STR else not_shown
    except BaseException:  # noqa: B036 — a broken __str__ of the student's exception
        message = not_shown
    text = f"{kind}: {message}" if message else kind
    return bounded(text, TEXT_LIMIT)


_SAFE_STR = frozenset(kind.__str__ for kind in vars(builtins).values()
                     if isinstance(kind, type) and issubclass(kind, BaseException))
"""The ``__str__`` of Python's own exceptions (NameError's says which name): safe to call;
a student's own ``__str__`` is never run outside the guard."""


def deepest_student_line(frames, read: bool = True) -> tuple[int | None, str]:
    """The deepest frame that is not in this package nor in a library: (line, text).

    With `read` False, only lines already in memory (a notebook's cells) are shown.
    """
    found = None
    for frame in frames:
        if _is_student_file(frame.filename):
            found = frame
    if found is None:
        return None, ""
    text = (found.line or "") if read else ""
    if not text and (read or found.filename in linecache.cache):
        text = linecache.getline(found.filename, found.lineno or 0)
    return found.lineno, bounded(text.strip(), TEXT_LIMIT)


def _raising_function(exc: BaseException) -> str | None:
    """The name of the function in which `exc` was raised."""
    frames = traceback.extract_tb(exc.__traceback__)
    return frames[-1].name if frames and frames[-1].name != "<module>" else None


def _is_student_file(filename: str) -> bool:
    path = os.path.abspath(filename)
    library = ("site-packages" in path or "dist-packages" in path
               or path.startswith(os.path.dirname(os.__file__)))
    return not path.startswith(_PACKAGE_DIR) and not library
