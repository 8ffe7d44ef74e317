"""Fixtures of the browser tests: one JupyterLab server per session, one Chromium for the
browser modules a worker runs in a row.

Every test gets a fresh browser context (``page``) whose JavaScript errors are recorded
in ``console_log``; after the test the context is closed, the kernels are shut down and,
if the test failed, a screenshot ``failed-<test>.png`` is saved to the artifacts folder.
A module whose tests all read one notebook run whole opens it once, in ``module_page``;
tests that each open a notebook of their own share it too, as ``shared_page``, where
JupyterLab loads once and ``lab.switch_notebook`` changes the notebook.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest

from . import jupyterlab as lab

#: Console messages of JupyterLab itself that are not errors of the course (none so far).
IGNORED_CONSOLE: tuple[str, ...] = ()


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo) -> Any:
    """Keep each phase's report on the item, so fixtures can tell whether the test failed."""
    report = yield
    setattr(item, f"report_{report.when}", report)
    return report


@pytest.fixture(scope="session")
def lab_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[lab.LabServer]:
    """A JupyterLab server whose root dir is an empty temporary folder."""
    reason = lab.skip_reason()
    if reason:
        pytest.skip(reason)
    root = tmp_path_factory.mktemp("lab_root")
    server = lab.start_lab(root, tmp_path_factory.mktemp("lab_state"))
    try:
        yield server
    finally:
        lab.stop_lab(server)


@pytest.fixture(scope="package")
def chromium(lab_server: lab.LabServer) -> Iterator[Any]:
    """Debian's Chromium, headless, driven by Playwright.

    Package-scoped: one Chromium for the browser modules a worker runs one after the
    other, stopped before it runs a test of any other folder. Playwright's sync API
    holds an asyncio loop marked as running in this thread while it is started
    (``playwright/sync_api/_context_manager.py``), which would leak into the tests
    that the same worker runs next (anything that starts an event loop of its own).
    """
    from playwright.sync_api import sync_playwright

    playwright = sync_playwright().start()
    try:
        browser = lab.launch_chromium(playwright)
        try:
            yield browser
        finally:
            browser.close()
    finally:
        playwright.stop()


@pytest.fixture
def console_log() -> lab.ConsoleLog:
    """The JavaScript errors of the test's page."""
    return lab.ConsoleLog(ignored=IGNORED_CONSOLE)


@contextmanager
def fresh_page(chromium: Any, console_log: lab.ConsoleLog) -> Iterator[Any]:
    """A page in a browser context of its own, listening for JavaScript errors."""
    context = chromium.new_context(viewport={"width": 1400, "height": 1000})
    context.set_default_timeout(30_000)
    page = context.new_page()
    console_log.attach(page)
    try:
        yield page
    finally:
        context.close()


@pytest.fixture
def page(request: pytest.FixtureRequest, chromium: Any, lab_server: lab.LabServer,
         console_log: lab.ConsoleLog) -> Iterator[Any]:
    """A fresh page (own browser context) listening for JavaScript errors; the kernels it
    started are shut down after the test (not those of a module's page)."""
    before = lab.kernel_ids(lab_server)
    with fresh_page(chromium, console_log) as page:
        try:
            yield page
        finally:
            screenshot_if_failed(request, page)
    lab.shutdown_kernels(lab_server, keep=before)


def screenshot_if_failed(request: pytest.FixtureRequest, page: Any) -> None:
    """Save ``failed-<test>.png`` of `page` if the test's call failed."""
    report = getattr(request.node, "report_call", None)
    if report is not None and report.failed:
        name = re.sub(r"[^\w.-]+", "_", request.node.name)
        lab.save_screenshot(page, f"failed-{name}")


@pytest.fixture(scope="module")
def module_console_log() -> lab.ConsoleLog:
    """The JavaScript errors of the module's page."""
    return lab.ConsoleLog(ignored=IGNORED_CONSOLE)


@pytest.fixture(scope="module")
def module_page(chromium: Any, lab_server: lab.LabServer,
                module_console_log: lab.ConsoleLog) -> Iterator[Any]:
    """One page for all the tests of a module (they share its notebook, run once)."""
    with fresh_page(chromium, module_console_log) as page:
        yield page
    lab.shutdown_kernels(lab_server)


@pytest.fixture
def shared_page(request: pytest.FixtureRequest, module_page: Any,
                module_console_log: lab.ConsoleLog) -> Iterator[Any]:
    """The module's page, for a test that opens its own notebook in it with
    ``lab.switch_notebook``: ``module_console_log`` holds this test's JavaScript errors
    only."""
    module_console_log.errors.clear()
    try:
        yield module_page
    finally:
        screenshot_if_failed(request, module_page)


@pytest.fixture
def open_in_lab(page: Any, lab_server: lab.LabServer) -> Callable[..., str]:
    """Copy a notebook (and companion files) into the server root and open it.

    Call as ``open_in_lab(source, name, extra=())`` with ``name`` the path relative to the
    server root; returns ``name``.
    """
    def open_(source: Path, name: str, extra: tuple[Path, ...] = ()) -> str:
        return lab.open_course_notebook(page, lab_server, source, name, extra)
    return open_
