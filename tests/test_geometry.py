import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ccd.geometry import (
    ZERO_LENGTH,
    any_perpendicular,
    as_angle,
    as_vector,
    direction,
    perpendicular,
    rotation_matrix_2d,
    rotation_matrix_3d,
    turn_angles,
    unit,
    unit_axis,
)
from ccd.messages import speaking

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


# ---------------------------------------------------------- the French edition
REFUSALS = [
    (lambda: as_vector((1, 2), 3, "target"), "GeometryError", "bad_value"),
    (lambda: as_vector((1, float("nan")), 2, "target"), "GeometryError", "bad_value"),
    (lambda: as_vector([1j, 0], 2, "axis"), "GeometryError", "bad_value"),
    (lambda: as_vector("xy", 2, "center"), "GeometryError", "bad_value"),
    (lambda: as_vector((1e200, 0), 2, "effector"), "GeometryError", "bad_value"),
    (lambda: as_angle(float("inf")), "AngleError", "bad_angle"),
    (lambda: as_angle(1j, "theta"), "AngleError", "bad_angle"),
    (lambda: as_angle(None), "AngleError", "bad_angle"),
    (lambda: as_angle(float("nan")), "NanAngleError", "nan_angle"),
    (lambda: unit_axis([0, 0, 0]), "ZeroAxisError", "zero_axis"),
    (lambda: unit_axis([0, 0]), "GeometryError", "bad_value"),
]


def refusal(make):
    with pytest.raises(ValueError) as raised:
        make()
    return raised.value


@pytest.mark.parametrize("make, kind, code", REFUSALS)
def test_a_refusal_of_the_geometry_speaks_french_and_keeps_its_class_and_code(
        make, kind, code, english_left):
    english = refusal(make)
    with speaking("fr"):
        french = refusal(make)
    assert type(french).__name__ == type(english).__name__ == kind
    assert french.code == english.code == code
    assert str(french) != str(english) and english_left(str(french)) == []


def test_a_french_refusal_calls_the_value_by_its_french_name(french):
    assert str(refusal(lambda: as_vector((1, 2), 3, "target"))) == (
        "la cible doit être un vecteur (x, y, z) de 3 nombres finis, reçu\u202f: (1, 2) "
        "(de forme (2,))")
    assert str(refusal(lambda: as_angle(float("inf"), "theta"))).startswith(
        "theta doit être un nombre fini de radians")


@given(vectors3)
def test_any_perpendicular_is_a_unit_vector_perpendicular_to_v(v):
    u = any_perpendicular(v)
    assert abs(np.linalg.norm(u) - 1.0) < 1e-12 and abs(u @ v) < 1e-9 * np.linalg.norm(v)


def test_zero_is_one_length_for_every_normaliser():
    tiny, small = np.array([0.0, 0.9 * ZERO_LENGTH]), np.array([0.0, 1.1 * ZERO_LENGTH])
    assert direction(tiny) is None and np.array_equal(unit(tiny), tiny)
    np.testing.assert_allclose(direction(small), [0.0, 1.0])
    np.testing.assert_allclose(unit(small), [0.0, 1.0])
    assert direction([np.inf, 0.0]) is None
    np.testing.assert_array_equal(perpendicular(np.array([2.0, 1.0])), [-1.0, 2.0])


@given(finite, finite, finite, finite)
def test_the_2d_turn_turns_a_onto_b_on_one_number_as_on_arrays(ax, ay, bx, by):
    a, b = complex(ax, ay), complex(bx, by)
    one = turn_angles(a, b)
    assert abs(one - turn_angles(np.array([a]), np.array([b]))[0]) <= 1e-12  # or 1 ulp off
    assert -np.pi < one <= np.pi
    if min(abs(a), abs(b)) >= 1e-3:
        turned = a * np.exp(1j * one)
        assert abs(turned / abs(turned) - b / abs(b)) < 1e-9
