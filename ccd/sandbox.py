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

No in-process guard stops a long call into C that holds the interpreter (a huge
``10**10**8``, a giant ``np.linalg`` call), nor ``os._exit``, which ends the process.
"""

from __future__ import annotations

import builtins
import ctypes
import io
import linecache
import os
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

from .messages import say

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))

CALL_LIMIT = 1.0
"""Seconds one call of the student's function may take before it is stopped."""
TEXT_LIMIT = 300
"""Characters kept of an exception's message or of one line of the student's code."""
PRINTED_LIMIT = 2000
"""Characters kept of what one call printed."""
RESEND_EVERY = 0.01
"""Seconds between two :class:`TimeLimit` sent to a worker that is past its limit."""
RUNNING = 0.001
"""Processor seconds a worker must use between two looks to count as running (a worker
asleep in a C call uses next to none)."""


class TimeLimit(BaseException):
    """Raised inside the student's code when it runs past its time limit.

    A ``BaseException``, like ``KeyboardInterrupt``: ``except Exception`` does not
    catch it, and it is sent again until the student's code stops.
    """

    code = "too_slow"


@dataclass
class Budget:
    """Seconds several guarded calls may take in all (e.g. every case of one check).

    Examples
    --------
    >>> budget = Budget(2.0)
    >>> 0 < budget.left() <= 2.0, budget.spent
    (True, False)
    """

    seconds: float
    started: float = field(default_factory=time.monotonic)

    def left(self) -> float:
        """Seconds still available (0 when spent)."""
        return max(0.0, self.seconds - (time.monotonic() - self.started))

    @property
    def spent(self) -> bool:
        """True when no time is left."""
        return self.left() <= 0.0


NOT_WRITTEN_THERE = "not_written_there"
"""The code of a function read from another notebook where it is not written yet."""
FAILS_THERE = "fails_there"
"""The code of a function read from another notebook where it fails its check."""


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
    """

    function: str
    code: str
    exception: str
    line_number: int | None = None
    line: str = ""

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
        """
        if self.code in (NOT_WRITTEN_THERE, FAILS_THERE):  # the course's sentence: which notebook
            return self.exception.partition(": ")[2] or self.exception
        if self.not_implemented:
            return say("checks.sandbox.not_implemented", function=self.function)
        key = "checks.sandbox.too_slow" if self.code == "too_slow" else "checks.sandbox.raised"
        return say(key, function=self.function, exception=self.exception, where=self._where())

    def _where(self) -> str:
        """Where it happened, with a leading space (`` at line 3: x = 1``), or ``""``."""
        if not self.line_number:
            return ""
        if self.line:
            return " " + say("checks.sandbox.at_line_text", number=self.line_number,
                             line=self.line)
        return " " + say("checks.sandbox.at_line", number=self.line_number)


@dataclass(frozen=True)
class Outcome:
    """The result of :func:`call_student`: a `value`, or an `error`.

    `printed` is what the call printed (bounded), `warnings` the messages of the
    warnings it raised, `seconds` how long it took.
    """

    value: Any = None
    error: StudentError | None = None
    printed: str = ""
    warnings: tuple[str, ...] = ()
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        """True when the call returned a value."""
        return self.error is None


def call_student(function: Callable, *args, limit: float = CALL_LIMIT,
                 budget: Budget | None = None, **kwargs) -> Outcome:
    """Call ``function(*args, **kwargs)`` in the guard; never raise because of the student's code.

    Parameters
    ----------
    function : callable
        The student's function.
    *args, **kwargs
        Its arguments.
    limit : float
        Seconds this call may take.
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
        return Outcome(error=_too_slow(function, None))
    job = _Job(function, args, kwargs)
    worker = _Worker.take()
    worker.run(job)
    try:
        finished = job.done.wait(seconds)
    except BaseException:  # a real Ctrl-C: stop the student's code, let it through
        worker.abandon()
        raise
    if not finished:
        where = worker.student_line()
        worker.abandon()
        if where[0] is not None and not where[1]:  # the worker is being stopped: read it now
            where = (where[0], _line_of(function, where[0]))
        return Outcome(error=_too_slow(function, where), seconds=seconds)
    _Worker.give_back(worker)
    return job.outcome


# ---------------------------------------------------------------------- the worker
@dataclass
class _Job:
    function: Callable
    args: tuple
    kwargs: dict
    done: threading.Event = field(default_factory=threading.Event)
    outcome: Outcome = field(default_factory=Outcome)


class _Worker:
    """A thread that runs the student's calls one at a time."""

    _idle: list[_Worker] = []
    _lock = threading.Lock()

    def __init__(self) -> None:
        self._jobs: queue.SimpleQueue[_Job] = queue.SimpleQueue()
        self._abandoned = False
        self._thread = threading.Thread(target=self._serve, name="ccd-student", daemon=True)
        self._thread.start()

    @classmethod
    def take(cls) -> _Worker:
        """An idle worker, or a new one (a nested guarded call takes another)."""
        with cls._lock:
            return cls._idle.pop() if cls._idle else cls()

    @classmethod
    def give_back(cls, worker: _Worker) -> None:
        with cls._lock:
            if not worker._abandoned and len(cls._idle) < 4:
                cls._idle.append(worker)

    def run(self, job: _Job) -> None:
        self._job = job
        self._jobs.put(job)

    def _serve(self) -> None:
        try:
            while not self._abandoned:
                job = self._jobs.get()
                job.outcome = _run(job)
                job.done.set()
        except BaseException:  # noqa: B036 — a TimeLimit that landed after the student's code
            return  # an abandoned worker simply ends

    def abandon(self) -> None:
        """Stop waiting for this worker; keep sending it :class:`TimeLimit` until it stops."""
        self._abandoned = True
        threading.Thread(target=self._stop, args=(self._job,), name="ccd-student-stop",
                         daemon=True).start()

    def _stop(self, job: _Job) -> None:
        """Send :class:`TimeLimit` while the worker runs, until its job ends.

        Nothing is sent while it waits in a C call that uses no processor (``time.sleep``):
        an exception left pending there would slow every other thread (CPython 3.11 flags
        it for the whole interpreter) until the call returns.
        """
        clock = _cpu_clock(self._thread.ident)
        used = None
        while self._thread.is_alive() and not job.done.is_set():
            now = clock() if clock is not None else None
            if now is None or (used is not None and now - used > RUNNING):  # it runs: send
                _send_time_limit(self._thread.ident)
            used = now
            job.done.wait(RESEND_EVERY)

    def student_line(self) -> tuple[int | None, str]:
        """The line of the student's code this worker is running now.

        Read from memory only (no source file is opened while the student's code runs:
        each read would hand it the interpreter for a while).
        """
        frame = sys._current_frames().get(self._thread.ident)
        walked = traceback.walk_stack(frame) if frame is not None else iter(())
        frames = traceback.StackSummary.extract(walked, lookup_lines=False)
        return _deepest_student_line(reversed(frames), read=False)


def _nothing() -> None:
    return None


def _cpu_clock(ident: int | None) -> Callable[[], float] | None:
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


def _send_time_limit(ident: int | None) -> None:
    if ident is not None and hasattr(ctypes, "pythonapi"):
        ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(ident),
                                                   ctypes.py_object(TimeLimit))


def _run(job: _Job) -> Outcome:
    """Run `job` in the worker thread: value or error, output and warnings captured."""
    started = time.monotonic()
    printed = io.StringIO()
    with _captured(printed), warnings.catch_warnings(record=True) as caught, \
            np.errstate(all="ignore"):
        warnings.simplefilter("always")
        try:
            value, error = job.function(*job.args, **job.kwargs), None
        except BaseException as exc:  # noqa: B036 — the student's code may raise anything
            value, error = None, describe_error(job.function, exc)
    return Outcome(value=value, error=error, printed=_bounded(printed.getvalue(), PRINTED_LIMIT),
                   warnings=tuple(_bounded(str(w.message), TEXT_LIMIT) for w in caught[:5]),
                   seconds=time.monotonic() - started)


# ---------------------------------------------------------------------- output
class _ThreadOutput(io.TextIOBase):
    """Writes of the registered threads go to their buffer; other threads' go on as usual."""

    def __init__(self, underlying) -> None:
        self.underlying = underlying
        self.buffers: dict[int, io.StringIO] = {}

    def write(self, text) -> int:
        buffer = self.buffers.get(threading.get_ident())
        if buffer is None:
            return self.underlying.write(text)
        if buffer.tell() <= PRINTED_LIMIT:
            buffer.write(str(text)[: PRINTED_LIMIT + 1])
        return len(text)

    def flush(self) -> None:
        if threading.get_ident() not in self.buffers:
            self.underlying.flush()

    def __getattr__(self, name):  # encoding, isatty, fileno… of the real stream
        return getattr(self.underlying, name)


_output_lock = threading.Lock()


class _captured:
    """Capture what the current thread prints on stdout and stderr into `buffer`."""

    def __init__(self, buffer: io.StringIO) -> None:
        self.buffer = buffer

    def __enter__(self):
        with _output_lock:
            for name in ("stdout", "stderr"):
                stream = getattr(sys, name)
                if not isinstance(stream, _ThreadOutput):
                    stream = _ThreadOutput(stream)
                    setattr(sys, name, stream)
                stream.buffers[threading.get_ident()] = self.buffer
        return self

    def __exit__(self, *exc) -> None:
        with _output_lock:
            for name in ("stdout", "stderr"):
                stream = getattr(sys, name)
                if isinstance(stream, _ThreadOutput):
                    stream.buffers.pop(threading.get_ident(), None)
                    if not stream.buffers:
                        setattr(sys, name, stream.underlying)


# ---------------------------------------------------------------------- errors
def describe_error(function: Callable, exc: BaseException) -> StudentError:
    """Build the :class:`StudentError` for `exc`, raised while `function` ran.

    Examples
    --------
    >>> describe_error(abs, ZeroDivisionError("division by zero")).exception
    'ZeroDivisionError: division by zero'
    """
    name = getattr(function, "__name__", None)
    name = name if isinstance(name, str) else type(function).__name__
    if isinstance(exc, NotImplementedError):
        name = _raising_function(exc) or name
    number, text = _deepest_student_line(traceback.extract_tb(exc.__traceback__))
    return StudentError(function=name, code=error_code(exc), exception=_exception_text(exc),
                        line_number=number, line=text)


def error_code(exc: BaseException) -> str:
    """The stable code of `exc`, which hints match on (never its message).

    An error of the course (e.g. :class:`ccd.chain.JointIndexError`) carries its own
    ``code``; Python's exceptions get one by their type.

    Examples
    --------
    >>> error_code(NotImplementedError()), error_code(ZeroDivisionError())
    ('not_implemented', 'zero_division')
    """
    code = getattr(type(exc), "code", None)
    if isinstance(code, str) and code and type(exc).__module__.startswith("ccd."):
        return code
    for kind, name in _CODES:
        if isinstance(exc, kind):
            return name
    return "raised"


_CODES = ((NotImplementedError, "not_implemented"), (RecursionError, "endless_recursion"),
          (ZeroDivisionError, "zero_division"), (SystemExit, "exit"),
          (KeyboardInterrupt, "interrupted"), (TimeLimit, "too_slow"))


def _too_slow(function: Callable, where: tuple[int | None, str] | None) -> StudentError:
    number, text = where or (None, "")
    name = getattr(function, "__name__", None)
    return StudentError(function=name if isinstance(name, str)
                        else say("checks.sandbox.your_function"), code="too_slow",
                        exception=f"TimeLimit: {say('checks.sandbox.time_limit')}",
                        line_number=number, line=text)


def _line_of(function: Callable, number: int) -> str:
    code = getattr(function, "__code__", None)
    filename = getattr(code, "co_filename", "")
    return _bounded(linecache.getline(filename, number).strip(), TEXT_LIMIT) if filename else ""


def _exception_text(exc: BaseException) -> str:
    """``"Type: message"``, bounded; a message that cannot be made is said so.

    The course's own errors show as the Python exception they are (``ValueError``,
    ``NotImplementedError``), the name a student knows.
    """
    kind = type(exc).__name__
    if type(exc).__module__.startswith("ccd."):  # the Python exception it is a kind of
        kind = next(k.__name__ for k in type(exc).__mro__ if k.__module__ == "builtins")
    not_shown = say("checks.sandbox.message_not_shown")
    try:
        message = str(exc) if type(exc).__str__ in _SAFE_STR else not_shown
    except BaseException:  # noqa: B036 — a broken __str__ of the student's exception
        message = not_shown
    text = f"{kind}: {message}" if message else kind
    return _bounded(text, TEXT_LIMIT)


_SAFE_STR = frozenset(kind.__str__ for kind in vars(builtins).values()
                     if isinstance(kind, type) and issubclass(kind, BaseException))
"""The ``__str__`` of Python's own exceptions (NameError's says which name): safe to call;
a student's own ``__str__`` is never run outside the guard."""


def _bounded(text: str, limit: int) -> str:
    """`text` cut to `limit` characters, saying how much was cut.

    Examples
    --------
    >>> _bounded("abcdef", 3)
    'abc… (3 more characters)'
    """
    if len(text) <= limit:
        return text
    return f"{text[:limit]}… ({say('checks.sandbox.more_characters', count=len(text) - limit)})"


def _deepest_student_line(frames, read: bool = True) -> tuple[int | None, str]:
    """The deepest frame that is not in this package nor in a library.

    With `read` False, only lines already in memory (a notebook's cells) are shown.
    """
    found = None
    for frame in frames:
        if _is_student_file(frame.filename):
            found = frame
    if found is None:
        return None, ""
    text = (found.line or "") if read else ""
    if not text and (read or found.filename in linecache.cache):
        text = linecache.getline(found.filename, found.lineno or 0)
    return found.lineno, _bounded(text.strip(), TEXT_LIMIT)


def _raising_function(exc: BaseException) -> str | None:
    """The name of the function in which `exc` was raised."""
    frames = traceback.extract_tb(exc.__traceback__)
    return frames[-1].name if frames and frames[-1].name != "<module>" else None


def _is_student_file(filename: str) -> bool:
    path = os.path.abspath(filename)
    library = ("site-packages" in path or "dist-packages" in path
               or path.startswith(os.path.dirname(os.__file__)))
    return not path.startswith(_PACKAGE_DIR) and not library
