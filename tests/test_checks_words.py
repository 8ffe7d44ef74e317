"""A report shows a student only the course's words, in their language: never a class of
the package, never the code of a hint (the report keeps those, as ``hint_codes``).

Every wrong answer of :mod:`tests.wrong_answers` is checked in both languages, and its text
and HTML reports are read.
"""

from __future__ import annotations

import html
import importlib
import inspect
import pkgutil
import re

import pytest
from wrong_answers import WRONG

import ccd
from ccd import check
from ccd.checks.errors import ERROR_HINTS
from ccd.messages import LANGUAGES, speaking


def _internal_class_names() -> set[str]:
    """The names of the package's own classes a student never hears of: every class of a
    module of ``ccd`` whose name is a compound word (``RecordingChain``, ``StudentError``),
    except those the course gives the student (``Chain``)."""
    names = set()
    for module in pkgutil.walk_packages(ccd.__path__, "ccd."):
        if ".scenes" in module.name or module.name.endswith("__main__"):
            continue  # the scenes' own classes never reach a check's report
        for name, value in inspect.getmembers(importlib.import_module(module.name),
                                              inspect.isclass):
            if value.__module__.startswith("ccd.") and len(re.findall("[A-Z]", name)) > 1:
                names.add(name)
    return names - set(ccd.__all__)


INTERNAL = _internal_class_names()


def _shown(report) -> dict[str, str]:
    page = html.unescape(re.sub(r"<[^>]+>", " ", report._repr_html_()))
    return {"text": str(report), "html": page, "headline": report.headline}


def _raw_codes(text: str, codes: set[str]) -> list[str]:
    """The hint codes `text` shows: in brackets, counted (``unsigned ×14``), or any code
    that is not an ordinary word (``cos_sin_swapped``)."""
    found = [code for code in codes if f"[{code}]" in text or f"{code} ×" in text]
    return found + [code for code in codes if "_" in code
                    and re.search(rf"(?<![\w.]){re.escape(code)}(?![\w(])", text)]


@pytest.mark.parametrize("code", LANGUAGES)
@pytest.mark.parametrize("wrong", WRONG.values(), ids=WRONG.keys())
def test_a_report_shows_no_internal_name_and_no_hint_code(wrong, code):
    with speaking(code):
        report = check(wrong)
        texts = _shown(report)
    codes = set(report.hint_codes) | set(ERROR_HINTS)
    for kind, text in texts.items():
        assert [name for name in INTERNAL if re.search(rf"\b{name}\b", text)] == [], kind
        assert _raw_codes(text, codes) == [], f"{kind}:\n{text}"


def test_the_names_looked_for_include_the_recording_chain():
    assert {"RecordingChain", "StudentError", "CheckReport"} <= INTERNAL
    assert _raw_codes("hint [unsigned]: …", {"unsigned"}) == ["unsigned"]


@pytest.mark.parametrize("code", LANGUAGES)
def test_a_misspelt_attribute_of_the_chain_names_the_chain_the_student_knows(code):
    def ccd_step_2d(chain, target, joint):
        return chain.effectr

    with speaking(code):
        report = check(ccd_step_2d)
    assert "'Chain' object has no attribute 'effectr'" in report.failures[0].got
    assert "RecordingChain" not in str(report) + report._repr_html_()
