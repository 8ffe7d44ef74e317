"""The reference CCD (Cyclic Coordinate Descent) on a :class:`~ccd.chain.Chain`, 2D or 3D.

A teacher's reference and the yardstick of :mod:`ccd.solvers.batch`: one rotation per
joint, a sweep from q_{n−1} down to q_0 *included* (the session's order; the root is
rotated too), or from q_0 up to q_{n−1}. The checks of ``ccd.check`` never use it.
"""

from __future__ import annotations

import numpy as np

from ..chain import Chain
from ..geometry import as_vector
from ._inputs import as_count, as_positive, as_stall, joint_order
from ._vectors import axis_angle, signed_angle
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
        angle = signed_angle(a, b)
        if angle != 0.0:
            chain.rotate_around(joint, angle)
        return angle
    axis, angle = axis_angle(a, b)
    if angle != 0.0:
        chain.rotate_around(joint, angle, axis)
    return angle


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
