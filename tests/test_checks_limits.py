"""The check of ccd_step_2d_limited: a right step passes, each typical mistake gets its hint."""

from __future__ import annotations

import numpy as np
import pytest

from ccd import Chain, check
from ccd.checks.limits import limited_turn, limits_cases, same_turn


def angle(a, b):
    """The signed angle from a to b, written here (never taken from the package)."""
    value = float(np.arctan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]))
    return np.pi if value <= -np.pi else value


def make_step(turn, stop: int = 0):
    """A limited CCD step whose turn at joint i is ``turn(chain, target, i, lower, upper)``."""

    def ccd_step_2d_limited(chain, target, joint, lower, upper):
        for i in range(joint, stop - 1, -1):
            chain.rotate_around(i, turn(chain, np.asarray(target), i, lower, upper))

    return ccd_step_2d_limited


def alpha(chain, target, i):
    pivot = chain.joint(i)
    if min(np.linalg.norm(chain.effector - pivot), np.linalg.norm(target - pivot)) < 1e-12:
        return 0.0
    return angle(chain.effector - pivot, target - pivot)


def right(chain, target, i, lower, upper):
    theta = chain.thetas[i]
    return float(np.clip(theta + alpha(chain, target, i), lower[i], upper[i]) - theta)


def ignored(chain, target, i, lower, upper):
    return alpha(chain, target, i)


def on_alpha(chain, target, i, lower, upper):
    return float(np.clip(alpha(chain, target, i), lower[i], upper[i]))


def absolute(chain, target, i, lower, upper):
    phi = float(np.sum(chain.thetas[: i + 1]))
    return float(np.clip(phi + alpha(chain, target, i), lower[i], upper[i]) - phi)


def wrong_index(chain, target, i, lower, upper):
    theta = chain.thetas[i]
    return float(np.clip(theta + alpha(chain, target, i), lower[i - 1], upper[i - 1]) - theta)


def degrees(chain, target, i, lower, upper):
    theta = np.degrees(chain.thetas[i])
    wanted = np.clip(theta + np.degrees(alpha(chain, target, i)), lower[i], upper[i])
    return float(wanted - theta)


def ccd_step_2d_limited(chain, target, joint, lower, upper):
    """The right step, recursive, as a student writes it."""
    chain.rotate_around(joint, right(chain, np.asarray(target), joint, lower, upper))
    if joint > 0:
        ccd_step_2d_limited(chain, target, joint - 1, lower, upper)


def test_a_right_step_passes_recursive_or_loop():
    assert check(ccd_step_2d_limited).passed
    assert check(make_step(right)).passed


@pytest.mark.parametrize(("turn", "code"), [
    (ignored, "limits_ignored"), (on_alpha, "limits_on_alpha"),
    (absolute, "absolute_direction"), (wrong_index, "wrong_index"), (degrees, "degrees"),
])
def test_each_mistake_of_the_turn_gets_its_hint(turn, code):
    report = check(make_step(turn))
    assert not report.passed
    assert report.hint_codes[0] == code
    assert code in report.hint_codes


def test_the_root_skipped():
    report = check(make_step(right, stop=1))
    assert not report.passed
    assert "root_skipped" in report.hint_codes


def test_the_wrong_order_and_nothing_turned():
    def from_root(chain, target, joint, lower, upper):
        for i in range(joint + 1):
            chain.rotate_around(i, right(chain, np.asarray(target), i, lower, upper))

    def nothing(chain, target, joint, lower, upper):
        pass

    assert "from_root" in check(_named(from_root)).hint_codes
    assert "nothing_turned" in check(_named(nothing)).hint_codes


def _named(function):
    function.__name__ = "ccd_step_2d_limited"
    return function


def test_hostile_steps_are_contained():
    def writes_limits(chain, target, joint, lower, upper):
        lower[:] = -3.0
        make_step(right)(chain, target, joint, lower, upper)

    def moves_outside(chain, target, joint, lower, upper):
        make_step(right)(chain, target, joint, lower, upper)
        chain._points[-1] += 1.0

    def loops(chain, target, joint, lower, upper):
        while True:
            pass

    def exits(chain, target, joint, lower, upper):
        raise SystemExit(3)

    assert "limits_changed" in check(_named(writes_limits)).hint_codes
    assert "moved_outside" in check(_named(moves_outside)).hint_codes
    assert check(_named(loops)).passed is False
    assert check(_named(exits)).passed is False


def test_an_unwritten_step_is_calm():
    def ccd_step_2d_limited(chain, target, joint, lower, upper):
        raise NotImplementedError()

    assert check(ccd_step_2d_limited).status == "not_implemented"


def test_every_case_starts_within_its_limits_and_limits_bite_somewhere():
    bites = 0
    for case in limits_cases():
        points, target, joint, lower, upper = (np.array(x) if k != 2 else x
                                               for k, x in enumerate(case.inputs))
        thetas = Chain.from_points(points).thetas
        assert np.all(lower <= thetas + 1e-9) and np.all(thetas <= upper + 1e-9), case.call
        turn = limited_turn(points, target, joint, lower, upper)
        bites += not same_turn(turn.limited, turn.alpha)
    assert bites >= 10


def test_same_turn_is_modulo_a_whole_turn():
    assert same_turn(-np.pi, np.pi)
    assert not same_turn(0.1, 0.2)


def test_a_step_that_swaps_the_chains_method_or_returns_garbage_is_judged_not_trusted():
    def fakes_rotations(chain, target, joint, lower, upper):
        chain.rotations.append("a turn")  # records that were not made by rotate_around

    def returns_garbage(chain, target, joint, lower, upper):
        make_step(right)(chain, target, joint, lower, upper)
        return object()

    def rebinds(chain, target, joint, lower, upper):
        chain.rotate_around = lambda i, angle, axis=None: None
        make_step(right)(chain, target, joint, lower, upper)

    assert not check(_named(fakes_rotations)).passed
    assert check(_named(returns_garbage)).passed  # the step returns nothing: ignored
    assert not check(_named(rebinds)).passed
