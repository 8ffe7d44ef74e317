"""The live scenes of the solution notebooks, driven in a real JupyterLab.

Each test runs a whole solution notebook in JupyterLab (headless Chromium: one page, where
JupyterLab loads once and each test opens its notebook with ``lab.switch_notebook``), then uses
the scene as a student would: keyboard on the canvas, target sliders, play button, and
reads the scene's DOM contract (``.ccd-scene`` ``data-*`` attributes) to check that the
chain follows the target, with no error shown anywhere.
"""

from __future__ import annotations

import json
import math
import time
from typing import Any

import pytest

from . import jupyterlab as lab

pytestmark = pytest.mark.browser

EPSILON = 0.01  # ε of the course: the effector is "on" the target below this distance
KEY_TIMEOUT = 15.0
"""Seconds a key's move, or the sliders, may take to show: a fraction of one on idle cores;
on loaded ones the kernel works through the queued key presses first (waits, not a limit)."""
SOLUTIONS = lab.REPO_ROOT / "solutions"
#: Arrow keys of the TargetController: (key, axis, sign of the move).
ARROWS = [("ArrowRight", 0, +1), ("ArrowLeft", 0, -1), ("ArrowUp", 1, +1), ("ArrowDown", 1, -1)]
#: V and B move the target along Oz (3D only), in opposite directions.
DEPTH_KEYS = ["v", "b"]


def active_cell_index(page: Any) -> int:
    """Index of the notebook's active cell (keys must not leak to the notebook)."""
    return page.evaluate("() => window.jupyterapp.shell.currentWidget.content.activeCellIndex")


def press_and_wait_move(scene: Any, canvas: Any, key: str, times: int = 3) -> list[float]:
    """Press ``key`` on the canvas; return the target's move (new − old), once it shows."""
    before = lab.scene_state(scene).target
    assert before is not None, "the scene has no target to move"
    lab.press_keys(canvas, [key] * times)

    def moved() -> list[float] | None:
        after = lab.scene_state(scene).target
        delta = [a - b for a, b in zip(after, before, strict=True)]
        return delta if max(map(abs, delta)) > 1e-9 else None

    def settled() -> list[float] | None:  # every press arrived: under load they trickle in
        first = moved()
        time.sleep(0.3)
        return first if first is not None and moved() == first else None
    return lab.wait_until(settled, KEY_TIMEOUT, f"key {key!r} to move the target")


def assert_moves_along(delta: list[float], axis: int, key: str) -> None:
    """The move changed component ``axis`` only."""
    others = [abs(d) for i, d in enumerate(delta) if i != axis]
    assert abs(delta[axis]) > 1e-6 and max(others) < 1e-6, (
        f"key {key!r} should move the target along axis {axis} only, moved it by {delta}")


def check_arrow_keys(scene: Any, canvas: Any) -> None:
    """Arrows move the target: Right/Left along +x/−x, Up/Down along +y/−y."""
    for key, axis, sign in ARROWS:
        delta = press_and_wait_move(scene, canvas, key)
        assert_moves_along(delta, axis, key)
        assert math.copysign(1, delta[axis]) == sign, f"{key!r} moved the target by {delta}"


def check_depth_keys(scene: Any, canvas: Any) -> None:
    """V and B move the target along Oz only, in opposite directions."""
    deltas = [press_and_wait_move(scene, canvas, key) for key in DEPTH_KEYS]
    for key, delta in zip(DEPTH_KEYS, deltas, strict=True):
        assert_moves_along(delta, 2, key)
    assert deltas[0][2] * deltas[1][2] < 0, f"V and B should move opposite ways: {deltas}"


def reachable_goal(effector: list[float]) -> list[float]:
    """A target the chain can reach: its start effector turned 90° about Oz, scaled 0.9.

    The root q_0 is at the origin and the reachable workspace is symmetric about it, so
    a point at 0.9 of a reached distance is reachable for chains whose bars are of
    comparable lengths (rounded to the sliders' two decimals).
    """
    turned = [-effector[1], effector[0], *effector[2:]]
    return [round(0.9 * value, 2) for value in turned]


def target_slider(axis: str, language: str) -> str:
    """The description of the slider of the target's `axis` ("target x", "cible x")."""
    return lab.label("scenes.chain.slider_target", language, axis=axis)


def sliders_show_target(page: Any, scene: Any, language: str = "en") -> bool:
    """True when every "target x/y/z" slider's readout shows the scene's target (a readout
    writes a negative value with U+2212, the minus sign)."""
    target = lab.scene_state(scene).target or []
    for axis, value in zip("xyz", target, strict=False):
        readout = lab.slider(page, scene, target_slider(axis, language)).locator(
            ".widget-readout")
        try:
            shown = float(readout.inner_text(timeout=2000).replace("\u2212", "-"))
        except ValueError:
            return False
        if abs(shown - value) > 0.011:
            return False
    return True


def set_target_with_sliders(page: Any, scene: Any, goal: list[float],
                            language: str = "en") -> None:
    """Type ``goal`` into the "target x/y/z" sliders' readouts; check the scene took it.

    The sliders catch up with the keys' target once the keys are still: wait for that
    first, as a student would see them settle, so that typing does not race it.
    """
    lab.wait_until(lambda: sliders_show_target(page, scene, language), KEY_TIMEOUT,
                   "the sliders to catch up with the keys")
    for axis, value in zip("xyz", goal, strict=False):
        lab.set_slider(page, scene, target_slider(axis, language), value)

    def taken() -> bool:
        target = lab.scene_state(scene).target
        return target is not None and lab.distance(target, goal) < 0.02
    lab.wait_until(taken, KEY_TIMEOUT, f"the sliders to set the target to {goal}")


def assert_no_errors(page: Any, scene: Any, console_log: lab.ConsoleLog) -> None:
    """No error output in the notebook, no JavaScript error, empty ``data-error``."""
    errors = lab.all_errors(page, console_log)
    assert errors == [], "errors shown to the user:\n" + "\n".join(errors)
    assert lab.scene_state(scene).error == ""


def run_notebook(page: Any) -> None:
    """Run all cells; every code cell must have run."""
    result = lab.run_all(page)
    assert result.unexecuted == [] or lab.error_outputs(page), (
        f"code cells {result.unexecuted} did not run after {result.attempts} Run All")
    assert lab.error_outputs(page) == [], "\n".join(lab.error_outputs(page))
    assert result.unexecuted == []


def drive_chain_scene(page: Any, console_log: lab.ConsoleLog, kind: str, shot: str,
                      language: str = "en") -> None:
    """Play the scene, move the target with keys then sliders; the chain must follow."""
    run_notebook(page)
    scene = lab.scene_locator(page, kind)
    lab.ensure_playing(page, scene, language=language)
    start = lab.scene_state(scene)
    canvas = scene.locator("canvas").first
    canvas.click()
    cell = active_cell_index(page)
    check_arrow_keys(scene, canvas)
    if kind == "chain3d":
        check_depth_keys(scene, canvas)
    assert active_cell_index(page) == cell, "arrow keys on the canvas moved the notebook"
    goal = reachable_goal(start.effector)
    set_target_with_sliders(page, scene, goal, language)
    end = lab.wait_converged(scene, goal, EPSILON)
    assert end.frame > start.frame, f"no frame played: {start.frame} -> {end.frame}"
    assert_no_errors(page, scene, console_log)
    lab.save_screenshot(lab.centre_in_view(scene).page, shot)


def drag_on_canvas(page: Any, canvas: Any, dx: float = 120, dy: float = 60) -> None:
    """Drag the mouse across the canvas (orbits a 3D view)."""
    box = canvas.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx, y + dy, steps=12)
    page.mouse.up()


def check_orbit_keeps_target(page: Any, scene: Any, console_log: lab.ConsoleLog) -> None:
    """A mouse drag on the canvas moves the view, not the target, and raises nothing."""
    before = lab.scene_state(scene).target
    drag_on_canvas(page, scene.locator("canvas").first)
    time.sleep(0.5)
    assert lab.scene_state(scene).target == before, "dragging on the canvas moved the target"
    assert_no_errors(page, scene, console_log)


def test_ccd_2d_scene_follows_target(shared_page: Any, lab_server: lab.LabServer,
                                     module_console_log: lab.ConsoleLog) -> None:
    """Solution 03: the 2D chain chases a target moved by arrows and sliders."""
    lab.open_course_notebook(shared_page, lab_server, SOLUTIONS / "03_ccd_2d.ipynb",
                             "solutions/03_ccd_2d.ipynb", reuse=True)
    drive_chain_scene(shared_page, module_console_log, "chain2d", "03_ccd_2d-scene")


def test_ccd_3d_scene_follows_target(shared_page: Any, lab_server: lab.LabServer,
                                     module_console_log: lab.ConsoleLog) -> None:
    """Solution 04: arrows, V/B and sliders move the 3D target; orbiting does not."""
    page = shared_page
    lab.open_course_notebook(page, lab_server, SOLUTIONS / "04_ccd_3d.ipynb",
                             "solutions/04_ccd_3d.ipynb", reuse=True)
    drive_chain_scene(page, module_console_log, "chain3d", "04_ccd_3d-scene")
    check_orbit_keeps_target(page, lab.scene_locator(page, "chain3d"), module_console_log)
    lab.save_screenshot(page, "04_ccd_3d-orbited")


def test_clock_hand_watch_renders(shared_page: Any, lab_server: lab.LabServer,
                                  module_console_log: lab.ConsoleLog) -> None:
    """Solution 01: the live watch renders after Run All, without any error."""
    page = shared_page
    lab.open_course_notebook(page, lab_server, SOLUTIONS / "01_clock_hand.ipynb",
                             "solutions/01_clock_hand.ipynb", reuse=True)
    run_notebook(page)
    scene = lab.scene_locator(page, "watch")
    assert_no_errors(page, scene, module_console_log)
    lab.save_screenshot(lab.centre_in_view(scene).page, "01_clock_hand-watch")


# ------------------------------------------------------------------ labels, sliders, stuck
REFERENCE_2D = '''\
import numpy as np
from ccd.chain import Chain
from ccd.scenes import ChainScene2D, ChainScene3D

def ccd_step_2d(chain, target, joint):
    a, b = chain.effector - chain.joint(joint), np.asarray(target) - chain.joint(joint)
    chain.rotate_around(joint, np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b))
    if joint > 0:
        ccd_step_2d(chain, target, joint - 1)

def ccd_step_3d(chain, target, joint):
    a, b = chain.effector - chain.joint(joint), np.asarray(target) - chain.joint(joint)
    axis = np.cross(a, b)
    if np.linalg.norm(axis) > 1e-9 * np.linalg.norm(a) * np.linalg.norm(b):
        chain.rotate_around(joint, np.arctan2(np.linalg.norm(axis), a @ b), axis)
    if joint > 0:
        ccd_step_3d(chain, target, joint - 1)'''
STUCK = '''\
scene = ChainScene2D(ccd_step_2d, target=(-2.0, 0.0), play=False)
scene.chain = Chain.from_points([(0, 0), (1, 0), (0.2, 0), (-0.4, 0), (-0.8, 0)])
scene.play()
scene'''
#: The scenes of the issues below, one a cell after the reference steps, in one notebook run
#: once for the module (each scene rests once its picture is still, so none slows another).
ISSUE_SCENES = {
    "labels chain2d": "ChainScene2D(ccd_step_2d, target=(1.2, 1.0))",
    "labels chain3d": "ChainScene3D(ccd_step_3d, target=(1.0, 0.8, 0.6))",
    "sliders follow": "ChainScene2D(ccd_step_2d, target=(2.6, 0.3))",
    "sliders wide": "ChainScene2D(ccd_step_2d, play=False)",
    "watch": "WatchScene(lambda t: np.array([np.cos(t), np.sin(t)]))",
    "stuck": STUCK,
}


def open_issue_scenes(page: Any, server: lab.LabServer) -> str:
    """Open the notebook of :data:`ISSUE_SCENES` in `page` and run it whole; its name."""
    cells = [REFERENCE_2D + "\nfrom ccd.scenes import WatchScene", *ISSUE_SCENES.values()]
    name = lab.write_notebook(server.root_dir, "issue_scenes.ipynb", cells)
    lab.switch_notebook(page, server, name)
    run_notebook(page)
    return name


@pytest.fixture(scope="module")
def issue_notebook(module_page: Any, lab_server: lab.LabServer) -> str:
    """The notebook of :data:`ISSUE_SCENES`, run whole in the module's page (once)."""
    return open_issue_scenes(module_page, lab_server)


@pytest.fixture
def issue_scenes(issue_notebook: str, module_page: Any, lab_server: lab.LabServer) -> Any:
    """The module's page showing the notebook of :data:`ISSUE_SCENES` (the page the
    solution tests share: run again only if one of them came in between)."""
    if lab.current_path(module_page) != issue_notebook:
        open_issue_scenes(module_page, lab_server)
    return module_page


def issue_scene(page: Any, name: str, kind: str) -> Any:
    """The scene of :data:`ISSUE_SCENES` `name` (of `kind`), centred in the view."""
    cell = 2 + list(ISSUE_SCENES).index(name)  # after the title and the reference steps
    return lab.centre_in_view(lab.scene_locator(page.locator(".jp-Cell").nth(cell), kind))


def label_boxes(scene: Any) -> list[list]:
    """The labels drawn on the canvas: [name, left, top, width, height] (CSS px)."""
    raw = scene.get_attribute("data-labels")
    assert raw, "the scene writes no data-labels"
    return json.loads(raw)


def overlapping(boxes: list[list]) -> list[tuple[str, str]]:
    """The pairs of labels whose boxes overlap (by more than half a pixel each way)."""
    pairs = []
    for i, (name, x, y, w, h) in enumerate(boxes):
        for other, u, v, p, q in boxes[i + 1:]:
            if min(x + w, u + p) - max(x, u) > 0.5 and min(y + h, v + q) - max(y, v) > 0.5:
                pairs.append((name, other))
    return pairs


@pytest.mark.parametrize("kind, goal", [("chain2d", [1.2, 1.0]), ("chain3d", [1.0, 0.8, 0.6])])
def test_the_labels_never_overlap_once_the_target_is_reached(issue_scenes: Any, kind: str,
                                                             goal: list[float]) -> None:
    """The issue: the e and t labels overlapped once e reached t. Every label's box
    (t, e, q_0 … q_3) is apart from every other, reached and, in 3D, from three views."""
    page = issue_scenes
    scene = issue_scene(page, f"labels {kind}", kind)
    lab.wait_converged(scene, goal, EPSILON)
    time.sleep(0.3)
    views = [label_boxes(scene)]
    lab.save_screenshot(scene, f"labels-{kind}-reached")
    if kind == "chain3d":
        for dx, dy in [(160, 0), (-90, 70), (40, -140)]:
            drag_on_canvas(page, scene.locator("canvas").first, dx, dy)
            time.sleep(0.3)
            views.append(label_boxes(scene))
        lab.save_screenshot(scene, f"labels-{kind}-orbited")
    for boxes in views:
        assert sorted(b[0] for b in boxes) == ["e", "q0", "q1", "q2", "q3", "t"]
        assert overlapping(boxes) == [], boxes


FOLLOW_JS = """async ([canvas, readout, root, moves, seconds]) => {
  // A held ← (auto-repeat at 30 Hz) until the "target x" slider has moved `moves` times,
  // or for `seconds` at most, then let go; every 50 ms, what the slider shows and the
  // scene's target x.
  const samples = [];
  const fire = () => canvas.dispatchEvent(new KeyboardEvent('keydown',
    { key: 'ArrowLeft', repeat: true, bubbles: true, cancelable: true }));
  const shown = () => Number((readout.textContent || readout.value).replace('\u2212', '-'));
  let changes = 0;
  const look = () => {
    const now = [shown(), JSON.parse(root.dataset.target)[0]];
    if (samples.length && Math.abs(now[0] - samples[samples.length - 1][0]) > 1e-9)
      changes += 1;
    samples.push(now);
  };
  const started = performance.now();
  const keys = setInterval(fire, 1000 / 30);
  await new Promise(done => {
    const sampler = setInterval(() => {
      look();
      if (changes >= moves || performance.now() - started > seconds * 1000) {
        clearInterval(sampler);
        done();
      }
    }, 50);
  });
  clearInterval(keys);
  canvas.dispatchEvent(new KeyboardEvent('keyup', { key: 'ArrowLeft', bubbles: true }));
  return { samples, seconds: (performance.now() - started) / 1000 };
}"""
HELD_MOVES = 3
"""Slider moves asked for while ← is held (before the fix: not one)."""
HELD_LIMIT = 3.5
"""Seconds ← may be held for them: about four moves a second on idle cores, two in 1.2 s
seen under load; within it the target (0.05 a press at 30 Hz, from x = 2.6) stays inside
the sliders' bound (±3.3), so it never stops moving."""
LANDING_LIMIT = 10.0
"""Seconds the sliders may take to land on the target once ← is let go: a fraction of one
on idle cores; a loaded kernel first works through the key presses queued before."""


def test_the_sliders_follow_the_target_while_a_key_is_held(issue_scenes: Any) -> None:
    """The issue: a slider read −2.00 while the target was near −1.35. Held ←, the
    "target x" slider moves along with t (about four times a second on idle cores; before,
    not once while the key was held), and lands on it. The key is held until the slider
    has moved three times (within a limit far above what a loaded machine needs), so that
    load slows the test down rather than failing it."""
    page = issue_scenes
    scene = issue_scene(page, "sliders follow", "chain2d")
    canvas = scene.locator("canvas").first
    canvas.click()
    readout = lab.slider(page, scene, "target x").locator(".widget-readout")
    held = page.evaluate(FOLLOW_JS, [canvas.element_handle(), readout.element_handle(),
                                     scene.element_handle(), HELD_MOVES, HELD_LIMIT])
    samples = held["samples"]
    shown = [s for s, _ in samples]
    lags = [abs(s - t) for s, t in samples]
    changes = sum(1 for a, b in zip(shown, shown[1:], strict=False) if abs(a - b) > 1e-9)
    print(f"slider lag while ← is held: max {max(lags):.2f}, "
          f"median {sorted(lags)[len(lags) // 2]:.2f}; {changes} slider moves in "
          f"{held['seconds']:.1f} s")
    assert changes >= HELD_MOVES, (
        f"the slider moved {changes} times in {held['seconds']:.1f} s of a held key: {samples}")
    lab.wait_until(lambda: sliders_show_target(page, scene), LANDING_LIMIT,
                   "the sliders to land on the target once the key is released")


def test_the_sliders_give_a_pixel_about_a_hundredth(issue_scenes: Any) -> None:
    """The issue: 124 px of track for the watch's 4π (0.1 rad a pixel). Measured here: the
    track of each slider, and the range one pixel of it spans."""
    page = issue_scenes
    for name, kind, description, span, most in [
            ("sliders wide", "chain2d", "target x", 6.6, 0.015),
            ("watch", "watch", "θ", 4 * math.pi, 0.025)]:
        scene = issue_scene(page, name, kind)
        track = lab.slider(page, scene, description).locator(".slider-container").first
        width = track.bounding_box()["width"]
        print(f"{kind} slider {description!r}: track {width:.0f} px, "
              f"{span / width:.4f} a pixel")
        assert span / width <= most, (kind, width)


def test_a_stuck_chain_says_so_until_the_target_moves(issue_scenes: Any) -> None:
    """The issue's pose: the chain folded flat along Ox, t on that line at 1.200 from e.
    The scene says CCD is stuck and what gets it out; moving the target clears it."""
    page = issue_scenes
    scene = issue_scene(page, "stuck", "chain2d")
    note = scene.locator(".ccd-note")
    lab.wait_until(lambda: note.is_visible(), 10, "the scene to say it is stuck")
    assert note.inner_text().startswith("CCD is stuck: seen from every joint")
    assert "Move the target" in note.inner_text()
    assert abs(lab.scene_state(scene).distance - 1.2) < 1e-9
    lab.save_screenshot(scene, "scene-stuck")
    canvas = scene.locator("canvas").first
    canvas.click()
    page.keyboard.press("ArrowUp")
    lab.wait_until(lambda: not note.is_visible(), KEY_TIMEOUT,
                   "the note to go once the target moves")
    lab.wait_until(lambda: lab.scene_state(scene).distance < EPSILON, 10, "e to reach t")
    assert not note.is_visible()
