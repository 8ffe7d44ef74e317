"""Drawing the watch of notebook 01 (the practical session, §1.1) on a matplotlib Axes.

The time the watch reads and where its hands point come from the watch model,
:mod:`ccd.watch`, which the live watch and the checks read too: a figure, the scene
and a check always show the same time for the same θ.

Examples
--------
>>> from matplotlib.figure import Figure
>>> draw_watch(Figure().subplots(), np.pi).text
'1:45'
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Circle

from .drawing import EXTRA_COLOURS, tidy_axes
from .geometry import as_angle, as_vector
from .palette import PALETTE
from .watch import MINUTE_HAND, WatchTime, hour_hand_tip, watch_time

__all__ = ["WatchReading", "draw_watch"]

DIAL_RADIUS = 1.45
"""The radius of the dial, in units of the minute hand."""


@dataclass(frozen=True)
class WatchReading:
    """What :func:`draw_watch` drew: the tips of the hands and the time read."""

    minute_tip: np.ndarray
    hour_tip: np.ndarray
    time: WatchTime

    @property
    def text(self) -> str:
        """The time as the session writes it, e.g. ``"2:15"`` (``"2 h 15"`` in French)."""
        return str(self.time)


def draw_watch(ax: Axes, theta: float, center=(0.0, 0.0), hands: bool = True,
               numbers: bool = True) -> WatchReading:
    """Draw a watch whose minute hand, of length 1, makes the angle θ with Ox.

    The dial has 12 marks and numbers; the time and the hour hand are those of
    :func:`ccd.watch.watch_time` and :func:`ccd.watch.hour_hand_tip` (at 2:30 the
    hour hand is half-way between 2 and 3; θ and θ − 2π read times one hour apart).

    Returns
    -------
    WatchReading
        The tips of both hands and the time shown.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> reading = draw_watch(Figure().subplots(), -np.pi / 2)
    >>> reading.text, np.round(reading.minute_tip, 12)
    ('2:30', array([ 0., -1.]))
    """
    theta = as_angle(theta, "theta")
    center = as_vector(center, 2, "center")
    _draw_dial(ax, center, numbers)
    minute_tip = center + MINUTE_HAND * np.array([np.cos(theta), np.sin(theta)])
    hour_tip = center + hour_hand_tip(theta)
    if hands:
        _draw_hands(ax, center, minute_tip, hour_tip)
    tidy_axes(ax, [center - 1.6, center + 1.6], margin=0.0)
    return WatchReading(minute_tip, hour_tip, watch_time(theta))


def _draw_hands(ax: Axes, center: np.ndarray, minute_tip: np.ndarray,
                hour_tip: np.ndarray) -> None:
    ax.plot(*np.transpose([center, hour_tip]), color=PALETTE.hour_hand, lw=7,
            solid_capstyle="round", zorder=4)
    ax.plot(*np.transpose([center, minute_tip]), color=PALETTE.minute_hand, lw=4,
            solid_capstyle="round", zorder=5)
    ax.plot(*center, "o", color=PALETTE.root, ms=9, zorder=6)


def _draw_dial(ax: Axes, center: np.ndarray, numbers: bool) -> None:
    edge = EXTRA_COLOURS["dial_edge"]
    ax.add_patch(Circle(center, DIAL_RADIUS, facecolor=PALETTE.dial, edgecolor=edge, lw=3,
                        zorder=1))
    for mark in range(12):
        angle = np.pi / 2 - 2 * np.pi * mark / 12
        u = np.array([np.cos(angle), np.sin(angle)])
        inner = 1.27 if mark % 3 == 0 else 1.32
        ax.plot(*np.transpose([center + inner * u, center + 1.42 * u]),
                color=edge, lw=3 if mark % 3 == 0 else 1.6, zorder=2)
        if numbers:
            ax.text(*(center + 1.13 * u), str(mark or 12), ha="center", va="center",
                    fontsize=PALETTE.small_text, color=edge, zorder=3.5,
                    bbox=dict(boxstyle="round,pad=0.12", facecolor=PALETTE.dial, lw=0))
