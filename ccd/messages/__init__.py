"""The words the course shows a student, in the notebook's language.

Every sentence the package shows — a check's report, a scene's banner, readouts and
buttons, a replay's caption, a figure's title — is a message of the gettext catalogues in
``ccd/messages/locale/``: the English one is the source (each entry's context, *msgctxt*,
is the message's stable key, its *msgid* the English text), the French one translates
those English texts (a test holds that both have the same keys and fields). A message is
looked up by its key and filled in with :func:`say`, a message about a number of things
with :func:`counted`::

    say("checks.headline.passed", function="clock_inverse", total=12)
    counted("checks.headline.failed", 2, function="clock_inverse", failed=2, total=12)

The package reads the compiled catalogues (``.mo``) with the standard library's
:mod:`gettext`: the English one maps each key to its text, the French one is looked up
with ``pgettext(key, english)`` (``npgettext`` for a plural), so a French entry that
translates an older English text is not shown (the English is). The ``.po`` files, their
review and their compilation are the maintainers' (:mod:`ccd.messages.catalogues`).

A notebook says its language once, in its first code cell, with :func:`use_language`;
the choice is a :class:`contextvars.ContextVar`, whose value holds in the later cells of
the kernel, in the frame loop of the live scenes and in the guarded call's worker. English
is the default.

Examples
--------
>>> with speaking("fr"):
...     say("checks.case.random")
'aléatoire'
>>> say("checks.case.random")
'random'
"""

from __future__ import annotations

import gettext
import numbers
import string
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from functools import cache
from pathlib import Path

LANGUAGES = ("en", "fr")
"""The languages the course speaks: English (the default) and French."""
SECTIONS = ("checks", "values", "scenes", "student", "figures", "model", "course")
"""The parts of the package a key starts with: ``checks`` (reports, hints, case labels),
``values`` (reading what a function returned), ``scenes`` (banners, readouts, buttons,
hints), ``student`` (try_it, functions_from, the replay, the offline notice), ``figures``
(titles, labels, legends), ``model`` (the errors of the chain and the geometry),
``course`` (the teacher kit)."""
DEFAULT = "en"
DOMAIN = "ccd"
"""The gettext domain: ``locale/<language>/LC_MESSAGES/ccd.po`` (and its ``.mo``)."""
LOCALE = Path(__file__).with_name("locale")
"""Where the catalogues are, one folder a language, as gettext lays them out."""

_LANGUAGE: ContextVar[str] = ContextVar("ccd_language", default=DEFAULT)


def use_language(code: str) -> None:
    """Show every message of the course in the language `code` (``"en"`` or ``"fr"``).

    The first code cell of each notebook calls it: ``use_language("fr")`` in the French
    edition.

    Raises
    ------
    ValueError
        For a language the course does not speak.
    """
    _LANGUAGE.set(_known(code))


def language() -> str:
    """The language the messages are shown in now (``"en"`` or ``"fr"``)."""
    return _LANGUAGE.get()


@contextmanager
def speaking(code: str) -> Iterator[None]:
    """Show the messages in `code` inside the ``with`` block, then go back to the language
    before it (for the tests and the build: a notebook calls :func:`use_language`)."""
    token = _LANGUAGE.set(_known(code))
    try:
        yield
    finally:
        _LANGUAGE.reset(token)


def _known(code: str) -> str:
    if code not in LANGUAGES:
        raise ValueError(f"use_language expected one of {', '.join(map(repr, LANGUAGES))}; "
                         f"got {code!r}")
    return code


def say(key: str, /, **fields: object) -> str:
    """The message `key` in the current language, its ``{fields}`` filled in.

    Raises
    ------
    KeyError
        When no catalogue has `key` (a bug of the course, found by the tests).
    """
    return filled(template(key), fields)


def filled(text: str, fields: Mapping[str, object]) -> str:
    """`text` with its ``{fields}`` filled in, a real number written with the current
    language's decimal mark (French: a comma; a field given as text is left as it is).

    Examples
    --------
    >>> filled("θ = {theta:.3f}", {"theta": 1.5})
    'θ = 1.500'
    >>> with speaking("fr"):
    ...     filled("θ = {theta:.3f}, {name}", {"theta": 1.5, "name": "f(0.5)"})
    'θ = 1,500, f(0.5)'
    """
    return _Numbers(DECIMAL_MARKS[language()]).vformat(text, (), fields)


DECIMAL_MARKS = {"en": ".", "fr": ","}
"""The decimal mark of each language's prose (code keeps the point)."""


class _Numbers(string.Formatter):
    """Fills a message's fields, a real number with the language's decimal mark."""

    def __init__(self, mark: str) -> None:
        super().__init__()
        self.mark = mark

    def format_field(self, value: object, spec: str) -> str:
        text = super().format_field(value, spec)
        is_real = isinstance(value, numbers.Real) and not isinstance(value, numbers.Integral)
        return text.replace(".", self.mark) if is_real else text


def counted(key: str, number: int, /, **fields: object) -> str:
    """The plural message `key` for `number` things, in the form the language gives
    `number` (the catalogue's ``Plural-Forms``: English singular for 1, French for 0 and 1).

    Examples
    --------
    >>> counted("scenes.race.frames", 0, count=0)
    '0 frames'
    >>> with speaking("fr"):
    ...     counted("scenes.race.frames", 0, count=0)
    '0 image'
    """
    one, many = _english().forms[key]
    return filled(_translation(language()).npgettext(key, one, many, number), fields)


def template(key: str) -> str:
    """The message `key` in the current language, its ``{fields}`` left to fill."""
    return _translation(language()).pgettext(key, _english().gettext(key))


def known(key: str) -> bool:
    """True when `key` is a message of the course."""
    return key in _english().forms


def fields_of(template: str) -> frozenset[str]:
    """The names of the ``{fields}`` of a message.

    Examples
    --------
    >>> sorted(fields_of("{function} failed {failed} of {total} checks."))
    ['failed', 'function', 'total']
    """
    return frozenset(name.split(".")[0].split("[")[0]
                     for _, name, _, _ in string.Formatter().parse(template) if name)


def catalogue(code: str) -> Mapping[str, str]:
    """Every message of the language `code`, by key, as the package shows it (a plural
    message in its form for many things; an English text stands in for a missing or stale
    translation)."""
    if code not in LANGUAGES:
        raise ValueError(f"no catalogue for {code!r}: the course speaks {', '.join(LANGUAGES)}")
    translation = _translation(code)
    return {key: _many(translation, key, forms) for key, forms in _english().forms.items()}


def _many(translation: gettext.NullTranslations, key: str, forms: tuple[str, ...]) -> str:
    if len(forms) == 1:
        return translation.pgettext(key, forms[0])
    return translation.npgettext(key, forms[0], forms[1], 2)


def compiled(code: str, locale: Path = LOCALE) -> Path:
    """The compiled catalogue (``.mo``) of the language `code` in `locale`."""
    return locale / code / "LC_MESSAGES" / f"{DOMAIN}.mo"


class _Keys(gettext.GNUTranslations):
    """The English catalogue, compiled with the key as msgid: the text of each key.

    An unknown key raises :class:`KeyError` (gettext would give the key back)."""

    def _parse(self, fp) -> None:  # gettext's documented hook for a subclass
        super()._parse(fp)
        forms: dict[str, dict[int, str]] = {}
        for entry, text in self._catalog.items():  # msgid, or (msgid, form) for a plural
            key, form = entry if isinstance(entry, tuple) else (entry, 0)
            if key:  # "" is the header
                forms.setdefault(key, {})[form] = text
        self.forms = {key: tuple(by[n] for n in sorted(by)) for key, by in forms.items()}
        """Each key's English text: one form, or two (for 1, for many) for a plural."""
        self.add_fallback(_Unknown())


class _Unknown(gettext.NullTranslations):
    def gettext(self, message: str) -> str:
        raise KeyError(message)

    def ngettext(self, msgid1: str, msgid2: str, n: int) -> str:
        raise KeyError(msgid1)


@cache
def _english() -> _Keys:
    with compiled(DEFAULT).open("rb") as file:
        return _Keys(file)


@cache
def _translation(code: str) -> gettext.NullTranslations:
    """The translation of the English texts into `code` (none for English itself)."""
    if code == DEFAULT:
        return gettext.NullTranslations()
    with compiled(code).open("rb") as file:
        return gettext.GNUTranslations(file)
