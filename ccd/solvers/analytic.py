"""The two-bar chain solved exactly: the law of cosines, elbow up and elbow down.

For bars l_0, l_1 and a target p_t at distance d from the root, the elbow angle obeys
d² = l_0² + l_1² + 2 l_0 l_1 cos θ_1, so θ_1 = ± acos((d² − l_0² − l_1²) / (2 l_0 l_1)),
and θ_0 = atan2(y_t, x_t) − atan2(l_1 sin θ_1, l_0 + l_1 cos θ_1). The two signs are the
two poses of the session's Figure 6 that reach the same point. Reachable targets fill
the annulus |l_0 − l_1| ≤ d ≤ l_0 + l_1 (Figure 5's workspace).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import as_vector
from ..messages import say
from ._inputs import as_lengths

SLACK = 1e-12
"""Relative tolerance on the workspace's edges (a target on a circle of the edge counts)."""


@dataclass(frozen=True)
class TwoBarSolutions:
    """The two poses (θ_0, θ_1) of a two-bar chain that put p_e on p_t.

    ``elbow_up``: seen from the root towards p_t, the elbow q_1 lies on the left (the
    counter-clockwise side) and bar c_1 turns back clockwise, θ_1 ≤ 0. ``elbow_down`` is
    its mirror image about the line from the root to p_t, θ_1 ≥ 0. On the workspace's
    edges the two are the same pose.

    Examples
    --------
    >>> poses = two_bar_solutions([1.0, 1.0], [1.0, 1.0])
    >>> np.round(poses.elbow_up / np.pi, 12), np.round(poses.elbow_down / np.pi, 12)
    (array([ 0.5, -0.5]), array([0. , 0.5]))
    """

    elbow_up: np.ndarray
    elbow_down: np.ndarray


def two_bar_workspace(lengths) -> tuple[float, float]:
    """(|l_0 − l_1|, l_0 + l_1): the inner and outer radii of the reachable annulus.

    Examples
    --------
    >>> two_bar_workspace([1.0, 0.5])
    (0.5, 1.5)
    """
    lengths = _two_lengths(lengths)
    return float(abs(lengths[0] - lengths[1])), float(lengths.sum())


def two_bar_solutions(lengths, target) -> TwoBarSolutions:
    """Both analytic poses (θ_0, θ_1) reaching `target` with bars `lengths` (root at 0).

    Raises
    ------
    ValueError
        If p_t lies outside the workspace |l_0 − l_1| ≤ |p_t| ≤ l_0 + l_1.

    Examples
    --------
    >>> np.round(two_bar_solutions([1.0, 1.0], [2.0, 0.0]).elbow_up, 12) + 0.0
    array([0., 0.])
    >>> two_bar_solutions([1.0, 0.5], [0.0, 2.0])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: target [0.0, 2.0] is out of reach: ... the annulus 0.5 ≤ |p_t| ≤ 1.5 (its workspace)
    """
    lengths = _two_lengths(lengths)
    target = as_vector(target, 2, "target")
    (l0, l1), distance = lengths, float(np.hypot(*target))
    inner, outer = two_bar_workspace(lengths)
    if not inner * (1 - SLACK) <= distance <= outer * (1 + SLACK):
        raise ValueError(say("model.solvers.out_of_reach", target=target.tolist(),
                             distance=distance, lengths=lengths.tolist(), inner=inner,
                             outer=outer))
    elbow = np.arccos(np.clip((distance**2 - l0**2 - l1**2) / (2 * l0 * l1), -1.0, 1.0))
    return TwoBarSolutions(_pose(lengths, target, -elbow), _pose(lengths, target, elbow))


def _pose(lengths: np.ndarray, target: np.ndarray, elbow: float) -> np.ndarray:
    l0, l1 = lengths
    base = np.arctan2(target[1], target[0]) - np.arctan2(l1 * np.sin(elbow),
                                                         l0 + l1 * np.cos(elbow))
    base = np.angle(np.exp(1j * base))
    return np.array([np.pi if base <= -np.pi else base, elbow])


def _two_lengths(lengths) -> np.ndarray:
    lengths = as_lengths(lengths)
    if lengths.size != 2:
        raise ValueError(say("model.solvers.two_bars", count=lengths.size))
    return lengths
