"""The reference CCD (Cyclic Coordinate Descent) on a :class:`~ccd.chain.Chain`, 2D or 3D.

A teacher's reference and the yardstick of :mod:`ccd.solvers.batch`: one rotation per
joint, a sweep from q_{n−1} down to q_0 *included* (the session's order; the root is
rotated too), or from q_0 up to q_{n−1}. It holds the CCD turn, once:
:func:`angle_2d` (by :func:`ccd.geometry.turn_angles`, the batched turn's one definition)
and :func:`rotation_3d`.

Being the answer to notebooks 03 and 04 (and the right steps, in the contract's form, that
tests and benchmarks use), it is left out of what students are given (:mod:`ccd.course.handout`):
:mod:`ccd.solvers` does not import it (``from ccd.solvers.ccd import solve_ccd``), and the
checks judge the answers by their properties. Only :mod:`ccd.checks.dependencies` reaches for
it, where it is installed (the teacher's environment, where nbgrader grades): to judge a
student's step again with the course's helper.
"""

from __future__ import annotations

import math

import numpy as np

from ..chain import Chain
from ..geometry import COLLINEAR, ZERO_LENGTH, any_perpendicular, as_vector, turn_angles
from ._inputs import as_count, as_positive, as_stall, joint_order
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
        angle = angle_2d(a, b)
        if angle:
            chain.rotate_around(joint, angle)
        return angle
    axis, angle = rotation_3d(a, b)
    if angle:
        chain.rotate_around(joint, angle, axis)
    return angle


def angle_2d(a, b) -> float:
    """The CCD turn in 2D: the angle α = atan2(a × b, a · b) ∈ (−π, π] that turns `a` onto
    `b`'s direction, by the rule of :func:`ccd.geometry.turn_angles` (0 for a zero
    vector, exactly 0 or π for collinear ones).

    The answer to ``compute_angle_2d`` (notebook 03), and the course's helper that judges a
    student's step again (:mod:`ccd.checks.dependencies`).

    Examples
    --------
    >>> round(angle_2d([1.0, 0.0], [0.0, -2.0]), 6), angle_2d([1, 0], [0, 0])
    (-1.570796, 0.0)
    """
    (ax, ay), (bx, by) = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(turn_angles(complex(ax, ay), complex(bx, by)))


def rotation_3d(a, b) -> tuple[np.ndarray, float]:
    """The CCD turn in 3D: a unit axis u and an angle α ∈ [0, π] that turn `a` onto `b`'s
    direction, u = a ∧ b / |a ∧ b| and α = atan2(|a ∧ b|, a · b).

    No turn (α = 0 about Oz) for a zero vector or parallel vectors; for opposite ones,
    α = π about an axis ⟂ a (:func:`ccd.geometry.any_perpendicular`). The answer to
    ``compute_rotation_3d`` (notebook 04), and the course's helper of
    :mod:`ccd.checks.dependencies`.

    Examples
    --------
    >>> rotation_3d([1.0, 0.0, 0.0], [0.0, 0.0, 5.0])
    (array([ 0., -1.,  0.]), 1.5707963267948966)
    >>> rotation_3d([1.0, 0.0, 0.0], [-2.0, 0.0, 0.0])
    (array([0., 0., 1.]), 3.141592653589793)
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    sizes = float(np.linalg.norm(a)), float(np.linalg.norm(b))
    if min(sizes) < ZERO_LENGTH:
        return np.eye(3)[2], 0.0  # no direction: nothing to align, any unit axis
    normal, dot = np.cross(a, b), float(a @ b)
    sine = float(np.linalg.norm(normal))
    if sine > COLLINEAR * sizes[0] * sizes[1]:
        return normal / sine, math.atan2(sine, dot)
    return any_perpendicular(a), 0.0 if dot > 0 else math.pi


# ------------------------------------------------ the notebooks' steps, in the contract's form
def ccd_step_2d(chain, target, joint: int) -> None:
    """The answer to ``ccd_step_2d`` (notebook 03): q_joint, …, q_1, q_0 each turned by
    :func:`rotate_joint_toward`. Tests and benchmarks use it as a right student's step.

    Examples
    --------
    >>> chain = Chain.straight([1.0, 1.0])
    >>> ccd_step_2d(chain, [1.0, 1.0], 1)
    >>> round(chain.distance_to([1.0, 1.0]), 12)
    0.0
    """
    for i in range(joint, -1, -1):
        rotate_joint_toward(chain, target, i)


def ccd_step_3d(chain, target, joint: int) -> None:
    """The answer to ``ccd_step_3d`` (notebook 04): the same sweep, in 3D.

    Examples
    --------
    >>> chain = Chain.straight([1.0, 1.0], dim=3)
    >>> ccd_step_3d(chain, [1.0, 0.0, 1.0], 1)
    >>> round(chain.distance_to([1.0, 0.0, 1.0]), 12)
    0.0
    """
    for i in range(joint, -1, -1):
        rotate_joint_toward(chain, target, i)


def ccd_step_2d_limited(chain, target, joint: int, lower, upper) -> None:
    """The answer to ``ccd_step_2d_limited`` (notebook 05): each q_i, from q_joint down to
    q_0, turned by clip(θ_i + α, lower[i], upper[i]) − θ_i, α from :func:`angle_2d`.

    Examples
    --------
    >>> chain = Chain.straight([1.0, 1.0])
    >>> ccd_step_2d_limited(chain, [0.0, 2.0], 1, [-0.5, -0.5], [0.5, 0.5])
    >>> np.round(chain.thetas, 12)  # both joints stopped at their upper limit
    array([0.5, 0.5])
    """
    target = np.asarray(target, dtype=float)
    for i in range(joint, -1, -1):
        pivot, theta = chain.joint(i), float(chain.thetas[i])
        alpha = angle_2d(chain.effector - pivot, target - pivot)
        chain.rotate_around(i, float(np.clip(theta + alpha, lower[i], upper[i]) - theta))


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
