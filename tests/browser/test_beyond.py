"""Notebook 05 in a real JupyterLab: the race of CCD, FABRIK and DLS, moved with the keys.

The solution notebook runs whole, once for the module (its CCD comes from notebook 03,
copied beside it); then each scene is driven as a student would: a click on the canvas,
the arrow keys. In the race the three solvers chase the one target: the student's
effector (``data-effector``) reaches it, the readout names every solver; the limits scene
plays and follows the keys; and nothing shows an error.
"""

from __future__ import annotations

import time
from typing import Any

import pytest

from . import jupyterlab as lab
from .test_live_scenes import (
    ARROWS,
    EPSILON,
    assert_moves_along,
    assert_no_errors,
    press_and_wait_move,
    run_notebook,
)

pytestmark = pytest.mark.browser

SOLUTIONS = lab.REPO_ROOT / "solutions"


@pytest.fixture(scope="module")
def notebook_05(module_page: Any, lab_server: lab.LabServer) -> Any:
    """The page of solution 05, run whole (once for every test of the module)."""
    lab.open_course_notebook(module_page, lab_server, SOLUTIONS / "05_beyond.ipynb",
                             "solutions/05_beyond.ipynb", extra=(SOLUTIONS / "03_ccd_2d.ipynb",),
                             reuse=True)
    run_notebook(module_page)
    return module_page


def settled_move(scene: Any, canvas: Any, key: str, times: int = 3) -> list[float]:
    """Press `key`, wait until the target has moved and stopped moving; return the move."""
    before = lab.scene_state(scene).target
    lab.press_keys(canvas, [key] * times)
    last, still_since = None, time.monotonic()
    deadline = time.monotonic() + 10.0
    while time.monotonic() < deadline:
        now = lab.scene_state(scene).target
        if now != last:
            last, still_since = now, time.monotonic()
        elif now != before and time.monotonic() - still_since > 0.5:
            break
        time.sleep(0.05)
    return [a - b for a, b in zip(last, before, strict=True)]


def test_the_race_follows_the_keys(notebook_05: Any,
                                   module_console_log: lab.ConsoleLog) -> None:
    """Solution 05: arrows move the one target; CCD, FABRIK and DLS all chase it."""
    page, console_log = notebook_05, module_console_log
    scene = lab.scene_locator(page, "race")
    lab.ensure_playing(page, scene)
    canvas = scene.locator("canvas").first
    canvas.click()
    for key, axis, _sign in ARROWS:
        assert_moves_along(settled_move(scene, canvas, key), axis, key)
    settled_move(scene, canvas, "ArrowLeft", times=6)
    end = lab.wait_converged(scene, lab.scene_state(scene).target, EPSILON)
    assert end.frame > 0
    readout = scene.locator(".ccd-readout").inner_text()
    assert "FABRIK" in readout and "damped least squares" in readout, readout
    assert_no_errors(page, scene, console_log)
    lab.save_screenshot(lab.centre_in_view(scene).page, "05_beyond-race")


def test_the_limits_scene_renders(notebook_05: Any,
                                  module_console_log: lab.ConsoleLog) -> None:
    """Solution 05: the limits scene draws, plays, follows the keys and shows no error."""
    page, console_log = notebook_05, module_console_log
    scene = lab.scene_locator(page, "limits")
    lab.ensure_playing(page, scene)
    canvas = scene.locator("canvas").first
    canvas.click()
    press_and_wait_move(scene, canvas, "ArrowLeft")
    assert_no_errors(page, scene, console_log)
    lab.save_screenshot(lab.centre_in_view(scene).page, "05_beyond-limits")
