"""What a solve returns: one small frozen dataclass for every solver of the package."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..chain import Chain

REASONS = ("reached", "stalled", "max_iterations")


@dataclass(frozen=True)
class IKSolution:
    """The outcome of one solve: the final pose, whether it reached p_t, and how.

    Attributes
    ----------
    solver : str
        ``"ccd"``, ``"fabrik"`` or ``"dls"``.
    points : numpy.ndarray
        The final n + 1 points q_0 … q_{n−1}, e, shape ``(n + 1, d)`` (read-only).
    thetas : numpy.ndarray or None
        The final relative angles θ_0 … θ_{n−1} of a 2D chain (None in 3D).
    success : bool
        True when the final distance |p_e p_t| is at most `tolerance` (ε).
    iterations : int
        Iterations done (a CCD sweep, a FABRIK iteration, a DLS step each count one).
    distances : numpy.ndarray
        |p_e p_t| before the first iteration, then after each: ``iterations + 1`` values.
    reason : str
        Why the solve stopped: ``"reached"`` (|p_e p_t| ≤ ε), ``"stalled"`` (an
        iteration changed the distance by less than the stall threshold, e.g. on an
        unreachable target) or ``"max_iterations"``.
    tolerance : float
        ε, the distance under which the target counts as reached.

    Examples
    --------
    >>> solution = IKSolution.of("ccd", Chain.straight([1.0, 1.0]), [0.0], "reached", 1e-3)
    >>> solution.success, solution.iterations, solution.distance
    (True, 0, 0.0)
    """

    solver: str
    points: np.ndarray
    thetas: np.ndarray | None
    success: bool
    iterations: int
    distances: np.ndarray
    reason: str
    tolerance: float

    @classmethod
    def of(cls, solver: str, chain: Chain, distances, reason: str,
           tolerance: float) -> IKSolution:
        """The solution read from the final `chain` and the distance history.

        Examples
        --------
        >>> IKSolution.of("dls", Chain.straight([1.0]), [2.0, 1.0], "stalled", 1e-3).iterations
        1
        """
        distances = _frozen(np.asarray(distances, dtype=float))
        thetas = _frozen(chain.thetas) if chain.dim == 2 else None
        return cls(solver, _frozen(np.array(chain.points)), thetas,
                   bool(distances[-1] <= tolerance), distances.size - 1, distances, reason,
                   tolerance)

    @property
    def distance(self) -> float:
        """|p_e p_t| at the end of the solve.

        Examples
        --------
        >>> IKSolution.of("ccd", Chain.straight([1.0]), [3.0, 0.5], "stalled", 1e-3).distance
        0.5
        """
        return float(self.distances[-1])

    def chain(self) -> Chain:
        """A new chain posed at the solution's points.

        Examples
        --------
        >>> IKSolution.of("ccd", Chain.straight([2.0]), [1.0], "stalled", 1e-3).chain().effector
        array([2., 0.])
        """
        return Chain.from_points(self.points)


def iterate(step: Callable[[], float], start: float, tolerance: float, max_iterations: int,
            stall: float) -> tuple[list[float], str]:
    """Call `step` (which returns the new distance |p_e p_t|) until the solve stops.

    Stops when |p_e p_t| ≤ ε ("reached"), when one step changed it by at most `stall`
    ("stalled") or after `max_iterations` steps ("max_iterations").

    Examples
    --------
    >>> distances = iter([0.5, 0.25, 0.125])
    >>> iterate(lambda: next(distances), 1.0, 0.2, 10, 1e-12)
    ([1.0, 0.5, 0.25, 0.125], 'reached')
    """
    history = [float(start)]
    while history[-1] > tolerance:
        if len(history) > max_iterations:
            return history, "max_iterations"
        history.append(float(step()))
        if abs(history[-2] - history[-1]) <= stall and history[-1] > tolerance:
            return history, "stalled"
    return history, "reached"


def _frozen(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.flags.writeable = False
    return array
