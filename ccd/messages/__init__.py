"""The words the course shows a student, in the notebook's language.

Every sentence the package shows — a check's report, a scene's banner, readouts and
buttons, a replay's caption, a figure's title — is a message of a *catalogue*: one per
language (:mod:`ccd.messages.en`, :mod:`ccd.messages.fr`), both with the same keys
(a test holds it). A message is looked up by its key and filled in with
:func:`say`::

    say("checks.headline.failed", function="clock_inverse", failed=2, total=12)

A notebook says its language once, in its first code cell, with :func:`use_language`:
a kernel runs one notebook, so what the notebook chose holds for everything the package
shows in it. English is the default.

Examples
--------
>>> with speaking("fr"):
...     say("checks.case.random")
'aléatoire'
>>> say("checks.case.random")
'random'
"""

from __future__ import annotations

import string
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from functools import cache
from importlib import import_module

LANGUAGES = ("en", "fr")
"""The languages the course speaks: English (the default) and French."""
SECTIONS = ("checks", "values", "scenes", "student", "figures", "model", "course")
"""The modules of a catalogue, one per part of the package: ``checks`` (reports, hints,
case labels), ``values`` (reading what a function returned), ``scenes`` (banners,
readouts, buttons, hints), ``student`` (try_it, functions_from, the replay, the offline
notice), ``figures`` (titles, labels, legends), ``model`` (the errors of the chain and the
geometry), ``course`` (the teacher kit)."""
DEFAULT = "en"


class _Setting:
    """The language the notebook chose (one kernel runs one notebook)."""

    code = DEFAULT


_SETTING = _Setting()


def use_language(code: str) -> None:
    """Show every message of the course in the language `code` (``"en"`` or ``"fr"``).

    The first code cell of each notebook calls it: ``use_language("fr")`` in the French
    edition.

    Raises
    ------
    ValueError
        For a language the course does not speak.
    """
    if code not in LANGUAGES:
        raise ValueError(f"use_language expected one of {', '.join(map(repr, LANGUAGES))}; "
                         f"got {code!r}")
    _SETTING.code = code


def language() -> str:
    """The language the messages are shown in now (``"en"`` or ``"fr"``)."""
    return _SETTING.code


@contextmanager
def speaking(code: str) -> Iterator[None]:
    """Show the messages in `code` inside the ``with`` block, then go back to the language
    before it (for the tests and the build: a notebook calls :func:`use_language`)."""
    before = language()
    use_language(code)
    try:
        yield
    finally:
        _SETTING.code = before


@cache
def catalogue(code: str) -> Mapping[str, str]:
    """Every message of the language `code`, by key."""
    if code not in LANGUAGES:
        raise ValueError(f"no catalogue for {code!r}: the course speaks {', '.join(LANGUAGES)}")
    return merged(*(import_module(f"{__name__}.{code}.{section}") for section in SECTIONS))


def say(key: str, /, **fields: object) -> str:
    """The message `key` in the current language, its ``{fields}`` filled in.

    Raises
    ------
    KeyError
        When no catalogue has `key` (a bug of the course, found by the tests).
    """
    return template(key).format(**fields)


def counted(key: str, number: int, /, **fields: object) -> str:
    """The message `key` for `number` things: its ``_one`` form where the language says
    `number` is singular (English: 1; French: 0 and 1).

    Examples
    --------
    >>> counted("scenes.race.frames", 0, count=0)
    '0 frames'
    >>> with speaking("fr"):
    ...     counted("scenes.race.frames", 0, count=0)
    '0 image'
    """
    singular = abs(number) < 2 if language() == "fr" else number == 1
    return say(f"{key}_one" if singular else key, **fields)


def template(key: str) -> str:
    """The message `key` in the current language, its ``{fields}`` left to fill."""
    found = catalogue(language()).get(key)
    if found is None:  # never a crash in front of a student: English stands in
        found = catalogue(DEFAULT)[key]
    return found


def fields_of(template: str) -> frozenset[str]:
    """The names of the ``{fields}`` of a message.

    Examples
    --------
    >>> sorted(fields_of("{function} failed {failed} of {total} checks."))
    ['failed', 'function', 'total']
    """
    return frozenset(name.split(".")[0].split("[")[0]
                     for _, name, _, _ in string.Formatter().parse(template) if name)


def merged(*sections: object) -> dict[str, str]:
    """One catalogue from the ``MESSAGES`` of its section modules (a key given twice, or a
    key outside its section's prefix, is a bug)."""
    messages: dict[str, str] = {}
    for section in sections:
        prefix = section.__name__.rsplit(".", 1)[1] + "."
        for key, text in section.MESSAGES.items():
            if not key.startswith(prefix) or key in messages:
                raise KeyError(f"{section.__name__}: the key {key!r} is outside {prefix}* "
                               "or given twice")
            messages[key] = text
    return messages
