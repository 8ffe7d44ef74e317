"""Geometry of the course: validated vectors and rotation matrices (pure numpy).

Nothing here draws; the chain model (:mod:`ccd.chain`) and the drawing layer
build on these few functions.
"""

from __future__ import annotations

import numbers

import numpy as np

DIMENSIONS = (2, 3)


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
    ValueError: target must be a finite 3-vector (x, y, z), got (1, 2) (shape (2,))
    """
    coords = "(x, y)" if dim == 2 else "(x, y, z)"
    try:
        vector = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite {dim}-vector {coords}, got {value!r}") from None
    if vector.shape != (dim,):
        raise ValueError(
            f"{name} must be a finite {dim}-vector {coords}, got {value!r} (shape {vector.shape})"
        )
    if not np.all(np.isfinite(vector)):
        raise ValueError(f"{name} must be a finite {dim}-vector {coords}, got {value!r}")
    return vector


def as_angle(value, name: str = "angle") -> float:
    """Return `value` as a finite float angle in radians.

    Examples
    --------
    >>> as_angle(np.pi / 2)
    1.5707963267948966
    >>> as_angle(float("inf"))
    Traceback (most recent call last):
    ...
    ValueError: angle must be a finite number of radians, got inf
    """
    is_number = isinstance(value, numbers.Real) or (
        isinstance(value, np.ndarray) and value.shape == () and value.dtype.kind in "fiu"
    )
    if isinstance(value, bool) or not is_number or not np.isfinite(float(value)):
        why = (": the angle was computed from a NaN, e.g. arccos of a value past ±1 (clip it),"
               " or 0/0 for a zero vector") if is_number and np.isnan(float(value)) else ""
        raise ValueError(f"{name} must be a finite number of radians, got {value!r}{why}")
    return float(value)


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
    norm = float(np.linalg.norm(vector))
    if norm < 1e-12:
        raise ValueError(
            f"axis must be a non-zero 3-vector, got {axis!r}: "
            "a ∧ b is zero when a and b are parallel or one of them is zero"
        )
    return vector / norm
