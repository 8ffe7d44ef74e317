"""French typography, as a French student reads it: what a French sentence of the course
gets wrong.

French puts a no-break space (narrow, U+202F, or plain, U+00A0) before « : ; ! ? » and
inside « », and writes decimal numbers with a comma (0,5; coordinates then take « ; »:
(0,5 ; 0,1)). Code, mathematics and format fields keep their own notation, so they are left
out before the prose is read: Markdown code (fenced or inline), ``$…$`` and ``$$…$$``,
HTML comments and tags, addresses, and a message's ``{fields}``.

The same function reads a Markdown cell of a French notebook and a message of the French
catalogue (``markdown=False``: a message has no Markdown, but may quote code in backticks).

Examples
--------
>>> french_typography_problems("Essayez : θ = 0.5.")
["no no-break space before ':' in 'Essayez : θ'", "a decimal point in prose: '0.5'"]
>>> french_typography_problems("Essayez\\u202f: $\\\\theta = 0.5$, `x = 0.5`.")
[]
"""

from __future__ import annotations

import re

NO_BREAK = "\u202f\u00a0"
"""The spaces French typography puts before « : ; ! ? » and inside « »."""

PROTECTED = re.compile(
    r"```.*?```"                # a fenced code block
    r"|`[^`\n]*`"               # inline code
    r"|\$\$.*?\$\$"             # display mathematics
    r"|\$[^$\n]*\$"             # inline mathematics
    r"|<!--.*?-->"              # an HTML comment (nbgrader's hidden markers)
    r"|<[^<>\n]*>"              # an HTML tag (<details>, <summary>)
    r"|https?://\S+"            # an address
    r"|\{[^{}\n]*\}",           # a message's format field
    re.DOTALL)
"""What is not French prose: code, mathematics, markup, addresses, format fields."""

HIGH_PUNCTUATION = re.compile(r"(?<=\S)(\s?)([:;!?])(?![\w/])")
"""« : ; ! ? » after a word (so not "a:b" in a path, nor "12:00")."""

MASK = "…"
"""What stands for each character of code or mathematics in :func:`prose` (not a space, not
a letter: the prose around it is read as if a word stood there)."""

TABLE_RULE = re.compile(r"^\s*\|?[\s:|-]+\|[\s:|-]*$", re.MULTILINE)
"""The rule under a Markdown table's header, ``|---|:---:|``."""

NUMBERING = re.compile(r"(?:§|[Ee]xercices?\s|[Qq]uestions?\s|[Ff]igures?\s|[Ss]ection\s)"
                       r"[\d.\s,età]*$")
"""What may stand before « 1.2 » when it is a number of a section, not a decimal number."""

DECIMAL = re.compile(r"(?<![\w.])\d+\.\d+(?!\w|\.\d)")
"""A decimal number written with a point."""


def prose(text: str, markdown: bool = True) -> str:
    """`text` with its code, mathematics, markup and fields masked (by as many « … »), so
    that what is left is the French prose, each character where it was.

    Examples
    --------
    >>> prose("Le point `p.x` : $0.5$.")
    'Le point …………… : …………….'
    """
    pattern = PROTECTED if markdown else re.compile(r"`[^`\n]*`|\{[^{}\n]*\}")
    text = pattern.sub(lambda match: MASK * len(match.group()), text)
    if markdown:  # a table's rule |---|:---:| is not prose
        text = TABLE_RULE.sub(lambda match: " " * len(match.group()), text)
    return text


def french_typography_problems(text: str, markdown: bool = True) -> list[str]:
    """What `text` (a Markdown cell, or a message with ``markdown=False``) gets wrong in
    French typography: a missing no-break space, a decimal point in prose.

    Examples
    --------
    >>> french_typography_problems("« cible » ; 2 h 15")
    ["no no-break space before ';' in '» ; 2'", "no no-break space after '«' in '« cible'", \
"no no-break space before '»' in 'cible » ;'"]
    >>> french_typography_problems("Exercice 1.2 et §1.1\\u202f: rien à redire.")
    []
    """
    words = prose(text, markdown)
    return _spaces(words) + _decimals(words)


def _spaces(words: str) -> list[str]:
    problems = []
    for match in HIGH_PUNCTUATION.finditer(words):
        if match.group(1) == "" or match.group(1) not in NO_BREAK:
            problems.append(f"no no-break space before {match.group(2)!r} in "
                            f"{_around(words, match.start(2))!r}")
    for match in re.finditer("«(.)", words, re.DOTALL):
        if match.group(1) not in NO_BREAK:
            problems.append(f"no no-break space after '«' in {_around(words, match.start())!r}")
    for match in re.finditer("(.)»", words, re.DOTALL):
        if match.group(1) not in NO_BREAK:
            problems.append(f"no no-break space before '»' in "
                            f"{_around(words, match.start() + 1)!r}")
    return problems


def _decimals(words: str) -> list[str]:
    return [f"a decimal point in prose: {match.group()!r}" for match in DECIMAL.finditer(words)
            if not NUMBERING.search(words[:match.start()][-30:])]


def _around(words: str, at: int) -> str:
    """The few characters around position `at`, on one line, to say where a problem is."""
    start = words.rfind(" ", 0, max(at - 1, 0))
    end = words.find(" ", at + 2)
    return words[start + 1 if start >= 0 else 0:end if end >= 0 else len(words)].replace("\n", " ")
