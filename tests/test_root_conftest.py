"""The repository's conftest.py: how the run is shared among pytest-xdist's workers. It is
not a module of a test path, so its doctests run here."""

import doctest
import inspect
from pathlib import Path

import pytest


def root_conftest(config: pytest.Config):
    """The module of the repository's conftest.py, as pytest loaded it."""
    path = Path(config.rootpath) / "conftest.py"
    return next(plugin for plugin in config.pluginmanager.get_plugins()
                if getattr(plugin, "__file__", None) and Path(plugin.__file__) == path)


def run_examples(module) -> doctest.TestResults:
    """Run the examples of the functions of `module`, named ``conftest`` as tests/conftest.py
    is (which doctest.testmod would take for it)."""
    finder, runner = doctest.DocTestFinder(), doctest.DocTestRunner()
    for name, value in vars(module).items():
        if inspect.isfunction(value) and value.__globals__ is vars(module):
            for test in finder.find(value, name, module=False, globs=dict(vars(module))):
                runner.run(test)
    return runner.summarize(verbose=False)


def test_the_examples_of_the_root_conftest_hold(pytestconfig):
    module = root_conftest(pytestconfig)
    failures, tried = run_examples(module)
    assert (failures, tried) == (0, Path(module.__file__).read_text().count(">>> "))


def test_every_browser_module_shares_one_worker_and_every_other_file_its_own(pytestconfig):
    share_of = root_conftest(pytestconfig).share_of
    browser = {share_of(f"tests/browser/{path.name}")
               for path in Path(pytestconfig.rootpath, "tests", "browser").glob("test_*.py")}
    assert browser == {"tests/browser/"}
    assert share_of("tests/test_scenes.py") != share_of("tests/test_figures.py")
    assert share_of("solutions/03_ccd_2d.ipynb") == "solutions/03_ccd_2d.ipynb"
