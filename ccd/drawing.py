"""Drawing the course's pictures on matplotlib Axes (nothing interactive here).

Every function draws on an Axes it is given and keeps no state, like three.js'
``CCDIKHelper`` beside its solver: the chain model (:mod:`ccd.chain`) computes,
this module only draws. The colours and sizes of the course are in
:data:`PALETTE`; labels use the seed's notation (q_i, e, t, θ_i, α, p_e, p_t).

Examples
--------
>>> from matplotlib.figure import Figure
>>> ax = Figure().subplots()
>>> draw_chain(ax, [[0, 0], [1, 0], [1, 1]], target=(0.5, 1.5))
>>> sorted(t.get_text() for t in ax.texts)
['$e$', '$q_{0}$', '$q_{1}$', '$t$']
>>> workspace_radii([3.0, 1.0])
Workspace(inner=2.0, outer=4.0)
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Annulus, Circle
from matplotlib.transforms import offset_copy

from .geometry import as_vector


@dataclass(frozen=True)
class Palette:
    """Colours and sizes shared by every figure of the course (readable on a projector)."""

    bar: str = "#2f3e4e"
    joint_face: str = "#ffffff"
    root: str = "#2f3e4e"
    effector: str = "#1e8a4c"
    target: str = "#d9480f"
    angle: str = "#7b2cbf"
    frame: str = "#222222"
    ghost: str = "#b8c0c8"
    workspace: str = "#d7e8f7"
    workspace_edge: str = "#3b7dbf"
    dial: str = "#fbf8ef"
    axis_u: str = "#c2185b"
    text_size: float = 15.0
    small_text: float = 12.0
    bar_width: float = 5.0
    joint_size: float = 13.0


PALETTE = Palette()


@dataclass(frozen=True)
class WatchReading:
    """What :func:`draw_watch` drew: the tips of the hands and the time read."""

    minute_tip: np.ndarray
    hour_tip: np.ndarray
    hour: int
    minute: int

    @property
    def text(self) -> str:
        """The time as the seed writes it, e.g. ``"2h15"``."""
        return f"{self.hour}h{self.minute:02d}"


@dataclass(frozen=True)
class Workspace:
    """The reachable annulus of a chain: radii about the root q_0."""

    inner: float
    outer: float


class CourseFigure(Figure):
    """A matplotlib Figure that shows itself as a PNG in a notebook, whatever the backend.

    The course's figures are built without pyplot; this ``_repr_png_`` lets
    Jupyter display them even when no matplotlib backend was set up.

    Examples
    --------
    >>> CourseFigure(figsize=(1, 1))._repr_png_()[:4]
    b'\\x89PNG'
    """

    def _repr_png_(self) -> bytes:
        buffer = io.BytesIO()
        self.savefig(buffer, format="png", dpi=100)
        return buffer.getvalue()


# --------------------------------------------------------------------- axes
def tidy_axes(ax: Axes, points: Sequence = (), margin: float = 0.35) -> None:
    """Equal aspect, no ticks, and limits that show every given point.

    Parameters
    ----------
    ax : Axes
    points : sequence of array_like
        Arrays of 2D points (any shapes ``(k, 2)`` or ``(2,)``) to keep in view.
    margin : float
        Room left around the points, in data units.
    """
    ax.set_aspect("equal")
    ax.set_axis_off()
    stacked = [np.asarray(p, dtype=float).reshape(-1, 2) for p in points]
    if stacked:
        every = np.vstack(stacked)
        low, high = every.min(axis=0) - margin, every.max(axis=0) + margin
        ax.set_xlim(low[0], high[0])
        ax.set_ylim(low[1], high[1])


def draw_frame(ax: Axes, origin=(0.0, 0.0), length: float = 1.3,
               labels: tuple[str, str] = (r"$\overrightarrow{Ox}$", r"$\overrightarrow{Oy}$"),
               origin_label: str = "$O$", color: str | None = None, zorder: float = 7) -> None:
    """Draw the Cartesian frame (Ox, Oy) as two arrows of `length` from `origin`.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().subplots()
    >>> draw_frame(ax)
    >>> [t.get_text() for t in ax.texts if t.get_text()]
    ['$\\\\overrightarrow{Ox}$', '$\\\\overrightarrow{Oy}$', '$O$']
    """
    origin = as_vector(origin, 2, "origin")
    color = color or PALETTE.frame
    for axis, label, shift in ((0, labels[0], (0, -16)), (1, labels[1], (-18, 0))):
        tip = origin + length * np.eye(2)[axis]
        _arrow(ax, origin, tip, color, width=1.8, zorder=zorder)
        ax.annotate(label, tip, xytext=shift, textcoords="offset points", color=color,
                    fontsize=PALETTE.text_size, ha="center", va="center", zorder=zorder)
    ax.annotate(origin_label, origin, xytext=(-12, -12), textcoords="offset points",
                color=color, fontsize=PALETTE.text_size, ha="center", va="center",
                zorder=zorder)


# -------------------------------------------------------------------- watch
def watch_time(theta: float, hour: int = 2) -> tuple[int, float]:
    """The hour and minutes shown when the minute hand is at θ from Ox.

    θ = π/2 points to 12 (minute 0), θ = 0 to 3 (minute 15), θ = −π/2 to 6
    (minute 30): the hand turns clockwise, θ decreases.

    Examples
    --------
    >>> watch_time(0.0)
    (2, 15.0)
    >>> watch_time(-np.pi / 2)
    (2, 30.0)
    """
    minutes = ((np.pi / 2 - float(theta)) / (2 * np.pi) * 60.0) % 60.0
    return hour, float(np.round(minutes, 9) % 60.0)


def draw_watch(ax: Axes, theta: float, center=(0.0, 0.0), hour: int = 2,
               hands: bool = True, numbers: bool = True) -> WatchReading:
    """Draw a watch whose minute hand, of length 1, makes the angle θ with Ox.

    The dial has 12 marks and numbers; the hour hand agrees with the minute
    hand (at 2h30 it is half-way between 2 and 3).

    Returns
    -------
    WatchReading
        The tips of both hands and the time shown.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> reading = draw_watch(Figure().subplots(), -np.pi / 2)
    >>> reading.text, np.round(reading.minute_tip, 12)
    ('2h30', array([ 0., -1.]))
    """
    center = as_vector(center, 2, "center")
    _draw_dial(ax, center, numbers)
    hour, minutes = watch_time(theta, hour)
    hour_angle = np.pi / 2 - 2 * np.pi * ((hour % 12) + minutes / 60.0) / 12.0
    minute_tip = center + np.array([np.cos(theta), np.sin(theta)])
    hour_tip = center + 0.58 * np.array([np.cos(hour_angle), np.sin(hour_angle)])
    if hands:
        ax.plot(*np.transpose([center, hour_tip]), color=PALETTE.bar, lw=7,
                solid_capstyle="round", zorder=4)
        ax.plot(*np.transpose([center, minute_tip]), color=PALETTE.bar, lw=4,
                solid_capstyle="round", zorder=5)
        ax.plot(*center, "o", color=PALETTE.bar, ms=9, zorder=6)
    tidy_axes(ax, [center - 1.6, center + 1.6], margin=0.0)
    return WatchReading(minute_tip, hour_tip, hour, int(round(minutes)) % 60)


def _draw_dial(ax: Axes, center: np.ndarray, numbers: bool) -> None:
    ax.add_patch(Circle(center, 1.45, facecolor=PALETTE.dial, edgecolor=PALETTE.bar,
                        lw=3, zorder=1))
    for mark in range(12):
        angle = np.pi / 2 - 2 * np.pi * mark / 12
        u = np.array([np.cos(angle), np.sin(angle)])
        inner = 1.27 if mark % 3 == 0 else 1.32
        ax.plot(*np.transpose([center + inner * u, center + 1.42 * u]),
                color=PALETTE.bar, lw=3 if mark % 3 == 0 else 1.6, zorder=2)
        if numbers:
            ax.text(*(center + 1.13 * u), str(mark or 12), ha="center", va="center",
                    fontsize=PALETTE.small_text, color=PALETTE.bar, zorder=3.5,
                    bbox=dict(boxstyle="round,pad=0.12", facecolor=PALETTE.dial, lw=0))


# -------------------------------------------------------------------- chain
def default_labels(n_points: int) -> list[str]:
    """The names of a chain's points: q_0 … q_{n−1}, then e.

    Examples
    --------
    >>> default_labels(3)
    ['$q_{0}$', '$q_{1}$', '$e$']
    """
    return [f"$q_{{{i}}}$" for i in range(n_points - 1)] + ["$e$"]


def draw_chain(ax: Axes, points, target=None, labels: Sequence[str] | bool = True,
               ghost: bool = False, color: str | None = None,
               legend: str | None = None, root_mount: bool = True) -> None:
    """Draw a 2D chain: bars c_i, joint discs q_i, the root's mount, the effector e,
    and the target t as a square (the Unity cube).

    Parameters
    ----------
    ax : Axes
    points : array_like, shape (n + 1, 2)
        q_0, …, q_{n−1}, e.
    target : array_like, optional
        p_t.
    labels : bool or sequence of str
        True: q_0 … q_{n−1}, e; False: none; or one string per point ("" skips).
    ghost : bool
        Draw faded, without labels (a previous pose).
    color : str, optional
        Colour of the bars.
    legend : str, optional
        Legend entry of the bars.
    root_mount : bool
        Draw the mount under the root q_0.
    """
    points = _as_chain_points(points)
    color = PALETTE.ghost if ghost else (color or PALETTE.bar)
    zorder = 3 if ghost else 6
    ax.plot(points[:, 0], points[:, 1], color=color, lw=PALETTE.bar_width,
            solid_capstyle="round", zorder=zorder, label=legend)
    if root_mount and not ghost:
        _draw_mount(ax, points)
    _draw_joints(ax, points, color, ghost, zorder)
    if labels is not False and not ghost:
        names = default_labels(len(points)) if labels is True else list(labels)
        _label_points(ax, points, names, target)
    if target is not None:
        draw_target(ax, target, effector=points[-1], ghost=ghost)


def _draw_joints(ax: Axes, points: np.ndarray, color: str, ghost: bool, zorder: int) -> None:
    size = PALETTE.joint_size * (0.8 if ghost else 1.0)
    ax.plot(points[:-1, 0], points[:-1, 1], "o", ms=size, mfc=PALETTE.joint_face,
            mec=color, mew=2.5, zorder=zorder + 1)
    effector = PALETTE.ghost if ghost else PALETTE.effector
    ax.plot(*points[-1], "o", ms=size * 0.8, color=effector, zorder=zorder + 1)


def _draw_mount(ax: Axes, points: np.ndarray) -> None:
    """A small triangle and its ground line under the root q_0 (fixed size on screen)."""
    root = points[0]
    for dy, marker, size in ((-9, "^", 17), (-17, "_", 30)):
        shifted = offset_copy(ax.transData, fig=ax.figure, y=dy, units="points")
        ax.plot(*root, marker=marker, ms=size, color=PALETTE.root, mew=3, ls="",
                transform=shifted, zorder=5)


def _label_points(ax: Axes, points: np.ndarray, names: Sequence[str], target=None) -> None:
    if len(names) != len(points):
        raise ValueError(f"labels must give one name per point ({len(points)}), got {len(names)}")
    directions = _label_directions(points)
    if target is not None:
        directions[-1] = _dodge(directions[-1], np.asarray(target, float) - points[-1])
    for point, name, away in zip(points, names, directions, strict=True):
        if name:
            ax.annotate(name, point, xytext=22 * away, textcoords="offset points",
                        ha="center", va="center", fontsize=PALETTE.text_size,
                        color=PALETTE.effector if name == "$e$" else PALETTE.bar, zorder=9)


def _label_directions(points: np.ndarray) -> np.ndarray:
    """For each point, a unit direction pointing away from its bars."""
    bars = np.diff(points, axis=0)
    bars = bars / np.linalg.norm(bars, axis=1)[:, None]
    away = np.empty_like(points)
    away[0] = _unit(-bars[0] + 0.6 * _perpendicular(bars[0]))
    away[-1] = bars[-1]
    for i in range(1, len(points) - 1):
        bend = bars[i - 1] - bars[i]
        away[i] = _unit(bend) if np.linalg.norm(bend) > 1e-3 else -_perpendicular(bars[i])
    return away


def _dodge(away: np.ndarray, to_target: np.ndarray) -> np.ndarray:
    """Turn the effector's label away from a target that sits where the label would."""
    distance = float(np.linalg.norm(to_target))
    if distance < 1e-9 or (distance < 1.0 and away @ to_target > 0.5 * distance):
        return -_perpendicular(away) if distance < 1e-9 else -_perpendicular(_unit(to_target))
    return away


def draw_target(ax: Axes, target, effector=None, ghost: bool = False,
                label: str = "$t$") -> None:
    """Draw the target t as a square, labelled away from the effector if it is close."""
    target = as_vector(target, 2, "target")
    ax.plot(*target, "s", ms=PALETTE.joint_size, mfc=PALETTE.target, mec="#8a2a06",
            mew=1.5, alpha=0.35 if ghost else 1.0, zorder=8)
    if ghost or not label:
        return
    shift = np.array([0.7, 0.7])
    if effector is not None and np.linalg.norm(target - effector) > 1e-9:
        shift = _unit(target - np.asarray(effector, dtype=float))
    ax.annotate(label, target, xytext=22 * shift, textcoords="offset points", ha="center",
                va="center", fontsize=PALETTE.text_size, color=PALETTE.target, zorder=9)


def draw_distance(ax: Axes, effector, target, where=(0.98, 0.98)) -> float:
    """Draw the segment p_e p_t (dotted) and write |p_e p_t| in a corner; return it."""
    effector, target = as_vector(effector, 2, "effector"), as_vector(target, 2, "target")
    distance = float(np.linalg.norm(target - effector))
    ax.plot(*np.transpose([effector, target]), ":", color=PALETTE.target, lw=2, zorder=4)
    shown = f"{distance:.3f}" if distance >= 0.01 else f"{distance:.1e}"
    ax.text(*where, rf"$|p_e p_t| = {shown}$", transform=ax.transAxes,
            fontsize=PALETTE.small_text + 1, color=PALETTE.bar, ha="right", va="top",
            bbox=dict(boxstyle="round", facecolor="white", edgecolor=PALETTE.ghost))
    return distance


# ----------------------------------------------------------- angles, vectors
def arc_directions(a, b, samples: int = 48) -> np.ndarray:
    """Unit directions along the shorter arc turning a onto b (2D or 3D).

    The arc goes through the bisector of a and b; for opposite vectors it
    turns counter-clockwise (2D) or through some direction ⟂ a (3D).

    Examples
    --------
    >>> np.round(arc_directions([1, 0], [0, -1], samples=3), 6)
    array([[ 1.      ,  0.      ],
           [ 0.707107, -0.707107],
           [ 0.      , -1.      ]])
    """
    a, b = _unit(np.asarray(a, dtype=float)), _unit(np.asarray(b, dtype=float))
    middle = a + b
    if np.linalg.norm(middle) < 1e-9:
        middle = _perpendicular(a) if a.size == 2 else _any_perpendicular(a)
    middle = _unit(middle)
    s = np.linspace(0.0, 1.0, samples)[:, None]
    t, u = np.minimum(2 * s, 1.0), np.maximum(2 * s - 1.0, 0.0)
    path = np.where(s <= 0.5, (1 - t) * a + t * middle, (1 - u) * middle + u * b)
    return path / np.linalg.norm(path, axis=1)[:, None]


def draw_angle(ax: Axes, center, a, b, label: str, radius: float = 0.35,
               color: str | None = None, label_distance: float = 1.45) -> None:
    """Draw the arc of the angle turning the vector a onto b, about `center`.

    Nothing is drawn if a or b is zero. The label sits outside the arc's middle.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().subplots()
    >>> draw_angle(ax, (0, 0), (1, 0), (0, 1), r"$\\alpha$")
    >>> ax.texts[-1].get_text()
    '$\\\\alpha$'
    """
    center = as_vector(center, 2, "center")
    a, b = as_vector(a, 2, "a"), as_vector(b, 2, "b")
    if np.linalg.norm(a) < 1e-12 or np.linalg.norm(b) < 1e-12:
        return
    color = color or PALETTE.angle
    arc = center + radius * arc_directions(a, b)
    ax.plot(arc[:, 0], arc[:, 1], color=color, lw=2.2, zorder=7)
    if np.linalg.norm(arc[-1] - arc[0]) > 0.6 * radius:
        _arrow(ax, arc[-4], arc[-1], color, width=2.2, head=12)
    middle = arc[len(arc) // 2] - center
    ax.text(*(center + label_distance * middle), label, color=color, ha="center",
            va="center", fontsize=PALETTE.text_size, zorder=9)


def draw_vector(ax: Axes, start, end, label: str = "", color: str | None = None,
                side: float = 1.0, style: str = "-", where: float = 0.55) -> None:
    """Draw the vector from `start` to `end` as an arrow, labelled beside its middle.

    `side` = 1 puts the label on the left of the arrow, −1 on its right.
    """
    start, end = as_vector(start, 2, "start"), as_vector(end, 2, "end")
    color = color or PALETTE.frame
    _arrow(ax, start, end, color, width=2.2, style=style)
    if label and np.linalg.norm(end - start) > 1e-12:
        normal = side * _perpendicular(_unit(end - start))
        ax.annotate(label, start + where * (end - start), xytext=16 * normal,
                    textcoords="offset points", ha="center", va="center", color=color,
                    fontsize=PALETTE.text_size, zorder=9)


# ---------------------------------------------------------------- workspace
def workspace_radii(lengths) -> Workspace:
    """Radii of the annulus the effector can reach, about the root.

    outer = Σ c_i; inner = max(0, 2·max c_i − Σ c_i): a hole appears when one
    bar is longer than all the others together.

    Examples
    --------
    >>> workspace_radii([1.0, 0.5, 0.25])
    Workspace(inner=0.25, outer=1.75)
    >>> workspace_radii([1.0, 1.0])
    Workspace(inner=0.0, outer=2.0)
    """
    lengths = np.asarray(lengths, dtype=float)
    if lengths.ndim != 1 or lengths.size == 0 or not np.all(np.isfinite(lengths)) \
            or np.any(lengths <= 0):
        raise ValueError(f"lengths must be a non-empty sequence of positive numbers, "
                         f"got {np.asarray(lengths).tolist()}")
    total = float(lengths.sum())
    return Workspace(inner=max(0.0, 2.0 * float(lengths.max()) - total), outer=total)


def draw_workspace(ax: Axes, lengths, root=(0.0, 0.0), label: str | None = None) -> Workspace:
    """Shade the reachable workspace of a chain of bars `lengths` rooted at `root`."""
    radii = workspace_radii(lengths)
    root = as_vector(root, 2, "root")
    style = dict(facecolor=PALETTE.workspace, edgecolor=PALETTE.workspace_edge, lw=1.8,
                 ls="--", zorder=0, label=label)
    if radii.inner > 1e-12:
        ax.add_patch(Annulus(root, radii.outer, radii.outer - radii.inner, **style))
    else:
        ax.add_patch(Circle(root, radii.outer, **style))
    return radii


# ---------------------------------------------------------------- rotations
def draw_rotation(ax: Axes, before, after, joint: int, target,
                  title: str | None = None, vector_labels: bool = True) -> float:
    """One CCD rotation about q_i: the pose before (faded) and after, the
    vectors q_i p_e and q_i p_t, the angle α, and |p_e p_t| after it.

    Returns
    -------
    float
        |p_e p_t| after the rotation.
    """
    before, after = _as_chain_points(before), _as_chain_points(after)
    target = as_vector(target, 2, "target")
    if not 0 <= joint < len(before) - 1:
        raise ValueError(f"joint must be from 0 to {len(before) - 2}, got {joint}")
    q = before[joint]
    draw_chain(ax, before, ghost=True)
    names = [f"$q_{{{joint}}}$" if i == joint else "" for i in range(len(after) - 1)]
    draw_chain(ax, after, target, labels=names + ["$e$"])
    names = (f"$q_{{{joint}}} p_e$", f"$q_{{{joint}}} p_t$") if vector_labels else ("", "")
    draw_vector(ax, q, before[-1], names[0], PALETTE.effector, side=-1.0, style="--")
    draw_vector(ax, q, target, names[1], PALETTE.target)
    radius = 0.3 * min(np.linalg.norm(before[-1] - q), np.linalg.norm(target - q), 1.5)
    draw_angle(ax, q, before[-1] - q, target - q, r"$\alpha$", radius=max(radius, 0.12))
    if title:
        ax.set_title(title, fontsize=PALETTE.small_text + 1)
    return draw_distance(ax, after[-1], target)


# ----------------------------------------------------------------------- 3D
def tidy_axes_3d(ax3d, half_width: float = 1.5, center=(0.0, 0.0, 0.0),
                 elev: float = 22.0, azim: float = 35.0, zoom: float = 1.2) -> None:
    """A cube of view of the given half width, equal scales, no panes, a chosen view."""
    center = as_vector(center, 3, "center")
    setters = (ax3d.set_xlim, ax3d.set_ylim, ax3d.set_zlim)
    for setter, c in zip(setters, center, strict=True):
        setter(c - half_width, c + half_width)
    ax3d.set_box_aspect((1, 1, 1), zoom=zoom)
    ax3d.set_axis_off()
    ax3d.view_init(elev=elev, azim=azim)


def draw_frame_3d(ax3d, origin=(0.0, 0.0, 0.0), length: float = 1.2,
                  colors: Sequence[str] | None = None, width: float = 1.5) -> None:
    """Draw the frame Ox, Oy, Oz as three arrows from `origin` (`colors`: one per axis)."""
    origin = as_vector(origin, 3, "origin")
    names = (r"$\overrightarrow{Ox}$", r"$\overrightarrow{Oy}$", r"$\overrightarrow{Oz}$")
    colors = colors or (PALETTE.frame,) * 3
    for axis, name, color in zip(np.eye(3), names, colors, strict=True):
        draw_vector_3d(ax3d, origin, origin + length * axis, name, color, width=width)


def draw_vector_3d(ax3d, start, end, label: str = "", color: str | None = None,
                   width: float = 2.5) -> None:
    """Draw the vector from `start` to `end` in 3D, labelled just past its tip."""
    start, end = as_vector(start, 3, "start"), as_vector(end, 3, "end")
    color = color or PALETTE.frame
    ax3d.quiver(*start, *(end - start), color=color, lw=width, arrow_length_ratio=0.12)
    if label:
        tip = start + 1.12 * (end - start)
        ax3d.text(*tip, label, color=color, fontsize=PALETTE.text_size, ha="center",
                  va="center")


def draw_arc_3d(ax3d, center, a, b, label: str, radius: float = 0.4,
                color: str | None = None) -> None:
    """Draw the arc of the angle turning a onto b, about `center`, in 3D."""
    center = as_vector(center, 3, "center")
    color = color or PALETTE.angle
    arc = center + radius * arc_directions(as_vector(a, 3, "a"), as_vector(b, 3, "b"))
    ax3d.plot(*arc.T, color=color, lw=2.5)
    ax3d.quiver(*arc[-3], *(arc[-1] - arc[-3]), color=color, lw=2.5, arrow_length_ratio=1.5)
    ax3d.text(*(center + 1.35 * (arc[len(arc) // 2] - center)), label, color=color,
              fontsize=PALETTE.text_size, ha="center", va="center")


def draw_turn_3d(ax3d, center, axis, radius: float, label: str = "",
                 color: str | None = None) -> None:
    """Draw a circular arrow (¾ of a turn, right-hand rule) about `axis` through `center`."""
    center = as_vector(center, 3, "center")
    axis = _unit(as_vector(axis, 3, "axis"))
    e1 = _any_perpendicular(axis)
    e2 = np.cross(axis, e1)
    s = np.linspace(0.0, 1.5 * np.pi, 60)[:, None]
    ring = center + radius * (np.cos(s) * e1 + np.sin(s) * e2)
    color = color or PALETTE.angle
    ax3d.plot(*ring.T, color=color, lw=2.2)
    ax3d.quiver(*ring[-3], *(ring[-1] - ring[-3]), color=color, lw=2.2, arrow_length_ratio=2.0)
    if label:
        ax3d.text(*(center + 1.3 * radius * e1 - 0.3 * radius * e2), label, color=color,
                  fontsize=PALETTE.text_size, ha="center", va="center")


def draw_chain_3d(ax3d, points, target=None, labels: Sequence[str] | bool = True,
                  color: str | None = None) -> None:
    """Draw a 3D chain: bars, joint spheres q_i, effector e, and the target t (square).

    Parameters
    ----------
    points : array_like, shape (n + 1, 3)
        q_0, …, q_{n−1}, e.
    target : array_like, optional
        p_t.
    labels : bool or sequence of str
        As in :func:`draw_chain`.
    """
    points = _as_chain_points(points, dim=3)
    color = color or PALETTE.bar
    ax3d.plot(*points.T, color=color, lw=PALETTE.bar_width, solid_capstyle="round")
    ax3d.plot(*points[:-1].T, "o", ms=PALETTE.joint_size, mfc=PALETTE.joint_face, mec=color,
              mew=2.5)
    ax3d.plot(*points[-1], "o", ms=PALETTE.joint_size * 0.8, color=PALETTE.effector)
    if labels is not False:
        names = default_labels(len(points)) if labels is True else list(labels)
        reach = float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())
        for point, name in zip(points, names, strict=True):
            if name:
                ax3d.text(*(point + 0.07 * reach * np.array([0.6, -0.6, 1.0])), name,
                          fontsize=PALETTE.text_size, ha="center", color=PALETTE.bar)
    if target is not None:
        target = as_vector(target, 3, "target")
        ax3d.plot(*target, "s", ms=PALETTE.joint_size, mfc=PALETTE.target, mec="#8a2a06")
        ax3d.text(*(target + np.array([0.0, 0.0, 0.15])), "$t$", color=PALETTE.target,
                  fontsize=PALETTE.text_size, ha="center")


# ------------------------------------------------------------------ helpers
def _arrow(ax: Axes, start, end, color: str, width: float = 2.0, head: float = 16,
           style: str = "-", zorder: float = 7) -> None:
    ax.annotate("", xy=tuple(end), xytext=tuple(start), zorder=zorder,
                arrowprops=dict(arrowstyle="-|>", color=color, lw=width, shrinkA=0,
                                shrinkB=0, mutation_scale=head, linestyle=style))


def _as_chain_points(points, dim: int = 2) -> np.ndarray:
    array = np.asarray(points, dtype=float)
    if array.ndim != 2 or array.shape[1] != dim or array.shape[0] < 2 \
            or not np.all(np.isfinite(array)):
        raise ValueError(f"points must be a finite (n + 1, {dim}) array with n ≥ 1 "
                         f"(q_0 … q_{{n−1}}, e), got shape {array.shape}")
    return array


def _unit(v: np.ndarray) -> np.ndarray:
    norm = float(np.linalg.norm(v))
    return v / norm if norm > 1e-12 else v


def _perpendicular(v: np.ndarray) -> np.ndarray:
    """v turned by +90° (2D)."""
    return np.array([-v[1], v[0]])


def _any_perpendicular(v: np.ndarray) -> np.ndarray:
    """A unit vector ⟂ v (3D)."""
    helper = np.eye(3)[int(np.argmin(np.abs(v)))]
    return _unit(np.cross(v, helper))
