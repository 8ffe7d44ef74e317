"""Damped least squares (the Jacobian method with damping λ) for a 2D chain.

The effector p_e(θ) = Σ_i l_i (cos φ_i, sin φ_i), with φ_i = θ_0 + … + θ_i, has the
Jacobian J = ∂p_e/∂θ of shape (2, n) whose column i is ẑ ∧ (p_e − p_i) =
(−(y_e − y_i), x_e − x_i): turning θ_i turns everything after q_i about q_i. One step
moves the angles by Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ e, with e = p_t − p_e clamped to a length of
at most `max_error` (Σ l_i / 5 unless given), so that a far target does not give one huge
linearised step: without the clamp, on a target out of reach the chain swings about a
bent pose instead of stretching towards p_t. λ > 0 keeps the step finite where J loses
rank. A straight chain with p_t on its own line does not move at all (e is then
perpendicular to every column of J): the singular pose of the Jacobian methods.
"""

from __future__ import annotations

import numpy as np

from ..chain import Chain
from ..geometry import as_vector
from ..messages import say
from ._inputs import as_count, as_positive, as_stall
from .result import IKSolution, iterate

DAMPING = 0.5
"""λ of the course's examples: steady steps for chains of bars about 1 long."""


def effector_jacobian(lengths, thetas) -> np.ndarray:
    """J = ∂p_e / ∂θ, shape ``(2, n)``: column i is ẑ ∧ (p_e − p_i).

    Examples
    --------
    >>> effector_jacobian([1.0, 1.0], [0.0, 0.0])
    array([[0., 0.],
           [2., 1.]])
    """
    return _jacobian(Chain.from_angles(lengths, thetas).points)


def dls_update(lengths, thetas, target, damping: float = DAMPING,
               max_error: float | None = None) -> np.ndarray:
    """The angles after one damped-least-squares step: θ + Jᵀ (J Jᵀ + λ² I)⁻¹ e.

    e = p_t − p_e, scaled down to length `max_error` when longer (default: Σ l_i / 5).

    Examples
    --------
    >>> new = dls_update([1.0, 1.0], [0.0, np.pi / 2], [1.0, 1.2], damping=0.1)
    >>> np.round(new, 4)
    array([0.1961, 1.3766])
    """
    chain = Chain.from_angles(lengths, thetas)
    target, damping, limit = _settings(chain, target, damping, max_error)
    return np.asarray(thetas, dtype=float) + _change(chain.points, target, damping, limit)


def dls_step(chain: Chain, target, damping: float = DAMPING,
             max_error: float | None = None) -> float:
    """Move a 2D `chain` by one damped-least-squares step; returns |p_e p_t| after it.

    Rotating about q_i by Δθ_i changes θ_i alone, so the step is n calls of
    ``chain.rotate_around(i, Δθ_i)``; a live scene can call this once per frame.

    Examples
    --------
    >>> chain = Chain.from_angles([1.0, 1.0], [0.0, np.pi / 2])
    >>> round(dls_step(chain, [1.0, 1.2], damping=0.1), 4)
    0.0217
    """
    return _move(chain, *_settings(chain, target, damping, max_error))


def solve_dls(chain: Chain, target, *, damping: float = DAMPING, max_error: float | None = None,
              tolerance: float = 1e-3, max_iterations: int = 200,
              stall: float = 1e-12) -> IKSolution:
    """Damped-least-squares steps on a copy of a 2D `chain` until |p_e p_t| ≤ ε (or stop).

    Examples
    --------
    >>> solution = solve_dls(Chain.straight([1.0, 1.0, 1.0]), [1.0, 1.5])
    >>> solution.success, solution.reason
    (True, 'reached')
    """
    target, damping, limit = _settings(chain, target, damping, max_error)
    tolerance = as_positive(tolerance, "tolerance")
    max_iterations = as_count(max_iterations, "max_iterations")
    stall, work = as_stall(stall), chain.copy()
    history, reason = iterate(lambda: _move(work, target, damping, limit),
                              work.distance_to(target), tolerance, max_iterations, stall)
    return IKSolution.of("dls", work, history, reason, tolerance)


def _settings(chain: Chain, target, damping, max_error) -> tuple[np.ndarray, float, float]:
    """The validated p_t, λ and clamp length (Σ l_i / 5 when `max_error` is None)."""
    if chain.dim != 2:
        raise ValueError(say("model.solvers.dls_2d"))
    limit = chain.reach / 5 if max_error is None else as_positive(max_error, "max_error")
    return as_vector(target, 2, "target"), as_positive(damping, "damping"), limit


def _jacobian(points: np.ndarray) -> np.ndarray:
    arms = points[-1] - points[:-1]
    return np.vstack([-arms[:, 1], arms[:, 0]]) + 0.0


def _change(points: np.ndarray, target: np.ndarray, damping: float, limit: float) -> np.ndarray:
    """Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ e, with e = p_t − p_e clamped to length `limit`."""
    error = target - points[-1]
    norm = float(np.linalg.norm(error))
    if norm > limit:
        error *= limit / norm
    jacobian = _jacobian(points)
    return jacobian.T @ np.linalg.solve(jacobian @ jacobian.T + damping**2 * np.eye(2), error)


def _move(chain: Chain, target: np.ndarray, damping: float, limit: float) -> float:
    for i, angle in enumerate(_change(chain.points, target, damping, limit).tolist()):
        chain.rotate_around(i, angle)
    return float(np.linalg.norm(target - chain.effector))
