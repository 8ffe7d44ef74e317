"""When CCD is stuck: every joint sees e and t in the same direction.

At each joint q_i a CCD step turns by the angle from a = p_e − q_i to b = p_t − q_i.
When, at *every* joint, a and b are parallel and point the same way (a ∧ b = 0 and
a · b > 0), that angle is 0 everywhere: no step moves the chain, however many frames
run, and yet e has not reached t (|p_e p_t| ≥ ε). A chain folded flat along a line
that the target lies on is often such a pose. Only moving the target gets CCD out.

The scene recomputes this from the chain's points and the target (never from what the
student's step did), and says so once it has held for :data:`STUCK_FRAMES` frames in a
row (:class:`StuckWatch`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..geometry import ZERO_LENGTH

ALIGNED = 1e-6
"""a and b are seen in the same direction when ‖a ∧ b‖ ≤ ALIGNED · ‖a‖ ‖b‖ and a · b > 0:
a step would then turn the joint by less than a millionth of a radian."""
REACHED = 0.01
"""ε: e has reached t when |p_e p_t| < ε (the course's ε, that of Figure 9)."""
STUCK_FRAMES = 10
"""Frames in a row in which the pose is stuck before the scene says so."""


def sees_the_same_way(joint: np.ndarray, effector: np.ndarray, target: np.ndarray) -> bool:
    """True when, from `joint`, e and t lie in the same direction (a ∥ b, a · b > 0), or
    one of them is on the joint (then no rotation about it moves e towards t either).

    Examples
    --------
    >>> sees_the_same_way(np.zeros(2), np.array([1.0, 0.0]), np.array([2.0, 0.0]))
    True
    >>> sees_the_same_way(np.zeros(2), np.array([1.0, 0.0]), np.array([-2.0, 0.0]))
    False
    >>> sees_the_same_way(np.zeros(3), np.array([1.0, 0.0, 0.0]), np.array([1.0, 0.1, 0.0]))
    False
    """
    a, b = effector - joint, target - joint
    norms = float(np.linalg.norm(a)) * float(np.linalg.norm(b))
    if norms <= ZERO_LENGTH:
        return True
    wedge = a[0] * b[1] - a[1] * b[0] if len(a) == 2 else np.linalg.norm(np.cross(a, b))
    return abs(float(wedge)) <= ALIGNED * norms and float(a @ b) > 0


def is_stuck(points: Sequence, target: Sequence, epsilon: float = REACHED) -> bool:
    """True when CCD cannot move the chain of `points` (q_0 … e) towards `target`: every
    joint sees e and t in the same direction, and |p_e p_t| ≥ `epsilon`.

    Examples
    --------
    The chain q_0 = (0, 0), q_1 = (1, 0), e = (0.2, 0), folded flat along Ox, and t on Ox
    between e and q_1: q_0 sees both towards +x, q_1 both towards −x.

    >>> is_stuck([(0, 0), (1, 0), (0.2, 0)], (0.7, 0))
    True

    The same chain with t just off the line, or beyond q_1 (q_1 sees e and t opposite, and
    turns by π), or a chain that has reached t:

    >>> folded = [(0, 0), (1, 0), (0.2, 0)]
    >>> is_stuck(folded, (0.7, 0.05)), is_stuck(folded, (1.4, 0)), is_stuck(folded, (0.2, 0))
    (False, False, False)
    """
    points = np.asarray(points, dtype=float)
    target = np.asarray(target, dtype=float)
    effector = points[-1]
    if float(np.linalg.norm(target - effector)) < epsilon:
        return False
    return all(sees_the_same_way(joint, effector, target) for joint in points[:-1])


class StuckWatch:
    """Counts the frames in a row in which the chain is stuck (:func:`is_stuck`).

    Examples
    --------
    >>> watch = StuckWatch(frames=2)
    >>> folded, on_the_line = [(0, 0), (1, 0), (0.2, 0)], (0.7, 0)
    >>> watch.frame(folded, on_the_line), watch.frame(folded, on_the_line), watch.stuck
    (False, True, True)
    >>> watch.frame(folded, (0.7, 0.5)), watch.stuck   # the target moved off the line
    (False, False)
    """

    def __init__(self, frames: int = STUCK_FRAMES) -> None:
        self._frames = frames
        self._count = 0

    @property
    def stuck(self) -> bool:
        """True once the chain has been stuck for the frames asked for."""
        return self._count >= self._frames

    def frame(self, points: Sequence, target: Sequence) -> bool:
        """Count one frame of the chain `points` chasing `target`; return :attr:`stuck`."""
        self._count = self._count + 1 if is_stuck(points, target) else 0
        return self.stuck

    def clear(self) -> None:
        """Forget the frames counted (the target moved, the chain was reset)."""
        self._count = 0
