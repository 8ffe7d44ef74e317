"""The panel of notebook 02: one slider per θ_i, the chain drawn by the student's
own ``forward_kinematics_2d(lengths, thetas)``, checked by :mod:`ccd.scenes.returns`.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import ipywidgets
import numpy as np

from .. import time_policy
from ..chain import Chain
from ..messages import say
from ..sandbox import call_student
from .base import Scene, checked, guarded, latest_definition, scene_error, widened
from .returns import as_points, bar_length_problem
from .still import chain_picture

WIDTH = 560
"""The canvas's width in pixels; each slider θ_i under it is as wide."""


class TeachPanel(Scene):
    """Sliders θ_0 … θ_{n−1} and the chain drawn by `forward_kinematics_2d`.

    Parameters
    ----------
    forward_kinematics_2d : callable
        ``forward_kinematics_2d(lengths, thetas) -> (n + 1, 2) array``.
    lengths : sequence of float
        The n bar lengths.
    thetas : sequence of float, optional
        The starting angles (radians, in [−π, π]); all 0 by default.

    Examples
    --------
    >>> def fk(lengths, thetas):
    ...     angles = np.cumsum(thetas)
    ...     steps = np.c_[np.cos(angles), np.sin(angles)] * np.asarray(lengths)[:, None]
    ...     return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])
    >>> panel = TeachPanel(fk, [1.0, 1.0], thetas=[0.0, np.pi / 2])
    >>> np.round(panel.effector, 12)
    array([1., 1.])
    """

    offline_name_key = "scenes.offline.teach"

    def __init__(self, forward_kinematics_2d: Callable, lengths, thetas=None) -> None:
        self._function = forward_kinematics_2d
        straight = Chain.straight(lengths)
        self._lengths = straight.lengths
        self._thetas = self._as_thetas(np.zeros(len(self._lengths)) if thetas is None else thetas)
        self._points: np.ndarray | None = None
        reach = straight.reach
        config = {"width": WIDTH, "height": 480, "extent": reach + 0.3, "reach": reach}
        super().__init__("teach", config, self._controls())
        self._redraw()

    @property
    def thetas(self) -> np.ndarray:
        """θ_0 … θ_{n−1} (radians; assign to move the sliders)."""
        return self._thetas.copy()

    @thetas.setter
    def thetas(self, value) -> None:
        self._thetas = self._as_thetas(value)
        for slider, theta in zip(self._sliders, self._thetas, strict=True):
            slider.value = float(theta)
        self._redraw()

    @property
    def points(self) -> np.ndarray | None:
        """q_0 … e as returned by the student's function (None when unusable)."""
        return None if self._points is None else self._points.copy()

    @property
    def effector(self) -> np.ndarray | None:
        """e, the last point (None when the function's output is unusable)."""
        return None if self._points is None else self._points[-1].copy()

    @property
    def sliders(self) -> list[ipywidgets.FloatSlider]:
        """The sliders θ_0 … θ_{n−1}."""
        return list(self._sliders)

    def _as_thetas(self, value) -> np.ndarray:
        thetas = np.asarray(value, dtype=float)
        n = len(self._lengths)
        if thetas.shape != (n,) or not np.all(np.isfinite(thetas)):
            raise ValueError(say("scenes.teach.thetas", n=n, last=n - 1, got=repr(value)))
        if np.any(np.abs(thetas) > math.pi + 1e-12):
            raise ValueError(say("scenes.teach.range", got=thetas.tolist()))
        return thetas

    def _run(self) -> None:
        self._function = latest_definition(self._function)
        outcome = call_student(self._function, self._lengths.copy(), self._thetas.copy(),
                               limit=time_policy.PANEL_CALL)
        self._points, self.error = checked(
            outcome, lambda value, name: as_points(value, self._lengths, name), self._function)
        wrong = "" if self._points is None else bar_length_problem(self._points, self._lengths)
        if wrong:
            self.error = scene_error(self._function, "wrong_length", wrong)

    def _redraw(self) -> None:
        self._run()
        effector = None if self._points is None else self._points[-1]
        self._draw({"points": [] if self._points is None else self._points.tolist(),
                    "target": None, "frame": 0, "distance": 0.0, "playing": False,
                    "lines": self._readout_lines(effector)})

    def offline_picture(self) -> bytes | None:
        """The chain the student's function drew last, as a PNG (None when it drew none):
        what a static rendering of the notebook shows (:mod:`ccd.scenes.still`)."""
        return None if self._points is None else chain_picture(self._points)

    def _readout_lines(self, effector) -> list[str]:
        lines = [f"θ_{i} = {_unsigned_zero(t, 2):+.2f} rad "
                 f"({_unsigned_zero(math.degrees(t), 0):+.0f}°)"
                 for i, t in enumerate(self._thetas)]
        if effector is not None:
            x, y = (_unsigned_zero(v, 3) for v in effector)
            lines.append(f"e = ({x:.3f}, {y:.3f})")
        return lines

    def _controls(self) -> list:
        self._sliders = []
        for i, theta in enumerate(self._thetas):
            slider = widened(ipywidgets.FloatSlider(
                value=float(theta), min=-math.pi, max=math.pi, step=0.01,
                description=f"θ_{i}", readout_format=".2f", continuous_update=True),
                WIDTH, "40px")
            slider.observe(self._on_slider, names="value")
            self._sliders.append(slider)
        return self._sliders

    @guarded
    def _on_slider(self, change) -> None:
        thetas = self._thetas.copy()
        thetas[self._sliders.index(change["owner"])] = change["new"]
        self._thetas = thetas
        self._redraw()


def _unsigned_zero(value: float, digits: int) -> float:
    """`value` rounded to `digits`, a negative zero made 0 (so it never reads "-0.00").

    Examples
    --------
    >>> f"{_unsigned_zero(-0.001, 2):+.2f}", f"{_unsigned_zero(-0.3, 0):+.0f}"
    ('+0.00', '+0')
    """
    return round(float(value), digits) + 0.0
