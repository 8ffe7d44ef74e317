"""Every number the prose of notebook 05 quotes is one the course computes, in both editions.

The numbers come from :func:`ccd.figures_beyond.notebook_facts`, drawn with right steps
(the ones of the figures' own tests): a rewording that quotes a number the figures do not
show, or a figure that changes under a sentence, fails here.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from quoted_numbers import markdown_cells, notebook_quotes, quotes

from ccd.figures_beyond import notebook_facts
from ccd.solvers import two_bar_solutions
from ccd.solvers.ccd import ccd_step_2d_limited
from ccd.student import functions_from

ROOT = Path(__file__).resolve().parents[1]
BEYOND = {"en": ROOT / "notebooks" / "05_beyond.py",
          "fr": ROOT / "notebooks" / "fr" / "05_beyond.py"}
FORMULAS = ("2\\,l_0 l_1", "Lasenby, 2011", "\\pm\\pi/3", "0 or $\\pi$", "0 ou $\\pi$")
"""The numbers of notebook 05 that belong to a formula or a reference, not to a figure:
the 2 of the law of cosines, FABRIK's year, ±π/3 (the ±60° next to it is a fact), and
"α is 0 or π"."""


SECTIONS = {
    "": ("settings",),
    "Your CCD, from notebook 03": ("settings",),
    "How fast CCD converges": ("settings", "convergence", "sweep_order"),
    "Where CCD converges: a map": ("settings", "distance_map"),
    "Joint limits": ("settings", "limits"),
    "The rivals: FABRIK and damped least squares": ("settings", "rivals", "shapes"),
    "Ground truth: the two-bar chain, exactly": ("settings", "two_bars"),
    "What we saw": ("settings",),
}
"""The facts each section (``##``) of notebook 05 may quote: a number another section
computes does not back a sentence here. The French cells are the English ones, in order."""


def sections() -> list[str]:
    """The English section of each Markdown cell of notebook 05."""
    found, current = [], ""
    for source in markdown_cells(BEYOND["en"]):
        heads = re.findall(r"^## (.+)$", source, re.MULTILINE)
        found.append(heads[0].strip() if source.startswith("## ") else current)
        current = heads[-1].strip() if heads else current
    return found


def backed(quote, facts) -> bool:
    return any(quote.writes(x) for x in facts.numbers(*SECTIONS[sections()[quote.cell]]))


SOLUTIONS = Path(__file__).resolve().parents[1] / "solutions"


@pytest.fixture(scope="module")
def facts():
    """The facts as notebook 05 computes them: with the ccd_step_2d of 03's solution, which
    05 reads (its numbers, down to the rounding errors, are that step's), and a right
    ccd_step_2d_limited (exercise 5.3)."""
    step = functions_from(str(SOLUTIONS / "03_ccd_2d.ipynb"), "compute_angle_2d",
                          "ccd_step_2d")["ccd_step_2d"]
    return notebook_facts(step, ccd_step_2d_limited)


@pytest.mark.parametrize("language", BEYOND)
def test_every_number_notebook_05_quotes_is_computed_by_the_course(language, facts):
    found = notebook_quotes(BEYOND[language], language, FORMULAS)
    assert len(found) > 40
    assert [(q.cell, q.text) for q in found if not backed(q, facts)] == []


@pytest.mark.parametrize("wrong", ["each sweep divides it by about 10", "root first stalls "
                                   "at 0.05", "it takes 5 sweeps", "about 1e-12"])
def test_a_number_no_figure_computes_is_caught(wrong, facts):
    cell = sections().index("How fast CCD converges")
    assert not all(backed(q, facts) for q in quotes(wrong, "en", cell=cell))


def test_the_numbers_behind_the_claims_of_notebook_05(facts):
    sweeps, low, high, within, rounded, near, far, gap = facts.convergence
    assert round(low) == 15 and round(high) == 18 and within == 3
    assert near > 0.05 and gap < far < gap + 0.01
    root_one, root_last = facts.sweep_order[:3], facts.sweep_order[3:6]
    assert root_one == root_last  # root first: a fold it never leaves
    jump, start = facts.two_bars[-2:], facts.two_bars[-6:-4]
    up = np.degrees(two_bar_solutions([1.0, 1.0], [1.0, -1.0]).elbow_up)
    assert start[1] > 0 and jump == pytest.approx(tuple(up), abs=1e-6)  # it changed side
    ccd_near, dls_near = facts.rivals[7], facts.rivals[9]
    assert dls_near < ccd_near  # damped least squares is not the slowest everywhere


def test_the_editions_quote_the_same_numbers():
    english = sorted((q.cell, q.value) for q in notebook_quotes(BEYOND["en"], "en", FORMULAS))
    french = sorted((q.cell, q.value) for q in notebook_quotes(BEYOND["fr"], "fr", FORMULAS))
    assert english == french
