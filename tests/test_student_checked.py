"""A function read from notebook 03 that fails its check says so where 04 and 05 use it."""

from pathlib import Path

import jupytext
import numpy as np
import pytest

from ccd.beyond import agreement
from ccd.chain import Chain
from ccd.figures_beyond import convergence_figure
from ccd.messages import speaking
from ccd.student import functions_from, try_it

NOTEBOOKS = Path(__file__).parent.parent / "notebooks"
STRAIGHT = ([0.0, 0.0], [1.0, 0.0], [1.8, 0.0], [2.4, 0.0])
"""04's comparison: a sweep from q_2 of a straight chain toward (0.4, 1.5)."""
ON_04 = (STRAIGHT, (0.4, 1.5), 2)
RIGHT_RECURSION = "    if joint > 0:\n        ccd_step_2d(chain, target, joint - 1)"
ROOT_SKIPPED = "    if joint > 1:\n        ccd_step_2d(chain, target, joint - 1)"
WRONG_SIGN = "    return angle if angle > -np.pi else np.pi"
TOLD = {"en": "ccd_step_2d from 03_ccd_2d.ipynb fails its check: fix it there first",
        "fr": "ccd_step_2d de 03_ccd_2d.ipynb ne passe pas sa vérification\u202f: corrigez-la "
              "d'abord là-bas"}


def saved(folder: Path, name: str, replace: tuple[str, str] | None = None) -> Path:
    """The notebook `name` of the course (its solution), saved as .ipynb in `folder`."""
    text = (NOTEBOOKS / f"{name}.py").read_text()
    if replace is not None:
        assert replace[0] in text
        text = text.replace(*replace)
    path = folder / f"{name}.ipynb"
    jupytext.write(jupytext.reads(text, fmt="py:percent"), path)
    return path


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    """04's comparison and 3D step, and three notebooks 03: right, root skipped, wrong angle."""
    folder = tmp_path_factory.mktemp("course")
    found = functions_from(str(saved(folder, "04_ccd_3d")), "compare_2d_and_3d", "ccd_step_3d",
                           "compute_rotation_3d")
    threes = {}
    for kind, replace in (("right", None), ("root_skipped", (RIGHT_RECURSION, ROOT_SKIPPED)),
                          ("wrong_angle", (WRONG_SIGN, "    return -angle"))):
        place = folder / kind
        place.mkdir()
        threes[kind] = saved(place, "03_ccd_2d", replace)
    return found, threes


def read_03(course, kind: str) -> dict:
    return functions_from(str(course[1][kind]), "compute_angle_2d", "ccd_step_2d")


def test_a_right_03_is_used_as_it_is(course):
    compare, step_3d = course[0]["compare_2d_and_3d"], course[0]["ccd_step_3d"]
    mine = read_03(course, "right")
    assert try_it(compare, mine["ccd_step_2d"], step_3d, *ON_04) is True
    sample = np.random.default_rng(2005).uniform(-3.0, 3.0, size=(20, 2))
    found = agreement(mine["ccd_step_2d"], (1.0, 0.8, 0.6, 0.4), sample, sweeps=10)
    assert found.problem == "" and found.largest_gap < 1e-9


@pytest.mark.parametrize("language", ["en", "fr"])
def test_a_root_skipping_step_from_03_is_named_in_04(course, language):
    compare, step_3d = course[0]["compare_2d_and_3d"], course[0]["ccd_step_3d"]
    mine = read_03(course, "root_skipped")
    with speaking(language):
        status = try_it(compare, mine["ccd_step_2d"], step_3d, *ON_04)
    assert not status.calm and status.text.startswith("✘ " + TOLD[language])


@pytest.mark.parametrize("language", ["en", "fr"])
def test_a_root_skipping_step_from_03_is_named_in_05(course, language):
    step = read_03(course, "root_skipped")["ccd_step_2d"]
    sample = np.random.default_rng(2005).uniform(-3.0, 3.0, size=(20, 2))
    with speaking(language):
        found = agreement(step, (1.0, 0.8, 0.6, 0.4), sample, sweeps=10)
        figure = convergence_figure(step)
    assert found.problem.startswith(TOLD[language])
    said = figure.axes[1].texts[0].get_text().replace("\n", " ")
    assert said.startswith(TOLD[language]) and not figure.axes[1].lines  # no curve drawn


def test_a_step_calling_a_failing_angle_names_the_angle(course):
    mine = read_03(course, "wrong_angle")
    status = try_it(mine["ccd_step_2d"], Chain.straight((1.0, 1.0)), np.array([0.0, 1.5]), 1)
    assert status.text.startswith("✘ compute_angle_2d from 03_ccd_2d.ipynb fails its check")
    assert try_it(mine["compute_angle_2d"], (1.0, 0.0), (0.0, 1.0)).text == status.text
