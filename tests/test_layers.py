"""The package's layers: each module imports only its own layer and those below, no cycle."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).parent.parent / "ccd"

LAYERS = [
    {"messages", "geometry", "chain", "watch", "palette", "values"},  # the model: numpy only
    {"recording", "sandbox", "solvers", "beyond"},  # chains that record, the guarded call, solvers
    {"drawing", "drawing_3d", "drawing_watch", "drawing_labels", "figures",
     "figures_beyond"},  # matplotlib
    {"offline", "replay"},  # what a notebook shows of the student's functions
    {"scenes"},  # the live scenes (widgets drawn in the browser)
    {"checks"},  # ccd.check(f)
    {"student"},  # try_it, functions_from (which checks what it reads)
    {"course", "__main__", "__init__"},  # the build of the notebooks, the command line
]
"""From the bottom up: a module may import modules of its layer and of the layers below."""


def layer_of(name: str) -> int:
    top = name.split(".")[0]
    return next(k for k, layer in enumerate(LAYERS) if top in layer)


def modules() -> dict[str, Path]:
    found = {}
    for path in PACKAGE.rglob("*.py"):
        parts = path.relative_to(PACKAGE).with_suffix("").parts
        name = ".".join(p for p in parts if p != "__init__") or "__init__"
        found[name] = path
    return found


def imports_of(name: str, path: Path) -> set[str]:
    """The modules of ccd that `name` imports (relative or absolute), at any depth."""
    package = name.split(".")[:-1] if path.name != "__init__.py" else name.split(".")
    found, every = set(), modules()
    tree = ast.parse(path.read_text())
    typing_only = {id(n) for block in ast.walk(tree) if isinstance(block, ast.If)
                   and "TYPE_CHECKING" in ast.unparse(block.test) for n in ast.walk(block)}
    for node in ast.walk(tree):
        if id(node) in typing_only:  # imports for type hints only never run
            continue
        if isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else []
            module = [*base, *(node.module.split(".") if node.module else [])]
            if node.level == 0 and module[:1] != ["ccd"]:
                continue
            module = module[1:] if module[:1] == ["ccd"] else module
            for alias in node.names:  # a submodule by its name, else the module it is in
                submodule = ".".join([*module, alias.name])
                found.add(submodule if submodule in every else ".".join(module) or "__init__")
        elif isinstance(node, ast.Import):
            found.update(a.name[4:] for a in node.names if a.name.startswith("ccd."))
    return {m for m in found if m in every and m != name}


def test_no_module_imports_a_layer_above_its_own():
    wrong = [(name, other) for name, path in modules().items()
             for other in imports_of(name, path) if layer_of(other) > layer_of(name)]
    assert wrong == []


def test_there_is_no_import_cycle():
    graph = {name: imports_of(name, path) for name, path in modules().items()}
    state: dict[str, int] = {}

    def visit(node: str, trail: tuple[str, ...]) -> None:
        if state.get(node) == 1:
            pytest.fail(f"import cycle: {' → '.join((*trail, node))}")
        if state.get(node) == 2:
            return
        state[node] = 1
        for other in sorted(graph[node]):
            visit(other, (*trail, node))
        state[node] = 2

    for name in sorted(graph):
        visit(name, ())


@pytest.mark.parametrize("module, absent", [
    ("ccd.checks", "matplotlib"), ("ccd.checks", "anywidget"), ("ccd.chain", "matplotlib"),
    ("ccd.replay", "anywidget"), ("ccd", "anywidget")])
def test_importing_a_module_does_not_load_a_heavier_layer(module, absent):
    code = f"import sys, {module}; print({absent!r} in sys.modules)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True)
    assert result.stdout.strip() == "False"
