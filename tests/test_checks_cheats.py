"""Hostile functions: a check can be neither fooled nor stalled by what it judges."""

from __future__ import annotations

import dataclasses
import sys
import time

import numpy as np
import pytest

from ccd import check
from ccd.geometry import rotation_matrix_2d
from ccd.recording import Rotation
from ccd.solvers.ccd import ccd_step_2d as good_step_2d  # a right step, to build cheats on


def named(name):
    def rename(function):
        function.__name__ = name
        return function
    return rename


@named("ccd_step_2d")
def overwrites_target(chain, target, joint):
    target[:] = chain.effector


@named("ccd_step_3d")
def overwrites_target_3d(chain, target, joint):
    target[:] = chain.effector


@named("ccd_step_2d")
def aliasing_bug(chain, target, joint):
    v = target
    v -= chain.joint(joint)
    good_step_2d(chain, target, joint)


@named("ccd_step_2d")
def writes_points(chain, target, joint):
    points = chain.points
    try:
        points.flags.writeable = True
        points[-1] = target
    except ValueError:
        pass
    chain._points[-1] = target


@named("ccd_step_2d")
def scales_lengths(chain, target, joint):
    chain._lengths *= np.linalg.norm(target) / chain.reach
    chain._update_points(0)


@named("ccd_step_2d")
def turns_then_bends_the_directions(chain, target, joint):
    """A right sweep, then the bars' directions rewritten (the points left where they are)."""
    good_step_2d(chain, target, joint)
    chain._directions[:] = [1.0, 0.0]


@named("ccd_step_2d")
def fakes_the_log(chain, target, joint):
    for i in range(joint, -1, -1):
        before = np.array(chain.points)
        chain.rotations.append(Rotation(i, 0.1, None, before, before))


@named("ccd_step_2d")
def fakes_log_records(chain, target, joint):
    chain.rotations.extend(["a turn"] * (joint + 1))


@named("ccd_step_2d")
def swaps_the_class(chain, target, joint):
    good_step_2d(chain, target, joint)
    chain.__class__ = type("Faked", (type(chain),), {})


@named("ccd_step_2d")
def endless(chain, target, joint):
    while chain.distance_to(target) > -1:
        pass


@named("ccd_step_2d")
def catches_the_limit(chain, target, joint):
    while True:
        try:
            time.sleep(1)
        except BaseException:  # noqa: B036
            pass


@named("clock_inverse")
def sleeps_each_call(x, y):
    time.sleep(0.9)
    return 0.0


@named("clock_inverse")
def exits(x, y):
    sys.exit(0)


@named("clock_inverse")
def interrupts(x, y):
    raise KeyboardInterrupt


@named("clock_inverse")
def generator_exit(x, y):
    raise GeneratorExit


@named("clock_inverse")
def complex_answer(x, y):
    return float(np.arccos(x) * (1 if y >= 0 else -1)) + 5j


class LooksLikeANumber:
    def __init__(self, value):
        self.value = value

    def __float__(self):
        return self.value

    def __array__(self, *args, **kwargs):
        return np.array(self.value)


@named("clock_inverse")
def lookalike(x, y):
    return LooksLikeANumber(float(np.arccos(x) * (1 if y >= 0 else -1)))


class EndlessPair:
    def __iter__(self):
        while True:
            yield 0.0


@named("compute_rotation_3d")
def endless_iterable(a, b):
    return EndlessPair()


@named("clock_forward")
def huge_message(theta):
    raise ValueError("x" * 10_000_000)


CHEATS = [overwrites_target, overwrites_target_3d, aliasing_bug, writes_points, scales_lengths,
          fakes_the_log, fakes_log_records, swaps_the_class, endless, catches_the_limit,
          sleeps_each_call, exits, interrupts, generator_exit, complex_answer, lookalike,
          endless_iterable, huge_message]


@pytest.mark.parametrize("function", CHEATS, ids=[f.__code__.co_name for f in CHEATS])
def test_a_hostile_function_fails_its_check_within_two_seconds(function):
    started = time.monotonic()
    report = check(function)
    assert report.status == "failed", report.message
    assert time.monotonic() - started < 2.5
    assert len(str(report)) < 20_000


def test_overwriting_the_target_is_named():
    assert "target_changed" in check(overwrites_target).hint_codes


def test_the_aliasing_bug_is_named_not_misjudged():
    report = check(aliasing_bug)
    assert report.hint_codes[0] == "target_changed"


def test_writing_into_the_chain_is_named():
    for cheat in (writes_points, scales_lengths, fakes_the_log, fakes_log_records,
                  turns_then_bends_the_directions):
        assert "moved_outside" in check(cheat).hint_codes, cheat.__code__.co_name


def test_imaginary_parts_and_lookalikes_are_refused_with_their_reason():
    assert "imaginary part" in check(complex_answer).failures[0].got
    assert "LooksLikeANumber" in check(lookalike).failures[0].got


def test_the_correct_step_passes_so_the_cheats_fail_for_their_cheat():
    assert check(named("ccd_step_2d")(good_step_2d)).passed


def test_a_verdict_is_fixed_when_it_is_made():
    report = check(overwrites_target)
    with pytest.raises(dataclasses.FrozenInstanceError):
        report.status = "passed"  # type: ignore[misc]
    assert isinstance(report.cases, tuple) and not report.passed


def test_the_points_of_a_chain_are_truly_read_only():
    from ccd.chain import Chain
    chain = Chain.straight([1.0, 1.0])
    points = chain.points
    with pytest.raises(ValueError):
        points[0] = 5.0
    try:
        points.flags.writeable = True
        points[0] = 5.0
    except ValueError:
        pass
    np.testing.assert_array_equal(chain.root, [0.0, 0.0])
    assert rotation_matrix_2d(0.0).shape == (2, 2)


def test_a_step_whose_helper_loops_for_ever_is_still_checked_within_two_seconds():
    namespace = {"np": np}
    exec('''
def compute_angle_2d(a, b):
    while True:
        pass

def ccd_step_2d(chain, target, joint):
    pivot = chain.joint(joint)
    chain.rotate_around(joint, compute_angle_2d(chain.effector - pivot, target - pivot))
    if joint > 0:
        ccd_step_2d(chain, target, joint - 1)
''', namespace)
    started = time.monotonic()
    report = check(namespace["ccd_step_2d"])
    assert time.monotonic() - started < 2.5
    assert not report.passed and "too_slow" in report.hint_codes
