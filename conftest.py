"""Repository-wide pytest configuration.

Which notebook outputs nbval compares is said by the notebooks themselves (the
``nbval-check-output`` tag on every code cell of ``solutions/``, see pyproject.toml),
not by a hook here.
"""

from hypothesis import settings

# Two shared cores: a property is judged on its result, never on its speed.
settings.register_profile("course", deadline=None)
settings.load_profile("course")

# The two editions' simulated classes (the real nbgrader grading ten students each) take
# minutes where every other file takes seconds: collected first, they are the first files
# pytest-xdist hands out (``--dist loadfile``), one to each worker, and the rest fills in
# around them.
SLOWEST_FIRST = ("tests/test_teacher_kit.py", "tests/test_teacher_kit_fr.py")


def pytest_collection_modifyitems(items):
    items.sort(key=lambda item: item.nodeid.split("::")[0] not in SLOWEST_FIRST)
