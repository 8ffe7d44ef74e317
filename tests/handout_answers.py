"""Run inside a handout (``python tests/handout_answers.py``, the handout's folder first on
PYTHONPATH): every function of the handed-out ``ccd`` that passes the check of a function the
student must write, one line each ("module.function passes check(name)").

Behaviour, not text: each function of the package (module functions, static and class
methods) that can be called with the exercise's arguments is checked under the exercise's
name, by the handout's own ``ccd.check``. ``clock_forward`` is left aside: its answer is the
exercise's own statement (x = cos θ, y = sin θ).
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import inspect
import pkgutil
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

EXERCISES = {"clock_inverse": 2, "forward_kinematics_2d": 2, "compute_angle_2d": 2,
             "ccd_step_2d": 3, "compute_rotation_3d": 2, "ccd_step_3d": 3,
             "ccd_step_2d_limited": 5}
"""The functions the student writes, each with the number of its arguments."""

LEFT_ASIDE = {"clock_forward"}


def package_functions(package) -> Iterator[tuple[str, Callable]]:
    """(qualified name, function) of every function and static or class method of `package`."""
    for info in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
        if info.name.endswith("__main__"):
            continue
        module = importlib.import_module(info.name)
        for name, value in list(vars(module).items()):
            if inspect.isfunction(value) and value.__module__ == info.name:
                yield f"{info.name}.{name}", value
            elif inspect.isclass(value) and value.__module__ == info.name:
                for attr, member in list(vars(value).items()):
                    if isinstance(member, (staticmethod, classmethod)):
                        yield f"{info.name}.{name}.{attr}", getattr(value, attr)


def callable_with(function: Callable, count: int) -> bool:
    """True when `function` accepts `count` positional arguments."""
    try:
        inspect.signature(function).bind(*range(count))
    except (TypeError, ValueError):
        return False
    return True


def under_the_name(function: Callable, name: str) -> Callable:
    """`function` called through a function named `name` (``check`` finds it by its name)."""
    def candidate(*args):
        return function(*args)
    candidate.__name__ = candidate.__qualname__ = name
    return candidate


@functools.cache
def first_case(name: str):
    """The check of `name` on its first case alone, built once (building a check makes
    all its cases: a step's check makes some sixty)."""
    from ccd.checks import CHECKS

    full = CHECKS[name]()
    return dataclasses.replace(full, cases=full.cases[:1])


def passes(function: Callable, name: str) -> bool:
    """True when `function`, named `name`, passes ``check``.

    It is first run on the check's first case alone: a function that fails one case fails
    the check, so only those that pass it (few) are checked in full, by ``ccd.check``
    itself. (The package's figures take a while to draw whatever they are given.) The
    first case gets fresh arguments for each function (the check's ``prepare``).
    """
    from ccd import check
    from ccd.checks.framework import run_check

    candidate = under_the_name(function, name)
    if not run_check(candidate, first_case(name)).passed:
        return False
    return check(candidate).passed


def answers(package, names: set[str]) -> list[str]:
    """Every function of `package` that passes the check of one of `names`."""
    return [f"{qualified} passes check({name})"
            for qualified, function in package_functions(package)
            for name in sorted(names)
            if callable_with(function, EXERCISES[name]) and passes(function, name)]


def main(arguments: list[str]) -> int:
    """Print where ``ccd`` comes from, then each answer found in it (or in the subpackage
    named by the one argument, e.g. ``ccd.solvers``)."""
    import ccd
    from ccd.checks import CHECKS

    names = set(CHECKS) - LEFT_ASIDE
    assert names == set(EXERCISES), f"the exercises changed: {sorted(names)}"
    print(f"ccd from {Path(ccd.__file__).parent}")
    package = importlib.import_module(arguments[0] if arguments else "ccd")
    for line in answers(package, names):
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
