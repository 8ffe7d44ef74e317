"""A check cell under nbgrader: the report shown at once, and raised when validating.

A graded check cell of the course reads::

    report = check(clock_forward, show=True)

and the teacher's copy adds a hidden test, ``hidden_test(report, clock_forward)``
(:mod:`ccd.checks.hidden_test`: the course's verdict, which the student's cells cannot replace).
nbgrader grades a test cell by its outputs: an error (or anything written to stderr)
scores 0, a last expression whose text is a number is a partial score, anything else
scores full points. So the report is *displayed* (not the cell's value, which nbgrader
would try to read as a number), and the hidden test's error, worded as the report's
headline, is what scores 0 — under the report itself in the student's feedback.

``nbgrader validate`` runs the student's notebook, which has no hidden test, with the
environment variable ``NBGRADER_VALIDATING`` set: then :func:`show` (what
``check(f, show=True)`` calls) raises the headline of a failing report, so that
validation names each function that still fails.
"""

from __future__ import annotations

import os

from .report import CheckReport

VALIDATING = "NBGRADER_VALIDATING"
"""The environment variable nbgrader sets while ``nbgrader validate`` runs a notebook."""


class CheckFailed(AssertionError):
    """A failing check, raised by :func:`show` while nbgrader validates the notebook."""


def validating() -> bool:
    """True while ``nbgrader validate`` runs the notebook (it sets ``NBGRADER_VALIDATING``)."""
    return bool(os.environ.get(VALIDATING))


def show(report: CheckReport) -> None:
    """Display `report` in the notebook; while nbgrader validates, raise when it failed.

    Returns nothing, so that the cell has no value for nbgrader to read as a score.

    Examples
    --------
    >>> from ccd.checks import check
    >>> def clock_forward(theta):
    ...     raise NotImplementedError()
    >>> show(check(clock_forward))  # doctest: +ELLIPSIS
    ✎ clock_forward is not implemented yet: ...
    >>> os.environ[VALIDATING] = "1"
    >>> show(check(clock_forward))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ccd.checks.grading.CheckFailed: ✎ clock_forward is not implemented yet...
    >>> del os.environ[VALIDATING]
    """
    __tracebackhide__ = True  # IPython shows the student's cell, not this frame
    _display(report)
    if validating() and not report.passed:
        raise CheckFailed(report.headline)  # nbgrader validate: this function fails its check


def _display(report: CheckReport) -> None:
    """IPython's display in a notebook, ``print`` elsewhere (a doctest, a script)."""
    try:
        from IPython import get_ipython
        from IPython.display import display
    except ImportError:  # pragma: no cover - IPython comes with Jupyter
        get_ipython = None
    if get_ipython is not None and get_ipython() is not None:
        display(report)
    else:
        print(report)
