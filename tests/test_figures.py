"""Tests of ccd.figures: every figure of the seed builds, with the expected labels.

The tests only read a figure (its artists; only the PNG test renders pixels, from figures of
its own), so each figure of :data:`FIGURES` is drawn once per language for the module
(:func:`drawn`), English first, and the tests that read it share that drawing.
"""

import functools

import numpy as np
import pytest
from matplotlib.figure import Figure

import ccd.drawing
import ccd.drawing_3d
import ccd.drawing_labels
import ccd.drawing_watch
import ccd.figures
import ccd.replay
from ccd import drawing_labels, figures
from ccd.chain import Chain
from ccd.messages import speaking


def all_texts(fig):
    found = [fig._suptitle.get_text()] if fig._suptitle else []
    for ax in fig.axes:
        found += [ax.get_title()] + [t.get_text() for t in ax.texts]
        legend = ax.get_legend()
        if legend:
            found += [t.get_text() for t in legend.get_texts()]
    return [t for t in found if t]


def joined(fig):
    return " ".join(all_texts(fig))


def posed(lengths, thetas):
    """A test-side stand-in for the student's forward_kinematics_2d."""
    return np.array(Chain.from_angles(lengths, thetas).points)


FIGURES = {
    "figure_1": figures.figure_1, "figure_2": figures.figure_2, "figure_3": figures.figure_3,
    "figure_4": figures.figure_4, "figure_5": figures.figure_5,
    "figure_5_reached": lambda: figures.figure_5(target=(1.0, 1.0)),
    "figure_5_hole": lambda: figures.figure_5(lengths=(2.0, 0.5, 0.4), target=(0.3, 0.4)),
    "figure_6": lambda: figures.figure_6(posed),
    "figure_6_differ": lambda: figures.figure_6(lambda lengths, thetas: posed(
        lengths, np.cumsum(thetas))),
    "figure_7": figures.figure_7, "figure_8": figures.figure_8, "figure_9": figures.figure_9,
}


@functools.cache
def drawn(name: str, language: str = "en") -> Figure:
    """Figure `name` of :data:`FIGURES`, drawn in `language` once for the module (the tests
    only read it). The English drawing comes first, as when the modules were imported, so
    that a French one is always drawn after an English one (see the test of the moment)."""
    if language != "en":
        drawn(name)
    with speaking(language):
        return FIGURES[name]()


def test_figure_1_two_watches_at_2h15_the_second_with_the_frame():
    fig = drawn("figure_1")
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    left, right = ([t.get_text() for t in ax.texts] for ax in fig.axes)
    assert "2:15" in fig.axes[0].get_title()
    assert r"$\overrightarrow{Ox}$" in right and r"$\overrightarrow{Ox}$" not in left


def test_figure_2_reads_2h30_with_the_effector_at_0_minus_1():
    text = joined(drawn("figure_2"))
    assert "2:30" in text and "$e = (0, -1)$" in text and r"\theta = -\pi/2" in text


def test_figure_3_names_the_root_and_the_effector():
    text = joined(drawn("figure_3"))
    assert "root $q_0$" in text and "effector" in text and "$e$" in text


def test_figure_4_annotates_bars_joints_and_relative_angles():
    labels = set(all_texts(drawn("figure_4")))
    for i in range(4):
        assert {f"$c_{{{i}}}$", f"$q_{{{i}}}$", rf"$\theta_{{{i}}}$"} <= labels
    assert "$e$" in labels


def test_figure_4_needs_one_angle_per_bar():
    with pytest.raises(ValueError, match="one angle"):
        figures.figure_4(lengths=(1, 1), thetas=(0.1,))


def test_figure_5_says_whether_the_target_can_be_reached():
    assert "cannot be reached" in joined(drawn("figure_5"))
    assert "can be reached" in joined(drawn("figure_5_reached"))
    assert "reachable workspace" in joined(drawn("figure_5"))


def test_figure_6_draws_the_students_poses_reaching_one_point():
    fig = drawn("figure_6")
    text = joined(fig)
    assert "same effector position" in text
    assert "elbow down" in text and "elbow up" in text
    assert len(fig.axes[0].get_legend().get_texts()) == 2


def test_figure_6_tells_when_the_students_effectors_differ():
    def forgets_relative_angles(lengths, thetas):
        points = np.zeros((len(lengths) + 1, 2))
        for i, (length, theta) in enumerate(zip(lengths, thetas, strict=True)):
            points[i + 1] = points[i] + length * np.array([np.cos(theta), np.sin(theta)])
        return points

    assert "different places" in joined(figures.figure_6(forgets_relative_angles))


def unwritten(lengths, thetas):
    raise NotImplementedError


def crashes(lengths, thetas):
    return 1 / 0


def forgets_return(lengths, thetas):
    pass


def wrong_shape(lengths, thetas):
    return np.zeros((len(lengths), 2))


@pytest.mark.parametrize("function, expected", [
    (unwritten, "not implemented yet"), (crashes, "ZeroDivisionError"),
    (forgets_return, "returned None"), (wrong_shape, "shape (2, 2)"),
])
def test_figure_6_shows_the_students_mistake_instead_of_crashing(function, expected):
    text = joined(figures.figure_6(function)).replace("\n", " ")
    assert expected in text


def test_figure_7_three_rotations_about_the_three_axes():
    fig = drawn("figure_7")
    assert fig.axes[0].name == "3d"
    labels = set(all_texts(fig))
    assert {r"$\theta_x$", r"$\theta_y$", r"$\theta_z$", "$q_i$"} <= labels
    assert {r"$\overrightarrow{Ox}$", r"$\overrightarrow{Oy}$", r"$\overrightarrow{Oz}$"} <= labels


def test_figure_8_vectors_axis_and_angle():
    labels = set(all_texts(drawn("figure_8")))
    expected = {r"$\vec{a}$", r"$\vec{b}$", r"$\vec{u} = \vec{a} \wedge \vec{b}$", r"$\alpha$"}
    assert expected <= labels


def test_figure_8_refuses_parallel_vectors():
    with pytest.raises(ValueError, match="parallel"):
        figures.figure_8(a=(1, 0, 0), b=(2, 0, 0))


# ----------------------------------------------------------------- figure 9
def test_figure_9_has_the_initial_pose_and_six_rotation_panels():
    fig = drawn("figure_9")
    assert len(fig.axes) == 7
    titles = [ax.get_title() for ax in fig.axes]
    assert titles[0] == "initial pose"
    joints = [j for j, _ in figures.FIGURE_9_ROTATIONS]
    assert all(f"$q_{{{j}}}$" in t for t, j in zip(titles[1:], joints, strict=True))
    assert all(f"rotation {k}" in titles[k] for k in range(1, 7))
    for ax in fig.axes[1:]:
        assert r"$\alpha$" in [t.get_text() for t in ax.texts]


def test_figure_9_rotations_sweep_twice_from_q2_to_q0():
    assert [r.joint for r in figures.figure_9_rotations()] == [2, 1, 0, 2, 1, 0]


def test_each_recorded_rotation_aligns_qi_pe_with_qi_pt():
    target = np.asarray(figures.FIGURE_9_TARGET)
    for rotation in figures.figure_9_rotations():
        q = rotation.after[rotation.joint]
        to_effector = rotation.after[-1] - q
        to_target = target - q
        to_effector, to_target = (v / np.linalg.norm(v) for v in (to_effector, to_target))
        cross = to_effector[0] * to_target[1] - to_effector[1] * to_target[0]
        assert abs(cross) < 1e-9 and to_effector @ to_target > 0


def test_figure_9_reaches_the_target_within_epsilon():
    final = figures.figure_9_rotations()[-1].after[-1]
    distance = np.linalg.norm(final - np.asarray(figures.FIGURE_9_TARGET))
    assert distance < figures.EPSILON
    assert "< \\varepsilon" in drawn("figure_9")._suptitle.get_text()
    assert "\\geq" in figures.figure_9_caption(0.5)


def test_figure_9_distances_decrease_at_every_rotation():
    target = np.asarray(figures.FIGURE_9_TARGET)
    distances = [np.linalg.norm(r.after[-1] - target) for r in figures.figure_9_rotations()]
    assert all(b < a for a, b in zip(distances, distances[1:], strict=False))


# ------------------------------------------------------------ no answers here
STUDENT_FUNCTIONS = ("clock_forward", "clock_inverse", "forward_kinematics_2d",
                     "compute_angle_2d", "ccd_step_2d", "compute_rotation_3d", "ccd_step_3d")


@pytest.mark.parametrize("module", [ccd.drawing, ccd.drawing_3d, ccd.drawing_labels,
                                    ccd.drawing_watch, ccd.figures, ccd.replay])
def test_the_drawing_layer_holds_no_answer_to_the_exercises(module):
    assert not [name for name in STUDENT_FUNCTIONS if hasattr(module, name)]


def test_every_figure_displays_as_png():
    for fig in (figures.figure_1(), figures.figure_9()):
        assert fig._repr_png_().startswith(b"\x89PNG")


def panel_labels_and_markers(ax):
    labels = [t for t in ax.texts if t.get_text() and t.get_transform() != ax.transAxes]
    centres = np.array([drawing_labels.label_centre(ax, t) for t in labels])
    markers = [ax.transData.transform(line.get_xydata()) for line in ax.lines
               if line.get_marker() in ("o", "s")]
    return centres, np.vstack(markers)


@pytest.mark.parametrize("name", ["figure_4", "figure_5", "figure_5_hole", "figure_6",
                                  "figure_9"])
def test_labels_stay_off_one_another_and_off_the_joints(name):
    fig = drawn(name)
    points = 72.0 / fig.dpi
    for ax in fig.axes:
        centres, markers = panel_labels_and_markers(ax)
        between = np.linalg.norm(centres[:, None] - centres[None], axis=2) * points
        np.fill_diagonal(between, np.inf)
        assert between.min() >= 0.9 * drawing_labels.LABEL_GAP, ax.get_title()
        to_markers = np.linalg.norm(centres[:, None] - markers[None], axis=2) * points
        assert to_markers.min() >= 0.5 * drawing_labels.LABEL_GAP, ax.get_title()


# ---------------------------------------------------------- the French edition
def every_text(fig):
    """Every text a figure shows (titles, axis labels, legends, annotations), ticks aside."""
    import matplotlib.text

    ticks = {id(text) for ax in fig.axes
             for axis in (getattr(ax, name, None) for name in ("xaxis", "yaxis", "zaxis")) if axis
             for tick in [*axis.get_major_ticks(), *axis.get_minor_ticks()]
             for text in (tick.label1, tick.label2)}
    return [t.get_text() for t in fig.findobj(matplotlib.text.Text)
            if t.get_text().strip() and id(t) not in ticks]


@pytest.mark.parametrize("name", FIGURES)
def test_a_figure_drawn_in_french_shows_no_english_word(name, english_left):
    shown = every_text(drawn(name, "fr"))
    assert shown and [(text, english_left(text)) for text in shown if english_left(text)] == []


@pytest.mark.parametrize("name", FIGURES)
def test_a_figure_speaks_the_language_of_the_moment_it_is_drawn(name):
    english = every_text(drawn(name))  # the modules were imported in English
    french = every_text(drawn(name, "fr"))  # drawn after the English one
    assert every_text(FIGURES[name]()) == english  # and English again after
    worded = [t for t in english if any(w.isalpha() and len(w) > 2 for w in t.split())]
    assert worded and set(worded).isdisjoint(french), "a worded text left in English"


def test_figure_9_in_french_reads_the_sessions_words():
    shown = " ".join(every_text(drawn("figure_9", "fr")))
    for words in ("pose initiale", "rotation 1 (balayage 1)\u202f:", "deux fois", "cible t",
                  "pose avant la rotation"):
        assert words in shown
    assert "< \\varepsilon" in drawn("figure_9", "fr")._suptitle.get_text()


def test_figures_1_and_2_read_the_time_as_the_session_writes_it():
    assert "Une montre indiquant 2\u00a0h\u00a015" in every_text(drawn("figure_1", "fr"))
    shows = r"$\theta = -\pi/2$ : la montre indique " "2\u00a0h\u00a030"
    assert shows in every_text(drawn("figure_2", "fr"))


def others_words(function, lengths=(1.0, 1.0), thetas=(0.0, np.pi / 2)):
    """The sentence another module (the guarded call, the reading of a value) writes about
    the student's function: its words are that module's to translate, not the figure's."""
    from ccd.sandbox import call_student
    from ccd.values import read_array

    outcome = call_student(function, np.asarray(lengths), np.asarray(thetas))
    if not outcome.ok:
        return outcome.error.summary
    return read_array(outcome.value, (len(lengths) + 1, 2), finite=True).reason


@pytest.mark.parametrize("function, own", [
    (unwritten, ""), (crashes, ""), (forgets_return, "a renvoyé"), (wrong_shape, "a renvoyé"),
])
def test_figure_6_tells_the_students_mistake_in_french(function, own, french, english_left):
    shown = " ".join(every_text(figures.figure_6(function))).replace("\n", " ")
    assert own in shown
    assert set(english_left(shown)) <= set(english_left(others_words(function)))


def test_figure_6_names_the_elbows_in_french_unless_given_names(french):
    legend = every_text(drawn("figure_6", "fr"))
    assert any(text.endswith(": coude en bas") for text in legend)
    assert any(text.endswith(": coude en haut") for text in legend)
    assert any(text.endswith(": mine") for text in every_text(figures.figure_6(
        posed, names=("mine", "theirs"))))


def test_the_refusal_of_figure_8_speaks_french(french, english_left):
    with pytest.raises(ValueError, match="non colinéaires") as raised:
        figures.figure_8(a=(1, 0, 0), b=(2, 0, 0))
    assert english_left(str(raised.value)) == []


MY_MODULES = ("figures", "figures_beyond", "beyond", "drawing", "drawing_3d", "drawing_watch",
              "drawing_labels", "geometry", "chain", "watch", "solvers/_inputs",
              "solvers/analytic", "solvers/batch", "solvers/dls", "solvers/fabrik")


def say_at_import(tree):
    """The lines where `say()` runs when the module is imported: at its top level, in a
    class body, a default argument or a decorator (never inside a function's body)."""
    import ast

    found = []

    def visit(node, in_body):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            for default in [*node.args.defaults, *node.args.kw_defaults]:
                if default is not None:
                    visit(default, in_body)
            for decorator in getattr(node, "decorator_list", []):
                visit(decorator, in_body)
            body = node.body if isinstance(node.body, list) else [node.body]
            for child in body:
                visit(child, True)
            return
        if isinstance(node, ast.Call) and getattr(node.func, "id", "") == "say" and not in_body:
            found.append(node.lineno)
        for child in ast.iter_child_nodes(node):
            visit(child, in_body)

    visit(tree, False)
    return found


@pytest.mark.parametrize("module", MY_MODULES)
def test_no_message_is_formed_when_a_module_is_imported(module):
    import ast
    from pathlib import Path

    path = Path(ccd.figures.__file__).parent / f"{module}.py"
    assert say_at_import(ast.parse(path.read_text())) == []


def test_the_import_time_detector_finds_a_constant_and_a_default():
    import ast

    code = "A = say('x')\ndef f(t=say('y')):\n    return say('z')\nclass C:\n    b = say('w')\n"
    assert say_at_import(ast.parse(code)) == [1, 2, 5]
