"""Notebook 05's numbers: the student's CCD, sweep after sweep, next to the package's solvers.

Every call of the student's step goes through :func:`ccd.sandbox.call_student`, on a chain
of our own; a step that is not written yet, raises, runs too long or breaks the chain ends
the run with a sentence saying so (``problem``), never a traceback. The rivals are the
package's FABRIK and damped least squares (:mod:`ccd.solvers`), and the batch CCD.

Examples
--------
>>> def ccd_step_2d(chain, target, joint):
...     raise NotImplementedError()
>>> student_sweeps(ccd_step_2d, [1.0, 1.0], (1.0, 1.0), 5).problem
'ccd_step_2d is not implemented yet: write it in its cell, run the cell, then try again.'
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from . import time_policy
from .chain import Chain
from .geometry import as_vector, nearest_within
from .messages import say
from .sandbox import call_student
from .solvers import batch_ccd, solve_dls, solve_fabrik
from .soundness import chain_problem

FLOOR = 1e-16
"""Distances are drawn on a log scale: 0 is drawn at this floor."""


@dataclass(frozen=True)
class Sweeps:
    """|p_e p_t| before the first sweep and after each one, and the final pose.

    `problem` is "" when every sweep ran, else why the run stopped (then `distances`
    holds the sweeps done before it).
    """

    distances: np.ndarray
    points: np.ndarray
    problem: str = ""

    @property
    def ok(self) -> bool:
        """True when every sweep asked for ran."""
        return not self.problem


def start_chain(lengths, thetas=None) -> Chain:
    """The chain a run starts from: straight along Ox, or posed at `thetas`.

    Examples
    --------
    >>> start_chain([1.0, 1.0]).effector
    array([2., 0.])
    """
    lengths = np.asarray(lengths, dtype=float)
    return Chain.from_angles(lengths, np.zeros(lengths.size) if thetas is None else thetas)


def student_sweeps(step: Callable, lengths, target, sweeps: int, thetas=None,
                   extra: tuple = ()) -> Sweeps:
    """Call the student's ``step(chain, target, n − 1, *extra)`` `sweeps` times.

    Examples
    --------
    >>> def ccd_step_2d(chain, target, joint):
    ...     pass
    >>> student_sweeps(ccd_step_2d, [1.0], (0.0, 2.0), 2).distances
    array([2.23606798, 2.23606798, 2.23606798])
    """
    chain, target = start_chain(lengths, thetas), as_vector(target, 2, "target")
    lengths, distances = chain.lengths, [chain.distance_to(target)]
    for _ in range(sweeps):
        outcome = call_student(step, chain, target.copy(), chain.n_joints - 1, *extra,
                               limit=time_policy.BEYOND_STEP)
        problem = outcome.error.summary if outcome.error else _broken(chain, lengths)
        if problem:
            return Sweeps(np.array(distances), start_chain(lengths, thetas).points, problem)
        distances.append(chain.distance_to(target))
    return Sweeps(np.array(distances), np.array(chain.points))


def _broken(chain: Chain, lengths: np.ndarray) -> str:
    """Why the step left `chain` (rooted at the origin) unsound, or ""."""
    problem = chain_problem(chain, lengths, np.zeros(2))
    return say("figures.beyond.broken", problem=problem) if problem else ""


@dataclass(frozen=True)
class Agreement:
    """The student's effectors and the batch solver's, after the same sweeps."""

    targets: np.ndarray
    student: np.ndarray
    batch: np.ndarray
    problem: str = ""

    @property
    def largest_gap(self) -> float:
        """max |p_e(student) − p_e(batch)| over the targets (inf if a run failed)."""
        if self.problem:
            return float("inf")
        return float(np.max(np.linalg.norm(self.student - self.batch, axis=1)))


def agreement(step: Callable, lengths, targets, sweeps: int) -> Agreement:
    """Run the student's step and :func:`~ccd.solvers.batch_ccd` on the same targets.

    Examples
    --------
    >>> def ccd_step_2d(chain, target, joint):
    ...     pass
    >>> agreement(ccd_step_2d, [1.0], [[0.0, 1.0]], 1).largest_gap > 1
    True
    """
    targets = np.asarray(targets, dtype=float)
    batch = batch_ccd(lengths, np.zeros(len(lengths)), targets, sweeps)
    student = []
    for target in targets:
        run = student_sweeps(step, lengths, target, sweeps)
        if not run.ok:
            return Agreement(targets, np.empty((0, 2)), batch.effectors, run.problem)
        student.append(run.points[-1])
    return Agreement(targets, np.array(student), batch.effectors)


def rival_distances(lengths, target, iterations: int) -> dict[str, np.ndarray]:
    """|p_e p_t| per iteration of FABRIK and of damped least squares, from the straight chain.

    Examples
    --------
    >>> curves = rival_distances([1.0, 1.0], (0.0, 1.5), 5)
    >>> sorted(curves), bool(curves["fabrik"][-1] < 1e-6), bool(curves["dls"][-1] < 2.5)
    (['dls', 'fabrik'], True, True)
    """
    chain = start_chain(lengths)
    fabrik = solve_fabrik(chain, target, tolerance=FLOOR, max_iterations=iterations, stall=0.0)
    dls = solve_dls(chain, target, tolerance=FLOOR, max_iterations=iterations, stall=0.0)
    return {"fabrik": np.array(fabrik.distances), "dls": np.array(dls.distances)}


def rival_poses(lengths, target, iterations: int) -> dict[str, np.ndarray]:
    """The points of FABRIK's and of damped least squares' pose after `iterations`.

    Examples
    --------
    >>> rival_poses([1.0, 1.0], (0.0, 1.5), 30)["fabrik"][-1].round(6) + 0.0
    array([0. , 1.5])
    """
    chain = start_chain(lengths)
    return {"fabrik": np.array(solve_fabrik(chain, target, tolerance=FLOOR, stall=0.0,
                                            max_iterations=iterations).points),
            "dls": np.array(solve_dls(chain, target, tolerance=FLOOR, stall=0.0,
                                      max_iterations=iterations).points)}


# ---------------------------------------------------------------- joint limits
@dataclass(frozen=True)
class OneBarLimits:
    """One bar of length 1 at θ, its target on the circle in the direction θ + α, limits
    [lower, upper]: where each rule leaves θ, and |p_e p_t| then."""

    theta: float
    alpha: float
    lower: float
    upper: float
    clipped: float
    clipped_distance: float
    nearest: float
    nearest_distance: float


def one_bar_limits(theta: float = 0.0, alpha: float = -3.0, lower: float = -0.1,
                   upper: float = 3.0) -> OneBarLimits:
    """The simplest rule (clip) against the nearest reachable angle, on one bar.

    Examples
    --------
    >>> found = one_bar_limits()
    >>> found.clipped, round(found.clipped_distance, 2)
    (-0.1, 1.99)
    >>> found.nearest, round(found.nearest_distance, 2)
    (3.0, 0.28)
    """
    goal = theta + alpha
    clipped = float(np.clip(goal, lower, upper))
    nearest = nearest_within(goal, lower, upper)
    def gap(angle: float) -> float:
        return float(2 * abs(math.sin((angle - goal) / 2)))
    return OneBarLimits(theta, alpha, lower, upper, clipped, gap(clipped), float(nearest),
                        gap(nearest))
