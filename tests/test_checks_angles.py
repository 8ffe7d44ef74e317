"""The angle checks and the course's own solutions agree on what a zero vector is."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from wrong_answers import angle_np_sign

from ccd import check
from ccd.checks.angles import _angle_judge, _rotation_judge
from ccd.checks.report import Case
from ccd.student import functions_from

SOLUTIONS = Path(__file__).parent.parent / "solutions"


def random_pairs(rng: np.random.Generator, dim: int, count: int):
    """Pairs of vectors of magnitudes 1e-6 … 1e6, a third of them parallel or opposite."""
    for k in range(count):
        size = 10.0 ** rng.uniform(-6, 6, 2)
        a, b = rng.normal(size=dim) * size[0], rng.normal(size=dim) * size[1]
        yield a, (a * rng.uniform(-3, 3) if k % 3 == 0 else b)


def test_the_check_accepts_the_solution_of_compute_angle_2d_at_every_scale():
    solution = functions_from(str(SOLUTIONS / "03_ccd_2d.ipynb"), "compute_angle_2d")
    angle = solution["compute_angle_2d"]
    rng = np.random.default_rng(2026)
    for a, b in random_pairs(rng, 2, 2000):
        verdict = _angle_judge(Case("", (a, b)), (a, b), angle(a.copy(), b.copy()))
        assert verdict.passed, (a, b, verdict.hints)


def test_the_check_accepts_the_solution_of_compute_rotation_3d_at_every_scale():
    solution = functions_from(str(SOLUTIONS / "04_ccd_3d.ipynb"), "compute_rotation_3d")
    rotation = solution["compute_rotation_3d"]
    rng = np.random.default_rng(2027)
    for a, b in random_pairs(rng, 3, 2000):
        axis, angle = rotation(a.copy(), b.copy())
        assert np.all(np.isfinite(axis)) and np.isfinite(angle)
        verdict = _rotation_judge(Case("", (a, b)), (a, b), (axis, angle))
        assert verdict.passed, (a, b, verdict.hints)


def test_the_solution_never_returns_nan_for_tiny_parallel_vectors():
    rotation = functions_from(str(SOLUTIONS / "04_ccd_3d.ipynb"),
                              "compute_rotation_3d")["compute_rotation_3d"]
    for scale in (1e-160, 1e-12, 1e-8):
        axis, angle = rotation(np.array([scale, 0.0, 0.0]), np.array([2 * scale, 0.0, 0.0]))
        assert np.all(np.isfinite(axis)) and np.isfinite(angle)


def test_np_sign_copied_from_notebook_01_is_linked_back_to_sgn_of_zero():
    report = check(angle_np_sign)
    assert report.hint_codes == ("sign_of_zero",)
    assert "sgn(0) = 1" in report.main_hint.message
