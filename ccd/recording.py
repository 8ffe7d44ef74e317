"""A chain that remembers every rotation made on it.

Checks use it to see *which* joints the student's CCD step turned, in which
order and by how much; the replay of Figure 9 uses it to show a step rotation
by rotation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .chain import Chain


@dataclass(frozen=True)
class Rotation:
    """One call of ``rotate_around``: the joint q_i, the angle, the axis (3D), and the
    chain's points before and after it."""

    joint: int
    angle: float
    axis: np.ndarray | None
    before: np.ndarray
    after: np.ndarray


class RecordingChain(Chain):
    """A :class:`~ccd.chain.Chain` whose ``rotate_around`` calls are kept in `rotations`.

    Examples
    --------
    >>> chain = RecordingChain.straight([1.0, 1.0])
    >>> chain.rotate_around(1, 0.5)
    >>> [(r.joint, r.angle) for r in chain.rotations]
    [(1, 0.5)]
    """

    def __init__(self, points) -> None:
        super().__init__(points)
        self.rotations: list[Rotation] = []

    @classmethod
    def recording(cls, chain: Chain) -> RecordingChain:
        """A recording chain with the same points as `chain`."""
        return cls(chain.points)

    def rotate_around(self, i: int, angle: float, axis=None) -> None:
        before = np.array(self.points)
        super().rotate_around(i, angle, axis)
        self.rotations.append(Rotation(
            joint=int(i),
            angle=float(angle),
            axis=None if axis is None else np.asarray(axis, dtype=float).copy(),
            before=before,
            after=np.array(self.points),
        ))

    def copy(self) -> RecordingChain:
        twin = super().copy()
        twin.rotations = list(self.rotations)
        return twin


def replayed(start, rotations) -> list[Rotation] | None:
    """The rotations `rotations` made again from the points `start`, geometry recomputed.

    Only the joint, angle and axis of each record are read; the points before and after
    each turn are computed here, on a chain of our own. None when a record cannot be
    replayed (it was not made by :meth:`RecordingChain.rotate_around`).

    Examples
    --------
    >>> chain = RecordingChain.straight([1.0, 1.0])
    >>> chain.rotate_around(0, np.pi / 2)
    >>> np.round(replayed([[0, 0], [1, 0], [2, 0]], chain.rotations)[-1].after, 12)
    array([[0., 0.],
           [0., 1.],
           [0., 2.]])
    >>> replayed([[0, 0], [1, 0]], ["not a rotation"]) is None
    True
    """
    chain, made = RecordingChain(np.array(start, dtype=float)), []
    try:
        for record in list(rotations)[:1000]:
            if type(record) is not Rotation:
                return None
            chain.rotate_around(record.joint, record.angle, record.axis)
            made.append(chain.rotations[-1])
    except (ValueError, TypeError):  # a record with a bad joint, angle or axis
        return None
    return made
