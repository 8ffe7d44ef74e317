"""The checks in French: every word a report shows comes from the French catalogue; and in
either language, a report shows only the course's words.

Each function of the contract is checked on every typical wrong answer the English tests
know (``wrong_answers.WRONG``: a sign error, a missing ``return``, an exception, an endless
loop, an unwritten function, …) with the messages in French. The report — as text, its
headline and as HTML — must hold no English word (the student's code, the exception Python
wrote and what the function printed set aside), and find the very mistakes the English
report finds. In both languages, the text and HTML reports of every wrong answer show no
class of the package and no hint code (the report keeps those, as ``hint_codes``).

Each wrong answer is checked once per language for the whole module (:func:`report_of`):
the French reports, the English ones and the search for internal names all read the same
reports (they were judged twice, once in a file of their own, until issue 17).
"""

from __future__ import annotations

import functools
import html
import importlib
import inspect
import pkgutil
import re
import types

import pytest
from wrong_answers import (
    RIGHT,
    UNWRITTEN,
    WRONG,
    angle_wrong_once,
    forward_endless,
    forward_swapped,
    inverse_half_circle,
    inverse_unwritten,
    notebook,
)

import ccd
import ccd.checks as checks_package
from ccd import check
from ccd.checks import CHECKS, CheckReport
from ccd.checks.errors import ERROR_HINTS
from ccd.checks.report import Case
from ccd.messages import LANGUAGES, catalogue, speaking


def test_every_function_of_the_contract_has_wrong_answers_here():
    assert {f.__name__ for f in WRONG.values()} == set(CHECKS)


def _not_the_checks(report: CheckReport) -> list[str]:
    """What a report shows that is not the check's own words: the student's code, the
    exception Python (or the chain) wrote, what the student's function printed."""
    theirs = []
    for result in report.cases:
        if result.error is not None:
            theirs += [result.error.exception, result.error.line]
    if report.error is not None:
        theirs += [report.error.exception, report.error.line]
    theirs += [m.group(1) for note in report.notes for m in re.finditer(r"'([^']*)'", note)]
    return sorted({text for text in theirs if text}, key=len, reverse=True)


def shown(report: CheckReport) -> dict[str, str]:
    """The texts a student sees, the student's own text set aside: the text report, the
    headline and the HTML report without its tags."""
    page = re.sub(r"<code[^>]*>.*?</code>", " ", report._repr_html_())  # code, not prose
    page = html.unescape(re.sub(r"<[^>]+>", " ", page))
    texts = {"text": str(report), "headline": report.headline, "html": page}
    for theirs in _not_the_checks(report):
        texts = {kind: text.replace(theirs, " ") for kind, text in texts.items()}
        texts = {kind: text.replace(html.escape(theirs), " ") for kind, text in texts.items()}
    return texts


def mistakes(report: CheckReport) -> tuple:
    """What a report found, without its words: status, and the hint codes of each case."""
    return report.status, report.hint_codes, tuple(result.codes for result in report.cases)


@functools.cache
def report_of(function, language: str) -> CheckReport:
    """The check's report on `function` with the messages in `language`, judged once for
    the module (the endless loops among the wrong answers each take their time limit)."""
    with speaking(language):
        return check(function)


ANSWERS = {**WRONG, "wrong_step_right_helper": notebook(angle=RIGHT, turn="-alpha")["ccd_step_2d"]}
"""The wrong answers, and a notebook's step that is wrong with a right helper."""


@pytest.mark.parametrize("wrong", ANSWERS.values(), ids=ANSWERS.keys())
def test_a_french_report_is_all_french_and_finds_the_same_mistakes(wrong, french, english_left):
    report = report_of(wrong, "fr")
    for kind, text in shown(report).items():
        assert english_left(text) == [], f"{kind}:\n{text}"
    english = report_of(wrong, "en")
    assert mistakes(report) == mistakes(english)
    assert not report.passed or report.notes


# ------------------------------------------- in either language: only the course's words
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
_NAMES = "|".join(sorted(map(re.escape, INTERNAL)))
_ANY_INTERNAL = re.compile(rf"\b(?:{_NAMES})\b")
"""Any of :data:`INTERNAL` as a word: one search of each text, not one for each name."""


def internal_names_in(text: str) -> list[str]:
    """The names of :data:`INTERNAL` that `text` shows as words.

    Examples
    --------
    >>> internal_names_in("a RecordingChain, not a Chain; CheckReports")
    ['RecordingChain']
    """
    return sorted(set(_ANY_INTERNAL.findall(text)))


def _every_text(report) -> dict[str, str]:
    """Every text of a report, the student's own included: text, HTML without tags, headline."""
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
    report = report_of(wrong, code)
    with speaking(code):
        texts = _every_text(report)
    codes = set(report.hint_codes) | set(ERROR_HINTS)
    for kind, text in texts.items():
        assert internal_names_in(text) == [], kind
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


@pytest.mark.parametrize("step, note", [
    (notebook()["ccd_step_2d"], "Corrigez d'abord compute_angle_2d"),
    (notebook(angle=UNWRITTEN)["ccd_step_2d"], "n'est pas encore écrite"),
    (notebook(turn="-alpha")["ccd_step_2d"], "puis vérifiez de nouveau ccd_step_2d"),
    (notebook()["ccd_step_3d"], "Corrigez d'abord compute_rotation_3d"),
], ids=["right-step-wrong-helper", "unwritten-helper", "wrong-step-wrong-helper",
        "right-3d-step-wrong-helper"])
def test_a_step_with_a_wrong_helper_says_in_french_what_to_fix_first(step, note, french,
                                                                     english_left):
    report = check(step)
    assert note in report.notes[0]
    for kind, text in shown(report).items():
        assert english_left(text) == [], f"{kind}:\n{text}"


def test_the_words_around_the_cases_are_french(french):
    text = str(report_of(inverse_half_circle, "fr"))
    assert text.startswith("✘ clock_inverse a échoué à 17 vérifications sur 37.")
    assert "\nLe plus probable\u202f: Pour y < 0, votre angle est positif" in text
    assert "    attendu\u202f: l'angle θ de ]-π, π]" in text and "    obtenu\u202f:  θ = " in text
    assert "[régler la montre à 2\u00a0h\u00a030 (figure 2)]" in text and "[aléatoire]" in text
    assert "indice\u202f: Même erreur que «\u202fLe plus probable\u202f» en haut." in text
    assert "… et 12 autres cas en échec, chacun avec l'une des erreurs montrées ci-dessus." in text
    assert "✔ 20 autres cas réussis." in text
    page = report_of(inverse_half_circle, "fr")._repr_html_()
    for title in ("entrée", "attendu", "obtenu", "erreur probable"):
        assert f">{title}</th>" in page
    assert "cas réussis (cliquez pour les voir)" in page


def test_one_failing_case_is_said_in_the_singular(french):
    assert check(angle_wrong_once).headline.endswith("a échoué à 1 vérification sur 44.")


@pytest.mark.parametrize("value, words", [
    (42, "mais a reçu un objet int"), ("clock_inverse", "sans guillemets"),
    (None, "qu'on ne peut pas appeler")])
def test_a_non_callable_is_told_in_french(value, words, french, english_left):
    report = check(value)
    assert report.status == "not_callable" and words in report.headline
    assert english_left(str(report)) == [] and english_left(report._repr_html_()) == []


def test_an_unknown_name_is_told_in_french(french, english_left):
    def my_angle(a, b):
        return 0.0

    report = check(my_angle)
    assert report.status == "unknown_function"
    assert "Il n'existe pas de vérification pour une fonction nommée 'my_angle'" in report.message
    assert english_left(str(report)) == []


def test_a_bug_of_the_check_itself_is_told_in_french(french, english_left, monkeypatch):
    def broken_check():
        raise RuntimeError("panne")

    monkeypatch.setitem(CHECKS, "clock_forward", broken_check)
    report = check(forward_swapped)
    assert report.status == "internal_error"
    assert "C'est un bogue du cours, pas de votre code" in report.headline
    assert english_left(report.headline.replace("RuntimeError: panne", "")) == []


def test_the_guarded_call_speaks_french(french):
    report = report_of(forward_endless, "fr")
    got = report.cases[0].got
    assert got.startswith("aucun résultat\u202f: elle a été arrêtée"), got
    error = report.cases[0].error
    assert error.summary.startswith("clock_forward a dépassé son temps limite")
    unwritten = check(inverse_unwritten).message
    assert "n'est pas encore écrite\u202f: écrivez-la dans sa cellule" in unwritten


# ------------------------------------------------------------------ nothing frozen in English
def test_a_case_made_in_french_is_labelled_in_french(french):
    assert Case("f(0)", (0,)).note == "aléatoire"
    with speaking("en"):
        assert Case("f(0)", (0,)).note == "random"


def _modules():
    import ccd.recording
    import ccd.sandbox
    import ccd.values

    package = [getattr(checks_package, name) for name in dir(checks_package)]
    return [m for m in package if isinstance(m, types.ModuleType)
            and m.__name__.startswith("ccd.checks")] + [ccd.values, ccd.sandbox, ccd.recording]


def _words(value) -> list[str]:
    """Every text a module-level value holds (strings, tuples, dicts, hints)."""
    if isinstance(value, str):
        return [value]
    if isinstance(value, (tuple, list, frozenset, set)):
        return [w for item in value for w in _words(item)]
    if isinstance(value, dict):
        return [w for pair in value.items() for w in _words(pair)]
    message = getattr(value, "message", None)
    return [message] if isinstance(message, str) else []


def test_no_module_holds_a_message_formed_at_import_time():
    """A sentence of the catalogue kept in a module constant would stay in the language of
    the import: every message is formed when it is shown (single words are identifiers)."""
    messages = {text for code in ("en", "fr") for text in catalogue(code).values()}
    prefixes = {text.split("{")[0] for text in messages if len(text.split("{")[0]) > 12}
    frozen = [(module.__name__, name) for module in _modules()
              for name, value in vars(module).items() if not name.startswith("__")
              for text in _words(value)
              if " " in text and (text in messages or any(text.startswith(p) for p in prefixes))]
    assert frozen == []


def test_the_catalogues_of_the_checks_hold_every_hint_of_the_package():
    """Each hint code a check can give is a key of the catalogue (no message in the code)."""
    english = catalogue("en")
    for section, codes in [
        ("checks.errors", checks_package.errors.ERROR_HINTS),
        ("checks.limits", checks_package.limits.HINTS),
    ]:
        assert all(f"{section}.{code}" in english for code in codes)
