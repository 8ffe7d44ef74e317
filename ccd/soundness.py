"""Is the chain still sound? The one answer, for the scenes, notebook 05's runs and the checks.

A CCD step can only turn joints, but Python lets it write anything into the chain it is
given (``chain._points[:] = np.nan``, scaled bar lengths, a moved root, another class).
What every CCD step keeps is checked here — the chain's arrays still arrays of real
numbers of the right shapes, its points finite, each bar c_i of its length l_i (both as
its points place it and as its own lengths say), its directions matching its points, the
root q_0 in place — against the lengths and the root the caller built the chain with,
never against what the chain says about itself. The chain's arrays are read as stored
(:func:`stored`): none of its methods or properties is called.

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

from __future__ import annotations

import numpy as np

from .messages import say
from .values import read_array

TOLERANCE = 1e-6
"""How far a length or the root may drift (rotations keep them to about 1e-12)."""

STATE = ("_points", "_lengths", "_directions")
"""The arrays a chain stores: p_0 … p_n, l_0 … l_{n−1}, and the bars' unit directions."""


def stored(chain, name: str) -> np.ndarray | None:
    """The array `name` of :data:`STATE` as `chain` stores it, as floats, or None.

    It is read from the object's own attributes, so that no method, property or
    ``__getattr__`` of whatever the step left runs; anything but a NumPy array of real
    numbers is None.

    Examples
    --------
    >>> from ccd.chain import Chain
    >>> stored(Chain.straight([1.0]), "_points")
    array([[0., 0.],
           [1., 0.]])
    >>> stored(object(), "_points") is None
    True
    """
    try:
        value = vars(chain).get(name)
    except TypeError:  # an object without attributes of its own
        return None
    return read_array(value).array if type(value) is np.ndarray else None


def chain_problem(chain, lengths: np.ndarray, root: np.ndarray) -> str:
    """A sentence saying how `chain` is broken, or "" when it is sound.

    Parameters
    ----------
    chain : Chain
        The chain after the student's step.
    lengths : (n,) array
        l_0 … l_{n−1}, the lengths the chain was built with.
    root : (d,) array
        p_0, where the root q_0 was built.

    Examples
    --------
    >>> from ccd.chain import Chain
    >>> chain_problem(Chain.straight([2.0]), np.array([1.0]), np.zeros(2))
    "bar c_0 has length 2.000 instead of 1.000: a rotation keeps every bar's length"
    """
    points, said, directions = (stored(chain, name) for name in STATE)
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
