"""After each frame, the chain scene checks the chain itself: the step may break it.

A step can only turn joints, but Python lets it write anything into the chain
(``chain._points[:] = np.nan``, scaled bar lengths, a moved root). The scene asks
:func:`ccd.soundness.chain_problem` whether the chain is still sound, against the lengths
and the root it built the chain with; a step that broke it runs once more on a
:class:`LockedChain`, to name the line that did it.
"""

from __future__ import annotations

from ..chain import Chain
from ..messages import say
from ..soundness import chain_problem

__all__ = ["LockedChain", "chain_problem"]


class LockedChain(Chain):
    """A copy of a chain that only its own rotations may change.

    Its arrays are read-only and its attributes cannot be replaced, except inside
    :meth:`rotate_around`: a step that writes into the chain raises there, at its own
    line. The chain scene runs a step that broke its chain once more on such a copy, to
    name that line.

    Examples
    --------
    >>> import numpy as np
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
