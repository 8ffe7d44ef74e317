"""CCD for many targets at once: a 2D chain, numpy vectorised over the targets.

Each of the m chains is held as the complex numbers z_0 … z_n of its points (z = x + iy),
so the rotation of q_{i+1} … e by α about q_i is ``z[:, i+1:] = z_i + (z[:, i+1:] − z_i) e^{iα}``
for all m targets in one numpy operation. The work per sweep is the same as the
reference :func:`ccd.solvers.ccd.ccd_sweep`, and the results agree with it to 1e-9.
The turn at each joint is :func:`ccd.geometry.turn_angles`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import turn_angles
from ..messages import say
from ._inputs import as_count, as_lengths, as_order, as_start_thetas, as_targets, joint_order


@dataclass(frozen=True)
class BatchCCD:
    """k CCD sweeps for m targets.

    Attributes
    ----------
    thetas : numpy.ndarray
        Final relative angles θ_i, shape ``(m, n)``, each in (−π, π].
    effectors : numpy.ndarray
        Final effector positions p_e, shape ``(m, 2)``.
    distances : numpy.ndarray
        |p_e p_t| before the first sweep and after each one, shape ``(m, k + 1)``.
    sweeps : int
        k.
    order : str
        ``"effector_to_root"`` (q_{n−1} … q_0, the session's) or ``"root_to_effector"``.

    Examples
    --------
    >>> result = batch_ccd([1.0, 1.0], [0.0, 0.0], [[0.0, 2.0], [1.0, 1.0]], sweeps=3)
    >>> result.distances.shape, result.thetas.shape
    ((2, 4), (2, 2))
    """

    thetas: np.ndarray
    effectors: np.ndarray
    distances: np.ndarray
    sweeps: int
    order: str

    @property
    def final_distances(self) -> np.ndarray:
        """|p_e p_t| after the k sweeps, shape ``(m,)``.

        Examples
        --------
        >>> np.round(batch_ccd([1.0], [0.0], [[0.0, 1.0], [0.0, 3.0]], 1).final_distances, 12)
        array([0., 2.])
        """
        return self.distances[:, -1]

    def sweeps_to_reach(self, tolerance: float) -> np.ndarray:
        """The first sweep after which |p_e p_t| ≤ ε, per target (−1: not within k sweeps).

        0 means the start pose already reached the target.

        Examples
        --------
        >>> result = batch_ccd([1.0, 1.0], [0.0, 0.0], [[2.0, 0.0], [1.0, 1.0], [5.0, 0.0]], 2)
        >>> result.sweeps_to_reach(1e-6)
        array([ 0,  1, -1])
        """
        reached = self.distances <= tolerance
        return np.where(reached.any(axis=1), reached.argmax(axis=1), -1)


def batch_ccd(lengths, thetas, targets, sweeps: int,
              order: str = "effector_to_root") -> BatchCCD:
    """Run k CCD sweeps on m copies of a 2D chain, one copy per target p_t.

    Parameters
    ----------
    lengths : array_like
        The n bar lengths.
    thetas : array_like
        The start angles θ_i: one pose ``(n,)`` for all, or one per target ``(m, n)``.
    targets : array_like
        The m targets, shape ``(m, 2)``.
    sweeps : int
        k ≥ 0, the number of sweeps (no early stop: every target gets k sweeps).
    order : str
        ``"effector_to_root"`` (q_{n−1} … q_0) or ``"root_to_effector"`` (q_0 … q_{n−1}).

    Examples
    --------
    >>> result = batch_ccd([1.0, 1.0], [0.0, 0.0], [[1.0, 1.0], [0.5, 1.0]], sweeps=3)
    >>> np.round(result.thetas / np.pi, 4)
    array([[0.    , 0.5   ],
           [0.04  , 0.6248]])
    >>> np.round(result.distances, 4)
    array([[1.4142, 0.    , 0.    , 0.    ],
           [1.8028, 0.0666, 0.0205, 0.0064]])
    """
    lengths, order = as_lengths(lengths), as_order(order)
    sweeps = as_count(sweeps, "sweeps")
    points = as_targets(targets, 2)
    goals = points[:, 0] + 1j * points[:, 1]
    z = _points(lengths, as_start_thetas(thetas, lengths.size, goals.size))
    distances = np.empty((goals.size, sweeps + 1))
    distances[:, 0] = np.abs(z[:, -1] - goals)
    for k in range(1, sweeps + 1):
        for joint in joint_order(lengths.size, order):
            _rotate_toward(z, goals, joint)
        distances[:, k] = np.abs(z[:, -1] - goals)
    effectors = np.column_stack([z[:, -1].real, z[:, -1].imag])
    return BatchCCD(_relative_thetas(z), effectors, distances, sweeps, order)


def _points(lengths: np.ndarray, thetas: np.ndarray) -> np.ndarray:
    """z_0 … z_n of m poses: z_0 = 0, z_{i+1} = z_i + l_i e^{i(θ_0 + … + θ_i)}."""
    bars = lengths * np.exp(1j * np.cumsum(thetas, axis=1))
    return np.concatenate([np.zeros((thetas.shape[0], 1), complex), np.cumsum(bars, axis=1)],
                          axis=1)


def _rotate_toward(z: np.ndarray, goals: np.ndarray, joint: int) -> None:
    """One CCD rotation about q_joint for every target: turn a = p_e − p_i onto b = p_t − p_i."""
    pivot = z[:, joint]
    turn = np.exp(1j * turn_angles(z[:, -1] - pivot, goals - pivot))[:, None]
    z[:, joint + 1:] = pivot[:, None] + (z[:, joint + 1:] - pivot[:, None]) * turn


def _relative_thetas(z: np.ndarray) -> np.ndarray:
    """θ_i = arg(c_i / c_{i−1}) in (−π, π], with c_{−1} along Ox (as ``Chain.thetas``)."""
    bars = np.diff(z, axis=1)
    bars = bars / np.abs(bars)
    previous = np.concatenate([np.ones((z.shape[0], 1), complex), bars[:, :-1]], axis=1)
    angles = np.angle(bars / previous)
    return np.where(angles <= -np.pi, np.pi, angles)


@dataclass(frozen=True)
class DistanceMap:
    """|p_e p_t| after each of k CCD sweeps, for targets p_t on a grid of the plane.

    Attributes
    ----------
    xs, ys : numpy.ndarray
        The grid's coordinates, shapes ``(nx,)`` and ``(ny,)``.
    history : numpy.ndarray
        |p_e p_t| for the target (xs[j], ys[i]) before the first sweep and after each:
        shape ``(ny, nx, k + 1)`` (rows are y, as ``imshow`` expects).
    sweeps : int
        k.

    Examples
    --------
    >>> grid = distance_map([1.0, 1.0], [0.0, 0.0], [0.0, 1.0], [0.5, 1.0, 1.5], sweeps=4)
    >>> grid.distances.shape, grid.history.shape
    ((3, 2), (3, 2, 5))
    >>> grid.sweeps_to_reach(1e-3)
    array([[ 3, -1],
           [-1,  1],
           [-1, -1]])
    """

    xs: np.ndarray
    ys: np.ndarray
    history: np.ndarray
    sweeps: int

    @property
    def distances(self) -> np.ndarray:
        """The distance left after the k sweeps, shape ``(ny, nx)``.

        Examples
        --------
        >>> float(distance_map([1.0], [0.0], [0.0], [3.0], sweeps=2).distances[0, 0])
        2.0
        """
        return self.history[..., -1]

    def sweeps_to_reach(self, tolerance: float) -> np.ndarray:
        """Per grid point, the first sweep after which |p_e p_t| ≤ ε (−1: never), ``(ny, nx)``.

        Examples
        --------
        >>> distance_map([1.0], [0.0], [0.0, 1.0], [1.0], sweeps=2).sweeps_to_reach(1e-9)
        array([[ 1, -1]])
        """
        reached = self.history <= tolerance
        return np.where(reached.any(axis=-1), reached.argmax(axis=-1), -1)


def distance_map(lengths, thetas, xs, ys, sweeps: int,
                 order: str = "effector_to_root") -> DistanceMap:
    """k CCD sweeps from the start pose θ for every target of the grid xs × ys.

    One call of :func:`batch_ccd` on the ``nx · ny`` grid points. A target on the line
    of a straight start pose stays out of reach: there every rotation is 0 (a fixed point
    of CCD), the stall the map shows as a line.

    Examples
    --------
    >>> xs = ys = np.linspace(-2.5, 2.5, 5)
    >>> grid = distance_map([1.0, 1.0], [0.0, 0.0], xs, ys, sweeps=10)
    >>> np.round(grid.distances[2], 6) + 0.0
    array([2.5 , 1.25, 0.  , 0.75, 0.5 ])
    """
    xs, ys = _axis(xs, "xs"), _axis(ys, "ys")
    gx, gy = np.meshgrid(xs, ys)
    result = batch_ccd(lengths, thetas, np.column_stack([gx.ravel(), gy.ravel()]), sweeps, order)
    return DistanceMap(xs, ys, result.distances.reshape(ys.size, xs.size, -1), result.sweeps)


def _axis(values, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.ndim != 1 or array.size == 0 or not np.all(np.isfinite(array)):
        raise ValueError(say("model.solvers.grid_axis", name=name, shape=array.shape))
    return array
