"""The two-bar chain by the law of cosines (ccd.solvers.analytic): both elbows reach p_t
by forward kinematics; out of the annulus, a clear error naming the workspace."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from ccd.chain import Chain
from ccd.solvers import batch_ccd, two_bar_solutions, two_bar_workspace


@settings(max_examples=200)
@given(st.floats(0.1, 3.0), st.floats(0.1, 3.0), st.floats(0.0, 1.0), st.floats(-np.pi, np.pi))
def test_both_elbows_reach_the_target_by_forward_kinematics(l0, l1, where, direction):
    inner, outer = two_bar_workspace([l0, l1])
    radius = inner + where * (outer - inner)
    assume(radius > 1e-6)
    target = radius * np.array([np.cos(direction), np.sin(direction)])
    solutions = two_bar_solutions([l0, l1], target)
    for thetas in (solutions.elbow_up, solutions.elbow_down):
        assert np.all(np.abs(thetas) <= np.pi)
        effector = Chain.from_angles([l0, l1], thetas).effector
        np.testing.assert_allclose(effector, target, atol=1e-6 * max(1.0, outer))
    assert solutions.elbow_up[1] <= 0 <= solutions.elbow_down[1]


def test_the_two_elbows_are_two_poses_mirrored_about_the_line_to_the_target():
    solutions = two_bar_solutions([1.0, 1.0], [1.0, 1.0])
    np.testing.assert_allclose(solutions.elbow_up, [np.pi / 2, -np.pi / 2], atol=1e-12)
    np.testing.assert_allclose(solutions.elbow_down, [0.0, np.pi / 2], atol=1e-12)
    up = Chain.from_angles([1.0, 1.0], solutions.elbow_up).joint(1)
    down = Chain.from_angles([1.0, 1.0], solutions.elbow_down).joint(1)
    np.testing.assert_allclose(up, [0.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(down, [1.0, 0.0], atol=1e-12)


def test_on_the_edges_the_two_elbows_meet():
    outer = two_bar_solutions([1.0, 0.5], [0.0, 1.5])
    np.testing.assert_allclose(outer.elbow_up, outer.elbow_down, atol=1e-12)
    inner = two_bar_solutions([1.0, 0.5], [0.5, 0.0])
    np.testing.assert_allclose(np.abs(inner.elbow_up), [0.0, np.pi], atol=1e-12)


@pytest.mark.parametrize("target", [[0.0, 2.0], [0.2, 0.1], [0.0, 0.0], [-1.6, 0.0]])
def test_an_unreachable_target_names_the_workspace(target):
    with pytest.raises(ValueError, match=r"out of reach.*annulus 0\.5 ≤ \|p_t\| ≤ 1\.5"):
        two_bar_solutions([1.0, 0.5], target)


@pytest.mark.parametrize("lengths, target, message", [
    ([1.0, 1.0, 1.0], [1.0, 0.0], "the analytic solution is for two bars, got 3"),
    ([1.0, -1.0], [1.0, 0.0], "every bar length must be a positive"),
    ([1.0, 1.0], [np.nan, 0.0], "target must be a finite 2-vector"),
    ([1.0, 1.0], [1.0, 0.0, 0.0], "target must be a finite 2-vector"),
])
def test_bad_input_gets_a_clear_error(lengths, target, message):
    with pytest.raises(ValueError, match=message):
        two_bar_solutions(lengths, target)


def test_ccd_converges_to_one_of_the_two_analytic_poses():
    lengths, rng = [1.0, 0.7], np.random.default_rng(41)
    targets = np.array([Chain.from_angles(lengths, pose).effector
                        for pose in rng.uniform(-np.pi, np.pi, (60, 2))])
    result = batch_ccd(lengths, [0.2, 0.3], targets, 2000)
    converged = result.final_distances < 1e-9
    assert converged.mean() > 0.9
    for target, thetas in zip(targets[converged], result.thetas[converged], strict=True):
        poses = two_bar_solutions(lengths, target)
        gaps = [np.abs(np.angle(np.exp(1j * (thetas - pose)))).max()
                for pose in (poses.elbow_up, poses.elbow_down)]
        assert min(gaps) < 1e-6
