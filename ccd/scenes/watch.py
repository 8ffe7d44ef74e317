"""The watch of notebook 01 (the practical session, §1.1): the minute hand is a chain
of one bar.

The student's ``clock_forward(θ)`` places the tip e of the minute hand; the
student's ``clock_inverse(x, y)`` finds θ to set the watch to a given time. Which
time the watch reads is the watch model's, :mod:`ccd.watch` (θ = 0 reads 2:15,
Figure 1; θ = −π/2 reads 2:30, Figure 2).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import ipywidgets
import numpy as np

from .. import time_policy
from ..messages import say
from ..sandbox import call_student
from ..watch import (
    THETA_MAX,
    THETA_MIN,
    WatchTime,
    hour_hand_tip,
    minute_hand_tip,
    watch_time,
)
from .base import Scene, checked, guarded, latest_definition, widened
from .returns import as_theta, as_tip

SLIDER_STEP = 0.01
"""The θ slider moves by 0.01 rad from −6.28 to 6.28: 0 is on its grid."""
SLIDER_WIDTH = 640
"""The θ slider's width in pixels: its track, about 540 px for 4π, makes a pixel about
0.023 rad, a quarter of a minute on the watch (the arrow keys on it step by 0.01)."""


class WatchScene(Scene):
    """The watch: a θ slider moves the minute hand through the student's `clock_forward`.

    Parameters
    ----------
    clock_forward : callable
        f(θ) = (cos θ, sin θ), the tip of the minute hand.
    clock_inverse : callable, optional
        f⁻¹(x, y) = acos(x)·sgn(y); with it (only) the scene shows the "Set the watch" row.

    Examples
    --------
    >>> watch = WatchScene(lambda theta: np.array([np.cos(theta), np.sin(theta)]))
    >>> watch.theta = -np.pi / 2
    >>> str(watch.reading), np.round(watch.tip, 12)
    ('2:30', array([ 0., -1.]))
    """

    offline_name_key = "scenes.offline.watch"

    def __init__(self, clock_forward: Callable, clock_inverse: Callable | None = None) -> None:
        self._forward = clock_forward
        self._inverse = clock_inverse
        self._theta = 0.0
        self._tip: np.ndarray | None = None
        self._said = ""
        super().__init__("watch", {"width": 460, "height": 460}, self._controls())
        if clock_inverse is None:  # no set row: the hint speaks of the slider only
            self.canvas.config = {**self.canvas.config,
                                  "texts": {"hint": say("scenes.hint.watch_slider")}}
        self._redraw()

    @property
    def theta(self) -> float:
        """θ, the angle of the minute hand (radians, in [−2π, 2π))."""
        return self._theta

    @theta.setter
    def theta(self, value: float) -> None:
        value = float(value)
        if not THETA_MIN <= value < THETA_MAX:
            raise ValueError(say("scenes.watch.theta_range", got=repr(value)))
        self._theta = value
        self._slider.value = value
        self.error, self._said = None, ""
        self._redraw()

    @property
    def slider(self) -> ipywidgets.FloatSlider:
        """The θ slider."""
        return self._slider

    @property
    def message(self) -> str:
        """What the watch said after "Set the watch" ("" when nothing)."""
        return self._said

    @property
    def reading(self) -> WatchTime:
        """The time the watch reads at θ."""
        return watch_time(self._theta)

    @property
    def tip(self) -> np.ndarray | None:
        """e, the tip of the minute hand as placed by `clock_forward` (None on error)."""
        return None if self._tip is None else self._tip.copy()

    def set_time(self, hours: int, minutes: int) -> float | None:
        """Set the watch to `hours`h`minutes` with the student's `clock_inverse`.

        Returns the θ it gave (None if it failed; the banner says why).
        """
        wanted = WatchTime(int(hours), int(minutes))
        if not (1 <= wanted.hours <= 12 and 0 <= wanted.minutes <= 59):
            raise ValueError(say("scenes.watch.time_range", hours=hours, minutes=minutes))
        self._hours.value, self._minutes.value = wanted.hours, wanted.minutes
        self.error, self._said = None, ""
        x, y = minute_hand_tip(wanted.minutes)
        theta = self._run_inverse(x, y)
        if theta is not None:
            self._theta = theta
            self._slider.value = theta
            self._said = _set_message(wanted, x, y, theta)
        self._redraw()
        return theta

    # ------------------------------------------------------------ student code
    def _run_forward(self, theta: float) -> np.ndarray | None:
        """The tip f(θ); on failure the error goes on the banner (before any other)."""
        self._forward = latest_definition(self._forward)
        outcome = call_student(self._forward, theta, limit=time_policy.PANEL_CALL)
        tip, error = checked(outcome, as_tip, self._forward)
        self.error = error or self.error
        return tip

    def _run_inverse(self, x: float, y: float) -> float | None:
        if self._inverse is None:
            self._said = say("scenes.watch.no_inverse")
            return None
        self._inverse = latest_definition(self._inverse)
        outcome = call_student(self._inverse, x, y, limit=time_policy.PANEL_CALL)
        theta, self.error = checked(outcome, as_theta, self._inverse)
        return theta

    # ------------------------------------------------------------ drawing
    def _redraw(self) -> None:
        self._tip = self._run_forward(self._theta)
        points = None if self._tip is None else [[0.0, 0.0], self._tip.tolist()]
        self._draw({"points": points or [], "target": None, "frame": 0, "distance": 0.0,
                    "playing": False, "hour": hour_hand_tip(self._theta).tolist(),
                    "lines": self._readout_lines()})
        self._message.value = f"<div class='ccd-note'>{self._said}</div>" if self._said else ""

    def _readout_lines(self) -> list[str]:
        tip = "" if self._tip is None else f"e = ({self._tip[0]:.3f}, {self._tip[1]:.3f})"
        return [line for line in (f"θ = {self._theta:.3f} rad",
                                  say("scenes.watch.reads", time=self.reading), tip) if line]

    # ------------------------------------------------------------ controls
    def _controls(self) -> list:
        self._slider = widened(ipywidgets.FloatSlider(
            value=0.0, min=-6.28, max=6.28, step=SLIDER_STEP, description="θ",
            readout_format=".2f", continuous_update=True), SLIDER_WIDTH, "24px")
        self._slider.observe(self._on_slider, names="value")
        before_hours, before_minutes = set_row_words()
        self._hours = ipywidgets.BoundedIntText(value=2, min=1, max=12, description=before_hours,
                                                layout=ipywidgets.Layout(width="150px"))
        self._minutes = ipywidgets.BoundedIntText(value=30, min=0, max=59,
                                                  description=before_minutes,
                                                  layout=ipywidgets.Layout(width="120px"))
        self._minutes.style.description_width = "14px"
        button = ipywidgets.Button(description=say("scenes.watch.button_set"), icon="clock")
        button.on_click(self._on_set)
        self._message = ipywidgets.HTML("")
        if self._inverse is None:  # nothing to set the watch with: no "Set the watch" row
            return [self._slider, self._message]
        row = ipywidgets.HBox([self._hours, self._minutes, button])
        return [self._slider, row, self._message]

    @guarded
    def _on_slider(self, change) -> None:
        # The browser rounds the value set from here to the slider's grid and sends it
        # back: only a move of half a step or more is the student's.
        if abs(change["new"] - self._theta) >= SLIDER_STEP / 2:
            self._theta = float(change["new"])
            self.error, self._said = None, ""
            self._redraw()

    @guarded
    def _on_set(self, _button) -> None:
        self.set_time(self._hours.value, self._minutes.value)


def set_row_words() -> tuple[str, str]:
    """The words before the hours box and between the hours and the minutes boxes, in the
    notebook's language.

    Examples
    --------
    >>> set_row_words()
    ('set to', ':')
    """
    return say("scenes.watch.set_to"), say("scenes.watch.hours")


def _set_message(wanted: WatchTime, x: float, y: float, theta: float) -> str:
    asked = say("scenes.watch.asked", time=wanted, x=x, y=y, theta=theta)
    reads = watch_time(theta)
    if reads == wanted:
        return say("scenes.watch.right", asked=asked, reads=reads)
    if watch_time(theta).minutes != wanted.minutes:
        return say("scenes.watch.wrong_minutes", asked=asked, x=x, y=y, cx=math.cos(theta),
                   cy=math.sin(theta), reads=reads)
    # Which other angle would read `wanted` is exercise 1.3's answer: never said here.
    return say("scenes.watch.wrong_hour", asked=asked, reads=reads, time=wanted)
