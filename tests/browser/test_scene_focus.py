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


FRENCH_CELLS = ["from ccd import use_language\nuse_language('fr')",
                "from ccd.scenes import ChainScene2D\n\ndef still(chain, target, joint):\n"
                "    pass",
                "ChainScene2D(still, play=False)"]


def test_a_scene_made_after_use_language_fr_speaks_french(page: Any, lab_server: lab.LabServer):
    name = lab.write_notebook(lab_server.root_dir, "scene_en_francais.ipynb", FRENCH_CELLS)
    lab.open_notebook(page, lab_server, name)
    lab.run_all(page)
    scene = lab.centre_in_view(lab.scene_locator(page, "chain2d"))
    cell = lab.scene_cell(page, scene)
    text, unfocused = hint(scene)
    assert unfocused and text.startswith("cliquez sur la scène pour déplacer la cible")
    assert "cellules de JupyterLab" in text
    buttons = [b.strip() for b in cell.locator("button").all_inner_texts()]
    assert ["Lecture", "Une image", "Réinitialiser"] == [b for b in buttons if b]
    labels = cell.locator(".widget-label").all_inner_texts()
    assert ["cible x", "cible y"] == [label for label in labels if label.startswith("cible")]
    lab.wait_until(lambda: "image 0" in scene.locator(".ccd-readout").inner_text(), 5,
                   "the readout to count images")
    scene.locator("canvas").click(position={"x": 20, "y": 20})
    lab.wait_until(lambda: not hint(scene)[1], 5, "the hint to follow the focus")
    assert hint(scene)[0].startswith("← ↑ → ↓ déplacent la cible")
    cell.locator("button", has_text="Lecture").first.click()
    lab.wait_until(lambda: lab.scene_state(scene).playing, 10, "the scene to play")
    lab.wait_until(lambda: cell.locator("button", has_text="Pause").count() == 1, 5,
                   "the Play button to read Pause")
    lab.save_screenshot(cell, "scene-french")
