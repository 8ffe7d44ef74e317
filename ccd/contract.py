"""The course's contract: the functions a student writes, each named once, here.

The notebooks ask for these functions by their fixed names. :data:`CONTRACT` says, for
each, where its check is built (``ccd.check(f)`` finds it by f's name:
:data:`ccd.checks.CHECKS`), how many points its check cell is worth (the build and the
teacher kit: :data:`ccd.course.markers.POINTS`), and which other function of the contract
it calls (a step judged again with the course's own helper:
:data:`ccd.checks.dependencies.HELPERS`). Those three are derived from it.

Examples
--------
>>> [f.name for f in CONTRACT if f.helper == "compute_angle_2d"]
['ccd_step_2d', 'ccd_step_2d_limited']
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Function:
    """One function of the contract.

    Attributes
    ----------
    name : str
        Its name, as the notebook defines it.
    check : str
        Where its check is built: ``"module:function"`` in :mod:`ccd.checks` (an entry
        point's notation, so that this module imports no check).
    points : int
        The points of its check cell, its share of the work: a one-liner 1, a function
        with a special case 2, a loop or a recursion over the chain 3.
    helper : str
        The function of the contract it calls (a step's angle), or "".
    """

    name: str
    check: str
    points: int
    helper: str = ""


CONTRACT = (
    Function("clock_forward", "clock:forward_check", 1),
    Function("clock_inverse", "clock:inverse_check", 2),
    Function("forward_kinematics_2d", "kinematics:forward_kinematics_check", 3),
    Function("compute_angle_2d", "angles:angle_check", 2),
    Function("ccd_step_2d", "steps:step_check_2d", 3, helper="compute_angle_2d"),
    Function("compute_rotation_3d", "angles:rotation_check", 3),
    Function("ccd_step_3d", "steps:step_check_3d", 3, helper="compute_rotation_3d"),
    Function("ccd_step_2d_limited", "limits:limits_check", 3, helper="compute_angle_2d"),
)
"""The functions of the contract, in the order the notebooks ask for them."""
