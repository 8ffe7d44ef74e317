"""Inverse-kinematics solvers of the course, for teachers and for notebook 05 (pure numpy).

- :mod:`ccd.solvers.ccd` — the reference CCD on a :class:`~ccd.chain.Chain` (2D, 3D),
  imported from its module only (``from ccd.solvers.ccd import solve_ccd``): it answers
  notebooks 03 and 04, so a handout can leave that one file out;
- :mod:`ccd.solvers.batch` — CCD for many targets at once (2D), and the distance map;
- :mod:`ccd.solvers.fabrik` — FABRIK (Aristidou & Lasenby, 2011), 2D and 3D;
- :mod:`ccd.solvers.dls` — damped least squares, Δθ = Jᵀ(JJᵀ + λ²I)⁻¹ e (2D);
- :mod:`ccd.solvers.analytic` — the two-bar chain by the law of cosines;
- :mod:`ccd.solvers.result` — :class:`IKSolution`, what every solve returns.

These are reference solutions: the checks of ``ccd.check`` never import them (they
judge a student's function by its properties).
"""

from .analytic import TwoBarSolutions, two_bar_solutions, two_bar_workspace
from .batch import BatchCCD, DistanceMap, batch_ccd, distance_map
from .dls import dls_step, dls_update, effector_jacobian, solve_dls
from .fabrik import fabrik_iteration, fabrik_step, solve_fabrik
from .result import IKSolution

__all__ = [
    "BatchCCD", "DistanceMap", "IKSolution", "TwoBarSolutions",
    "batch_ccd", "distance_map", "dls_step", "dls_update", "effector_jacobian",
    "fabrik_iteration", "fabrik_step", "solve_dls", "solve_fabrik", "two_bar_solutions",
    "two_bar_workspace",
]
