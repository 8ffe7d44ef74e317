"""``ccd.check(f)``: check one of the student's functions and say precisely what is wrong.

The function is found by its name (the fixed contract of the course). The
checks verify properties — never a copy of a solution — on cases from the
course and on seeded random cases, and turn the failures into hints that name
the likely mistake. A graded check cell shows the report at once with
``check(f, show=True)`` (:mod:`ccd.checks.grading`: how nbgrader grades the cell and
validates the notebook).

Examples
--------
>>> import numpy as np
>>> def clock_forward(theta):
...     return np.array([np.sin(theta), np.cos(theta)])
>>> report = check(clock_forward)
>>> report.passed, report.hint_codes[0]
(False, 'cos_sin_swapped')
>>> def clock_inverse(x, y):
...     raise NotImplementedError("write me")
>>> check(clock_inverse).status
'not_implemented'
"""

from __future__ import annotations

import os
import traceback
from collections.abc import Callable
from importlib import import_module
from typing import Any

from ..contract import CONTRACT
from ..messages import say
from ..sandbox import Budget
from .dependencies import judged_with_course_helper
from .framework import CHECK_BUDGET, Check, run_check
from .grading import show as show_report
from .hidden_test import issued, remember_the_course
from .report import Case, CaseResult, CheckReport, Hint
from .statuses import INTERNAL_ERROR, NOT_CALLABLE, UNKNOWN_FUNCTION

__all__ = ["check", "show_report", "CHECKS", "CheckReport", "CaseResult", "Case", "Hint"]

def _builder(reference: str) -> Callable[[], Check]:
    """The function that builds a check, from its ``"module:function"`` in the contract."""
    module, name = reference.split(":")
    return getattr(import_module(f"{__name__}.{module}"), name)


CHECKS: dict[str, Callable[[], Check]] = {f.name: _builder(f.check) for f in CONTRACT}
"""The functions of the contract (:data:`ccd.contract.CONTRACT`), by name, and how to build
their check."""


def check(function: Any, show: bool = False) -> CheckReport:
    """Check the student's `function` (one of :data:`CHECKS`, found by its ``__name__``).

    Never raises because of the student's code: an unknown name, a non-callable, an
    unwritten function or a bug of the check itself all give a report saying so. (With
    `show`, while ``nbgrader validate`` runs the notebook, a failing report is raised.)

    Parameters
    ----------
    function : callable
        The student's function, e.g. ``clock_inverse`` (the function itself, no quotes).
    show : bool
        Display the report at once (the graded check cells: ``report = check(f, show=True)``,
        then the hidden test ``hidden_test(report, f)``); see :mod:`ccd.checks.grading`
        and :mod:`ccd.checks.hidden_test`.

    Returns
    -------
    CheckReport
        ``report.passed`` says whether it passed; a notebook shows the report as HTML.
    """
    __tracebackhide__ = True  # under nbgrader validate: the student's cell, not this frame
    report = issued(_checked(function), function)  # what the hidden test accepts
    if show:
        show_report(report)
    return report


def _checked(function: Any) -> CheckReport:
    if not callable(function):
        return CheckReport(_name_of(function), NOT_CALLABLE, message=_not_callable(function))
    name = getattr(function, "__name__", "")
    if name not in CHECKS:
        return CheckReport(str(name), UNKNOWN_FUNCTION, message=_unknown(name))
    try:
        budget = Budget(CHECK_BUDGET)  # one budget for every run of this check: within 2 s
        report = run_check(function, CHECKS[name](), budget)
        return report if report.passed else judged_with_course_helper(
            function, report, lambda f, name: run_check(f, CHECKS[name](), budget))
    except Exception as exc:  # a bug of the check must not look like the student's
        return CheckReport(name, INTERNAL_ERROR, message=_internal_error(name, exc))


def _name_of(value: Any) -> str:
    return value if isinstance(value, str) else type(value).__name__


def _not_callable(value: Any) -> str:
    if isinstance(value, str):
        return say("checks.call.quoted", name=value, quoted=repr(value))
    return say("checks.call.not_callable", kind=type(value).__name__)


def _unknown(name: str) -> str:
    return say("checks.call.unknown", name=name, names=", ".join(CHECKS))


def _internal_error(name: str, exc: Exception) -> str:
    frame = traceback.extract_tb(exc.__traceback__)[-1]
    where = say("checks.call.where", file=os.path.basename(frame.filename), line=frame.lineno)
    return say("checks.call.internal_error", function=name,
               error=f"{type(exc).__name__}: {exc}", where=where)


remember_the_course()  # the course as imported: what the hidden tests compare it with
