"""ccd.solvers.batch: many targets at once, agreeing with the reference CCD to 1e-9."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ccd.chain import Chain
from ccd.solvers import batch_ccd, distance_map
from ccd.solvers.ccd import ccd_sweeps

LENGTHS = [1.0, 0.8, 0.6, 0.4]
ORDERS = ["effector_to_root", "root_to_effector"]


def scalar_run(lengths, thetas, targets, sweeps, order):
    """The same work as batch_ccd, target by target, with the reference CCD on a Chain."""
    finals, histories = [], []
    for start, target in zip(thetas, targets, strict=True):
        chain = Chain.from_angles(lengths, start)
        histories.append(ccd_sweeps(chain, target, sweeps, order))
        finals.append(chain.thetas)
    return np.array(finals), np.array(histories)


def wrapped(angles):
    return np.angle(np.exp(1j * angles))


@pytest.mark.parametrize("order", ORDERS)
def test_batch_agrees_with_the_reference_ccd_from_random_poses(order):
    rng = np.random.default_rng(11)
    targets = rng.uniform(-3.2, 3.2, (200, 2))
    starts = rng.uniform(-np.pi, np.pi, (200, 4))
    result = batch_ccd(LENGTHS, starts, targets, 30, order)
    thetas, histories = scalar_run(LENGTHS, starts, targets, 30, order)
    assert np.abs(result.distances - histories).max() < 1e-9
    assert np.abs(wrapped(result.thetas - thetas)).max() < 1e-9


def test_batch_agrees_from_the_straight_pose_in_the_sessions_order():
    rng = np.random.default_rng(12)
    targets = rng.uniform(-3.2, 3.2, (200, 2))
    result = batch_ccd(LENGTHS, np.zeros(4), targets, 30)
    thetas, histories = scalar_run(LENGTHS, np.zeros((200, 4)), targets, 30, ORDERS[0])
    assert np.abs(result.distances - histories).max() < 1e-9
    assert np.abs(wrapped(result.thetas - thetas)).max() < 1e-9
    effectors = [Chain.from_angles(LENGTHS, pose).effector for pose in result.thetas]
    np.testing.assert_allclose(result.effectors, effectors, atol=1e-9)


@settings(max_examples=60)
@given(st.lists(st.floats(0.2, 2.0), min_size=1, max_size=5),
       st.lists(st.tuples(st.floats(-4, 4), st.floats(-4, 4)), min_size=1, max_size=8),
       st.integers(0, 6))
def test_distances_never_increase_and_stay_finite(lengths, targets, sweeps):
    rng = np.random.default_rng(len(targets))
    starts = rng.uniform(-np.pi, np.pi, (len(targets), len(lengths)))
    result = batch_ccd(lengths, starts, targets, sweeps)
    assert result.distances.shape == (len(targets), sweeps + 1)
    assert np.all(np.isfinite(result.distances)) and np.all(np.isfinite(result.thetas))
    assert np.all(np.diff(result.distances, axis=1) <= 1e-9)
    assert np.all(np.abs(result.thetas) <= np.pi)
    reach = np.linalg.norm(result.effectors, axis=1)
    assert np.all(reach <= sum(lengths) + 1e-9)


def test_one_start_pose_is_shared_by_every_target():
    targets = [[1.0, 1.0], [0.5, -1.0], [-2.0, 0.3]]
    shared = batch_ccd(LENGTHS, np.zeros(4), targets, 5)
    each = batch_ccd(LENGTHS, np.zeros((3, 4)), targets, 5)
    np.testing.assert_array_equal(shared.distances, each.distances)
    assert shared.sweeps == 5 and shared.order == "effector_to_root"


def test_zero_sweeps_returns_the_start_pose():
    result = batch_ccd([1.0, 1.0], [0.3, 0.2], [[5.0, 5.0]], 0)
    np.testing.assert_allclose(result.thetas, [[0.3, 0.2]])
    assert result.distances.shape == (1, 1)
    np.testing.assert_array_equal(result.sweeps_to_reach(1e-3), [-1])


def test_the_map_is_the_batch_on_the_grid():
    xs, ys = np.linspace(-3, 3, 7), np.linspace(-2, 2, 5)
    grid = distance_map(LENGTHS, np.full(4, 0.3), xs, ys, 12)
    gx, gy = np.meshgrid(xs, ys)
    batch = batch_ccd(LENGTHS, np.full(4, 0.3), np.column_stack([gx.ravel(), gy.ravel()]), 12)
    assert grid.distances.shape == (5, 7) and grid.history.shape == (5, 7, 13)
    np.testing.assert_array_equal(grid.distances.ravel(), batch.final_distances)
    np.testing.assert_array_equal(grid.sweeps_to_reach(1e-3).ravel(), batch.sweeps_to_reach(1e-3))


def test_the_map_shows_the_workspace_hole_and_the_outside():
    xs = ys = np.linspace(-3, 3, 41)
    grid = distance_map([1.0, 0.4], [0.0, 0.5], xs, ys, 30)
    radius = np.hypot(*np.meshgrid(xs, ys))
    outside, hole = radius > 1.45, radius < 0.55
    # out of reach, the stretched chain is left at |p_t| − Σ l_i (slowly near the edge)
    np.testing.assert_allclose(grid.distances[outside], radius[outside] - 1.4, atol=1e-4)
    np.testing.assert_allclose(grid.distances[hole], 0.6 - radius[hole], atol=1e-4)
    inside = (radius > 0.65) & (radius < 1.35)
    assert np.mean(grid.distances[inside] < 1e-3) > 0.95


def test_sweeps_to_reach_counts_from_the_start():
    result = batch_ccd([1.0, 1.0], [0.0, 0.0], [[2.0, 0.0], [1.0, 1.0], [0.5, 1.0], [5, 0]], 8)
    needed = result.sweeps_to_reach(1e-3)
    assert needed[0] == 0 and needed[1] == 1 and needed[3] == -1
    assert 1 < needed[2] <= 8 and result.distances[2, needed[2]] <= 1e-3
    assert result.distances[2, needed[2] - 1] > 1e-3


@pytest.mark.parametrize("args, message", [
    (([1.0, -1.0], [0, 0], [[1, 1]], 3), "every bar length must be a positive"),
    (([1.0, 0.0], [0, 0], [[1, 1]], 3), "every bar length must be a positive"),
    (([], [], [[1, 1]], 3), "lengths must be a non-empty"),
    (([1.0, np.nan], [0, 0], [[1, 1]], 3), "every bar length"),
    (([1.0, 1.0], [0, 0], [[1, 1]], -1), r"sweeps must be an integer ≥ 0, got -1"),
    (([1.0, 1.0], [0, 0], [[1, 1]], 2.5), "sweeps must be an integer"),
    (([1.0, 1.0], [0, 0], [[1, 1, 1]], 3), r"targets must be an \(m, 2\) array"),
    (([1.0, 1.0], [0, 0], [1, 1], 3), r"targets must be an \(m, 2\) array"),
    (([1.0, 1.0], [0, 0], np.zeros((0, 2)), 3), r"targets must be an \(m, 2\) array"),
    (([1.0, 1.0], [0, 0], [[1, np.nan]], 3), "targets must be finite"),
    (([1.0, 1.0], [0, np.inf], [[1, 1]], 3), "thetas must be finite"),
    (([1.0, 1.0], [0, 0, 0], [[1, 1]], 3), r"thetas must be one pose of 2 angles"),
    (([1.0, 1.0], np.zeros((3, 2)), [[1, 1]], 3), r"or one pose per target, shape \(1, 2\)"),
    (([1.0, 1.0], [0, 0], [["a", 1]], 3), "targets must be an array"),
    (([1.0, 1.0], [0, 0], [[1 + 2j, 1]], 3), "targets must be real 2-vectors: complex"),
    (([1.0, 1.0], [0j, 0], [[1, 1]], 3), "thetas must be real angles θ_i in radians: complex"),
    (([1.0, 1j], [0, 0], [[1, 1]], 3), "lengths must be real positive numbers: complex"),
    (([1.0, 1.0], [0, 0], [[1e200, 1]], 3), "targets must have values of at most 1e"),
    (([1.0, 1e200], [0, 0], [[1, 1]], 3), "every bar length must be a positive finite"),
    (([1.0, 1.0], [0, 0], [[10**400, 1]], 3), "targets must be an array of 2-vectors"),
])
def test_bad_input_gets_a_clear_error(args, message):
    with pytest.raises(ValueError, match=message):
        batch_ccd(*args)


def test_bad_order_and_bad_grid_get_clear_errors():
    with pytest.raises(ValueError, match="order must be one of"):
        batch_ccd([1.0], [0.0], [[1.0, 1.0]], 1, order="random")
    with pytest.raises(ValueError, match="xs must be a non-empty 1-D array"):
        distance_map([1.0], [0.0], [], [0.0], 1)
    with pytest.raises(ValueError, match="ys must be a non-empty 1-D array"):
        distance_map([1.0], [0.0], [0.0], [[0.0, np.nan]], 1)
