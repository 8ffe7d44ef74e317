"""Tests of ccd.replay: the rotation-by-rotation replay widget."""

import base64
import html
import re

import ipywidgets as widgets
import numpy as np
import pytest

from ccd import figures
from ccd.chain import Chain
from ccd.palette import PALETTE
from ccd.replay import ReplayMessage, RotationReplay, replay_figure_9, replay_step


def shown_png(replay):
    """The PNG the replay shows (in its ``<img>``), checked to carry its sentence."""
    (output,) = replay.output.outputs
    image = output["data"]["text/html"]
    assert f'alt="{html.escape(output["data"]["text/plain"])}"' in image
    return base64.b64decode(re.search(r'src="data:image/png;base64,([^"]+)"', image)[1])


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


@pytest.mark.parametrize("step, expected, calm", [
    (unwritten, "not implemented yet", True),
    (goes_past_the_root, "did the recursion go past the root", False),
    (does_nothing, "made no rotation", False),
])
def test_replay_step_shows_the_students_mistake_in_place(step, expected, calm):
    message = replay_step(step, Chain.straight([1.0, 1.0]), (1.0, 1.0))
    assert isinstance(message, ReplayMessage) and not isinstance(message, widgets.Widget)
    assert expected in message.text and expected in message._repr_html_()
    assert message.calm is calm


def test_a_step_not_written_yet_is_calm_blue_and_a_mistake_red():
    calm = replay_step(unwritten, Chain.straight([1.0, 1.0]), (1.0, 1.0))._repr_html_()
    wrong = replay_step(does_nothing, Chain.straight([1.0, 1.0]), (1.0, 1.0))._repr_html_()
    assert PALETTE.calm in calm and PALETTE.error not in calm
    assert PALETTE.error in wrong and PALETTE.calm not in wrong


@pytest.mark.parametrize("sweeps", [0, -1, 1.5, True])
def test_replay_step_wants_a_positive_number_of_sweeps(sweeps):
    with pytest.raises(ValueError, match="sweeps"):
        replay_step(does_nothing, Chain.straight([1.0]), (1.0, 0.0), sweeps=sweeps)


def test_the_message_escapes_html():
    assert "&lt;b&gt;" in ReplayMessage("<b>")._repr_html_()


def test_replay_step_stops_an_endless_step():
    def endless(chain, target, joint):
        while True:
            pass

    message = replay_step(endless, Chain.straight([1.0, 1.0]), (1.0, 1.0))
    assert "ran longer than its time limit" in message.text and not message.calm


# ------------------------------------------------------------------ in French
def test_replay_figure_9_made_in_french_speaks_french(french, english_left):
    replay = replay_figure_9()
    assert replay.label.value == "pose initiale (6 rotations à rejouer)"
    assert (replay.slider.description, replay.previous.description,
            replay.next.description) == ("rotation n°", "◀ précédente", "suivante ▶")
    replay.next.click()
    assert replay.label.value.startswith("rotation 1 sur 6\u202f: q₂, α = ")
    assert replay.figure(6).axes[0].get_title() == "rotation 6 sur 6\u202f: q₀, α = 4,1°"
    shown = [replay.label.value, replay.slider.description, replay.previous.description,
             replay.next.description, replay.figure(0).axes[0].get_title()]
    assert [text for text in shown if english_left(text)] == []


def test_the_replay_notice_is_french(french, english_left):
    notice = repr(replay_figure_9())
    assert notice == ("[Les rotations, rejouées une par une\u202f: exécutez le notebook "
                      "(Run → Run All Cells) pour l'essayer.]")
    assert english_left(notice.replace("Run → Run All Cells", "")) == []


@pytest.mark.parametrize("step, expected, calm", [
    (unwritten, "unwritten n'est pas encore écrite\u202f: écrivez-la dans sa cellule, exécutez la "
                "cellule, puis réessayez.", True),
    (does_nothing, "does_nothing n'a fait aucune rotation\u202f: il faut appeler "
                   "chain.rotate_around(joint, angle).", False),
])
def test_replay_step_says_the_students_mistake_in_french(step, expected, calm, french,
                                                        english_left):
    message = replay_step(step, Chain.straight([1.0, 1.0]), (1.0, 1.0))
    assert message.text == expected and message.calm is calm
    assert english_left(message.text) == []


def test_replay_step_stops_an_endless_step_in_french(french, english_left):
    def endless(chain, target, joint):
        while True:
            pass

    message = replay_step(endless, Chain.straight([1.0, 1.0]), (1.0, 1.0))
    assert message.text.startswith("endless a dépassé son temps limite et a été arrêtée (une "
                                   "boucle sans fin\u202f?) à la ligne ")
    assert english_left(message.text) == []


def test_replay_refuses_wrong_arguments_in_french(french):
    with pytest.raises(ValueError, match="sweeps doit être un entier positif, reçu\u202f: 0"):
        replay_step(does_nothing, Chain.straight([1.0]), (1.0, 0.0), sweeps=0)
    with pytest.raises(ValueError, match="k doit aller de 0 à 6, reçu\u202f: 7"):
        replay_figure_9().figure(7)
    with pytest.raises(ValueError, match="donnez les points de départ `start`"):
        RotationReplay([], (1, 1))
