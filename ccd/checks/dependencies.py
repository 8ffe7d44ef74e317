"""One mistake, one cell: a step judged again with the course's angle function.

The student's ``ccd_step_2d`` calls their own ``compute_angle_2d`` (``ccd_step_3d`` their
``compute_rotation_3d``). When that helper is wrong, a right step fails too. So a step
that fails while the helper it calls fails its own check is judged once more, as a copy of
the step whose helper is the course's: if the copy passes, the step is right, and its
report says which function to fix first.
"""

from __future__ import annotations

import types
from collections.abc import Callable

from ..solvers._vectors import axis_angle, signed_angle

HELPERS: dict[str, tuple[str, Callable]] = {
    "ccd_step_2d": ("compute_angle_2d", signed_angle),
    "ccd_step_3d": ("compute_rotation_3d", axis_angle),
}
"""For each step: the name of the helper it calls, and the course's own helper."""


def students_helper(step: Callable) -> tuple[str, Callable] | None:
    """(name, function) of the student's helper that `step` calls by name, or None."""
    name = HELPERS.get(getattr(step, "__name__", ""), ("", None))[0]
    code, namespace = getattr(step, "__code__", None), getattr(step, "__globals__", None)
    if not name or code is None or not isinstance(namespace, dict) or name not in code.co_names:
        return None
    helper = namespace.get(name)
    return (name, helper) if callable(helper) else None


def with_course_helper(step: Callable) -> Callable:
    """A copy of `step` that calls the course's helper in place of the student's.

    The copy's recursive calls (``ccd_step_2d(chain, target, joint - 1)``) call the copy.

    Examples
    --------
    >>> def compute_angle_2d(a, b):
    ...     return 0.0
    >>> def ccd_step_2d(chain, target, joint):
    ...     return compute_angle_2d((1.0, 0.0), (0.0, 1.0))
    >>> ccd_step_2d(None, None, 0), round(with_course_helper(ccd_step_2d)(None, None, 0), 6)
    (0.0, 1.570796)
    """
    name, course = HELPERS[step.__name__]
    namespace = dict(step.__globals__)
    copy = types.FunctionType(step.__code__, namespace, step.__name__, step.__defaults__,
                              step.__closure__)
    copy.__kwdefaults__ = step.__kwdefaults__
    namespace[name] = lambda a, b: course(_array(a), _array(b))
    namespace[step.__name__] = copy
    return copy


def _array(vector):
    import numpy as np

    return np.asarray(vector, dtype=float)
