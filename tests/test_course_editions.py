"""The French edition matches the English one cell for cell, with the English code."""

from __future__ import annotations

from pathlib import Path

import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

from ccd.course.editions import (
    TRANSLATES,
    code_tokens,
    differences,
    restamped,
    stamp,
    untranslated_prose,
)
from ccd.course.layout import CourseError, sources
from ccd.course.layout import edition as edition_folder
from ccd.course.notebooks import read_source, student_version

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sources(ROOT)

FIRST = 'from ccd import check, use_language\n\nuse_language("{}")  # {}\n'
STEP = ('def f(theta):\n    """{}"""\n    ### BEGIN SOLUTION\n    return 2 * theta  # {}\n'
        '    ### END SOLUTION\n')


WORDS = {"en": ("# The clock", "the language", "Twice theta.", "twice", "n ="),
         "fr": ("# L'horloge", "la langue", "Le double de theta.", "le double", "n vaut")}
"""The words of the small notebook below, in each language."""


def edition(language, **change):
    """A small notebook in `language`: a title, the language chosen, a solution, a print;
    `change` replaces (or, with None, removes) some of its cells."""
    title, comment, doc, why, label = WORDS[language]
    cells = {"title": new_markdown_cell(title),
             "first": new_code_cell(FIRST.format(language, comment)),
             "step": new_code_cell(STEP.format(doc, why)),
             "show": new_code_cell(f'print("{label}", f(1), "03_ccd_2d.ipynb", "ccd_step_2d")')}
    cells.update(change)
    return new_notebook(cells=[cell for cell in cells.values() if cell is not None])


def english(**change):
    return edition("en", **change)


def french(**change):
    return edition("fr", **change)


def test_prose_comments_and_strings_may_be_translated():
    assert differences(english(), french(), "fr") == []


@pytest.mark.parametrize(("change", "expected"), [
    ({"step": new_code_cell(STEP.format("Le double.", "x").replace("2 *", "3 *"))},
     "cell 3: its code differs from the English cell's: '3' where the English has '2'"),
    ({"show": new_code_cell('print("n vaut", f(1), "03_ccd_2d.ipynb", "ccd_step_3d")')},
     "cell 4: its code differs from the English cell's: '\"ccd_step_3d\"' where the English "
     "has '\"ccd_step_2d\"'"),
    ({"show": new_code_cell('print("n", f(1), "04_ccd_3d.ipynb", "ccd_step_2d")')},
     "'\"04_ccd_3d.ipynb\"' where the English has '\"03_ccd_2d.ipynb\"'"),
    ({"step": new_code_cell("def f(theta):\n    return 2 * theta\n")},
     "cell 3: its nbgrader markers (### BEGIN SOLUTION …) differ from the English cell's"),
    ({"title": new_code_cell("1")},
     "cell 1: a code cell where the English has a markdown cell"),
    ({"show": None}, "3 cells where the English has 4: translate cell for cell"),
    ({"first": new_code_cell(FIRST.format("en", "la langue"))},
     'the first code cell must choose the language: use_language("fr")'),
    ({"show": new_code_cell('print("n vaut", f(1), "03_ccd_2d.ipynb", "ccd_step_2d", 1)')},
     "cell 4: its code differs from the English cell's"),
])
def test_a_departure_from_the_english_is_named(change, expected):
    found = differences(english(), french(**change), "fr")
    assert any(expected in line for line in found), found


def test_a_line_wrapped_inside_brackets_is_the_same_code():
    wrapped = new_code_cell('print("n vaut",\n      f(1), "03_ccd_2d.ipynb",\n      '
                            '"ccd_step_2d")')
    assert differences(english(), french(show=wrapped), "fr") == []


def test_cell_magic_is_compared_as_text():
    assert code_tokens("%%timeit\nx = 1") != code_tokens("%%time\nx = 1")


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem)
def test_every_notebook_has_its_french_edition_with_the_english_code(source):
    path = edition_folder(ROOT / "notebooks", "fr") / source.name
    assert path.exists(), f"{path.relative_to(ROOT)} is missing"
    assert differences(read_source(source), read_source(path), "fr") == []


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem)
def test_the_french_student_version_has_french_stubs(source):
    student = student_version(read_source(edition_folder(ROOT / "notebooks", "fr") / source.name),
                              "fr")
    text = "\n".join(cell.source for cell in student.cells)
    assert "YOUR CODE HERE" not in text and "YOUR ANSWER HERE" not in text
    solutions = [c for c in student.cells if c.metadata.get("nbgrader", {}).get("solution")]
    assert all("# VOTRE CODE ICI" in c.source for c in solutions if c.cell_type == "code")
    assert all("VOTRE RÉPONSE ICI" in c.source for c in solutions if c.cell_type == "markdown")


def test_an_edition_the_course_does_not_have_is_refused():
    with pytest.raises(CourseError, match="no edition in 'de'"):
        edition_folder(ROOT / "exercises", "de")


def stamped(notebook, english_notebook):
    """`notebook` with each Markdown cell stamped with its English cell."""
    for mine, theirs in zip(english_notebook.cells, notebook.cells, strict=True):
        if mine.cell_type == "markdown":
            theirs.metadata[TRANSLATES] = stamp(mine.source)
    return notebook


def test_a_french_cell_whose_english_changed_is_named():
    translated = stamped(french(), english())
    assert untranslated_prose(english(), translated) == []
    changed = english(title=new_markdown_cell("# The clock hand"))
    assert untranslated_prose(changed, translated) == [
        (1, "its English changed since it was translated")]


def test_a_french_cell_with_no_stamp_is_named():
    assert untranslated_prose(english(), french()) == [
        (1, "it records no English cell (no translates=)")]


SOURCE = ("# %% [markdown]\n# # L'horloge\n\n# %%\nx = 1\n\n"
          '# %% [markdown] translates="0" tags=["a"]\n# Fin\n')


def test_restamping_rewrites_the_markdown_headers_only_and_can_run_again():
    source = english(title=new_markdown_cell("# The clock"), first=new_code_cell("x = 1"),
                     step=new_markdown_cell("End"), show=None)
    once = restamped(source, SOURCE)
    assert once.splitlines()[0] == f'# %% [markdown] translates="{stamp("# The clock")}"'
    assert once.splitlines()[6] == f'# %% [markdown] translates="{stamp("End")}" tags=["a"]'
    assert once.splitlines()[1:6] == SOURCE.splitlines()[1:6]
    assert restamped(source, once) == once
    only_first = restamped(source, SOURCE, cells={1})
    assert only_first.splitlines()[6] == SOURCE.splitlines()[6]


def test_restamping_refuses_a_source_that_is_not_cell_for_cell():
    with pytest.raises(ValueError, match="2 cells where the English has 4"):
        restamped(english(), "# %% [markdown]\n# a\n\n# %%\nx = 1\n")


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem)
def test_every_french_markdown_cell_translates_todays_english(source):
    path = edition_folder(ROOT / "notebooks", "fr") / source.name
    translated = read_source(path)
    assert any(TRANSLATES in cell.metadata for cell in translated.cells)
    assert untranslated_prose(read_source(source), translated) == []
