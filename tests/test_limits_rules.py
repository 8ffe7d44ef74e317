"""Notebook 05's limited turn: the simplest rule (clip) and the better one both pass."""

from __future__ import annotations

import numpy as np

from ccd import check
from ccd.beyond import nearest_within, one_bar_limits
from ccd.checks.limits import limited_turn, limits_cases, same_turn
from ccd.solvers.ccd import angle_2d


def limited_by(rule):
    def ccd_step_2d_limited(chain, target, joint, lower, upper):
        pivot, theta = chain.joint(joint), chain.thetas[joint]
        alpha = angle_2d(chain.effector - pivot, np.asarray(target) - pivot)
        chain.rotate_around(joint, rule(theta + alpha, lower[joint], upper[joint]) - theta)
        if joint > 0:
            ccd_step_2d_limited(chain, target, joint - 1, lower, upper)
    return ccd_step_2d_limited


def clipped(goal, lower, upper):
    return float(np.clip(goal, lower, upper))


def test_the_simplest_rule_and_the_better_one_both_pass_the_check():
    assert check(limited_by(clipped)).passed
    assert check(limited_by(nearest_within)).passed


def test_the_check_has_cases_where_the_two_rules_differ():
    differ = 0
    for case in limits_cases():
        points, target, joint, lower, upper = (np.array(x) if k != 2 else x
                                               for k, x in enumerate(case.inputs))
        turn = limited_turn(points, target, joint, lower, upper)
        better = nearest_within(turn.theta + turn.alpha, lower[joint], upper[joint])
        differ += not same_turn(turn.limited, better - turn.theta)
    assert differ >= 1


def test_a_rule_that_breaks_the_limits_still_fails():
    def past_the_limit(goal, lower, upper):
        return goal if goal > upper else clipped(goal, lower, upper)

    assert not check(limited_by(past_the_limit)).passed


def test_the_better_rule_ends_nearer_on_the_one_bar_example():
    found = one_bar_limits()
    assert (found.clipped, found.nearest) == (-0.1, 3.0)
    assert found.nearest_distance < found.clipped_distance
    for goal in np.linspace(-2 * np.pi + 0.01, 2 * np.pi - 0.01, 97):
        best = nearest_within(goal, -0.1, 3.0)
        assert -0.1 - 1e-12 <= best <= 3.0 + 1e-12
        gaps = [abs(np.remainder(a - goal + np.pi, 2 * np.pi) - np.pi)
                for a in (best, clipped(goal, -0.1, 3.0))]
        assert gaps[0] <= gaps[1] + 1e-12
