"""Hints for the exceptions raised by the student's code, matched on their code.

The code of an exception is given by :func:`ccd.sandbox.error_code`: a type of Python's
(``ZeroDivisionError`` → ``"zero_division"``) or the ``code`` an error of the course
carries (:class:`ccd.chain.PastRootError` → ``"past_root"``). Rewording a message never
loses its hint.
"""

from __future__ import annotations

from ..sandbox import StudentError
from .report import Hint

ERROR_HINTS = {
    "past_root": "The recursion went past the root: after turning q_0 (joint 0), stop — there "
                 "is no joint -1.",
    "endless_recursion": "The recursion never stops: the call for joint 0 must not call the "
                         "function again.",
    "too_slow": "Your function ran longer than its time limit and was stopped: is there a loop "
                "that never ends?",
    "nan_angle": "Your step passed an angle NaN (not a number) to chain.rotate_around: check the "
                 "angle function first, on zero and parallel vectors.",
    "zero_axis": "Your step passed a zero axis to chain.rotate_around: a ∧ b is zero when the "
                 "vectors are parallel, so the rotation function must still return a unit axis "
                 "then.",
    "zero_division": "Division by zero: test for a zero vector (or x = 0) before you divide.",
    "exit": "Your function called sys.exit() (or raised SystemExit): a function returns its "
            "result with `return`, it never ends the program.",
    "interrupted": "Your function raised KeyboardInterrupt itself: remove that raise.",
}
"""Hint messages by the code of the exception."""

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
        return (Hint(error.code, ERROR_HINTS[error.code]),)
    if error.exception == f"ValueError: {MATH_DOMAIN}":  # Python's own, stable message
        return (Hint("acos_domain", "math.acos got a number outside [-1, 1]: a cosine of "
                     "1.0000000000000002 from rounding? Clip it into [-1, 1] first (np.clip)."),)
    where = f" (line {error.line_number}: {error.line})" if error.line_number else ""
    return (Hint("raised", f"Your function raised {error.exception}{where}."),)
