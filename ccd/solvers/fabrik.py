"""FABRIK, Forward And Backward Reaching Inverse Kinematics (Aristidou & Lasenby, 2011).

An iteration works on the points p_0 … p_n, not on angles: the *backward* pass puts
p_n on p_t and walks to the root, placing each p_i on the segment towards p_{i+1} at
the bar's length l_i; the *forward* pass puts p_0 back on the root and walks out the same
way. Every bar keeps its length exactly and the root stays where it is. A target out of
reach (|p_t − p_0| > Σ l_i) gets the chain stretched straight towards it.
"""

from __future__ import annotations

import math

import numpy as np

from ..chain import Chain
from ..geometry import as_vector, direction
from ..messages import say
from ._inputs import as_count, as_lengths, as_points, as_positive, as_stall
from .result import IKSolution, iterate


def fabrik_iteration(points, lengths, target) -> np.ndarray:
    """One FABRIK iteration (backward then forward pass), as new points ``(n + 1, d)``.

    With p_0 the root, each pass places p_i = p_j + l · (p_i − p_j) / |p_i − p_j| from
    its neighbour p_j already placed. When |p_t − p_0| > Σ l_i the chain is stretched:
    p_{i+1} = p_i + l_i · (p_t − p_0) / |p_t − p_0|.

    Examples
    --------
    >>> np.round(fabrik_iteration([[0, 0], [1, 0], [2, 0]], [1.0, 1.0], [0.0, 3.0]), 12)
    array([[0., 0.],
           [0., 1.],
           [0., 2.]])
    >>> moved = fabrik_iteration([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [1.0, 1.0], [1, 1, 0])
    >>> np.round(np.linalg.norm(np.diff(moved, axis=0), axis=1), 12)
    array([1., 1.])
    """
    points, lengths = _as_pose(points, lengths)
    return _iteration(points, lengths, as_vector(target, points.shape[1], "target"))


def _iteration(points: np.ndarray, lengths: np.ndarray, target: np.ndarray) -> np.ndarray:
    """:func:`fabrik_iteration` on validated inputs (`points` is overwritten)."""
    root, reach = points[0].copy(), lengths.sum()
    if np.linalg.norm(target - root) > reach:
        direction = _unit(target - root, points[-1] - root)
        return root + np.concatenate([[0.0], np.cumsum(lengths)])[:, None] * direction
    points[-1] = target
    for i in range(lengths.size - 1, -1, -1):
        points[i] = _place(points[i + 1], points[i], lengths[i])
    points[0] = root
    for i in range(lengths.size):
        points[i + 1] = _place(points[i], points[i + 1], lengths[i])
    return points


def fabrik_step(chain: Chain, target) -> float:
    """Move a 2D `chain` by one FABRIK iteration; returns |p_e p_t| after it.

    The new pose θ'_i is reached by turning each joint q_i by θ'_i − θ_i
    (``chain.rotate_around``, which changes θ_i alone), so a live scene can call this once
    per frame on its chain. In 3D, :func:`fabrik_iteration` moves the points.

    Examples
    --------
    >>> chain = Chain.straight([1.0, 1.0])
    >>> fabrik_step(chain, [0.0, 3.0])
    1.0
    >>> np.round(chain.effector, 12)
    array([0., 2.])
    """
    if chain.dim != 2:
        raise ValueError(say("model.solvers.fabrik_2d"))
    target = as_vector(target, 2, "target")
    pose = Chain.from_points(_iteration(np.array(chain.points), chain.lengths, target))
    for i, change in enumerate((pose.thetas - chain.thetas).tolist()):
        chain.rotate_around(i, math.remainder(change, 2 * math.pi))
    return float(np.linalg.norm(target - chain.effector))


def solve_fabrik(chain: Chain, target, *, tolerance: float = 1e-3, max_iterations: int = 100,
                 stall: float = 1e-12) -> IKSolution:
    """FABRIK iterations from the pose of `chain` (2D or 3D, which does not move) until
    |p_e p_t| ≤ ε, a stall or the limit.

    Examples
    --------
    >>> solution = solve_fabrik(Chain.straight([1.0, 1.0, 1.0], dim=3), [1.0, 1.0, 1.0])
    >>> solution.success, solution.reason, solution.thetas is None
    (True, 'reached', True)
    >>> solve_fabrik(Chain.straight([1.0, 1.0]), [0.0, 5.0]).reason
    'stalled'
    """
    target = as_vector(target, chain.dim, "target")
    tolerance = as_positive(tolerance, "tolerance")
    max_iterations = as_count(max_iterations, "max_iterations")
    stall, lengths, pose = as_stall(stall), chain.lengths, [np.array(chain.points)]

    def step() -> float:
        pose[0] = _iteration(pose[0], lengths, target)
        return float(np.linalg.norm(target - pose[0][-1]))

    history, reason = iterate(step, chain.distance_to(target), tolerance, max_iterations, stall)
    return IKSolution.of("fabrik", Chain.from_points(pose[0]), history, reason, tolerance)


def _place(anchor: np.ndarray, point: np.ndarray, length: float) -> np.ndarray:
    """The point at `length` from `anchor` on the half-line towards `point`."""
    return anchor + length * _unit(point - anchor, None)


def _unit(vector: np.ndarray, fallback: np.ndarray | None) -> np.ndarray:
    """`vector`'s direction, else `fallback`'s, else Ox (both are the zero vector)."""
    for candidate in (vector, fallback):
        found = None if candidate is None else direction(candidate)
        if found is not None:
            return found
    return np.eye(vector.size)[0]


def _as_pose(points, lengths) -> tuple[np.ndarray, np.ndarray]:
    lengths = as_lengths(lengths)
    return as_points(points, lengths.size), lengths
