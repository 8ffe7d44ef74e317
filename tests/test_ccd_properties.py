"""CCD's founding property, on the engine: aiming q_i p_e at p_t never moves e away from t.

The aligning rotation is computed here, in the test (the package holds no CCD solver,
since students write it): this checks that the chain's rotations follow the conventions
the course teaches (counter-clockwise in 2D, right-hand rule in 3D).
"""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from ccd.chain import Chain

coords = st.floats(-4, 4, allow_nan=False)
lengths = st.lists(st.floats(0.2, 2.0), min_size=1, max_size=5)
turns = st.lists(st.floats(-np.pi, np.pi), min_size=5, max_size=5)


def posed(lengths, turns, dim):
    """A chain of bars `lengths` turned at every joint: in 2D the pose of the relative
    angles `turns`, in 3D about axes that vary with the angles."""
    if dim == 2:
        return Chain.from_angles(lengths, turns[:len(lengths)])
    chain = Chain.straight(lengths, dim=3)
    for i in range(chain.n_joints):
        chain.rotate_around(i, turns[i], [np.cos(3 * turns[i]), np.sin(2 * turns[i]), 0.5])
    return chain


def aim_2d(chain, target, i):
    a, b = chain.effector - chain.joint(i), target - chain.joint(i)
    chain.rotate_around(i, np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b))


def aim_3d(chain, target, i):
    a, b = chain.effector - chain.joint(i), target - chain.joint(i)
    axis = np.cross(a, b)
    if np.linalg.norm(axis) > 1e-12:
        cosine = np.clip(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)), -1, 1)
        chain.rotate_around(i, np.arccos(cosine), axis)


@settings(max_examples=150)
@given(lengths, turns, st.tuples(coords, coords), st.integers(0, 4))
def test_2d_aiming_rotation_never_increases_the_distance(lengths, turns, target, joint):
    chain, target = posed(lengths, turns, 2), np.array(target)
    joint %= chain.n_joints
    before = chain.distance_to(target)
    aim_2d(chain, target, joint)
    assert chain.distance_to(target) <= before + 1e-9


@settings(max_examples=150)
@given(lengths, turns, st.tuples(coords, coords, coords), st.integers(0, 4))
def test_3d_aiming_rotation_never_increases_the_distance(lengths, turns, target, joint):
    chain, target = posed(lengths, turns, 3), np.array(target)
    joint %= chain.n_joints
    before = chain.distance_to(target)
    aim_3d(chain, target, joint)
    assert chain.distance_to(target) <= before + 1e-9
    assert np.all(np.isfinite(chain.points))


@settings(max_examples=60)
@given(lengths, turns, st.tuples(coords, coords))
def test_sweep_after_sweep_the_distance_only_decreases(lengths, turns, target):
    chain, target = posed(lengths, turns, 2), np.array(target)
    distances = [chain.distance_to(target)]
    for _ in range(20):
        for i in reversed(range(chain.n_joints)):
            aim_2d(chain, target, i)
        distances.append(chain.distance_to(target))
    assert np.all(np.diff(distances) <= 1e-9)
