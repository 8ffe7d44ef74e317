"""FABRIK (ccd.solvers.fabrik): lengths kept, root fixed, no NaN, reachable targets reached,
unreachable ones stretched towards, in 2D and 3D."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ccd.chain import Chain
from ccd.solvers import fabrik_iteration, fabrik_step, solve_fabrik

bar_lengths = st.lists(st.floats(0.2, 2.0), min_size=1, max_size=5)
angles = st.lists(st.floats(-np.pi, np.pi), min_size=5, max_size=5)
coords = st.floats(-5, 5, allow_nan=False)


@settings(max_examples=150)
@given(bar_lengths, angles, st.tuples(coords, coords))
def test_an_iteration_keeps_lengths_and_root(lengths, turns, target):
    points = Chain.from_angles(lengths, turns[:len(lengths)]).points
    moved = fabrik_iteration(points, lengths, target)
    assert np.all(np.isfinite(moved))
    np.testing.assert_allclose(np.linalg.norm(np.diff(moved, axis=0), axis=1), lengths, atol=1e-9)
    np.testing.assert_array_equal(moved[0], points[0])


@settings(max_examples=100)
@given(bar_lengths, angles, st.tuples(coords, coords, coords))
def test_a_3d_iteration_keeps_lengths_and_root(lengths, turns, target):
    chain = Chain.straight(lengths, dim=3, direction=[1.0, 0.2, -0.3])
    for i in range(chain.n_joints):
        chain.rotate_around(i, turns[i], [0.3, np.sin(turns[i]), 1.0])
    moved = fabrik_iteration(chain.points, lengths, target)
    assert np.all(np.isfinite(moved))
    np.testing.assert_allclose(np.linalg.norm(np.diff(moved, axis=0), axis=1), lengths, atol=1e-9)
    np.testing.assert_array_equal(moved[0], chain.points[0])


@settings(max_examples=100)
@given(bar_lengths, angles, st.tuples(coords, coords))
def test_the_step_moves_a_2d_chain_to_the_iterations_pose_by_rotations(lengths, turns, target):
    chain = Chain.from_angles(lengths, turns[:len(lengths)])
    expected = fabrik_iteration(chain.points, lengths, target)
    fabrik_step(chain, target)
    np.testing.assert_allclose(chain.points, expected, atol=1e-9)
    np.testing.assert_allclose(chain.lengths, lengths, atol=1e-9)


def test_the_step_moves_a_2d_chain_to_the_iterations_pose():
    chain = Chain.from_angles([1.0, 0.8, 0.6], [0.3, 0.9, -0.5])
    expected = fabrik_iteration(chain.points, chain.lengths, [0.2, 1.4])
    distance = fabrik_step(chain, [0.2, 1.4])
    np.testing.assert_allclose(chain.points, expected, atol=1e-12)
    assert distance == pytest.approx(chain.distance_to([0.2, 1.4]))


@pytest.mark.parametrize("dim", [2, 3])
def test_solve_reaches_reachable_targets(dim):
    lengths = [1.0, 0.8, 0.6, 0.4]
    rng = np.random.default_rng(21)
    successes = []
    for _ in range(60):
        target = rng.normal(size=dim)
        target *= rng.uniform(0.2, 2.7) / np.linalg.norm(target)
        solution = solve_fabrik(Chain.straight(lengths, dim=dim), target, max_iterations=300)
        successes.append(solution.success)
        np.testing.assert_allclose(solution.chain().lengths, lengths, atol=1e-9)
        np.testing.assert_allclose(solution.points[0], np.zeros(dim), atol=1e-15)
    assert np.mean(successes) >= 0.95


def test_an_unreachable_target_gets_the_chain_stretched_towards_it():
    moved = fabrik_iteration([[0, 0], [1, 0], [1, 1]], [1.0, 1.0], [3.0, 4.0])
    np.testing.assert_allclose(moved, [[0, 0], [0.6, 0.8], [1.2, 1.6]], atol=1e-12)
    solution = solve_fabrik(Chain.straight([1.0, 1.0]), [3.0, 4.0])
    assert not solution.success and solution.reason == "stalled"
    assert solution.distance == pytest.approx(3.0)


def test_a_target_on_the_root_gives_no_nan():
    solution = solve_fabrik(Chain.straight([1.0, 1.0]), [0.0, 0.0])
    assert np.all(np.isfinite(solution.points)) and solution.success
    moved = fabrik_iteration([[0, 0], [1, 0], [1, 0.0 + 1.0]], [1.0, 1.0], [1.0, 0.0])
    assert np.all(np.isfinite(moved))


def test_solve_does_not_move_the_given_chain():
    chain = Chain.straight([1.0, 1.0])
    solve_fabrik(chain, [0.5, 0.5])
    np.testing.assert_array_equal(chain.points, [[0, 0], [1, 0], [2, 0]])


@pytest.mark.parametrize("call, message", [
    (lambda: fabrik_iteration([[0, 0], [1, 0]], [1.0, 1.0], [1, 1]), r"points must be an \(3, 2\)"),
    (lambda: fabrik_iteration([[0, 0], [np.nan, 0]], [1.0], [1, 1]), "points must be finite"),
    (lambda: fabrik_iteration([[0, 0], [1, 0]], [-1.0], [1, 1]), "every bar length must be"),
    (lambda: fabrik_iteration([[0, 0], [1, 0]], [1.0], [1, 1, 1]), "target must be a finite 2"),
    (lambda: fabrik_step(Chain.straight([1.0]), [np.inf, 0.0]), "target must be a finite"),
    (lambda: fabrik_step(Chain.straight([1.0], dim=3), [1, 0, 0]), "fabrik_step moves 2D"),
    (lambda: solve_fabrik(Chain.straight([1.0]), [1, 0], max_iterations=-1), "max_iterations"),
    (lambda: solve_fabrik(Chain.straight([1.0]), [1, 0], tolerance=np.nan), "tolerance must"),
])
def test_bad_input_gets_a_clear_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()
