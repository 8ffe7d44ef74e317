"""Inverse kinematics with the CCD algorithm: the course's package.

Layers, from the bottom up; each uses only its own and those below it (a test holds it,
tests/test_layers.py):

- the model (numpy): :mod:`ccd.messages` (the words shown, in the notebook's language),
  :mod:`ccd.geometry`, :mod:`ccd.chain`, :mod:`ccd.watch`,
  :mod:`ccd.palette`, :mod:`ccd.values` (reading what a student's function returned);
- :mod:`ccd.recording` (a chain that records its rotations), :mod:`ccd.sandbox` (the one
  guarded call of the student's code), :mod:`ccd.solvers` (batch CCD, FABRIK, damped least
  squares, the two-bar chain: references for comparisons);
- drawing (matplotlib): :mod:`ccd.drawing` and its ``drawing_3d``, ``drawing_watch``,
  ``drawing_labels``; :mod:`ccd.figures`, Figures 1–9 of the practical session;
- what a notebook shows of the student's functions: :mod:`ccd.student` (``try_it``,
  ``functions_from``), :mod:`ccd.replay`, and :mod:`ccd.offline` (the calm notice a widget
  shows without its kernel);
- :mod:`ccd.scenes` — the live scenes (widgets drawn in the browser);
- :mod:`ccd.checks` — ``ccd.check(f)`` for the student's functions;
- :mod:`ccd.course` — building the student and teacher notebooks, the command line.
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
