"""Tests of ccd.drawing: primitives drawn on plain matplotlib Figures (no pyplot)."""

import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.colors import to_hex
from matplotlib.figure import Figure
from matplotlib.patches import Annulus, Circle

from ccd import drawing, drawing_labels, watch
from ccd.drawing_3d import draw_arc_3d, draw_chain_3d, draw_frame_3d, draw_turn_3d, tidy_axes_3d
from ccd.drawing_watch import draw_watch
from ccd.palette import PALETTE

coords = st.floats(-5, 5)


def new_axes():
    return Figure().subplots()


def texts(ax):
    return [t.get_text() for t in ax.texts if t.get_text()]


# ------------------------------------------------------------------ watch
def hour_hand_at(hours, minutes):
    """Where the hour hand (length HOUR_HAND) points at hours:minutes, drawn from 12 clockwise."""
    angle = np.pi / 2 - 2 * np.pi * (hours % 12 + minutes / 60) / 12
    return watch.HOUR_HAND * np.array([np.cos(angle), np.sin(angle)])


@pytest.mark.parametrize("theta, reading, minute_tip", [
    (0.0, "2:15", (1.0, 0.0)),
    (-np.pi / 2, "2:30", (0.0, -1.0)),
    (np.pi / 2, "2:00", (0.0, 1.0)),
])
def test_draw_watch_puts_the_hands_where_the_time_says(theta, reading, minute_tip):
    shown = draw_watch(new_axes(), theta)
    assert shown.text == reading
    np.testing.assert_allclose(shown.minute_tip, minute_tip, atol=1e-12)
    np.testing.assert_allclose(shown.hour_tip, hour_hand_at(shown.time.hours, shown.time.minutes),
                               atol=1e-12)


@pytest.mark.parametrize("theta, reading", [
    (np.pi, "1:45"), (-np.pi, "2:45"), (-2 * np.pi, "3:15"),
    (np.nextafter(2 * np.pi, 0.0), "1:15"),
])
def test_the_figure_reads_the_time_of_the_watch_model_past_one_turn(theta, reading):
    shown = draw_watch(new_axes(), theta)
    assert shown.time == watch.watch_time(theta)
    assert shown.text == reading
    np.testing.assert_allclose(shown.hour_tip, hour_hand_at(shown.time.hours, shown.time.minutes),
                               atol=1e-9)


# Each example draws a whole watch on new Axes (about 15 ms, 100 examples were 3 s of CPU);
# the drawing only reads the model (watch_time, hour_hand_tip), whose turns and edges the
# two tests above pin down: 30 examples over the two turns and the centres are enough.
@settings(max_examples=30)
@given(st.floats(-2 * np.pi, 2 * np.pi, exclude_max=True), st.tuples(coords, coords))
def test_the_figure_agrees_with_the_watch_model_everywhere(theta, center):
    shown = draw_watch(new_axes(), theta, center=center)
    assert shown.time == watch.watch_time(theta)
    np.testing.assert_allclose(shown.hour_tip, center + watch.hour_hand_tip(theta), atol=1e-9)
    assert np.linalg.norm(shown.hour_tip - center) == pytest.approx(watch.HOUR_HAND)
    assert np.linalg.norm(shown.minute_tip - center) == pytest.approx(watch.MINUTE_HAND)


def test_draw_watch_has_twelve_numbers_and_no_hands_when_asked():
    ax = new_axes()
    draw_watch(ax, 0.0, hands=False)
    assert sorted(texts(ax), key=int) == [str(i) for i in range(1, 13)]
    assert len(ax.lines) == 12  # the marks only


@pytest.mark.parametrize("theta", [np.nan, np.inf, "0", None])
def test_draw_watch_rejects_an_angle_that_is_not_a_number(theta):
    with pytest.raises(ValueError, match="theta must be a finite number"):
        draw_watch(new_axes(), theta)


# ------------------------------------------------------------------ chain
def test_draw_chain_labels_joints_effector_and_target():
    ax = new_axes()
    drawing.draw_chain(ax, [[0, 0], [1, 0], [2, 0], [2, 1]], target=(3, 3))
    assert sorted(texts(ax)) == ["$e$", "$q_{0}$", "$q_{1}$", "$q_{2}$", "$t$"]
    assert any(line.get_marker() == "s" for line in ax.lines), "the target is a square"


def test_draw_chain_ghost_and_custom_labels():
    ax = new_axes()
    drawing.draw_chain(ax, [[0, 0], [1, 0]], ghost=True)
    assert texts(ax) == []
    drawing.draw_chain(ax, [[0, 0], [1, 0]], labels=["root", ""])
    assert texts(ax) == ["root"]


@pytest.mark.parametrize("points", [[[0, 0]], [[0, 0, 0], [1, 0, 0]], [[0, 0], [np.nan, 1]]])
def test_draw_chain_rejects_bad_points(points):
    with pytest.raises(ValueError, match="points must be"):
        drawing.draw_chain(new_axes(), points)


def test_draw_chain_rejects_a_wrong_number_of_labels():
    with pytest.raises(ValueError, match="one name per point"):
        drawing.draw_chain(new_axes(), [[0, 0], [1, 0]], labels=["a"])


def test_effector_label_dodges_a_target_in_its_way():
    ax = new_axes()
    drawing.draw_chain(ax, [[0, 0], [1, 0]], target=(1.1, 0.0), labels=["", "$e$"])
    (label,) = [t for t in ax.texts if t.get_text() == "$e$"]
    offset = np.asarray(label.xyann)
    assert abs(offset[0]) < 1e-9 and abs(offset[1]) > 1  # turned to the side of the bar


# ----------------------------------------------------------- angles, vectors
@pytest.mark.parametrize("a, b", [((1, 0), (0, 1)), ((1, 0), (0, -2)), ((1, 0), (-1, 0)),
                                  ((1, 0, 0), (0, 0, 3)), ((0, 0, 1), (0, 0, -1))])
def test_arc_directions_run_on_the_unit_circle_from_a_to_b(a, b):
    arc = drawing.arc_directions(a, b)
    np.testing.assert_allclose(np.linalg.norm(arc, axis=1), 1.0)
    np.testing.assert_allclose(arc[0], np.asarray(a) / np.linalg.norm(a), atol=1e-12)
    np.testing.assert_allclose(arc[-1], np.asarray(b) / np.linalg.norm(b), atol=1e-12)
    steps = np.linalg.norm(np.diff(arc, axis=0), axis=1)
    assert steps.max() < 0.2, "the arc has no jump"


def test_arc_directions_take_the_shorter_way():
    arc = drawing.arc_directions((1, 0), (0, -1))
    assert np.all(arc[:, 1] <= 1e-12), "from Ox to −Oy the arc goes clockwise, below Ox"


def test_draw_angle_labels_the_arc_and_skips_zero_vectors():
    ax = new_axes()
    drawing.draw_angle(ax, (0, 0), (1, 0), (0, 0), r"$\alpha$")
    assert texts(ax) == []
    drawing.draw_angle(ax, (0, 0), (1, 0), (1, 1), r"$\alpha$")
    assert texts(ax) == [r"$\alpha$"]


def test_draw_vector_and_frame_labels():
    ax = new_axes()
    drawing.draw_vector(ax, (0, 0), (1, 1), "$a$")
    drawing.draw_frame(ax)
    assert texts(ax) == ["$a$", r"$\overrightarrow{Ox}$", r"$\overrightarrow{Oy}$", "$O$"]


# --------------------------------------------------------------- workspace
lengths_lists = st.lists(st.floats(0.01, 10.0), min_size=1, max_size=6)


@given(lengths_lists)
def test_workspace_radii(lengths):
    radii = drawing.workspace_radii(lengths)
    longest, others = max(lengths), sum(lengths) - max(lengths)
    assert np.isclose(radii.outer, sum(lengths))
    assert np.isclose(radii.inner, max(0.0, longest - others), atol=1e-9)
    assert 0.0 <= radii.inner <= radii.outer
    assert (radii.inner > 1e-9) == (longest > others + 1e-9) or np.isclose(longest, others)


@pytest.mark.parametrize("lengths, patch", [((1.0, 1.0), Circle), ((3.0, 1.0), Annulus)])
def test_draw_workspace_has_a_hole_only_when_one_bar_is_too_long(lengths, patch):
    ax = new_axes()
    drawing.draw_workspace(ax, lengths)
    assert [type(p) for p in ax.patches] == [patch]


@pytest.mark.parametrize("lengths", [(), (1.0, -1.0), (0.0,), (np.inf,), ("a",)])
def test_workspace_radii_rejects_bad_lengths(lengths):
    with pytest.raises(ValueError, match="lengths must be|bar length must be"):
        drawing.workspace_radii(lengths)


# ---------------------------------------------------------------- rotation
def test_draw_rotation_shows_the_joint_the_angle_and_the_distance():
    ax = new_axes()
    before = np.array([[0, 0], [1, 0], [2, 0]], float)
    after = np.array([[0, 0], [1, 0], [1, 1]], float)
    distance = drawing.draw_rotation(ax, before, after, 1, (1, 2), title="rotation 1")
    assert distance == pytest.approx(1.0)
    labels = texts(ax)
    assert {"$q_{1}$", "$e$", "$t$", r"$\alpha$", "$q_{1} p_e$", "$q_{1} p_t$"} <= set(labels)
    assert any("|p_e p_t| = 1.000" in t for t in labels)
    assert ax.get_title() == "rotation 1"


def test_draw_rotation_rejects_a_joint_out_of_range():
    with pytest.raises(ValueError, match="joint"):
        drawing.draw_rotation(new_axes(), [[0, 0], [1, 0]], [[0, 0], [0, 1]], 1, (0, 1))


# ---------------------------------------------------------------------- 3D
def test_3d_primitives_draw_labels():
    ax = Figure().add_subplot(projection="3d")
    draw_chain_3d(ax, [[0, 0, 0], [1, 0, 0], [1, 1, 1]], target=(0, 1, 1))
    draw_frame_3d(ax)
    draw_arc_3d(ax, (0, 0, 0), (1, 0, 0), (0, 1, 0), r"$\alpha$")
    draw_turn_3d(ax, (0, 0, 0), (0, 0, 1), 0.3, r"$\theta_z$")
    tidy_axes_3d(ax)
    assert {"$q_{0}$", "$q_{1}$", "$e$", "$t$", r"$\overrightarrow{Oz}$", r"$\alpha$",
            r"$\theta_z$"} <= set(texts(ax))


def test_course_figure_shows_itself_as_the_png_of_to_png():
    fig = drawing.CourseFigure(figsize=(2, 2))
    draw_watch(fig.subplots(), 0.0)
    png = fig._repr_png_()
    assert png.startswith(b"\x89PNG") and png == drawing.to_png(fig)
    assert drawing.to_png(fig, dpi=50) != png


# ------------------------------------------------------------------ labels
def label_centres(ax):
    labels = [t for t in ax.texts if t.get_text() and t.get_transform() != ax.transAxes]
    return {t.get_text(): drawing_labels.label_centre(ax, t) for t in labels}


def closest_pair(centres, figure):
    points = np.array(list(centres.values()))
    gaps = np.linalg.norm(points[:, None] - points[None], axis=2) + np.diag([np.inf] * len(points))
    return gaps.min() * 72.0 / figure.dpi  # in points


def bunched_chain_figure():
    figure = Figure(figsize=(4, 4), layout="constrained")
    ax = figure.subplots()
    points = [[0, 0], [0.06, 0.0], [0.1, 0.03], [0.12, 0.07]]
    drawing.draw_chain(ax, points, target=(0.15, 0.05))
    drawing.draw_distance(ax, points[-1], (0.15, 0.05))
    drawing.tidy_axes(ax, [(-1, -1), (1, 1)], margin=0.0)
    return figure, ax


def test_spread_labels_moves_the_labels_of_bunched_joints_apart():
    figure, ax = bunched_chain_figure()
    figure.get_layout_engine().execute(figure)
    assert closest_pair(label_centres(ax), figure) < 0.6 * drawing_labels.LABEL_GAP  # they overlap
    corner = [t for t in ax.texts if t.get_transform() == ax.transAxes][0].get_position()
    drawing_labels.spread_labels(figure)
    assert closest_pair(label_centres(ax), figure) >= 0.9 * drawing_labels.LABEL_GAP
    assert [t for t in ax.texts if t.get_transform() == ax.transAxes][0].get_position() == corner


def test_spread_labels_keeps_each_label_near_its_point():
    figure, ax = bunched_chain_figure()
    drawing_labels.spread_labels(figure)
    for label in ax.texts:
        if label.get_text() and hasattr(label, "xyann"):
            assert np.linalg.norm(label.xyann) < 2 * drawing_labels.LABEL_GAP


def test_spread_labels_leaves_labels_alone_when_nothing_overlaps():
    figure = Figure(figsize=(4, 4))
    ax = figure.subplots()
    drawing.draw_chain(ax, [[0, 0], [1, 0]], root_mount=False)
    drawing.tidy_axes(ax, [(-1, -1), (2, 1)])
    before = label_centres(ax)
    drawing_labels.spread_labels(figure)
    after = label_centres(ax)
    assert all(np.allclose(before[name], after[name]) for name in before)


# ----------------------------------------------------------------- palette
def marker_faces(ax):
    return {to_hex(line.get_markerfacecolor()) for line in ax.lines
            if line.get_marker() in ("o", "s")}


def test_the_chain_takes_its_colours_from_the_palette():
    ax = new_axes()
    drawing.draw_chain(ax, [[0, 0], [1, 0], [1, 1]], target=(2, 2))
    assert {PALETTE.effector, PALETTE.target, PALETTE.joint_face} <= marker_faces(ax)
    bars = [line for line in ax.lines if line.get_linestyle() == "-"]
    assert to_hex(bars[0].get_color()) == PALETTE.bar
    colours = {t.get_text(): to_hex(t.get_color()) for t in ax.texts}
    assert colours["$e$"] == PALETTE.effector and colours["$t$"] == PALETTE.target
    assert colours["$q_{0}$"] == PALETTE.text


def test_the_watch_takes_its_hands_colours_from_the_palette():
    ax = new_axes()
    draw_watch(ax, 0.0)
    hands = {to_hex(line.get_color()) for line in ax.lines if len(line.get_xydata()) == 2
             and np.allclose(line.get_xydata()[0], 0.0)}
    assert hands == {PALETTE.hour_hand, PALETTE.minute_hand}


PACKAGE = Path(drawing.__file__).parent
SHOWN = sorted(str(path.relative_to(PACKAGE)) for path in PACKAGE.rglob("*")
               if path.suffix in (".py", ".js") and path.name != "palette.py")
"""Every module of the package that may show something (all but the palette itself)."""


@pytest.mark.parametrize("module", SHOWN)
def test_no_colour_is_written_outside_the_palette(module):
    source = (PACKAGE / module).read_text(encoding="utf-8")
    assert colours_written(source) == []


def test_a_colour_written_in_a_module_is_found():
    assert colours_written('style="color:#3d6a99" fill="#fff" c = "rgba(0, 0, 0, 0.1)"') == [
        "#3d6a99", "#fff", "rgba("]


def colours_written(source: str) -> list[str]:
    """The CSS colours written as literals in `source` (#rgb, #rrggbb, rgb(…), rgba(…))."""
    return re.findall(r"#[0-9a-fA-F]{6}\b|#[0-9a-fA-F]{3}\b|rgba?\(", source)
