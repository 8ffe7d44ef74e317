"""The French edition beside the English one: where each lives and what may differ.

Each source ``notebooks/NN_name.py`` has its French edition ``notebooks/fr/NN_name.py``,
cell for cell: the same cells in the same order and of the same kinds, Markdown in French,
and code cells that are the English code — only their comments and the strings shown to
the student (docstrings, printed labels) may differ. :func:`differences` says where a
French source departs from that; the build refuses it (so one fix cannot land in one
edition only), and the tests run it on every pair.

The prose cannot be compared, so each French Markdown cell records which English text it
translates: its jupytext header carries a stamp of the English cell,
``# %% [markdown] translates="<stamp>"`` (:func:`stamp`, the first characters of the
SHA-256 of the English cell's text). :func:`untranslated_prose` names the French cells
whose English has changed since (``build --check`` lists them); once a translator has
brought a cell up to date, :func:`restamped` (``python -m ccd messages stamp``) records the
English it now translates.
"""

from __future__ import annotations

import ast
import hashlib
import io
import re
import tokenize
from dataclasses import dataclass
from typing import TYPE_CHECKING

from .layout import LANGUAGES
from .markers import BEGIN_HIDDEN, BEGIN_SOLUTION, END_HIDDEN, END_SOLUTION, POINTS

if TYPE_CHECKING:
    import nbformat

_MARKERS = (BEGIN_SOLUTION, END_SOLUTION, BEGIN_HIDDEN, END_HIDDEN)
_NOTEBOOK_NAME = re.compile(r"^\w+\.ipynb$")
_FSTRING_TEXT = getattr(tokenize, "FSTRING_MIDDLE", None)
"""The token of an f-string's text from Python 3.12 on (before, an f-string is one STRING):
left out, wherever the translation puts it around the ``{expressions}``."""
_LANGUAGE_CALL = re.compile(r"""^use_language\((["'])(\w+)\1\)""", re.MULTILINE)
TRANSLATES = "translates"
"""The metadata of a French Markdown cell that stamps the English cell it translates."""
_MARKDOWN_HEADER = re.compile(r'^# %% \[markdown\](?: translates="[0-9a-f]*")?(.*)$')


@dataclass(frozen=True)
class Token:
    """A token of a code cell, as the comparison sees it: its kind and its text."""

    kind: str
    text: str


def differences(english: nbformat.NotebookNode, other: nbformat.NotebookNode,
                language: str) -> list[str]:
    """Where the edition `other` (in `language`) departs from the `english` notebook.

    Returns
    -------
    list of str
        One line a difference, naming the cell (1 for the first): a cell of another kind,
        a missing or extra cell, nbgrader markers moved, code that is not the English
        code, a first code cell that does not choose `language`. Empty when they match.
    """
    if len(english.cells) != len(other.cells):
        return [f"{len(other.cells)} cells where the English has {len(english.cells)}: "
                "translate cell for cell"]
    found = []
    for number, (mine, theirs) in enumerate(zip(english.cells, other.cells, strict=True), start=1):
        found += [f"cell {number}: {problem}" for problem in _cell_differences(mine, theirs)]
    found += _language_choice(other, language)
    return found


def _cell_differences(english, other) -> list[str]:
    if english.cell_type != other.cell_type:
        return [f"a {other.cell_type} cell where the English has a {english.cell_type} cell"]
    if _markers(english.source) != _markers(other.source):
        return ["its nbgrader markers (### BEGIN SOLUTION …) differ from the English cell's"]
    if english.cell_type != "code":
        return []
    mine, theirs = code_tokens(english.source), code_tokens(other.source)
    if mine == theirs:
        return []
    return [_first_difference(mine, theirs)]


def _markers(source: str) -> list[str]:
    return [marker for line in source.splitlines() for marker in _MARKERS if marker in line]


def code_tokens(source: str) -> list[Token]:
    """The tokens of a code cell that both editions must share: every token but comments
    and line breaks inside brackets; a string only when it names a notebook file or a
    function of the course's contract (the text of any other string may be translated).

    Examples
    --------
    >>> [t.text for t in code_tokens('print("n =", n)  # the length')]
    ['print', '(', '<string>', ',', 'n', ')', '', '']
    >>> code_tokens('f("compute_angle_2d")')[2].text
    '"compute_angle_2d"'
    """
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(source).readline))
    except (tokenize.TokenError, IndentationError, SyntaxError):
        return [Token("SOURCE", source)]  # not Python (a magic?): then the whole text
    kept = []
    for token in tokens:
        if token.type in (tokenize.COMMENT, tokenize.NL, _FSTRING_TEXT):
            continue
        kept.append(Token(tokenize.tok_name[token.type], _shared_text(token)))
    return kept


def _shared_text(token: tokenize.TokenInfo) -> str:
    """What of a token both editions share: a string's text only when it names code."""
    if token.type != tokenize.STRING:
        return token.string
    value = _value(token.string)
    if value in LANGUAGES:
        return "<language>"  # use_language("en") / ("fr"): checked by _language_choice
    return token.string if value in POINTS or _NOTEBOOK_NAME.match(value) else "<string>"


def _value(literal: str) -> str:
    """The text of a string literal ('' for an f-string: its text is translatable)."""
    try:
        value = ast.literal_eval(literal)
    except (ValueError, SyntaxError):
        return ""
    return value if isinstance(value, str) else ""


def _first_difference(english: list[Token], other: list[Token]) -> str:
    for mine, theirs in zip(english, other, strict=False):  # the shorter one ends it
        if mine != theirs:
            return (f"its code differs from the English cell's: {theirs.text!r} where the "
                    f"English has {mine.text!r} (only comments and the text of strings may "
                    "be translated)")
    return "its code differs from the English cell's: it is longer or shorter"


def _language_choice(notebook: nbformat.NotebookNode, language: str) -> list[str]:
    code = [cell.source for cell in notebook.cells if cell.cell_type == "code"]
    chosen = _LANGUAGE_CALL.search(code[0]) if code else None
    if chosen is None or chosen.group(2) != language:
        return [f'the first code cell must choose the language: use_language("{language}")']
    return []


def stamp(english_text: str) -> str:
    """The stamp of an English cell's text: the first 12 hex digits of its SHA-256 (its
    lines' trailing spaces left out).

    Examples
    --------
    >>> stamp("# The clock") == stamp("# The clock  ")
    True
    >>> stamp("# The clock") == stamp("# The watch")
    False
    """
    text = "\n".join(line.rstrip() for line in english_text.strip().splitlines())
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:12]


def untranslated_prose(english: nbformat.NotebookNode,
                       other: nbformat.NotebookNode) -> list[tuple[int, str]]:
    """The Markdown cells of `other` (an edition of `english`, cell for cell) whose stamp
    is not that of their English cell: their number (1 for the first) and why."""
    found = []
    for number, (mine, theirs) in enumerate(zip(english.cells, other.cells, strict=True), start=1):
        if mine.cell_type != "markdown":
            continue
        recorded = theirs.metadata.get(TRANSLATES)
        if recorded is None:
            found.append((number, f"it records no English cell (no {TRANSLATES}=)"))
        elif recorded != stamp(mine.source):
            found.append((number, "its English changed since it was translated"))
    return found


def restamped(english: nbformat.NotebookNode, source_text: str,
              cells: set[int] | None = None) -> str:
    """The text of a French jupytext source (`source_text`) with the header of each of its
    Markdown cells (those numbered in `cells`, all without it) stamped with the English
    cell it translates. The rest of the text is left as it is.

    Raises
    ------
    ValueError
        When the source's cells do not line up with the English ones.
    """
    lines = source_text.splitlines(keepends=True)
    headers = [index for index, line in enumerate(lines) if line.startswith("# %%")]
    if len(headers) != len(english.cells):
        raise ValueError(f"{len(headers)} cells where the English has {len(english.cells)}: "
                         "translate cell for cell before stamping")
    for number, (index, cell) in enumerate(zip(headers, english.cells, strict=True), start=1):
        header = _MARKDOWN_HEADER.match(lines[index].rstrip("\n"))
        if cell.cell_type != "markdown" or header is None or (cells and number not in cells):
            continue
        lines[index] = f'# %% [markdown] {TRANSLATES}="{stamp(cell.source)}"{header.group(1)}\n'
    return "".join(lines)
