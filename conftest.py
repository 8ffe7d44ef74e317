"""Repository-wide pytest hooks.

Notebooks run under nbval in lax mode (the student notebooks carry no outputs to
compare); the teacher notebooks in ``solutions/`` are compared strictly, cell by
cell, against the outputs they were built with (see tests/nbval_sanitize.cfg).
"""

from pathlib import Path

import pytest

SOLUTIONS = Path(__file__).parent / "solutions"


@pytest.hookimpl(hookwrapper=True)
def pytest_collect_file(file_path, parent):
    outcome = yield
    for collector in outcome.get_result() or []:
        if file_path.suffix == ".ipynb" and SOLUTIONS in file_path.parents:
            collector.compare_outputs = True
