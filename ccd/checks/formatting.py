"""Short, readable numbers, vectors and angles for the check reports."""

from __future__ import annotations

from fractions import Fraction

import numpy as np


def fmt_number(x: float, digits: int = 4) -> str:
    """`x` rounded to `digits` decimals, without trailing zeros.

    Examples
    --------
    >>> fmt_number(0.5), fmt_number(-1e-17), fmt_number(2.0), fmt_number(float("nan"))
    ('0.5', '0', '2', 'nan')
    """
    x = float(x)
    if not np.isfinite(x):
        return str(x)
    text = f"{x:.{digits}f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def fmt_vector(v, digits: int = 4) -> str:
    """A vector as ``(x, y)`` or ``(x, y, z)``.

    Examples
    --------
    >>> fmt_vector(np.array([0.6, 0.8000001]))
    '(0.6, 0.8)'
    """
    return "(" + ", ".join(fmt_number(x, digits) for x in np.ravel(v)) + ")"


def fmt_points(points, digits: int = 3) -> str:
    """Points as ``[(x0, y0), (x1, y1), …]``.

    Examples
    --------
    >>> fmt_points([[0, 0], [1, 0.5]])
    '[(0, 0), (1, 0.5)]'
    """
    return "[" + ", ".join(fmt_vector(p, digits) for p in np.atleast_2d(points)) + "]"


def fmt_list(values, digits: int | None = 4) -> str:
    """Numbers as a Python list ``[a, b, …]`` (to paste into a cell).

    With ``digits=None`` each number is written exactly (Python's shortest repr).

    Examples
    --------
    >>> fmt_list(np.array([1.0, 0.25]))
    '[1, 0.25]'
    >>> fmt_list([0.1 + 0.2, -2.03], digits=None)
    '[0.30000000000000004, -2.03]'
    """
    if digits is None:
        texts = (repr(float(x)).removesuffix(".0") for x in np.ravel(values))
    else:
        texts = (fmt_number(x, digits) for x in np.ravel(values))
    return "[" + ", ".join(texts) + "]"


def fmt_angle(theta: float) -> str:
    """An angle in radians, with its value as a fraction of π when it is a simple one.

    Examples
    --------
    >>> fmt_angle(-np.pi / 2), fmt_angle(np.pi), fmt_angle(0.3)
    ('-1.5708 (= -π/2)', '3.1416 (= π)', '0.3')
    """
    text = fmt_number(theta)
    if not np.isfinite(theta):
        return text
    ratio = Fraction(float(theta) / np.pi).limit_denominator(12)
    if ratio == 0 or not np.isclose(float(ratio) * np.pi, theta, atol=1e-9, rtol=0):
        return text
    sign = "-" if ratio < 0 else ""
    top = "" if abs(ratio.numerator) == 1 else str(abs(ratio.numerator))
    bottom = "" if ratio.denominator == 1 else f"/{ratio.denominator}"
    return f"{text} (= {sign}{top}π{bottom})"


def fmt_call_angle(theta: float) -> str:
    """An angle as Python code: ``-np.pi / 2`` for simple fractions of π, else a number.

    Examples
    --------
    >>> fmt_call_angle(-np.pi / 2), fmt_call_angle(3 * np.pi / 4), fmt_call_angle(1.25)
    ('-np.pi / 2', '3 * np.pi / 4', '1.25')
    """
    if not np.isfinite(theta):
        return repr(float(theta))
    ratio = Fraction(float(theta) / np.pi).limit_denominator(12)
    if ratio == 0 or not np.isclose(float(ratio) * np.pi, theta, atol=1e-12, rtol=0):
        return fmt_number(theta, 6)
    sign = "-" if ratio < 0 else ""
    top = "" if abs(ratio.numerator) == 1 else f"{abs(ratio.numerator)} * "
    bottom = "" if ratio.denominator == 1 else f" / {ratio.denominator}"
    return f"{sign}{top}np.pi{bottom}"
