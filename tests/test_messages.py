"""The catalogues of messages: the same keys and fields in every language, a French entry
flagged until reviewed when its English changes, the compiled catalogues up to date, and
the language as a per-context setting."""

from __future__ import annotations

import gettext
import io
import shutil
import threading

import nbformat
import pytest
from nbclient import NotebookClient
from nbformat.v4 import new_code_cell, new_notebook

from ccd.course.typography import french_typography_problems
from ccd.messages import (
    LANGUAGES,
    LOCALE,
    catalogue,
    counted,
    fields_of,
    language,
    say,
    speaking,
    use_language,
)
from ccd.messages import catalogues as po
from ccd.sandbox import call_student

ENGLISH = po.by_key(po.english())


def translation(code):
    return po.by_key(po.read(po.translation_path(code)))


@pytest.mark.parametrize("code", po.TRANSLATIONS)
def test_every_message_exists_in_every_language(code):
    english, other = set(ENGLISH), set(translation(code))
    assert sorted(english - other) == [], f"only in English, not in {code}"
    assert sorted(other - english) == [], f"only in {code}, not in English"


@pytest.mark.parametrize("code", po.TRANSLATIONS)
def test_a_message_has_the_same_fields_in_every_language(code):
    differ = {key: (text, fields_of(po.forms(ENGLISH[key])[-1]))
              for key, message in translation(code).items()
              for text in po.translated_forms(message) if key in ENGLISH
              and fields_of(text) != fields_of(po.forms(ENGLISH[key])[-1])}
    assert differ == {}


def test_the_forms_of_an_english_plural_have_the_same_fields():
    plural = {key: message for key, message in ENGLISH.items() if len(po.forms(message)) > 1}
    assert "checks.headline.failed" in plural
    assert [key for key, message in plural.items()
            if len({fields_of(text) for text in po.forms(message)}) > 1] == []


@pytest.mark.parametrize("code", LANGUAGES)
def test_no_message_is_empty_or_padded(code):
    bad = [key for key, text in catalogue(code).items() if not text.strip()
           or text != text.strip() and not text.endswith("\n")]
    assert bad == []


def test_a_french_message_is_french():
    untranslated = [key for key, text in catalogue("fr").items()
                    if text == catalogue("en")[key] and any(c.isalpha() for c in text)]
    allowed = {key for key in untranslated if key in FRENCH_AS_IN_ENGLISH}
    assert sorted(set(untranslated) - allowed) == []


FRENCH_AS_IN_ENGLISH = {
    # words that French writes as English does (kept here so that a message left in
    # English by mistake still fails the test above)
    "course.kit.autograde",  # nbgrader's command, named as it is
    "scenes.chain.button_pause",  # the same word in French
}


def test_every_french_message_follows_french_typography():
    problems = [f"{key}: {problem}" for key, text in catalogue("fr").items()
                for problem in french_typography_problems(text, markdown=False)]
    assert problems == []
    assert french_typography_problems("Essayez : 0.5", markdown=False)  # it can fail


def test_every_key_starts_with_a_section():
    assert po.misplaced_keys() == []
    assert ENGLISH  # the catalogue was read: the test above can fail


def test_nothing_is_left_to_review_and_the_compiled_catalogues_are_up_to_date():
    assert po.needing_review() == []
    assert po.stale_compiled() == []


# ---------------------------------------------------------------------- the plurals
@pytest.mark.parametrize(("code", "number", "expected"), [
    ("en", 0, "0 frames"), ("en", 1, "1 frame"), ("en", 2, "2 frames"),
    ("fr", 0, "0 image"), ("fr", 1, "1 image"), ("fr", 2, "2 images"),
])
def test_a_count_takes_the_form_of_its_language(code, number, expected):
    with speaking(code):
        assert counted("scenes.race.frames", number, count=number) == expected


def test_the_french_plural_rule_is_the_catalogues():
    assert po.read(po.translation_path("fr")).plural_forms == "nplurals=2; plural=(n > 1);"


# ---------------------------------------------------------------------- the review
@pytest.fixture
def locale(tmp_path):
    """A copy of the catalogues, in a clone's layout (``ccd/messages/locale``)."""
    copy = tmp_path / "ccd" / "messages" / "locale"
    shutil.copytree(LOCALE, copy)
    return copy


def reword(locale, key, text):
    """Change the English text of `key` in the template of `locale`."""
    template = po.english(locale)
    message = po.by_key(template)[key]
    template.delete(message.id, key)
    template.add(text, "", context=key, flags=message.flags)
    po.write(po.template_path(locale), template)


def test_an_english_rewording_flags_its_translation_until_it_is_confirmed(locale):
    key = "checks.case.random"
    reword(locale, key, "picked at random")
    assert [line for line in po.needing_review(locale) if key in line] == [
        f"ccd/messages/locale/fr/LC_MESSAGES/ccd.po: {key}: the English changed since it was "
        "translated: run `python -m ccd messages update`, then review it"]
    assert po.update(locale) == [f"fr: {key}: the English changed, marked fuzzy"]
    entry = po.by_key(po.read(po.translation_path("fr", locale)))[key]
    assert entry.fuzzy and entry.id == "picked at random" and entry.previous_id == ["random"]
    assert entry.string == "aléatoire"  # the old translation kept, for the translator
    assert "#| msgid \"random\"" in po.translation_path("fr", locale).read_text()
    assert [line for line in po.needing_review(locale) if key in line] == [
        f"ccd/messages/locale/fr/LC_MESSAGES/ccd.po: {key}: fuzzy (the English changed): "
        f"review it, then `python -m ccd messages confirm fr {key}`"]
    assert po.update(locale) == []  # a second update changes nothing
    po.confirm("fr", [key], locale)
    assert po.needing_review(locale) == []


def test_a_long_previous_msgid_survives_a_review_of_another_entry(locale):
    key = "checks.call.internal_error"
    before = po.forms(ENGLISH[key])[0]
    reword(locale, key, before.replace("please tell", "tell"))
    po.update(locale)
    po.confirm("fr", ["checks.case.random"], locale)  # reads and writes the whole .po
    entry = po.by_key(po.read(po.translation_path("fr", locale)))[key]
    assert entry.previous_id == [before] and entry.user_comments == []
    text = po.translation_path("fr", locale).read_text()
    po.write(po.translation_path("fr", locale), po.read(po.translation_path("fr", locale)))
    assert po.translation_path("fr", locale).read_text() == text


def test_a_new_english_message_is_listed_untranslated_and_a_gone_one_is_dropped(locale):
    template = po.english(locale)
    template.add("A new sentence.", "", context="checks.case.new")
    gone = po.by_key(template)["checks.case.random"]
    template.delete(gone.id, "checks.case.random")
    po.write(po.template_path(locale), template)
    assert sorted(po.update(locale)) == ["fr: checks.case.new: new, to translate",
                                         "fr: checks.case.random: dropped (no longer in the "
                                         "English)"]
    assert [line.split(": ", 1)[1] for line in po.needing_review(locale)] == [
        "checks.case.new: not translated"]


def test_a_translation_with_other_fields_is_listed(locale):
    path = po.translation_path("fr", locale)
    path.write_text(path.read_text().replace("{function} a réussi les {total}",
                                             "{fonction} a réussi les {total}"))
    assert [line.split(": ", 1)[1] for line in po.needing_review(locale)] == [
        "checks.headline.passed: its {fields} differ from the English"]


def test_a_compiled_catalogue_older_than_its_po_is_stale(locale):
    path = po.translation_path("fr", locale)
    path.write_text(path.read_text().replace('"aléatoire"', '"au hasard"'))
    assert po.stale_compiled(locale) == [
        "ccd/messages/locale/fr/LC_MESSAGES/ccd.mo: stale (its catalogue changed): run "
        "`python -m ccd messages compile`"]
    assert po.compile_all(locale) == [po.compiled("fr", locale)]
    assert po.stale_compiled(locale) == []


def test_a_fuzzy_translation_is_not_shown(locale):
    reword(locale, "checks.case.random", "picked at random")
    po.update(locale)
    french = gettext.GNUTranslations(io.BytesIO(po.compiled_bytes("fr", locale)))
    assert french.pgettext("checks.case.random", "picked at random") == "picked at random"
    assert french.pgettext("checks.render.expected", "expected:") == "attendu\u202f:"  # others are


# ---------------------------------------------------------------------- the language
def test_the_language_is_switched_and_restored():
    assert language() == "en"
    with speaking("fr"):
        assert say("checks.case.random") == "aléatoire"
        with speaking("en"):
            assert say("checks.case.random") == "random"
        assert language() == "fr"
    assert language() == "en"


def test_an_unknown_language_is_refused_with_the_choices():
    with pytest.raises(ValueError, match=r"expected one of 'en', 'fr'; got 'de'"):
        use_language("de")
    assert language() == "en"


def test_an_unknown_key_is_a_bug_of_the_course():
    with pytest.raises(KeyError):
        say("checks.no_such_message")
    with speaking("fr"), pytest.raises(KeyError):
        say("checks.no_such_message")


def test_the_language_is_a_setting_of_the_context_not_of_the_process():
    seen = []
    with speaking("fr"):
        other = threading.Thread(target=lambda: seen.append(language()))
        other.start()
        other.join()
    assert seen == ["en"]


def test_the_guarded_call_speaks_the_callers_language():
    with speaking("fr"):
        assert call_student(lambda: say("checks.case.random")).value == "aléatoire"
    assert call_student(lambda: say("checks.case.random")).value == "random"


def test_the_notebooks_choice_holds_in_its_later_cells_tasks_and_guarded_calls():
    """ipykernel runs each cell from its shell loop: a ContextVar set in the first cell is
    still set in the next ones, in a task of the kernel's loop and in the guarded call."""
    cells = ['from ccd import use_language\nuse_language("fr")',
             "from ccd.messages import language\nprint(language())",
             "import asyncio\nasync def later():\n    return language()\n"
             "print(await asyncio.get_running_loop().create_task(later()))",
             "from ccd.sandbox import call_student\nprint(call_student(language).value)"]
    notebook = new_notebook(cells=[new_code_cell(cell) for cell in cells])
    NotebookClient(notebook, timeout=60, kernel_name="python3").execute()
    printed = [output.text.strip() for cell in notebook.cells[1:] for output in cell.outputs]
    assert printed == ["fr", "fr", "fr"]
    assert isinstance(notebook, nbformat.NotebookNode)
