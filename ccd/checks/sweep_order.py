"""Judging the sweep order q_joint, q_joint−1, …, q_0 of a CCD step: one judge, one wording.

A CCD step turns q_joint, then q_joint−1, …, down to the root q_0, each joint once. The
checks of ``ccd_step_2d``, ``ccd_step_3d`` and ``ccd_step_2d_limited`` judge the order of
the recorded turns here. Each says only when a joint may be left out: when it needs no
turn (for the limited step, when its limited turn is 0) on the chain as the turns before
it left it.

Examples
--------
>>> start = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
>>> sweep = walk(start, [], 1, lambda points, j: False)
>>> sweep.missing
(1, 0)
>>> order_hint(sweep, start, np.array([0.0, 2.0]))
Hint(code='nothing_turned', message='Your step turned no joint: call chain.rotate_around for each joint, from q_1 down to q_0.')
"""  # noqa: E501

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np

from ..messages import say
from ..recording import Rotation
from .judging import hint_from
from .report import Hint

CLOSE = 0.05
"""A step that stopped with |p_e p_t| below this fraction of the chain's reach stopped
because it was close (an ε test inside the step)."""

STOPPED = frozenset({"root_skipped", "stopped_early", "missing_joints", "no_recursion"})
"""The codes of a step that turned q_joint, q_joint−1, … but stopped before q_0."""

sweep_hint = partial(hint_from, "checks.sweep_order")
"""The hint `code` on the order of the turns, its message ``checks.sweep_order.<code>``."""


@dataclass(frozen=True)
class Sweep:
    """The recorded turns matched with the sweep q_joint, …, q_0.

    `turned` are the joints the step turned, in its order; `matched` the turns that follow
    the sweep, `missing` the joints it left out that needed a turn, `extra` the turns left
    over once the sweep reached q_0.
    """

    joint: int
    turned: tuple[int, ...]
    matched: tuple[Rotation, ...]
    missing: tuple[int, ...]
    extra: tuple[Rotation, ...]

    @property
    def right(self) -> bool:
        """True when the step turned the joints it had to, in the sweep's order."""
        return not self.missing and not self.extra


def walk(start, rotations: list[Rotation], joint: int,
         needs_no_turn: Callable[[np.ndarray, int], bool]) -> Sweep:
    """Match the recorded `rotations` with q_joint, …, q_0.

    A joint the step left out is missing unless ``needs_no_turn(points, j)``, `points`
    being the chain's points as the turns before it left them.
    """
    matched, missing, points, k = [], [], np.asarray(start, dtype=float), 0
    for j in range(joint, -1, -1):
        if k < len(rotations) and rotations[k].joint == j:
            matched.append(rotations[k])
            points, k = rotations[k].after, k + 1
        elif not needs_no_turn(points, j):
            missing.append(j)
    return Sweep(joint, tuple(r.joint for r in rotations), tuple(matched), tuple(missing),
                 tuple(rotations[k:]))


def order_hint(sweep: Sweep, start, target) -> Hint | None:
    """The hint on the order of the turns, or None when it is right."""
    if sweep.right:
        return None
    turned, joint = list(sweep.turned), sweep.joint
    mine, wanted = joint_list(turned), expected_order(joint)
    if not turned:
        return sweep_hint("nothing_turned", joint=joint)
    if max(turned) > joint:
        return sweep_hint("joint_ignored", first=max(turned), joint=joint)
    if len(set(turned)) < len(turned):
        return sweep_hint("same_joint_twice", mine=mine, wanted=wanted)
    if joint > 0 and turned == list(range(joint + 1)):
        return sweep_hint("from_root", mine=mine, wanted=wanted)
    if not sweep.extra and all(j < min(turned) for j in sweep.missing):
        return _stopped_hint(sweep, start, target)
    return sweep_hint("wrong_order", mine=mine, wanted=wanted)


def _stopped_hint(sweep: Sweep, start, target) -> Hint:
    """The hint for a sweep that stopped before q_0."""
    start = np.asarray(start, dtype=float)
    reach = float(np.sum(np.linalg.norm(np.diff(start, axis=0), axis=1)))
    if np.linalg.norm(sweep.matched[-1].after[-1] - target) < CLOSE * reach:
        return sweep_hint("stopped_early")
    if sweep.missing == (0,):
        return sweep_hint("root_skipped")
    if len(sweep.turned) == 1:
        return no_recursion_hint(sweep.joint)
    return sweep_hint("missing_joints", mine=joint_list(sweep.turned))


def no_recursion_hint(joint: int) -> Hint:
    """The hint for a step that turned q_joint only: it names the idea (go on with the joint
    before), never the call that does it."""
    return sweep_hint("no_recursion", joint=joint)


def expected_order(joint: int) -> str:
    """The joints a step turns, in its order.

    Examples
    --------
    >>> expected_order(2)
    'q_2, q_1, q_0'
    """
    return joint_list(range(joint, -1, -1))


LISTED = 12
"""At most this many turns are named in a hint (a step that loops may make hundreds)."""


def joint_list(joints) -> str:
    """The joints named q_j, in the given order (the catalogue's word when there is none),
    the first :data:`LISTED` of them when there are more.

    Examples
    --------
    >>> joint_list([1, 2]), joint_list([])
    ('q_1, q_2', 'nothing')
    >>> joint_list([1, 0] * 10)[-22:]
    'q_1, q_0, … and 8 more'
    """
    joints = list(joints)
    named = ", ".join(f"q_{j}" for j in joints[:LISTED]) or say("checks.sweep_order.nothing")
    return named + (say("checks.sweep_order.more", count=len(joints) - LISTED)
                    if len(joints) > LISTED else "")
