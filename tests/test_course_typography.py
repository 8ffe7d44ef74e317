"""French typography, as a French student reads it, in every French Markdown cell.

:func:`ccd.course.typography.french_typography_problems` reads a Markdown cell as it reads
a catalogue message (``markdown=False``): a no-break space before « : ; ! ? » and inside
« », no decimal point in prose, code and mathematics left out.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from ccd.course.notebooks import read_source
from ccd.course.typography import french_typography_problems

FRENCH = Path(__file__).resolve().parents[1] / "notebooks" / "fr"


def _notebooks():
    for path in sorted(FRENCH.glob("*.py")):
        yield pytest.param(path, id=path.stem)


@pytest.mark.parametrize("path", list(_notebooks()))
def test_every_french_markdown_cell_follows_french_typography(path):
    problems = [f"cell {number}: {problem}"
                for number, cell in enumerate(read_source(path).cells, start=1)
                if cell.cell_type == "markdown"
                for problem in french_typography_problems(cell.source)]
    assert problems == []


def test_every_french_notebook_is_read():
    assert len(list(_notebooks())) >= 6


@pytest.mark.parametrize("text, found", [
    ("Essayez : θ = 0", "before ':'"),
    ("Essayez: θ = 0", "before ':'"),
    ("Pourquoi ?", "before '?'"),
    ("une barre ; deux barres", "before ';'"),
    ("«\u202fcible»", "before '»'"),
    ("«\u202fcible »", "before '»'"),
    ("«cible\u202f»", "after '«'"),
    ("une longueur de 0.5 environ", "decimal point"),
    ("au point (0.5\u202f; 1)", "decimal point"),
    ("la montre indique 2.5.", "decimal point"),
])
def test_a_mistake_of_french_typography_is_found(text, found):
    problems = french_typography_problems(text)
    assert len(problems) == 1 and found in problems[0]


@pytest.mark.parametrize("text", [
    "Essayez\u202f: θ = 0", "Essayez\u00a0: θ = 0", "«\u202fcible\u202f»",
    "une longueur de 0,5 (0,5\u202f; 0,1)", "`np.clip(x, -1.0, 1.0)`\u202f: non", "$x = 0.5$",
    "Exercice 3.2, §1.1, questions 1 à 5, figure 9", "```python\nx = a ? b : c\n```",
    "<details><summary>Indice 1\u202f: une question</summary>", "https://example.org/a?b=1",
    "| a | b |\n|---|:---:|",
])
def test_code_maths_markup_and_numbering_are_not_prose(text):
    assert french_typography_problems(text) == []


def test_a_catalogue_message_is_read_without_markdown():
    message = "{time} : θ = {theta:.3f} ; `x = 0.5`"
    assert [p.split(" in ")[0] for p in french_typography_problems(message, markdown=False)] == [
        "no no-break space before ':'", "no no-break space before ';'"]
    assert french_typography_problems("{time}\u202f: `x = 0.5`", markdown=False) == []
