"""The French edition in a real JupyterLab: notebook 03 in French, Run All, its live scene.

The solution notebook ``solutions/fr/03_ccd_2d.ipynb`` runs whole; its scene follows the
target moved by the keys and the sliders, exactly as the English one; and what the page
shows — the check reports, the scene's buttons, sliders, readouts and hint — is French.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import pytest

from . import jupyterlab as lab
from .test_live_scenes import drive_chain_scene

pytestmark = pytest.mark.browser

FRENCH_SOLUTIONS = lab.REPO_ROOT / "solutions" / "fr"
OUTPUTS_JS = """() => [...document.querySelectorAll('.jp-OutputArea-output')]
  .map(output => output.innerText.trim()).filter(text => text)"""
CODE_JS = """() => [...document.querySelectorAll(
  '.jp-OutputArea-output pre, .jp-OutputArea-output code')].map(node => node.innerText.trim())"""


def shown_text(page: Any) -> str:
    """Every output of the notebook as the page shows it, code and numbers set aside."""
    text = "\n".join(page.evaluate(OUTPUTS_JS))
    for code in sorted({code for code in page.evaluate(CODE_JS) if code}, key=len, reverse=True):
        text = text.replace(code, " ")
    return re.sub(r"[-+]?\d[\d.e+-]*", " ", text)


def test_the_french_notebook_03_runs_and_its_scene_speaks_french(
        shared_page: Any, module_console_log: lab.ConsoleLog, lab_server: lab.LabServer,
        english_left: Callable[[str], list[str]]) -> None:
    page = shared_page
    lab.open_course_notebook(page, lab_server, FRENCH_SOLUTIONS / "03_ccd_2d.ipynb",
                             "solutions/fr/03_ccd_2d.ipynb", reuse=True)
    drive_chain_scene(page, module_console_log, "chain2d", "fr-03_ccd_2d-scene", "fr")
    cell = lab.scene_cell(page, lab.scene_locator(page, "chain2d"))
    scene_text = cell.inner_text()
    for words in ("Pause", "Une image", "Réinitialiser", "cible x", "cible y"):
        assert words in scene_text, f"{words!r} not in the scene: {scene_text!r}"
    report = page.locator(".jp-OutputArea-output", has_text="a réussi les").first
    lab.save_screenshot(lab.centre_in_view(report), "fr-03_ccd_2d-check")
    text = shown_text(page)
    assert "a réussi les" in text  # the checks' headlines
    assert english_left(text) == [], text[:2000]
