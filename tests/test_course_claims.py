"""What the prose of 03 and 04 says about a run is what the course's own solutions compute.

The solutions are taken from the notebooks' sources (the code between the nbgrader markers),
so that a rewording of a sentence or a change of a solution cannot drift from the other.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ccd import Chain
from ccd.course.notebooks import read_source

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
FUNCTIONS = ("compute_angle_2d", "ccd_step_2d", "compute_rotation_3d", "ccd_step_3d")


def _cells(name, language="en"):
    folder = NOTEBOOKS if language == "en" else NOTEBOOKS / language
    return read_source(folder / name).cells


def _prose(name, language):
    return "\n".join(cell.source for cell in _cells(name, language) if cell.cell_type == "markdown")


@pytest.fixture(scope="module")
def course():
    """The solutions of 03 and 04, run in one namespace (04's step calls 04's rotation)."""
    namespace = {"np": np}
    for name in ("03_ccd_2d.py", "04_ccd_3d.py"):
        for cell in _cells(name):
            if cell.cell_type == "code" and any(f"def {f}(" in cell.source for f in FUNCTIONS):
                exec(cell.source, namespace)  # the course's own solution
    return namespace


def test_turning_q1_moves_what_the_answer_of_3_1_says(course):
    chain = Chain.straight([1.0, 1.0, 1.0])
    chain.rotate_around(1, np.pi / 2)
    assert np.allclose(chain.points, [[0, 0], [1, 0], [1, 1], [1, 2]])


def test_the_first_rotation_of_the_3d_sweep_of_4_2(course):
    chain = Chain.straight([1.0, 1.0, 1.0], dim=3)
    axis, angle = course["compute_rotation_3d"]([1.0, 0, 0], [0, 0, 1.0])
    assert np.allclose(axis, [0, -1, 0]) and angle == pytest.approx(np.pi / 2)
    course["ccd_step_3d"](chain, np.array([2.0, 0.0, 1.0]), 2)
    assert np.allclose(chain.points, [[0, 0, 0], [1, 0, 0], [2, 0, 0], [2, 0, 1]])


def _both_steps(course, points, target, joint):
    flat = Chain.from_points(points)
    space = Chain.from_points([[x, y, 0.0] for x, y in points])
    course["ccd_step_2d"](flat, np.array(target, dtype=float), joint)
    course["ccd_step_3d"](space, np.array([*target, 0.0]), joint)
    return flat.points, space.points


def test_a_flat_sweep_turns_the_chain_as_the_2d_step_does(course):
    flat, space = _both_steps(course, [[0, 0], [1, 0], [1.8, 0], [2.4, 0]], (0.4, 1.5), 2)
    assert np.allclose(space[:, :2], flat) and np.allclose(space[:, 2], 0)


@pytest.mark.parametrize("language", ["en", "fr"])
def test_opposite_vectors_give_the_same_effector_and_the_mirrored_pose(course, language):
    flat, space = _both_steps(course, [[0, 0], [1, 0], [1, 1], [2, 1]], (0.0, -1.0), 1)
    assert np.allclose(flat[-1], [0, -1]) and np.allclose(space[-1], [0, -1, 0])
    assert np.allclose(flat[2], [1, -1]) and np.allclose(space[2], [0, 0, 0])
    axis, angle = course["compute_rotation_3d"]([1.0, 1.0, 0.0], [-1.0, -1.0, 0.0])
    assert np.allclose(axis, np.array([1, -1, 0]) / np.sqrt(2)) and angle == pytest.approx(np.pi)
    prose = _prose("04_ccd_3d.py", language)
    quoted = {"en": (r"$(0, 0)$", r"$(1, -1)$", r"(1, -1, 0)/\sqrt 2"),  # French: ";" between
              "fr": (r"$(0\,; 0)$", r"$(1\,; -1)$", r"(1\,; -1\,; 0)/\sqrt 2")}  # coordinates
    assert all(point in prose for point in quoted[language])
    assert "simpler than 2D" not in prose and "plus simple qu'en 2D" not in prose
