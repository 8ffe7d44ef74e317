"""The CCD turn in 2D, for many vectors at once, and the two thresholds it rests on.

Shared by :mod:`ccd.solvers.batch` (and written the same way, one vector at a time,
in the reference :mod:`ccd.solvers.ccd`).
"""

from __future__ import annotations

import numpy as np

from ..geometry import ZERO_LENGTH

ZERO = ZERO_LENGTH
"""Below this norm a vector is the zero vector (the course's one definition, in
:mod:`ccd.geometry`): no direction, so no turn."""

COLLINEAR = 1e-12
"""Two vectors with |sin(a, b)| ≤ COLLINEAR count as collinear: the turn is exactly 0 or π.

Without that snap, a chain on a line (a fixed point of CCD, often an unstable one) would
leave it, or not, by the sign of rounding noise, and two correct solvers would disagree.
It is much finer than ``ccd.geometry.PARALLEL`` (1e-9), which judges a student's answer:
snapping at 1e-9 would stop CCD's corrections, and its convergence curves, near 1e-9.
"""


def turn_angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The angles in (−π, π] that turn each a onto the direction of b (complex arrays).

    With z = x + iy, conj(a) b = a · b + i (a × b), and the angle is
    atan2(a × b, a · b); a × b is taken as 0 for collinear vectors (angle 0 or π), and
    a zero vector gives angle 0.

    Examples
    --------
    >>> np.round(turn_angles(np.array([1, 1, 1j, 0]), np.array([1j, -1, 2j, 1])) / np.pi, 12)
    array([0.5, 1. , 0. , 0. ])
    """
    product = np.conj(a) * b
    size = np.abs(a) * np.abs(b)
    cross = np.where(np.abs(product.imag) <= COLLINEAR * size, 0.0, product.imag)
    none = (np.abs(a) < ZERO) | (np.abs(b) < ZERO)
    return np.arctan2(np.where(none, 0.0, cross), np.where(none, 1.0, product.real))
