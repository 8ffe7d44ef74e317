"""The one guarded call through which the course runs the student's code.

Checks, ``try_it``, replays, figures drawn with the student's function, the watch and
teach panels and the frame loop of the live scenes all call the student's code through
:func:`call_student`. Whatever that code does, the call returns an :class:`Outcome`
within its time limit: the value, or a :class:`StudentError` that names the mistake with
a stable ``code`` (hints match on it, never on a message) and the student's own line.

How it holds:

- **Exceptions**: the call runs in a worker thread that catches every ``BaseException``
  (``SystemExit``, ``KeyboardInterrupt`` raised by the student, ``GeneratorExit`` …). A
  real Ctrl-C reaches the caller's thread, which stops waiting and lets it through.
- **Time**: the caller waits at most `limit` seconds (and no longer than a
  :class:`Budget` has left), then returns ``too_slow``. The worker is sent a
  :class:`TimeLimit` (a ``BaseException``, so ``except Exception`` does not catch it)
  again and again until it gives up; a worker that keeps running is left behind and the
  next call gets a new one. No signal is used, so it works off the main thread and on
  Windows, and leaves the caller's own timers alone.
- **Output and warnings**: what the student's code prints is captured per call (other
  threads still print as usual) and bounded; warnings are recorded, never shown.

Its parts, one module each: :mod:`~ccd.sandbox.worker` (the worker and its stopper),
:mod:`~ccd.sandbox.capture` (output capture), :mod:`~ccd.sandbox.errors` (error
description), :mod:`~ccd.sandbox.wording` (what the student reads), and
:mod:`~ccd.sandbox.outcome` (what a call gives back); the time limits are the course's
time policy, :mod:`ccd.time_policy`.

No in-process guard stops a long call into C that holds the interpreter (a huge
``10**10**8``, a giant ``np.linalg`` call), nor ``os._exit``, which ends the process.
"""

from __future__ import annotations

from collections.abc import Callable

from .. import time_policy
from .capture import PRINTED_LIMIT
from .errors import TimeLimit, describe_error, error_code, too_slow
from .outcome import Budget, Outcome
from .wording import (
    FAILS_THERE,
    NOT_WRITTEN_THERE,
    TEXT_LIMIT,
    UNREADABLE_THERE,
    Place,
    StudentError,
)
from .worker import RESEND_EVERY, RUNNING, Job, Worker

CALL_LIMIT = time_policy.CALL
"""Seconds one call of the student's function may take before it is stopped."""

__all__ = ["CALL_LIMIT", "FAILS_THERE", "NOT_WRITTEN_THERE", "PRINTED_LIMIT", "RESEND_EVERY",
           "RUNNING", "TEXT_LIMIT", "UNREADABLE_THERE", "Budget", "Outcome", "Place",
           "StudentError", "TimeLimit", "call_student", "describe_error", "error_code"]


def call_student(function: Callable, *args, limit: float = time_policy.CALL,
                 budget: Budget | None = None, **kwargs) -> Outcome:
    """Call ``function(*args, **kwargs)`` in the guard; never raise because of the student's code.

    Parameters
    ----------
    function : callable
        The student's function.
    *args, **kwargs
        Its arguments.
    limit : float
        Seconds this call may take (:data:`ccd.time_policy.CALL` unless said).
    budget : Budget, optional
        The time several calls share; the call gets at most what is left of it.

    Examples
    --------
    >>> call_student(abs, -2).value
    2
    >>> def unwritten(x):
    ...     raise NotImplementedError()
    >>> call_student(unwritten, 1).error.code
    'not_implemented'
    >>> def forever():
    ...     while True:
    ...         pass
    >>> call_student(forever, limit=0.05).error.code
    'too_slow'
    """
    seconds = min(limit, budget.left()) if budget is not None else limit
    if seconds <= 0:
        return Outcome(error=too_slow(function))
    job = Job(function, args, kwargs)
    worker = Worker.take()
    worker.run(job)
    try:
        finished = job.done.wait(seconds)
    except BaseException:  # a real Ctrl-C: stop the student's code, let it through
        worker.abandon()
        raise
    if not finished:
        stack = worker.stack()
        worker.abandon()  # the worker is being stopped: its lines can be read now
        return Outcome(error=too_slow(function, stack), seconds=seconds)
    Worker.give_back(worker)
    return job.outcome
