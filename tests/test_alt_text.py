"""Every figure carries a sentence saying what it shows, in the notebook's language: an
executed notebook exported by nbconvert has no image without alternative text."""

import html
import logging
import re

import nbformat
import pytest
from bs4 import BeautifulSoup
from nbconvert import HTMLExporter

from ccd.figures import figure_1
from ccd.messages import catalogue, speaking
from ccd.replay import replay_figure_9

STEP = '''
def ccd_step_2d(chain, target, joint):
    pivot = chain.joint(joint)
    a, b = chain.effector - pivot, np.asarray(target) - pivot
    chain.rotate_around(joint, float(np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b)))
    if joint > 0:
        ccd_step_2d(chain, target, joint - 1)


def forward_kinematics_2d(lengths, thetas):
    angles = np.cumsum(thetas)
    steps = np.column_stack([lengths * np.cos(angles), lengths * np.sin(angles)])
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def ccd_step_2d_limited(chain, target, joint, lower, upper):
    raise NotImplementedError()
'''
FIGURES = ["figure_1()", "figure_2()", "figure_3()", "figure_4()", "figure_5()",
           "figure_6(forward_kinematics_2d)", "figure_7()", "figure_8()", "figure_9()",
           "convergence_figure(ccd_step_2d)", "sweep_order_figure()",
           "distance_map_figure(resolution=41)", "rivals_figure(ccd_step_2d)",
           "shapes_figure(ccd_step_2d)", "two_bar_figure(ccd_step_2d)",
           "limits_figure(ccd_step_2d_limited)"]


def sentence_starts(language: str) -> list[str]:
    """How each alternative text of the catalogue of `language` begins (up to a field)."""
    return [text.split("{")[0][:30] for key, text in catalogue(language).items()
            if key.startswith("figures.alt.")]


LANGUAGES = ("fr", "en")
"""The notebook shows every figure in French first (its kernel fresh), then in English."""


def every_figure() -> nbformat.NotebookNode:
    """A notebook that shows every figure of the course in each of :data:`LANGUAGES`, each
    language's figures after the cell that chooses it (not yet run)."""
    cells = [nbformat.v4.new_code_cell(
        "import numpy as np\nfrom ccd import use_language\nfrom ccd.figures import *\n"
        f"from ccd.figures_beyond import *\n{STEP}")]
    for language in LANGUAGES:
        cells.append(nbformat.v4.new_code_cell(f"use_language({language!r})"))
        cells += [nbformat.v4.new_code_cell(figure) for figure in FIGURES]
    return nbformat.v4.new_notebook(cells=cells)


def in_language(notebook: nbformat.NotebookNode, language: str) -> nbformat.NotebookNode:
    """The cells of the executed `notebook` that show the figures in `language`, with the
    cell choosing it, as a notebook of their own."""
    start = 1 + LANGUAGES.index(language) * (1 + len(FIGURES))
    return nbformat.v4.new_notebook(cells=notebook.cells[start:start + 1 + len(FIGURES)],
                                    metadata=notebook.metadata)


@pytest.fixture(scope="module")
def executed(run_notebook):
    """:func:`every_figure`, run in one kernel (one kernel for both languages: its start
    and the course's imports cost more than a language's figures)."""
    return run_notebook(every_figure())


@pytest.fixture(scope="module", params=["en", "fr"])
def exported(request, executed):
    """(language, the exported HTML, what nbconvert warned)."""
    notebook = in_language(executed, request.param)
    exporter = HTMLExporter()
    warned = []
    handler = logging.Handler()
    handler.emit = lambda record: warned.append(record.getMessage())
    exporter.log.addHandler(handler)
    try:
        body, _ = exporter.from_notebook_node(notebook)
    finally:
        exporter.log.removeHandler(handler)
    return request.param, body, warned


def test_nbconvert_finds_no_image_without_alternative_text(exported):
    _, body, warned = exported
    assert not [w for w in warned if "Alternative text is missing" in w]
    assert len(BeautifulSoup(body, "html.parser").select("img")) == len(FIGURES)


def test_each_image_says_what_it_shows_in_the_notebooks_language(exported, english_left):
    language, body, _ = exported
    alts = [img["alt"] for img in BeautifulSoup(body, "html.parser").select("img")]
    assert len(set(alts)) == len(FIGURES)  # one sentence for each, none shared
    for alt in alts:
        assert len(alt.split()) >= 8 and "$" not in alt, alt  # words, not mathtext
        assert any(alt.startswith(start) for start in sentence_starts(language)), alt
        if language == "fr":
            assert english_left(alt) == [], alt


def test_a_figure_shows_as_an_image_with_its_sentence_and_no_second_copy():
    figure = figure_1()
    bundle = figure.image()._repr_mimebundle_()
    assert set(bundle) == {"text/html", "text/plain"}
    assert re.fullmatch(r'<img src="data:image/png;base64,[^"]+" alt="[^"]+">',
                        bundle["text/html"])
    assert bundle["text/plain"].startswith("Figure 1: on the left, a watch showing")


def test_the_replay_says_what_each_rotation_shows_in_french(english_left):
    with speaking("fr"):
        replay = replay_figure_9()
        replay.next.click()
        (output,) = replay.output.outputs
    alt = output["data"]["text/plain"]
    assert alt.startswith("La chaîne avant (en pâle) et après une rotation")
    assert "rotation 1 sur 6" in alt and english_left(alt) == []
    assert f'alt="{html.escape(alt)}"' in output["data"]["text/html"]
