"""The live scenes of the solution notebooks, driven in a real JupyterLab.

Each test runs a whole solution notebook in JupyterLab (headless Chromium), then uses
the scene as a student would: keyboard on the canvas, target sliders, play button, and
reads the scene's DOM contract (``.ccd-scene`` ``data-*`` attributes) to check that the
chain follows the target, with no error shown anywhere.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

import pytest

from . import jupyterlab as lab

pytestmark = pytest.mark.browser

EPSILON = 0.01  # ε of the course: the effector is "on" the target below this distance
KEY_TIMEOUT = 5.0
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
    """True when every "target x/y/z" slider's readout shows the scene's target."""
    target = lab.scene_state(scene).target or []
    for axis, value in zip("xyz", target, strict=False):
        readout = lab.slider(page, scene, target_slider(axis, language)).locator(
            ".widget-readout")
        try:
            shown = float(readout.inner_text(timeout=2000))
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


def test_ccd_2d_scene_follows_target(page: Any, console_log: lab.ConsoleLog,
                                     open_in_lab: Callable[..., str]) -> None:
    """Solution 03: the 2D chain chases a target moved by arrows and sliders."""
    open_in_lab(SOLUTIONS / "03_ccd_2d.ipynb", "solutions/03_ccd_2d.ipynb")
    drive_chain_scene(page, console_log, "chain2d", "03_ccd_2d-scene")


def test_ccd_3d_scene_follows_target(page: Any, console_log: lab.ConsoleLog,
                                     open_in_lab: Callable[..., str]) -> None:
    """Solution 04: arrows, V/B and sliders move the 3D target; orbiting does not."""
    open_in_lab(SOLUTIONS / "04_ccd_3d.ipynb", "solutions/04_ccd_3d.ipynb")
    drive_chain_scene(page, console_log, "chain3d", "04_ccd_3d-scene")
    check_orbit_keeps_target(page, lab.scene_locator(page, "chain3d"), console_log)
    lab.save_screenshot(page, "04_ccd_3d-orbited")


def test_clock_hand_watch_renders(page: Any, console_log: lab.ConsoleLog,
                                  open_in_lab: Callable[..., str]) -> None:
    """Solution 01: the live watch renders after Run All, without any error."""
    open_in_lab(SOLUTIONS / "01_clock_hand.ipynb", "solutions/01_clock_hand.ipynb")
    run_notebook(page)
    scene = lab.scene_locator(page, "watch")
    assert_no_errors(page, scene, console_log)
    lab.save_screenshot(lab.centre_in_view(scene).page, "01_clock_hand-watch")
