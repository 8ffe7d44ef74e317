"""The live scene of the joint-limits exercise (notebook 05): the student's
``ccd_step_2d_limited`` chasing the target, each joint's limits drawn as an arc.

The scene is :class:`~ccd.scenes.ChainScene2D` (keys, sliders, Play / Step / Reset, the
guard) whose frame calls ``step(chain, target, n − 1, lower, upper)``, with copies of the
limits. After each frame it also checks what the exercise promises: every θ_i within
[lower[i], upper[i]]; a step that lets a joint leave its limits pauses the scene, saying so.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..chain import Chain
from ..messages import say
from ..sandbox import StudentError
from .base import function_name, scene_error
from .chain_scenes import ChainScene2D

SLACK = 1e-6
"""How far past a limit θ_i may be (rounding)."""


def as_limits(lower, upper, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The limits as two arrays of n angles, −π < lower[i] ≤ upper[i] < π.

    Examples
    --------
    >>> as_limits([-1, -1], [1, 0.5], 2)[1]
    array([1. , 0.5])
    >>> as_limits([1.0], [0.0], 1)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: the limits must be n = 1 angles each, with -π < lower[i] ≤ upper[i] < π ...
    """
    low, high = (np.array(v, dtype=float).reshape(-1) for v in (lower, upper))
    if (low.size != n or high.size != n or not np.all(np.isfinite(low) & np.isfinite(high))
            or np.any(low <= -np.pi) or np.any(high >= np.pi) or np.any(low > high)):
        raise ValueError(say("scenes.limits.bad", n=n, lower=low.tolist(), upper=high.tolist()))
    return low, high


class LimitsScene2D(ChainScene2D):
    """The student's ``ccd_step_2d_limited`` live, the limits drawn as arcs at the joints.

    The chain starts straight along Ox, so every θ_i starts at 0: the limits must allow
    it (lower[i] ≤ 0 ≤ upper[i]).

    Examples
    --------
    >>> def ccd_step_2d_limited(chain, target, joint, lower, upper):
    ...     chain.rotate_around(joint, 1.0)
    >>> scene = LimitsScene2D(ccd_step_2d_limited, (1.0, 1.0), [-0.5, -0.5], [0.5, 0.5],
    ...                       play=False)
    >>> scene.step() > 0, scene.banner.split(". ")[0]
    (True, 'ccd_step_2d_limited let θ_1 = 1 leave its limits [-0.5, 0.5]')
    """

    kind = "limits"
    offline_name_key = "scenes.offline.limits"

    def __init__(self, step: Callable, lengths=(1.0, 0.8, 0.6, 0.4), lower=None, upper=None,
                 target=(1.2, 1.0), play: bool = True) -> None:
        n = Chain.straight(lengths).n_joints
        lower = np.full(n, -np.pi / 3) if lower is None else lower
        upper = np.full(n, np.pi / 3) if upper is None else upper
        self.lower, self.upper = as_limits(lower, upper, n)
        if np.any(self.lower > 0) or np.any(self.upper < 0):
            raise ValueError(say("scenes.limits.not_zero", lower=self.lower.tolist(),
                                 upper=self.upper.tolist()))
        super().__init__(step, lengths, target, play)

    def _step_args(self) -> tuple:
        """(target, joint, lower, upper): the limits given to the step, as copies."""
        return (*super()._step_args(), self.lower.copy(), self.upper.copy())

    def _problem(self, chain: Chain) -> StudentError | None:
        return self._outside(chain)

    def _outside(self, chain: Chain) -> StudentError | None:
        thetas = chain.thetas
        outside = np.flatnonzero((thetas < self.lower - SLACK) | (thetas > self.upper + SLACK))
        if outside.size == 0:
            return None
        i = int(outside[0])
        return scene_error(self._step, "broken_chain",
                           say("scenes.limits.outside", function=function_name(self._step),
                               joint=i, theta=float(thetas[i]), lower=float(self.lower[i]),
                               upper=float(self.upper[i])))

    def _config(self) -> dict:
        return dict(super()._config(), limits=np.column_stack([self.lower, self.upper]).tolist())
