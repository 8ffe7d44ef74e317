"""What a check found: hints, cases, their results and the whole report.

A :class:`CheckReport` is what ``ccd.check(f)`` returns. A notebook shows it as
HTML (:meth:`CheckReport._repr_html_`); ``print(report)`` gives the same as text.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from ..messages import say
from ..sandbox import StudentError
from . import render
from .record import RECORD_MIME, report_record
from .statuses import (  # noqa: F401 — the statuses are read from here too
    FAILED,
    INTERNAL_ERROR,
    NOT_CALLABLE,
    NOT_IMPLEMENTED,
    PASSED,
    UNKNOWN_FUNCTION,
)


@dataclass(frozen=True)
class Hint:
    """The likely mistake behind a failing case: a stable `code` and a message for the student.

    Examples
    --------
    >>> Hint("sign_reversed", "Your angle has the wrong sign.").code
    'sign_reversed'
    """

    code: str
    message: str


def random_note() -> str:
    """The label of a random case, in the notebook's language.

    Examples
    --------
    >>> random_note(), Case("f(0)", (0,)).note
    ('random', 'random')
    """
    return say("checks.case.random")


@dataclass(frozen=True)
class Case:
    """One input of a check.

    Attributes
    ----------
    call : str
        How the function is called, e.g. ``"clock_inverse(0, -1)"`` (to paste into a cell).
    inputs : tuple
        The arguments themselves.
    note : str
        What the case is about, e.g. ``"2:30 (Figure 2)"``; by default ``"random"`` (in the
        notebook's language, when the case is made) for random cases.
    """

    call: str
    inputs: tuple
    note: str = field(default_factory=random_note)


@dataclass(frozen=True)
class CaseResult:
    """How the student's function did on one :class:`Case`.

    `expected` says what the property asks for, `got` what came back, `hints`
    the likely mistakes (empty when the case passed), `error` the exception raised,
    `detail` what the judge saw beyond `got` (e.g. the joints a step turned).
    """

    case: Case
    passed: bool
    expected: str = ""
    got: str = ""
    hints: tuple[Hint, ...] = ()
    error: StudentError | None = None
    detail: object = None

    @property
    def codes(self) -> tuple[str, ...]:
        """The codes of the hints."""
        return tuple(hint.code for hint in self.hints)


@dataclass(frozen=True, repr=False)
class CheckReport:
    """The result of ``ccd.check(f)``.

    Attributes
    ----------
    function : str
        The name of the checked function.
    status : str
        ``"passed"``, ``"failed"``, ``"not_implemented"``, ``"unknown_function"``,
        ``"not_callable"`` or ``"internal_error"`` (a bug of the check itself).
    cases : tuple of CaseResult
        Every case that ran.
    message : str
        An explanation for the statuses without cases.
    error : StudentError or None
        The ``NotImplementedError`` of an unwritten function.
    notes : tuple of str
        Remarks, e.g. that the function printed text (hidden during the check).

    Examples
    --------
    >>> report = CheckReport("clock_inverse", NOT_IMPLEMENTED)
    >>> report.passed, bool(report)
    (False, False)
    """

    function: str
    status: str
    cases: tuple[CaseResult, ...] = ()
    message: str = ""
    error: StudentError | None = None
    notes: tuple[str, ...] = ()

    @property
    def passed(self) -> bool:
        """True when every case passed."""
        return self.status == PASSED

    def __bool__(self) -> bool:
        return self.passed

    @property
    def failures(self) -> tuple[CaseResult, ...]:
        """The failing cases, in the order they ran."""
        return tuple(result for result in self.cases if not result.passed)

    @property
    def hint_codes(self) -> tuple[str, ...]:
        """The codes of the hints of the failing cases, most frequent first."""
        counts = Counter(code for result in self.failures for code in result.codes)
        return tuple(code for code, _ in counts.most_common())

    @property
    def main_hint(self) -> Hint | None:
        """The most frequent hint among the failing cases."""
        codes = self.hint_codes
        hints = (h for r in self.failures for h in r.hints if codes and h.code == codes[0])
        return next(hints, None)

    @property
    def headline(self) -> str:
        """One sentence saying how the check went."""
        return render.headline(self)

    def __str__(self) -> str:
        return render.to_text(self)

    def __repr__(self) -> str:
        return render.to_text(self)

    def _repr_html_(self) -> str:
        return render.to_html(self)

    def _repr_mimebundle_(self, include=None, exclude=None) -> dict:
        """The report's record (:mod:`ccd.checks.record`); IPython adds the HTML and the
        text beside it."""
        return {RECORD_MIME: report_record(self)}
