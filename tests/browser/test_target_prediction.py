"""The page moves the target in the animation frame of the key press, the slider drag or the
pointer drag, and the kernel's frames stay the truth (``ccd/scenes/static/scene.js``).

One notebook, opened and run once for the module, holds the scenes driven here: the 2D and
3D chain scenes, the race, the limits scene and a 2D scene whose step raises once the
target is past x = 1.3. Each test drives one of them as a student would (keys as the
browser sends them, the mouse on the sliders and on the target) and reads what the canvas
drew, draw by draw (``data-target``, ``data-shown``: the last input drawn, ``data-keys``:
the last the kernel answered).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from typing import Any

import pytest

from ccd.scenes.chain_controls import KEY_STEP

from . import jupyterlab as lab

pytestmark = pytest.mark.browser

STEPS = '''\
import numpy as np
from ccd.scenes import ChainScene2D, ChainScene3D
from ccd.scenes.race import RaceScene2D
from ccd.scenes.limits import LimitsScene2D
from ccd.solvers.ccd import ccd_step_2d, ccd_step_3d

def ccd_step_2d_limited(chain, target, joint, lower, upper):
    pass

def ccd_step_far(chain, target, joint):
    if target[0] > 1.3:
        raise ValueError("the target is too far")
    ccd_step_2d(chain, target, joint)'''
SCENES = {  # the scene's cell, its data-kind, its index among the scenes of that kind
    "chain2d": ("ChainScene2D(ccd_step_2d, target=(1.2, 1.0))", "chain2d", 0),
    "chain3d": ("ChainScene3D(ccd_step_3d, target=(1.0, 0.8, 0.6))", "chain3d", 0),
    "race": ("RaceScene2D(ccd_step_2d, target=(1.2, 1.0))", "race", 0),
    "limits": ("LimitsScene2D(ccd_step_2d_limited, target=(1.2, 1.0))", "limits", 0),
    "raises": ("ChainScene2D(ccd_step_far, target=(1.2, 1.0))", "chain2d", 1),
}
ANSWER_TIMEOUT = 15.0
"""Seconds the kernel has to answer every input (a busy machine)."""

TRACE_JS = """(root) => {
  // Every target the canvas draws, in order, from now on (data-target is written by the
  // draw itself, only when it changes).
  if (root.__trace) root.__trace.observer.disconnect();
  const trace = { targets: [], observer: new MutationObserver(() =>
    trace.targets.push(JSON.parse(root.dataset.target))) };
  trace.observer.observe(root, { attributes: true, attributeFilter: ['data-target'] });
  root.__trace = trace;
}"""
PRESS_JS = """async ([canvas, root, keys, gap]) => {
  // Each key as the browser sends it (keydown, auto-repeat), `gap` ms apart; in the
  // animation frame after each, what the canvas drew: [input drawn, target].
  const seen = [];
  for (const key of keys) {
    canvas.dispatchEvent(new KeyboardEvent('keydown',
      { key, repeat: true, bubbles: true, cancelable: true }));
    await new Promise(done => requestAnimationFrame(() => {
      seen.push([Number(root.dataset.shown), JSON.parse(root.dataset.target)]);
      done();
    }));
    await new Promise(done => setTimeout(done, gap));
  }
  canvas.dispatchEvent(new KeyboardEvent('keyup', { key: keys[keys.length - 1], bubbles: true }));
  return seen;
}"""
ANSWERED_JS = """([root, seq]) => Number(root.dataset.keys) >= seq
  && Number(root.dataset.shown) === seq"""
SLIDER_WATCH_JS = """([root, readout]) => {
  // At each mouse move of a slider drag, in the animation frame after it: the slider's
  // readout and the target drawn.
  const seen = [];
  const look = () => requestAnimationFrame(() =>
    seen.push([Number(readout.textContent), JSON.parse(root.dataset.target)]));
  // On the window, bubbling: after the slider's own listeners (noUiSlider, in ipywidgets,
  // follows the mouse events, on the document).
  window.addEventListener('mousemove', look);
  root.__sliderWatch = { seen, stop: () => window.removeEventListener('mousemove', look) };
}"""

SLIDER_CHANGES_JS = """([root, readout]) => {
  // At each change of a slider's readout: the last input drawn, and the last input the
  // frame drawn answers.
  const seen = [];
  const observer = new MutationObserver(() =>
    seen.push([Number(root.dataset.shown), Number(root.dataset.keys)]));
  observer.observe(readout, { childList: true, characterData: true, subtree: true });
  root.__sliderChanges = { seen, stop: () => observer.disconnect() };
}"""


@pytest.fixture(scope="module")
def scenes(module_page: Any, lab_server: lab.LabServer) -> Iterator[dict[str, Any]]:
    """The notebook of the scenes, run: each scene's locator by name."""
    cells = [STEPS, *(cell for cell, _kind, _index in SCENES.values())]
    name = lab.write_notebook(lab_server.root_dir, "prediction.ipynb", cells)
    lab.switch_notebook(module_page, lab_server, name)
    result = lab.run_all(module_page)
    assert result.unexecuted == [], lab.error_outputs(module_page)
    yield {name: module_page.locator(f'.ccd-scene[data-kind="{kind}"]').nth(index)
           for name, (_cell, kind, index) in SCENES.items()}


def cell_of(scene: Any) -> Any:
    """The notebook cell whose output holds `scene` (its own, among scenes of one kind)."""
    return scene.locator("xpath=ancestor::div[contains(concat(' ', normalize-space(@class),"
                         " ' '), ' jp-Cell ')][1]")


def slider_of(scene: Any, axis: str) -> Any:
    """The slider "target `axis`" of `scene`."""
    label = scene.page.locator(".widget-label", has_text=f"target {axis}")
    return cell_of(scene).locator(".widget-slider").filter(has=label).first


def read(readout: Any) -> float:
    """The number a slider's readout shows (its minus sign is U+2212)."""
    return float(readout.inner_text().replace("\u2212", "-"))


def shown(scene: Any) -> tuple[int, list[float]]:
    """The last input the canvas drew, and the target it drew."""
    raw = scene.evaluate("r => [r.dataset.shown, r.dataset.target]")
    return int(raw[0]), json.loads(raw[1])


def start_trace(scene: Any) -> None:
    scene.evaluate(TRACE_JS)


def trace(scene: Any) -> list[list[float]]:
    """The targets drawn since :func:`start_trace`."""
    return scene.evaluate("r => r.__trace.targets")


def focused(scene: Any) -> Any:
    """The scene's canvas, in view, with the keyboard."""
    lab.centre_in_view(scene)
    canvas = scene.locator("canvas").first
    canvas.click(position={"x": 5, "y": 5})
    return canvas


def press(scene: Any, canvas: Any, keys: list[str], gap_ms: float = 33) -> list[list]:
    """Press `keys` (auto-repeat: 30 a second); what was drawn in the frame after each."""
    return scene.page.evaluate(PRESS_JS, [canvas.element_handle(), scene.element_handle(),
                                          keys, gap_ms])


def wait_answered(scene: Any, seq: int) -> None:
    """Until the kernel's frames answer input `seq` and the canvas drew them."""
    lab.wait_until(lambda: scene.page.evaluate(ANSWERED_JS, [scene.element_handle(), seq]),
                   ANSWER_TIMEOUT, f"the kernel to answer input {seq}")


def moved(target: list[float], axis: int, by: float) -> list[float]:
    out = list(target)
    out[axis] += by
    return out


def assert_close(a: list[float], b: list[float], tolerance: float = 1e-9) -> None:
    assert lab.distance(a, b) <= tolerance, (a, b)


def assert_each_key_drawn_in_its_frame(seen: list[list], first_seq: int,
                                       start: list[float], axis: int, sign: int) -> None:
    """The frame after the k-th key drew input k and the target moved k steps."""
    for k, (seq, target) in enumerate(seen, start=1):
        assert seq == first_seq + k, f"key {k}: the frame after it drew input {seq}"
        assert_close(target, moved(start, axis, sign * k * KEY_STEP))


def assert_steady(targets: list[list[float]], start: list[float], end: list[float]) -> None:
    """Each coordinate of the targets drawn goes from `start` to `end` one way only: no jump
    back, no move past the end (a move applied twice)."""
    for axis, (a, b) in enumerate(zip(start, end, strict=True)):
        values = [a] + [t[axis] for t in targets] + [b]
        steps = [v - u for u, v in zip(values, values[1:], strict=False)]
        assert all(d >= -1e-9 for d in steps) or all(d <= 1e-9 for d in steps), (
            f"axis {axis} went back and forth: {values}")


def burst(scene: Any, keys: list[str], axis: int, sign: int) -> list[float]:
    """Keys pressed in a burst: each drawn in its own frame, the targets drawn steady, the
    kernel agreeing once it answers; the target at the end."""
    canvas = focused(scene)
    seq, start = shown(scene)
    start_trace(scene)
    seen = press(scene, canvas, keys)
    assert_each_key_drawn_in_its_frame(seen, seq, start, axis, sign)
    wait_answered(scene, seq + len(keys))
    _, end = shown(scene)
    assert_close(end, moved(start, axis, sign * len(keys) * KEY_STEP))
    assert_steady(trace(scene), start, end)
    return end


@pytest.mark.parametrize("name, keys, axis, sign", [
    ("chain2d", ["ArrowRight"] * 12, 0, +1),
    ("chain3d", ["v"] * 8, 2, +1),
    ("race", ["ArrowUp"] * 8, 1, +1),
    ("limits", ["ArrowLeft"] * 8, 0, -1),
])
def test_each_key_of_a_burst_moves_the_target_in_its_own_frame(scenes: dict, name: str,
                                                              keys: list[str], axis: int,
                                                              sign: int) -> None:
    """A burst of keys (30 a second, as held keys repeat): the frame after each key shows
    the target moved by it; the targets drawn never go back nor past where the kernel
    ends, which is where the page said."""
    burst(scenes[name], keys, axis, sign)
    assert lab.scene_state(scenes[name]).error == ""


def test_keys_mixed_with_a_slider_drag_land_where_the_kernel_does(scenes: dict) -> None:
    """Keys, a drag of "target y" with the mouse, keys again, none waiting for the kernel:
    the frame after each pointer move shows the slider's value; the target drawn only goes
    one way on each axis, and ends where the kernel puts it."""
    scene = scenes["chain2d"]
    canvas = focused(scene)
    seq, start = shown(scene)
    start_trace(scene)
    press(scene, canvas, ["ArrowLeft"] * 4)
    y_slider = slider_of(scene, "y")
    readout = y_slider.locator(".widget-readout")
    scene.page.evaluate(SLIDER_WATCH_JS, [scene.element_handle(), readout.element_handle()])
    handle = y_slider.locator(".noUi-handle").first
    handle.scroll_into_view_if_needed()
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page = scene.page
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 45, y, steps=9)
    page.mouse.up()
    seen = scene.evaluate("r => { r.__sliderWatch.stop(); return r.__sliderWatch.seen; }")
    press(scene, focused(scene), ["ArrowLeft"] * 4)
    last = shown(scene)[0]
    wait_answered(scene, last)
    _, end = shown(scene)
    assert len(seen) >= 5 and all(abs(target[1] - value) <= 0.005 for value, target in seen), seen
    assert end[1] > start[1] + 0.2 and abs(end[1] - read(readout)) <= 0.005
    assert_close([end[0]], [start[0] - 8 * KEY_STEP])
    assert_steady(trace(scene), start, end)


def test_held_keys_bring_the_sliders_along_and_land_on_the_target(scenes: dict) -> None:
    """Held ← for 1.2 s: the "target x" slider moves along (it shows the target drawn) and
    reads the target once the key is let go; so does the kernel's slider."""
    scene = scenes["chain2d"]
    canvas = focused(scene)
    readout = slider_of(scene, "x").locator(".widget-readout")
    readout.evaluate("el => { el.__seen = []; el.__observer = new MutationObserver(() => "
                     "el.__seen.push(el.textContent)); el.__observer.observe(el, "
                     "{ childList: true, characterData: true, subtree: true }); }")
    press(scene, canvas, ["ArrowLeft"] * 36)
    wait_answered(scene, shown(scene)[0])
    values = readout.evaluate("el => { el.__observer.disconnect(); return el.__seen; }")
    target = shown(scene)[1]
    assert len(set(values)) >= 6, values
    lab.wait_until(lambda: abs(read(readout) - target[0]) <= 0.005, 2.0,
                   "the slider to read the target")


def test_a_key_moves_the_sliders_with_the_frame_that_answers_it(scenes: dict) -> None:
    """The sliders show the target drawn, but not in the animation frame that draws a key
    ahead of the kernel (a slider's update there held the kernel's answer back): the
    slider moves when the frame answering the key is drawn."""
    scene = scenes["chain2d"]
    canvas = focused(scene)
    readout = slider_of(scene, "x").locator(".widget-readout")
    seq, start = shown(scene)
    wait_answered(scene, seq)
    scene.page.wait_for_timeout(300)  # the sliders' last update well past
    scene.page.evaluate(SLIDER_CHANGES_JS, [scene.element_handle(), readout.element_handle()])
    key, sign = ("ArrowLeft", -1) if start[0] > 0 else ("ArrowRight", 1)
    press(scene, canvas, [key])
    wait_answered(scene, seq + 1)
    lab.wait_until(lambda: abs(read(readout) - (start[0] + sign * KEY_STEP)) <= 0.005, 5.0,
                   "the slider to read the target the key moved")
    seen = scene.evaluate("r => { r.__sliderChanges.stop(); return r.__sliderChanges.seen; }")
    assert seen and all(answered >= seq + 1 for _drawn, answered in seen), seen


def test_every_scene_draws_on_an_opaque_canvas(scenes: dict) -> None:
    """An opaque canvas is not blended with the page under it: a cheaper frame, the key's
    answer drawn sooner."""
    for name, scene in scenes.items():
        alpha = scene.locator("canvas").first.evaluate(
            "c => c.getContext('2d').getContextAttributes().alpha")
        assert alpha is False, name


STATUS_WATCH_JS = """() => {
  // Every status JupyterLab shows for the notebook's kernel from now on.
  const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
  const seen = [];
  const onStatus = (_kernel, status) => seen.push(status);
  kernel.statusChanged.connect(onStatus);
  window.__statuses = { seen, stop: () => kernel.statusChanged.disconnect(onStatus) };
}"""
RUN_CELL_CODE_JS = """async () => {
  // A cell's code, run in the notebook's kernel as a cell runs it (an execute_request).
  const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
  await kernel.requestExecute({ code: 'import time; time.sleep(0.2)' }).done;
  for (let waited = 0; kernel.status !== 'idle' && waited < 5000; waited += 20) {
    await new Promise(done => setTimeout(done, 20));
  }
}"""


def test_keys_leave_the_kernel_shown_idle_and_a_running_cell_shows_it_busy(scenes: dict) -> None:
    """``python -m ccd lab`` (ccd/course/lab.py), which started this JupyterLab: the kernel's
    busy and idle around each key are not shown (they changed the toolbar and the tab's icon
    twice per key); those of code that runs still are."""
    scene = scenes["chain2d"]
    canvas = focused(scene)
    seq = shown(scene)[0]
    wait_answered(scene, seq)
    scene.page.evaluate(STATUS_WATCH_JS)
    press(scene, canvas, ["ArrowUp"] * 10 + ["ArrowDown"] * 10)
    wait_answered(scene, seq + 20)
    scene.page.wait_for_timeout(300)  # the frame loop's frames, and the sliders', all in
    during_keys = scene.page.evaluate("() => window.__statuses.seen.slice()")
    scene.page.evaluate(RUN_CELL_CODE_JS)
    statuses = scene.page.evaluate("() => { window.__statuses.stop(); "
                                   "return window.__statuses.seen; }")
    assert during_keys == [], during_keys
    assert statuses[-2:] == ["busy", "idle"], statuses


def click_button(scene: Any, text: str) -> None:
    """Click the scene's button `text` while the canvas has the keyboard (the hint line
    under the canvas changes as the press takes it: the button must not move)."""
    cell_of(scene).locator("button", has_text=text).first.click()


def test_pause_and_reset_keep_the_target_the_keys_moved(scenes: dict) -> None:
    """Paused, keys still move the target in their own frames; Reset, pressed in the middle
    of a burst, straightens the chain and leaves the target where the keys put it."""
    scene = scenes["race"]
    click_button(scene, "Pause")
    lab.wait_until(lambda: not lab.scene_state(scene).playing, 10, "the scene to pause")
    burst(scene, ["ArrowDown"] * 6, 1, -1)
    canvas = focused(scene)
    seq, start = shown(scene)
    start_trace(scene)
    press(scene, canvas, ["ArrowRight"] * 3)
    click_button(scene, "Reset")
    seen = press(scene, focused(scene), ["ArrowRight"] * 3)
    wait_answered(scene, seen[-1][0])
    _, end = shown(scene)
    assert_close(end, moved(start, 0, 6 * KEY_STEP))
    assert_steady(trace(scene), start, end)
    state = lab.scene_state(scene)
    assert state.frame == 0 and state.effector[1] == 0  # reset: straight along Ox
    click_button(scene, "Play")


def test_a_step_that_raises_shows_its_banner_and_the_keys_still_move_the_target(
        scenes: dict) -> None:
    """The step raises once t is past x = 1.3: the scene pauses with the banner naming
    the student's function, and every key still moves the target, in its own frame."""
    scene = scenes["raises"]
    burst(scene, ["ArrowRight"] * 6, 0, +1)
    lab.wait_until(lambda: "too far" in lab.scene_state(scene).error, ANSWER_TIMEOUT,
                   "the banner")
    banner = scene.locator(".ccd-banner")
    assert banner.is_visible() and "ccd_step_far" in banner.inner_text()
    assert not lab.scene_state(scene).playing
    burst(scene, ["ArrowLeft"] * 3, 0, -1)


def target_on_page(scene: Any) -> tuple[float, float]:
    """Where the canvas draws the target, in page coordinates."""
    x, y, left, top = scene.evaluate("r => { const c = r.querySelector('canvas')"
                                     ".getBoundingClientRect(); return [...r.__ccd.target(),"
                                     " c.left, c.top]; }")
    return left + x, top + y


def drag(page: Any, start: tuple[float, float], by: tuple[float, float]) -> None:
    page.mouse.move(*start)
    page.mouse.down()
    page.mouse.move(start[0] + by[0], start[1] + by[1], steps=10)
    page.mouse.up()


def sliders_read(scene: Any, target: list[float]) -> bool:
    for axis, value in zip("xyz", target, strict=False):
        if abs(read(slider_of(scene, axis).locator(".widget-readout")) - value) > 0.005:
            return False
    return True


def test_the_target_dragged_in_2d_goes_where_the_pointer_takes_it(scenes: dict) -> None:
    """Grabbed with the mouse, the 2D target follows the pointer (its grip kept), steadily;
    the kernel takes it there, and the sliders read it."""
    scene = scenes["limits"]
    lab.centre_in_view(scene)
    _, start = shown(scene)
    grabbed = target_on_page(scene)
    start_trace(scene)
    drag(scene.page, grabbed, (60, -30))
    wait_answered(scene, shown(scene)[0])
    _, end = shown(scene)
    x, y = target_on_page(scene)
    assert abs(x - grabbed[0] - 60) < 0.5 and abs(y - grabbed[1] + 30) < 0.5, (grabbed, x, y)
    assert_steady(trace(scene), start, end)
    lab.wait_until(lambda: sliders_read(scene, end), 5.0, "the sliders to read the target")
    lab.save_screenshot(cell_of(scene), "target-dragged-2d")


def test_the_3d_target_dragged_moves_in_its_plane_and_a_drag_elsewhere_orbits(
        scenes: dict) -> None:
    """In 3D, dragging the cube moves it in its horizontal plane (z kept); dragging
    elsewhere orbits the view and leaves the target where it is."""
    scene = scenes["chain3d"]
    canvas = scene.locator("canvas").first
    lab.centre_in_view(scene)
    _, start = shown(scene)
    drag(scene.page, target_on_page(scene), (50, 25))
    wait_answered(scene, shown(scene)[0])
    _, end = shown(scene)
    assert end[2] == start[2] and lab.distance(end[:2], start[:2]) > 0.1, (start, end)
    lab.wait_until(lambda: sliders_read(scene, end), 5.0, "the sliders to read the target")
    lab.save_screenshot(cell_of(scene), "target-dragged-3d")
    labels = scene.get_attribute("data-labels")
    box = canvas.bounding_box()
    drag(scene.page, (box["x"] + 30, box["y"] + box["height"] - 30), (120, -40))
    lab.wait_until(lambda: scene.get_attribute("data-labels") != labels, 5.0, "the orbit")
    assert shown(scene)[1] == end
