"""The scene says whether the keys reach it: until it is clicked, the arrow keys move
JupyterLab's cell selection, and its hint says so; once clicked, the hint says what the
keys do, and clicking elsewhere gives them back (and brings the first hint back)."""

from __future__ import annotations

from typing import Any

import pytest

from . import jupyterlab as lab

pytestmark = pytest.mark.browser

CELLS = ["from ccd.scenes import ChainScene2D\n\ndef still(chain, target, joint):\n    pass",
         "ChainScene2D(still)"]


def hint(scene: Any) -> tuple[str, bool]:
    element = scene.locator(".ccd-hint")
    return element.inner_text(), "ccd-unfocused" in (element.get_attribute("class") or "")


def test_the_hint_says_when_the_keys_do_not_reach_the_scene(page: Any, lab_server: lab.LabServer):
    name = lab.write_notebook(lab_server.root_dir, "focus_hint.ipynb", CELLS)
    lab.open_notebook(page, lab_server, name)
    lab.run_all(page)
    scene = lab.centre_in_view(lab.scene_locator(page, "chain2d"))
    text, unfocused = hint(scene)
    assert unfocused and text.startswith("click the scene") and "JupyterLab" in text
    scene.locator("canvas").click(position={"x": 20, "y": 20})
    lab.wait_until(lambda: not hint(scene)[1], 5, "the hint to follow the focus")
    assert hint(scene)[0].startswith("← ↑ → ↓ move the target")
    lab.save_screenshot(scene, "scene-focused-hint")
    page.locator(".jp-CodeCell .jp-InputArea-editor").first.click()
    lab.wait_until(lambda: hint(scene)[1], 5, "the hint to say the keys went back")
