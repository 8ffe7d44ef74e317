"""Checks of forward kinematics in 2D (the session's §1.2): ``forward_kinematics_2d``.

The points are compared with the chain model's own pose (:meth:`ccd.chain.Chain.from_angles`).
"""

from __future__ import annotations

import numpy as np

from ..chain import Chain
from ..messages import say
from ..values import as_array, describe_value
from .formatting import fmt_list, fmt_points, fmt_vector
from .framework import Check, Verdict
from .judging import close, first_hint, hint_from, kind_hint, not_finite_hint
from .report import Case, Hint, random_note

SEED = 1113

# ------------------------------------------------------------------ forward_kinematics_2d
FK_HINTS = "checks.kinematics.fk"
"""The catalogue's section of the hints of ``forward_kinematics_2d`` (``missing_root``,
``effector_only``, ``transposed``, ``root_not_origin``, ``not_accumulated``,
``lengths_ignored``, ``cos_sin_swapped``, ``clockwise``, ``degrees``)."""


def _is_pose(points, lengths, thetas) -> bool:
    """True when `points` are q_0 … e of the chain model of bars `lengths` posed at `thetas`.

    A judgement, not an answer: no function of the check returns the points of a pose (the
    handout's behavioural leak test asks it of every function of the package).
    """
    return close(points, Chain.from_angles(lengths, thetas).points)


def forward_kinematics_cases() -> list[Case]:
    """The clock hand, a straight and a folded chain, Figure 4's chain, then random chains."""
    course = [([1.0], [-np.pi / 2], say("checks.kinematics.note_clock_hand")),
              ([1.0, 1.0, 1.0], [0.0, 0.0, 0.0], say("checks.kinematics.note_straight")),
              ([1.0, 0.8, 0.6, 0.4], [np.pi / 6, np.pi / 4, -np.pi / 3, np.pi / 2],
               say("checks.kinematics.note_four_bars")),
              ([1.0, 1.0], [0.0, np.pi], say("checks.kinematics.note_folded")),
              ([2.0, 0.5], [np.pi / 2, -np.pi / 2], say("checks.kinematics.note_two_lengths"))]
    rng = np.random.default_rng(SEED)
    for _ in range(20):
        n = int(rng.integers(1, 7))
        course.append((list(rng.uniform(0.3, 2.0, n).round(2)),
                       list(rng.uniform(-np.pi, np.pi, n).round(3)), random_note()))
    return [Case(f"forward_kinematics_2d({fmt_list(ls)}, {fmt_list(ts)})",
                 (np.array(ls, dtype=float), np.array(ts, dtype=float)), note)
            for ls, ts, note in course]


def _fk_expected(case: Case) -> str:
    lengths, thetas = case.inputs
    return say("checks.kinematics.expected", count=len(lengths) + 1,
               points=fmt_points(Chain.from_angles(lengths, thetas).points))


def _fk_shape_hint(value, points, n: int) -> tuple[Hint, ...]:
    shape = None if points is None else points.shape
    if value is None or shape is None:
        return kind_hint(value, say("checks.kinematics.wanted", rows=n + 1))
    table = {(n, 2): "missing_root", (2,): "effector_only", (2, n + 1): "transposed"}
    if shape in table:
        return (hint_from(FK_HINTS, table[shape]),)
    return (Hint("wrong_shape", say("checks.kinematics.wrong_shape", rows=n + 1, shape=shape)),)


def _fk_judge(case: Case, args: tuple, value) -> Verdict:
    lengths, thetas = case.inputs
    n, points = len(lengths), as_array(value)
    if points is None or points.shape != (n + 1, 2):
        return Verdict(_fmt_any(value, points), _fk_shape_hint(value, points, n))
    if not np.all(np.isfinite(points)):
        return Verdict(fmt_points(points), not_finite_hint())
    expected = Chain.from_angles(lengths, thetas).points
    if _is_pose(points, lengths, thetas):
        return Verdict(fmt_points(points))
    return Verdict(fmt_points(points), first_hint([
        (hint_from(FK_HINTS, "root_not_origin"), lambda: not close(points[0], [0, 0])),
        (hint_from(FK_HINTS, "not_accumulated"),
         lambda: _is_pose(points, lengths, np.diff(thetas, prepend=0.0))),
        (hint_from(FK_HINTS, "lengths_ignored"),
         lambda: _is_pose(points, np.ones(n), thetas)),
        (hint_from(FK_HINTS, "cos_sin_swapped"), lambda: close(points[:, ::-1], expected)),
        (hint_from(FK_HINTS, "clockwise"), lambda: close(points * [1, -1], expected)),
        (hint_from(FK_HINTS, "degrees"), lambda: any(
            _is_pose(points, lengths, convert(thetas))
            for convert in (np.deg2rad, np.rad2deg))),
        (_first_wrong_point(points, expected), lambda: True)]))


def _fmt_any(value, array) -> str:
    text = describe_value(value)
    if array is not None and 0 < array.ndim <= 2 and array.size <= 24:
        text = say("checks.kinematics.value_and_array", value=text, array=np.array2string(
            array, precision=3, separator=", ").replace("\n", ""))
    return text


def _first_wrong_point(points, expected) -> Hint:
    k = next(i for i in range(len(points)) if not close(points[i], expected[i]))
    name = say("checks.kinematics.the_effector") if k == len(points) - 1 else f"q_{k}"
    return Hint("wrong_point", say("checks.kinematics.wrong_point", name=name,
                                   expected=fmt_vector(expected[k], 3),
                                   yours=fmt_vector(points[k], 3)))


def forward_kinematics_check() -> Check:
    """The check of ``forward_kinematics_2d(lengths, thetas)``."""
    return Check(forward_kinematics_cases(), _fk_expected, _fk_judge)


