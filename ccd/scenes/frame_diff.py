"""The frame diff of the live scenes: which frames are worth sending to the browser.

A frame whose picture is the one last sent (every point within :data:`STILL` of where it
was, the same target, Play state, banner, count of keys and note) is not sent again, except
every :data:`COUNTER_EVERY` frames, so that the frame counter still moves.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

STILL = 1e-6
"""Points that moved less than this are not sent again."""
COUNTER_EVERY = 30
"""While nothing moves, the frame counter is still sent every that many frames."""


def moved(before, after) -> bool:
    """True when some point moved by more than :data:`STILL` (or the points are others).

    Examples
    --------
    >>> still = np.zeros((2, 2))
    >>> moved(still, still + 1e-7), moved(still, still + 0.1), moved(still, np.zeros((3, 2)))
    (False, True, True)
    """
    before, after = np.asarray(before), np.asarray(after)
    return before.shape != after.shape or float(np.max(np.abs(after - before))) > STILL


@dataclass(frozen=True, eq=False)
class Picture:
    """What a frame shows: the points drawn, the target, and the state around them."""

    points: np.ndarray
    target: np.ndarray
    playing: bool
    banner: str
    key_seq: int
    note: str = ""

    def differs(self, other: Picture | None) -> bool:
        """True when this picture is not `other` (None: nothing was sent yet)."""
        return (other is None or self.playing != other.playing or self.banner != other.banner
                or self.key_seq != other.key_seq or self.note != other.note
                or not np.array_equal(self.target, other.target)
                or moved(other.points, self.points))


class FrameDiff:
    """Which frames to send: those whose picture differs from the last one sent.

    Examples
    --------
    >>> diff = FrameDiff()
    >>> picture = Picture(np.zeros((2, 2)), np.ones(2), False, "", 0)
    >>> diff.due(picture), diff.due(picture), diff.due(picture, force=True)
    (True, False, True)
    """

    def __init__(self) -> None:
        self._sent: Picture | None = None
        self._unsent = 0

    def due(self, picture: Picture, force: bool = False) -> bool:
        """True when the frame showing `picture` must be sent (it is then the last sent)."""
        self._unsent += 1
        if not (force or picture.differs(self._sent) or self._unsent >= COUNTER_EVERY):
            return False
        self._sent, self._unsent = picture, 0
        return True
