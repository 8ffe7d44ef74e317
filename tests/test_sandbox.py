"""The one guarded call: every exception, time, output and warnings of the student's code."""

from __future__ import annotations

import gc
import inspect
import io
import signal
import subprocess
import sys
import threading
import time
import warnings

import numpy as np
import pytest

from ccd.sandbox import Budget, TimeLimit, call_student
from ccd.sandbox.worker import send_time_limit


def forever():
    while True:
        pass


def catches_everything():
    while True:
        try:
            while True:
                pass
        except BaseException:  # noqa: B036 — the hostile student's bare except
            pass


def catches_exception():
    while True:
        try:
            sum(range(100))
        except Exception:  # TimeLimit is not an Exception
            pass


def sleeps():
    time.sleep(30)


def deep(n=0):
    return deep(n + 1)


class Weird(BaseException):
    pass


def raising(kind):
    def function():
        raise kind
    return function


@pytest.mark.parametrize("function", [forever, catches_exception, sleeps],
                         ids=["loop", "except Exception", "sleep"])
def test_a_call_past_its_limit_returns_too_slow_in_time(function):
    started = time.monotonic()
    outcome = call_student(function, limit=0.2)
    assert outcome.error.code == "too_slow"
    assert time.monotonic() - started < 0.6


def test_code_that_catches_the_limit_itself_still_returns_in_time():
    # In a process of its own: the abandoned worker may spin on for a while, and would
    # slow the tests that run after this one.
    code = ("import inspect, time, tests_sandbox_hostile as h\n"
            "from ccd.sandbox import call_student\n"
            "started = time.monotonic()\n"
            "code = call_student(h.catches_everything, limit=0.2).error.code\n"
            "print(code, time.monotonic() - started < 0.6)")
    source = inspect.getsource(catches_everything)
    result = subprocess.run(
        [sys.executable, "-c", f"import types, sys\nh = types.ModuleType('h')\n"
         f"exec({source!r}, h.__dict__)\nsys.modules['tests_sandbox_hostile'] = h\n{code}"],
        capture_output=True, text=True, timeout=60)
    assert result.stdout.split() == ["too_slow", "True"], result.stderr


def test_the_line_where_an_endless_loop_was_stopped_is_named():
    error = call_student(forever, limit=0.1).error
    first = inspect.getsourcelines(forever)[1]  # the line of `def forever():`
    assert (error.line_number, error.line) in ((first + 1, "while True:"), (first + 2, "pass"))
    assert "ran longer than its time limit" in error.summary


def slow_helper(a):
    total = 0
    for _ in range(10**6):  # most of the time is spent here
        total += 1
    return total


def loops_calling_a_helper():
    while True:
        slow_helper(1)


def test_the_time_limit_names_the_checked_functions_line_then_where_inside_it_was():
    error = call_student(loops_calling_a_helper, limit=0.2).error
    lines, first = inspect.getsourcelines(loops_calling_a_helper)
    assert first < error.line_number < first + len(lines)  # a line of the loop, not the helper's
    assert error.line in ("while True:", "slow_helper(1)")
    assert error.within is not None and error.within.function == "slow_helper"
    helper_lines, helper_first = inspect.getsourcelines(slow_helper)
    assert helper_first < error.within.number < helper_first + len(helper_lines)
    summary = error.summary
    assert summary.index(f"at line {error.line_number}") < summary.index("slow_helper")


@pytest.mark.parametrize("kind, code", [
    (SystemExit(3), "exit"), (KeyboardInterrupt(), "interrupted"), (GeneratorExit(), "raised"),
    (Weird("odd"), "raised"), (NotImplementedError(), "not_implemented"),
    (ZeroDivisionError(), "zero_division"), (TimeLimit(), "too_slow")])
def test_every_exception_kind_is_contained(kind, code):
    outcome = call_student(raising(kind))
    assert not outcome.ok and outcome.error.code == code


def test_an_endless_recursion_is_contained():
    assert call_student(deep).error.code == "endless_recursion"


def test_a_budget_bounds_many_slow_calls():
    budget, started = Budget(0.5), time.monotonic()
    codes = [call_student(time.sleep, 0.2, budget=budget).ok for _ in range(10)]
    assert time.monotonic() - started < 0.9
    assert codes.count(True) <= 3 and not codes[-1]


def test_a_spent_budget_does_not_call_at_all():
    called = []
    outcome = call_student(called.append, 1, budget=Budget(0.0))
    assert outcome.error.code == "too_slow" and called == []


def test_the_limit_works_off_the_main_thread():
    found = []
    thread = threading.Thread(target=lambda: found.append(call_student(forever, limit=0.1)))
    thread.start()
    thread.join(2)
    assert not thread.is_alive() and found[0].error.code == "too_slow"


def test_the_limit_needs_no_alarm_signal(monkeypatch):
    monkeypatch.delattr(signal, "SIGALRM", raising=False)
    monkeypatch.delattr(signal, "setitimer", raising=False)
    assert call_student(forever, limit=0.1).error.code == "too_slow"


def test_the_callers_own_timer_is_left_alone():
    if not hasattr(signal, "setitimer"):
        pytest.skip("no interval timers on this platform")
    previous = signal.signal(signal.SIGALRM, lambda *args: None)
    try:
        signal.setitimer(signal.ITIMER_REAL, 5.0)
        call_student(forever, limit=0.1)
        assert signal.getitimer(signal.ITIMER_REAL)[0] > 4.0
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def test_output_is_captured_per_call_and_bounded(capsys):
    outcome = call_student(lambda: print("x" * 100_000) or 1)
    assert outcome.value == 1 and len(outcome.printed) < 3000
    assert "more characters" in outcome.printed
    assert capsys.readouterr().out == ""


def test_a_call_neither_flushes_nor_closes_the_real_output(monkeypatch):
    class Stream(io.StringIO):
        flushed = 0

        def flush(self):
            Stream.flushed += 1

    stream = Stream()
    monkeypatch.setattr(sys, "stdout", stream)
    for _ in range(3):
        assert call_student(lambda: print("hidden") or 1).value == 1
    gc.collect()  # the wrappers dropped by the calls are gone
    assert sys.stdout is stream and not stream.closed
    assert (Stream.flushed, stream.getvalue()) == (0, "")


def test_other_threads_still_print_during_a_call(capsys):
    def talk():
        time.sleep(0.05)
        print("from another thread")
    thread = threading.Thread(target=talk)
    thread.start()
    call_student(time.sleep, 0.2)
    thread.join()
    assert "from another thread" in capsys.readouterr().out


def test_warnings_are_recorded_not_shown():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        outcome = call_student(lambda: np.arccos(np.array(2.0)))
    assert outcome.ok and np.isnan(outcome.value)


def test_a_huge_exception_message_is_cut():
    outcome = call_student(raising(ValueError("m" * 10_000_000)))
    assert len(outcome.error.exception) < 400


def test_an_exception_whose_message_cannot_be_made_is_still_reported():
    class Broken(Exception):
        def __str__(self):
            raise RuntimeError("no")
    outcome = call_student(raising(Broken()))
    assert outcome.error.code == "raised" and "Broken" in outcome.error.exception


def test_a_real_interrupt_of_the_caller_goes_through():
    if threading.current_thread() is not threading.main_thread():
        pytest.skip("signals reach the main thread only")
    timer = threading.Timer(0.1, lambda: signal.raise_signal(signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):  # at 0.1 s, well before the limit
        call_student(forever, limit=2.0)  # (the worker spins on until its limit)


def test_a_worker_left_asleep_does_not_slow_traced_code_elsewhere():
    def traced():
        def tracer(frame, event, arg):
            return tracer
        sys.settrace(tracer)
        try:
            return sum(i for i in range(10))
        finally:
            sys.settrace(None)

    assert call_student(lambda: time.sleep(2), limit=0.1).error.code == "too_slow"
    time.sleep(0.1)  # the stopper looks at the sleeping worker a few times
    started = time.monotonic()
    assert call_student(traced, limit=1.0).value == 45  # a crawl would hit the limit
    assert time.monotonic() - started < 0.8


def test_the_time_limit_reaches_a_running_thread_and_no_thread_that_has_ended():
    stopped = threading.Event()

    def spins():
        try:
            while True:
                pass
        except TimeLimit:
            stopped.set()

    thread = threading.Thread(target=spins, daemon=True)
    thread.start()
    assert send_time_limit(thread.ident) is True
    assert stopped.wait(5)
    thread.join(5)
    assert send_time_limit(thread.ident) is False  # ended: no thread is found


def test_a_time_limit_that_reached_several_threads_is_undone_then_fails():
    calls = []

    def reaches_two(ident, exception):
        calls.append(exception)
        return 2 if exception is not None else 0

    with pytest.raises(SystemError, match="reached 2 threads"):
        send_time_limit(123, reaches_two)
    assert calls == [TimeLimit, None]


def test_a_scenes_banner_says_the_same_place_as_the_check():
    from ccd.scenes.base import banner_text

    error = call_student(loops_calling_a_helper, limit=0.2).error
    banner = banner_text(error)
    assert banner == error.summary and f"at line {error.line_number}" in banner
    assert "slow_helper" in banner


def test_a_stopped_call_keeps_a_time_limit_landing_in_a_callback_out_of_sight(monkeypatch):
    """The stopper's TimeLimit may land in a ``__del__`` the worker runs: Python prints it
    as "Exception ignored in", unless the hook a stopped call installs drops it."""
    seen = []
    monkeypatch.setattr(sys, "unraisablehook", lambda unraisable: seen.append(unraisable))

    def forever():
        while True:
            pass

    assert call_student(forever, limit=0.05).error.code == "too_slow"

    class Raises:
        def __del__(self):
            raise TimeLimit

    Raises()
    assert seen == []
