"""Judging helpers shared by the checks: closeness, alignment, the first matching hint."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

from ..geometry import ZERO_LENGTH, direction
from ..messages import say
from ..values import describe_value, nothing_returned
from .report import Hint

TOLERANCE = 1e-6
"""How far a result may be from what the property asks (rounding errors)."""

TINY = ZERO_LENGTH
"""Vectors shorter than this count as zero (a target on a joint, …): see ccd.geometry."""


def close(a, b, tolerance: float = TOLERANCE) -> bool:
    """True when arrays `a` and `b` have the same shape and are equal up to `tolerance`.

    Examples
    --------
    >>> close([1.0, 2.0], [1.0, 2.0 + 1e-9]), close([1.0], [1.0, 2.0])
    (True, False)
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= tolerance * (1 + np.abs(b))))


def aligned(u, v, tolerance: float = TOLERANCE) -> bool:
    """True when the non-zero vectors `u` and `v` point the same way.

    Examples
    --------
    >>> aligned([1, 1], [2, 2]), aligned([1, 0], [-1, 0])
    (True, False)
    """
    du, dv = direction(u), direction(v)
    return du is not None and dv is not None and bool(np.linalg.norm(du - dv) <= tolerance)


def first_hint(candidates: Iterable[tuple[Hint, Callable[[], bool]]]) -> tuple[Hint, ...]:
    """The first hint whose test is true (tests run lazily, in order), as a 1-tuple.

    Examples
    --------
    >>> first_hint([(Hint("a", ""), lambda: False), (Hint("b", ""), lambda: True)])
    (Hint(code='b', message=''),)
    """
    for hint, test in candidates:
        if _safe(test):
            return (hint,)
    return ()


def _safe(test: Callable[[], bool]) -> bool:
    try:
        return bool(test())
    except Exception:  # a test on a strange value simply does not match
        return False


def kind_hint(value: Any, wanted: str) -> tuple[Hint, ...]:
    """The hint for a value of the wrong kind (None, a string, the wrong shape…).

    Examples
    --------
    >>> kind_hint(None, "an array of shape (2,)")[0].code
    'returned_none'
    """
    if value is None:
        return (Hint("returned_none", say("checks.judging.returned_none",
                                          nothing=nothing_returned())),)
    return (Hint("wrong_type", say("checks.judging.wrong_type", wanted=wanted,
                                   got=describe_value(value))),)


def not_finite_hint() -> tuple[Hint, ...]:
    """The hint for NaN or infinite values."""
    return (Hint("not_finite", say("checks.judging.not_finite")),)


def hint_from(section: str, code: str, **fields: object) -> Hint:
    """The hint `code` whose message is the catalogue's ``<section>.<code>``, in the
    notebook's language (formed now, when the case is judged).

    Examples
    --------
    >>> hint_from("checks.angles.angle", "degrees")
    Hint(code='degrees', message='Your angle is in degrees: the course uses radians.')
    """
    return Hint(code, say(f"{section}.{code}", **fields))


def cosine_rounds_past_one(a, b) -> bool:
    """True when a usual way of computing cos(a, b) = a·b / (|a| |b|) rounds past ±1.

    Such a cosine makes ``acos`` return NaN (the mistake of not clipping it).

    Examples
    --------
    >>> cosine_rounds_past_one([0.06, 0.07], [0.186, 0.21700000000000003])
    True
    >>> cosine_rounds_past_one([1.0, 0.0], [0.0, 1.0])
    False
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na < TINY or nb < TINY:
        return False
    ways = (a @ b / (na * nb), (a / na) @ (b / nb), a @ b / np.sqrt((a @ a) * (b @ b)))
    return any(abs(float(c)) > 1.0 for c in ways)
