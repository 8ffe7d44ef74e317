"""The figures of the course, one function per figure of the practical session (1 to 9).

Each function returns a :class:`matplotlib.figure.Figure` built without pyplot;
default arguments reproduce the course's figures. Nothing here solves the
student's exercises: Figure 6 is drawn with the student's own
``forward_kinematics_2d``, and Figure 9 replays rotations recorded once (the
constants ``FIGURE_9_*``) with :meth:`ccd.chain.Chain.rotate_around`.

Examples
--------
>>> fig = figure_9()
>>> len(fig.axes)
7
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.colors import to_rgba_array
from matplotlib.figure import Figure

from .chain import Chain
from .drawing import (
    EXTRA_COLOURS,
    CourseFigure,
    distance_between,
    draw_angle,
    draw_chain,
    draw_distance,
    draw_frame,
    draw_rotation,
    draw_workspace,
    perpendicular,
    tidy_axes,
    unit,
    workspace_radii,
)
from .drawing_3d import (
    draw_arc_3d,
    draw_chain_3d,
    draw_frame_3d,
    draw_turn_3d,
    draw_vector_3d,
    tidy_axes_3d,
)
from .drawing_labels import spread_labels
from .drawing_watch import draw_watch
from .messages import say
from .palette import PALETTE
from .recording import RecordingChain
from .sandbox import call_student
from .values import read_array
from .watch import watch_time

#: Figure 9: the initial chain q_0, q_1, q_2, e (bars 1.2, 1.0, 0.8).
FIGURE_9_POINTS = ((0.0, 0.0), (1.2, 0.0), (2.184808, 0.173648), (2.797643, 0.687878))
#: Figure 9: the target p_t.
FIGURE_9_TARGET = (0.05, 1.1)
#: Figure 9: the six rotations (joint i, angle α in radians) of two CCD sweeps
#: over q_2, q_1, q_0, recorded by a scratch CCD outside the package.
FIGURE_9_ROTATIONS = (
    (2, 2.034052596884), (1, 1.279154384162), (0, 1.080472263516),
    (2, 0.144721774911), (1, -0.362044820637), (0, 0.071510736551),
)
#: The stop distance ε of the session's §2.
EPSILON = 0.01


# ------------------------------------------------------------- 1.1 watch
def figure_1() -> Figure:
    """Figure 1 — left: a watch showing 2:15; right: the same watch with the frame (Ox, Oy)."""
    fig = CourseFigure(figsize=(10, 5), layout="constrained",
                       alt=say("figures.alt.figure_1", time=watch_time(0.0)))
    left, right = fig.subplots(1, 2)
    for ax in (left, right):
        reading = draw_watch(ax, 0.0)
        ax.set_title(say("figures.figures.watch_showing", time=reading.text),
                     fontsize=PALETTE.text_size)
    draw_frame(right, length=1.75, zorder=3)
    right.set_title(say("figures.figures.watch_with_frame"), fontsize=PALETTE.text_size)
    tidy_axes(right, [(-1.7, -1.7), (2.0, 2.0)], margin=0.0)
    return fig


def figure_2() -> Figure:
    """Figure 2 — θ = −π/2: the watch shows 2:30 and the effector is at (0, −1)."""
    fig = CourseFigure(figsize=(5.5, 5.5), layout="constrained",
                       alt=say("figures.alt.figure_2", time=watch_time(-np.pi / 2)))
    ax = fig.subplots()
    reading = draw_watch(ax, -np.pi / 2)
    draw_frame(ax, length=1.75, zorder=3)
    draw_angle(ax, (0, 0), (1, 0), (0, -1), r"$\theta = -\pi/2$", radius=0.4,
               label_distance=1.75)
    ax.plot(*reading.minute_tip, "o", mfc=PALETTE.effector, mec=PALETTE.effector_edge,
            mew=1.5, ms=11, zorder=8)
    ax.annotate(r"$e = (0, -1)$", reading.minute_tip, xytext=(1.05, -1.72),
                textcoords="data", color=PALETTE.effector, fontsize=PALETTE.text_size,
                ha="center", va="center", zorder=9,
                arrowprops=dict(arrowstyle="-", color=PALETTE.effector, lw=1.2, shrinkB=6))
    ax.set_title(say("figures.figures.watch_shows", time=reading.text),
                 fontsize=PALETTE.text_size)
    tidy_axes(ax, [(-1.7, -1.9), (2.0, 2.0)], margin=0.0)
    return fig


# ---------------------------------------------------------- 1.2 chains
def figure_3(theta: float = np.pi / 5) -> Figure:
    """Figure 3 — the minute hand as a chain of one bar: the root q_0 and the effector e."""
    fig = CourseFigure(figsize=(5.5, 5.5), layout="constrained",
                       alt=say("figures.alt.figure_3"))
    ax = fig.subplots()
    effector = draw_watch(ax, theta, hands=False, numbers=False).minute_tip
    draw_chain(ax, [(0.0, 0.0), effector], labels=["", "$e$"], root_mount=False)
    ax.annotate(say("figures.figures.root_q0"), (0, 0), xytext=(-28, -26),
                textcoords="offset points", ha="center", fontsize=PALETTE.text_size,
                color=PALETTE.text, zorder=9)
    ax.annotate(say("figures.figures.effector"), effector, xytext=(-10, 30),
                textcoords="offset points", ha="center", fontsize=PALETTE.small_text,
                color=PALETTE.effector, zorder=9)
    ax.plot([0, 1.0], [0, 0], "--", color=PALETTE.ghost, lw=1.5, zorder=2)
    draw_angle(ax, (0, 0), (1, 0), effector, r"$\theta$", radius=0.45)
    ax.text(*(0.5 * effector + 0.16 * np.array([-effector[1], effector[0]])), "$c_0$",
            fontsize=PALETTE.text_size, ha="center", va="center", color=PALETTE.text)
    ax.set_title(say("figures.figures.one_bar"), fontsize=PALETTE.text_size)
    return fig


def figure_4(lengths: Sequence[float] = (1.3, 1.1, 0.9, 0.7),
             thetas: Sequence[float] = (np.pi / 6, np.pi / 4, -np.pi / 3, -np.pi / 4)) -> Figure:
    """Figure 4 — a chain of four bars: bars c_i, joints q_i, relative angles θ_i."""
    points = np.array(Chain.from_angles(lengths, thetas).points)
    fig = CourseFigure(figsize=(8, 6), layout="constrained", alt=say("figures.alt.figure_4"))
    ax = fig.subplots()
    draw_chain(ax, points)
    directions = np.vstack([[1.0, 0.0], np.diff(points, axis=0)])
    for i in range(len(lengths)):
        _annotate_relative_angle(ax, points[i], directions[i], directions[i + 1], i)
        _annotate_bar(ax, points[i], points[i + 1], i, np.sign(thetas[i]) or 1.0)
    ax.set_title(say("figures.figures.four_bars"), fontsize=PALETTE.text_size)
    tidy_axes(ax, [points, (-0.3, -0.3)], margin=0.4)
    spread_labels(fig)
    return fig


def _annotate_relative_angle(ax, joint, previous, bar, i: int) -> None:
    """Dashed prolongation of the previous bar (Ox for q_0) and the arc of θ_i."""
    previous = unit(previous)
    ax.plot(*np.transpose([joint, joint + 0.55 * previous]), "--", color=PALETTE.ghost,
            lw=1.6, zorder=2)
    draw_angle(ax, joint, previous, bar, rf"$\theta_{{{i}}}$", radius=0.3,
               label_distance=1.6)


def _annotate_bar(ax, start, end, i: int, side: float) -> None:
    """Name the bar c_i beside its middle, on the side away from the arc of θ_i."""
    normal = side * perpendicular(unit(end - start))
    ax.annotate(rf"$c_{{{i}}}$", (start + end) / 2, xytext=18 * normal,
                textcoords="offset points", ha="center", va="center",
                fontsize=PALETTE.text_size, color=PALETTE.text, zorder=9)


def figure_5(lengths: Sequence[float] = (1.0, 0.8, 0.6),
             target: Sequence[float] = (2.3, 1.5)) -> Figure:
    """Figure 5 — a target t the effector e cannot reach, with the reachable workspace."""
    target = np.asarray(target, dtype=float)
    radii = workspace_radii(lengths)
    points = _closest_pose(lengths, target)
    in_hole = distance_between((0.0, 0.0), target) < radii.inner  # the pose is folded
    alt = say("figures.alt.figure_5_folded" if in_hole else "figures.alt.figure_5")
    fig = CourseFigure(figsize=(7, 6.5), layout="constrained", alt=alt)
    ax = fig.subplots()
    draw_workspace(ax, lengths, label=say("figures.figures.reachable_workspace"))
    draw_chain(ax, points, target)
    distance = distance_between(points[0], target)
    reachable = radii.inner <= distance <= radii.outer
    verdict = "can_be_reached" if reachable else "cannot_be_reached"
    ax.set_title(say(f"figures.figures.{verdict}"), fontsize=PALETTE.text_size)
    reach = say("figures.figures.reach_and_hole" if radii.inner > 0 else "figures.figures.reach",
                distance=distance, outer=radii.outer, inner=radii.inner)
    ax.text(0.02, 0.02, reach, transform=ax.transAxes, fontsize=PALETTE.small_text + 1,
            color=PALETTE.text)
    fig.tell(say(f"figures.figures.{verdict}") + ".")
    ax.legend(loc="upper left", fontsize=PALETTE.small_text, frameon=False)
    extent = max(radii.outer, distance) + 0.3
    tidy_axes(ax, [(-extent, -extent), (extent, extent)], margin=0.0)
    spread_labels(fig)
    return fig


def figure_6(forward_kinematics_2d: Callable, lengths: Sequence[float] = (1.0, 1.0),
             thetas_list: Sequence[Sequence[float]] = ((0.0, np.pi / 2),
                                                       (np.pi / 2, -np.pi / 2)),
             names: Sequence[str] | None = None) -> Figure:
    """Figure 6 — several angle combinations give the same effector position.

    The chains are drawn with the student's ``forward_kinematics_2d(lengths,
    thetas)``; if it is unwritten, raises, or returns a bad shape, the figure
    shows why instead. `names` (one per combination, optional) go in the legend; by
    default "elbow down" and "elbow up", in the notebook's language.
    """
    poses, problem = _student_poses(forward_kinematics_2d, lengths, thetas_list)
    if problem:
        return _message_figure(problem)
    if names is None:
        names = (say("figures.figures.elbow_down"), say("figures.figures.elbow_up"))
    fig = CourseFigure(figsize=(7, 6), layout="constrained", alt=say("figures.alt.figure_6"))
    ax = fig.subplots()
    colors = (PALETTE.bar, *(EXTRA_COLOURS[f"pose_{k}"] for k in (2, 3, 4)))
    for k, (points, thetas) in enumerate(zip(poses, thetas_list, strict=True)):
        joints = ["" if k and i == 0 else f"$q_{{{i}}}$" for i in range(len(points) - 1)]
        degrees = ", ".join(f"{np.degrees(t):.0f}°" for t in thetas)
        legend = (say("figures.figures.pose_named", degrees=degrees, name=names[k])
                  if k < len(names) else f"θ = ({degrees})")
        draw_chain(ax, points, labels=joints + ["$e$" if k == 0 else ""],
                   color=colors[k % len(colors)], legend=legend)
    ax.legend(loc="lower right", fontsize=PALETTE.small_text, frameon=False)
    same = all(np.allclose(p[-1], poses[0][-1], atol=1e-6) for p in poses)
    title = say("figures.figures.same_effector" if same else
                "figures.figures.different_effectors")
    ax.set_title(title, fontsize=PALETTE.text_size)
    fig.tell(title.rstrip(".") + ".")
    tidy_axes(ax, poses, margin=0.5)
    spread_labels(fig)
    return fig


@dataclass(frozen=True)
class _Problem:
    """Why a figure drawn with the student's function cannot be drawn; `calm` when the
    function is only not written yet."""

    text: str
    calm: bool = False


def _student_poses(function: Callable, lengths, thetas_list) -> tuple[list, _Problem | None]:
    """The student's poses, or ([], the reason they cannot be drawn)."""
    expected = (len(lengths) + 1, 2)
    name = getattr(function, "__name__", "forward_kinematics_2d")
    poses = []
    for thetas in thetas_list:
        outcome = call_student(function, np.asarray(lengths, dtype=float),
                               np.asarray(thetas, dtype=float))
        if not outcome.ok:
            return [], _Problem(outcome.error.summary, calm=outcome.error.not_implemented)
        reading = read_array(outcome.value, expected, finite=True)
        if not reading.ok:
            return [], _Problem(say("figures.figures.student_returned", name=name,
                                    reason=reading.reason, last=len(lengths) - 1))
        poses.append(reading.array)
    return poses, None


def _message_figure(problem: _Problem) -> Figure:
    """A small figure holding only `problem`: calm blue when the function is not written
    yet (as the checks and the scenes say it), red when it went wrong."""
    text = textwrap.fill(problem.text, 72)
    fig = CourseFigure(figsize=(7, 0.45 + 0.3 * text.count("\n")), layout="constrained",
                       alt=problem.text)
    ax = fig.subplots()
    ax.set_axis_off()
    colour = PALETTE.calm if problem.calm else PALETTE.error
    tint = (*to_rgba_array(colour)[0, :3], 0.08)  # the colour, faint, as the scenes' banner
    paper = tint if problem.calm else EXTRA_COLOURS["message_paper"]
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center",
            fontsize=PALETTE.small_text + 1, color=colour,
            bbox=dict(boxstyle="round", facecolor=paper, edgecolor=colour))
    return fig


# ------------------------------------------------------------------ 1.3 3D
def figure_7() -> Figure:
    """Figure 7 — a joint in 3D: three rotations are possible, about Ox, Oy and Oz."""
    fig = CourseFigure(figsize=(7, 7), layout="constrained", alt=say("figures.alt.figure_7"))
    ax = fig.add_subplot(projection="3d")
    draw_chain_3d(ax, [(0.08, 0.41, -0.74), (0.0, 0.0, 0.0), (0.16, -0.62, 0.56)],
                  labels=False)
    ax.text(-0.2, 0.2, 0.1, "$q_i$", fontsize=PALETTE.text_size, color=PALETTE.text)
    colors = tuple(EXTRA_COLOURS[f"axis_{name}"] for name in "xyz")
    draw_frame_3d(ax, length=1.25, colors=colors, width=1.8)
    names = (r"$\theta_x$", r"$\theta_y$", r"$\theta_z$")
    for axis, name, color in zip(np.eye(3), names, colors, strict=True):
        draw_turn_3d(ax, 0.95 * axis, axis, 0.22, name, color)
    ax.set_title(say("figures.figures.three_rotations"), fontsize=PALETTE.text_size)
    tidy_axes_3d(ax, half_width=1.1)
    return fig


def figure_8(a: Sequence[float] = (1.0, 0.1, 0.0),
             b: Sequence[float] = (0.3, 0.9, 0.3)) -> Figure:
    """Figure 8 — one rotation of angle α about u = a ∧ b turns a onto b."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    u = np.cross(a, b)
    if np.linalg.norm(u) < 1e-9:
        raise ValueError(say("figures.figures.parallel"))
    u_shown = 0.9 * u / np.linalg.norm(u)
    fig = CourseFigure(figsize=(7, 7), layout="constrained", alt=say("figures.alt.figure_8"))
    ax = fig.add_subplot(projection="3d")
    draw_vector_3d(ax, (0, 0, 0), a, r"$\vec{a}$", PALETTE.effector)
    draw_vector_3d(ax, (0, 0, 0), b, r"$\vec{b}$", PALETTE.target)
    draw_vector_3d(ax, (0, 0, 0), u_shown, r"$\vec{u} = \vec{a} \wedge \vec{b}$",
                   PALETTE.axis_u)
    draw_arc_3d(ax, (0, 0, 0), a, b, r"$\alpha$", radius=0.45)
    draw_turn_3d(ax, 0.75 * u_shown, u_shown, 0.15, "", PALETTE.axis_u)
    ax.set_title(say("figures.figures.one_rotation"), fontsize=PALETTE.text_size)
    tidy_axes_3d(ax, half_width=0.7, center=(0.4, 0.35, 0.3), elev=25, azim=20)
    return fig


# ------------------------------------------------------------------ 2 CCD
def figure_9_rotations() -> list:
    """The recorded rotations of Figure 9, replayed on a :class:`RecordingChain`.

    Examples
    --------
    >>> [r.joint for r in figure_9_rotations()]
    [2, 1, 0, 2, 1, 0]
    """
    chain = RecordingChain.from_points(FIGURE_9_POINTS)
    for joint, angle in FIGURE_9_ROTATIONS:
        chain.rotate_around(joint, angle)
    return chain.rotations


def figure_9() -> Figure:
    """Figure 9 — CCD in 2D: the initial pose, then the 6 rotations (q_2, q_1, q_0 twice)."""
    rotations = figure_9_rotations()
    target = np.asarray(FIGURE_9_TARGET)
    fig = CourseFigure(figsize=(16, 7.6), layout="constrained",
                       alt=say("figures.alt.figure_9"))
    axes = fig.subplots(2, 4).ravel()
    view = [FIGURE_9_POINTS, target] + [r.after for r in rotations]
    draw_chain(axes[0], FIGURE_9_POINTS, target)
    draw_distance(axes[0], FIGURE_9_POINTS[-1], target)
    axes[0].set_title(say("figures.figures.initial_pose"), fontsize=PALETTE.small_text + 1)
    for k, (ax, rotation) in enumerate(zip(axes[1:], rotations, strict=False), start=1):
        draw_rotation(ax, rotation.before, rotation.after, rotation.joint, target,
                      title=_rotation_title(k, rotation), vector_labels=False)
    for ax in axes[:7]:
        tidy_axes(ax, view, margin=0.3)
    fig.delaxes(axes[7])
    _figure_9_legend(fig)
    final = Chain.from_points(rotations[-1].after).distance_to(target)
    fig.suptitle(figure_9_caption(final), fontsize=PALETTE.text_size)
    spread_labels(fig)
    return fig


def _figure_9_legend(fig: Figure) -> None:
    """The key of Figure 9, in the place of the eighth panel."""
    from matplotlib.lines import Line2D

    key = [
        Line2D([], [], color=PALETTE.ghost, lw=PALETTE.bar_width,
               label=say("figures.figures.pose_before")),
        Line2D([], [], color=PALETTE.bar, lw=PALETTE.bar_width,
               label=say("figures.figures.pose_after")),
        Line2D([], [], color=PALETTE.effector, lw=2.2, ls="--",
               label=say("figures.figures.effector_before")),
        Line2D([], [], color=PALETTE.target, lw=2.2, label=r"$q_i p_t$"),
        Line2D([], [], color=PALETTE.angle, lw=2.2, label=say("figures.figures.alpha_turns")),
        Line2D([], [], marker="s", ls="", ms=12, mfc=PALETTE.target, mec=PALETTE.target_edge,
               label=say("figures.figures.target_t")),
    ]
    fig.legend(handles=key, loc="lower right", bbox_to_anchor=(0.99, 0.08),
               fontsize=PALETTE.small_text + 1, frameon=False)


def figure_9_caption(final_distance: float) -> str:
    """The caption of Figure 9, saying whether |p_e p_t| went below ε."""
    verdict = "<" if final_distance < EPSILON else r"\geq"
    return say("figures.figures.ccd_caption", distance=final_distance, verdict=verdict,
               epsilon=EPSILON)


def _rotation_title(k: int, rotation) -> str:
    sweep = 1 + (k - 1) // 3
    return say("figures.figures.rotation", k=k, sweep=sweep, joint=rotation.joint,
               degrees=float(np.degrees(rotation.angle)))


# ---------------------------------------------------------------- helpers
def _closest_pose(lengths: Sequence[float], target: np.ndarray) -> np.ndarray:
    """The chain as close to `target` as it gets: stretched toward it, or, for a target
    in the hole of the workspace, the longest bar toward it and the others folded back."""
    from_root = distance_between((0.0, 0.0), target)
    chain = Chain.straight(lengths, direction=target if from_root > 1e-9 else (1.0, 0.0))
    longest = int(np.argmax(lengths))
    if from_root < workspace_radii(lengths).inner:
        if longest > 0:
            chain.rotate_around(0, np.pi)
            chain.rotate_around(longest, np.pi)
        if longest + 1 < len(lengths):
            chain.rotate_around(longest + 1, np.pi)
    return np.array(chain.points)


__all__ = [
    "figure_1", "figure_2", "figure_3", "figure_4", "figure_5", "figure_6", "figure_7",
    "figure_8", "figure_9", "figure_9_rotations", "figure_9_caption", "FIGURE_9_POINTS",
    "FIGURE_9_TARGET", "FIGURE_9_ROTATIONS", "EPSILON",
]
