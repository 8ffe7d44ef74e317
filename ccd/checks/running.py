"""Running the student's function on the cases of a check, safely and quietly.

Whatever the student's code does (raise, print, loop for ever, return garbage),
:func:`call_quietly` returns an :class:`~ccd.student.Outcome` and never raises.
"""

from __future__ import annotations

import contextlib
import io
import signal
import threading
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np

from ..student import Outcome, call_student, describe_error

TIME_LIMIT = 1.0
"""Seconds one call of the student's function may take before it is stopped."""


class TooSlow(TimeoutError):
    """Raised inside the student's function when it runs longer than the time limit."""


@contextlib.contextmanager
def time_limit(seconds: float):
    """Raise :class:`TooSlow` in the code run inside, after `seconds` (main thread, Unix).

    Elsewhere (another thread, Windows) it does nothing.

    Examples
    --------
    >>> with time_limit(1.0):
    ...     sum(range(10))
    45
    """
    usable = hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
    if not usable:
        yield
        return

    def stop(signum, frame):
        raise TooSlow(f"it ran for more than {seconds:g} s and was stopped (an endless loop?)")

    previous = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def call_quietly(function: Callable, args: tuple, printed: list[str]) -> Outcome:
    """Call ``function(*args)`` (through :func:`~ccd.student.call_student`, which silences
    warnings), with a time limit, printing captured into `printed`.

    Examples
    --------
    >>> printed = []
    >>> call_quietly(print, ("hello",), printed).ok, printed
    (True, ['hello\\n'])
    """
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        try:
            with time_limit(TIME_LIMIT):
                outcome = call_student(function, *args)
        except TooSlow as exc:  # fired between the student's return and the timer's end
            outcome = Outcome(error=describe_error(function, exc))
    if buffer.getvalue():
        printed.append(buffer.getvalue())
    return outcome


def as_number(value: Any) -> float | None:
    """`value` as a float, or None when it is not one real number.

    Examples
    --------
    >>> as_number(np.float64(0.5)), as_number(np.array([2])), as_number("1"), as_number(None)
    (0.5, 2.0, None, None)
    """
    if isinstance(value, (str, bytes, bool, np.bool_)) or value is None:
        return None
    array = as_array(value)
    if array is None or array.size != 1:
        return None
    return float(array.reshape(()))


def as_array(value: Any, shape: tuple[int, ...] | None = None) -> np.ndarray | None:
    """`value` as a float array (of the given `shape`), or None when it cannot be one.

    Examples
    --------
    >>> as_array((1, 2), (2,))
    array([1., 2.])
    >>> as_array([1, 2, 3], (2,)) is None
    True
    """
    if isinstance(value, (str, bytes)) or value is None:
        return None
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            array = np.array(value, dtype=float)
    except Exception:  # any object may come back from the student's code
        return None
    if shape is not None and array.shape != shape:
        return None
    return array


def describe_value(value: Any) -> str:
    """A short description of what came back, for values of the wrong kind.

    Examples
    --------
    >>> describe_value(None), describe_value(np.zeros((3, 2))), describe_value("a")
    ('None (nothing was returned)', 'an array of shape (3, 2)', "a str: 'a'")
    """
    if value is None:
        return "None (nothing was returned)"
    array = as_array(value)
    if isinstance(value, np.ndarray) or (array is not None and array.ndim > 0):
        kind = "an array" if isinstance(value, np.ndarray) else f"a {type(value).__name__}"
        return f"{kind} of shape {np.shape(array)}"
    text = _safe_repr(value)
    return f"a {type(value).__name__}: {text}"


def _safe_repr(value: Any, limit: int = 60) -> str:
    try:
        text = repr(value)
    except Exception:  # a student's object with a broken __repr__
        text = "<unprintable>"
    return text if len(text) <= limit else text[: limit - 1] + "…"
