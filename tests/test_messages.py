"""The catalogues of messages: the same keys and fields in every language, and the switch."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from ccd import messages
from ccd.messages import LANGUAGES, catalogue, fields_of, language, say, speaking, use_language


@pytest.mark.parametrize("code", LANGUAGES[1:])
def test_every_message_exists_in_every_language(code):
    english, other = set(catalogue("en")), set(catalogue(code))
    assert sorted(english - other) == [], f"only in English, not in {code}"
    assert sorted(other - english) == [], f"only in {code}, not in English"


@pytest.mark.parametrize("code", LANGUAGES[1:])
def test_a_message_has_the_same_fields_in_every_language(code):
    english, other = catalogue("en"), catalogue(code)
    differ = {key: (sorted(fields_of(english[key])), sorted(fields_of(other[key])))
              for key in english.keys() & other.keys()
              if fields_of(english[key]) != fields_of(other[key])}
    assert differ == {}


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


def test_a_key_outside_its_section_is_refused():
    section = SimpleNamespace(__name__="ccd.messages.en.scenes", MESSAGES={"checks.stray": "x"})
    with pytest.raises(KeyError, match=r"outside scenes\."):
        messages.merged(section)
