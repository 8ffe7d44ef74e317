"""Repository-wide pytest configuration.

Which notebook outputs nbval compares is said by the notebooks themselves (the
``nbval-check-output`` tag on every code cell of ``solutions/``, see pyproject.toml),
not by a hook here. What is slow is said here: a test that starts nbgrader (it uses the
teacher kit), drives the browser, or runs a whole notebook (nbval, or a test that asks for
one of :data:`WHOLE_RUNS`) or a whole command in a subprocess is marked ``slow``, and
``python -m pytest -m "not slow"`` runs everything else in under a minute.
"""

import collections
import os

import pytest
from hypothesis import settings
from nbval.plugin import IPyNbCell

# Two shared cores: a property is judged on its result, never on its speed.
settings.register_profile("course", deadline=None)
settings.load_profile("course")

GRADED_CLASSES = ("tests/test_teacher_kit.py", "tests/test_teacher_kit_fr.py")
"""The two editions' simulated classes (the real nbgrader grading the students): there, a
test that needs the kit's fixture is ``slow`` for nbgrader."""

BROWSER_SHARE = "tests/browser/"
"""The browser modules: one worker runs them all, one after the other (one JupyterLab server,
one Chromium and its one tab for all of them; :func:`share_of`)."""

EXPECTED_SECONDS = {
    "tests/browser/test_live_scenes.py": 74, "tests/test_teacher_kit.py": 87,
    "tests/test_teacher_kit_fr.py": 55, "tests/browser/test_scene_life.py": 27,
    "tests/test_hub.py": 73, "tests/test_alt_text.py": 14,
    "tests/browser/test_target_prediction.py": 26, "tests/browser/test_scene_focus.py": 16,
    "tests/test_checks_french.py": 13, "tests/browser/test_notebook_files.py": 17,
    "tests/browser/test_beyond.py": 26, "tests/browser/test_french_edition.py": 24,
    "tests/test_scenes.py": 21, "tests/browser/test_harness.py": 12,
    "tests/browser/test_edition_workspaces.py": 13, "tests/test_course_handout.py": 10,
    "solutions/05_beyond.ipynb": 7, "solutions/fr/05_beyond.ipynb": 4,
    "tests/test_figures.py": 10, "tests/test_course_notebooks.py": 10,
    "tests/test_figures_beyond.py": 6,
}
"""Seconds each of the longest files took on its worker (``python -m pytest``, three workers
on two cores, main 45938dd with the browser modules on one worker; the first browser module
also starts Chromium and JupyterLab): only their order uses them. pytest-xdist (``--dist
loadgroup``, and ``--no-loadscope-reorder`` in pyproject.toml, so that it keeps this order)
hands out the shares of :func:`share_of` in the order of their expected seconds, the
longest first (the browser modules together, then the graded classes and the hub), so that
the run ends on files of a second or less on every worker instead of one worker finishing a
long file alone. A wrong figure here costs only some of that packing, never a test."""

SECONDS_PER_TEST = 0.05
"""What a test of any other file takes, about (a notebook's cell under nbval too)."""
KERNEL_SECONDS = 4.0
"""What starting a notebook's kernel and the course's imports take, about (nbval)."""


def expected_seconds(path: str, tests: int) -> float:
    """About how long the file at `path` (its node id's first part) with `tests` tests
    takes on one worker: :data:`EXPECTED_SECONDS`, else from its number of tests.

    Examples
    --------
    >>> expected_seconds("tests/test_hub.py", 7) == EXPECTED_SECONDS["tests/test_hub.py"]
    True
    >>> expected_seconds("tests/test_x.py", 20)
    1.0
    >>> expected_seconds("solutions/01_clock_hand.ipynb", 10)
    4.5
    """
    if path in EXPECTED_SECONDS:
        return EXPECTED_SECONDS[path]
    kernel = KERNEL_SECONDS if path.endswith(".ipynb") else 0.0
    return kernel + SECONDS_PER_TEST * tests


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
    graded_class = _path(item) in GRADED_CLASSES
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
    _longest_files_first(items)


def share_of(path: str) -> str:
    """The share of the run that the file at `path` belongs to, which one worker runs whole
    (pytest-xdist's ``xdist_group``): every browser module together, else the file alone
    (a notebook's cells share one kernel, a module's fixtures are made once).

    Examples
    --------
    >>> share_of("tests/browser/test_beyond.py"), share_of("tests/test_hub.py")
    ('tests/browser/', 'tests/test_hub.py')
    """
    return BROWSER_SHARE if path.startswith(BROWSER_SHARE) else path


def _longest_files_first(items: list[pytest.Item]) -> None:
    """Put each of `items` in its share (:func:`share_of`) and sort them share by share, the
    longest share first (:func:`expected_seconds` of its files), then file by file, the
    longest first, each file's tests in their own order."""
    files = collections.Counter(_path(item) for item in items)
    seconds = {path: expected_seconds(path, tests) for path, tests in files.items()}
    shares = collections.Counter()
    for path, expected in seconds.items():
        shares[share_of(path)] += expected
    for item in items:
        item.add_marker(pytest.mark.xdist_group(share_of(_path(item))))
    items.sort(key=lambda item: (-shares[share_of(_path(item))], -seconds[_path(item)]))


def _path(item: pytest.Item) -> str:
    return item.nodeid.split("::")[0]


def pytest_xdist_auto_num_workers(config: pytest.Config) -> int:
    """``-n auto``: one worker per core, and one more for the browser modules, which spend
    most of their time waiting for Chromium, the kernel and JupyterLab, so that the cores
    stay busy with the other files meanwhile. Measured on two cores with ``.ci/run`` from
    a fresh clone: every test in 256 s with three workers (main 6e86e67), 386 s with two
    (45938dd); the fast loop (``-m "not slow"``), in one tree and one hour: 46 to 47 s
    with three workers, 49 to 52 s with two."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return (cores or 1) + 1
