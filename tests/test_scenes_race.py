"""Notebook 05's live scenes without a browser: the race of three solvers, the joint limits."""

from __future__ import annotations

import asyncio
from pathlib import Path

import numpy as np
import pytest

import ccd.scenes
from ccd.palette import scene_colours
from ccd.scenes.limits import LimitsScene2D
from ccd.scenes.race import COLOURS, REACHED, RaceScene2D
from ccd.solvers.ccd import ccd_step_2d, ccd_step_2d_limited


def unwritten(chain, target, joint, *limits):
    raise NotImplementedError


def run(scene, frames: int) -> None:
    for _ in range(frames):
        scene.step()


# ------------------------------------------------------------------ the race
def test_the_three_solvers_reach_the_same_reachable_target():
    scene = RaceScene2D(ccd_step_2d, play=False)
    run(scene, 60)
    assert all(d < REACHED for d in scene.distances().values())
    frames = scene.frames_to_reach()
    assert set(frames) == {"ccd", "fabrik", "dls"}
    assert all(isinstance(f, int) and 0 < f <= 60 for f in frames.values())
    for chain in scene.chains().values():  # three chains of the same bars, root in place
        assert np.allclose(chain.lengths, [1.0, 0.8, 0.6, 0.4])
        assert np.allclose(chain.root, 0.0)


def test_the_frame_carries_every_chain_and_a_readout_per_solver():
    scene = RaceScene2D(ccd_step_2d, play=False)
    scene.step()
    frame = scene.canvas.frame
    assert len(frame["rivals"]) == 2 and len(frame["racers"]) == 3
    assert {r["colour"] for r in frame["racers"]} <= set(scene_colours())
    assert set(COLOURS.values()) <= set(scene.canvas.config["colours"])
    assert frame["points"] == np.array(scene.chain.points).tolist()
    lines = " ".join(frame["lines"])
    assert "CCD (yours)" in lines and "FABRIK" in lines and "damped least squares" in lines
    assert scene.canvas.kind == "race"


def test_a_key_moves_the_one_target_and_restarts_the_race():
    scene = RaceScene2D(ccd_step_2d, play=False)
    run(scene, 40)
    before = scene.target
    scene.press("left")
    assert np.allclose(scene.target, before + [-0.05, 0.0])
    assert scene.frames_to_reach()["fabrik"] is None  # not within ε of the new target yet
    scene.sliders[1].value = 0.5
    assert scene.target[1] == 0.5
    run(scene, 40)
    assert scene.frames_to_reach()["fabrik"] is not None


def test_reset_straightens_the_three_chains():
    scene = RaceScene2D(ccd_step_2d, play=False)
    run(scene, 5)
    scene.reset()
    assert scene.frame_count == 0
    for chain in scene.chains().values():
        assert np.allclose(chain.points[:, 1], 0.0)


def test_an_unwritten_step_pauses_the_race_with_the_calm_message():
    scene = RaceScene2D(unwritten, play=False)
    scene.step()
    assert not scene.playing and "not implemented yet" in scene.banner
    assert scene.canvas.frame["calm"] is True


def test_a_raising_step_pauses_the_race_and_names_its_line():
    def ccd_step_2d(chain, target, joint):
        return 1 / 0

    scene = RaceScene2D(ccd_step_2d, play=False)
    scene.step()
    assert "ZeroDivisionError" in scene.banner and "1 / 0" in scene.banner


def test_the_race_rests_only_once_every_solver_is_still():
    async def main():
        scene = RaceScene2D(ccd_step_2d, play=True)
        scene.canvas.send = lambda content, buffers=None: None
        for _ in range(6):
            scene.canvas.receive({"type": "beat", "id": "test"})
            await asyncio.sleep(0.5)
        resting = scene.resting
        scene.pause()
        return resting, scene

    scene_resting, scene = asyncio.run(main())
    assert scene_resting
    assert all(d < REACHED for d in scene.distances().values())


# ------------------------------------------------------------------ the limits
def test_the_limits_scene_keeps_every_joint_within_its_limits():
    scene = LimitsScene2D(ccd_step_2d_limited, lower=[-0.5] * 4, upper=[0.5] * 4,
                          target=(-1.0, -1.0), play=False)
    run(scene, 30)
    assert scene.banner == ""
    assert np.all(np.abs(scene.chain.thetas) <= 0.5 + 1e-9)
    assert scene.distance > 0.1  # reachable without limits, not with them
    assert scene.canvas.config["limits"] == [[-0.5, 0.5]] * 4
    assert scene.canvas.kind == "limits"


def test_a_step_that_ignores_the_limits_is_stopped_with_a_sentence():
    scene = LimitsScene2D(lambda chain, target, joint, lower, upper: ccd_step_2d(
        chain, target, joint), lower=[-0.5] * 4, upper=[0.5] * 4, target=(-1.0, -1.0),
        play=False)
    scene.step()
    assert not scene.playing and "leave its limits" in scene.banner
    assert np.allclose(scene.chain.points[:, 1], 0.0)  # the chain as before the frame


def test_the_limits_scene_is_calm_for_an_unwritten_step():
    scene = LimitsScene2D(unwritten, play=False)
    scene.step()
    assert "not implemented yet" in scene.banner


@pytest.mark.parametrize("lower, upper", [([-4.0] * 4, [1.0] * 4), ([0.1] * 4, [1.0] * 4),
                                          ([-1.0] * 3, [1.0] * 3), ([1.0] * 4, [-1.0] * 4),
                                          ([np.nan] * 4, [1.0] * 4)])
def test_bad_limits_are_refused_with_what_was_expected(lower, upper):
    with pytest.raises(ValueError, match="limits"):
        LimitsScene2D(ccd_step_2d_limited, lower=lower, upper=upper, play=False)


def test_scene_js_has_one_drawing_mode_per_new_scene():
    source = (Path(ccd.scenes.__file__).parent / "static" / "scene.js").read_text()
    assert "  race: {" in source and "  limits: {" in source
    assert "draw: drawRace" in source and "draw: drawLimits" in source
