"""Every message of the catalogues is said by some code of the package: none is left over.

A key is used when the package's code writes it whole (``say("checks.case.random")``), or
an f-string of the code spells it (``say(f"checks.steps.note_{name}")``), or one file
writes both its section and its last part (``hint_from("checks.steps", "degrees")``, a
section kept in a constant); a ``_one`` form (:func:`ccd.messages.counted`) goes with its key.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from ccd.messages import SECTIONS, catalogue

PACKAGE = Path(__file__).resolve().parents[1] / "ccd"


@pytest.fixture(scope="module")
def written():
    """(string constants, f-string patterns) of each module of the package but the catalogues."""
    return [strings_of(path.read_text(encoding="utf-8")) for path in PACKAGE.rglob("*.py")
            if "messages" not in path.relative_to(PACKAGE).parts]


def strings_of(source: str) -> tuple[set[str], list[re.Pattern]]:
    """The string constants of `source`, and its f-strings that begin with a section's name
    as patterns (each ``{…}`` standing for a word)."""
    constants, patterns = set(), []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            constants.add(node.value)
        elif isinstance(node, ast.JoinedStr) and _starts_with_a_section(node):
            patterns.append(re.compile("".join(
                re.escape(part.value) if isinstance(part, ast.Constant) else r"\w+"
                for part in node.values)))
    return constants, patterns


def _starts_with_a_section(node: ast.JoinedStr) -> bool:
    first = node.values[0] if node.values else None
    return isinstance(first, ast.Constant) and first.value.split(".")[0] in SECTIONS


def is_used(key: str, written) -> bool:
    section, _, last = key.rpartition(".")
    for constants, patterns in written:
        if key in constants or any(p.fullmatch(key) for p in patterns) or (
                section in constants and last in constants):
            return True
    return key.endswith("_one") and is_used(key.removesuffix("_one"), written)


def test_every_message_is_said_by_some_code(written):
    unused = sorted(key for key in catalogue("en") if not is_used(key, written))
    assert unused == [], "catalogue keys no code uses: remove them (in every language)"


def test_a_key_no_code_uses_is_found():
    written = [strings_of('say("checks.case.random")\nsay(f"checks.steps.note_{name}")\n'
                          'hint_from("checks.steps", "degrees")')]
    assert is_used("checks.case.random", written) and is_used("checks.steps.note_x", written)
    assert is_used("checks.steps.degrees", written) and is_used("checks.case.random_one",
                                                                 written)
    assert not is_used("checks.case.forgotten", written)
    assert not is_used("checks.angles.degrees", written)
