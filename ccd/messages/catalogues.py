"""The gettext catalogues of the course, for its maintainers and translators (needs Babel).

``locale/ccd.pot`` holds the English, the source of every message: each entry's context
(msgctxt) is the message's stable key, its msgid the English text (with its ``{fields}``),
and a message about a number of things has a msgid_plural. ``locale/fr/LC_MESSAGES/ccd.po``
translates it: each French entry keeps the English msgid it translates. When an English
text changes, :func:`update` gives the French entry the new msgid, keeps the old one as its
previous msgid (``#| msgid``) and marks it *fuzzy*: the translation needs a review, and
:func:`needing_review` (``python -m ccd build --check``) lists it until a translator
confirms it (:func:`confirm`, or Poedit's and Weblate's own "needs work" toggle).

The package reads compiled catalogues (:func:`compile_all`): ``en/LC_MESSAGES/ccd.mo``
maps each key to its English text, ``fr/LC_MESSAGES/ccd.mo`` is the French ``.po`` as
gettext compiles it (a fuzzy entry is left out, so the English stands in for it).
"""

from __future__ import annotations

import io
from collections.abc import Iterable
from pathlib import Path

from babel.messages.catalog import Catalog, Message
from babel.messages.mofile import write_mo
from babel.messages.pofile import denormalize, normalize, read_po, write_po

from . import DEFAULT, DOMAIN, LANGUAGES, LOCALE, SECTIONS, compiled, fields_of

TEMPLATE = f"{DOMAIN}.pot"
TRANSLATIONS = tuple(code for code in LANGUAGES if code != DEFAULT)
"""The languages translated from the English."""
FUZZY = "fuzzy"
WIDTH = 100
"""The width the ``.po`` files are wrapped at."""


def template_path(locale: Path = LOCALE) -> Path:
    """The English source of the messages, ``locale/ccd.pot``."""
    return locale / TEMPLATE


def translation_path(code: str, locale: Path = LOCALE) -> Path:
    """The catalogue translating the English into `code`, ``locale/<code>/LC_MESSAGES/ccd.po``."""
    return locale / code / "LC_MESSAGES" / f"{DOMAIN}.po"


def read(path: Path) -> Catalog:
    """The catalogue of the ``.po`` (or ``.pot``) file `path`, the previous msgid of each
    entry (``#| msgid``) read back into its ``previous_id``."""
    with path.open("rb") as file:
        catalog = read_po(file, abort_invalid=True)
    for message in catalog:
        _previous_read(message)
    return catalog


def _previous_read(message: Message) -> None:
    """Babel reads ``#| msgid …`` lines as comments (``| msgid …``): make them the
    entry's previous msgid (and msgid_plural) again."""
    parts: list[list[str]] = []
    kept = []
    for comment in message.user_comments:
        if comment.startswith(("| msgid ", "| msgid_plural ")):
            parts.append([comment.split(" ", 2)[2]])
        elif comment.startswith('| "') and parts:
            parts[-1].append(comment[2:])
        else:
            kept.append(comment)
    if parts:
        message.previous_id = [denormalize("\n".join(part)) for part in parts]
        message.user_comments = kept


def write(path: Path, catalog: Catalog) -> None:
    """Write `catalog` to `path` as a ``.po`` file, in the order of its entries, the
    previous msgid of each fuzzy entry kept (``#| msgid``)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    buffer = io.BytesIO()
    write_po(buffer, catalog, width=WIDTH, ignore_obsolete=True)
    text = buffer.getvalue().decode("utf-8")
    for message in catalog:
        if message.previous_id and message.context:
            entry = f'msgctxt "{message.context}"\n'
            text = text.replace(entry, _previous_lines(message) + entry, 1)
    path.write_text(text, encoding="utf-8")


def _previous_lines(message: Message) -> str:
    """The ``#| msgid`` lines of an entry, as gettext's msgmerge writes them (Babel wraps a
    long previous msgid into lines that are no longer PO strings)."""
    lines = []
    for word, text in zip(("msgid", "msgid_plural"), message.previous_id, strict=False):
        first, *rest = normalize(text, width=WIDTH).splitlines()
        lines += [f"#| {word} {first}\n"] + [f"#| {line}\n" for line in rest]
    return "".join(lines)


def english(locale: Path = LOCALE) -> Catalog:
    """The English source, ``locale/ccd.pot``."""
    return read(template_path(locale))


def key_of(message: Message) -> str:
    """The stable key of an entry: its context."""
    return message.context or ""


def by_key(catalog: Catalog) -> dict[str, Message]:
    """The entries of `catalog` (its header left out), by key."""
    return {key_of(message): message for message in catalog if message.id}


def forms(message: Message) -> tuple[str, ...]:
    """The texts of an entry's msgid: one, or (for one, for many) for a plural."""
    return tuple(message.id) if isinstance(message.id, (list, tuple)) else (message.id,)


def translated_forms(message: Message) -> tuple[str, ...]:
    """The texts of an entry's msgstr, one per plural form."""
    return tuple(message.string) if isinstance(message.string, (list, tuple)) \
        else (message.string,)


# ---------------------------------------------------------------------- review
def update(locale: Path = LOCALE) -> list[str]:
    """Bring every translation in line with the English: a new key is added untranslated,
    a key gone is dropped, and an entry whose English changed takes the new English msgid,
    keeps the old one as its previous msgid and is marked fuzzy. Returns what changed, one
    line an entry.

    The entries are matched by key (their context), never by resemblance: Babel's own
    :meth:`Catalog.update` would pair a reworded msgid with the closest-looking text of
    the whole catalogue, which may be another key's.
    """
    source = english(locale)
    changes = []
    for code in TRANSLATIONS:
        path = translation_path(code, locale)
        old = by_key(read(path))
        catalog = _empty_like(read(path))
        for message in source:
            if message.id:
                changes += _merged(catalog, message, old.pop(key_of(message), None), code)
        changes += [f"{code}: {key}: dropped (no longer in the English)" for key in old]
        write(path, catalog)
    return changes


def _empty_like(catalog: Catalog) -> Catalog:
    """A catalogue with the header of `catalog` and no entry."""
    fresh = Catalog(locale=catalog.locale, domain=DOMAIN, fuzzy=False)
    fresh.mime_headers = catalog.mime_headers
    fresh.header_comment = catalog.header_comment
    return fresh


def _merged(catalog: Catalog, source: Message, old: Message | None, code: str) -> list[str]:
    """Add to `catalog` the translation of the English entry `source` (`old`: the entry
    that translated it so far); say what changed."""
    key = key_of(source)
    if old is None:
        catalog.add(source.id, _blank(source, catalog), context=key,
                    auto_comments=source.auto_comments)
        return [f"{code}: {key}: new, to translate"]
    flags, previous = set(old.flags), list(old.previous_id)
    if forms(old) != forms(source):
        flags.add(FUZZY)
        previous = previous or list(forms(old))
    plural = len(forms(source)) > 1
    string = old.string if isinstance(old.string, (list, tuple)) == plural \
        else _blank(source, catalog)
    catalog.add(source.id, string, context=key, flags=flags, previous_id=previous,
                auto_comments=source.auto_comments, user_comments=old.user_comments)
    return [f"{code}: {key}: the English changed, marked fuzzy"] if previous and \
        not old.previous_id else []


def _blank(source: Message, catalog: Catalog) -> str | tuple[str, ...]:
    """An untranslated msgstr for `source`: one form a plural form of `catalog`'s language."""
    return ("",) * catalog.num_plurals if len(forms(source)) > 1 else ""


def confirm(code: str, keys: Iterable[str], locale: Path = LOCALE) -> list[str]:
    """Mark the translations of `keys` into `code` as reviewed: their fuzzy flag and their
    previous msgid are removed. Returns the keys confirmed.

    Raises
    ------
    KeyError
        For a key the catalogue does not have, or whose entry is not translated.
    """
    path = translation_path(code, locale)
    catalog = read(path)
    entries = by_key(catalog)
    for key in keys:
        if key not in entries or not all(translated_forms(entries[key])):
            raise KeyError(f"{code}: {key} is not a translated entry: translate it first")
        entries[key].flags.discard(FUZZY)
        entries[key].previous_id = []
    write(path, catalog)
    return list(keys)


def fuzzy_keys(code: str, locale: Path = LOCALE) -> list[str]:
    """The keys of the entries of `code` marked fuzzy."""
    return [key for key, message in by_key(read(translation_path(code, locale))).items()
            if message.fuzzy]


def needing_review(locale: Path = LOCALE) -> list[str]:
    """Every translated entry that does not translate today's English, one line each:
    fuzzy, untranslated, missing, translating another English text (``messages update``
    not run), or with other ``{fields}`` than the English. Empty when all is reviewed."""
    source = by_key(english(locale))
    found = []
    for code in TRANSLATIONS:
        name = _shown(translation_path(code, locale), locale)
        entries = by_key(read(translation_path(code, locale)))
        found += [f"{name}: {key}: {problem}" for key, message in source.items()
                  if (problem := _problem(message, entries.get(key), code))]
    return found


def _problem(source: Message, entry: Message | None, code: str) -> str:
    if entry is None or forms(entry) != forms(source):
        return ("the English changed since it was translated: run `python -m ccd messages "
                "update`, then review it")
    if entry.fuzzy:
        return (f"fuzzy (the English changed): review it, then `python -m ccd messages "
                f"confirm {code} {key_of(source)}`")
    if not all(translated_forms(entry)):
        return "not translated"
    if any(fields_of(text) != fields_of(forms(source)[-1]) for text in translated_forms(entry)):
        return "its {fields} differ from the English"
    return ""


def misplaced_keys(locale: Path = LOCALE) -> list[str]:
    """The English keys that start with no section of :data:`ccd.messages.SECTIONS`."""
    return [key for key in by_key(english(locale)) if key.split(".")[0] not in SECTIONS]


# ---------------------------------------------------------------------- compiling
def compiled_bytes(code: str, locale: Path = LOCALE) -> bytes:
    """The ``.mo`` the package reads for `code`: for English, each key mapped to its
    text; for a translation, its ``.po`` as gettext compiles it (fuzzy entries left out)."""
    if code == DEFAULT:
        catalog = _keyed(english(locale))
    else:
        catalog = read(translation_path(code, locale))
        for message in [m for m in catalog if m.id and not all(translated_forms(m))]:
            catalog.delete(message.id, message.context)  # an empty msgstr would be shown
    buffer = io.BytesIO()
    write_mo(buffer, catalog)
    return buffer.getvalue()


def _keyed(source: Catalog) -> Catalog:
    """The English with each key as msgid and the English text as msgstr."""
    keyed = Catalog(locale=DEFAULT, domain=DOMAIN, project=source.project,
                    version=source.version, creation_date=source.creation_date,
                    revision_date=source.revision_date, fuzzy=False)
    for message in source:
        if message.id:
            text = forms(message)
            keyed.add((key_of(message),) * 2 if len(text) > 1 else key_of(message),
                      text if len(text) > 1 else text[0])
    return keyed


def compile_all(locale: Path = LOCALE) -> list[Path]:
    """Write the ``.mo`` of every language whose compiled catalogue is out of date; return
    the files written."""
    written = []
    for code in LANGUAGES:
        path, made = compiled(code, locale), compiled_bytes(code, locale)
        if not path.exists() or path.read_bytes() != made:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(made)
            written.append(path)
    return written


def stale_compiled(locale: Path = LOCALE) -> list[str]:
    """The compiled catalogues that are missing or older than their ``.po``, one line each."""
    return [f"{_shown(compiled(code, locale), locale)}: stale (its catalogue "
            "changed): run `python -m ccd messages compile`" for code in LANGUAGES
            if not compiled(code, locale).exists()
            or compiled(code, locale).read_bytes() != compiled_bytes(code, locale)]


def _shown(path: Path, locale: Path) -> str:
    """`path` as the maintainers see it: from the repository's root (``ccd/messages/…``)."""
    return str(path.relative_to(locale.parents[2]))
