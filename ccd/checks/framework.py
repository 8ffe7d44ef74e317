"""The framework of the checks: every case through the student's function, then a report.

A check is a list of :class:`~ccd.checks.report.Case` plus two functions:
``expected(case)`` says in words what the property asks for, and
``judge(case, args, value)`` returns a :class:`Verdict` on what came back.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from .. import time_policy
from ..messages import say
from ..sandbox import Budget, call_student
from .errors import error_hints
from .report import FAILED, NOT_IMPLEMENTED, PASSED, Case, CaseResult, CheckReport, Hint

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


CHECK_BUDGET = time_policy.CHECK_BUDGET
"""Seconds all the calls of one check may take together (:mod:`ccd.time_policy`)."""


def run_check(function: Callable, check: Check,
              budget: Budget | float = CHECK_BUDGET) -> CheckReport:
    """Run `function` on every case of `check`, through the guarded call, and build the report.

    Each case gets fresh arguments from ``check.prepare``; the judge reads the case's own
    inputs (never the arguments the function could have changed) and what came back.
    `budget` is the time all its calls may take (a :class:`~ccd.sandbox.Budget` may be
    shared with other checks of the same ``check(f)``).
    """
    name = function.__name__
    printed: list[str] = []
    results: list[CaseResult] = []
    time_left = budget if isinstance(budget, Budget) else Budget(budget)
    for case in check.cases:
        args = check.prepare(case)
        outcome = call_student(function, *args, budget=time_left)
        if outcome.printed:
            printed.append(outcome.printed)
        if outcome.error is not None and outcome.error.not_implemented:
            return CheckReport(name, NOT_IMPLEMENTED, message=outcome.error.summary,
                               error=outcome.error)
        results.append(_result(case, check, args, outcome))
        if outcome.error is not None and outcome.error.code == "too_slow":
            break
    results = check.refine(results)
    status = PASSED if all(result.passed for result in results) else FAILED
    return CheckReport(name, status, tuple(results), notes=_notes(printed, results, check))


def _result(case: Case, check: Check, args: tuple, outcome) -> CaseResult:
    verdict = (_judged(check, case, args, outcome.value) if outcome.ok
               else Verdict(_what_came_back(outcome.error), error_hints(outcome.error)))
    return CaseResult(case, verdict.passed, check.expected(case), verdict.got,
                      verdict.hints, outcome.error, verdict.detail)


def _what_came_back(error) -> str:
    """The "what came back" of a call that gave no value: the error, or that it was stopped."""
    if error.code == "too_slow":
        return say("checks.framework.stopped_got")
    return say("checks.framework.raised", exception=error.exception)


def _judged(check: Check, case: Case, args: tuple, value) -> Verdict:
    """The judge's verdict; what came back is judged in the guard too when it is a
    student's object (its methods may loop, print or raise)."""
    outcome = call_student(check.judge, case, args, value, limit=time_policy.JUDGE)
    if outcome.ok:
        return outcome.value
    if outcome.error.code == "too_slow":
        return Verdict(say("checks.framework.unreadable_got"),
                       (Hint("unreadable", say("checks.framework.unreadable")),))
    raise RuntimeError(say("checks.framework.judge_failed", exception=outcome.error.exception))


def _notes(printed: list[str], results: list[CaseResult], check: Check) -> tuple[str, ...]:
    notes = []
    if len(results) < len(check.cases):
        notes.append(say("checks.framework.stopped", ran=len(results), total=len(check.cases)))
    if printed:
        first = printed[0].strip().splitlines()[0][:80] if printed[0].strip() else ""
        notes.append(say("checks.framework.printed", count=len(printed), first=first))
    return tuple(notes)


def relabel(results: list[CaseResult], old: str, new: Hint) -> list[CaseResult]:
    """Replace every hint coded `old` by `new` (after looking at all cases together)."""
    return [replace(r, hints=tuple(new if h.code == old else h for h in r.hints)) for r in results]
