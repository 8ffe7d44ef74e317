"""Reading what a student's function returned: real numbers and arrays, or a named reason.

Checks, scenes and figures all read the student's results here, so that "did you forget
``return``?" is said once, in one wording. Only plain numbers are read: Python's ``int``
and ``float``, NumPy's real scalars and arrays, and lists or tuples of them. A value with
an imaginary part, or an object that merely looks like a number (its own ``__float__``,
``__array__`` …), is refused with its reason; none of its methods is ever called.

Examples
--------
>>> read_array([1, 2], (2,)).array
array([1., 2.])
>>> read_array(None, (2,)).reason
'None: nothing was returned (did you forget the `return` statement?)'
>>> read_number(1 + 2j).reason
'a complex number (1+2j): it has an imaginary part, the course uses real numbers only'
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .messages import say


def nothing_returned() -> str:
    """The one wording for a function that returned nothing, in the notebook's language.

    Examples
    --------
    >>> nothing_returned()
    'None: nothing was returned (did you forget the `return` statement?)'
    """
    return say("values.nothing_returned")


_REAL_KINDS = "biuf"
_MAX_ITEMS = 10_000


class NotRealError(ValueError):
    """A value is not made of real numbers (``reason`` says why)."""

    code = "not_real"

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


@dataclass(frozen=True)
class Reading:
    """What :func:`read_array` found: the float `array`, or the `reason` it is refused."""

    array: np.ndarray | None
    reason: str = ""

    @property
    def ok(self) -> bool:
        return self.array is not None


@dataclass(frozen=True)
class NumberReading:
    """What :func:`read_number` found: the float `number`, or the `reason` it is refused."""

    number: float | None
    reason: str = ""

    @property
    def ok(self) -> bool:
        return self.number is not None


def read_array(value: Any, shape: tuple[int, ...] | None = None,
               finite: bool = False) -> Reading:
    """`value` as a float array (of `shape`; finite if asked), or the reason it is not one.

    Examples
    --------
    >>> read_array([[0, 0], [1, 0]], (3, 2)).reason
    'a list of shape (2, 2), expected shape (3, 2)'
    >>> read_array([np.nan, 1.0], (2,), finite=True).reason
    'an array with NaN (not a number) or infinity in it'
    """
    try:
        array = _real_array(value)
    except NotRealError as error:
        return Reading(None, error.reason)
    if shape is not None and array.shape != shape:
        return Reading(None, say("values.expected_shape", value=describe_value(value),
                                 shape=shape))
    if finite and not np.all(np.isfinite(array)):
        return Reading(None, say("values.not_finite"))
    return Reading(array)


def read_number(value: Any) -> NumberReading:
    """`value` as one float (a real scalar, or an array of one element), or the reason.

    Examples
    --------
    >>> read_number(np.float64(0.5)).number, read_number(np.array([2])).number
    (0.5, 2.0)
    >>> read_number("1").reason
    "a str: '1' (not a number)"
    """
    if isinstance(value, (bool, np.bool_)):
        return NumberReading(None, say("values.bool", value=value))
    reading = read_array(value)
    if not reading.ok:
        return NumberReading(None, reading.reason)
    if reading.array.size != 1:
        return NumberReading(None, say("values.expected_one_number",
                                       value=describe_value(value)))
    return NumberReading(float(reading.array.reshape(())))


def as_array(value: Any, shape: tuple[int, ...] | None = None) -> np.ndarray | None:
    """`value` as a float array (of `shape`), or None (see :func:`read_array` for why).

    Examples
    --------
    >>> as_array((1, 2), (2,))
    array([1., 2.])
    >>> as_array([1, 2, 3], (2,)) is None
    True
    """
    return read_array(value, shape).array


def as_number(value: Any) -> float | None:
    """`value` as a float, or None when it is not one real number.

    Examples
    --------
    >>> as_number(np.float64(0.5)), as_number(np.array([2])), as_number("1"), as_number(None)
    (0.5, 2.0, None, None)
    """
    return read_number(value).number


def describe_value(value: Any) -> str:
    """A short description of a value, without calling any of its methods.

    Examples
    --------
    >>> describe_value(None), describe_value(np.zeros((3, 2))), describe_value("a")
    ('None: nothing was returned (did you forget the `return` statement?)', \
'an array of shape (3, 2)', "a str: 'a' (not a number)")
    """
    if value is None:
        return nothing_returned()
    if type(value) is np.ndarray:
        return say("values.array_of_shape", shape=value.shape)
    if type(value) in (list, tuple):
        try:
            return say("values.sequence_of_shape", kind=type(value).__name__,
                       shape=_real_array(value).shape)
        except NotRealError as error:
            return error.reason
    try:
        _real_array(value)
    except NotRealError as error:
        return error.reason
    return say("values.number", value=value)


def _real_array(value: Any) -> np.ndarray:
    """`value` as a float array, read from plain numbers only; else :class:`NotRealError`."""
    if value is None:
        raise NotRealError(nothing_returned())
    if type(value) is np.ndarray or isinstance(value, np.generic):
        return _from_numpy(value)
    if type(value) in (int, float):
        return np.array(float(value))
    if type(value) is complex:
        raise NotRealError(say("values.complex", value=value))
    if type(value) in (list, tuple):
        return _from_sequence(value)
    raise NotRealError(say("values.not_a_number", what=_kind(value)))


def _from_numpy(value) -> np.ndarray:
    array = np.asarray(value)
    scalar = array.ndim == 0
    if array.dtype.kind == "c":
        raise NotRealError(say("values.complex_scalar") if scalar else
                           say("values.complex_array", shape=array.shape))
    if array.dtype.kind not in _REAL_KINDS:
        raise NotRealError(say("values.not_numbers_scalar", dtype=array.dtype) if scalar else
                           say("values.not_numbers_array", shape=array.shape, dtype=array.dtype))
    return array.astype(float)


def _from_sequence(value) -> np.ndarray:
    items = list(value)
    if len(items) > _MAX_ITEMS:
        raise NotRealError(say("values.too_many", kind=type(value).__name__,
                               count=len(items)))
    rows = [_real_array(item) for item in items]
    if len({row.shape for row in rows}) > 1:
        raise NotRealError(say("values.ragged", kind=type(value).__name__))
    return np.array(rows, dtype=float).reshape((len(rows), *(rows[0].shape if rows else ())))


def _kind(value: Any) -> str:
    name = type(value).__name__
    if type(value) in (str, bytes):
        text = repr(value)
        return say("values.kind_text", kind=name,
                   text=text if len(text) <= 40 else text[:39] + "…")
    return say("values.kind", kind=name)
