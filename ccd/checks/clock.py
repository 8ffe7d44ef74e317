"""Checks of the clock hand (the session's §1.1): ``clock_forward`` and ``clock_inverse``.

The expected points come from the chain engine (a one-bar chain turned by θ),
the expected angles from properties: f(f⁻¹(p)) = p, θ ∈ (−π, π], sgn(0) = 1: one
angle per point, π (not −π) at (−1, 0).
"""

from __future__ import annotations

import numpy as np

from ..chain import Chain
from ..messages import say
from ..values import as_array, as_number, describe_value
from ..watch import watch_time
from .formatting import fmt_angle, fmt_call_angle, fmt_number, fmt_vector
from .framework import Check, Verdict, relabel
from .judging import close, first_hint, hint_from, kind_hint, not_finite_hint
from .report import Case, CaseResult, random_note

SEED = 2013

FORWARD_HINTS = "checks.clock.forward"
"""The catalogue's section of the hints of ``clock_forward`` (``cos_sin_swapped``,
``clockwise``, ``degrees``, ``wrong_point``)."""

INVERSE_HINTS = "checks.clock.inverse"
"""The catalogue's section of the hints of ``clock_inverse`` (``sign_reversed``,
``half_circle``, ``degrees``, ``atan_quadrant``, ``arcsin_left_half``, ``out_of_range``,
``sgn_zero``, ``wrong_angle``)."""


def hand_point(theta: float) -> np.ndarray:
    """The end of a one-bar chain of length 1 turned by `theta` about its root (the engine).

    Examples
    --------
    >>> np.round(hand_point(-np.pi / 2), 12)
    array([ 0., -1.])
    """
    hand = Chain.straight([1.0])
    hand.rotate_around(0, float(theta))
    return hand.effector


# ------------------------------------------------------------------ clock_forward
def forward_cases() -> list[Case]:
    """θ = 0 (2:15), −π/2 (2:30), … from the course, then seeded random angles in [−2π, 2π)."""
    course = [(0.0, say("checks.clock.note_2h15")),
              (-np.pi / 2, say("checks.clock.note_2h30")),
              (np.pi / 2, say("checks.clock.note_2h00")),
              (np.pi, say("checks.clock.note_half_turn_back", time=watch_time(np.pi))),
              (-2 * np.pi, say("checks.clock.note_domain_start")),
              (3 * np.pi / 4, "θ = 3π/4")]
    rng = np.random.default_rng(SEED)
    randoms = [(round(float(t), 3), random_note())
               for t in rng.uniform(-2 * np.pi, 2 * np.pi, 30)]
    return [Case(f"clock_forward({fmt_call_angle(t)})", (t,), note) for t, note in course + randoms]


def _forward_expected(case: Case) -> str:
    return say("checks.clock.forward_expected", point=fmt_vector(hand_point(case.inputs[0])))


def _forward_judge(case: Case, args: tuple, value) -> Verdict:
    theta = case.inputs[0]
    point = as_array(value, (2,))
    if point is None:
        return Verdict(describe_value(value), kind_hint(value, say("checks.clock.forward_wanted")))
    if not np.all(np.isfinite(point)):
        return Verdict(fmt_vector(point), not_finite_hint())
    expected = hand_point(theta)
    return Verdict(fmt_vector(point), () if close(point, expected) else first_hint([
        (hint_from(FORWARD_HINTS, "cos_sin_swapped"), lambda: close(point[::-1], expected)),
        (hint_from(FORWARD_HINTS, "clockwise"), lambda: close(point * [1, -1], expected)),
        (hint_from(FORWARD_HINTS, "degrees"), lambda: close(point, hand_point(np.deg2rad(theta)))
         or close(point, hand_point(np.rad2deg(theta)))),
        (hint_from(FORWARD_HINTS, "wrong_point"), lambda: True)]))


def forward_check() -> Check:
    """The check of ``clock_forward(theta)``."""
    return Check(forward_cases(), _forward_expected, _forward_judge)


# ------------------------------------------------------------------ clock_inverse
def inverse_cases() -> list[Case]:
    """Points of the unit circle: the watch's times, y = 0 (sgn(0) = 1), random angles."""
    s = np.sqrt(0.5)
    course = [((0.0, -1.0), say("checks.clock.note_set_2h30")),
              ((1.0, 0.0), say("checks.clock.note_y_zero", time=watch_time(0.0))),
              ((-1.0, 0.0), say("checks.clock.note_y_zero", time=watch_time(np.pi))),
              ((0.0, 1.0), str(watch_time(np.pi / 2))),
              ((s, -s), say("checks.clock.note_half_way")),
              ((-s, s), "x < 0, y > 0"), ((-s, -s), "x < 0, y < 0")]
    rng = np.random.default_rng(SEED + 1)
    angles = rng.uniform(-np.pi, np.pi, 30)
    randoms = [((float(np.cos(t)), float(np.sin(t))), random_note()) for t in angles]
    return [Case(f"clock_inverse({fmt_number(x)}, {fmt_number(y)})", (x, y), note)
            for (x, y), note in course + randoms]


def _inverse_expected(case: Case) -> str:
    x, y = case.inputs
    return say("checks.clock.inverse_expected", point=fmt_vector((x, y)))


ROUNDING = 1e-9
"""How far past π an angle may come back by rounding (``np.arccos(-1)`` is π exactly)."""


def in_inverse_range(theta: float) -> bool:
    """Whether `theta` is in (−π, π], the range of the session's f⁻¹ = acos(x)·sgn(y).

    With sgn(0) = 1, f⁻¹ gives π at (−1, 0), never −π: one angle per point of the circle,
    the same rule as ``compute_angle_2d``'s (−π, π]. An angle within rounding of −π is −π.

    Examples
    --------
    >>> in_inverse_range(np.pi), in_inverse_range(-np.pi), in_inverse_range(-3.14)
    (True, False, True)
    """
    return -np.pi + ROUNDING < theta <= np.pi + ROUNDING


def _points_at(theta: float, x: float, y: float) -> bool:
    return close([np.cos(theta), np.sin(theta)], [x, y])


def _inverse_judge(case: Case, args: tuple, value) -> Verdict:
    x, y = case.inputs
    theta = as_number(value)
    if theta is None:
        return Verdict(describe_value(value), kind_hint(value, say("checks.clock.inverse_wanted")))
    got = say("checks.clock.inverse_got", angle=fmt_angle(theta),
              point=fmt_vector((np.cos(theta), np.sin(theta))))
    if not np.isfinite(theta):
        return Verdict(got, not_finite_hint())
    right_point = _points_at(theta, x, y)
    if right_point and in_inverse_range(theta):
        return Verdict(got)
    return Verdict(got, first_hint([
        (hint_from(INVERSE_HINTS, "out_of_range"), lambda: right_point and not (
            -np.pi - ROUNDING <= theta <= np.pi + ROUNDING)),
        (hint_from(INVERSE_HINTS, "sgn_zero"), lambda: y == 0 and (right_point or theta == 0)),
        (hint_from(INVERSE_HINTS, "sign_reversed"), lambda: _points_at(-theta, x, y)),
        (hint_from(INVERSE_HINTS, "degrees"), lambda: _points_at(np.deg2rad(theta), x, y)),
        (hint_from(INVERSE_HINTS, "arcsin_left_half"), lambda: x < 0 < abs(y)
         and _points_at(theta, -x, y)),
        (hint_from(INVERSE_HINTS, "atan_quadrant"), lambda: _points_at(theta + np.pi, x, y)),
        (hint_from(INVERSE_HINTS, "wrong_angle"), lambda: True)]))


def _inverse_refine(results: list[CaseResult]) -> list[CaseResult]:
    """Name the mistakes that only show on all the cases together (half circles)."""
    return _left_half_refine(_lower_half_refine(results))


def _lower_half_refine(results: list[CaseResult]) -> list[CaseResult]:
    """Wrong sign for y < 0 only, right for y > 0: acos(x) without sgn(y)."""
    reversed_ = [r for r in results if "sign_reversed" in r.codes]
    only_lower = reversed_ and all(r.case.inputs[1] < 0 for r in reversed_)
    upper_ok = any(r.passed and r.case.inputs[1] > 0 for r in results)
    if only_lower and upper_ok:
        return relabel(results, "sign_reversed", hint_from(INVERSE_HINTS, "half_circle"))
    return results


def _left_half_refine(results: list[CaseResult]) -> list[CaseResult]:
    """Mirrored across Oy for x < 0: then θ = 0 at (-1, 0) is that mistake too, not sgn(0).

    An arcsin-based answer gives 0 at (-1, 0), as np.sign(0) = 0 would; the
    other points of the left half of the circle tell the two apart.
    """
    if not any("arcsin_left_half" in r.codes for r in results):
        return results
    arcsin = hint_from(INVERSE_HINTS, "arcsin_left_half")
    return [relabel([r], "sgn_zero", arcsin)[0] if r.case.inputs[0] < 0 else r for r in results]


def inverse_check() -> Check:
    """The check of ``clock_inverse(x, y)``."""
    return Check(inverse_cases(), _inverse_expected, _inverse_judge, refine=_inverse_refine)
