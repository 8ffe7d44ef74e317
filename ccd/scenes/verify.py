"""After each frame, the chain scene checks the chain itself: the step may break it.

A step can only turn joints, but Python lets it write anything into the chain
(``chain._points[:] = np.nan``, scaled bar lengths, a moved root). The scene checks
what every CCD step keeps — finite points, each bar c_i of its length l_i, the root
q_0 in place — against the lengths and the root it built the chain with, never
against what the chain says about itself. What the step wrote is read by
:func:`ccd.values.read_array`, which calls none of its methods.
"""

from __future__ import annotations

import numpy as np

from ..chain import Chain
from ..messages import say
from ..values import read_array

TOLERANCE = 1e-6
"""How far a length or the root may drift (rotations keep them to about 1e-12)."""


def chain_problem(chain, lengths: np.ndarray, root: np.ndarray) -> str:
    """A sentence saying how `chain` is broken, or "" when it is sound.

    Parameters
    ----------
    chain : Chain
        The chain after the student's step.
    lengths : (n,) array
        l_0 … l_{n−1}, the lengths the scene built the chain with.
    root : (d,) array
        p_0, where the root q_0 was built.

    Examples
    --------
    >>> from ccd.chain import Chain
    >>> chain = Chain.straight([1.0, 1.0])
    >>> chain_problem(chain, np.array([1.0, 1.0]), np.zeros(2))
    ''
    >>> chain._points[2] = np.nan  # as a hostile step could
    >>> chain_problem(chain, np.array([1.0, 1.0]), np.zeros(2))
    'the effector e is NaN or infinite'
    """
    points, said, directions = (read_array(vars(chain).get(name)).array
                                for name in ("_points", "_lengths", "_directions"))
    if points is None or said is None or directions is None:
        return say("scenes.verify.not_numbers")
    n, dim = len(lengths), len(root)
    if points.shape != (n + 1, dim) or said.shape != (n,) or directions.shape != (n, dim):
        return say("scenes.verify.bars", n=n, dim=dim)
    bars = np.diff(points, axis=0)
    return (_not_finite(points) or _root_moved(points[0], root)
            or _wrong_length(np.linalg.norm(bars, axis=1), lengths)
            or _wrong_length(said, lengths, "scenes.verify.said_length")
            or _inner_state(bars, directions * said[:, None]))


def _name(i: int, n: int) -> str:
    if i == n:
        return say("scenes.verify.effector")
    return say("scenes.verify.root") if i == 0 else say("scenes.verify.joint", i=i)


def _not_finite(points: np.ndarray) -> str:
    bad = np.flatnonzero(~np.all(np.isfinite(points), axis=1))
    if not bad.size:
        return ""
    return say("scenes.verify.not_finite", point=_name(int(bad[0]), len(points) - 1))


def _root_moved(point: np.ndarray, root: np.ndarray) -> str:
    if np.max(np.abs(point - root)) <= TOLERANCE:
        return ""
    return say("scenes.verify.root_moved", where=np.round(point, 3).tolist())


def _inner_state(bars: np.ndarray, rebuilt: np.ndarray) -> str:
    if np.all(np.abs(bars - rebuilt) <= TOLERANCE):
        return ""
    return say("scenes.verify.directions")


def _wrong_length(found: np.ndarray, lengths: np.ndarray,
                  key: str = "scenes.verify.bar_length") -> str:
    wrong = np.flatnonzero(np.abs(found - lengths) > TOLERANCE)
    if not wrong.size:
        return ""
    i = int(wrong[0])
    return say(key, i=i, found=float(found[i]), length=float(lengths[i]))



class LockedChain(Chain):
    """A copy of a chain that only its own rotations may change.

    Its arrays are read-only and its attributes cannot be replaced, except inside
    :meth:`rotate_around`: a step that writes into the chain raises there, at its own
    line. The chain scene runs a step that broke its chain once more on such a copy, to
    name that line.

    Examples
    --------
    >>> chain = LockedChain.of(Chain.straight([1.0, 1.0]))
    >>> chain.rotate_around(0, np.pi / 2)
    >>> np.round(chain.effector, 12)
    array([0., 2.])
    >>> chain._points[:] = np.nan
    Traceback (most recent call last):
    ...
    ValueError: assignment destination is read-only
    """

    _ARRAYS = ("_root", "_lengths", "_directions", "_points")

    @classmethod
    def of(cls, chain: Chain) -> LockedChain:
        """A locked copy of `chain`."""
        twin = chain.copy()
        twin.__class__ = cls
        twin._writeable(False)
        return twin

    def rotate_around(self, i: int, angle: float, axis=None) -> None:
        """As :meth:`Chain.rotate_around`."""
        self._writeable(True)
        try:
            super().rotate_around(i, angle, axis)
        finally:
            self._writeable(False)

    def __setattr__(self, name: str, value) -> None:
        if name in self._ARRAYS and not self.__dict__.get("_open", False):
            raise AttributeError(say("scenes.verify.locked", name=name))
        object.__setattr__(self, name, value)

    def _writeable(self, open_: bool) -> None:
        object.__setattr__(self, "_open", open_)
        for name in self._ARRAYS:
            self.__dict__[name].flags.writeable = open_
