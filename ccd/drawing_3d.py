"""Drawing the course's pictures in 3D on matplotlib's 3D Axes (notebook 04, §1.3).

The 3D counterparts of :mod:`ccd.drawing`: a chain, the frame (Ox, Oy, Oz), vectors,
the arc of an angle and the turn about an axis; every colour from
:data:`ccd.palette.PALETTE`.

Examples
--------
>>> from matplotlib.figure import Figure
>>> ax3d = Figure().add_subplot(projection="3d")
>>> draw_chain_3d(ax3d, [[0, 0, 0], [1, 0, 0], [1, 1, 1]], target=(0, 1, 1))
>>> sorted(t.get_text() for t in ax3d.texts)
['$e$', '$q_{0}$', '$q_{1}$', '$t$']
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .drawing import arc_directions, as_chain_points, default_labels
from .geometry import any_perpendicular, as_vector, unit
from .messages import say
from .palette import PALETTE

__all__ = ["draw_arc_3d", "draw_chain_3d", "draw_frame_3d", "draw_turn_3d", "draw_vector_3d",
           "tidy_axes_3d"]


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
    axis = unit(as_vector(axis, 3, "axis"))
    e1 = any_perpendicular(axis)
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
        As in :func:`ccd.drawing.draw_chain`.
    """
    points = as_chain_points(points, dim=3)
    edge = color or PALETTE.bar_edge
    color = color or PALETTE.bar
    ax3d.plot(*points.T, color=color, lw=PALETTE.bar_width, solid_capstyle="round")
    ax3d.plot(*points[:-1].T, "o", ms=PALETTE.joint_size, mfc=PALETTE.joint_face, mec=edge,
              mew=2.5)
    ax3d.plot(*points[-1], "o", ms=PALETTE.joint_size * 0.8, mfc=PALETTE.effector,
              mec=PALETTE.effector_edge)
    if labels is not False:
        _label_points_3d(ax3d, points, labels)
    if target is not None:
        target = as_vector(target, 3, "target")
        ax3d.plot(*target, "s", ms=PALETTE.joint_size, mfc=PALETTE.target,
                  mec=PALETTE.target_edge)
        ax3d.text(*(target + np.array([0.0, 0.0, 0.15])), "$t$", color=PALETTE.target,
                  fontsize=PALETTE.text_size, ha="center")


def _label_points_3d(ax3d, points: np.ndarray, labels: Sequence[str] | bool) -> None:
    """Name the points just above them, by a fixed share of the chain's extent."""
    names = default_labels(len(points)) if labels is True else list(labels)
    if len(names) != len(points):
        raise ValueError(say("figures.drawing.one_name_per_point", points=len(points),
                             names=len(names)))
    extent = float(np.ptp(points, axis=0).max())
    for point, name in zip(points, names, strict=True):
        if name:
            colour = PALETTE.effector if name == "$e$" else PALETTE.text
            ax3d.text(*(point + 0.09 * extent * np.array([0.6, -0.6, 1.0])), name,
                      fontsize=PALETTE.text_size, ha="center", color=colour)
