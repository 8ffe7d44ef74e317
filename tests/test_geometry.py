import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ccd.geometry import as_angle, as_vector, rotation_matrix_2d, rotation_matrix_3d, unit_axis

finite = st.floats(-1e3, 1e3, allow_nan=False)
angles = st.floats(-10, 10, allow_nan=False)
vectors3 = st.tuples(finite, finite, finite).filter(lambda v: np.linalg.norm(v) > 1e-3)


@pytest.mark.parametrize("bad", [(1, 2, 3), (1,), "xy", (1, float("nan")), (np.inf, 0), None])
def test_as_vector_rejects_what_is_not_a_finite_2_vector(bad):
    with pytest.raises(ValueError, match="target must be a finite 2-vector"):
        as_vector(bad, 2, "target")


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), "1.0", None, True, [1.0]])
def test_as_angle_rejects_non_numbers(bad):
    with pytest.raises(ValueError, match="finite number of radians"):
        as_angle(bad)


def test_as_angle_accepts_numpy_scalars():
    assert as_angle(np.float32(0.5)) == pytest.approx(0.5)
    assert as_angle(np.array(2.0)) == 2.0


@given(angles)
def test_2d_rotation_is_orthonormal_and_counter_clockwise(angle):
    matrix = rotation_matrix_2d(angle)
    np.testing.assert_allclose(matrix @ matrix.T, np.eye(2), atol=1e-12)
    assert np.linalg.det(matrix) == pytest.approx(1.0)
    turned = matrix @ [1.0, 0.0]
    assert np.arctan2(turned[1], turned[0]) == pytest.approx(np.angle(np.exp(1j * angle)), abs=1e-9)


@given(vectors3, angles)
def test_3d_rotation_keeps_its_axis_and_is_orthonormal(axis, angle):
    matrix = rotation_matrix_3d(axis, angle)
    np.testing.assert_allclose(matrix @ matrix.T, np.eye(3), atol=1e-9)
    np.testing.assert_allclose(matrix @ unit_axis(axis), unit_axis(axis), atol=1e-9)


def test_3d_rotation_follows_the_right_hand_rule():
    np.testing.assert_allclose(rotation_matrix_3d([1, 0, 0], np.pi / 2) @ [0, 1, 0], [0, 0, 1],
                               atol=1e-12)


@pytest.mark.parametrize("bad", [(0, 0, 0), (1e-15, 0, 0)])
def test_zero_axis_is_refused_with_the_reason(bad):
    with pytest.raises(ValueError, match="non-zero 3-vector.*parallel"):
        unit_axis(bad)
