"""Inverse kinematics with the CCD algorithm: the course's package.

Layers, each using only those before it:

- :mod:`ccd.geometry`, :mod:`ccd.chain` — vectors, rotations, the kinematic chain (numpy);
- :mod:`ccd.drawing`, :mod:`ccd.figures` — the course's figures (matplotlib);
- :mod:`ccd.scenes` — the live scenes (widgets drawn in the browser);
- :mod:`ccd.checks` — ``ccd.check(f)`` for the student's functions;
- :mod:`ccd.course` — building the student and teacher notebooks.
"""

from .chain import Chain
from .student import try_it

__all__ = ["Chain", "check", "try_it"]


def __getattr__(name):
    # ``ccd.check`` is imported on first use, so that ``import ccd`` stays light.
    if name == "check":
        from .checks import check

        return check
    raise AttributeError(f"module 'ccd' has no attribute {name!r}")
