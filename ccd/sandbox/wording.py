"""What the student reads of a run of their code: :class:`StudentError` and its sentence.

Every sentence is a message of the catalogues (:mod:`ccd.messages`), said when it is
shown, and every text taken from the student's run (an exception's message, a line of
their code, what they printed) is bounded.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..messages import say

TEXT_LIMIT = 300
"""Characters kept of an exception's message or of one line of the student's code."""
NOT_WRITTEN_THERE = "not_written_there"
"""The code of a function read from another notebook where it is not written yet."""
FAILS_THERE = "fails_there"
"""The code of a function read from another notebook where it fails its check."""
UNREADABLE_THERE = "unreadable_there"
"""The code of a function that could not be read: its notebook is missing or unreadable."""
FROM_THERE = (NOT_WRITTEN_THERE, FAILS_THERE, UNREADABLE_THERE)
"""The codes whose message is the course's own sentence about the other notebook (the
student's function raised nothing: the sentence is shown alone)."""


@dataclass(frozen=True)
class StudentError:
    """What went wrong when the student's function ran.

    Attributes
    ----------
    function : str
        The name of the student's function.
    code : str
        What kind of problem: ``"not_implemented"`` (``"not_written_there"`` for a function of
        another notebook not written there yet), ``"too_slow"``, ``"endless_recursion"``,
        ``"exit"`` (``sys.exit``), ``"interrupted"`` (``KeyboardInterrupt`` raised by the
        code), ``"zero_division"``, ``"raised"`` (any other exception), or the code an error
        of the course carries (e.g. ``"past_root"`` for a joint index below 0).
    exception : str
        The exception's type and message, e.g. ``"ZeroDivisionError: division by zero"``
        (at most :data:`TEXT_LIMIT` characters).
    line_number : int or None
        The line, in the student's cell, where it was raised (or where it was stopped).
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
        return self.code in ("not_implemented", NOT_WRITTEN_THERE)

    @property
    def summary(self) -> str:
        """One sentence for a status line.

        Examples
        --------
        >>> StudentError("clock_forward", "not_implemented", "NotImplementedError").summary
        'clock_forward is not implemented yet: write it in its cell, run the cell, then try again.'
        >>> StudentError("f", "too_slow", "TimeLimit", 3, "while True:").summary
        'f ran longer than its time limit and was stopped (an endless loop?) at line 3: while True:'
        """
        if self.code in FROM_THERE:  # the course's own sentence: which notebook, and why
            return self.exception.partition(": ")[2] or self.exception
        if self.not_implemented:
            return say("checks.sandbox.not_implemented", function=self.function)
        key = "checks.sandbox.too_slow" if self.code == "too_slow" else "checks.sandbox.raised"
        return say(key, function=self.function, exception=self.exception, where=self._where())

    def _where(self) -> str:
        """Where it happened, with a leading space (`` at line 3: x = 1``), or ``""``."""
        if not self.line_number:
            return ""
        if self.line:
            return " " + say("checks.sandbox.at_line_text", number=self.line_number,
                             line=self.line)
        return " " + say("checks.sandbox.at_line", number=self.line_number)


def bounded(text: str, limit: int) -> str:
    """`text` cut to `limit` characters, saying how much was cut.

    Examples
    --------
    >>> bounded("abcdef", 3)
    'abc… (3 more characters)'
    """
    if len(text) <= limit:
        return text
    return f"{text[:limit]}… ({say('checks.sandbox.more_characters', count=len(text) - limit)})"
