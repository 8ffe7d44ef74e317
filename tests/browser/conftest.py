"""Fixtures of the browser tests: one JupyterLab server per session, one Chromium for the
browser modules, which one worker runs one after the other (the root conftest.py's
``share_of``), and in it one JupyterLab page that they share.

Chromium runs on a profile of its own (``lab.launch_chromium_profile``): every page is a
tab of that one browser, whose HTTP and code caches make each load of JupyterLab after
the first cheaper. The modules share one tab, ``module_page``, where JupyterLab loads
once for all of them: a module opens its notebooks in it with
``lab.switch_notebook`` (which closes the notebooks of the module before and shuts their
kernels down), and its JavaScript errors go to ``module_console_log``, the module's own.
A module whose tests all read one notebook run whole opens it once there; tests that
each open a notebook of their own ask for it as ``shared_page``, where
``module_console_log`` holds only their own errors, and which leaves a screenshot
``failed-<test>.png`` in the artifacts folder when such a test fails. A test that needs a
tab of its own opens one with ``lab.own_tab``.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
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
def chromium(lab_server: lab.LabServer,
             tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    """Debian's Chromium, headless, driven by Playwright, on a profile of its own: the
    browser context its pages (tabs) share.

    Package-scoped: one Chromium for the browser modules a worker runs one after the
    other, stopped before it runs a test of any other folder. Playwright's sync API
    holds an asyncio loop marked as running in this thread while it is started
    (``playwright/sync_api/_context_manager.py``), which would leak into the tests
    that the same worker runs next (anything that starts an event loop of its own).
    """
    from playwright.sync_api import sync_playwright

    playwright = sync_playwright().start()
    try:
        context = lab.launch_chromium_profile(playwright,
                                              tmp_path_factory.mktemp("chromium_profile"))
        try:
            context.set_default_timeout(30_000)
            yield context
        finally:
            context.close()
    finally:
        playwright.stop()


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


@pytest.fixture(scope="package")
def lab_page(chromium: Any) -> Iterator[Any]:
    """The tab the modules share (JupyterLab loads in it with a module's first notebook)."""
    with lab.own_tab(chromium) as page:
        yield page


@pytest.fixture(scope="module")
def module_page(request: pytest.FixtureRequest, lab_page: Any, lab_server: lab.LabServer,
                module_console_log: lab.ConsoleLog) -> Iterator[Any]:
    """The modules' shared tab, for all the tests of a module (they share its notebook, run
    once), its JavaScript errors recorded in ``module_console_log``. After the module, its
    notebooks are closed and the kernels shut down; if one of its tests failed, the tab
    leaves JupyterLab too (``about:blank``), so that nothing the failure left on screen (a
    dialog, a half-open notebook) reaches the next module, which loads JupyterLab again."""
    failed_before = request.session.testsfailed
    module_console_log.attach(lab_page)
    try:
        yield lab_page
    finally:
        module_console_log.detach(lab_page)
        lab.close_notebooks(lab_page, lab_server)
        if request.session.testsfailed > failed_before:
            lab_page.goto("about:blank")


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
