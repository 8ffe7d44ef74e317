"""Repository-wide pytest configuration.

Which notebook outputs nbval compares is said by the notebooks themselves (the
``nbval-check-output`` tag on every code cell of ``solutions/``, see pyproject.toml),
not by a hook here. What is slow is said here: a test that starts nbgrader (it uses the
teacher kit), drives the browser, or runs a whole notebook (nbval, or a test that asks for
one of :data:`WHOLE_RUNS`) or a whole command in a subprocess is marked ``slow``, and
``python -m pytest -m "not slow"`` runs everything else in under a minute.
"""

import pytest
from hypothesis import settings
from nbval.plugin import IPyNbCell

# Two shared cores: a property is judged on its result, never on its speed.
settings.register_profile("course", deadline=None)
settings.load_profile("course")

# The two editions' simulated classes (the real nbgrader grading the students) take
# minutes where every other file takes seconds: collected first, they are the first files
# pytest-xdist hands out (``--dist loadfile``), one to each worker, and the rest fills in
# around them.
SLOWEST_FIRST = ("tests/test_teacher_kit.py", "tests/test_teacher_kit_fr.py", "tests/test_hub.py")

WHOLE_RUNS = ("run_command", "run_notebook")
"""The fixtures of tests/conftest.py that run a whole command or notebook in a subprocess:
each costs a new Python (and often a kernel), seconds where a test in one process takes
milliseconds."""

TIME_LIMITS = {"nbgrader": 900, "browser": 300, "whole run": 900, "hub": 1800}
"""Seconds a slow test may take (setup included) before pytest-timeout fails it, beyond the
default of pyproject.toml. A class graded by nbgrader runs about fifteen notebooks in the
first test that needs it; a browser test may start JupyterLab, then runs a notebook whole; a
whole run may check every function of the handed-out package.
Both are several times the time they take on two loaded cores, so that only a hang fails."""


def why_slow(item: pytest.Item) -> str | None:
    """What makes `item` slow: ``"nbgrader"``, ``"browser"``, ``"notebook"``,
    ``"whole run"``, ``"hub"``, or None."""
    graded_class = item.nodeid.split("::")[0] in SLOWEST_FIRST
    fixtures = getattr(item, "fixturenames", ())
    if graded_class and "kit" in fixtures:
        return "nbgrader"  # the kit's fixture runs nbgrader (the kit's files alone do not)
    if "hub" in fixtures:
        return "hub"  # a real JupyterHub (tests/hub.py); its first run makes its environment
    if item.get_closest_marker("browser"):
        return "browser"
    if isinstance(item, IPyNbCell):
        return "notebook"
    if any(name in fixtures for name in WHOLE_RUNS):
        return "whole run"
    return None


def pytest_collection_modifyitems(items):
    for item in items:
        reason = why_slow(item)
        if reason is None:
            continue
        item.add_marker(pytest.mark.slow)
        if reason in TIME_LIMITS and item.get_closest_marker("timeout") is None:
            item.add_marker(pytest.mark.timeout(TIME_LIMITS[reason]))
    items.sort(key=lambda item: item.nodeid.split("::")[0] not in SLOWEST_FIRST)
