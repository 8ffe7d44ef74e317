"""Hints for the exceptions raised by the student's code, matched on their code.

The code of an exception is given by :func:`ccd.sandbox.error_code`: a type of Python's
(``ZeroDivisionError`` → ``"zero_division"``) or the ``code`` an error of the course
carries (:class:`ccd.chain.PastRootError` → ``"past_root"``). Rewording a message never
loses its hint.
"""

from __future__ import annotations

from ..messages import say
from ..sandbox import StudentError
from .report import Hint

ERROR_HINTS = ("past_root", "endless_recursion", "too_slow", "nan_angle", "zero_axis",
               "zero_division", "exit", "interrupted")
"""The codes of the exceptions that have a hint of their own (its message is the key
``checks.errors.<code>`` of the catalogue)."""

MATH_DOMAIN = "math domain error"


def error_hints(error: StudentError) -> tuple[Hint, ...]:
    """The hint for an exception raised by the student's function.

    Examples
    --------
    >>> error = StudentError("f", "zero_division", "ZeroDivisionError: division by zero")
    >>> [hint.code for hint in error_hints(error)]
    ['zero_division']
    """
    if error.code in ERROR_HINTS:
        return (Hint(error.code, say(f"checks.errors.{error.code}")),)
    if error.exception == f"ValueError: {MATH_DOMAIN}":  # Python's own, stable message
        return (Hint("acos_domain", say("checks.errors.acos_domain")),)
    where = f" ({error.where.strip()})" if error.where else ""
    return (Hint("raised", say("checks.errors.raised", exception=error.exception, where=where)),)
