"""The life of a live scene in a real JupyterLab: views that beat, draws, a hostile step.

- Closing the page (no goodbye from the view) stops the kernel's frame loop once the view
  has been silent for ``VIEW_SILENCE`` (12 s); showing the scene again starts it again.
- Under load the browser draws at most once per animation frame.
- A step that loops forever pauses the scene with a banner in the page, and the kernel
  answers the next request within 5 s.

The kernel is read beside JupyterLab through ``jupyter_client`` (``lab.kernel_client``).
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from typing import Any

import pytest

from ccd.scenes.canvas import VIEW_SILENCE

from . import jupyterlab as lab

pytestmark = pytest.mark.browser

SPINNING = '''\
import numpy as np
from ccd.scenes import ChainScene2D

def spin(chain, target, joint):
    """Never converges: the chain turns a little at every frame (the loop never rests)."""
    chain.rotate_around(0, 0.02)

scene = ChainScene2D(spin)'''
ENDLESS = '''\
from ccd.scenes import ChainScene2D

def ccd_step_2d(chain, target, joint):
    while True:
        pass

scene = ChainScene2D(ccd_step_2d)'''
SHOW = "scene"
SPINNING_NAME = "harness/spinning.ipynb"
#: Busy the page's main thread 25 ms out of every 30 ms, for `seconds`, counting the
#: scene's draws (its canvas's drawImage: one per draw) and the animation frames.
LOAD_JS = """async ([canvas, seconds]) => {
  const ctx = canvas.getContext('2d');
  const drawImage = ctx.drawImage.bind(ctx);
  let draws = 0, frames = 0, running = true;
  ctx.drawImage = (...args) => { draws += 1; return drawImage(...args); };
  const count = () => { if (!running) return; frames += 1; requestAnimationFrame(count); };
  requestAnimationFrame(count);
  const busy = setInterval(() => { const end = performance.now() + 25;
                                   while (performance.now() < end) {} }, 30);
  await new Promise(done => setTimeout(done, seconds * 1000));
  running = false;
  clearInterval(busy);
  delete ctx.drawImage;
  return { draws, frames };
}"""


def frame_count(client: Any) -> int:
    """The kernel's frame count of `scene`."""
    return lab.kernel_eval(client, "scene.frame_count")


def open_scene(page: Any, lab_server: lab.LabServer, name: str, sources: list[str]) -> Any:
    """Write a notebook, show it in `page`, run it; return its scene's locator."""
    lab.switch_notebook(page, lab_server, lab.write_notebook(lab_server.root_dir, name, sources))
    lab.run_all(page)
    return lab.scene_locator(page, "chain2d")


@pytest.fixture(scope="module")
def spinning_page(chromium: Any, module_page: Any, lab_server: lab.LabServer,
                  module_console_log: lab.ConsoleLog) -> Iterator[Any]:
    """A tab of its own for the scene that never rests (the second test that reads it closes
    it), its JavaScript errors in ``module_console_log``; the module's notebooks are
    closed first, so that the scene's kernel is the server's only one."""
    lab.close_notebooks(module_page, lab_server)
    with lab.own_tab(chromium) as page:
        module_console_log.attach(page)
        yield page


@pytest.fixture(scope="module")
def spinning(spinning_page: Any, lab_server: lab.LabServer) -> Any:
    """The scene that never rests, on its own tab (run once for the two tests that read it;
    the second closes that tab)."""
    return open_scene(spinning_page, lab_server, SPINNING_NAME.split("/")[-1],
                      [SPINNING, SHOW])


def run_cell(page: Any, index: int) -> None:
    """Run the notebook's cell `index` (0: the title) only."""
    page.evaluate("i => { window.jupyterapp.shell.currentWidget.content.activeCellIndex = i; }",
                  index)
    lab.execute_command(page, "notebook:run-cell")


# First, in the modules' page (its notebook's kernel the server's only one, read by
# `lab.kernel_client`); the spinning scene's tab and kernel start with the next test.
def test_an_endless_step_shows_its_banner_and_the_kernel_answers(
        shared_page: Any, lab_server: lab.LabServer) -> None:
    """``while True: pass`` in the step: banner in the page, scene paused, kernel alive."""
    scene = open_scene(shared_page, lab_server, "endless.ipynb", [ENDLESS, SHOW])
    state = lab.wait_until(lambda: (lambda s: s if s.error else None)(lab.scene_state(scene)),
                           10, "the banner")
    assert "ran longer than its time limit" in state.error and "while True:" in state.error
    assert not state.playing
    assert scene.locator(".ccd-banner").is_visible()
    client = lab.kernel_client(lab_server)
    try:
        started = time.monotonic()
        assert lab.kernel_eval(client, "scene.error.code", timeout=5.0) == "too_slow"
        assert time.monotonic() - started < 5.0
    finally:
        client.stop_channels()
    lab.save_screenshot(lab.centre_in_view(scene), "endless-step-banner")


def test_the_browser_draws_at_most_once_per_animation_frame_under_load(
        spinning: Any, spinning_page: Any, module_console_log: lab.ConsoleLog) -> None:
    """Frames arrive at 60 a second; a busy page draws only the latest, once per frame."""
    page, scene, console_log = spinning_page, spinning, module_console_log
    canvas = scene.locator("canvas").first.element_handle()
    counted = page.evaluate(LOAD_JS, [canvas, 3])
    assert 0 < counted["draws"] <= counted["frames"] + 1, counted
    start = lab.scene_state(scene).frame
    lab.wait_until(lambda: lab.scene_state(scene).frame > start + 10, 5,
                   "the latest frames to be drawn once the load is gone")
    assert console_log.errors == []


def test_closing_the_page_stops_the_frame_loop_and_a_new_view_starts_it(
        spinning: Any, spinning_page: Any, module_page: Any,
        lab_server: lab.LabServer) -> None:
    """No view beats any more: the loop stops (still playing); a view back: it plays on.

    The view comes back in another tab: the modules' page, where JupyterLab is loaded
    already (it opens the notebook on the kernel that runs it)."""
    page = spinning_page
    client = lab.kernel_client(lab_server)
    try:
        lab.wait_until(lambda: lab.kernel_eval(client, "scene.ticking"), 10, "the loop to tick")
        page.close()  # as a closed tab: no cleanup runs, the view just falls silent
        lab.wait_until(lambda: not lab.kernel_eval(client, "scene.ticking"),
                       VIEW_SILENCE + 10, "the loop to stop once no view is heard from")
        time.sleep(0.3)  # the tick under way when it stopped, if any, finishes
        before = frame_count(client)
        time.sleep(1.5)
        assert frame_count(client) == before, "the frame loop kept stepping for nobody"
        assert lab.kernel_eval(client, "(scene.playing, scene.ticking)") == (True, False)
        again = module_page
        lab.show_notebook(again, lab_server, SPINNING_NAME)
        assert len(lab.kernel_ids(lab_server)) == 1, "the notebook got a kernel of its own"
        run_cell(again, 2)  # show the same scene again
        lab.wait_until(lambda: frame_count(client) > before + 10, 15,
                       "the frame loop to start again for the new view")
    finally:
        client.stop_channels()
