"""Damped least squares (ccd.solvers.dls): the Jacobian is ∂p_e/∂θ, a step is
Δθ = Jᵀ(JJᵀ + λ²I)⁻¹ e, lengths and root are kept, reachable targets are reached."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ccd.chain import Chain
from ccd.solvers import dls_step, dls_update, effector_jacobian, solve_dls

bar_lengths = st.lists(st.floats(0.2, 2.0), min_size=1, max_size=5)
angles = st.lists(st.floats(-np.pi, np.pi), min_size=5, max_size=5)
coords = st.floats(-5, 5, allow_nan=False)


@settings(max_examples=100)
@given(bar_lengths, angles)
def test_the_jacobian_is_the_derivative_of_the_effector(lengths, turns):
    thetas = np.array(turns[:len(lengths)])
    jacobian = effector_jacobian(lengths, thetas)
    h = 1e-6
    for i in range(len(lengths)):
        up, down = thetas.copy(), thetas.copy()
        up[i] += h
        down[i] -= h
        slope = (Chain.from_angles(lengths, up).effector
                 - Chain.from_angles(lengths, down).effector) / (2 * h)
        np.testing.assert_allclose(jacobian[:, i], slope, atol=1e-6)


def test_the_update_is_the_damped_least_squares_formula():
    lengths, thetas, target, damping = [1.0, 0.7, 0.5], np.array([0.2, 0.5, -0.3]), [0.4, 1.5], 0.3
    jacobian = effector_jacobian(lengths, thetas)
    error = np.array(target) - Chain.from_angles(lengths, thetas).effector
    expected = thetas + jacobian.T @ np.linalg.inv(jacobian @ jacobian.T
                                                   + damping**2 * np.eye(2)) @ error
    np.testing.assert_allclose(dls_update(lengths, thetas, target, damping, max_error=9.0),
                               expected)


def test_max_error_clamps_the_step():
    lengths, thetas = [1.0, 1.0], np.array([0.3, 0.4])
    clamped = dls_update(lengths, thetas, [-1.5, 0.5], 0.5, max_error=0.1)
    free = dls_update(lengths, thetas, [-1.5, 0.5], 0.5)
    huge = dls_update(lengths, thetas, [-1.5, 0.5], 0.5, max_error=100.0)
    assert np.linalg.norm(clamped - thetas) < np.linalg.norm(free - thetas)
    assert np.linalg.norm(free - thetas) < np.linalg.norm(huge - thetas)


@settings(max_examples=100)
@given(bar_lengths, angles, st.tuples(coords, coords), st.floats(0.05, 2.0))
def test_a_step_keeps_lengths_and_root_and_gives_no_nan(lengths, turns, target, damping):
    chain = Chain.from_angles(lengths, turns[:len(lengths)])
    expected = dls_update(lengths, chain.thetas, target, damping)
    dls_step(chain, target, damping)
    np.testing.assert_allclose(chain.lengths, lengths, atol=1e-9)
    np.testing.assert_array_equal(chain.root, [0.0, 0.0])
    assert np.all(np.isfinite(chain.points))
    np.testing.assert_allclose(chain.points, Chain.from_angles(lengths, expected).points,
                               atol=1e-9)


def test_solve_reaches_reachable_targets_and_stays_finite_on_unreachable_ones():
    lengths = [1.0, 0.8, 0.6, 0.4]
    rng = np.random.default_rng(31)
    poses = rng.uniform(-np.pi, np.pi, (60, 4))
    targets = [Chain.from_angles(lengths, pose).effector for pose in poses]
    solutions = [solve_dls(Chain.straight(lengths), t, max_iterations=500) for t in targets]
    assert np.mean([s.success for s in solutions]) >= 0.95
    far = solve_dls(Chain.straight(lengths), [0.0, 4.0], max_iterations=500)
    assert not far.success and np.all(np.isfinite(far.points))
    assert far.distance == pytest.approx(4.0 - 2.8, abs=1e-3)


def test_a_target_on_the_line_of_a_straight_chain_is_a_stall_without_nan():
    # e = p_t − p_e is perpendicular to every column of J: Δθ = 0, the singular pose
    solution = solve_dls(Chain.straight([1.0, 1.0]), [1.5, 0.0])
    assert solution.reason == "stalled" and np.all(np.isfinite(solution.points))
    assert solve_dls(Chain.from_angles([1.0, 1.0], [0.0, 0.1]), [1.5, 0.0]).success


@pytest.mark.parametrize("call, message", [
    (lambda: dls_update([1.0], [0.0], [1.0, 0.0], damping=0.0), "damping must be a positive"),
    (lambda: dls_update([1.0], [0.0], [1.0, 0.0], max_error=-1.0), "max_error must be a posi"),
    (lambda: dls_update([1.0], [0.0, 1.0], [1.0, 0.0]), "thetas must hold one angle per bar"),
    (lambda: dls_update([0.0], [0.0], [1.0, 0.0]), "every bar length must be a positive"),
    (lambda: dls_update([1.0], [np.nan], [1.0, 0.0]), "every angle θ_i must be a finite"),
    (lambda: dls_step(Chain.straight([1.0], dim=3), [1.0, 0.0, 0.0]), "2D chains"),
    (lambda: solve_dls(Chain.straight([1.0], dim=3), [1.0, 0.0, 0.0]), "2D chains"),
    (lambda: solve_dls(Chain.straight([1.0]), [1.0, np.nan]), "target must be a finite"),
])
def test_bad_input_gets_a_clear_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()
