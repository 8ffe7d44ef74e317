"""The watch of notebook 01 (seed §1.1): the minute hand is a chain of one bar.

The student's ``clock_forward(θ)`` places the tip e of the minute hand; the
student's ``clock_inverse(x, y)`` finds θ to set the watch to a given time. At
θ = 0 the watch reads 2h15 (Figure 1), at θ = −π/2 it reads 2h30 (Figure 2).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import ipywidgets
import numpy as np

from ..student import StudentError, call_student
from .base import Scene, guarded, latest_definition

THETA_MIN, THETA_MAX = -2 * math.pi, 2 * math.pi
"""The seed's domain θ ∈ [−2π, 2π[."""
MINUTES_AT_ZERO = 135.0
"""θ = 0 reads 2h15, i.e. 135 minutes after 12h00."""
HOUR_HAND = 0.6
SLIDER_STEP = 0.01
"""The θ slider moves by 0.01 rad from −6.28 to 6.28: 0 is on its grid."""


@dataclass(frozen=True)
class WatchTime:
    """A time on the watch: `hours` (1 … 12) and `minutes` (0 … 59).

    Examples
    --------
    >>> str(WatchTime(2, 5))
    '2h05'
    """

    hours: int
    minutes: int

    def __str__(self) -> str:
        return f"{self.hours}h{self.minutes:02d}"


def watch_time(theta: float) -> WatchTime:
    """The time the watch reads when the minute hand is at angle θ.

    The minute hand turns clockwise while θ turns counter-clockwise:
    minutes = 15 − 60·θ/(2π) after 2h00, so θ and θ − 2π put the minute hand at
    the same place but read times one hour apart.

    Examples
    --------
    >>> str(watch_time(0.0)), str(watch_time(-math.pi / 2))
    ('2h15', '2h30')
    >>> str(watch_time(math.pi)), str(watch_time(math.pi - 2 * math.pi))
    ('1h45', '2h45')
    """
    total = int(round(MINUTES_AT_ZERO - 60.0 * theta / (2 * math.pi))) % 720
    hours, minutes = divmod(total, 60)
    return WatchTime(hours if hours else 12, minutes)


def minute_hand_tip(minutes: float) -> np.ndarray:
    """(x, y) of the tip of the minute hand (length 1) at `minutes` past the hour.

    Examples
    --------
    >>> np.round(minute_hand_tip(30), 12)
    array([ 0., -1.])
    """
    angle = math.pi / 2 - 2 * math.pi * minutes / 60.0
    return np.array([math.cos(angle), math.sin(angle)])


def hour_hand_tip(theta: float) -> np.ndarray:
    """(x, y) of the tip of the hour hand when the minute hand is at θ (it follows it)."""
    total = MINUTES_AT_ZERO - 60.0 * theta / (2 * math.pi)
    angle = math.pi / 2 - 2 * math.pi * total / 720.0
    return HOUR_HAND * np.array([math.cos(angle), math.sin(angle)])


def angle_for_time(theta: float, time: WatchTime) -> float | None:
    """The angle θ + 2kπ of the domain [−2π, 2π[ that reads `time`, or None.

    Examples
    --------
    >>> round(angle_for_time(math.pi, WatchTime(2, 45)), 6)
    -3.141593
    """
    for k in (0, -1, 1, -2, 2):
        candidate = theta + 2 * math.pi * k
        if THETA_MIN <= candidate < THETA_MAX and watch_time(candidate) == time:
            return candidate
    return None


def _as_tip(value, function: str) -> np.ndarray:
    tip = np.asarray(value, dtype=float) if value is not None else None
    if tip is None or tip.shape != (2,) or not np.all(np.isfinite(tip)):
        shape = "None (did you forget return?)" if value is None else repr(value)
        raise ValueError(f"{function} must return an array (x, y) of 2 finite numbers, "
                         f"got {shape}")
    return tip


class WatchScene(Scene):
    """The watch: a θ slider moves the minute hand through the student's `clock_forward`.

    Parameters
    ----------
    clock_forward : callable
        f(θ) = (cos θ, sin θ), the tip of the minute hand.
    clock_inverse : callable, optional
        f⁻¹(x, y) = acos(x)·sgn(y); enables "set the watch".

    Examples
    --------
    >>> watch = WatchScene(lambda theta: np.array([np.cos(theta), np.sin(theta)]))
    >>> watch.theta = -np.pi / 2
    >>> str(watch.reading), np.round(watch.tip, 12)
    ('2h30', array([ 0., -1.]))
    """

    offline_notice = "The live watch"

    def __init__(self, clock_forward: Callable, clock_inverse: Callable | None = None) -> None:
        self._forward = clock_forward
        self._inverse = clock_inverse
        self._theta = 0.0
        self._tip: np.ndarray | None = None
        self._forward_error: StudentError | None = None
        self._inverse_error: StudentError | None = None
        self._said = ""
        self._build("watch", {"width": 460, "height": 460}, self._controls())
        self._redraw()

    @property
    def theta(self) -> float:
        """θ, the angle of the minute hand (radians, in [−2π, 2π[)."""
        return self._theta

    @theta.setter
    def theta(self, value: float) -> None:
        value = float(value)
        if not THETA_MIN <= value < THETA_MAX:
            raise ValueError(f"θ must be in [−2π, 2π[, got {value!r}")
        self._theta = value
        self._slider.value = value
        self._redraw()

    @property
    def error(self) -> StudentError | None:
        """What went wrong in `clock_forward` (first) or `clock_inverse`, or None."""
        return self._forward_error or self._inverse_error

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
            raise ValueError(f"a time is 1 … 12 hours and 0 … 59 minutes, got {hours}h{minutes}")
        self._hours.value, self._minutes.value = wanted.hours, wanted.minutes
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
        self._forward = latest_definition(self._forward)
        outcome = call_student(self._forward, theta)
        if outcome.ok:
            outcome = call_student(_as_tip, outcome.value, _name(self._forward))
        self._forward_error = outcome.error
        return outcome.value if outcome.ok else None

    def _run_inverse(self, x: float, y: float) -> float | None:
        if self._inverse is None:
            self._said = "give WatchScene your clock_inverse to set the watch to a time"
            return None
        self._inverse = latest_definition(self._inverse)
        outcome = call_student(self._inverse, x, y)
        if outcome.ok:
            outcome = call_student(_as_theta, outcome.value, _name(self._inverse))
        self._inverse_error = outcome.error
        return outcome.value if outcome.ok else None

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
                                  f"the watch reads {self.reading}", tip) if line]

    # ------------------------------------------------------------ controls
    def _controls(self) -> list:
        self._slider = ipywidgets.FloatSlider(value=0.0, min=-6.28, max=6.28,
                                              step=SLIDER_STEP, description="θ",
                                              readout_format=".2f", continuous_update=True)
        self._slider.observe(self._on_slider, names="value")
        self._hours = ipywidgets.BoundedIntText(value=2, min=1, max=12, description="set to",
                                                layout=ipywidgets.Layout(width="150px"))
        self._minutes = ipywidgets.BoundedIntText(value=30, min=0, max=59, description="h",
                                                  layout=ipywidgets.Layout(width="120px"))
        self._minutes.style.description_width = "14px"
        button = ipywidgets.Button(description="Set the watch", icon="clock")
        button.on_click(self._on_set)
        self._message = ipywidgets.HTML("")
        row = ipywidgets.HBox([self._hours, self._minutes, button])
        return [self._slider, row, self._message]

    @guarded
    def _on_slider(self, change) -> None:
        # The browser rounds the value set from here to the slider's grid and sends it
        # back: only a move of half a step or more is the student's.
        if abs(change["new"] - self._theta) >= SLIDER_STEP / 2:
            self._theta = float(change["new"])
            self._said, self._inverse_error = "", None
            self._redraw()

    @guarded
    def _on_set(self, _button) -> None:
        self.set_time(self._hours.value, self._minutes.value)


def _name(function: Callable) -> str:
    return getattr(function, "__name__", "the function")


def _as_theta(value, function: str) -> float:
    try:
        theta = float(value)
    except (TypeError, ValueError):
        theta = math.nan
    if not math.isfinite(theta) or not THETA_MIN <= theta < THETA_MAX:
        got = "None (did you forget return?)" if value is None else repr(value)
        raise ValueError(f"{function} must return a finite angle θ in radians, got {got}")
    return theta


def _set_message(wanted: WatchTime, x: float, y: float, theta: float) -> str:
    asked = (f"{wanted}: the minute hand's tip is at ({x:.3f}, {y:.3f}); "
             f"clock_inverse gives θ = {theta:.3f}")
    reads = watch_time(theta)
    if reads == wanted:
        return f"{asked}, and the watch reads {reads}."
    if watch_time(theta).minutes != wanted.minutes:
        return (f"{asked}: the minute hand is not at ({x:.3f}, {y:.3f}) but at "
                f"({math.cos(theta):.3f}, {math.sin(theta):.3f}), and the watch reads {reads}. "
                "Check clock_inverse with check(clock_inverse).")
    other = angle_for_time(theta, wanted)
    hint = "" if other is None else (
        f"; θ {'−' if other < theta else '+'} 2π = {other:.3f} reads {wanted}")
    return (f"{asked}: the minute hand is right but the watch reads {reads}: "
            f"f⁻¹ only sees the position, not the hour{hint}.")
