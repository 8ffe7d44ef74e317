"""The live scenes without a browser: frames, target, errors, readouts."""

from __future__ import annotations

import asyncio
import math
import re
import selectors
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ccd.chain import Chain
from ccd.palette import scene_colours
from ccd.scenes import ChainScene2D, ChainScene3D, TeachPanel, WatchScene
from ccd.scenes import canvas as canvas_module
from ccd.scenes.base import latest_definition
from ccd.scenes.canvas import SceneCanvas
from ccd.scenes.chain_controls import KEY_STEP
from ccd.scenes.frame_diff import COUNTER_EVERY
from ccd.scenes.returns import as_points
from ccd.scenes.stuck import REACHED, STUCK_FRAMES, is_stuck
from ccd.scenes.target_sliders import AFTER_RELEASE, SLIDER_PERIOD, TargetSliders
from ccd.solvers.ccd import ccd_step_2d as reference_step_2d
from ccd.solvers.ccd import ccd_step_3d as reference_step_3d
from ccd.watch import THETA_MAX, THETA_MIN, WatchTime, angle_for_time, minute_hand_tip, watch_time


def broken_step(chain, target, joint):
    chain.rotate_around(joint, 0.1)
    return 1 / 0  # the line the banner must show


def unwritten_step(chain, target, joint):
    raise NotImplementedError


def fk(lengths, thetas):
    angles = np.cumsum(thetas)
    bars = np.c_[np.cos(angles), np.sin(angles)] * np.asarray(lengths)[:, None]
    return np.vstack([[0.0, 0.0], np.cumsum(bars, axis=0)])


# ------------------------------------------------------------------ chain scenes
@pytest.mark.parametrize("scene_class, step, target", [
    (ChainScene2D, reference_step_2d, (1.2, 1.0)),
    (ChainScene3D, reference_step_3d, (1.0, 0.8, 0.6)),
])
def test_frames_converge_on_a_reachable_target(scene_class, step, target):
    scene = scene_class(step, target=target, play=False)
    start = scene.distance
    for _ in range(2 * COUNTER_EVERY):
        scene.step()
    assert scene.frame_count == 2 * COUNTER_EVERY
    assert scene.distance < 1e-3 < start
    # still, the chain is not sent again, but the frame counter is, every COUNTER_EVERY frames
    assert COUNTER_EVERY <= scene.canvas.frame["frame"] < 2 * COUNTER_EVERY


@settings(max_examples=25)
@given(st.floats(0.4, 2.5), st.floats(0.3, math.pi - 0.3), st.sampled_from([-1, 1]))
def test_any_reachable_2d_target_is_approached(radius, angle, side):
    # off the line of the straight chain (there every CCD rotation is 0 or π)
    target = (radius * math.cos(angle), side * radius * math.sin(angle))
    scene = ChainScene2D(reference_step_2d, target=target, play=False)
    for _ in range(60):
        scene.step()
    assert scene.distance < 0.05
    np.testing.assert_allclose(np.linalg.norm(np.diff(scene.chain.points, axis=0), axis=1),
                               [1.0, 0.8, 0.6, 0.4], atol=1e-9)


def test_frame_sent_to_the_canvas_follows_the_chain():
    scene = ChainScene2D(reference_step_2d, play=False)
    scene.step()
    frame = scene.canvas.frame
    np.testing.assert_allclose(frame["points"], scene.chain.points)
    assert frame["target"] == [1.2, 1.0] and frame["error"] == ""
    assert frame["distance"] == pytest.approx(scene.distance)


@pytest.mark.parametrize("bad", [(1.0,), (1, 2, 3), (float("nan"), 0.0), "far"])
def test_target_is_validated(bad):
    scene = ChainScene2D(reference_step_2d, play=False)
    with pytest.raises(ValueError, match="target must be a finite 2-vector"):
        scene.target = bad
    with pytest.raises(ValueError, match="target must be a finite 3-vector"):
        ChainScene3D(reference_step_3d, target=(1, 2), play=False)


def test_an_exception_in_the_step_shows_the_students_line_and_pauses():
    scene = ChainScene2D(broken_step, play=True)
    assert scene.playing
    scene.press("up")  # while playing, a key runs a frame at once
    assert not scene.playing and scene.frame_count == 1
    assert scene.error.line == "return 1 / 0  # the line the banner must show"
    assert "ZeroDivisionError" in scene.canvas.frame["error"]
    assert scene.canvas.frame["playing"] is False


def test_not_implemented_gives_the_calm_message():
    scene = ChainScene2D(unwritten_step, play=False)
    scene.step()
    assert scene.error.not_implemented
    assert scene.canvas.frame["error"].startswith("unwritten_step is not implemented yet")
    assert scene.canvas.frame["calm"] is True


def test_play_clears_the_error():
    scene = ChainScene2D(unwritten_step, play=False)
    scene.step()
    scene.play()
    assert scene.error is None and scene.playing and scene.canvas.frame["error"] == ""


def test_keys_and_sliders_move_the_target():
    scene = ChainScene3D(reference_step_3d, play=False)
    for key in ("right", "up", "v"):
        scene.press(key)
    np.testing.assert_allclose(scene.target, [1.05, 0.85, 0.65])
    assert [s.value for s in scene.sliders] == pytest.approx([1.05, 0.85, 0.65])
    scene.sliders[0].value = -0.5
    np.testing.assert_allclose(scene.target, [-0.5, 0.85, 0.65])
    assert scene.canvas.frame["target"] == pytest.approx([-0.5, 0.85, 0.65])


class Clock:
    """A clock the tests move by hand."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def test_a_slider_value_from_the_browser_is_not_taken_for_the_students_move():
    """The page sends the student's slider moves through the canvas, numbered among the
    keys; the same value arriving later on the slider's own channel (rounded, or late
    after a newer key) must not move the target back."""
    moves = []
    sliders = TargetSliders([1.2, 1.0], 3.3, lambda axis, value: moves.append((axis, value)))
    sliders.follow([1.2, 1.05])
    sliders.widgets[1].set_state({"value": 1.05 - 1e-15})  # rounded by the browser
    sliders.widgets[1].set_state({"value": 0.5})  # the student's drag, its copy
    assert moves == []
    sliders.widgets[1].value = 0.25  # set in a cell of the notebook
    assert moves == [(1, 0.25)]


def test_the_page_moves_the_target_in_the_order_of_its_keys():
    """A key, a slider drag and a pointer drag from the page: applied in order, each
    frame answering the view's last input; values that are not numbers are ignored."""
    scene = ChainScene2D(reference_step_2d, target=(1.0, 1.0), play=False)
    receive = scene.canvas.receive
    receive({"type": "key", "key": "right", "seq": 1, "id": "a"})
    receive({"type": "move", "target": [1.05, 0.4], "axis": 1, "seq": 2, "id": "a"})
    assert scene.canvas.frame["inputs"] == {"a": 2}
    np.testing.assert_allclose(scene.target, [1.05, 0.4])
    receive({"type": "move", "target": [9.0, -0.5], "axis": -1, "seq": 3, "id": "a"})
    np.testing.assert_allclose(scene.target, [scene._bound(), -0.5])
    assert scene.sliders[0].value == pytest.approx(scene._bound())  # follows (no loop)
    receive({"type": "move", "target": ["x", 1], "axis": -1, "seq": 4, "id": "a"})
    np.testing.assert_allclose(scene.target, [scene._bound(), -0.5])
    assert scene.banner == ""


def test_after_a_key_the_sliders_follow_one_period_later():
    clock = Clock()
    sliders = TargetSliders([1.2, 1.0], 3.3, lambda axis, value: None, clock=clock)
    assert not sliders.due() and sliders.wait() is None
    sliders.keys_moved()
    assert sliders.behind and not sliders.due()  # just after the key: in a frame of its own
    assert sliders.wait() == pytest.approx(SLIDER_PERIOD)
    clock.now += SLIDER_PERIOD
    assert sliders.due()
    sliders.follow([1.25, 1.0])
    assert not sliders.behind and sliders.widgets[0].value == pytest.approx(1.25)


def test_a_held_key_brings_the_sliders_along_four_times_a_second():
    """A key at 30 Hz (auto-repeat) for 2 s, the loop ticking at 60 Hz: the sliders are
    never more than 8 key steps (0.40) behind the target (the issue saw −2.00 with t near
    −1.35, 13 steps)."""
    clock, target = Clock(), np.array([-2.0, 0.0])
    sliders = TargetSliders(target, 3.3, lambda axis, value: None, clock=clock)
    lags = []
    for tick in range(120):
        clock.now = tick / 60
        if tick % 2 == 0:  # a key press every other tick
            target = target + [0.05, 0.0]
            sliders.keys_moved()
        sliders.follow_if_due(target)
        lags.append(abs(sliders.widgets[0].value - target[0]))
    assert max(lags) <= 8 * KEY_STEP + 1e-9
    assert sliders.widgets[0].value > -1.35  # where the slider still read −2.00


def test_every_slider_is_wide_enough_for_a_hundredth_of_its_range():
    """Each slider is as wide as its canvas (560 px at least, 124 px of track before): its
    track, the slider less its label and its readout, makes a pixel about a slider step
    (tests/browser/test_live_scenes.py measures the real track)."""
    chain = ChainScene2D(reference_step_2d, play=False)
    watch = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]))
    teach = TeachPanel(fk, [1.0, 1.0])
    for slider in [*chain.sliders, watch.slider, *teach.sliders]:
        width = int(slider.layout.width.removesuffix("px"))
        assert width >= 560, (slider.description, width)
    assert chain.sliders[0].layout.width == f"{chain.canvas.config['width']}px"


def test_a_key_let_go_brings_the_sliders_along_soon_after():
    clock = Clock()
    sliders = TargetSliders([1.2, 1.0], 3.3, lambda axis, value: None, clock=clock)
    sliders.keys_released()  # nothing to follow: no key moved the target
    assert sliders.wait() is None
    sliders.keys_moved()
    clock.now += 0.02
    sliders.keys_released()
    assert not sliders.due() and sliders.wait() == pytest.approx(AFTER_RELEASE)
    clock.now += AFTER_RELEASE
    assert sliders.due() and AFTER_RELEASE + 0.02 < SLIDER_PERIOD
    sliders.keys_moved()  # pressed again before they followed: held, the period rules
    assert sliders.wait() == pytest.approx(SLIDER_PERIOD - AFTER_RELEASE - 0.02)


def test_the_scene_takes_a_key_let_go_from_the_canvas():
    scene = ChainScene2D(reference_step_2d, play=True)  # no event loop: nothing ticks
    scene.canvas.receive({"type": "key", "key": "up", "seq": 1, "id": "a"})
    assert scene._sliders.behind
    scene.canvas.receive({"type": "release", "id": "a"})
    np.testing.assert_allclose(scene.target, [1.2, 1.05])
    assert scene.canvas.key_seq == 1


def test_while_paused_a_key_brings_the_sliders_along_without_an_event_loop():
    scene = ChainScene2D(reference_step_2d, play=False)
    scene.press("right")
    assert scene.sliders[0].value == pytest.approx(1.25)


# ------------------------------------------------------------------ when CCD is stuck
def skips_the_root(chain, target, joint):
    """The issue's mistake: every joint turned but the root."""
    for i in range(joint, 0, -1):
        a, b = chain.effector - chain.joint(i), np.asarray(target) - chain.joint(i)
        chain.rotate_around(i, math.atan2(a[0] * b[1] - a[1] * b[0], float(a @ b)))


def test_a_chain_folded_flat_with_the_target_on_its_line_is_said_stuck():
    """The issue's case: a root-skipping step leaves the chain folded flat along Ox, the
    target on that line; the fixed step then stays at |p_e p_t| = 1.200."""
    scene = ChainScene2D(skips_the_root, target=(-2.0, 0.0), play=False)
    for _ in range(60):
        scene.step()
    scene._step = reference_step_2d  # the student fixes the step (and runs it again)
    scene.press("down")
    scene.press("up")  # the target back on Ox: the count of stuck frames starts again
    for _ in range(STUCK_FRAMES - 1):
        scene.step()
    assert scene.distance == pytest.approx(1.2) and not scene.stuck
    scene.step()
    assert scene.stuck and scene.canvas.frame["note"] == (
        "CCD is stuck: seen from every joint, e and t lie in the same direction, so no "
        "rotation brings e closer to t. Move the target (keys or sliders) to get it going "
        "again.")
    scene.press("up")  # what gets it out
    assert not scene.stuck and scene.canvas.frame["note"] == ""
    for _ in range(40):
        scene.step()
    assert not scene.stuck and scene.distance < REACHED


def test_a_3d_chain_folded_along_ox_with_the_target_on_that_line_is_said_stuck():
    scene = ChainScene3D(reference_step_3d, lengths=(1.0, 0.8), target=(0.7, 0.0, 0.0),
                         play=False)
    scene.chain = Chain.from_points([(0, 0, 0), (1, 0, 0), (0.2, 0, 0)])
    for _ in range(STUCK_FRAMES):
        scene.step()
    assert scene.stuck and scene.canvas.frame["note"].startswith("CCD is stuck")
    scene.press("v")
    for _ in range(30):
        scene.step()
    assert not scene.stuck and scene.distance < REACHED


def test_a_chain_that_converges_is_never_said_stuck():
    scene = ChainScene2D(reference_step_2d, target=(1.2, 1.0), play=False)
    notes = []
    for _ in range(60):
        scene.step()
        notes.append(scene.canvas.frame["note"])
    assert scene.distance < REACHED and set(notes) == {""}


@given(st.lists(st.floats(-3.0, 3.0), min_size=3, max_size=3), st.floats(0.05, 2.0))
@settings(max_examples=60, deadline=None)
def test_a_chain_is_stuck_only_where_no_joint_would_turn(thetas, beyond):
    """Stuck ⇔ every joint would turn by 0 (up to 1e-6 rad), e not on t: CCD then stays."""
    points = fk([1.0, 0.8, 0.6], thetas)
    e = points[-1]
    along = e + beyond * (e - points[0]) / max(np.linalg.norm(e - points[0]), 1e-12)
    for target in (along, e + [0.0, beyond]):
        angles = [math.atan2(*reversed(_turn(points[i], e, target))) for i in range(3)]
        still = max(abs(a) for a in angles) <= 1e-6
        assert is_stuck(points, target) == (still and np.linalg.norm(target - e) >= REACHED)


def _turn(joint, effector, target):
    a, b = effector - joint, target - joint
    return float(a @ b), float(a[0] * b[1] - a[1] * b[0])


def test_the_scenes_epsilon_is_the_courses():
    from ccd.figures import EPSILON

    assert REACHED == EPSILON


def test_keys_along_oz_do_nothing_in_2d():
    scene = ChainScene2D(reference_step_2d, play=False)
    scene.press("v")
    scene.press("b")
    np.testing.assert_allclose(scene.target, [1.2, 1.0])


def test_a_key_steps_at_once_while_playing():
    scene = ChainScene2D(reference_step_2d, play=True)  # no event loop: nothing ticks
    scene.press("left")
    assert scene.frame_count == 1
    np.testing.assert_allclose(scene.target, [1.15, 1.0])


def test_reset_restores_the_straight_chain():
    scene = ChainScene2D(reference_step_2d, play=False)
    for _ in range(5):
        scene.step()
    scene.reset()
    assert scene.frame_count == 0 and scene.error is None
    np.testing.assert_allclose(scene.chain.points[:, 0], [0.0, 1.0, 1.8, 2.4, 2.8])
    assert scene.canvas.frame["frame"] == 0


def buttons(scene) -> dict:
    """The scene's buttons by description."""
    found = [w for box in scene.children if hasattr(box, "children") for w in box.children]
    return {w.description: w for w in found if hasattr(w, "description")}


def test_the_buttons_drive_the_loop():
    scene = ChainScene2D(reference_step_2d, play=False)
    buttons(scene)["Play"].value = True
    assert scene.playing and "Pause" in buttons(scene)
    scene.pause()
    assert not buttons(scene)["Play"].value


def test_latest_definition_leaves_library_functions_alone():
    assert latest_definition(np.cos) is np.cos
    assert latest_definition(reference_step_2d) is reference_step_2d


# ------------------------------------------------------------------ canvas
def test_frames_go_to_open_views_as_messages_and_wait_in_first_frame_otherwise():
    keys, sent = [], []
    canvas = SceneCanvas("chain2d", {"width": 64, "height": 48}, on_key=keys.append)
    canvas.send = lambda content, buffers=None: sent.append(content)
    canvas.show({"points": [[0, 0], [1, 0]]})
    assert sent == []
    assert canvas.first_frame == {"points": [[0, 0], [1, 0]], "keys": 0, "inputs": {}}
    canvas.receive({"type": "view", "open": True, "id": "a"})
    assert sent == [{"type": "frame", "frame": canvas.first_frame}]  # the new view's frame
    canvas.receive({"type": "key", "key": "up", "seq": 7, "id": "a"})
    canvas.show({"points": [[0, 0], [0, 1]]})
    assert keys == ["up"]
    assert sent[-1] == {"type": "frame", "frame": {"points": [[0, 0], [0, 1]], "keys": 7,
                                                 "inputs": {"a": 7}, "sent": 1}}
    assert canvas.first_frame["points"] == [[0, 0], [1, 0]]  # no trait sync per frame
    canvas.receive({"type": "view", "open": False, "id": "a"})
    assert canvas.first_frame == canvas.frame and canvas.views == 0


def test_a_view_silent_for_a_while_counts_as_gone_until_it_beats_again():
    clock, counts, sent = Clock(), [], []
    canvas = SceneCanvas("chain2d", {}, on_views=counts.append, clock=clock)
    canvas.send = lambda content, buffers=None: sent.append(content)
    canvas.receive({"type": "view", "open": True, "id": "a"})
    clock.now += canvas_module.BEAT
    canvas.receive({"type": "beat", "id": "a"})
    clock.now += canvas_module.VIEW_SILENCE - 0.5
    assert canvas.views == 1  # two beats missed (a hidden tab, a busy kernel): not yet gone
    clock.now += 1.0
    assert canvas.views == 0  # a closed tab: no goodbye, no beat
    canvas.show({"points": [[0, 0], [0, 1]]})
    assert canvas.first_frame["points"] == [[0, 0], [0, 1]] and len(sent) == 1  # to nobody
    canvas.receive({"type": "beat", "id": "a"})
    assert canvas.views == 1 and counts == [1, 1]  # it came back: the scene is told
    assert sent[-1] == {"type": "frame", "frame": canvas.frame}  # and it gets the latest


def test_the_page_beats_as_often_as_the_kernel_expects():
    """scene.js's ``BEAT_MS`` is :data:`BEAT`, and the silence that counts a view gone
    leaves room for two beats missed."""
    source = (Path(canvas_module.__file__).parent / "static" / "scene.js").read_text()
    beat_ms = int(re.search(r"const BEAT_MS = (\d+);", source).group(1))
    assert beat_ms == 1000 * canvas_module.BEAT
    assert canvas_module.VIEW_SILENCE >= 2 * canvas_module.BEAT + 1.0


def test_a_key_that_changes_nothing_is_still_answered_by_a_frame():
    scene = ChainScene2D(reference_step_2d, target=(0.0, 3.3), play=False)  # at the bound
    scene.canvas.receive({"type": "key", "key": "up", "seq": 3, "id": "a"})
    assert scene.canvas.frame["keys"] == 3


def test_the_canvas_is_given_the_palette():
    scene = ChainScene2D(reference_step_2d, play=False)
    assert scene.canvas.config["colours"] == scene_colours()


# ------------------------------------------------------------------ watch
@pytest.mark.parametrize("theta, reads", [(0.0, "2:15"), (-math.pi / 2, "2:30"),
                                          (math.pi, "1:45"), (-2 * math.pi, "3:15")])
def test_the_watch_scene_reads_the_watch_models_time(theta, reads):
    watch = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]))
    watch.theta = theta
    assert watch.reading == watch_time(theta) and str(watch.reading) == reads


def test_the_watch_scene_has_no_copy_of_the_watch_model():
    import ccd.scenes.watch as scene_watch
    import ccd.watch as model

    assert scene_watch.watch_time is model.watch_time
    assert scene_watch.WatchTime is model.WatchTime


def test_watch_scene_reads_the_time_from_the_slider():
    watch = WatchScene(lambda theta: np.array([np.cos(theta), np.sin(theta)]))
    assert str(watch.reading) == "2:15"
    watch.slider.value = -math.pi / 2
    assert str(watch.reading) == "2:30"
    np.testing.assert_allclose(watch.canvas.frame["points"][1], [0.0, -1.0], atol=1e-12)


def test_set_the_watch_uses_clock_inverse():
    def clock_inverse(x, y):
        return math.acos(x) * (-1 if y < 0 else 1)

    watch = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]), clock_inverse)
    assert watch.set_time(2, 30) == pytest.approx(-math.pi / 2)
    assert str(watch.reading) == "2:30"
    watch.set_time(2, 50)  # f⁻¹ gives 5π/6: the right minute hand, one hour early
    assert str(watch.reading) == "1:50"
    assert "reads 1:50, not 2:50" in watch.message
    assert round(angle_for_time(math.pi, WatchTime(2, 45)), 6) == round(-math.pi, 6)
    np.testing.assert_allclose(minute_hand_tip(15), [1.0, 0.0], atol=1e-12)


def numbers_in(text: str) -> set[float]:
    return {float(n) for n in re.findall(r"-?\d+\.\d+", text)}


@pytest.mark.parametrize("hours, minutes", [(h, m) for h in (1, 2, 3, 8) for m in (0, 15, 30, 50)])
def test_setting_the_watch_never_says_the_other_angle(hours, minutes):
    """Exercise 1.3 asks which two angles put e at (0, −1) and what each reads: setting the
    watch to 1h30 printed "θ + 2π = 4.712 reads 1h30". The watch's message may only show
    the tip (x, y) and the θ clock_inverse gave, never θ ± 2π."""
    def clock_inverse(x, y):
        return math.acos(x) * (-1 if y < 0 else 1)

    watch = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]), clock_inverse)
    theta = watch.set_time(hours, minutes)
    x, y = minute_hand_tip(minutes)
    said = {round(v, 3) + 0.0 for v in (x, y, theta)}
    assert numbers_in(watch.message) <= said, watch.message
    assert "2π" not in watch.message
    other = [theta + k * 2 * math.pi for k in (-1, 1)]
    shown = " ".join([watch.message, *watch.canvas.frame["lines"]])
    assert not any(f"{a:.3f}" in shown or f"{a:.2f}" in shown
                   for a in other if THETA_MIN <= a < THETA_MAX)


def test_watch_says_when_the_students_functions_fail():
    def clock_forward(theta):
        raise NotImplementedError

    watch = WatchScene(clock_forward, lambda x, y: None)
    assert watch.error.not_implemented and watch.canvas.frame["points"] == []
    assert "clock_forward is not implemented yet" in watch.canvas.frame["error"]
    bad = WatchScene(lambda t: [1, 2, 3], lambda x, y: None)
    assert bad.banner == ("<lambda> must return the point (x, y), an array of 2 numbers; "
                          "it returned a list of shape (3,), expected shape (2,)")
    good = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]), lambda x, y: None)
    assert good.set_time(2, 30) is None
    assert good.banner.endswith("(did you forget the `return` statement?)")


# ------------------------------------------------------------------ teach panel
def test_teach_panel_draws_the_students_chain():
    panel = TeachPanel(fk, [1.0, 0.5], thetas=[math.pi / 2, 0.0])
    np.testing.assert_allclose(panel.effector, [0.0, 1.5], atol=1e-12)
    panel.sliders[1].value = -math.pi / 2
    np.testing.assert_allclose(panel.effector, [0.5, 1.0], atol=1e-12)
    assert panel.banner == "" and "e = (0.500, 1.000)" in panel.canvas.frame["lines"]


def test_teach_panel_never_reads_minus_zero():
    panel = TeachPanel(fk, [1.0, 1.0], thetas=[-0.001, 0.0])
    panel.sliders[1].value = -0.004
    lines = panel.canvas.frame["lines"]
    assert lines[:2] == ["θ_0 = +0.00 rad (+0°)", "θ_1 = +0.00 rad (+0°)"]
    assert not [line for line in lines if re.search(r"-0\.0+(?!\d)|\(-0°\)", line)]


@pytest.mark.parametrize("function, message", [
    (lambda lengths, thetas: None, r"did you forget the `return` statement\?"),
    (lambda lengths, thetas: np.zeros((2, 2)), r"shape \(2, 2\), expected shape \(3, 2\)"),
    (lambda lengths, thetas: fk(lengths, thetas) + 1.0, r"q_0 \(row 0\) at \(1, 1\)"),
    (lambda lengths, thetas: np.full((3, 2), np.nan), "NaN"),
    (lambda lengths, thetas: fk(lengths, thetas) + 0j, "imaginary part"),
])
def test_teach_panel_says_what_is_wrong(function, message):
    panel = TeachPanel(function, [1.0, 1.0])
    assert panel.points is None
    with pytest.raises(ValueError, match=message):
        as_points(function([1.0, 1.0], np.zeros(2)), np.array([1.0, 1.0]))
    assert panel.banner.startswith("<lambda> must return the 3 points q_0 … e")
    assert panel.canvas.frame["error"] == panel.banner


def test_teach_panel_names_a_bar_of_the_wrong_length():
    panel = TeachPanel(lambda lengths, thetas: 2 * fk(lengths, thetas), [1.0, 1.0])
    assert panel.banner == "bar c_0 has length 2.000 but lengths[0] = 1.000"


def test_teach_panel_validates_thetas():
    with pytest.raises(ValueError, match="thetas must be 2 finite angles"):
        TeachPanel(fk, [1.0, 1.0], thetas=[0.0])


# ------------------------------------------------------------------ added behaviours
def test_the_step_button_pauses_and_runs_exactly_one_frame():
    scene = ChainScene2D(reference_step_2d, play=True)  # playing, without an event loop
    buttons(scene)["Step"].click()
    assert not scene.playing and scene.frame_count == 1
    buttons(scene)["Step"].click()
    assert scene.frame_count == 2


def test_the_step_button_takes_the_fixed_step_and_clears_the_banner(monkeypatch):
    import __main__

    def ccd_step_2d(chain, target, joint):  # the student's cell, first version
        return 1 / 0

    ccd_step_2d.__module__ = "__main__"
    monkeypatch.setattr(__main__, "ccd_step_2d", ccd_step_2d, raising=False)
    scene = ChainScene2D(ccd_step_2d, play=False)
    scene.step()
    assert scene.error is not None
    fixed = reference_step_2d  # the student re-runs the cell with the fixed step
    monkeypatch.setattr(__main__, "ccd_step_2d", fixed)
    buttons(scene)["Step"].click()
    assert scene.error is None and scene.banner == "" and scene.distance < 0.5


@pytest.mark.parametrize("scene", [
    lambda: ChainScene2D(reference_step_2d, play=False),
    lambda: ChainScene3D(reference_step_3d, play=False),
    lambda: WatchScene(np.cos),
    lambda: TeachPanel(fk, [1.0, 1.0]),
])
def test_a_scene_read_without_its_kernel_says_to_run_the_notebook(scene):
    bundle = scene()._repr_mimebundle_()
    assert "run the notebook" in bundle["text/plain"] and "run the notebook" in bundle["text/html"]
    assert "application/vnd.jupyter.widget-view+json" in bundle


def test_the_watch_slider_echo_keeps_the_students_angle_and_message():
    def clock_inverse(x, y):
        return math.acos(x) * (-1 if y < 0 else 1)

    watch = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]), clock_inverse)
    watch.set_time(2, 30)
    message = watch.message
    watch.slider.value = -1.57  # the browser's rounded copy of −π/2
    assert watch.theta == pytest.approx(-math.pi / 2) and watch.message == message
    assert watch.slider.min <= 0.0 <= watch.slider.max
    assert round((0.0 - watch.slider.min) / watch.slider.step, 9) % 1 == 0


def test_a_wrong_clock_inverse_is_told_the_minute_hand_is_wrong():
    watch = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]), lambda x, y: math.acos(x))
    watch.set_time(2, 30)  # acos(0) = π/2 without sgn: the hand points to 12, not 6
    assert "minute hand is not at" in watch.message
    assert "check(clock_inverse)" in watch.message


def test_the_frame_loop_does_not_start_without_an_event_loop():
    from threading import Thread

    from ccd.scenes.loop import FrameLoop

    started = []
    thread = Thread(target=lambda: started.append(FrameLoop(lambda: None).start()))
    thread.start()
    thread.join()
    assert started == [False]


def test_a_slider_moved_after_keys_catches_the_other_sliders_up_at_once():
    scene = ChainScene2D(reference_step_2d, target=(1.0, 1.0), play=True)  # no event loop
    scene.press("up")
    x, y = scene.sliders
    assert y.value == pytest.approx(1.0)  # behind the keys' target, for now
    x.value = 0.5
    assert y.value == pytest.approx(1.05)
    np.testing.assert_allclose(scene.target, [0.5, 1.05])


# ------------------------------------------------------------------ the frame loop, live
def watched(scene):
    """The scene as if one view showed it (frames go nowhere)."""
    scene.canvas.send = lambda content, buffers=None: None
    scene.canvas.receive({"type": "view", "open": True, "id": "test"})
    return scene


async def alive_for(scene, seconds: float) -> None:
    """Let the event loop run `seconds`, the view beating twice a second."""
    for _ in range(max(1, round(seconds / 0.5))):
        scene.canvas.receive({"type": "beat", "id": "test"})
        await asyncio.sleep(0.5)


def test_a_converged_scene_rests_and_wakes_at_once_on_a_key():
    async def main():
        scene = watched(ChainScene2D(reference_step_2d, play=True))
        await alive_for(scene, 1.5)
        resting, frames = scene.resting, scene.frame_count
        await alive_for(scene, 1.0)
        still = scene.frame_count
        scene.press("up")
        woken = scene.ticking
        await alive_for(scene, 0.5)
        scene.pause()
        return resting, frames, still, woken, scene.frame_count

    resting, frames, still, woken, after = asyncio.run(main())
    assert resting and frames == still  # no step while resting
    assert woken and after > still + 5


class VirtualTime(selectors.DefaultSelector):
    """A selector that never waits: it moves its event loop's clock on instead."""

    def __init__(self) -> None:
        super().__init__()
        self.now = 0.0

    def select(self, timeout=None):
        if timeout:
            self.now += timeout
        return super().select(0)


def virtual_loop() -> asyncio.AbstractEventLoop:
    """An event loop on a virtual clock: ``asyncio.sleep`` returns at once, its time
    passed."""
    selector = VirtualTime()
    loop = asyncio.SelectorEventLoop(selector)
    loop.time = lambda: selector.now
    return loop


def frames_sent(scene, loop) -> list[tuple[float, int]]:
    """The frames `scene` sends from now on: (the loop's time, the last key answered)."""
    sent = []
    scene.canvas.send = lambda content, buffers=None: sent.append(
        (loop.time(), content["frame"]["keys"]))
    return sent


@pytest.mark.parametrize("rested", [False, True])
def test_a_key_is_answered_in_its_handler_and_the_next_tick_comes_a_period_later(rested):
    loop = virtual_loop()

    async def main():
        scene = watched(ChainScene2D(reference_step_2d, play=True))
        await asyncio.sleep(2.0 if rested else 0.105)  # between two ticks
        resting = scene.resting
        sent = frames_sent(scene, loop)
        pressed = loop.time()
        scene.canvas.receive({"type": "key", "key": "up", "seq": 1, "id": "test"})
        answered = list(sent)
        await asyncio.sleep(0.2)
        ticking = scene.ticking
        scene.pause()
        return resting, pressed, answered, sent, ticking

    try:
        resting, pressed, answered, sent, ticking = loop.run_until_complete(main())
    finally:
        loop.close()
    assert resting is rested and ticking
    assert answered == [(pressed, 1)]  # sent by the key's handler, at once
    after = [when - pressed for when, _keys in sent[1:len(answered) + 1]]
    assert after and after[0] >= 1 / 60 - 1e-9  # no second frame right behind it


def test_the_loop_holds_its_steps_while_a_view_says_frames_are_on_their_way():
    loop = virtual_loop()

    async def main():
        scene = watched(ChainScene2D(reference_step_2d, target=(-1.0, 1.0), play=True))
        scene.canvas._clock = loop.time  # the canvas on the loop's virtual clock
        await asyncio.sleep(0.2)  # the chain turns, frames sent
        sent = frames_sent(scene, loop)
        scene.canvas.receive({"type": "key", "key": "up", "seq": 1, "got": 0, "id": "test"})
        answered, held = len(sent), scene.frame_count
        await asyncio.sleep(canvas_module.SAID_FOR / 2)
        during = (len(sent), scene.frame_count)
        await asyncio.sleep(canvas_module.SAID_FOR)  # that input's word is old now
        after = scene.frame_count
        scene.pause()
        return answered, held, during, after

    try:
        answered, held, (sent_during, frames_during), after = loop.run_until_complete(main())
    finally:
        loop.close()
    assert answered == 1 and sent_during == 1 and frames_during == held  # the key's frame only
    assert after > held + 2  # the loop steps again


def test_the_loop_stops_when_no_view_is_alive_and_starts_again_when_one_is(monkeypatch):
    monkeypatch.setattr(canvas_module, "VIEW_SILENCE", 0.3)

    async def main():
        scene = watched(ChainScene2D(reference_step_2d, target=(-1.0, 1.0), play=True))
        await asyncio.sleep(0.6)  # the tab was closed: no beat, no goodbye
        gone = (scene.playing, scene.ticking, scene.resting, scene.frame_count)
        await asyncio.sleep(0.3)
        frames = scene.frame_count
        scene.canvas.receive({"type": "beat", "id": "test"})  # the tab is shown again
        back = scene.ticking
        await asyncio.sleep(0.1)
        scene.pause()
        return gone, frames, back

    (playing, ticking, resting, frames_gone), frames, back = asyncio.run(main())
    assert playing and not ticking and not resting and frames == frames_gone
    assert back


def test_a_new_definition_of_the_step_wakes_a_resting_scene(monkeypatch):
    import __main__

    def ccd_step_2d(chain, target, joint):
        pass  # the student's first try: nothing moves, the scene rests

    ccd_step_2d.__module__ = "__main__"
    monkeypatch.setattr(__main__, "ccd_step_2d", ccd_step_2d, raising=False)

    async def main():
        scene = watched(ChainScene2D(ccd_step_2d, play=True))
        await alive_for(scene, 1.0)
        resting = scene.resting
        monkeypatch.setattr(__main__, "ccd_step_2d", reference_step_2d)  # cell re-run
        await alive_for(scene, 1.0)
        scene.pause()
        return resting, scene.distance

    resting, distance = asyncio.run(main())
    assert resting and distance < 1e-3


# ------------------------------------------------------------------ hostile steps
def endless(chain, target, joint):
    while True:
        pass


def sleeps(chain, target, joint):
    time.sleep(3)


def exits(chain, target, joint):
    raise SystemExit(1)


def interrupts(chain, target, joint):
    raise KeyboardInterrupt


class Unusual(BaseException):
    pass


def raises_base_exception(chain, target, joint):
    raise Unusual("not an Exception")


def writes_nan(chain, target, joint):
    chain._points[:] = np.nan  # breaks the chain


def scales_lengths(chain, target, joint):
    chain._lengths *= 2  # breaks the chain
    chain.rotate_around(joint, 0.1)


def moves_the_root(chain, target, joint):
    chain._points += 1.0  # breaks the chain


def writes_garbage(chain, target, joint):
    chain._points = "garbage"  # breaks the chain


def zeroes_directions(chain, target, joint):
    chain._directions[:] = 0.0  # breaks the chain


@pytest.mark.parametrize("step, code, says", [
    (endless, "too_slow", "ran longer than its time limit"),
    (sleeps, "too_slow", "ran longer than its time limit"),
    (exits, "exit", "SystemExit"),
    (interrupts, "interrupted", "KeyboardInterrupt"),
    (raises_base_exception, "raised", "Unusual: not an Exception"),
])
def test_a_step_that_never_returns_or_raises_anything_pauses_the_scene(step, code, says):
    scene = ChainScene2D(step, play=True)
    started = time.monotonic()
    scene.press("up")  # one frame, now
    assert time.monotonic() - started < 1.0
    assert not scene.playing and scene.error.code == code
    assert says in scene.banner and scene.error.line_number is not None
    assert scene.canvas.frame["error"] == scene.banner
    np.testing.assert_allclose(scene.chain.points[:, 0], [0.0, 1.0, 1.8, 2.4, 2.8])


@pytest.mark.parametrize("step, says", [
    (writes_nan, "the root q_0 is NaN or infinite"),
    (scales_lengths, "bar c_3 has length 0.800 instead of 0.400"),
    (moves_the_root, "the root q_0 moved to [1.0, 1.0, 1.0]"),
    (writes_garbage, "the chain's points are no longer numbers"),
    (zeroes_directions, "its bar directions no longer match its points"),
])
def test_a_step_that_breaks_the_chain_pauses_with_the_chain_as_before(step, says):
    scene = ChainScene3D(step, play=True) if step is moves_the_root else ChainScene2D(step)
    scene.press("up")
    assert not scene.playing and scene.error.code == "broken_chain"
    assert scene.banner.startswith(f"{step.__name__} broke the chain: ")
    assert says in scene.banner
    assert scene.error.line.endswith("# breaks the chain")
    assert scene.banner.endswith(f"At line {scene.error.line_number}: {scene.error.line}")
    np.testing.assert_allclose(scene.chain.points[:, 0], [0.0, 1.0, 1.8, 2.4, 2.8])
    assert np.all(np.isfinite(scene.canvas.frame["points"]))


def test_after_a_broken_frame_the_fixed_step_plays_on_the_sound_chain():
    broken = [True]

    def step(chain, target, joint):
        (writes_nan if broken[0] else reference_step_2d)(chain, target, joint)

    scene = ChainScene2D(step, play=False)
    scene.step()
    assert scene.error.code == "broken_chain"
    broken[0] = False  # the student fixes the step
    scene.play()
    for _ in range(40):
        scene.press("up")
        scene.press("down")
    assert scene.error is None and scene.distance < 1e-3


# ------------------------------------------------------------------ a real kernel survives
KERNEL_SETUP = '''
import numpy as np
from ccd.scenes import ChainScene2D

def play(step):
    """A scene playing `step`, seen by one (simulated) view, so its frame loop ticks."""
    scene = ChainScene2D(step, play=False)
    scene.canvas.receive({"type": "view", "open": True, "id": "kernel-test"})
    scene.play()
    return scene
'''
HOSTILE_STEPS = {
    "endless": "while True:\n        pass",
    "sleeps": "import time\n    time.sleep(30)",
    "exits": "raise SystemExit(3)",
    "interrupts": "raise KeyboardInterrupt",
    "writes_nan": "chain._points[:] = np.nan",
}


@pytest.fixture(scope="module")
def kernel():
    """A real ipykernel, driven through jupyter_client as a notebook would drive it."""
    from jupyter_client.manager import start_new_kernel

    manager, client = start_new_kernel(kernel_name="python3")
    try:
        run_cell(client, KERNEL_SETUP)
        yield manager, client
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)


def run_cell(client, code: str, timeout: float = 30.0) -> dict:
    """Execute `code` as a cell; its reply's content (raises TimeoutError if none)."""
    return client.execute_interactive(code, timeout=timeout,
                                      output_hook=lambda message: None)["content"]


def evaluate(client, expression: str, timeout: float) -> object:
    """The value of `expression` in the kernel (a Python literal)."""
    import ast

    reply = client.execute_interactive("", user_expressions={"value": f"repr({expression})"},
                                       timeout=timeout, output_hook=lambda message: None)
    return ast.literal_eval(ast.literal_eval(reply["content"]["user_expressions"]["value"]
                                             ["data"]["text/plain"]))


@pytest.mark.parametrize("name", HOSTILE_STEPS)
def test_a_hostile_step_leaves_the_kernel_answering_within_5_s(kernel, name):
    manager, client = kernel
    body = HOSTILE_STEPS[name]
    reply = run_cell(client, f"def {name}(chain, target, joint):\n    {body}\n\n"
                             f"scene_{name} = play({name})")
    assert reply["status"] == "ok"
    time.sleep(0.5)  # the frame loop runs the step between cells
    started = time.monotonic()
    code, playing, banner = evaluate(
        client, f"(scene_{name}.error and scene_{name}.error.code, scene_{name}.playing, "
                f"scene_{name}.banner)", timeout=5.0)
    assert time.monotonic() - started < 5.0
    assert manager.is_alive()
    expected = {"endless": "too_slow", "sleeps": "too_slow", "exits": "exit",
                "interrupts": "interrupted", "writes_nan": "broken_chain"}[name]
    assert (code, playing) == (expected, False), banner
    assert banner.startswith(name)


def forever(*args):
    while True:
        pass


@pytest.mark.parametrize("make", [
    lambda: WatchScene(forever),
    lambda: WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]), forever).set_time(2, 30),
    lambda: TeachPanel(forever, [1.0, 1.0]),
])
def test_the_watch_and_the_teach_panel_stop_an_endless_function(make):
    started = time.monotonic()
    make()
    assert time.monotonic() - started < 2.0


def test_an_endless_function_is_named_on_the_panels_banner():
    panel = TeachPanel(forever, [1.0, 1.0])
    assert panel.error.code == "too_slow" and panel.banner.startswith("forever ran longer")
    watch = WatchScene(forever)
    assert watch.error.code == "too_slow" and watch.tip is None


def test_a_callback_that_fails_pauses_the_scene_with_a_banner_and_raises_nothing():
    scene = watched(ChainScene2D(reference_step_2d, play=True))

    def broken_send(content, buffers=None):
        raise RuntimeError("the comm is gone")

    scene.canvas.send = broken_send
    scene.press("up")  # the frame cannot be sent: the scene stops, nothing escapes
    assert not scene.playing and scene.error.code == "scene"
    assert scene.banner == ("the scene hit an unexpected problem: "
                            "RuntimeError: the comm is gone")


def test_the_english_watch_row_writes_the_time_as_english_does():
    from ccd.scenes.watch import set_row_words

    assert set_row_words() == ("set to", ":")  # 2 : 30, never the French 2 h 30
