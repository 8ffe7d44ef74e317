"""The watch of notebook 01 (the practical session, §1.1), as a model: which time it reads.

The minute hand is a chain of one bar of length 1 whose tip e is f(θ) = (cos θ, sin θ).
At θ = 0 the watch reads 2:15 (Figure 1), at θ = −π/2 it reads 2:30 (Figure 2). The
figures, the live watch and the checks all read the time here; a time is written the way
the notebook's language writes it (2:15 in English, « 2 h 15 » in French).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .messages import say

THETA_MIN, THETA_MAX = -2 * math.pi, 2 * math.pi
"""The session's domain θ ∈ [−2π, 2π)."""
MINUTES_AT_ZERO = 135.0
"""θ = 0 reads 2:15, i.e. 135 minutes after 12:00."""
MINUTE_HAND = 1.0
"""The length of the minute hand (the session's unit)."""
HOUR_HAND = 0.6
"""The length of the hour hand."""


@dataclass(frozen=True)
class WatchTime:
    """A time on the watch: `hours` (1 … 12) and `minutes` (0 … 59).

    Examples
    --------
    >>> str(WatchTime(2, 5))
    '2:05'
    """

    hours: int
    minutes: int

    def __str__(self) -> str:
        return say("model.watch.time", hours=self.hours, minutes=self.minutes)


def watch_time(theta: float) -> WatchTime:
    """The time the watch reads when the minute hand is at angle θ.

    The minute hand turns clockwise while θ turns counter-clockwise:
    minutes = 15 − 60·θ/(2π) after 2:00, so θ and θ − 2π put the minute hand at
    the same place but read times one hour apart.

    Examples
    --------
    >>> str(watch_time(0.0)), str(watch_time(-math.pi / 2))
    ('2:15', '2:30')
    >>> str(watch_time(math.pi)), str(watch_time(math.pi - 2 * math.pi))
    ('1:45', '2:45')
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
    """The angle θ + 2kπ of the domain [−2π, 2π) that reads `time`, or None.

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
