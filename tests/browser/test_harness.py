"""The browser harness itself: it must see errors and cells that did not run.

Notebooks are generated (``lab.write_notebook``) straight into the server's root dir, so these
tests do not depend on the course's notebooks. They share one page (JupyterLab loaded once,
``lab.switch_notebook`` for each test's notebook), each with its own console log.
"""

from __future__ import annotations

import http.server
import threading
from typing import Any

import pytest

from . import jupyterlab as lab

pytestmark = pytest.mark.browser

MISSING_WIDGET = """from IPython.display import display
display({'application/vnd.jupyter.widget-view+json':
         {'model_id': 'no-such-model', 'version_major': 2, 'version_minor': 0}}, raw=True)"""
BROKEN_VIEW = """import ipywidgets, traitlets
class BrokenView(ipywidgets.DOMWidget):
    _view_module = traitlets.Unicode('@jupyter-widgets/controls').tag(sync=True)
    _view_module_version = traitlets.Unicode('2.0.0').tag(sync=True)
    _view_name = traitlets.Unicode('NoSuchView').tag(sync=True)
BrokenView()"""
JS_ERROR = """from IPython.display import Javascript
Javascript("console.error('deliberate console error')")"""


def test_errors_are_reported(shared_page: Any, lab_server: lab.LabServer,
                             module_console_log: lab.ConsoleLog) -> None:
    """stderr, broken or missing widgets, console errors and tracebacks are reported."""
    name = lab.write_notebook(lab_server.root_dir, "errors.ipynb", [
        "import sys; print('deliberate stderr', file=sys.stderr)",
        MISSING_WIDGET,
        BROKEN_VIEW,
        JS_ERROR,
        "raise ValueError('deliberate error')",
        "after_the_error = True",
    ])
    page = shared_page
    lab.switch_notebook(page, lab_server, name)
    result = lab.run_all(page)
    report = "\n".join(lab.all_errors(page, module_console_log))
    assert result.attempts == 1, "an error must not be mistaken for a dropped Run All"
    assert result.unexecuted == [5], "the cell after the error does not run"
    for expected in ("deliberate stderr", "Error displaying widget", "widget error view",
                     "deliberate console error", "ValueError: deliberate error"):
        assert expected in report, f"{expected!r} not reported in:\n{report}"


def test_unexecuted_cells_are_detected(shared_page: Any, lab_server: lab.LabServer,
                                       module_console_log: lab.ConsoleLog) -> None:
    """Before Run All every code cell counts as unexecuted; after it, none does."""
    name = lab.write_notebook(lab_server.root_dir, "clean.ipynb",
                          ["import ipywidgets as w", "w.FloatSlider(description='target x')",
                           "print('ok')"])
    page = shared_page
    lab.switch_notebook(page, lab_server, name)
    assert lab.wait_kernel_idle(page).unexecuted == [0, 1, 2]
    result = lab.run_all(page)
    assert result.unexecuted == []
    assert lab.all_errors(page, module_console_log) == []
    lab.save_screenshot(page, "harness-clean")


def test_dropped_run_all_is_retried(shared_page: Any, lab_server: lab.LabServer) -> None:
    """A Run All that runs nothing (seen after a fresh start) is detected and reissued."""
    name = lab.write_notebook(lab_server.root_dir, "dropped.ipynb", ["a = 1", "b = a + 1"])
    page = shared_page
    lab.switch_notebook(page, lab_server, name)
    issued: list[int] = []

    def drop_first(page_: Any) -> None:
        issued.append(len(issued))
        if len(issued) > 1:
            lab.issue_run_all(page_)
    result = lab.run_all(page, start_timeout=3.0, issue=drop_first)
    assert (result.attempts, result.unexecuted) == (2, [])


def test_the_kernel_list_is_asked_again_while_a_kernel_starts(tmp_path) -> None:
    """jupyter_server answers ``GET /api/kernels`` with 500 while a kernel starts: the
    harness asks again (a server answering 500 twice, then the list)."""
    answers = [500, 500, 200]

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self) -> None:  # noqa: N802 - http.server's name
            code = answers.pop(0)
            self.send_response(code)
            self.end_headers()
            self.wfile.write(b'[{"id": "k1"}]' if code == 200 else b"")

        def log_message(self, *args: Any) -> None:
            pass

    httpd = http.server.HTTPServer(("127.0.0.1", 0), Handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    try:
        server = lab.LabServer(None, httpd.server_address[1], "token", tmp_path,
                               tmp_path / "log")
        assert lab.kernel_ids(server) == ["k1"] and answers == []
    finally:
        httpd.shutdown()
        httpd.server_close()
