"""The rotation that turns one vector onto another, in 2D and 3D (shared by the solvers)."""

from __future__ import annotations

import math

import numpy as np

from ..geometry import ZERO_LENGTH

ZERO = ZERO_LENGTH
"""Below this norm a vector is the zero vector (the course's one definition, in
:mod:`ccd.geometry`): no rotation is defined, none is applied."""

COLLINEAR = 1e-12
"""Two vectors with |sin(a, b)| ≤ COLLINEAR count as collinear: the angle is exactly 0 or π.

Without that snap, a chain on a line (a fixed point of CCD, often an unstable one) would
leave it, or not, by the sign of rounding noise, and two correct solvers would disagree.
It is much finer than ``ccd.geometry.PARALLEL`` (1e-9), which judges a student's answer:
snapping at 1e-9 would stop CCD's corrections, and its convergence curves, near 1e-9.
"""


def signed_angle(a: np.ndarray, b: np.ndarray) -> float:
    """The angle in (−π, π] that turns `a` onto the direction of `b` (0 for a zero vector).

    atan2(a × b, a · b), snapped to 0 or π for collinear vectors (see :data:`COLLINEAR`).

    Examples
    --------
    >>> round(signed_angle(np.array([1.0, 0.0]), np.array([0.0, 2.0])) / np.pi, 12)
    0.5
    >>> signed_angle(np.array([1.0, 0.0]), np.array([-1.0, 1e-17]))
    3.141592653589793
    """
    (ax, ay), (bx, by) = a.tolist(), b.tolist()
    na, nb = math.hypot(ax, ay), math.hypot(bx, by)
    if na < ZERO or nb < ZERO:
        return 0.0
    cross, dot = ax * by - ay * bx, ax * bx + ay * by
    if abs(cross) <= COLLINEAR * na * nb:
        return 0.0 if dot > 0 else math.pi
    return math.atan2(cross, dot)


def axis_angle(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, float]:
    """A unit axis u and an angle in [0, π] that turn `a` onto `b` in 3D.

    u = a ∧ b / |a ∧ b|; for parallel vectors, or a zero one, the angle is 0; for
    opposite vectors the angle is π about an axis perpendicular to `a`.

    Examples
    --------
    >>> axis_angle(np.array([1.0, 0.0, 0.0]), np.array([0.0, 3.0, 0.0]))
    (array([0., 0., 1.]), 1.5707963267948966)
    >>> axis, angle = axis_angle(np.array([1.0, 0.0, 0.0]), np.array([-1.0, 0.0, 0.0]))
    >>> float(axis @ [1.0, 0.0, 0.0]), angle
    (0.0, 3.141592653589793)
    """
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na < ZERO or nb < ZERO:
        return np.array([0.0, 0.0, 1.0]), 0.0
    cross = np.cross(a, b)
    angle = float(np.arctan2(np.linalg.norm(cross), np.dot(a, b)))
    if np.linalg.norm(cross) > COLLINEAR * na * nb:
        return cross / np.linalg.norm(cross), angle
    return _perpendicular(a / na), (np.pi if np.dot(a, b) < 0 else 0.0)


def _perpendicular(u: np.ndarray) -> np.ndarray:
    other = np.eye(3)[int(np.argmin(np.abs(u)))]
    axis = np.cross(u, other)
    return axis / np.linalg.norm(axis)
