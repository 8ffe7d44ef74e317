"""Notebook 05's figures and numbers: drawn from the student's step, calm when it is unwritten.

The tests only read a figure drawn with a right step (its texts; the PNG test renders it at
30 dpi), so each is drawn once per language for the module (:func:`drawn_right`), English
first, and the tests that read it share that drawing.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from matplotlib.patches import Wedge

from ccd import Chain
from ccd.beyond import agreement, rival_distances, student_sweeps
from ccd.drawing import to_png
from ccd.figures_beyond import (
    TARGETS,
    convergence_figure,
    distance_map_figure,
    limits_figure,
    rivals_figure,
    shapes_figure,
    sweep_order_figure,
    two_bar_figure,
)
from ccd.messages import speaking
from ccd.solvers.ccd import ccd_step_2d, ccd_step_2d_limited
from ccd.soundness import chain_problem


def unwritten(chain, target, joint, *limits):
    raise NotImplementedError()


def texts(fig) -> str:
    return " ".join(t.get_text() for ax in fig.axes for t in ax.texts)


def test_the_curves_fall_for_a_reachable_target_and_level_off_out_of_reach():
    reachable = student_sweeps(ccd_step_2d, (1.0, 0.8, 0.6, 0.4), TARGETS["reachable"], 20)
    far = student_sweeps(ccd_step_2d, (1.0, 0.8, 0.6, 0.4), TARGETS["out of reach"], 20)
    assert reachable.ok and reachable.distances[-1] < 1e-9
    assert np.all(np.diff(reachable.distances) <= 1e-12)
    gap = np.hypot(*TARGETS["out of reach"]) - 2.8
    assert gap < far.distances[-1] < gap + 0.01


def test_the_batch_solver_agrees_with_the_students_step():
    rng = np.random.default_rng(5)
    targets = rng.uniform(-3, 3, (12, 2))
    found = agreement(ccd_step_2d, (1.0, 0.8, 0.6, 0.4), targets, 8)
    assert found.problem == "" and found.largest_gap < 1e-9


def test_a_step_that_breaks_the_chain_stops_the_run_with_a_sentence():
    def ccd_step_2d(chain, target, joint):
        chain._points[:] = np.nan

    run = student_sweeps(ccd_step_2d, (1.0, 1.0), (1.0, 1.0), 3)
    assert not run.ok and "NaN" in run.problem
    assert chain_problem(Chain.straight([1.0]), np.array([1.0]), np.zeros(2)) == ""


def test_every_figure_draws_with_a_right_step():
    for name in FIGURES:
        fig = drawn_right(name)
        assert to_png(fig, dpi=30)[:4] == b"\x89PNG"
        assert "not implemented" not in texts(fig)


def test_an_unwritten_step_gives_a_calm_message_in_each_figure():
    for fig in (convergence_figure(unwritten), rivals_figure(unwritten),
                shapes_figure(unwritten), limits_figure(unwritten)):
        assert "not implemented yet" in texts(fig)
    assert "not implemented yet" in two_bar_figure(unwritten).axes[0].get_title()


def test_the_limits_are_drawn_as_one_wedge_per_joint_and_hold():
    fig = limits_figure(ccd_step_2d_limited, lower=[-0.5] * 4, upper=[0.5] * 4)
    wedges = [p for p in fig.axes[0].patches if isinstance(p, Wedge)]
    assert len(wedges) == 4
    run = student_sweeps(ccd_step_2d_limited, (1.0, 0.8, 0.6, 0.4), (-1.4, -0.6), 10,
                         extra=(np.full(4, -0.5), np.full(4, 0.5)))
    assert np.all(np.abs(Chain.from_points(run.points).thetas) <= 0.5 + 1e-9)
    assert run.distances[-1] > 0.1  # a reachable target the limited chain no longer reaches


def test_the_map_shows_the_stall_behind_the_root_and_the_hole():
    fig = distance_map_figure(resolution=41, sweeps=(30,))
    image = fig.axes[0].images[0].get_array()
    assert image.shape == (41, 41)
    assert image[20, 5] > 1e-2  # on the line behind the root: CCD stalls
    assert image[20, 20] > 0.1  # the root, in the hole


def test_the_rivals_reach_a_reachable_target():
    curves = rival_distances((1.0, 0.8, 0.6, 0.4), TARGETS["reachable"], 40)
    assert curves["fabrik"][-1] < 1e-6 and curves["dls"][-1] < 1e-6


# ---------------------------------------------------------- the French edition
def every_text(fig):
    """Every text a figure shows (titles, axis labels, legends, annotations), ticks aside."""
    import matplotlib.text

    ticks = {id(text) for ax in fig.axes for axis in (ax.xaxis, ax.yaxis)
             for tick in [*axis.get_major_ticks(), *axis.get_minor_ticks()]
             for text in (tick.label1, tick.label2)}
    return [t.get_text() for t in fig.findobj(matplotlib.text.Text)
            if t.get_text().strip() and id(t) not in ticks]


SAME_IN_FRENCH = {"FABRIK"}
"""A text a French figure writes as the English one does (a name)."""


def stretches(chain, target, joint, *limits):
    """A step that breaks the chain: every bar twice as long (the run's own sentence)."""
    chain.__init__(2 * np.array(chain.points))


def moves_the_root(chain, target, joint, *limits):
    chain.__init__(np.array(chain.points) + 1.0)


FIGURES = {
    "convergence": lambda step: convergence_figure(step),
    "sweep_order": lambda step: sweep_order_figure(),
    "distance_map": lambda step: distance_map_figure(resolution=41),
    "rivals": lambda step: rivals_figure(step),
    "shapes": lambda step: shapes_figure(step),
    "two_bar": lambda step: two_bar_figure(step),
    "limits": lambda step: limits_figure(step, free_step=ccd_step_2d),
}
RIGHT = {"limits": ccd_step_2d_limited}


def drawn(name, step=None):
    return FIGURES[name](step or RIGHT.get(name, ccd_step_2d))


@functools.cache
def drawn_right(name: str, language: str = "en"):
    """Figure `name` drawn with a right step in `language`, once for the module (the tests
    only read it); the English drawing comes first, as when the modules were imported."""
    if language != "en":
        drawn_right(name)
    with speaking(language):
        return drawn(name)


@pytest.mark.parametrize("name", FIGURES)
def test_a_figure_of_05_drawn_in_french_shows_no_english_word(name, english_left):
    shown = every_text(drawn_right(name, "fr"))
    assert shown and [(text, english_left(text)) for text in shown if english_left(text)] == []


@pytest.mark.parametrize("name", FIGURES)
def test_a_figure_of_05_speaks_the_language_of_the_moment_it_is_drawn(name):
    english = every_text(drawn_right(name))
    french = every_text(drawn_right(name, "fr"))  # drawn after the English one
    worded = [t for t in english if any(w.isalpha() and len(w) > 2 for w in t.split())
              and t not in SAME_IN_FRENCH]
    assert worded and set(worded).isdisjoint(french), "a worded text left in English"


@pytest.mark.parametrize("name", ["convergence", "rivals", "shapes", "two_bar", "limits"])
@pytest.mark.parametrize("step", [stretches, moves_the_root])
def test_a_step_that_breaks_the_chain_is_told_in_french(name, step, french, english_left):
    shown = " ".join(every_text(drawn(name, step))).replace("\n", " ")
    assert "le pas a " in shown
    assert english_left(shown) == []


@pytest.mark.parametrize("name", ["convergence", "rivals", "shapes", "two_bar", "limits"])
def test_an_unwritten_step_in_french_leaves_only_the_guarded_calls_words(name, french,
                                                                        english_left):
    from ccd.sandbox import StudentError

    shown = " ".join(every_text(drawn(name, unwritten))).replace("\n", " ")
    guard = StudentError("unwritten", "not_implemented", "NotImplementedError").summary
    assert set(english_left(shown)) <= set(english_left(guard))  # ccd.sandbox's sentence


def test_the_runs_sentences_are_french(french):
    assert student_sweeps(stretches, [1.0], (0.0, 1.0), 2).problem == (
        "le pas a cassé la chaîne\u202f: la barre c_0 a pour longueur 2,000 au lieu de "
        "1,000\u202f: une rotation garde la longueur de chaque barre")
    assert student_sweeps(moves_the_root, [1.0], (0.0, 1.0), 2).problem == (
        "le pas a cassé la chaîne\u202f: la racine q_0 a bougé en [1.0, 1.0]\u202f: elle doit "
        "rester fixe")


def test_the_targets_and_solvers_keep_their_names_in_the_code_and_change_on_screen(french):
    from ccd.figures_beyond import solver_name, target_name

    assert list(TARGETS) == ["reachable", "near the edge", "out of reach"]
    assert [target_name(name) for name in TARGETS] == ["atteignable", "près du bord",
                                                       "inatteignable"]
    assert [solver_name(s) for s in ("ccd", "fabrik", "dls")] == [
        "CCD (votre pas)", "FABRIK", "moindres carrés amortis"]
