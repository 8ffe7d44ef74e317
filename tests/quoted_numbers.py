"""The numbers a notebook's prose quotes, read from its Markdown cells, in either edition.

What is a quote: a number written in the prose or in its maths (``0.038``, ``25,921``,
``14 to 19``, ``60°``, ``10^{-16}``). What is not: the numbers that name something (notebook
03, Exercise 5.3, Figure 6, the subscripts of q_0 and l_1, a code span like
``ccd_step_2d``) and the numbers of a formula that a notebook lists as formula (``2\\,l_0``).
French writes decimal commas (``0,5``) and groups thousands with a (narrow) no-break space
(``25 921``); English writes points and commas (``25,921``).

Examples
--------
>>> [q.value for q in quotes("after 25 sweeps, about 0.038 (Exercise 5.1, notebook 03)", "en")]
[25.0, 0.038]
>>> [q.value for q in quotes("25\\u202f921 exécutions, 1,2 puis 0,6 ; $10^{-16}$", "fr")]
[25921.0, 1.2, 0.6, 1e-16]
>>> [q.text for q in quotes("$q_0$, $l_{n-1}$ in 3D, `ccd_step_2d`, 3.8e-2 and 2:15", "en")]
['2:15', '3.8e-2']
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import nbformat

from ccd.course.notebooks import read_source

NAMING = re.compile(
    r"(?:\b(?:[Nn]otebooks?|Exercises?|Exercices?|[Ff]igures?|questions?|Hint|Indice|"
    r"bars?\s+c|barre\s+c)\s+\d+(?:\.\d+)?(?:\s*(?:and|et|to|à|,|–|-)\s*\d+(?:\.\d+)?)*)"
    r"|^#+\s*\d+\s*·|\b\d+\s*·\s*\w",  # the title "5 · Beyond" and the table's "01 · The clock"
    re.MULTILINE,
)
CODE = re.compile(r"`[^`]*`")
SCRIPTS = re.compile(r"(?<!10)[_^](?:\{[^{}]*\}|\\?\w)")  # q_0, l_{n-1}, d^2 (not 10^{-16})
POWER = re.compile(r"10\^\{?([−-]?\d+)\}?")
CLOCK = re.compile(r"\b\d{1,2}(?::\d{2}|\s?h\s?\d{2})\b")  # 2:15, « 2 h 15 »
NUMBER = {  # not 3D, 2D: a number glued to a letter names a thing
    "en": re.compile(r"(?:(?<![\w.])[−-]?\d{1,3}(?:,\d{3})+(?![\d.])|(?<![\w.])[−-]?\d+"
                     r"(?:\.\d+)?(?:e[−-]?\d+)?)(?![^\W\d_])"),
    "fr": re.compile(r"(?:(?<![\w,])[−-]?\d{1,3}(?:[\u202f\u00a0 ]\d{3})+(?![\d,])|(?<![\w,])"
                     r"[−-]?\d+(?:,\d+)?(?:e[−-]?\d+)?)(?![^\W\d_])"),
}


@dataclass(frozen=True)
class Quote:
    """One number quoted by the prose: as written, its value, its decimals, its cell."""

    text: str
    value: float
    decimals: int
    cell: int = -1

    def writes(self, value: float) -> bool:
        """True when `value`, written with this quote's decimals, is this quote.

        Examples
        --------
        >>> Quote("14", 14.0, 0).writes(14.3), Quote("14", 14.0, 0).writes(14.6)
        (True, False)
        >>> Quote("3.8e-2", 0.038, 3).writes(0.03849), Quote("1e-16", 1e-16, 16).writes(0.0)
        (True, False)
        """
        if self.text.lstrip("−-").startswith("1e") or "^" in self.text:
            return value > 0 and abs(round(float(f"{value:.0e}"), 20) - self.value) == 0
        return abs(round(value, self.decimals) - self.value) < 10 ** -(self.decimals + 6)


def _value(text: str, language: str) -> tuple[float, int]:
    plain = text.replace("−", "-")
    plain = re.sub(r"[\u202f\u00a0 ]", "", plain) if language == "fr" else plain
    plain = plain.replace(",", ".") if language == "fr" else plain.replace(",", "")
    mantissa, _, exponent = plain.partition("e")
    decimals = len(mantissa.partition(".")[2]) - (int(exponent) if exponent else 0)
    return float(plain), max(decimals, 0)


def quotes(markdown: str, language: str, formulas: tuple[str, ...] = (),
           cell: int = -1) -> list[Quote]:
    """The numbers `markdown` quotes, in order (see the module's examples).

    `formulas` are stretches of text whose numbers belong to a formula, not to a quote
    (``2\\,l_0 l_1`` of the law of cosines): they are set aside first.
    """
    text = CODE.sub(" ", markdown).replace("{,}", ",")  # 0{,}5: a decimal comma in LaTeX
    for formula in formulas:  # a formula may be cut by the end of a line
        text = re.sub(r"\s+".join(map(re.escape, formula.split())), " ", text)
    text = NAMING.sub(" ", "\n".join(line for line in text.splitlines()))
    found = [Quote(m.group(0), *_clock(m.group(0)), cell) for m in CLOCK.finditer(text)]
    text = CLOCK.sub(" ", text)
    text = POWER.sub(lambda m: f" 1e{m.group(1)} ", text)
    text = SCRIPTS.sub(" ", text)
    for match in NUMBER[language].finditer(text):
        found.append(Quote(match.group(0), *_value(match.group(0), language), cell))
    return found


def _clock(text: str) -> tuple[float, int]:
    """A duration written 2:15 or 2 h 15, as hours (2.25)."""
    hours, minutes = re.split(r"\s?h\s?|:", text)
    return int(hours) + int(minutes) / 60, 2


def markdown_cells(path) -> list[str]:
    """The Markdown cells of a notebook's jupytext source."""
    notebook: nbformat.NotebookNode = read_source(path)
    return [cell.source for cell in notebook.cells if cell.cell_type == "markdown"]


def notebook_quotes(path, language: str, formulas: tuple[str, ...] = ()) -> list[Quote]:
    """Every number the Markdown cells of the notebook at `path` quote."""
    return [q for k, source in enumerate(markdown_cells(path))
            for q in quotes(source, language, formulas, k)]
