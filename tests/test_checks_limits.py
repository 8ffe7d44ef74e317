"""The check of ccd_step_2d_limited: a right step passes, each typical mistake gets its hint."""

from __future__ import annotations

import numpy as np
import pytest
from wrong_answers import (
    limited_absolute,
    limited_degrees,
    limited_endless,
    limited_exits,
    limited_fakes_rotations,
    limited_from_root,
    limited_ignores_limits,
    limited_loop,
    limited_moves_outside,
    limited_nothing,
    limited_on_alpha,
    limited_rebinds,
    limited_recursive,
    limited_returns_garbage,
    limited_root_skipped,
    limited_unwritten,
    limited_writes_limits,
    limited_wrong_index,
)

from ccd import Chain, check
from ccd.checks.limits import limited_turn, limits_cases, same_turn


def test_a_right_step_passes_recursive_or_loop():
    assert check(limited_recursive).passed
    assert check(limited_loop).passed


@pytest.mark.parametrize(("step", "code"), [
    (limited_ignores_limits, "limits_ignored"), (limited_on_alpha, "limits_on_alpha"),
    (limited_absolute, "absolute_direction"), (limited_wrong_index, "wrong_index"),
    (limited_degrees, "degrees"),
])
def test_each_mistake_of_the_turn_gets_its_hint(step, code):
    report = check(step)
    assert not report.passed
    assert report.hint_codes[0] == code
    assert code in report.hint_codes


def test_the_root_skipped():
    report = check(limited_root_skipped)
    assert not report.passed
    assert "root_skipped" in report.hint_codes


def test_the_wrong_order_and_nothing_turned():
    assert "from_root" in check(limited_from_root).hint_codes
    assert "nothing_turned" in check(limited_nothing).hint_codes


def test_hostile_steps_are_contained():
    assert "limits_changed" in check(limited_writes_limits).hint_codes
    assert "moved_outside" in check(limited_moves_outside).hint_codes
    assert check(limited_endless).passed is False
    assert check(limited_exits).passed is False


def test_an_unwritten_step_is_calm():
    assert check(limited_unwritten).status == "not_implemented"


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
    assert not check(limited_fakes_rotations).passed
    assert check(limited_returns_garbage).passed  # the step returns nothing: ignored
    assert not check(limited_rebinds).passed
