"""Who has the keyboard: the scene or JupyterLab.

The scene takes the keyboard when the pointer comes over its canvas (and gives it back
when the pointer leaves, unless the canvas was clicked), when it is clicked, and when it
starts playing; Escape or a click outside gives it back. While it has the keyboard, no key
of the scene (← ↑ → ↓, V, B) reaches JupyterLab's command mode, where V pastes cells and
B inserts one; while it does not, its hint line and a badge on the canvas say so.
"""

from __future__ import annotations

import time
from typing import Any

import pytest

from . import jupyterlab as lab

pytestmark = pytest.mark.browser

STILL = ("from ccd.scenes import ChainScene2D, ChainScene3D\n\n"
         "def still(chain, target, joint):\n    pass")
#: One 2D and one 3D scene, still: the notebook of the English tests, run once for the module.
CELLS = [STILL, "ChainScene2D(still, play=False)", "ChainScene3D(still, play=False)"]
CELL_COUNT_JS = "() => window.jupyterapp.shell.currentWidget.content.model.cells.length"
MODE_JS = "() => window.jupyterapp.shell.currentWidget.content.mode"


def hint(scene: Any) -> tuple[str, bool]:
    element = scene.locator(".ccd-hint")
    return element.inner_text(), "ccd-unfocused" in (element.get_attribute("class") or "")


def keyboard(scene: Any) -> str:
    """"scene" while the scene has the keyboard, "away" while JupyterLab has it."""
    return scene.get_attribute("data-keyboard") or ""


def wait_keyboard(scene: Any, owner: str, what: str) -> None:
    lab.wait_until(lambda: keyboard(scene) == owner, 5, what)


def badge(scene: Any) -> str:
    away = scene.locator(".ccd-away")
    return away.inner_text() if away.is_visible() else ""


def pointer_away(page: Any) -> None:
    """The mouse off every scene (over JupyterLab's top bar)."""
    page.mouse.move(700, 8)


def command_mode(page: Any) -> None:
    """JupyterLab in command mode on the first cell, as after Escape in an editor."""
    page.locator(".jp-CodeCell .jp-InputArea-editor").first.click()
    page.keyboard.press("Escape")
    lab.wait_until(lambda: page.evaluate(MODE_JS) == "command", 5, "command mode")


def open_scene(page: Any, server: lab.LabServer, name: str, cells: list[str],
               kind: str) -> Any:
    """Write the notebook of `cells`, show it in the page and run it; its scene of `kind`."""
    lab.switch_notebook(page, server, lab.write_notebook(server.root_dir, name, cells))
    lab.run_all(page)
    return lab.centre_in_view(lab.scene_locator(page, kind))


@pytest.fixture(scope="module")
def focus_notebook(module_page: Any, lab_server: lab.LabServer) -> str:
    """The notebook of :data:`CELLS`, run whole in the module's page (once for the English
    tests, which leave the keyboard to JupyterLab, and play no scene before the last of
    them); its name."""
    open_scene(module_page, lab_server, "focus.ipynb", CELLS, "chain2d")
    return lab.current_path(module_page)


@pytest.fixture
def still_scenes(focus_notebook: str, module_page: Any, lab_server: lab.LabServer) -> Any:
    """The module's page showing the notebook of :data:`CELLS` (the page the French test
    shares: run again only if it came in between)."""
    if lab.current_path(module_page) != focus_notebook:
        open_scene(module_page, lab_server, "focus.ipynb", CELLS, "chain2d")
    return module_page


def still_scene(page: Any, kind: str) -> Any:
    """The still scene of `kind` of :data:`CELLS`, centred in the view."""
    return lab.centre_in_view(lab.scene_locator(page, kind))


def test_the_hint_says_when_the_keys_do_not_reach_the_scene(still_scenes: Any):
    page = still_scenes
    scene = still_scene(page, "chain2d")
    pointer_away(page)
    text, unfocused = hint(scene)
    assert keyboard(scene) == "away" and unfocused
    assert text.startswith("put the pointer on the scene, or click it") and "JupyterLab" in text
    assert badge(scene) == "the keys go to JupyterLab, not to the target"
    lab.save_screenshot(scene, "scene-keys-away")
    scene.locator("canvas").hover()  # the pointer over the scene: it takes the keyboard
    wait_keyboard(scene, "scene", "the scene to take the keyboard under the pointer")
    assert hint(scene) == ("← ↑ → ↓ move the target, or drag it · Esc, or a click outside the "
                           "scene, gives the keys back to JupyterLab", False)
    assert badge(scene) == ""
    pointer_away(page)  # only pointed at: leaving gives the keyboard back
    wait_keyboard(scene, "away", "the keyboard back when the pointer leaves")
    scene.locator("canvas").click(position={"x": 20, "y": 20})
    wait_keyboard(scene, "scene", "the click to give the scene the keyboard")
    lab.save_screenshot(scene, "scene-focused-hint")
    pointer_away(page)  # clicked: the scene keeps the keyboard
    time.sleep(0.3)
    assert keyboard(scene) == "scene"
    page.keyboard.press("Escape")
    wait_keyboard(scene, "away", "Escape to give the keyboard back")
    assert page.evaluate(MODE_JS) == "command"
    scene.locator("canvas").click(position={"x": 20, "y": 20})
    wait_keyboard(scene, "scene", "the click to give the scene the keyboard")
    page.locator(".jp-CodeCell .jp-InputArea-editor").first.click()
    wait_keyboard(scene, "away", "a click outside to give the keyboard back")
    assert hint(scene)[1]


def test_v_and_b_move_the_target_and_insert_no_cell(still_scenes: Any):
    """The issue: in 04, V and B pasted or inserted cells. Under the pointer the scene has
    the keyboard: V, B (and Shift+V, the arrows) move the target and reach no cell; after
    Escape, B is JupyterLab's again (it inserts a cell: the keys really went back)."""
    page = still_scenes
    scene = still_scene(page, "chain3d")
    command_mode(page)
    cells = page.evaluate(CELL_COUNT_JS)
    scene.locator("canvas").hover()
    wait_keyboard(scene, "scene", "the scene to take the keyboard under the pointer")
    active = page.evaluate("() => window.jupyterapp.shell.currentWidget.content.activeCellIndex")
    z = lab.scene_state(scene).target[2]
    for key in ["v", "v", "Shift+V", "b", "ArrowDown", "ArrowUp", "Shift+B", "v"]:
        page.keyboard.press(key)
        time.sleep(0.05)
    lab.wait_until(lambda: abs(lab.scene_state(scene).target[2] - (z + 0.1)) < 1e-9, 5,
                   "V, V, V, B, B, V to move the target up Oz by two steps")
    time.sleep(0.5)
    assert page.evaluate(CELL_COUNT_JS) == cells, "a key of the scene inserted or pasted a cell"
    assert page.evaluate(
        "() => window.jupyterapp.shell.currentWidget.content.activeCellIndex") == active
    assert keyboard(scene) == "scene"
    page.keyboard.press("Escape")
    wait_keyboard(scene, "away", "Escape to give the keyboard back")
    page.keyboard.press("b")  # JupyterLab's command mode: insert a cell below
    lab.wait_until(lambda: page.evaluate(CELL_COUNT_JS) == cells + 1, 5,
                   "B, back in JupyterLab's hands, to insert a cell")
    assert abs(lab.scene_state(scene).target[2] - (z + 0.1)) < 1e-9


def test_the_scene_takes_the_keyboard_when_it_starts_playing(still_scenes: Any):
    page = still_scenes
    scene = still_scene(page, "chain2d")
    page.locator(".jp-CodeCell .jp-InputArea-editor").first.click()  # typing in a cell
    scene.locator("canvas").hover()
    time.sleep(0.5)
    assert keyboard(scene) == "away", "the scene took the keyboard from a cell being edited"
    command_mode(page)
    pointer_away(page)
    assert keyboard(scene) == "away"
    cells = page.evaluate(CELL_COUNT_JS)
    lab.ensure_playing(page, scene)  # a click on Play, the pointer off the canvas
    wait_keyboard(scene, "scene", "the scene to take the keyboard when it plays")
    before = lab.scene_state(scene).target
    page.keyboard.press("ArrowUp")
    lab.wait_until(lambda: lab.scene_state(scene).target[1] > before[1], 5,
                   "↑ to move the target")
    assert page.evaluate(CELL_COUNT_JS) == cells


FRENCH_CELLS = ["from ccd import use_language\nuse_language('fr')",
                "from ccd.scenes import ChainScene2D\n\ndef still(chain, target, joint):\n"
                "    pass",
                "ChainScene2D(still, play=False)"]


def test_a_scene_made_after_use_language_fr_speaks_french(shared_page: Any,
                                                          lab_server: lab.LabServer):
    page = shared_page
    scene = open_scene(page, lab_server, "scene_en_francais.ipynb", FRENCH_CELLS, "chain2d")
    pointer_away(page)
    cell = lab.scene_cell(page, scene)
    text, unfocused = hint(scene)
    assert unfocused and text.startswith("placez le pointeur sur la scène, ou cliquez dessus")
    assert "JupyterLab d'une cellule à l'autre" in text
    assert badge(scene) == "les touches vont à JupyterLab, pas à la cible"
    buttons = [b.strip() for b in cell.locator("button").all_inner_texts()]
    assert ["Lecture", "Une image", "Réinitialiser"] == [b for b in buttons if b]
    labels = cell.locator(".widget-label").all_inner_texts()
    assert ["cible x", "cible y"] == [label for label in labels if label.startswith("cible")]
    lab.wait_until(lambda: "image 0" in scene.locator(".ccd-readout").inner_text(), 5,
                   "the readout to count images")
    scene.locator("canvas").click(position={"x": 20, "y": 20})
    lab.wait_until(lambda: not hint(scene)[1], 5, "the hint to follow the focus")
    assert hint(scene)[0].startswith("← ↑ → ↓ déplacent la cible, ou faites-la glisser · Échap")
    cell.locator("button", has_text="Lecture").first.click()
    lab.wait_until(lambda: lab.scene_state(scene).playing, 10, "the scene to play")
    lab.wait_until(lambda: cell.locator("button", has_text="Pause").count() == 1, 5,
                   "the Play button to read Pause")
    lab.save_screenshot(cell, "scene-french")
