"""The worker and its stopper: the threads in which the student's code runs, and how a
call past its limit is stopped.

A worker thread runs one call at a time and catches every ``BaseException``. When the
caller stops waiting, a stopper thread sends the worker :class:`~ccd.sandbox.TimeLimit`
(through ``PyThreadState_SetAsyncExc``) again and again while it runs, until its call
ends; a worker that keeps running is left behind and the next call gets a new one. No
signal is used, so it works off the main thread and on Windows.
"""

from __future__ import annotations

import contextvars
import ctypes
import io
import queue
import sys
import threading
import time
import traceback
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .capture import PRINTED_LIMIT, captured
from .errors import TimeLimit, describe_error
from .outcome import Outcome
from .wording import TEXT_LIMIT, bounded

RESEND_EVERY = 0.01
"""Seconds between two :class:`TimeLimit` sent to a worker that is past its limit."""
RUNNING = 0.001
"""Processor seconds a worker must use between two looks to count as running (a worker
asleep in a C call uses next to none)."""
IDLE_KEPT = 4
"""Idle workers kept for the next calls (a nested guarded call takes another)."""


@dataclass
class Job:
    """One call of the student's function, and its outcome once `done` is set."""

    function: Callable
    args: tuple
    kwargs: dict
    context: contextvars.Context = field(default_factory=contextvars.copy_context)
    """The caller's context (its language, :mod:`ccd.messages`): the job runs in it."""
    done: threading.Event = field(default_factory=threading.Event)
    outcome: Outcome = field(default_factory=Outcome)


class Worker:
    """A thread that runs the student's calls one at a time."""

    _idle: list[Worker] = []
    _lock = threading.Lock()

    def __init__(self) -> None:
        self._jobs: queue.SimpleQueue[Job] = queue.SimpleQueue()
        self._abandoned = False
        self._thread = threading.Thread(target=self._serve, name="ccd-student", daemon=True)
        self._thread.start()

    @classmethod
    def take(cls) -> Worker:
        """An idle worker, or a new one (a nested guarded call takes another)."""
        with cls._lock:
            return cls._idle.pop() if cls._idle else cls()

    @classmethod
    def give_back(cls, worker: Worker) -> None:
        """Keep `worker` for a next call (unless it was abandoned, or enough are kept)."""
        with cls._lock:
            if not worker._abandoned and len(cls._idle) < IDLE_KEPT:
                cls._idle.append(worker)

    def run(self, job: Job) -> None:
        """Start `job` in this worker's thread."""
        self._job = job
        self._jobs.put(job)

    def _serve(self) -> None:
        try:
            while not self._abandoned:
                job = self._jobs.get()
                job.outcome = job.context.run(run_job, job)
                job.done.set()
        except BaseException:  # noqa: B036 — a TimeLimit that landed after the student's code
            return  # an abandoned worker simply ends

    def abandon(self) -> None:
        """Stop waiting for this worker; keep sending it :class:`TimeLimit` until it stops."""
        self._abandoned = True
        quiet_time_limits()
        threading.Thread(target=self._stop, args=(self._job,), name="ccd-student-stop",
                         daemon=True).start()

    def _stop(self, job: Job) -> None:
        """Send :class:`TimeLimit` while the worker runs, until its job ends.

        Nothing is sent while it waits in a C call that uses no processor (``time.sleep``):
        an exception left pending there would slow every other thread (CPython 3.11 flags
        it for the whole interpreter) until the call returns.
        """
        clock = cpu_clock(self._thread.ident)
        used = None
        while self._thread.is_alive() and not job.done.is_set():
            now = clock() if clock is not None else None
            if now is None or (used is not None and now - used > RUNNING):  # it runs: send
                if not send_time_limit(self._thread.ident):
                    return  # the thread has ended since it was looked at
            used = now
            job.done.wait(RESEND_EVERY)

    def stack(self) -> list[traceback.FrameSummary]:
        """The frames this worker is running now, outermost first (their lines not read:
        no source file is opened while the student's code runs, as each read would hand
        it the interpreter for a while)."""
        frame = sys._current_frames().get(self._thread.ident)
        walked = traceback.walk_stack(frame) if frame is not None else iter(())
        return list(reversed(traceback.StackSummary.extract(walked, lookup_lines=False)))


def quiet_time_limits() -> None:
    """From now on, a :class:`TimeLimit` that lands in a callback the worker was running is
    not printed; every other unraisable exception still goes to the hook in place before.

    The stopper's exception can arrive while the worker runs an object's ``__del__`` or a
    weak reference's callback (the garbage collector runs them in whatever thread it is
    in). Python cannot raise there: it would print "Exception ignored in …" with
    ``TimeLimit`` in the student's notebook, though the stopper simply sends it again until
    the call ends. Installed once, by the first call stopped.

    Examples
    --------
    >>> import sys
    >>> seen, before = [], sys.unraisablehook
    >>> sys.unraisablehook = lambda unraisable: seen.append(unraisable.exc_type.__name__)
    >>> quiet_time_limits(); quiet_time_limits()            # the second call changes nothing
    >>> class Raises:
    ...     def __init__(self, exception):
    ...         self.exception = exception
    ...     def __del__(self):
    ...         raise self.exception
    >>> Raises(TimeLimit).exception.__name__, Raises(ValueError).exception.__name__
    ('TimeLimit', 'ValueError')
    >>> seen
    ['ValueError']
    >>> sys.unraisablehook = before
    """
    previous = sys.unraisablehook
    if getattr(previous, "drops_time_limits", False):
        return

    def hook(unraisable: Any) -> None:
        if unraisable.exc_type is not TimeLimit:
            previous(unraisable)

    hook.drops_time_limits = True  # type: ignore[attr-defined]
    sys.unraisablehook = hook


def cpu_clock(ident: int | None) -> Callable[[], float | None] | None:
    """A function giving the processor time the thread `ident` used, where the system tells."""
    try:
        clock = time.pthread_getcpuclockid(ident)
    except (AttributeError, OSError, TypeError, OverflowError):  # Windows, macOS…
        return None

    def used() -> float | None:
        try:
            return time.clock_gettime(clock)
        except OSError:  # the thread has ended
            return None

    return used


def _set_async_exc(ident: int, exception: type[BaseException] | None) -> int:
    """CPython's ``PyThreadState_SetAsyncExc``: how many threads it reached (None undoes)."""
    exc = ctypes.py_object(exception) if exception is not None else None
    return ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(ident), exc)


def send_time_limit(ident: int | None,
                    set_async_exc: Callable[[int, type | None], int] = _set_async_exc) -> bool:
    """Raise :class:`TimeLimit` in the thread `ident`; False when there is no such thread.

    As CPython's documentation asks, the result is checked: 0 means the thread was not
    found; more than 1 must never happen, and is undone (sent again with no exception)
    before failing.

    Examples
    --------
    >>> send_time_limit(None)
    False
    >>> send_time_limit(12, lambda ident, exception: 0)
    False
    """
    if ident is None or not hasattr(ctypes, "pythonapi"):
        return False
    reached = set_async_exc(ident, TimeLimit)
    if reached > 1:
        set_async_exc(ident, None)
        raise SystemError(f"PyThreadState_SetAsyncExc reached {reached} threads for {ident}")
    return reached == 1


def run_job(job: Job) -> Outcome:
    """Run `job` in the worker thread: value or error, output and warnings captured."""
    started = time.monotonic()
    printed = io.StringIO()
    with captured(printed), warnings.catch_warnings(record=True) as caught, \
            np.errstate(all="ignore"):
        warnings.simplefilter("always")
        try:
            value, error = job.function(*job.args, **job.kwargs), None
        except BaseException as exc:  # noqa: B036 — the student's code may raise anything
            value, error = None, describe_error(job.function, exc)
    return Outcome(value=value, error=error, printed=bounded(printed.getvalue(), PRINTED_LIMIT),
                   warnings=tuple(bounded(str(w.message), TEXT_LIMIT) for w in caught[:5]),
                   seconds=time.monotonic() - started)
