"""The commands the README gives, run as a student runs them: each edition opens its own
JupyterLab workspace, so opening the French edition after the English one (in the same
browser, at the same address) restores no English tab (and starts no kernel for one); and
what the terminal prints is what the README's list of harmless messages explains.
"""

from __future__ import annotations

import re
import secrets
import shlex
import shutil
import subprocess
import urllib.error
import urllib.request
from pathlib import Path
from typing import Any

import pytest

from . import jupyterlab as lab

pytestmark = pytest.mark.browser

README = lab.REPO_ROOT / "README.md"
#: JavaScript: the paths of the documents open in the main area.
OPEN_PATHS_JS = """() => Array.from(window.jupyterapp.shell.widgets('main'))
  .map(widget => widget.context ? widget.context.path : null).filter(Boolean)"""


def readme_command(heading: str, comment: str) -> list[str]:
    """The ``python -m ccd lab …`` arguments of the README's command under `comment` in the
    section `heading` (:func:`lab.lab_command` starts JupyterLab with that command)."""
    section = README.read_text().split(f"## {heading}", 1)[1]
    line = section.split(f"# {comment}", 1)[1].split("\n")[1]
    words = shlex.split(line.split("python -m ccd lab", 1)[1])
    return words


def explained_messages() -> list[re.Pattern]:
    """The terminal lines the README's Quick start explains to students, as patterns."""
    section = README.read_text().split("**What the terminal prints", 1)[1].split("\n\n", 1)[1]
    items = section.split("\n\n", 1)[0]
    spans = re.findall(r"^- `([^`]+)`", items, re.M)
    assert len(spans) >= 4, items
    return [re.compile(re.escape(span).replace("…", ".*").replace(
        re.escape("01_clock_hand.ipynb"), r"\S+")) for span in spans]


#: What the tests' own options make JupyterLab print (a student's command has no token).
TESTS_OWN = "ServerApp.token config is deprecated"


def warnings_of(log: str) -> list[str]:
    """The warning lines of a JupyterLab log (the server's, nbgrader's and the kernels')."""
    return [line for line in log.splitlines() if TESTS_OWN not in line
            and re.match(r"\[W |\[\w+ ?\| ?WARNING\]|\[\w+\] WARNING", line)]


def start(course: Path, arguments: list[str], state: Path, port: int) -> lab.LabServer:
    """JupyterLab started in `course` with the README's `arguments` (and the tests' `port`,
    token and settings), its workspaces kept in `state` from one start to the next."""
    token = secrets.token_hex(16)
    lab.write_lab_settings(state / "settings")
    ours = [word for word in lab.lab_command(port, token, course, state)
            if not word.startswith("--ServerApp.root_dir=")]
    log_path = state / f"jupyterlab-{port}.log"
    env = dict(lab.os.environ, JUPYTER_RUNTIME_DIR=str(state / "runtime"),
               JUPYTER_PLATFORM_DIRS="1")
    with log_path.open("wb") as log:
        process = subprocess.Popen([*ours, *arguments], env=env, stdout=log,
                                   stderr=subprocess.STDOUT, cwd=course)
    server = lab.LabServer(process, port, token, course, log_path)
    lab.wait_for_server(server, 90.0)
    return server


def opened_url(server: lab.LabServer, arguments: list[str]) -> str:
    """The page the command opens: its ``default_url``."""
    found = [a.split("=", 1)[1] for a in arguments if a.startswith("--LabApp.default_url=")]
    assert found, f"the README's command names no workspace: {arguments}"
    return f"{server.base_url}{found[0]}?token={server.token}"


def open_paths(page: Any) -> list[str]:
    return page.evaluate(OPEN_PATHS_JS)


def saved_documents(server: lab.LabServer, url: str) -> str:
    """What the server has saved of the workspace that `url` opens (JSON text)."""
    workspace = url.split("/lab/workspaces/", 1)[1].split("/", 1)[0].split("?", 1)[0]
    request = urllib.request.Request(
        f"{server.base_url}/lab/api/workspaces/{workspace}",
        headers={"Authorization": f"token {server.token}"})
    try:
        with urllib.request.urlopen(request, timeout=5) as answer:
            return answer.read().decode()
    except (urllib.error.URLError, OSError):
        return ""


def wait_saved(page: Any, server: lab.LabServer, url: str) -> list[str]:
    """Wait until the server has saved the workspace with every document the page shows
    (JupyterLab saves it a moment after each change); return those documents."""
    def saved() -> list[str] | None:
        shown, stored = open_paths(page), saved_documents(server, url)
        return shown if shown and all(f'"{path}"' in stored for path in shown) else None
    return lab.wait_until(saved, 30, "the workspace to be saved", interval=0.25)


def open_edition(browser: Any, server: lab.LabServer, url: str, extra: str = "") -> list[str]:
    """Open `url` in a new tab of `browser` (then the notebook `extra`, if given) and return
    the open documents, once the workspace is saved with them."""
    page = browser.new_page()
    try:
        page.goto(url)
        lab.wait_until(lambda: page.evaluate("() => !!(window.jupyterapp && "
                                             "window.jupyterapp.shell)"), 60, "JupyterLab")
        page.evaluate("async () => { await window.jupyterapp.restored; }")
        if not extra:
            lab.wait_until(lambda: open_paths(page), 60, "a notebook to open")
        else:
            page.evaluate(lab.OPEN_DOCUMENT_JS, extra)
            lab.wait_until(lambda: extra in open_paths(page), 60, f"{extra} to open")
        return wait_saved(page, server, url)
    finally:
        page.close()


@pytest.fixture(scope="module")
def course(tmp_path_factory) -> Path:
    """A copy of the student notebooks, as in a clone: exercises/ and exercises/fr/."""
    root = tmp_path_factory.mktemp("clone")
    for folder in ("exercises", "exercises/fr"):
        (root / folder).mkdir(parents=True, exist_ok=True)
        for name in ("00_start_here.ipynb", "01_clock_hand.ipynb"):
            shutil.copy(lab.REPO_ROOT / folder / name, root / folder / name)
    return root


def test_french_after_english_restores_only_french_tabs(course, tmp_path, chromium):
    """Both editions in one browser and at one address (one port), as a student's two
    commands: the French one is opened where the English one was."""
    english = readme_command("Quick start", "next time")
    french = readme_command("Démarrage rapide", "la première fois")
    port = lab.free_port()
    english_server = start(course, english, tmp_path, port)
    logs = []
    try:
        shown = open_edition(chromium, english_server, opened_url(english_server, english),
                             extra="01_clock_hand.ipynb")
        assert "01_clock_hand.ipynb" in shown
        logs.append(english_server.log_path)
    finally:
        lab.shutdown_kernels(english_server)
        lab.stop_lab(english_server)
    french_server = start(course, french, tmp_path, port)
    try:
        shown = open_edition(chromium, french_server, opened_url(french_server, french))
        assert shown == ["00_start_here.ipynb"], shown
        assert len(lab.kernel_ids(french_server)) <= 1  # no kernel for an English tab
        logs.append(french_server.log_path)
    finally:
        lab.shutdown_kernels(french_server)
        lab.stop_lab(french_server)
    patterns = explained_messages()
    assert any("is not trusted" in line for line in warnings_of(logs[-1].read_text()))
    for path in logs:
        unexplained = [line for line in warnings_of(path.read_text(errors="replace"))
                       if not any(p.search(line) for p in patterns)]
        assert unexplained == [], "the README does not explain: " + "\n".join(unexplained)
