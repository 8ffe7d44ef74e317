"""Error description: the :class:`~ccd.sandbox.StudentError` of what the student's code
raised, or of a call stopped by its limit, with a stable ``code`` and the student's line.

Hints match on the code, never on a message. The student's line is the line of the
function being run (its deepest frame, when it calls itself); when the code was deeper, in
another of the student's functions (a helper it calls), that place is said too, as `within`.
A frame is the student's when it is neither in this package nor in a library.
"""

from __future__ import annotations

import builtins
import linecache
import os
import re
import traceback
from collections.abc import Callable

from ..messages import say
from .wording import TEXT_LIMIT, Place, StudentError, bounded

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
    own, within = student_places(traceback.extract_tb(exc.__traceback__), function)
    return StudentError(function=name, code=error_code(exc), exception=_exception_text(exc),
                        line_number=own.number if own else None, line=own.line if own else "",
                        within=within)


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


def too_slow(function: Callable, frames=None) -> StudentError:
    """The error of a call of `function` stopped by its limit, whose stack was `frames`
    (outermost first; None when it was never called).

    Examples
    --------
    >>> too_slow(abs).code
    'too_slow'
    """
    own, within = student_places(frames or (), function)
    name = getattr(function, "__name__", None)
    return StudentError(function=name if isinstance(name, str)
                        else say("checks.sandbox.your_function"), code="too_slow",
                        exception=say("checks.sandbox.time_limit"),
                        line_number=own.number if own else None, line=own.line if own else "",
                        within=within)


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
    for internal, known in _course_names(exc).items():  # 'RecordingChain' object → 'Chain'
        message = re.sub(rf"\b{re.escape(internal)}\b", known, message)
    text = f"{kind}: {message}" if message else kind
    return bounded(text, TEXT_LIMIT)


def _course_names(exc: BaseException) -> dict[str, str]:
    """The course's own classes behind the objects the student's code had in hand when
    `exc` was raised (e.g. the chain a check records), each with the name the student knows
    it by: the course's class it derives from (a recording chain is a ``Chain``).

    Only types are looked at: nothing of the student's objects is called.
    """
    seen = [getattr(exc, "obj", None)]  # an AttributeError's object
    frame = exc.__traceback__
    while frame is not None:
        seen += list(frame.tb_frame.f_locals.values())
        frame = frame.tb_next
    names = {}
    for value in seen:
        course = [kind for kind in type(value).__mro__ if kind.__module__.startswith("ccd.")]
        if course and course[-1] is not type(value):
            names[type(value).__name__] = course[-1].__name__
    return names


_SAFE_STR = frozenset(kind.__str__ for kind in vars(builtins).values()
                     if isinstance(kind, type) and issubclass(kind, BaseException))
"""The ``__str__`` of Python's own exceptions (NameError's says which name): safe to call;
a student's own ``__str__`` is never run outside the guard."""


def student_places(frames, function: Callable,
                   read: bool = True) -> tuple[Place | None, Place | None]:
    """Where the student's code was, from `frames` (a traceback's or a stack's, outermost
    first): the line of `function` itself (its deepest frame), and the deepest of the
    student's lines when that is in another function (None when it is in `function`).

    With `read` False, only lines already in memory (a notebook's cells) are shown.
    """
    mine = [frame for frame in frames if _is_student_file(frame.filename)]
    if not mine:
        return None, None
    code = getattr(function, "__code__", None)
    own = [frame for frame in mine if code is not None and frame.name == code.co_name
           and frame.filename == code.co_filename]
    top = own[-1] if own else mine[-1]
    within = _place(mine[-1], read) if mine[-1] is not top else None
    return _place(top, read), within


def _place(frame, read: bool) -> Place:
    """The :class:`Place` of one frame, its line read as :func:`student_places` says."""
    text = (frame.line or "") if read else ""
    if not text and (read or frame.filename in linecache.cache):
        text = linecache.getline(frame.filename, frame.lineno or 0)
    return Place(frame.name, frame.lineno, bounded(text.strip(), TEXT_LIMIT))


def _raising_function(exc: BaseException) -> str | None:
    """The name of the function in which `exc` was raised."""
    frames = traceback.extract_tb(exc.__traceback__)
    return frames[-1].name if frames and frames[-1].name != "<module>" else None


def _is_student_file(filename: str) -> bool:
    path = os.path.abspath(filename)
    library = ("site-packages" in path or "dist-packages" in path
               or path.startswith(os.path.dirname(os.__file__)))
    return not path.startswith(_PACKAGE_DIR) and not library
