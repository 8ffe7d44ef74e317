"""Inverse kinematics with the CCD algorithm: the course's package.

Its modules are in layers, each using only its own layer and those below it, from the
model (numpy) up to the build of the course. Which module is in which layer is written
once, in pyproject.toml (``[tool.importlinter]``); ``lint-imports`` holds it, and
tests/test_layers.py runs it.
"""

from .chain import Chain
from .messages import use_language
from .student import try_it

__all__ = ["Chain", "check", "try_it", "use_language"]


def __getattr__(name):
    # ``ccd.check`` is imported on first use, so that ``import ccd`` stays light.
    if name == "check":
        from .checks import check

        return check
    raise AttributeError(f"module 'ccd' has no attribute {name!r}")
