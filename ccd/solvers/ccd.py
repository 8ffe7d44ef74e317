"""The reference CCD (Cyclic Coordinate Descent) on a :class:`~ccd.chain.Chain`, 2D or 3D.

A teacher's reference and the yardstick of :mod:`ccd.solvers.batch`: one rotation per
joint, a sweep from q_{n−1} down to q_0 *included* (the session's order; the root is
rotated too), or from q_0 up to q_{n−1}. The checks of ``ccd.check`` never use it, and
:mod:`ccd.solvers` does not import it (``from ccd.solvers.ccd import solve_ccd``): being
the answer to notebooks 03 and 04, it can be left out of what students are given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..chain import Chain
from ..geometry import as_vector
from ._inputs import as_count, as_positive, as_stall, joint_order
from ._turns import COLLINEAR, ZERO
from .result import IKSolution, iterate


def rotate_joint_toward(chain: Chain, target, joint: int) -> float:
    """Rotate about q_i so that p_e lies on the half-line from p_i through p_t.

    With a = p_e − p_i and b = p_t − p_i, the rotation turns a onto b's direction:
    in 2D by α = atan2(a × b, a · b) ∈ (−π, π], in 3D by α ∈ [0, π] about u = a ∧ b / |a ∧ b|.
    It never increases |p_e p_t|. Returns α (0 when a or b is zero).

    Examples
    --------
    >>> chain = Chain.straight([1.0, 1.0])
    >>> round(rotate_joint_toward(chain, [1.0, 1.0], 1) / np.pi, 12)
    0.5
    >>> np.round(chain.effector, 12)
    array([1., 1.])
    """
    return _turn(chain, as_vector(target, chain.dim, "target"), chain.joint(joint), joint)


def _turn(chain: Chain, target: np.ndarray, pivot: np.ndarray, joint: int) -> float:
    """:func:`rotate_joint_toward` on a validated target, with p_i given."""
    a, b = chain.effector - pivot, target - pivot
    if chain.dim == 2:
        angle = _turn_2d(a, b)
        if angle:
            chain.rotate_around(joint, angle)
        return angle
    turn = _turn_3d(a, b)
    if turn.angle:
        chain.rotate_around(joint, turn.angle, turn.axis)
    return turn.angle


def _turn_2d(a: np.ndarray, b: np.ndarray) -> float:
    """atan2(a × b, a · b) ∈ (−π, π], with the rule of :func:`ccd.solvers._turns.turn_angles`."""
    (ax, ay), (bx, by) = a.tolist(), b.tolist()
    size_a, size_b = math.hypot(ax, ay), math.hypot(bx, by)
    cross, dot = ax * by - ay * bx, ax * bx + ay * by
    if min(size_a, size_b) < ZERO:
        cross, dot = 0.0, 1.0                      # a zero vector: no direction, no turn
    elif abs(cross) <= COLLINEAR * size_a * size_b:
        cross = 0.0                                # collinear: exactly 0 or π
    return math.atan2(cross, dot)


@dataclass(frozen=True)
class Turn:
    """A rotation of `angle` ∈ [0, π] radians about the unit `axis` (right-hand rule)."""

    axis: np.ndarray
    angle: float


def _turn_3d(a: np.ndarray, b: np.ndarray) -> Turn:
    """The turn of a onto b's direction: about u = a ∧ b / |a ∧ b| by atan2(|a ∧ b|, a · b).

    No turn for a zero vector or parallel vectors; for opposite ones, π about an axis ⟂ a.
    """
    sizes = float(np.linalg.norm(a)), float(np.linalg.norm(b))
    if min(sizes) < ZERO:
        return Turn(np.eye(3)[2], 0.0)
    normal, dot = np.cross(a, b), float(a @ b)
    sine = float(np.linalg.norm(normal))
    if sine > COLLINEAR * sizes[0] * sizes[1]:
        return Turn(normal / sine, math.atan2(sine, dot))
    return Turn(_perpendicular(a / sizes[0]), 0.0 if dot > 0 else math.pi)


def _perpendicular(u: np.ndarray) -> np.ndarray:
    other = np.eye(3)[int(np.argmin(np.abs(u)))]
    axis = np.cross(u, other)
    return axis / np.linalg.norm(axis)


def ccd_sweep(chain: Chain, target, order: str = "effector_to_root") -> float:
    """One CCD sweep: :func:`rotate_joint_toward` at every joint, in the given order.

    ``"effector_to_root"`` rotates q_{n−1}, …, q_1, q_0 (as in the session, root
    included); ``"root_to_effector"`` rotates q_0, …, q_{n−1}. Returns |p_e p_t| after it.

    Examples
    --------
    >>> chain = Chain.straight([1.0, 1.0])
    >>> round(ccd_sweep(chain, [1.0, 1.0]), 12)
    0.0
    >>> round(ccd_sweep(Chain.straight([1.0, 1.0]), [0.0, 2.0], "root_to_effector"), 12)
    0.0
    """
    return _sweep(chain, as_vector(target, chain.dim, "target"),
                  joint_order(chain.n_joints, order))


def _sweep(chain: Chain, target: np.ndarray, joints: range) -> float:
    """One sweep on a validated target (validated once per solve, not once per rotation)."""
    for joint in joints:
        _turn(chain, target, chain.joint(joint), joint)
    return float(np.linalg.norm(target - chain.effector))


def ccd_sweeps(chain: Chain, target, sweeps: int, order: str = "effector_to_root") -> np.ndarray:
    """Exactly `sweeps` CCD sweeps (k ≥ 0) on `chain`, which moves.

    Returns |p_e p_t| before the first sweep and after each one: k + 1 values, the
    work that :func:`ccd.solvers.batch.batch_ccd` does for many targets at once.

    Examples
    --------
    >>> np.round(ccd_sweeps(Chain.straight([1.0, 1.0]), [0.5, 1.0], 3), 4)
    array([1.8028, 0.0666, 0.0205, 0.0064])
    """
    sweeps, joints = as_count(sweeps, "sweeps"), joint_order(chain.n_joints, order)
    target = as_vector(target, chain.dim, "target")
    start = chain.distance_to(target)
    return np.array([start] + [_sweep(chain, target, joints) for _ in range(sweeps)])


def solve_ccd(chain: Chain, target, *, tolerance: float = 1e-3, max_sweeps: int = 100,
              order: str = "effector_to_root", stall: float = 1e-12) -> IKSolution:
    """CCD sweeps on a copy of `chain` until |p_e p_t| ≤ ε, a stall, or `max_sweeps`.

    `chain` itself does not move; the solution carries the final pose.

    Examples
    --------
    >>> solution = solve_ccd(Chain.straight([1.0, 1.0, 1.0]), [1.0, 1.5])
    >>> solution.success, solution.reason, solution.distance <= 1e-3
    (True, 'reached', True)
    >>> solve_ccd(Chain.straight([1.0, 1.0]), [5.0, 0.0]).reason
    'stalled'
    """
    target = as_vector(target, chain.dim, "target")
    tolerance, joints = as_positive(tolerance, "tolerance"), joint_order(chain.n_joints, order)
    max_sweeps = as_count(max_sweeps, "max_sweeps")
    stall, work = as_stall(stall), chain.copy()
    history, reason = iterate(lambda: _sweep(work, target, joints),
                              work.distance_to(target), tolerance, max_sweeps, stall)
    return IKSolution.of("ccd", work, history, reason, tolerance)
