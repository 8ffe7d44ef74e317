"""The live scenes of the course, drawn in the browser by one canvas component.

- :class:`WatchScene` — the watch of notebook 01 (``clock_forward``, ``clock_inverse``);
- :class:`TeachPanel` — a chain drawn by ``forward_kinematics_2d`` with one slider per θ_i;
- :class:`ChainScene2D`, :class:`ChainScene3D` — the student's CCD step chasing a target,
  once per frame, the target moved by sliders and the keyboard;
- :class:`RaceScene2D` — the student's CCD, FABRIK and damped least squares chasing one
  target (notebook 05); :class:`LimitsScene2D` — the student's CCD with joint limits.

Each is an ipywidgets box: make it the last expression of a cell to show it.
"""

from .chain_scenes import ChainScene2D, ChainScene3D
from .limits import LimitsScene2D
from .race import RaceScene2D
from .teach import TeachPanel
from .watch import WatchScene

__all__ = ["ChainScene2D", "ChainScene3D", "LimitsScene2D", "RaceScene2D", "TeachPanel",
           "WatchScene"]
