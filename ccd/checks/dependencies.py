"""One mistake, one cell: a step judged again with the course's angle function.

The student's ``ccd_step_2d`` calls their own ``compute_angle_2d`` (``ccd_step_3d`` their
``compute_rotation_3d``). When that helper is wrong, a right step fails too. So a step
that fails while the helper it calls fails its own check is judged once more, as a copy of
the step whose helper is the course's: if the copy passes, the step is right, and its
report says which function to fix first.

The course's helpers are the answers to those exercises: they live in the reference CCD
(:mod:`ccd.solvers.ccd`), installed where grading runs (the teacher's environment) and left
out of the student's handout. Without them the failing step is not judged again: its report
only says which helper to fix first (when that helper fails its own check).
"""

from __future__ import annotations

import importlib
import types
from collections.abc import Callable
from dataclasses import replace

from ..contract import CONTRACT
from ..messages import say
from .report import CheckReport

Runner = Callable[[Callable, str], CheckReport]
"""Runs the check of a name on a function."""


REFERENCE_HELPERS = {"compute_angle_2d": "angle_2d", "compute_rotation_3d": "rotation_3d"}
"""The name, in :mod:`ccd.solvers.ccd`, of the course's own version of each helper."""
HELPERS: dict[str, tuple[str, str]] = {
    f.name: (f.helper, REFERENCE_HELPERS[f.helper]) for f in CONTRACT if f.helper}
"""For each step (:data:`ccd.contract.CONTRACT`): the name of the helper it calls, and the
name of the course's own helper in :mod:`ccd.solvers.ccd`."""

REFERENCE = "ccd.solvers.ccd"
"""Where the course's helpers live: the reference CCD, which the handout leaves out."""


def course_helper(step_name: str) -> Callable | None:
    """The course's helper of the step `step_name`, or None where the reference CCD is not
    installed (the student's handout): there, no step is judged again.

    Examples
    --------
    >>> round(course_helper("ccd_step_2d")([1.0, 0.0], [0.0, 1.0]), 6)
    1.570796
    """
    try:
        reference = importlib.import_module(REFERENCE)
    except ModuleNotFoundError as missing:
        if missing.name != REFERENCE:
            raise
        return None
    return getattr(reference, HELPERS[step_name][1])


def students_helper(step: Callable) -> tuple[str, Callable] | None:
    """(name, function) of the student's helper that `step` calls by name, or None."""
    name = HELPERS.get(getattr(step, "__name__", ""), ("", None))[0]
    code, namespace = getattr(step, "__code__", None), getattr(step, "__globals__", None)
    if not name or code is None or not isinstance(namespace, dict) or name not in code.co_names:
        return None
    helper = namespace.get(name)
    return (name, helper) if callable(helper) else None


def with_course_helper(step: Callable) -> Callable:
    """A copy of `step` that calls the course's helper in place of the student's.

    When the step calls itself (the recursion down to q_0), it calls the copy.

    Examples
    --------
    >>> def compute_angle_2d(a, b):
    ...     return -1.0
    >>> def ccd_step_2d(chain, target, joint):
    ...     return compute_angle_2d((1.0, 0.0), (0.0, 1.0))
    >>> ccd_step_2d(None, None, 0), round(with_course_helper(ccd_step_2d)(None, None, 0), 6)
    (-1.0, 1.570796)
    """
    name, course = HELPERS[step.__name__][0], course_helper(step.__name__)
    namespace = dict(step.__globals__)
    copy = types.FunctionType(step.__code__, namespace, step.__name__, step.__defaults__,
                              step.__closure__)
    copy.__kwdefaults__ = step.__kwdefaults__
    namespace[name] = course
    namespace[step.__name__] = copy
    return copy


def judged_with_course_helper(step: Callable, report: CheckReport, run: Runner) -> CheckReport:
    """A failing step whose own helper fails (or is missing): judged again with the
    course's helper.

    `run(function, name)` runs the check of `name` on `function` (sharing the time of the
    first run): one mistake costs one function, not two.
    """
    found = students_helper(step)
    if found is None:
        missing = _missing_helper(step)
        return report if missing is None else _judged_again(
            step, report, run, missing, say("checks.dependencies.not_defined"))
    helper_name, helper = found
    helper_report = run(helper, helper_name)
    if helper_report.passed:
        return report  # the helper is right: the mistake is the step's own
    why = (say("checks.dependencies.not_written") if helper_report.status == "not_implemented"
           else say("checks.dependencies.fails", helper=helper_name))
    return _judged_again(step, report, run, helper_name, why)


def _missing_helper(step: Callable) -> str | None:
    """The name of the helper `step` calls when the step's namespace has no such function."""
    name = HELPERS.get(getattr(step, "__name__", ""), ("", None))[0]
    code, namespace = getattr(step, "__code__", None), getattr(step, "__globals__", None)
    if not name or code is None or not isinstance(namespace, dict):
        return None
    return name if name in code.co_names and not callable(namespace.get(name)) else None


def _judged_again(step: Callable, report: CheckReport, run: Runner, helper_name: str,
                  why: str) -> CheckReport:
    """`step` judged with the course's `helper_name` (where it is installed): its report,
    saying what to fix first."""
    fix_first = say("checks.dependencies.fix_first", helper=helper_name, why=why)
    again = report if course_helper(step.__name__) is None else run(with_course_helper(step),
                                                                     step.__name__)
    if again.passed:
        note = say("checks.dependencies.right_step", step=step.__name__, helper=helper_name,
                   fix_first=fix_first)
        return replace(again, notes=(note, *again.notes))
    return replace(report, notes=(say("checks.dependencies.check_again", fix_first=fix_first,
                                      step=step.__name__), *report.notes))
