"""A small harness that drives a real JupyterLab in headless Chromium.

The server side starts ``python -m ccd lab`` (JupyterLab as the course opens it, with the
same interpreter as the tests) on a free local port with a random token; the browser side
uses Playwright's sync API on Debian's Chromium. The helpers below open a notebook, run all
its cells, check that the cells really ran, collect every error a user would see, and read
the live scenes' DOM contract (``.ccd-scene`` with ``data-*`` attributes).

JupyterLab is started with ``expose_app_in_browser`` so that ``window.jupyterapp``
(the application object) is available to the page: commands are executed through
``jupyterapp.commands.execute`` and the notebook model is read from
``jupyterapp.shell.currentWidget``.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
REPO_ROOT = Path(__file__).resolve().parents[2]
RUN_ALL = "runmenu:run-all"
WIDGET_ERROR_TEXTS = ("Error displaying widget", "Error rendering")
WIDGET_LOADING_TEXT = "Loading widget..."
STDERR_MIME = "application/vnd.jupyter.stderr"
#: Settings written to the server's private user-settings dir: no news toast over screenshots.
LAB_SETTINGS = {
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
    },
}


# --------------------------------------------------------------------------- server


@dataclass
class LabServer:
    """A running JupyterLab server started by :func:`start_lab`."""

    process: subprocess.Popen
    port: int
    token: str
    root_dir: Path
    log_path: Path

    @property
    def base_url(self) -> str:
        """``http://127.0.0.1:<port>``."""
        return f"http://127.0.0.1:{self.port}"

    def notebook_url(self, name: str) -> str:
        """URL opening notebook ``name`` (relative to the root dir) in JupyterLab.

        ``reset`` empties the saved workspace, so tabs of earlier tests do not reopen.
        """
        return f"{self.base_url}/lab/tree/{name}?reset&token={self.token}"

    @property
    def runtime_dir(self) -> Path:
        """Where the server writes its kernels' connection files (``kernel-<id>.json``)."""
        return self.log_path.parent / "runtime"

    def log_tail(self, n_chars: int = 3000) -> str:
        """The end of the server's log, for failure messages."""
        try:
            return self.log_path.read_text(errors="replace")[-n_chars:]
        except OSError:
            return ""


def skip_reason() -> str | None:
    """Why the browser tests cannot run here (``None`` when they can)."""
    if not CHROMIUM.exists():
        return f"Chromium not found at {CHROMIUM} (apt-get install chromium)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the Python package 'playwright' is not installed"
    return None


def free_port() -> int:
    """A TCP port on 127.0.0.1 that is free right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def write_lab_settings(settings_dir: Path) -> None:
    """Write :data:`LAB_SETTINGS` as JupyterLab user settings under ``settings_dir``."""
    for name, values in LAB_SETTINGS.items():
        path = settings_dir / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(values))


def lab_command(port: int, token: str, root_dir: Path, state_dir: Path,
                plain: bool = False) -> list[str]:
    """The command line starting JupyterLab with the same Python as the tests, as the course
    opens it (``python -m ccd lab``, :mod:`ccd.course.lab`), or as ``jupyter lab`` does
    when `plain` (the benchmark's ``--plain-lab``)."""
    return [
        sys.executable, "-m", *(["jupyter"] if plain else ["ccd"]), "lab",
        "--no-browser", "--allow-root",
        "--ServerApp.ip=127.0.0.1",
        f"--ServerApp.port={port}",
        "--ServerApp.port_retries=0",
        f"--ServerApp.token={token}",
        f"--ServerApp.root_dir={root_dir}",
        "--LabApp.expose_app_in_browser=True",
        f"--LabApp.user_settings_dir={state_dir / 'settings'}",
        f"--LabApp.workspaces_dir={state_dir / 'workspaces'}",
    ]


def start_lab(root_dir: Path, state_dir: Path, timeout: float = 90.0,
              plain: bool = False) -> LabServer:
    """Start JupyterLab serving ``root_dir`` (:func:`lab_command`, `plain` or not); return
    once ``/api/status`` answers.

    ``state_dir`` receives the server's log, runtime files and user settings, so that
    nothing of the developer's own JupyterLab configuration leaks in or is touched.
    """
    state_dir.mkdir(parents=True, exist_ok=True)
    write_lab_settings(state_dir / "settings")
    port, token = free_port(), secrets.token_hex(16)
    env = dict(os.environ, JUPYTER_RUNTIME_DIR=str(state_dir / "runtime"),
               JUPYTER_PLATFORM_DIRS="1")
    log_path = state_dir / "jupyterlab.log"
    with log_path.open("wb") as log:
        process = subprocess.Popen(lab_command(port, token, root_dir, state_dir, plain),
                                   env=env, stdout=log, stderr=subprocess.STDOUT, cwd=root_dir)
    server = LabServer(process, port, token, root_dir, log_path)
    try:
        wait_for_server(server, timeout)
    except BaseException:
        stop_lab(server)
        raise
    return server


def api_get(server: LabServer, path: str, timeout: float = 5.0) -> Any:
    """GET ``/api/<path>`` with the token; the decoded JSON answer."""
    request = urllib.request.Request(f"{server.base_url}/api/{path}",
                                     headers={"Authorization": f"token {server.token}"})
    with urllib.request.urlopen(request, timeout=timeout) as answer:
        return json.load(answer)


def wait_for_server(server: LabServer, timeout: float) -> None:
    """Poll ``/api/status`` until it answers; raise if the server dies or times out."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if server.process.poll() is not None:
            raise RuntimeError(f"JupyterLab exited with code {server.process.returncode}:\n"
                               f"{server.log_tail()}")
        try:
            api_get(server, "status", timeout=2.0)
            return
        except (urllib.error.URLError, OSError, ValueError):
            time.sleep(0.25)
    raise TimeoutError(f"JupyterLab did not answer within {timeout:.0f} s:\n"
                       f"{server.log_tail()}")


KERNELS_ANSWER = 10.0
"""Seconds :func:`kernels` asks again while the server answers 500: jupyter_server's
``GET /api/kernels`` fails so while a kernel starts (its ``last_activity`` not set yet, a
``TraitError``), for a fraction of a second."""


def kernels(server: LabServer) -> list[dict]:
    """The models of the server's kernels (``GET /api/kernels``), asked again while it
    answers 500 (a kernel starting: :data:`KERNELS_ANSWER`)."""
    deadline = time.monotonic() + KERNELS_ANSWER
    while True:
        try:
            return api_get(server, "kernels")
        except urllib.error.HTTPError as error:
            if error.code != 500 or time.monotonic() > deadline:
                raise
            time.sleep(0.2)


def shutdown_kernels(server: LabServer, keep: Iterable[str] = ()) -> None:
    """Shut down every kernel of the server but those of `keep` (ids): between tests, to
    free CPU and memory, leaving a module's own notebook running."""
    kept = set(keep)
    for kernel in kernels(server):
        if kernel["id"] in kept:
            continue
        request = urllib.request.Request(f"{server.base_url}/api/kernels/{kernel['id']}",
                                         method="DELETE",
                                         headers={"Authorization": f"token {server.token}"})
        try:
            urllib.request.urlopen(request, timeout=10).close()
        except (urllib.error.URLError, OSError):
            pass


def kernel_ids(server: LabServer) -> list[str]:
    """The ids of the server's running kernels."""
    return [kernel["id"] for kernel in kernels(server)]


def kernel_client(server: LabServer, kernel_id: str | None = None) -> Any:
    """A started ``jupyter_client`` blocking client of a kernel of the server (the only
    one by default), beside JupyterLab's own connection: stop it with ``stop_channels``."""
    from jupyter_client import BlockingKernelClient

    ids = kernel_ids(server)
    if kernel_id is None:
        if len(ids) != 1:
            raise RuntimeError(f"expected one running kernel, found {len(ids)}")
        kernel_id = ids[0]
    client = BlockingKernelClient(connection_file=str(server.runtime_dir
                                                      / f"kernel-{kernel_id}.json"))
    client.load_connection_file()
    client.start_channels()
    client.kernel_info(reply=True, timeout=30)  # not wait_for_ready: it drains IOPub until
    # it is quiet, which a playing scene never is
    return client


def kernel_eval(client: Any, expression: str, timeout: float = 10.0) -> Any:
    """Evaluate ``expression`` in the kernel (a Python literal answer: numbers, strings,
    tuples, lists, dicts); raise ``TimeoutError`` if the kernel does not answer in time."""
    import ast

    reply = client.execute_interactive(
        "", user_expressions={"value": f"repr({expression})"}, timeout=timeout,
        store_history=False,
        output_hook=lambda message: None)
    value = reply["content"]["user_expressions"]["value"]
    if value.get("status") != "ok":
        raise RuntimeError(f"{expression!r} failed in the kernel: {value}")
    return ast.literal_eval(ast.literal_eval(value["data"]["text/plain"]))


def kernel_process(server: LabServer) -> Any:
    """The ``psutil.Process`` of the server's only kernel (to read its CPU time)."""
    import psutil

    kernels = [child for child in psutil.Process(server.process.pid).children(recursive=True)
               if "ipykernel" in " ".join(child.cmdline())]
    if len(kernels) != 1:
        raise RuntimeError(f"expected one kernel process, found {len(kernels)}")
    return kernels[0]


def cpu_percent(process: Any, seconds: float) -> float:
    """The share of one core `process` used over the next `seconds` (100 = one core)."""
    start = process.cpu_times()
    time.sleep(seconds)
    end = process.cpu_times()
    return 100.0 * ((end.user - start.user) + (end.system - start.system)) / seconds


def stop_lab(server: LabServer, timeout: float = 15.0) -> None:
    """Stop the server: terminate, wait up to ``timeout``, then kill."""
    if server.process.poll() is not None:
        return
    server.process.terminate()
    try:
        server.process.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        server.process.kill()
        server.process.wait(timeout=timeout)


def write_notebook(root: Path, name: str, sources: list[str]) -> str:
    """Write a notebook of code cells (after a title) as ``root/harness/name``; return
    its name relative to ``root``."""
    import nbformat
    from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

    cells = [new_markdown_cell("# harness check"), *map(new_code_cell, sources)]
    notebook = new_notebook(cells=cells)
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                       "language": "python"}
    path = root / "harness" / name
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(notebook, path)
    return f"harness/{name}"


def copy_notebook(source: Path, root_dir: Path, name: str) -> str:
    """Copy ``source`` to ``root_dir / name``; return ``name`` (POSIX) for the URL."""
    destination = root_dir / name
    destination.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, destination)
    return Path(name).as_posix()


# --------------------------------------------------------------------------- browser


@contextmanager
def own_tab(chromium: Any) -> Iterator[Any]:
    """A new tab of `chromium`'s profile, closed after (unless a test closed it already)."""
    page = chromium.new_page()
    try:
        yield page
    finally:
        if not page.is_closed():
            page.close()


def launch_chromium(playwright: Any) -> Any:
    """Launch Debian's Chromium (never a downloaded one) headless."""
    return playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS,
                                      headless=True)


#: The browser tests' window: every page and screenshot of :func:`launch_chromium_profile`.
VIEWPORT = {"width": 1400, "height": 1000}


def launch_chromium_profile(playwright: Any, profile_dir: Path) -> Any:
    """Launch Debian's Chromium headless on a profile of its own kept in `profile_dir`: the
    browser context (``BrowserContext``) all its pages share, as one student's browser.

    Unlike a fresh context, a profile on disk keeps Chromium's HTTP cache and V8's code
    cache from one page load to the next: loading JupyterLab again costs about 6 s of
    Chromium's CPU instead of 8 to 9. Cookies and storage are per origin (host and port)
    as in any browser; JupyterLab's workspaces are kept by the server (``?reset`` of
    :meth:`LabServer.notebook_url` empties them).
    """
    return playwright.chromium.launch_persistent_context(
        str(profile_dir), executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, headless=True,
        viewport=VIEWPORT)


@dataclass
class ConsoleLog:
    """JavaScript errors of a page: ``console.error`` messages and uncaught exceptions."""

    errors: list[str] = field(default_factory=list)
    ignored: tuple[str, ...] = ()

    def attach(self, page: Any) -> ConsoleLog:
        """Start listening to ``page``; return self."""
        page.on("console", self._on_console)
        page.on("pageerror", self._on_page_error)
        return self

    def detach(self, page: Any) -> None:
        """Stop listening to ``page`` (a page that other tests go on using)."""
        page.remove_listener("console", self._on_console)
        page.remove_listener("pageerror", self._on_page_error)

    def _on_console(self, message: Any) -> None:
        if message.type == "error":
            self._add(f"console.error: {message.text}")

    def _on_page_error(self, error: Any) -> None:
        self._add(f"uncaught: {error}")

    def _add(self, text: str) -> None:
        if not any(pattern in text for pattern in self.ignored):
            self.errors.append(text)


def wait_until(predicate: Callable[[], Any], timeout: float, what: str,
               interval: float = 0.2) -> Any:
    """Call ``predicate`` until it returns something truthy; raise ``TimeoutError``."""
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise TimeoutError(f"timed out after {timeout:.0f} s waiting for {what}")
        time.sleep(interval)


#: JavaScript: a summary of the current notebook panel (None until it is ready).
NOTEBOOK_STATE_JS = """() => {
  const app = window.jupyterapp;
  const panel = app && app.shell && app.shell.currentWidget;
  if (!panel || !panel.content || !panel.sessionContext) return null;
  const sc = panel.sessionContext;
  const kernel = sc.session && sc.session.kernel;
  const cells = panel.content.widgets.map(c => ({
    type: c.model.type,
    count: c.model.type === 'code' ? c.model.executionCount : null,
    state: c.model.type === 'code' ? c.model.executionState : null,
  }));
  return {ready: sc.isReady, kernel: kernel ? kernel.status : null,
          display: sc.kernelDisplayStatus, cells: cells};
}"""


@dataclass
class NotebookState:
    """What the notebook panel says about its kernel and cells."""

    kernel: str | None
    counts: list[int | None]
    running: int

    @property
    def idle(self) -> bool:
        """The kernel is idle and no cell is queued or running."""
        return self.kernel == "idle" and self.running == 0

    @property
    def unexecuted(self) -> list[int]:
        """Indices (among code cells) of cells without an execution count."""
        return [i for i, count in enumerate(self.counts) if count is None]


def notebook_state(page: Any) -> NotebookState | None:
    """Read :class:`NotebookState` from ``window.jupyterapp`` (``None`` if not ready)."""
    raw = page.evaluate(NOTEBOOK_STATE_JS)
    if not raw or not raw["ready"]:
        return None
    code = [c for c in raw["cells"] if c["type"] == "code"]
    running = sum(1 for c in code if c["state"] == "running")
    return NotebookState(raw["kernel"], [c["count"] for c in code], running)


CURRENT_PATH_IS_JS = """name => {
  const app = window.jupyterapp;
  const panel = app && app.shell && app.shell.currentWidget;
  return !!(panel && panel.context && panel.context.path === name && panel.content);
}"""


def open_notebook(page: Any, server: LabServer, name: str, timeout: float = 60.0) -> None:
    """Open notebook ``name`` and wait for the JupyterLab shell and an idle kernel."""
    page.goto(server.notebook_url(name), timeout=timeout * 1000)
    wait_shown(page, name, timeout)


def wait_shown(page: Any, name: str, timeout: float) -> None:
    """Wait until the page shows notebook ``name``, its cells drawn and its kernel idle."""
    page.wait_for_function(CURRENT_PATH_IS_JS, arg=name, timeout=timeout * 1000)
    page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Cell").first.wait_for(
        state="visible", timeout=timeout * 1000)
    wait_kernel_idle(page, timeout)


#: JavaScript: the path of the current document (``None`` before JupyterLab is there).
CURRENT_PATH_JS = """() => {
  const panel = window.jupyterapp && window.jupyterapp.shell.currentWidget;
  return panel && panel.context ? panel.context.path : null;
}"""
#: JavaScript: close every document of the main area, unsaved ones without asking (a test's
#: run notebook is "modified"; its kernel is shut down apart, through the server's API).
CLOSE_DOCUMENTS_JS = """() => {
  for (const widget of Array.from(window.jupyterapp.shell.widgets('main'))) {
    if (widget.context) widget.context.model.dirty = false;
    widget.dispose();
  }
}"""

#: JavaScript: open a document; the widget it resolves to is not sent back (Playwright would
#: serialise the whole notebook panel for nothing).
OPEN_DOCUMENT_JS = """async path => {
  await window.jupyterapp.commands.execute('docmanager:open', {path});
}"""


def current_path(page: Any) -> str | None:
    """The path (relative to the server root) of the notebook the page shows, if any."""
    return page.evaluate(CURRENT_PATH_JS) if page.url.startswith("http") else None


def close_notebooks(page: Any, server: LabServer) -> None:
    """Close every document the page shows (if it shows this server's JupyterLab) and shut
    the server's kernels down: the page is then as freshly loaded, for the next notebook."""
    if page.url.startswith(server.base_url):
        page.evaluate(CLOSE_DOCUMENTS_JS)
    shutdown_kernels(server)


def switch_notebook(page: Any, server: LabServer, name: str, timeout: float = 60.0) -> None:
    """Show notebook ``name`` in ``page``, JupyterLab loaded once for many notebooks.

    A page already showing this server's JupyterLab closes its documents, the server
    shuts their kernels down, and ``docmanager:open`` opens ``name`` in the same
    application (a fresh kernel, no page load: loading JupyterLab is the dearest step of a
    browser test, about 5 s of Chromium's CPU); any other page opens it with
    :func:`open_notebook`. Only ``name``'s cells are then in the page (the error and
    scene helpers read the whole page).
    """
    if page.url.startswith(server.base_url):
        close_notebooks(page, server)
    show_notebook(page, server, name, timeout)


def show_notebook(page: Any, server: LabServer, name: str, timeout: float = 60.0) -> None:
    """Open notebook ``name`` in the JupyterLab ``page`` shows, beside the documents it
    has open, on the kernel the server already runs for ``name`` if there is one (as a
    second tab of a notebook would); a page not showing it opens it with
    :func:`open_notebook` (which loads JupyterLab)."""
    if not page.url.startswith(server.base_url):
        open_notebook(page, server, name, timeout)
        return
    page.evaluate(OPEN_DOCUMENT_JS, name)
    wait_shown(page, name, timeout)


def open_course_notebook(page: Any, server: LabServer, source: Path, name: str,
                         extra: tuple[Path, ...] = (), *, reuse: bool = False) -> str:
    """Copy a notebook (and companion files, beside it) into the server root as `name`
    (relative to the root) and open it (in the JupyterLab the page shows, if `reuse`:
    :func:`switch_notebook`); return `name`."""
    if not source.exists():
        raise AssertionError(f"notebook under test not found: {source}")
    for path in extra:
        copy_notebook(path, server.root_dir, str(Path(name).parent / path.name))
    copy_notebook(source, server.root_dir, name)
    (switch_notebook if reuse else open_notebook)(page, server, name)
    return name


def wait_kernel_idle(page: Any, timeout: float = 60.0) -> NotebookState:
    """Wait until the kernel is idle and no cell is running; return the state."""
    def idle_state() -> NotebookState | None:
        state = notebook_state(page)
        return state if state is not None and state.idle else None
    return wait_until(idle_state, timeout, "an idle kernel")


def execute_command(page: Any, command: str) -> None:
    """Execute a JupyterLab command through ``window.jupyterapp.commands`` (its result is
    awaited, not sent back: it may be a widget, which Playwright would serialise whole)."""
    page.evaluate("async c => { await window.jupyterapp.commands.execute(c); }", command)


@dataclass
class RunResult:
    """Outcome of :func:`run_all`."""

    attempts: int
    seconds: float
    unexecuted: list[int]


def _started(page: Any, before: list[int | None]) -> bool:
    """Whether a Run All issued when the counts were ``before`` has visibly started."""
    state = notebook_state(page)
    return state is not None and (not state.idle or state.counts != before)


def issue_run_all(page: Any) -> None:
    """Ask JupyterLab to run all cells (command ``runmenu:run-all``)."""
    execute_command(page, RUN_ALL)


def run_all_once(page: Any, start_timeout: float, timeout: float,
                 issue: Callable[[Any], None] = issue_run_all) -> bool:
    """Issue Run All; wait for the run to finish. ``False`` if it never started."""
    before = wait_kernel_idle(page, timeout).counts
    issue(page)
    try:
        wait_until(lambda: _started(page, before), start_timeout, "Run All to start", 0.1)
    except TimeoutError:
        return False
    settle_idle(page, timeout)
    return True


def settle_idle(page: Any, timeout: float, quiet: float = 1.0) -> NotebookState:
    """Wait until the kernel has stayed idle for ``quiet`` seconds."""
    deadline = time.monotonic() + timeout
    state = wait_kernel_idle(page, timeout)
    while time.monotonic() < deadline:
        time.sleep(quiet)
        again = wait_kernel_idle(page, max(deadline - time.monotonic(), 1.0))
        if again.counts == state.counts:
            return again
        state = again
    return state


def run_all(page: Any, timeout: float = 90.0, attempts: int = 3, start_timeout: float = 10.0,
            issue: Callable[[Any], None] = issue_run_all) -> RunResult:
    """Run all cells (command ``runmenu:run-all``) and check that they really ran.

    Right after a fresh start JupyterLab sometimes drops a Run All: no cell runs. This is
    detected (nothing started, or code cells left without an execution count while no
    error output explains it) and Run All is issued again, up to ``attempts`` times.
    ``issue`` sends the request (replaceable, to test this very retry).
    """
    began, done = time.monotonic(), 0
    while done < attempts:
        done += 1
        started = run_all_once(page, start_timeout, timeout, issue)
        unexecuted = wait_kernel_idle(page, timeout).unexecuted
        if started and (not unexecuted or error_outputs(page)):
            break
    return RunResult(done, time.monotonic() - began, unexecuted)


# --------------------------------------------------------------------------- errors

#: JavaScript: error-like outputs of the notebook model (tracebacks, stderr streams).
MODEL_ERRORS_JS = """() => {
  const panel = window.jupyterapp.shell.currentWidget;
  const found = [];
  panel.content.widgets.forEach((cell, index) => {
    if (cell.model.type !== 'code') return;
    for (const out of cell.model.outputs.toJSON()) {
      if (out.output_type === 'error')
        found.push(`cell ${index}: ${out.ename}: ${out.evalue}`);
      if (out.output_type === 'stream' && out.name === 'stderr')
        found.push(`cell ${index}: stderr: ${[].concat(out.text).join('')}`);
    }
  });
  return found;
}"""

#: JavaScript: error-like rendered outputs (stderr, tracebacks, widget errors).
DOM_ERRORS_JS = """([stderrMime, widgetTexts]) => {
  const found = [];
  const text = el => (el.innerText || el.textContent || '').trim().slice(0, 500);
  document.querySelectorAll(`.jp-OutputArea-output[data-mime-type="${stderrMime}"]`)
    .forEach(el => found.push(`stderr output: ${text(el)}`));
  document.querySelectorAll('.jp-OutputArea-output[data-mime-type$="error+json"],'
                            + ' .jp-RenderedText[data-mime-type$="error"]')
    .forEach(el => found.push(`error output: ${text(el)}`));
  document.querySelectorAll('.jp-OutputArea-output, .jupyter-widgets').forEach(el => {
    const t = el.textContent || '';
    for (const w of widgetTexts)
      if (t.includes(w) && !el.querySelector('.jp-OutputArea-output'))
        found.push(`widget error: ${text(el)}`);
  });
  document.querySelectorAll('.jupyter-widgets-error-widget')
    .forEach(el => found.push(`widget error view: ${text(el)}`));
  return found;
}"""


def error_outputs(page: Any) -> list[str]:
    """Every error a user would see in the notebook: tracebacks, stderr, widget errors."""
    from_model = page.evaluate(MODEL_ERRORS_JS)
    from_dom = page.evaluate(DOM_ERRORS_JS, [STDERR_MIME, list(WIDGET_ERROR_TEXTS)])
    return list(dict.fromkeys(from_model + from_dom))


STUCK_WIDGETS_JS = """text => Array.from(document.querySelectorAll('.jp-OutputArea-output'))
  .filter(el => (el.textContent || '').trim() === text).length"""


def stuck_widgets(page: Any, grace: float = 5.0) -> list[str]:
    """Widget outputs still showing "Loading widget..." after ``grace`` seconds."""
    try:
        wait_until(lambda: page.evaluate(STUCK_WIDGETS_JS, WIDGET_LOADING_TEXT) == 0,
                   grace, "widgets to load")
        return []
    except TimeoutError:
        count = page.evaluate(STUCK_WIDGETS_JS, WIDGET_LOADING_TEXT)
        return [f"widget never loaded: {count} output(s) stuck on {WIDGET_LOADING_TEXT!r}"]


def all_errors(page: Any, console: ConsoleLog) -> list[str]:
    """Notebook error outputs, widgets that never loaded, the page's JavaScript errors."""
    stuck = stuck_widgets(page)  # first: a widget still loading may turn into an error
    return error_outputs(page) + stuck + console.errors


# --------------------------------------------------------------------------- artifacts


def artifacts_dir() -> Path:
    """Where screenshots go: ``$CCD_ARTIFACTS`` or ``<repo>/artifacts`` (gitignored)."""
    folder = Path(os.environ.get("CCD_ARTIFACTS") or REPO_ROOT / "artifacts")
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def centre_in_view(element: Any) -> Any:
    """Scroll the notebook so that ``element`` sits in the middle of the view; return it."""
    element.evaluate("el => el.scrollIntoView({block: 'center', inline: 'nearest'})")
    time.sleep(0.3)
    return element


def save_screenshot(target: Any, name: str) -> Path:
    """Save a PNG screenshot of a page or a locator as ``<artifacts>/<name>.png``."""
    path = artifacts_dir() / f"{name}.png"
    target.screenshot(path=str(path))
    return path


# --------------------------------------------------------------------------- scenes


@dataclass(frozen=True)
class SceneState:
    """The ``data-*`` attributes of a ``.ccd-scene`` element, decoded."""

    kind: str
    frame: int
    effector: list[float]
    target: list[float] | None
    distance: float
    playing: bool
    error: str


SCENE_ATTRS_JS = """el => Object.fromEntries(
  ['kind', 'frame', 'effector', 'target', 'distance', 'playing', 'error']
    .map(k => [k, el.getAttribute('data-' + k)]))"""


def scene_locator(page: Any, kind: str, timeout: float = 60.0) -> Any:
    """The first ``.ccd-scene[data-kind=<kind>]``, once it is visible."""
    scene = page.locator(f'.ccd-scene[data-kind="{kind}"]').first
    scene.scroll_into_view_if_needed(timeout=timeout * 1000)
    scene.wait_for(state="visible", timeout=timeout * 1000)
    return scene


def scene_state(scene: Any) -> SceneState:
    """Decode the scene's DOM contract attributes into a :class:`SceneState`."""
    raw = scene.evaluate(SCENE_ATTRS_JS)
    missing = [k for k, v in raw.items() if v is None]
    if missing:
        raise AssertionError(f"scene lacks attributes {missing}: {raw}")
    return SceneState(kind=raw["kind"], frame=int(raw["frame"]),
                      effector=json.loads(raw["effector"]), target=json.loads(raw["target"]),
                      distance=float(raw["distance"]), playing=raw["playing"] == "true",
                      error=raw["error"])


SCENE_CELL_XPATH = ("xpath=ancestor::div[contains(concat(' ', normalize-space(@class), ' '),"
                    " ' jp-Cell ')][1]")


def scene_cell(page: Any, scene: Any) -> Any:
    """The notebook cell whose output holds ``scene`` (to find its sliders and buttons):
    its nearest ``.jp-Cell`` ancestor, so that `scene` may be found from a cell itself."""
    return scene.locator(SCENE_CELL_XPATH)


def label(key: str, language: str = "en", **fields: Any) -> str:
    """A label the scene shows, in `language`, from the course's catalogue."""
    from ccd.messages import say, speaking

    with speaking(language):
        return say(key, **fields)


def ensure_playing(page: Any, scene: Any, timeout: float = 10.0, language: str = "en") -> None:
    """Click the Play button of the scene's cell if the scene is not playing."""
    if scene_state(scene).playing:
        return
    play = label("scenes.chain.button_play", language)
    scene_cell(page, scene).locator("button", has_text=play).first.click()
    wait_until(lambda: scene_state(scene).playing, timeout, "the scene to play")


def press_keys(canvas: Any, keys: Iterable[str], delay: float = 0.05) -> None:
    """Focus the canvas and press ``keys`` one by one."""
    canvas.focus()
    for key in keys:
        canvas.press(key)
        time.sleep(delay)


def slider(page: Any, scene: Any, description: str) -> Any:
    """The ipywidgets slider labelled ``description`` in the scene's cell."""
    label = page.locator(".widget-label", has_text=description)
    return scene_cell(page, scene).locator(".widget-slider").filter(has=label).first


def set_slider(page: Any, scene: Any, description: str, value: float) -> None:
    """Set a slider by typing in its editable readout and pressing Enter (ipywidgets 8)."""
    readout = slider(page, scene, description).locator(".widget-readout")
    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type(f"{value:.2f}")
    page.keyboard.press("Enter")


def distance(a: Iterable[float], b: Iterable[float]) -> float:
    """Euclidean distance between two points given as sequences."""
    return sum((x - y) ** 2 for x, y in zip(a, b, strict=True)) ** 0.5


def wait_converged(scene: Any, target: list[float], epsilon: float,
                   timeout: float = 30.0) -> SceneState:
    """Wait until the scene's target is ``target`` and the effector is within ε of it."""
    def converged() -> SceneState | None:
        state = scene_state(scene)
        ok = (state.target is not None and distance(state.target, target) < 0.02
              and state.distance < epsilon and distance(state.effector, state.target) < epsilon)
        return state if ok else None
    try:
        return wait_until(converged, timeout, f"the effector to reach {target}")
    except TimeoutError as error:
        raise AssertionError(f"{error}; last scene state: {scene_state(scene)}") from None
