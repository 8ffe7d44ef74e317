"""A student's notebook file in a real JupyterLab: opened, it stays as it was; saved and
opened again later, its widgets say calmly that the cell must run again.

- The course's notebooks carry the kernel's metadata in full: opening one (nothing run)
  leaves it unmodified, so autosave never rewrites a tracked file just from reading it.
- A notebook run, saved, and opened again with a new kernel shows the calm notice of each
  live widget (the same as a notebook never run), never "Error displaying widget".

The tests share one page: JupyterLab loads once, ``lab.switch_notebook`` opens each notebook,
and it loads again only for the student who comes back another day.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import pytest

from . import jupyterlab as lab

pytestmark = pytest.mark.browser

DIRTY_JS = """() => {
  const panel = window.jupyterapp.shell.currentWidget;
  const tab = document.querySelector('.lm-TabBar-tab.lm-mod-current');
  return {model: panel.context.model.dirty, tab: !!tab && tab.classList.contains('jp-mod-dirty')};
}"""
#: JavaScript: resolves once JupyterLab has the kernel's info and spec (what it writes into
#: the notebook's metadata when they differ from the file's), then one more second.
KERNEL_KNOWN_JS = """async () => {
  const panel = window.jupyterapp.shell.currentWidget;
  await panel.sessionContext.ready;
  const kernel = panel.sessionContext.session.kernel;
  await Promise.all([kernel.info, kernel.spec]);
  await new Promise(done => setTimeout(done, 1000));
  return true;
}"""
WIDGET_OUTPUTS_JS = """() => [...document.querySelectorAll('.jp-OutputArea-output.jupyter-widgets')]
  .map(output => output.innerText.trim())"""
LIVE_WIDGETS = [
    "from ccd.replay import replay_figure_9\nfrom ccd.scenes import ChainScene2D",
    "def ccd_step_2d(chain, target, joint):\n    raise NotImplementedError()",
    "replay_figure_9()",
    "ChainScene2D(ccd_step_2d)",
]


def as_built_here(source: Path, root: Path, name: str) -> str:
    """Copy a course notebook into the server root, stamped with this Python's version (the
    kernel's), as the build of this machine would write it; return its name."""
    notebook = json.loads(source.read_text(encoding="utf-8"))
    notebook["metadata"]["language_info"]["version"] = sys.version.split()[0]
    (root / name).write_text(json.dumps(notebook, indent=1), encoding="utf-8")
    return name


@pytest.mark.parametrize("folder", ["exercises", "solutions"])
def test_a_course_notebook_opened_stays_unmodified(shared_page: Any, lab_server: lab.LabServer,
                                                    folder: str):
    page = shared_page
    source = lab.REPO_ROOT / folder / "03_ccd_2d.ipynb"
    name = as_built_here(source, lab_server.root_dir, f"opened_{folder}.ipynb")
    lab.switch_notebook(page, lab_server, name)
    page.evaluate(KERNEL_KNOWN_JS)  # JupyterLab fills in the kernel's metadata from these
    dirty = page.evaluate(DIRTY_JS)
    lab.save_screenshot(page, f"notebook-opened-{folder}")
    assert dirty == {"model": False, "tab": False}


def widget_outputs(page: Any, timeout: float = 30.0) -> list[str]:
    """The texts of the notebook's widget outputs, once none is loading any more."""
    def settled() -> list[str] | None:
        texts = page.evaluate(WIDGET_OUTPUTS_JS)
        return texts if texts and not any(lab.WIDGET_LOADING_TEXT in t for t in texts) else None
    return lab.wait_until(settled, timeout, "the widget outputs to settle")


def test_a_saved_notebook_opened_again_shows_calm_notices(shared_page: Any,
                                                          lab_server: lab.LabServer):
    page = shared_page
    name = lab.write_notebook(lab_server.root_dir, "saved_and_reopened.ipynb", LIVE_WIDGETS)
    lab.switch_notebook(page, lab_server, name)
    lab.run_all(page)
    lab.scene_locator(page, "chain2d")
    lab.execute_command(page, "docmanager:save")
    lab.wait_until(lambda: not page.evaluate(DIRTY_JS)["model"], 10, "the notebook saved")
    lab.save_screenshot(page, "notebook-saved-live")
    page.goto("about:blank")  # the student comes back another day: JupyterLab loads again,
    lab.shutdown_kernels(lab_server)  # with a new kernel

    lab.open_notebook(page, lab_server, name)
    texts = widget_outputs(page)
    lab.save_screenshot(page, "notebook-reopened")
    assert len(texts) == 2
    assert not [t for t in texts if any(error in t for error in lab.WIDGET_ERROR_TEXTS)]
    assert all("run the notebook" in t for t in texts), texts
