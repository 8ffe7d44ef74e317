"""The one judge of the sweep order q_joint … q_0 (ccd.checks.sweep_order), for every step."""

from __future__ import annotations

import numpy as np
import pytest
from wrong_answers import limited_from_root, step_from_root

import ccd
from ccd.checks.sweep_order import order_hint, walk
from ccd.recording import RecordingChain

FAR = np.array([-3.0, 3.0])
"""A target no sweep below comes close to (so that no step looks stopped by an ε test)."""


def judged(turned, joint=2, needs_no_turn=lambda points, j: False):
    chain = RecordingChain.straight([1.0] * 4)
    start = chain.points
    for j in turned:
        chain.rotate_around(j, 0.3)
    hint = order_hint(walk(start, chain.rotations, joint, needs_no_turn), start, FAR)
    return None if hint is None else hint.code


@pytest.mark.parametrize("turned, code", [
    ([2, 1, 0], None), ([], "nothing_turned"), ([3, 2, 1, 0], "joint_ignored"),
    ([2, 2, 1, 0], "same_joint_twice"), ([0, 1, 2], "from_root"), ([2, 1], "root_skipped"),
    ([2], "no_recursion"), ([2, 0], "wrong_order"), ([1, 2, 0], "wrong_order")])
def test_each_order_gets_its_hint(turned, code):
    assert judged(turned) == code


def test_a_joint_that_needs_no_turn_may_be_left_out():
    assert judged([2, 0], needs_no_turn=lambda points, j: j == 1) is None
    assert judged([2, 1], needs_no_turn=lambda points, j: j == 0) is None


def test_a_step_that_stopped_close_to_the_target_is_told_about_epsilon():
    chain = RecordingChain.straight([1.0, 1.0, 1.0])
    start = chain.points
    chain.rotate_around(2, 0.1)
    near = chain.effector + 0.01
    hint = order_hint(walk(start, chain.rotations, 2, lambda points, j: False), start, near)
    assert hint.code == "stopped_early"


def test_the_step_and_the_limited_step_say_the_same_sentence_for_the_same_order():
    free, limited = ccd.check(step_from_root), ccd.check(limited_from_root)
    said = {h.message.split("(")[0] for r in (*free.failures, *limited.failures)
            for h in r.hints if h.code == "from_root"}
    assert len(said) == 1
