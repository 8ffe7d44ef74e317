"""Geometry of the course: validated vectors and rotation matrices (pure numpy).

Nothing here draws; the chain model (:mod:`ccd.chain`) and the drawing layer
build on these few functions.
"""

from __future__ import annotations

import math

import numpy as np

from .messages import known, say

DIMENSIONS = (2, 3)
LARGEST = 1e150
"""The largest coordinate the course accepts: beyond it, lengths and products overflow."""
ZERO_LENGTH = 1e-9
"""A vector shorter than this is the zero vector (a target on a joint, an effector on its
joint): the checks and the solutions share this one definition."""
PARALLEL = 1e-9
"""a and b are parallel (or opposite) when ‖a ∧ b‖ ≤ PARALLEL · ‖a‖ ‖b‖."""
COLLINEAR = 1e-12
"""Two vectors with |sin(a, b)| ≤ COLLINEAR count as collinear: the turn is exactly 0 or π.

Without that snap, a chain on a line (a fixed point of CCD, often an unstable one) would
leave it, or not, by the sign of rounding noise, and two correct solvers would disagree.
It is much finer than :data:`PARALLEL` (1e-9), which judges a student's answer:
snapping at 1e-9 would stop CCD's corrections, and its convergence curves, near 1e-9.
"""


class GeometryError(ValueError):
    """A value the geometry cannot use; `code` names the problem for the checks' hints."""

    code = "bad_value"


class AngleError(GeometryError):
    """An angle that is not a finite real number of radians."""

    code = "bad_angle"


class NanAngleError(AngleError):
    """An angle that is NaN (computed from arccos past ±1, or 0/0)."""

    code = "nan_angle"


class ZeroAxisError(GeometryError):
    """A rotation axis that is the zero vector."""

    code = "zero_axis"


def as_vector(value, dim: int, name: str = "vector") -> np.ndarray:
    """Return `value` as a finite float array of shape ``(dim,)``.

    Parameters
    ----------
    value : array_like
        The coordinates, e.g. ``(x, y)`` or ``[x, y, z]``.
    dim : int
        2 or 3.
    name : str
        How the error message calls the value (``"target"``, ``"axis"``, ...).

    Raises
    ------
    ValueError
        If `value` is not `dim` finite numbers.

    Examples
    --------
    >>> as_vector((1, 2), 2, "target")
    array([1., 2.])
    >>> as_vector((1, 2), 3, "target")
    Traceback (most recent call last):
    ...
    ccd.geometry.GeometryError: target must be a finite 3-vector (x, y, z), got (1, 2) (shape (2,))
    """
    vector = real_array(value, lambda: _refusal("vector", value, name, dim))
    if vector.shape != (dim,):
        raise GeometryError(_refusal("vector_shape", value, name, dim, shape=vector.shape))
    if not np.all(np.isfinite(vector)):
        raise GeometryError(_refusal("vector", value, name, dim))
    if np.any(np.abs(vector) > LARGEST):
        raise GeometryError(_refusal("vector_largest", value, name, dim, largest=f"{LARGEST:g}"))
    return vector


def _refusal(kind: str, value, name: str, dim: int, **fields: object) -> str:
    """Why `value` is not a `dim`-vector, in the language of the notebook."""
    coords = "(x, y)" if dim == 2 else "(x, y, z)"
    return say(f"model.geometry.{kind}", name=called(name), dim=dim, coords=coords,
               value=short_repr(value), **fields)


def called(name: str) -> str:
    """How an error message calls the value `name` (``"target"``: "la cible" in French);
    a name the catalogue does not know is shown as it is.

    Examples
    --------
    >>> from ccd.messages import speaking
    >>> with speaking("fr"):
    ...     called("target"), called("theta")
    ('la cible', 'theta')
    >>> called("target")
    'target'
    """
    key = f"model.geometry.name_{name}"
    return say(key) if known(key) else name


def real_array(value, message) -> np.ndarray:
    """`value` as a float array; complex numbers and overflowing integers are refused.

    `message()` makes the error's text, only when there is an error (it costs a repr).

    Examples
    --------
    >>> real_array([1, 2], lambda: "two numbers")
    array([1., 2.])
    >>> real_array([1j], lambda: "real numbers")
    Traceback (most recent call last):
    ...
    ccd.geometry.GeometryError: real numbers: complex numbers have an imaginary part
    """
    if type(value) is np.ndarray and value.dtype.kind in "fiu":
        return value.astype(float)
    try:
        array = np.asarray(value)
        if array.dtype.kind == "c":
            raise GeometryError(say("model.geometry.complex", message=message()))
        return array.astype(float)
    except (TypeError, ValueError, OverflowError) as error:
        if isinstance(error, GeometryError):
            raise
        raise GeometryError(message()) from None


def short_repr(value, limit: int = 80) -> str:
    """A repr of `value` for an error message, at most `limit` characters."""
    try:
        text = repr(value)
    except Exception:  # an object with a broken __repr__
        text = f"a {type(value).__name__}"
    return text if len(text) <= limit else text[: limit - 1] + "…"


def as_angle(value, name: str = "angle") -> float:
    """Return `value` as a finite float angle in radians.

    Examples
    --------
    >>> as_angle(np.pi / 2)
    1.5707963267948966
    >>> as_angle(float("inf"))
    Traceback (most recent call last):
    ...
    ccd.geometry.AngleError: angle must be a finite number of radians, got inf
    """
    is_number = (type(value) in (int, float) or isinstance(value, (np.floating, np.integer))
                 or (isinstance(value, np.ndarray) and value.shape == ()
                     and value.dtype.kind in "fiu"))
    if isinstance(value, (bool, np.bool_)) or not is_number:
        kind = "angle_complex" if isinstance(value, (complex, np.complexfloating)) else "angle"
        raise AngleError(_not_an_angle(kind, value, name))
    try:
        angle = float(value)
    except OverflowError:
        raise AngleError(_not_an_angle("angle", value, name)) from None
    if np.isnan(angle):
        raise NanAngleError(_not_an_angle("angle_nan", value, name))
    if not np.isfinite(angle):
        raise AngleError(_not_an_angle("angle", value, name))
    return angle


def _not_an_angle(kind: str, value, name: str) -> str:
    return say(f"model.geometry.{kind}", name=called(name), value=short_repr(value))


def rotation_matrix_2d(angle: float) -> np.ndarray:
    """Matrix of the counter-clockwise rotation of `angle` radians about Oz.

    Examples
    --------
    >>> np.round(rotation_matrix_2d(np.pi / 2) @ [1.0, 0.0], 12)
    array([0., 1.])
    """
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])


def rotation_matrix_3d(axis, angle: float) -> np.ndarray:
    """Matrix of the rotation of `angle` radians about `axis` (right-hand rule).

    Rodrigues' formula ``R = I + sin(α) K + (1 − cos(α)) K²``, with K the
    cross-product matrix of the unit axis ``u``.

    Raises
    ------
    ValueError
        If `axis` is not a finite, non-zero 3-vector.

    Examples
    --------
    >>> np.round(rotation_matrix_3d([0, 0, 1], np.pi / 2) @ [1.0, 0.0, 0.0], 12)
    array([0., 1., 0.])
    """
    u = unit_axis(axis)
    k = np.array([[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


def unit_axis(axis) -> np.ndarray:
    """Return `axis` scaled to length 1.

    Raises
    ------
    ValueError
        If `axis` is not a finite 3-vector, or is (numerically) zero.

    Examples
    --------
    >>> unit_axis([0, 0, 2])
    array([0., 0., 1.])
    """
    vector = as_vector(axis, 3, "axis")
    scale = float(np.max(np.abs(vector)))
    if scale < 1e-12:
        raise ZeroAxisError(say("model.geometry.zero_axis", axis=short_repr(axis)))
    return unit(vector / scale)  # scaled first: no overflow nor underflow in the norm


# ------------------------------------------------------------ vectors (unvalidated arrays)
def direction(v) -> np.ndarray | None:
    """`v` scaled to length 1, or None for a zero vector (shorter than :data:`ZERO_LENGTH`)
    or one that is not finite.

    Examples
    --------
    >>> direction([3.0, 4.0])
    array([0.6, 0.8])
    >>> direction([0.0, 1e-10]) is None
    True
    """
    v = np.asarray(v, dtype=float)
    norm = float(np.linalg.norm(v))
    return None if not norm >= ZERO_LENGTH or not np.isfinite(norm) else v / norm


def unit(v) -> np.ndarray:
    """`v` scaled to length 1, or `v` itself when it is the zero vector (nothing to scale).

    Examples
    --------
    >>> unit([0.0, 2.0]), unit(np.zeros(3))
    (array([0., 1.]), array([0., 0., 0.]))
    """
    v = np.asarray(v, dtype=float)
    found = direction(v)
    return v if found is None else found


def perpendicular(v) -> np.ndarray:
    """`v` turned by +90° about Oz (2D): (x, y) ↦ (−y, x).

    Examples
    --------
    >>> perpendicular([1.0, 2.0])
    array([-2.,  1.])
    """
    return np.array([-v[1], v[0]], dtype=float)


def any_perpendicular(v) -> np.ndarray:
    """A unit vector ⟂ `v` (3D): v ∧ e_k, with e_k the axis along v's smallest coordinate
    (never parallel to a non-zero v). The axis of a half turn, when a and b are opposite.

    Examples
    --------
    >>> any_perpendicular([0.0, 0.0, 2.0])
    array([0., 1., 0.])
    """
    v = np.asarray(v, dtype=float)
    return unit(np.cross(v, np.eye(3)[int(np.argmin(np.abs(v)))]))


def distance_between(a, b) -> float:
    """|ab|, the distance between two points given as arrays (e.g. p_e and p_t).

    Examples
    --------
    >>> distance_between((0, 0), (3, 4))
    5.0
    """
    return float(np.linalg.norm(np.asarray(b, dtype=float) - np.asarray(a, dtype=float)))


# ------------------------------------------------------------------------- the CCD turn
def turn_angles(a, b):
    """The CCD turn in 2D: the angles in (−π, π] that turn each a onto the direction of b
    (complex arrays, z = x + iy).

    The one definition of the 2D turn: the batched CCD (:mod:`ccd.solvers.batch`), the
    reference's :func:`ccd.solvers.ccd.angle_2d` and the check of the limited step use it.
    (Taking complex arrays, it is no answer to ``compute_angle_2d``, which takes two
    2-vectors: the handout may hold it.)

    With z = x + iy, conj(a) b = a · b + i (a × b), and the angle is
    atan2(a × b, a · b); a × b is taken as 0 for collinear vectors (angle 0 or π), and
    a zero vector gives angle 0.

    Examples
    --------
    >>> np.round(turn_angles(np.array([1, 1, 1j, 0]), np.array([1j, -1, 2j, 1])) / np.pi, 12)
    array([0.5, 1. , 0. , 0. ])
    """
    # Plain operators, no np.where: as fast on one complex number (the reference CCD's turn)
    # as they are vectorised on arrays (the batched CCD's). "+ 0.0" makes a −0 cross +0, so
    # that opposite vectors turn by +π.
    product, size_a, size_b = a.conjugate() * b, abs(a), abs(b)
    turns = (size_a >= ZERO_LENGTH) & (size_b >= ZERO_LENGTH)  # a zero vector: no turn
    apart = abs(product.imag) > COLLINEAR * size_a * size_b  # else collinear: 0 or π
    return np.arctan2(product.imag * (apart & turns) + 0.0, product.real * turns + (1 - turns))


def nearest_within(goal: float, lower: float, upper: float) -> float:
    """The angle of [lower, upper] nearest to the direction `goal`, around the circle.

    The better rule of a limited turn: θ_i' is `goal` = θ_i + α when that direction (up to
    a whole turn) is within the limits, else the limit nearer to it around the circle, the
    one that leaves p_e nearest p_t. ``np.clip(goal, lower, upper)``, the simplest rule,
    compares `goal` with the limits on the line, not around the circle.

    Examples
    --------
    >>> nearest_within(0.5, -1.0, 1.0)
    0.5
    >>> round(nearest_within(-3.0, -0.1, 3.0), 6)  # clip would give -0.1, 2.9 away
    3.0
    >>> round(nearest_within(3.5, -3.0, 3.0), 6)  # the direction 3.5 is -2.78, within
    -2.783185
    """
    whole = 2 * math.pi
    wrapped = lower + (goal - lower) % whole
    if wrapped <= upper:
        return wrapped
    return upper if wrapped - upper <= lower + whole - wrapped else lower
