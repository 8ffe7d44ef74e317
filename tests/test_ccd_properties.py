"""CCD's founding property, on the package: the package's turn about q_i puts p_e on the
half-line from q_i through p_t, so it never moves e away from t, and the chain turns as the
course teaches (counter-clockwise in 2D, the right-hand rule about the axis in 3D).

The turn is the package's own (:func:`ccd.solvers.ccd.rotate_joint_toward`), run on a
:class:`~ccd.recording.RecordingChain`, which keeps the angle and the axis it used; the
test only writes down what the conventions mean (the rotation matrices below).
"""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from ccd.chain import Chain
from ccd.recording import RecordingChain
from ccd.solvers.ccd import rotate_joint_toward

coords = st.floats(-4, 4, allow_nan=False)
lengths = st.lists(st.floats(0.2, 2.0), min_size=1, max_size=5)
turns = st.lists(st.floats(-np.pi, np.pi), min_size=5, max_size=5)


def posed(lengths, turns, dim):
    """A recording chain of bars `lengths` turned at every joint: in 2D the pose of the
    relative angles `turns`, in 3D about axes that vary with the angles."""
    if dim == 2:
        return RecordingChain.recording(Chain.from_angles(lengths, turns[:len(lengths)]))
    chain = Chain.straight(lengths, dim=3)
    for i in range(chain.n_joints):
        chain.rotate_around(i, turns[i], [np.cos(3 * turns[i]), np.sin(2 * turns[i]), 0.5])
    return RecordingChain.recording(chain)


def counter_clockwise(angle):
    """The 2D rotation by `angle`, counter-clockwise for angle > 0."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])


def right_handed(axis, angle):
    """The 3D rotation by `angle` about the unit `axis`, by the right-hand rule (Rodrigues)."""
    u = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def assert_aimed(chain, target, joint, before):
    """p_e on the half-line q_i p_t (when neither vector is zero), e no farther from t."""
    a, b = chain.effector - chain.joint(joint), np.asarray(target) - chain.joint(joint)
    if min(np.linalg.norm(a), np.linalg.norm(b)) > 1e-6:
        assert np.allclose(a / np.linalg.norm(a), b / np.linalg.norm(b), atol=1e-6)
    assert chain.distance_to(target) <= before + 1e-9
    assert np.all(np.isfinite(chain.points))


def assert_turned_as_taught(chain, joint, matrix_of):
    """Every recorded turn moved p_e about q_i by the convention's matrix."""
    for r in chain.rotations:
        pivot = r.before[joint]
        np.testing.assert_allclose(r.after[-1] - pivot,
                                   matrix_of(r) @ (r.before[-1] - pivot), atol=1e-9)


@settings(max_examples=150)
@given(lengths, turns, st.tuples(coords, coords), st.integers(0, 4))
def test_the_2d_turn_aims_e_at_t_counter_clockwise(lengths, turns, target, joint):
    chain = posed(lengths, turns, 2)
    joint %= chain.n_joints
    before = chain.distance_to(target)
    rotate_joint_toward(chain, target, joint)
    assert_aimed(chain, target, joint, before)
    assert_turned_as_taught(chain, joint, lambda r: counter_clockwise(r.angle))


@settings(max_examples=150)
@given(lengths, turns, st.tuples(coords, coords, coords), st.integers(0, 4))
def test_the_3d_turn_aims_e_at_t_by_the_right_hand_rule(lengths, turns, target, joint):
    chain = posed(lengths, turns, 3)
    joint %= chain.n_joints
    before = chain.distance_to(target)
    rotate_joint_toward(chain, target, joint)
    assert_aimed(chain, target, joint, before)
    assert_turned_as_taught(chain, joint, lambda r: right_handed(r.axis, r.angle))


def test_a_turn_the_wrong_way_would_fail_the_convention():
    chain = RecordingChain.straight([1.0])
    chain.rotate_around(0, np.pi / 2)
    assert_turned_as_taught(chain, 0, lambda r: counter_clockwise(r.angle))
    assert not np.allclose(chain.rotations[0].after[-1],
                           counter_clockwise(-np.pi / 2) @ chain.rotations[0].before[-1])
