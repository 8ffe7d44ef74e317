"""Tests of ccd.replay: the rotation-by-rotation replay widget."""

import subprocess
import sys

import ipywidgets as widgets
import numpy as np
import pytest

from ccd import figures
from ccd.chain import Chain
from ccd.replay import RotationReplay, message_widget, replay_figure_9, replay_step


def shown_png(replay):
    (output,) = replay.output.outputs
    return output["data"]["image/png"]


def test_replay_figure_9_starts_on_the_initial_pose():
    replay = replay_figure_9()
    assert replay.n_rotations == 6
    assert (replay.slider.min, replay.slider.max, replay.slider.value) == (0, 6, 0)
    assert replay.label.value.startswith("initial pose")
    assert shown_png(replay)


def test_next_and_previous_move_one_rotation_and_stop_at_the_ends():
    replay = replay_figure_9()
    replay.previous.click()
    assert replay.slider.value == 0
    for _ in range(8):
        replay.next.click()
    assert replay.slider.value == 6
    assert replay.label.value == "rotation 6 of 6: q₀, α = 4.1°"
    replay.previous.click()
    assert replay.slider.value == 5 and replay.label.value.startswith("rotation 5 of 6: q₁")


def test_each_panel_shows_the_rotated_joint_alpha_and_the_distance():
    replay = replay_figure_9()
    for k, (joint, _) in enumerate(figures.FIGURE_9_ROTATIONS, start=1):
        texts = [t.get_text() for t in replay.figure(k).axes[0].texts]
        assert f"$q_{{{joint}}}$" in texts and r"$\alpha$" in texts
        assert any(t.startswith("$|p_e p_t| =") for t in texts)


def test_figure_out_of_range_is_refused():
    with pytest.raises(ValueError, match="from 0 to 6"):
        replay_figure_9().figure(7)


def test_an_empty_replay_needs_the_initial_points():
    with pytest.raises(ValueError, match="start"):
        RotationReplay([], (1, 1))
    assert RotationReplay([], (1, 1), start=[[0, 0], [1, 0]]).slider.max == 0


def turn_every_joint_a_little(chain, target, joint):
    """Not a CCD: a recursive step of the right shape, turning each joint by 0.1."""
    chain.rotate_around(joint, 0.1)
    if joint > 0:
        turn_every_joint_a_little(chain, target, joint - 1)


def test_replay_step_records_the_students_rotations_without_moving_the_chain():
    chain = Chain.straight([1.0, 1.0, 1.0])
    replay = replay_step(turn_every_joint_a_little, chain, (1.0, 1.0), sweeps=2)
    assert isinstance(replay, RotationReplay)
    assert [r.joint for r in replay.rotations] == [2, 1, 0, 2, 1, 0]
    assert all(r.angle == 0.1 for r in replay.rotations)
    np.testing.assert_array_equal(chain.points, Chain.straight([1.0, 1.0, 1.0]).points)


def unwritten(chain, target, joint):
    raise NotImplementedError


def goes_past_the_root(chain, target, joint):
    chain.rotate_around(joint, 0.1)
    goes_past_the_root(chain, target, joint - 1)


def does_nothing(chain, target, joint):
    pass


@pytest.mark.parametrize("step, expected", [
    (unwritten, "not implemented yet"),
    (goes_past_the_root, "did the recursion go past the root"),
    (does_nothing, "made no rotation"),
])
def test_replay_step_shows_the_students_mistake_in_place(step, expected):
    widget = replay_step(step, Chain.straight([1.0, 1.0]), (1.0, 1.0))
    assert isinstance(widget, widgets.HTML)
    assert expected in widget.value


@pytest.mark.parametrize("sweeps", [0, -1, 1.5, True])
def test_replay_step_wants_a_positive_number_of_sweeps(sweeps):
    with pytest.raises(ValueError, match="sweeps"):
        replay_step(does_nothing, Chain.straight([1.0]), (1.0, 0.0), sweeps=sweeps)


def test_message_widget_escapes_html():
    assert "&lt;b&gt;" in message_widget("<b>").value


def test_importing_the_replay_loads_no_scene_and_no_anywidget():
    code = ("import sys, ccd.replay; print(sorted(m for m in sys.modules "
            "if m == 'anywidget' or m.startswith('ccd.scenes')))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True)
    assert result.stdout.strip() == "[]"


def test_replay_step_stops_an_endless_step():
    def endless(chain, target, joint):
        while True:
            pass

    widget = replay_step(endless, Chain.straight([1.0, 1.0]), (1.0, 1.0))
    assert isinstance(widget, widgets.HTML) and "ran longer than its time limit" in widget.value
