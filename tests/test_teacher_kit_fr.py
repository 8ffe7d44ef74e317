"""The simulated class of tests/test_teacher_kit.py, graded with the French teacher kit.

The same tests, collected from that module; only the edition differs. A file of its own,
so that pytest-xdist (``--dist loadfile``) grades the two editions on two workers at once.
"""

import pytest
from test_teacher_kit import *  # noqa: F403 - the tests of the English kit, run again here


@pytest.fixture(scope="module")
def language() -> str:
    """The French edition of the kit (``python -m ccd teacher-kit DEST --lang fr``)."""
    return "fr"
