"""What the student's functions return, checked before a scene draws it, in one wording.

Each helper gives the value as the scene needs it, or raises a ``ValueError`` whose
message names the function, what it must return and what it returned, in the words
of :mod:`ccd.values` (which reads the value without calling any of its methods):
``"<f> must return <what>; it returned <reason>"`` (``scenes.returns.refused``, in the
notebook's language). The scenes give the message to their banner.
"""

from __future__ import annotations

import numpy as np

from ..messages import say
from ..values import read_array, read_number
from ..watch import THETA_MAX, THETA_MIN


def refused(function: str, what: str, reason: str) -> ValueError:
    """The one wording of a value a scene cannot use.

    Examples
    --------
    >>> str(refused("clock_forward", "the point (x, y)", "a str: 'a' (not a number)"))
    "clock_forward must return the point (x, y); it returned a str: 'a' (not a number)"
    """
    return ValueError(say("scenes.returns.refused", function=function, what=what, reason=reason))


def as_array(value, function: str, what: str, shape: tuple[int, ...]) -> np.ndarray:
    """`value` as a finite float array of `shape`, or a ValueError in the one wording.

    Examples
    --------
    >>> as_array([1, 2], "f", "a point (x, y)", (2,))
    array([1., 2.])
    >>> as_array(None, "f", "a point (x, y)", (2,))
    Traceback (most recent call last):
    ...
    ValueError: f must return a point (x, y); it returned None: nothing was returned (did ...
    >>> as_array([1, 2, 3], "f", "a point (x, y)", (2,))
    Traceback (most recent call last):
    ...
    ValueError: f must return a point (x, y); it returned a list of shape (3,), expected ...
    """
    reading = read_array(value, shape, finite=True)
    if not reading.ok:
        raise refused(function, what, reading.reason)
    return reading.array


def as_tip(value, function: str) -> np.ndarray:
    """The tip e = (x, y) a function such as ``clock_forward`` returned.

    Examples
    --------
    >>> as_tip((0.0, 1.0), "clock_forward")
    array([0., 1.])
    """
    return as_array(value, function, say("scenes.returns.tip"), (2,))


def as_theta(value, function: str) -> float:
    """The angle θ ∈ [−2π, 2π[ a function such as ``clock_inverse`` returned.

    Examples
    --------
    >>> as_theta(-1.5, "clock_inverse")
    -1.5
    >>> as_theta(7.0, "clock_inverse")
    Traceback (most recent call last):
    ...
    ValueError: clock_inverse must return an angle θ in radians in [−2π, 2π); it returned 7.0
    """
    what = say("scenes.returns.theta")
    reading = read_number(value)
    if not reading.ok:
        raise refused(function, what, reading.reason)
    if not THETA_MIN <= reading.number < THETA_MAX:  # NaN too
        raise refused(function, what, repr(reading.number))
    return reading.number


def as_points(value, lengths: np.ndarray, function: str = "forward_kinematics_2d") -> np.ndarray:
    """The points q_0 … q_{n−1}, e (an ``(n + 1, 2)`` array, q_0 at the origin) returned.

    Examples
    --------
    >>> as_points([[0, 0], [1, 0]], np.array([1.0]))
    array([[0., 0.],
           [1., 0.]])
    >>> as_points([[1, 0], [2, 0]], np.array([1.0]))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: forward_kinematics_2d must return ...; it returned q_0 (row 0) at (1, 0): ...
    """
    n = len(lengths)
    what = say("scenes.returns.points", count=n + 1)
    points = as_array(value, function, what, (n + 1, 2))
    if not np.allclose(points[0], 0.0, atol=1e-9):
        raise refused(function, what, say("scenes.returns.root_off", x=float(points[0, 0]),
                                          y=float(points[0, 1])))
    return points


def bar_length_problem(points: np.ndarray, lengths: np.ndarray) -> str:
    """A sentence naming the first bar whose length differs from `lengths`, or "".

    Examples
    --------
    >>> bar_length_problem(np.array([[0, 0], [2, 0]]), np.array([1.0]))
    'bar c_0 has length 2.000 but lengths[0] = 1.000'
    """
    drawn = np.linalg.norm(np.diff(points, axis=0), axis=1)
    wrong = np.flatnonzero(np.abs(drawn - lengths) > 1e-6)
    if not wrong.size:
        return ""
    i = int(wrong[0])
    return say("scenes.returns.bar_length", i=i, drawn=float(drawn[i]), length=float(lengths[i]))
