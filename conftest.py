"""Repository-wide pytest configuration.

Which notebook outputs nbval compares is said by the notebooks themselves (the
``nbval-check-output`` tag on every code cell of ``solutions/``, see pyproject.toml),
not by a hook here.
"""

from hypothesis import settings

# Two shared cores: a property is judged on its result, never on its speed.
settings.register_profile("course", deadline=None)
settings.load_profile("course")
