"""The reference CCD of ccd.solvers.ccd: one rotation never moves e away from t, the
sweep turns every joint (the root included), lengths and root are kept, solves converge."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ccd.chain import Chain
from ccd.solvers.ccd import ccd_sweep, ccd_sweeps, rotate_joint_toward, solve_ccd

coords = st.floats(-4, 4, allow_nan=False)
bar_lengths = st.lists(st.floats(0.2, 2.0), min_size=1, max_size=5)
angles = st.lists(st.floats(-np.pi, np.pi), min_size=5, max_size=5)


def posed(lengths, turns, dim=2):
    if dim == 2:
        return Chain.from_angles(lengths, turns[:len(lengths)])
    chain = Chain.straight(lengths, dim=3)
    for i in range(chain.n_joints):
        chain.rotate_around(i, turns[i], [np.cos(3 * turns[i]), np.sin(2 * turns[i]), 0.5])
    return chain


def reachable_targets(lengths, count, seed):
    rng = np.random.default_rng(seed)
    poses = rng.uniform(-np.pi, np.pi, (count, len(lengths)))
    return [Chain.from_angles(lengths, pose).effector for pose in poses]


@settings(max_examples=150)
@given(bar_lengths, angles, st.tuples(coords, coords), st.integers(0, 4))
def test_a_rotation_never_increases_the_distance_2d(lengths, turns, target, joint):
    chain = posed(lengths, turns)
    joint %= chain.n_joints
    before = chain.distance_to(target)
    rotate_joint_toward(chain, target, joint)
    assert chain.distance_to(target) <= before + 1e-9
    assert np.all(np.isfinite(chain.points))


@settings(max_examples=150)
@given(bar_lengths, angles, st.tuples(coords, coords, coords), st.integers(0, 4))
def test_a_rotation_never_increases_the_distance_3d(lengths, turns, target, joint):
    chain = posed(lengths, turns, dim=3)
    joint %= chain.n_joints
    before = chain.distance_to(target)
    rotate_joint_toward(chain, target, joint)
    assert chain.distance_to(target) <= before + 1e-9
    assert np.all(np.isfinite(chain.points))


@settings(max_examples=100)
@given(bar_lengths, angles, st.tuples(coords, coords),
       st.sampled_from(["effector_to_root", "root_to_effector"]))
def test_sweeps_keep_lengths_and_root_and_never_increase_the_distance(lengths, turns, target,
                                                                      order):
    chain = posed(lengths, turns)
    distances = ccd_sweeps(chain, target, 5, order)
    assert np.all(np.diff(distances) <= 1e-9)
    np.testing.assert_allclose(chain.lengths, lengths, atol=1e-9)
    np.testing.assert_allclose(chain.root, [0.0, 0.0], atol=1e-15)
    assert np.all(np.isfinite(chain.points))


def test_the_rotation_aligns_the_effector_with_the_target():
    chain = Chain.from_angles([1.0, 0.5, 0.7], [0.3, -0.4, 1.0])
    target = np.array([-0.6, 1.2])
    rotate_joint_toward(chain, target, 1)
    a, b = chain.effector - chain.joint(1), target - chain.joint(1)
    assert abs(a[0] * b[1] - a[1] * b[0]) < 1e-12 and a @ b > 0


def test_the_sweep_turns_the_root_too_and_goes_from_the_effector_down():
    chain = Chain.straight([1.0, 1.0, 1.0])
    turned = []
    original = chain.rotate_around
    chain.rotate_around = lambda i, angle: (turned.append(i), original(i, angle))
    ccd_sweep(chain, [0.5, 1.5])
    assert turned == [2, 1, 0]


def test_the_root_to_effector_order_starts_at_the_root():
    chain = Chain.straight([1.0, 1.0, 1.0])
    turned = []
    original = chain.rotate_around
    chain.rotate_around = lambda i, angle: (turned.append(i), original(i, angle))
    ccd_sweep(chain, [0.5, 1.5], "root_to_effector")
    assert turned[0] == 0 and turned == sorted(turned)


@pytest.mark.parametrize("lengths", [[1.0, 1.0], [1.0, 0.8, 0.6, 0.4], [0.5] * 6])
def test_solve_reaches_reachable_targets(lengths):
    targets = reachable_targets(lengths, 60, seed=3)
    solutions = [solve_ccd(Chain.straight(lengths), t, max_sweeps=500) for t in targets]
    assert np.mean([s.success for s in solutions]) >= 0.95
    for solution, target in zip(solutions, targets, strict=True):
        chain = solution.chain()
        np.testing.assert_allclose(chain.lengths, lengths, atol=1e-9)
        assert solution.distance == pytest.approx(chain.distance_to(target), abs=1e-12)


def test_solve_reaches_3d_targets():
    lengths = [1.0, 0.8, 0.6]
    rng = np.random.default_rng(5)
    for _ in range(20):
        target = rng.normal(size=3)
        target *= rng.uniform(0.3, 2.2) / np.linalg.norm(target)
        solution = solve_ccd(Chain.straight(lengths, dim=3), target, max_sweeps=500)
        assert solution.success and solution.thetas is None


def test_solve_does_not_move_the_given_chain_and_records_every_sweep():
    chain = Chain.straight([1.0, 1.0, 1.0])
    solution = solve_ccd(chain, [1.0, 1.5])
    np.testing.assert_array_equal(chain.points, Chain.straight([1.0, 1.0, 1.0]).points)
    assert solution.solver == "ccd" and solution.reason == "reached"
    assert solution.distances.size == solution.iterations + 1
    assert solution.distances[0] == pytest.approx(np.hypot(2.0, 1.5))


def test_an_unreachable_target_stretches_the_chain_towards_it():
    solution = solve_ccd(Chain.from_angles([1.0, 1.0], [0.4, 0.8]), [0.0, 5.0], max_sweeps=500)
    assert not solution.success and solution.reason == "stalled"
    np.testing.assert_allclose(solution.points[-1], [0.0, 2.0], atol=1e-5)


def test_max_sweeps_stops_the_solve():
    solution = solve_ccd(Chain.straight([1.0, 1.0]), [0.5, 1.0], tolerance=1e-12, max_sweeps=3)
    assert solution.reason == "max_iterations" and solution.iterations == 3


def test_zero_sweeps_is_the_start():
    np.testing.assert_array_equal(ccd_sweeps(Chain.straight([1.0]), [0.0, 1.0], 0), [np.sqrt(2)])


@pytest.mark.parametrize("call, message", [
    (lambda: ccd_sweeps(Chain.straight([1.0]), [0.0, 1.0], -1), "sweeps must be an integer ≥ 0"),
    (lambda: ccd_sweeps(Chain.straight([1.0]), [0.0, 1.0], 2.0), "sweeps must be an integer"),
    (lambda: ccd_sweeps(Chain.straight([1.0]), [0.0, 1.0], True), "sweeps must be an integer"),
    (lambda: ccd_sweep(Chain.straight([1.0]), [np.nan, 1.0]), "target must be a finite 2-vector"),
    (lambda: ccd_sweep(Chain.straight([1.0]), [1.0, 1.0, 1.0]), "target must be a finite 2"),
    (lambda: ccd_sweep(Chain.straight([1.0]), [0.0, 1.0], "backwards"), "order must be one of"),
    (lambda: solve_ccd(Chain.straight([1.0]), [0.0, 1.0], tolerance=0), "tolerance must be a"),
    (lambda: solve_ccd(Chain.straight([1.0]), [0.0, 1.0], stall=-1.0), "stall must be"),
    (lambda: solve_ccd(Chain.straight([1.0]), [0.0, 1.0], max_sweeps=-2), "max_sweeps must"),
    (lambda: rotate_joint_toward(Chain.straight([1.0]), [0.0, 1.0], 1), "joint index 1 out of"),
])
def test_bad_input_gets_a_clear_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()
