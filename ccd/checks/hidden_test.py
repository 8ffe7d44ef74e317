"""The hidden test of a graded check cell: the course's verdict, which the student's cells
cannot replace.

A graded check cell reads ``report = check(f, show=True)``; nbgrader puts back its hidden
test before running it (the teacher's code, whatever the student did to the cell)::

    from ccd.checks.hidden_test import hidden_test
    hidden_test(report, compute_angle_2d)

Everything else the cell reads is the notebook's: the student's cells can rebind the name
``check`` (a ``def check(function, show=False)`` returning an object whose ``passed`` is
True), change the report's class (``CheckReport.passed = property(lambda self: True)``)
or the course's modules. So the hidden test trusts none of them:

- **the course as it was imported**: when :mod:`ccd.checks` is imported (the notebook's
  first code cell, before the student's code can reach the course), this module records
  every module of the course, the code of its functions and the attributes of its
  classes, with Python's built-in functions and NumPy's, which the checks use
  (:func:`remember_the_course`). Anything of those rebound since, by a cell or by a
  function the check ran, fails the hidden test;
- **the report**: only a report the course's check made, for this very function, counts
  (:func:`issued`, which :func:`ccd.checks.check` calls); its verdict is read through the
  report class as it was imported.

Either failure says that the notebook changed the course's check, in the notebook's
language, and scores the cell 0. A notebook's code can still reach what no test inside
its own kernel can watch (this module itself, the interpreter's memory): the teacher
kit's ``not_graded.py`` reads the code of every submission and lists those that touch
the course's internals.
"""

from __future__ import annotations

import builtins
import math
import sys
import types
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..messages import say
from .report import CheckReport
from .statuses import PASSED

COURSE = "ccd"
"""The course's package: each of its modules is watched."""
OUTSIDE = (builtins, math, np, np.linalg)
"""What the checks use from outside the course: their functions are watched too."""
NOT_WATCHED = frozenset({"input", "breakpoint"})
"""Built-ins that Jupyter's kernel itself replaces while a cell runs."""
KEPT = 1000
"""Reports remembered at most (the oldest is forgotten first)."""

_ISSUED: dict[int, tuple[CheckReport, Any]] = {}
_INSTANCE_FIELDS = CheckReport.__dict__["__dict__"].__get__
"""The report's own fields, read past whatever its class has become."""


@dataclass(frozen=True)
class Imprint:
    """The course as it was imported: ``(where, name, value)`` of every attribute
    watched, and ``(function, code, defaults, keyword defaults)`` of every function."""

    values: tuple[tuple[Any, str, Any], ...]
    functions: tuple[tuple[Callable, Any, Any, Any], ...]

    def changes(self) -> list[str]:
        """What was rebound since the imprint, as ``module.name`` (empty: nothing was).

        Examples
        --------
        >>> class Clock:
        ...     hands = 2
        >>> imprint = Imprint(((Clock, "hands", 2),), ())
        >>> imprint.changes()
        []
        >>> Clock.hands = 3
        >>> imprint.changes()
        ['Clock.hands']
        """
        changed = [f"{_named(where)}.{name}" for where, name, value in self.values
                   if _attributes(where).get(name, _GONE) is not value]
        changed += [function.__qualname__ for function, *was in self.functions
                    if was != [function.__code__, function.__defaults__,
                               function.__kwdefaults__]]
        return changed


_GONE = object()
_REMEMBERED: list[Imprint] = []
"""The imprint taken when :mod:`ccd.checks` was imported (:func:`remember_the_course`)."""


def _attributes(where: Any) -> dict:
    """The attributes of a module or class (a module taken out of ``sys.modules``: none)."""
    if isinstance(where, types.ModuleType):
        return vars(where) if sys.modules.get(where.__name__) is where else {}
    return vars(where)


def _named(where: Any) -> str:
    return where.__name__ if isinstance(where, types.ModuleType) else where.__qualname__


def take_imprint() -> Imprint:
    """The imprint of the course's modules (as loaded now) and of :data:`OUTSIDE`."""
    values: list[tuple[Any, str, Any]] = []
    ours = [module for name, module in list(sys.modules.items())
            if isinstance(module, types.ModuleType)
            and (name == COURSE or name.startswith(f"{COURSE}."))]
    for module in ours:
        for name, value in vars(module).items():
            if not name.startswith("__"):
                values.append((module, name, value))
                if isinstance(value, type) and value.__module__ == module.__name__:
                    values += [(value, key, item) for key, item in vars(value).items()
                               if key not in ("__dict__", "__weakref__", "__doc__")]
    for module in OUTSIDE:
        values += [(module, name, value) for name, value in vars(module).items()
                   if _watched_outside(name, value)]
    return Imprint(tuple(values), tuple(_functions(values)))


def _watched_outside(name: str, value: Any) -> bool:
    return (not name.startswith("_") and name not in NOT_WATCHED
            and isinstance(value, (types.BuiltinFunctionType, types.FunctionType, np.ufunc)))


def _functions(values: list[tuple[Any, str, Any]]) -> list[tuple[Callable, Any, Any, Any]]:
    """Every Python function of the course among `values` (methods and properties too)."""
    found: dict[int, Callable] = {}
    for _, _, value in values:
        for candidate in (value, getattr(value, "__func__", None),
                          getattr(value, "fget", None), getattr(value, "fset", None)):
            if isinstance(candidate, types.FunctionType) and \
                    candidate.__module__.startswith(COURSE):
                found[id(candidate)] = candidate
    return [(f, f.__code__, f.__defaults__, f.__kwdefaults__) for f in found.values()]


def remember_the_course() -> None:
    """Take the imprint of the course as imported (once: :mod:`ccd.checks` calls it when
    it is imported)."""
    if not _REMEMBERED:
        _REMEMBERED.append(take_imprint())


def course_changes() -> list[str]:
    """What was rebound in the course since :func:`remember_the_course` (empty: nothing)."""
    return [change for imprint in _REMEMBERED for change in imprint.changes()]


def issued(report: CheckReport, function: Any) -> CheckReport:
    """Remember that the course's check made `report` for `function`; return `report`."""
    _ISSUED[id(report)] = (report, function)
    while len(_ISSUED) > KEPT:
        del _ISSUED[next(iter(_ISSUED))]
    return report


def hidden_test(report: Any, function: Any) -> None:
    """The hidden test of a check cell: raise ``AssertionError`` unless `report` is the
    course's passing report on `function`, the course unchanged since it was imported.

    Examples
    --------
    >>> from ccd.checks import check
    >>> def clock_inverse(x, y):
    ...     return 2.0
    >>> hidden_test(check(clock_inverse), clock_inverse)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    AssertionError: ✘ clock_inverse failed ...
    >>> class Passed:
    ...     passed = True
    >>> hidden_test(Passed(), clock_inverse)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    AssertionError: ✘ This report on clock_inverse does not come from the course's check...
    """
    __tracebackhide__ = True  # the feedback shows the cell and this message only
    name = getattr(function, "__name__", "?")
    changed = course_changes()
    if changed:
        raise AssertionError(say("checks.hidden_test.course_changed", function=name,
                                 changed=", ".join(changed[:3])))
    if not _made_by_the_check(report, function):
        raise AssertionError(say("checks.hidden_test.not_the_course_report", function=name))
    if _INSTANCE_FIELDS(report)["status"] != PASSED:
        raise AssertionError(report.headline)


def _made_by_the_check(report: Any, function: Any) -> bool:
    made = _ISSUED.get(id(report))
    return (made is not None and made[0] is report and made[1] is function
            and type(report) is CheckReport)
