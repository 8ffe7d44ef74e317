"""The live scenes without a browser: frames, target, errors, readouts."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ccd.scenes import ChainScene2D, ChainScene3D, TeachPanel, WatchScene
from ccd.scenes.base import latest_definition
from ccd.scenes.canvas import SceneCanvas
from ccd.scenes.chain_scenes import COUNTER_EVERY, SLIDER_QUIET
from ccd.scenes.teach import check_points
from ccd.scenes.watch import WatchTime, angle_for_time, minute_hand_tip, watch_time


def reference_step_2d(chain, target, joint):
    a = chain.effector - chain.joint(joint)
    b = np.asarray(target) - chain.joint(joint)
    chain.rotate_around(joint, math.atan2(a[0] * b[1] - a[1] * b[0], float(a @ b)))
    if joint > 0:
        reference_step_2d(chain, target, joint - 1)


def reference_step_3d(chain, target, joint):
    a = chain.effector - chain.joint(joint)
    b = np.asarray(target) - chain.joint(joint)
    axis = np.cross(a, b)
    if np.linalg.norm(axis) > 1e-12:
        chain.rotate_around(joint, math.atan2(np.linalg.norm(axis), float(a @ b)), axis)
    if joint > 0:
        reference_step_3d(chain, target, joint - 1)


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
        scene.step_once()
    assert scene.frame_count == 2 * COUNTER_EVERY
    assert scene.distance < 1e-3 < start
    # still, the chain is not sent again, but the frame counter is, every COUNTER_EVERY frames
    assert COUNTER_EVERY <= scene.canvas.frame["frame"] < 2 * COUNTER_EVERY


@settings(max_examples=25, deadline=None)
@given(st.floats(0.4, 2.5), st.floats(0.3, math.pi - 0.3), st.sampled_from([-1, 1]))
def test_any_reachable_2d_target_is_approached(radius, angle, side):
    # off the line of the straight chain (there every CCD rotation is 0 or π)
    target = (radius * math.cos(angle), side * radius * math.sin(angle))
    scene = ChainScene2D(reference_step_2d, target=target, play=False)
    for _ in range(60):
        scene.step_once()
    assert scene.distance < 0.05
    np.testing.assert_allclose(np.linalg.norm(np.diff(scene.chain.points, axis=0), axis=1),
                               [1.0, 0.8, 0.6, 0.4], atol=1e-9)


def test_frame_sent_to_the_canvas_follows_the_chain():
    scene = ChainScene2D(reference_step_2d, play=False)
    scene.step_once()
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
    scene.step_once()
    assert not scene.playing
    assert scene.error.line == "return 1 / 0  # the line the banner must show"
    assert "ZeroDivisionError" in scene.canvas.frame["error"]
    assert scene.canvas.frame["playing"] is False


def test_not_implemented_gives_the_calm_message():
    scene = ChainScene2D(unwritten_step, play=False)
    scene.step_once()
    assert scene.error.not_implemented
    assert scene.canvas.frame["error"].startswith("unwritten_step is not implemented yet")
    assert scene.canvas.frame["calm"] is True


def test_play_clears_the_error():
    scene = ChainScene2D(unwritten_step, play=False)
    scene.step_once()
    scene.play()
    assert scene.error is None and scene.playing and scene.canvas.frame["error"] == ""


def test_keys_and_sliders_move_the_target():
    scene = ChainScene3D(reference_step_3d, play=False)
    scene._on_key("right")
    scene._on_key("up")
    scene._on_key("v")
    np.testing.assert_allclose(scene.target, [1.05, 0.85, 0.65])
    assert [s.value for s in scene._sliders] == pytest.approx([1.05, 0.85, 0.65])
    scene._sliders[0].value = -0.5
    np.testing.assert_allclose(scene.target, [-0.5, 0.85, 0.65])
    assert scene.canvas.frame["target"] == pytest.approx([-0.5, 0.85, 0.65])


def test_the_sliders_echoing_an_old_value_do_not_move_the_target_back():
    scene = ChainScene2D(reference_step_2d, play=True)  # no event loop: nothing ticks
    scene._on_key("up")
    scene._sync_sliders()  # as the frame loop does, once the keys are still: y = 1.05
    for _ in range(3):
        scene._on_key("up")  # while the browser still shows y = 1.05
    scene._sliders[1].value = 1.05 - 1e-15  # 1.05 coming back, rounded by the browser
    np.testing.assert_allclose(scene.target, [1.2, 1.2])
    scene._sliders[1].value = 0.5  # the student drags the slider
    np.testing.assert_allclose(scene.target, [1.2, 0.5])


def test_while_keys_move_the_target_the_sliders_wait_for_the_keys_to_stop():
    scene = ChainScene2D(reference_step_2d, play=True)  # no event loop: nothing ticks
    scene._on_key("right")
    scene._sync_stale_sliders()  # the tick just after the key: too soon
    assert scene._sliders[0].value == pytest.approx(1.2)
    scene._key_moved_at -= SLIDER_QUIET  # the keys have been still long enough
    scene._sync_stale_sliders()
    assert scene._sliders[0].value == pytest.approx(1.25)


def test_keys_along_oz_do_nothing_in_2d():
    scene = ChainScene2D(reference_step_2d, play=False)
    scene._on_key("v")
    scene._on_key("b")
    np.testing.assert_allclose(scene.target, [1.2, 1.0])


def test_a_key_steps_at_once_while_playing():
    scene = ChainScene2D(reference_step_2d, play=True)  # no event loop: nothing ticks
    scene._on_key("left")
    assert scene.frame_count == 1
    np.testing.assert_allclose(scene.target, [1.15, 1.0])


def test_reset_restores_the_straight_chain():
    scene = ChainScene2D(reference_step_2d, play=False)
    for _ in range(5):
        scene.step_once()
    scene.reset()
    assert scene.frame_count == 0 and scene.error is None
    np.testing.assert_allclose(scene.chain.points[:, 0], [0.0, 1.0, 1.8, 2.4, 2.8])
    assert scene.canvas.frame["frame"] == 0


def test_the_buttons_drive_the_loop():
    scene = ChainScene2D(reference_step_2d, play=False)
    scene._play_button.value = True
    assert scene.playing and scene._play_button.description == "Pause"
    scene.pause()
    assert not scene._play_button.value and scene._play_button.description == "Play"


def test_latest_definition_leaves_library_functions_alone():
    assert latest_definition(np.cos) is np.cos
    assert latest_definition(reference_step_2d) is reference_step_2d


# ------------------------------------------------------------------ canvas
def test_frames_go_to_open_views_as_messages_and_wait_in_first_frame_otherwise():
    keys, sent = [], []
    canvas = SceneCanvas("chain2d", {"width": 64, "height": 48}, on_key=keys.append)
    canvas.send = lambda content, buffers=None: sent.append(content)
    canvas.show({"points": [[0, 0], [1, 0]]})
    assert sent == [] and canvas.first_frame == {"points": [[0, 0], [1, 0]], "keys": 0}
    canvas._receive(canvas, {"type": "view", "open": True}, [])
    assert sent == [{"type": "frame", "frame": canvas.first_frame}]  # the new view's frame
    canvas._receive(canvas, {"type": "key", "key": "up", "seq": 7}, [])
    canvas.show({"points": [[0, 0], [0, 1]]})
    assert keys == ["up"]
    assert sent[-1] == {"type": "frame", "frame": {"points": [[0, 0], [0, 1]], "keys": 7}}
    assert canvas.first_frame["points"] == [[0, 0], [1, 0]]  # no trait sync per frame
    canvas._receive(canvas, {"type": "view", "open": False}, [])
    assert canvas.first_frame == canvas.frame and canvas.views == 0


def test_a_key_that_changes_nothing_is_still_answered_by_a_frame():
    scene = ChainScene2D(reference_step_2d, target=(0.0, 3.3), play=False)  # at the bound
    scene.canvas._receive(scene.canvas, {"type": "key", "key": "up", "seq": 3}, [])
    assert scene.canvas.frame["keys"] == 3


# ------------------------------------------------------------------ watch
@pytest.mark.parametrize("theta, reads", [(0.0, "2h15"), (-math.pi / 2, "2h30"),
                                          (math.pi / 2, "2h00"), (-2 * math.pi, "3h15")])
def test_watch_time(theta, reads):
    assert str(watch_time(theta)) == reads


@given(st.floats(-2 * math.pi, 2 * math.pi - 1e-9))
def test_theta_and_theta_minus_two_pi_read_one_hour_apart(theta):
    here, there = watch_time(theta), watch_time(theta - 2 * math.pi)
    assert here.minutes == there.minutes
    assert (there.hours - here.hours) % 12 == 1


def test_watch_scene_reads_the_time_from_the_slider():
    watch = WatchScene(lambda theta: np.array([np.cos(theta), np.sin(theta)]))
    assert str(watch.reading) == "2h15"
    watch._slider.value = -math.pi / 2
    assert str(watch.reading) == "2h30"
    np.testing.assert_allclose(watch.canvas.frame["points"][1], [0.0, -1.0], atol=1e-12)


def test_set_the_watch_uses_clock_inverse():
    def clock_inverse(x, y):
        return math.acos(x) * (-1 if y < 0 else 1)

    watch = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]), clock_inverse)
    assert watch.set_time(2, 30) == pytest.approx(-math.pi / 2)
    assert str(watch.reading) == "2h30"
    watch.set_time(2, 50)  # f⁻¹ gives 5π/6: the right minute hand, one hour early
    assert str(watch.reading) == "1h50"
    assert "reads 2h50" in watch._message.value
    assert round(angle_for_time(math.pi, WatchTime(2, 45)), 6) == round(-math.pi, 6)
    np.testing.assert_allclose(minute_hand_tip(15), [1.0, 0.0], atol=1e-12)


def test_watch_says_when_the_students_functions_fail():
    def clock_forward(theta):
        raise NotImplementedError

    watch = WatchScene(clock_forward, lambda x, y: None)
    assert watch.error.not_implemented and watch.canvas.frame["points"] == []
    assert "clock_forward is not implemented yet" in watch.canvas.frame["error"]
    bad = WatchScene(lambda t: [1, 2, 3], lambda x, y: None)
    assert "must return an array (x, y)" in bad.banner
    good = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]), lambda x, y: None)
    assert good.set_time(2, 30) is None
    assert "did you forget return" in good.banner


# ------------------------------------------------------------------ teach panel
def test_teach_panel_draws_the_students_chain():
    panel = TeachPanel(fk, [1.0, 0.5], thetas=[math.pi / 2, 0.0])
    np.testing.assert_allclose(panel.effector, [0.0, 1.5], atol=1e-12)
    panel._sliders[1].value = -math.pi / 2
    np.testing.assert_allclose(panel.effector, [0.5, 1.0], atol=1e-12)
    assert panel.banner == "" and "e = (0.500, 1.000)" in panel.canvas.frame["lines"]


@pytest.mark.parametrize("function, message", [
    (lambda lengths, thetas: None, "returned None: did you forget `return`?"),
    (lambda lengths, thetas: np.zeros((2, 2)), r"returned shape \(2, 2\); expected \(3, 2\)"),
    (lambda lengths, thetas: fk(lengths, thetas) + 1.0, r"q_0 \(row 0\) is at \(1, 1\)"),
    (lambda lengths, thetas: np.full((3, 2), np.nan), "row 0 holds NaN"),
])
def test_teach_panel_says_what_is_wrong(function, message):
    panel = TeachPanel(function, [1.0, 1.0])
    assert panel.points is None
    with pytest.raises(ValueError, match=message):
        check_points(function([1.0, 1.0], np.zeros(2)), np.array([1.0, 1.0]))
    assert panel.error is not None and panel.canvas.frame["error"]


def test_teach_panel_names_a_bar_of_the_wrong_length():
    panel = TeachPanel(lambda lengths, thetas: 2 * fk(lengths, thetas), [1.0, 1.0])
    assert panel.banner == "bar c_0 has length 2.000 but lengths[0] = 1.000"


def test_teach_panel_validates_thetas():
    with pytest.raises(ValueError, match="thetas must be 2 finite angles"):
        TeachPanel(fk, [1.0, 1.0], thetas=[0.0])


# ------------------------------------------------------------------ added behaviours
def press(scene, description):
    buttons = [w for box in scene.children if hasattr(box, "children") for w in box.children]
    next(b for b in buttons if getattr(b, "description", "") == description).click()


def test_the_step_button_pauses_and_runs_exactly_one_frame():
    scene = ChainScene2D(reference_step_2d, play=False)
    scene._playing = True  # as if playing, without an event loop
    press(scene, "Step")
    assert not scene.playing and scene.frame_count == 1
    press(scene, "Step")
    assert scene.frame_count == 2


def test_the_step_button_takes_the_fixed_step_and_clears_the_banner():
    scene = ChainScene2D(broken_step, play=False)
    scene.step_once()
    assert scene.error is not None
    scene._step = reference_step_2d  # as if the student had fixed the function
    press(scene, "Step")
    assert scene.error is None and scene.banner == ""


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
    message = watch._message.value
    watch._slider.value = -1.57  # the browser's rounded copy of −π/2
    assert watch.theta == pytest.approx(-math.pi / 2) and watch._message.value == message
    assert watch._slider.min <= 0.0 <= watch._slider.max
    assert round((0.0 - watch._slider.min) / watch._slider.step, 9) % 1 == 0


def test_a_wrong_clock_inverse_is_told_the_minute_hand_is_wrong():
    watch = WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]), lambda x, y: math.acos(x))
    watch.set_time(2, 30)  # acos(0) = π/2 without sgn: the hand points to 12, not 6
    assert "minute hand is not at" in watch._message.value
    assert "check(clock_inverse)" in watch._message.value


def test_the_frame_loop_does_not_start_without_an_event_loop():
    from threading import Thread

    from ccd.scenes.loop import FrameLoop

    started = []
    thread = Thread(target=lambda: started.append(FrameLoop(lambda: None).start()))
    thread.start()
    thread.join()
    assert started == [False]


def test_a_slider_moved_after_keys_catches_the_other_sliders_up_at_once():
    scene = ChainScene2D(reference_step_2d, target=(1.0, 1.0), play=False)
    scene._playing = True  # frames are sent at once; no timer syncs the sliders
    scene._on_key("up")
    x, y = scene._sliders
    assert y.value == pytest.approx(1.0)  # behind the keys' target, for now
    x.value = 0.5
    assert y.value == pytest.approx(1.05) and scene._stale_since is None
    np.testing.assert_allclose(scene.target, [0.5, 1.05])
