"""IKSolution and the solve loop; the solvers stay a reference layer the checks never use."""

import dataclasses
import importlib
import pkgutil
from pathlib import Path

import numpy as np
import pytest

import ccd.solvers
from ccd.chain import Chain
from ccd.solvers import IKSolution, solve_dls, solve_fabrik
from ccd.solvers.ccd import solve_ccd
from ccd.solvers.result import iterate

STUDENT_NAMES = {"ccd_step_2d", "ccd_step_3d", "compute_angle_2d", "compute_rotation_3d",
                 "ccd_step_2d_limited"}


def test_a_solution_is_frozen_and_its_arrays_read_only():
    solution = solve_ccd(Chain.straight([1.0, 1.0]), [0.5, 1.0])
    with pytest.raises(dataclasses.FrozenInstanceError):
        solution.success = False
    for array in (solution.points, solution.thetas, solution.distances):
        with pytest.raises(ValueError):
            array[0] = 1.0


@pytest.mark.parametrize("solve", [solve_ccd, solve_fabrik, solve_dls])
def test_every_solver_fills_the_same_fields(solve):
    solution = solve(Chain.straight([1.0, 0.8, 0.6]), [0.5, 1.2])
    assert isinstance(solution, IKSolution) and solution.success
    assert solution.reason == "reached" and solution.tolerance == 1e-3
    assert solution.distances.shape == (solution.iterations + 1,)
    assert solution.points.shape == (4, 2) and solution.thetas.shape == (3,)
    np.testing.assert_allclose(Chain.from_angles([1.0, 0.8, 0.6], solution.thetas).points,
                               solution.points, atol=1e-9)


def test_iterate_stops_for_each_reason():
    assert iterate(lambda: 0.5, 0.5, 1e-3, 10, 1e-12) == ([0.5, 0.5], "stalled")
    assert iterate(lambda: 0.0, 1e-4, 1e-3, 10, 1e-12) == ([1e-4], "reached")
    history, reason = iterate(iter(np.linspace(0.9, 0.1, 9)).__next__, 1.0, 1e-3, 4, 0.0)
    assert reason == "max_iterations" and len(history) == 5


def test_only_the_reference_ccd_uses_the_students_function_names():
    """The reference CCD holds the answers under the students' names (tests and benchmarks
    use them as a right student's steps); it is never handed out, and no other solver has
    them."""
    names = {}
    for module in pkgutil.iter_modules(ccd.solvers.__path__):
        found = set(vars(importlib.import_module(f"ccd.solvers.{module.name}"))) & STUDENT_NAMES
        if found:
            names[module.name] = found
    assert names == {"ccd": {"ccd_step_2d", "ccd_step_3d", "ccd_step_2d_limited"}}


def test_the_checks_never_import_the_solvers_but_the_course_helpers_where_installed():
    """A check judges geometry it recomputes itself; only ccd.checks.dependencies reaches for
    the reference CCD, by name and when it is there (the teacher's environment), to judge a
    step again with the course's helper."""
    checks = Path(ccd.__file__).parent / "checks"
    for source in checks.rglob("*.py"):
        text = source.read_text(encoding="utf-8")
        if source.name == "dependencies.py":
            text = text.replace("ccd.solvers.ccd", "")  # the name of REFERENCE, no import
        assert "solvers" not in text, source
