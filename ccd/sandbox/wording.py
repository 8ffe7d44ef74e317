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
class Place:
    """A line of the student's code: the function it is in, its number and its text.

    Examples
    --------
    >>> Place("compute_angle_2d", 3, "if np.linalg.norm(a) < 1e-9:").number
    3
    """

    function: str
    number: int | None
    line: str = ""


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
    within : Place or None
        Where, deeper down, the code was when it raised or was stopped, when that is in
        another of the student's functions (e.g. the ``compute_angle_2d`` a step calls):
        `line_number` and `line` stay those of `function` itself, the one being run.
    """

    function: str
    code: str
    exception: str
    line_number: int | None = None
    line: str = ""
    within: Place | None = None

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
        >>> inside = Place("angle", 4, "x = 1")
        >>> StudentError("step", "too_slow", "", 2, "while True:", inside).summary
        'step ran longer than its time limit and was stopped (an endless loop?) at line 2: \
while True: (it was then running angle, at line 4: x = 1)'
        """
        if self.code in FROM_THERE:  # the course's own sentence: which notebook, and why
            return self.exception.partition(": ")[2] or self.exception
        if self.not_implemented:
            return say("checks.sandbox.not_implemented", function=self.function)
        key = "checks.sandbox.too_slow" if self.code == "too_slow" else "checks.sandbox.raised"
        return say(key, function=self.function, exception=self.exception, where=self.where)

    @property
    def where(self) -> str:
        """Where it happened, with a leading space (`` at line 3: x = 1``), or ``""``: the
        line of the function being run, then where inside another function it was."""
        where = " " + at_line(self.line_number, self.line) if self.line_number else ""
        if self.within is not None and self.within.number:
            key = "checks.sandbox.then_in" if self.code == "too_slow" else \
                "checks.sandbox.raised_in"
            where += " " + say(key, function=self.within.function,
                               where=at_line(self.within.number, self.within.line))
        return where


def at_line(number: int, line: str = "") -> str:
    """``at line 3: x = 1`` (``at line 3`` when the text of the line is not known).

    Examples
    --------
    >>> at_line(3, "x = 1"), at_line(3)
    ('at line 3: x = 1', 'at line 3')
    """
    if line:
        return say("checks.sandbox.at_line_text", number=number, line=line)
    return say("checks.sandbox.at_line", number=number)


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
