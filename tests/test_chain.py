import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ccd.chain import Chain

lengths = st.lists(st.floats(0.1, 3.0), min_size=1, max_size=6)
angles = st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False)
axes = st.tuples(*[st.floats(-1, 1)] * 3).filter(lambda v: np.linalg.norm(v) > 1e-2)


def bar_lengths(chain):
    return np.linalg.norm(np.diff(chain.points, axis=0), axis=1)


def test_straight_chain_has_n_plus_one_points_along_ox():
    chain = Chain.straight([1.0, 2.0, 0.5])
    assert chain.n_joints == 3 and chain.dim == 2
    np.testing.assert_array_equal(chain.points, [[0, 0], [1, 0], [3, 0], [3.5, 0]])
    np.testing.assert_array_equal(chain.joint(0), [0, 0])
    np.testing.assert_array_equal(chain.effector, [3.5, 0])
    assert chain.reach == 3.5


def test_from_points_keeps_the_points_and_their_lengths():
    chain = Chain.from_points([[0, 0, 0], [0, 0, 1], [0, 2, 1]])
    assert chain.dim == 3 and chain.n_joints == 2
    np.testing.assert_allclose(chain.lengths, [1, 2])


def test_rotate_around_turns_only_what_comes_after_the_joint():
    chain = Chain.straight([1, 1, 1])
    chain.rotate_around(1, np.pi / 2)
    np.testing.assert_allclose(chain.points, [[0, 0], [1, 0], [1, 1], [1, 2]], atol=1e-12)


def test_rotate_around_in_3d_follows_the_right_hand_rule():
    chain = Chain.straight([1, 1], dim=3)
    chain.rotate_around(0, np.pi / 2, axis=[0, 0, 2])
    np.testing.assert_allclose(chain.effector, [0, 2, 0], atol=1e-12)


def test_positions_returned_are_copies():
    chain = Chain.straight([1, 1])
    chain.effector[0] = 99
    chain.joint(1)[0] = 99
    assert chain.effector[0] == 2 and chain.joint(1)[0] == 1
    with pytest.raises(ValueError):
        chain.points[0, 0] = 5


def test_copy_is_independent():
    chain = Chain.straight([1, 1])
    twin = chain.copy()
    twin.rotate_around(0, 1.0)
    np.testing.assert_array_equal(chain.effector, [2, 0])
    assert type(twin) is Chain


def test_thetas_are_relative_angles():
    chain = Chain.straight([1, 1, 1])
    chain.rotate_around(0, 0.3)
    chain.rotate_around(2, -0.5)
    np.testing.assert_allclose(chain.thetas, [0.3, 0.0, -0.5], atol=1e-12)
    with pytest.raises(ValueError, match="2D chains only"):
        _ = Chain.straight([1], dim=3).thetas


@pytest.mark.parametrize("points, message", [
    ([[0, 0], [0, 0]], "bar c_0 has zero length"),
    ([[0, 0]], "n ≥ 1"),
    ([[0, 0, 0, 0], [1, 0, 0, 0]], "shape"),
    ([[0, 0], [np.nan, 1]], "finite"),
    ("abc", "points must be"),
])
def test_bad_points_are_refused(points, message):
    with pytest.raises(ValueError, match=message):
        Chain.from_points(points)


@pytest.mark.parametrize("lengths", [[], [1, 0], [1, -2], [np.inf], [[1, 2]]])
def test_bad_lengths_are_refused(lengths):
    with pytest.raises(ValueError, match="length"):
        Chain.straight(lengths)


@pytest.mark.parametrize("joint, message", [
    (3, "effector is chain.effector"), (-1, "past the root"), (1.0, "integer"), (True, "integer"),
])
def test_joint_index_out_of_range_is_explained(joint, message):
    chain = Chain.straight([1, 1, 1])
    with pytest.raises(ValueError, match=message):
        chain.joint(joint)
    with pytest.raises(ValueError, match=message):
        chain.rotate_around(joint, 0.1)


def test_axis_rules_in_2d_and_3d():
    with pytest.raises(ValueError, match="turns about Oz only"):
        Chain.straight([1]).rotate_around(0, 0.1, axis=[0, 0, 1])
    with pytest.raises(ValueError, match="needs an axis"):
        Chain.straight([1], dim=3).rotate_around(0, 0.1)
    with pytest.raises(ValueError, match="non-zero"):
        Chain.straight([1], dim=3).rotate_around(0, 0.1, axis=[0, 0, 0])
    with pytest.raises(ValueError, match="finite number of radians"):
        Chain.straight([1]).rotate_around(0, float("nan"))


def test_distance_to_validates_the_target():
    chain = Chain.straight([1, 1])
    assert chain.distance_to((2, 1)) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="target must be a finite 2-vector"):
        chain.distance_to((1, 2, 3))


def test_lengths_kept_to_1e_12_through_thousands_of_rotations():
    rng = np.random.default_rng(7)
    chain = Chain.straight(rng.uniform(0.2, 2.0, size=6), dim=3)
    root = chain.root
    for _ in range(5000):
        chain.rotate_around(int(rng.integers(6)), rng.uniform(-np.pi, np.pi), rng.normal(size=3))
    np.testing.assert_allclose(bar_lengths(chain), chain.lengths, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(chain.joint(0), root)


@settings(max_examples=60)
@given(lengths, st.lists(st.tuples(st.integers(0, 5), angles), max_size=30))
def test_2d_rotations_keep_lengths_and_root_and_stay_finite(lengths, moves):
    chain = Chain.straight(lengths)
    for joint, angle in moves:
        chain.rotate_around(joint % chain.n_joints, angle)
    assert np.all(np.isfinite(chain.points))
    np.testing.assert_allclose(bar_lengths(chain), lengths, atol=1e-12)
    np.testing.assert_array_equal(chain.joint(0), [0, 0])


@settings(max_examples=60)
@given(lengths, st.lists(st.tuples(st.integers(0, 5), angles, axes), max_size=30))
def test_3d_rotations_keep_lengths_and_root_and_stay_finite(lengths, moves):
    chain = Chain.straight(lengths, dim=3)
    for joint, angle, axis in moves:
        chain.rotate_around(joint % chain.n_joints, angle, axis)
    assert np.all(np.isfinite(chain.points))
    np.testing.assert_allclose(bar_lengths(chain), lengths, atol=1e-12)
    np.testing.assert_array_equal(chain.joint(0), [0, 0, 0])


@settings(max_examples=60)
@given(lengths, st.integers(0, 5), angles)
def test_rotation_keeps_every_point_before_the_joint(lengths, joint, angle):
    chain = Chain.straight(lengths)
    joint %= chain.n_joints
    before = np.array(chain.points)
    chain.rotate_around(joint, angle)
    np.testing.assert_array_equal(chain.points[: joint + 1], before[: joint + 1])
    after = np.linalg.norm(chain.points[joint + 1:] - before[joint], axis=1)
    np.testing.assert_allclose(after, np.linalg.norm(before[joint + 1:] - before[joint], axis=1),
                               atol=1e-9)


# ---------------------------------------------------------- the French edition
def misuses():
    from ccd.solvers import batch_ccd, distance_map, solve_dls, two_bar_solutions
    from ccd.solvers.fabrik import fabrik_iteration, fabrik_step

    two, three = Chain.straight([1.0, 1.0]), Chain.straight([1.0], dim=3)
    return {
        "past_root": lambda: two.rotate_around(-1, 0.1),
        "effector": lambda: two.rotate_around(2, 0.1),
        "out_of_range": lambda: two.joint(5),
        "not_integer": lambda: two.rotate_around(1.0, 0.1),
        "nan_angle": lambda: two.rotate_around(0, float("nan")),
        "axis_in_2d": lambda: two.rotate_around(0, 0.1, [0, 0, 1]),
        "no_axis_in_3d": lambda: three.rotate_around(0, 0.1),
        "zero_axis": lambda: three.rotate_around(0, 0.1, [0, 0, 0]),
        "thetas_in_3d": lambda: three.thetas,
        "bad_target": lambda: two.distance_to((1.0, 2.0, 3.0)),
        "zero_bar": lambda: Chain.from_points([[0, 0], [0, 0]]),
        "points_shape": lambda: Chain.from_points([[0, 0]]),
        "points_type": lambda: Chain.from_points("ab"),
        "points_complex": lambda: Chain.from_points([[0, 0], [1j, 0]]),
        "points_nan": lambda: Chain.from_points([[0, 0], [np.nan, 0]]),
        "points_huge": lambda: Chain.from_points([[0, 0], [1e200, 0]]),
        "dim": lambda: Chain.straight([1.0], dim=4),
        "direction": lambda: Chain.straight([1.0], direction=(0, 0)),
        "lengths": lambda: Chain.straight([1.0, -1.0]),
        "lengths_empty": lambda: Chain.straight([]),
        "lengths_type": lambda: Chain.straight("ab"),
        "thetas": lambda: Chain.from_angles([1.0, 1.0], [0.1]),
        "thetas_nan": lambda: Chain.from_angles([1.0], [np.nan]),
        "thetas_type": lambda: Chain.from_angles([1.0], ["a"]),
        # the solvers' inputs
        "sweeps": lambda: batch_ccd([1.0], [0.0], [[1.0, 0.0]], -1),
        "sweeps_type": lambda: batch_ccd([1.0], [0.0], [[1.0, 0.0]], 1.5),
        "order": lambda: batch_ccd([1.0], [0.0], [[1.0, 0.0]], 1, "backwards"),
        "targets": lambda: batch_ccd([1.0], [0.0], [1.0, 0.0], 1),
        "targets_complex": lambda: batch_ccd([1.0], [0.0], [[1j, 0.0]], 1),
        "targets_type": lambda: batch_ccd([1.0], [0.0], [["a", 0.0]], 1),
        "targets_nan": lambda: batch_ccd([1.0], [0.0], [[np.nan, 0.0]], 1),
        "targets_huge": lambda: batch_ccd([1.0], [0.0], [[1e200, 0.0]], 1),
        "start_thetas": lambda: batch_ccd([1.0, 1.0], [0.0], [[1.0, 0.0]], 1),
        "solver_lengths": lambda: batch_ccd([0.0], [0.0], [[1.0, 0.0]], 1),
        "grid": lambda: distance_map([1.0], [0.0], [], [0.0], 1),
        "damping": lambda: solve_dls(Chain.straight([1.0]), (1.0, 0.0), damping=-1.0),
        "stall": lambda: solve_dls(Chain.straight([1.0]), (1.0, 0.0), stall=-1.0),
        "dls_3d": lambda: solve_dls(three, (1.0, 0.0, 0.0)),
        "fabrik_3d": lambda: fabrik_step(three, (1.0, 0.0, 0.0)),
        "fabrik_points": lambda: fabrik_iteration([[0, 0]], [1.0], (1.0, 0.0)),
        "out_of_reach": lambda: two_bar_solutions([1.0, 0.5], [0.0, 2.0]),
        "two_bars": lambda: two_bar_solutions([1.0, 1.0, 1.0], [0.0, 2.0]),
    }


def raised_by(make):
    with pytest.raises(ValueError) as raised:
        make()
    return raised.value


@pytest.mark.parametrize("name", misuses())
def test_a_misuse_of_the_model_is_told_in_french_with_the_same_class_and_code(
        name, english_left):
    from ccd.messages import speaking

    make = misuses()[name]
    english = raised_by(make)
    with speaking("fr"):
        french = raised_by(make)
    assert type(french) is type(english)
    assert getattr(french, "code", None) == getattr(english, "code", None)
    assert str(french) != str(english) and english_left(str(french)) == []


def test_a_joint_index_past_the_root_in_french(french):
    error = raised_by(lambda: Chain.straight([1.0, 1.0]).rotate_around(-1, 0.1))
    assert type(error).__name__ == "PastRootError" and error.code == "past_root"
    assert str(error) == ("indice d'articulation -1 hors limites\u202f: cette chaîne a les "
                          "articulations q_0 … q_1 — la récursion serait-elle allée au-delà "
                          "de la racine q_0\u202f?")
