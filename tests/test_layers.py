"""The package's layers, and what importing a module loads.

The layers are mapped once, in pyproject.toml (``[tool.importlinter]``): import-linter's
contracts say which layer each module is in, that none imports a layer above its own, that
no modules import each other in a cycle, and that the model, the guarded call and the
checks import no drawing and no widget. The test below runs ``lint-imports`` on them.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from importlinter.cli import lint_imports

ROOT = Path(__file__).parent.parent


def test_the_import_contracts_of_pyproject_are_kept(capsys):
    exit_code = lint_imports(config_filename=str(ROOT / "pyproject.toml"), no_cache=True,
                             no_logo=True)
    assert exit_code == 0, capsys.readouterr().out


LOADS = [
    ("import ccd.checks", "ccd.solvers"),  # checks judge geometry they recompute
    ("import ccd.chain", "matplotlib"),
    ("import ccd.solvers; ccd.solvers.batch_ccd([1.0], [0.0], [[0.0, 1.0]], 1)",
     "ccd.solvers.ccd"),  # a handout may omit the reference CCD
    ("import ccd.checks", "matplotlib"),
    ("import ccd.checks", "anywidget"),
    ("import ccd.replay", "anywidget"),
    ("import ccd.replay", "ccd.scenes"),
    ("import ccd", "anywidget"),
    ("import ccd", "nbformat"),  # its validator costs each kernel seconds before cell one
    ("import ccd.course.__main__", "nbgrader"),  # the handout and kit commands need none
    ("import ccd.beyond, ccd.figures_beyond, ccd.scenes.race, ccd.scenes.limits, "
     "ccd.checks.limits", "ccd.solvers.ccd"),  # what notebook 05 imports
]
"""(What a notebook or a command runs, a module it must not load), lightest first.

They run one after the other in one interpreter, so a module found loaded may have been
loaded by an earlier line: that can only make a case fail, never pass, and the order
(each line loads no module a later line forbids) keeps every case able to pass."""

_WATCH = """import json, sys
loaded = []
for statement, absent in json.loads(sys.argv[1]):
    exec(statement, {})
    loaded.append(sorted(m for m in sys.modules if m == absent or m.startswith(absent + ".")))
print(json.dumps(loaded))
"""


@pytest.fixture(scope="module")
def loaded() -> list[list[str]]:
    """For each line of :data:`LOADS`, the forbidden modules loaded once it ran."""
    result = subprocess.run([sys.executable, "-c", _WATCH, json.dumps(LOADS)],
                            capture_output=True, text=True, check=True, timeout=300)
    return json.loads(result.stdout)


@pytest.mark.parametrize("case", range(len(LOADS)),
                         ids=[f"{run.split(';')[0]}-{absent}" for run, absent in LOADS])
def test_importing_a_module_does_not_load_a_heavier_one(loaded, case):
    assert loaded[case] == []
