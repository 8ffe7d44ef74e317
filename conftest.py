"""Repository-wide pytest hooks.

Notebooks run under nbval in lax mode (the student notebooks carry no outputs to
compare); the teacher notebooks in ``solutions/`` are compared strictly, cell by
cell, against the outputs they were built with (see tests/nbval_sanitize.cfg).
"""

from pathlib import Path

import pytest
from hypothesis import settings

# Two shared cores: a property is judged on its result, never on its speed.
settings.register_profile("course", deadline=None)
settings.load_profile("course")

SOLUTIONS = Path(__file__).parent / "solutions"


@pytest.hookimpl(hookwrapper=True)
def pytest_collect_file(file_path, parent):
    outcome = yield
    for collector in outcome.get_result() or []:
        if file_path.suffix == ".ipynb" and SOLUTIONS in file_path.parents:
            collector.compare_outputs = True
