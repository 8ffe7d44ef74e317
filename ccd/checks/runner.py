"""Running a check: every case through the student's function, then a report.

A check is a list of :class:`~ccd.checks.report.Case` plus two functions:
``expected(case)`` says in words what the property asks for, and
``judge(case, args, value)`` returns a :class:`Verdict` on what came back.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from ..student import StudentError
from .report import FAILED, NOT_IMPLEMENTED, PASSED, Case, CaseResult, CheckReport, Hint
from .running import call_quietly

Judge = Callable[[Case, tuple, Any], "Verdict"]


@dataclass(frozen=True)
class Verdict:
    """What the judge of a case found: what came back (`got`) and the mistakes (`hints`).

    The case passed when there is no hint. `detail` keeps what the judge saw
    (e.g. the joints a step turned) for the check's ``refine``, which looks at
    all the cases together.

    Examples
    --------
    >>> Verdict("0.5").passed
    True
    """

    got: str
    hints: tuple[Hint, ...] = ()
    detail: Any = None

    @property
    def passed(self) -> bool:
        return not self.hints


@dataclass(frozen=True)
class Check:
    """The cases of one contract function, and how to judge them."""

    cases: Sequence[Case]
    expected: Callable[[Case], str]
    judge: Judge
    prepare: Callable[[Case], tuple] = lambda case: copy.deepcopy(case.inputs)
    refine: Callable[[list[CaseResult]], list[CaseResult]] = lambda results: results


def run_check(function: Callable, check: Check) -> CheckReport:
    """Run `function` on every case of `check` and build the report."""
    name = function.__name__
    printed: list[str] = []
    results: list[CaseResult] = []
    for case in check.cases:
        args = check.prepare(case)
        outcome = call_quietly(function, args, printed)
        if outcome.error is not None and outcome.error.not_implemented:
            return CheckReport(name, NOT_IMPLEMENTED, message=outcome.error.summary,
                               error=outcome.error)
        verdict = (check.judge(case, args, outcome.value) if outcome.ok
                   else Verdict(f"an error: {outcome.error.exception}", error_hints(outcome.error)))
        results.append(CaseResult(case, verdict.passed, check.expected(case), verdict.got,
                                  verdict.hints, outcome.error, verdict.detail))
        if outcome.error is not None and "TooSlow" in outcome.error.exception:
            break
    results = check.refine(results)
    status = PASSED if all(result.passed for result in results) else FAILED
    return CheckReport(name, status, tuple(results), notes=_notes(printed, results, check))


def _notes(printed: list[str], results: list[CaseResult], check: Check) -> tuple[str, ...]:
    notes = []
    if len(results) < len(check.cases):
        notes.append(f"The check stopped after {len(results)} of {len(check.cases)} cases, "
                     "because your function ran too long.")
    if printed:
        first = printed[0].strip().splitlines()[0][:80] if printed[0].strip() else ""
        notes.append(f"Your function printed text {len(printed)} times (hidden during the "
                     f"check), the first time: {first!r}.")
    return tuple(notes)


ERROR_HINTS = (
    ("did the recursion go past the root", "past_root",
     "The recursion went past the root: after turning q_0 (joint 0), stop — there is no "
     "joint -1."),
    ("RecursionError", "endless_recursion",
     "The recursion never stops: the call for joint 0 must not call the function again."),
    ("TooSlow", "too_slow",
     "Your function ran for more than a second and was stopped: is there a loop that never ends?"),
    (("finite number of radians", "nan"), "nan_angle",
     "Your step passed an angle NaN (not a number) to chain.rotate_around: check the angle "
     "function first, on zero and parallel vectors."),
    ("axis must be a non-zero", "zero_axis",
     "Your step passed a zero axis to chain.rotate_around: a ∧ b is zero when the vectors are "
     "parallel, so the rotation function must still return a unit axis then."),
    ("math domain error", "acos_domain",
     "math.acos got a number outside [-1, 1]: a cosine of 1.0000000000000002 from rounding? "
     "Clip it into [-1, 1] first (np.clip)."),
    ("ZeroDivisionError", "zero_division",
     "Division by zero: test for a zero vector (or x = 0) before you divide."),
)


def error_hints(error: StudentError) -> tuple[Hint, ...]:
    """The hint for an exception raised by the student's function.

    Examples
    --------
    >>> error = StudentError("f", "zero_division", "ZeroDivisionError: division by zero")
    >>> [hint.code for hint in error_hints(error)]
    ['zero_division']
    """
    for marker, code, message in ERROR_HINTS:
        markers = (marker,) if isinstance(marker, str) else marker
        if all(m in error.exception for m in markers):
            return (Hint(code, message),)
    where = f" (line {error.line_number}: {error.line})" if error.line_number else ""
    return (Hint("raised", f"Your function raised {error.exception}{where}."),)


def relabel(results: list[CaseResult], old: str, new: Hint) -> list[CaseResult]:
    """Replace every hint coded `old` by `new` (after looking at all cases together)."""
    return [replace(r, hints=tuple(new if h.code == old else h for h in r.hints)) for r in results]
