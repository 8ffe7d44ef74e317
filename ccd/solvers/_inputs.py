"""Validation of the solvers' inputs: one clear ``ValueError`` per kind of bad value."""

from __future__ import annotations

import numbers

import numpy as np

from ..geometry import LARGEST, short_repr
from ..messages import say

SWEEP_ORDERS = ("effector_to_root", "root_to_effector")


def as_lengths(lengths) -> np.ndarray:
    """The n bar lengths as a float array; each must be positive and finite."""
    array = _real(lengths, "lengths", "positive")
    if array.ndim != 1 or array.size == 0:
        raise ValueError(say("model.chain.lengths_shape", shape=array.shape))
    if not np.all(np.isfinite(array)) or np.any(array <= 0) or np.any(array > LARGEST):
        raise ValueError(say("model.chain.lengths_positive", lengths=array.tolist()))
    return array


def as_start_thetas(thetas, n: int, m: int) -> np.ndarray:
    """Start angles θ_i as an ``(m, n)`` array, from one pose ``(n,)`` or one per target."""
    array = _as_finite(thetas, "thetas", "angles")
    if array.shape == (n,):
        return np.broadcast_to(array, (m, n)).copy()
    if array.shape != (m, n):
        raise ValueError(say("model.solvers.start_thetas", n=n, m=m, shape=array.shape))
    return array.copy()


def as_points(points, n: int) -> np.ndarray:
    """The n + 1 points p_0 … p_n of a pose as a new ``(n + 1, 2)`` or ``(n + 1, 3)`` array."""
    array = _as_finite(points, "points", "coordinates")
    if array.shape not in ((n + 1, 2), (n + 1, 3)):
        raise ValueError(say("model.solvers.points", rows=n + 1, n=n, shape=array.shape))
    return array.copy()


def as_targets(targets, dim: int = 2) -> np.ndarray:
    """The targets p_t as an ``(m, dim)`` float array of finite coordinates."""
    array = _as_finite(targets, "targets", "vectors", dim=dim)
    if array.ndim != 2 or array.shape[1] != dim or array.shape[0] == 0:
        raise ValueError(say("model.solvers.targets", dim=dim, shape=array.shape))
    return array


def as_count(value, name: str, minimum: int = 0) -> int:
    """An integer ≥ `minimum` (a number of sweeps or of iterations)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(say("model.solvers.count", name=name, minimum=minimum,
                             value=repr(value)))
    if value < minimum:
        raise ValueError(say("model.solvers.count", name=name, minimum=minimum, value=value))
    return int(value)


def as_positive(value, name: str) -> float:
    """A positive finite float (a tolerance ε, a damping λ)."""
    is_real = isinstance(value, numbers.Real) and not isinstance(value, bool)
    if not is_real or not np.isfinite(value) or value <= 0:
        raise ValueError(say("model.solvers.positive", name=name, value=repr(value)))
    return float(value)


def as_stall(value) -> float:
    """The stall threshold: a finite float ≥ 0 (0 stops only on an unchanged distance)."""
    is_real = isinstance(value, numbers.Real) and not isinstance(value, bool)
    if not is_real or not np.isfinite(value) or value < 0:
        raise ValueError(say("model.solvers.stall", value=repr(value)))
    return float(value)


def as_order(order) -> str:
    """One of :data:`SWEEP_ORDERS`."""
    if order not in SWEEP_ORDERS:
        raise ValueError(say("model.solvers.order", orders=SWEEP_ORDERS, value=repr(order)))
    return order


def joint_order(n: int, order: str) -> range:
    """The joints of one sweep: q_{n−1} … q_0 (the session's order) or q_0 … q_{n−1}.

    Examples
    --------
    >>> list(joint_order(3, "effector_to_root")), list(joint_order(3, "root_to_effector"))
    ([2, 1, 0], [0, 1, 2])
    """
    return range(n - 1, -1, -1) if as_order(order) == "effector_to_root" else range(n)


def _as_finite(value, name: str, what: str, **fields: object) -> np.ndarray:
    array = _real(value, name, what, **fields)
    if not np.all(np.isfinite(array)):
        raise ValueError(say("model.solvers.not_finite", name=name))
    if np.any(np.abs(array) > LARGEST):
        raise ValueError(say("model.solvers.largest", name=name, largest=f"{LARGEST:g}"))
    return array


def _real(value, name: str, what: str, **fields: object) -> np.ndarray:
    """`value` as a float array; complex numbers (an imaginary part) are refused.

    `what` names the message of what the array holds (``"positive"``, ``"angles"``,
    ``"coordinates"``, ``"vectors"``), filled with `fields`.
    """
    try:
        array = np.asarray(value)
        real = None if array.dtype.kind == "c" else array.astype(float)
    except (TypeError, OverflowError, ValueError):
        raise ValueError(say("model.solvers.not_array", name=name, what=_what(what, fields),
                             value=short_repr(value))) from None
    if real is None:
        raise ValueError(say("model.solvers.complex", name=name, what=_what(what, fields)))
    return real


def _what(what: str, fields: dict) -> str:
    return say(f"model.solvers.what_{what}", **fields)
