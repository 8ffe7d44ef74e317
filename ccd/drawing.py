"""Drawing the course's pictures of chains on matplotlib Axes (nothing interactive here).

Every function draws on an Axes it is given and keeps no state, like three.js'
``CCDIKHelper`` beside its solver: the chain model (:mod:`ccd.chain`) computes,
this module only draws. Every colour and size comes from :data:`ccd.palette.PALETTE`
(the scenes use the same); labels use the session's notation (q_i, e, t, θ_i, α, p_e, p_t).
The watch is drawn by :mod:`ccd.drawing_watch`, chains in 3D by :mod:`ccd.drawing_3d`, and
:mod:`ccd.drawing_labels` moves the labels of a finished figure off one another.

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

import base64
import html
import io
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Annulus, Circle
from matplotlib.transforms import offset_copy

from .chain import Chain
from .geometry import (
    ZERO_LENGTH,
    any_perpendicular,
    as_vector,
    distance_between,
    perpendicular,
    unit,
)
from .messages import DECIMAL_MARKS, language, say
from .palette import PALETTE

#: The colours of :data:`PALETTE` that only the figures use, by name.
EXTRA_COLOURS = {name: getattr(PALETTE, name) for name in (
    "message_paper",  # the paper of a message shown instead of a figure
    "dial_edge",  # the rim, marks and numbers of the watch (as in the scene)
    "pose_2", "pose_3", "pose_4",  # Figure 6: the second to fourth poses (the first is `bar`)
    "axis_x", "axis_y", "axis_z",  # Figure 7: the axes Ox, Oy, Oz and the rotations about them
)}

__all__ = [
    "EXTRA_COLOURS", "PALETTE", "AltImage", "CourseFigure", "Workspace", "any_perpendicular",
    "arc_directions", "as_chain_points", "default_labels", "distance_between", "draw_angle",
    "draw_chain", "draw_distance", "draw_frame", "draw_rotation", "draw_target", "draw_vector",
    "draw_workspace", "perpendicular", "tidy_axes", "to_png", "unit", "workspace_radii",
]


@dataclass(frozen=True)
class Workspace:
    """The reachable annulus of a chain: radii about the root q_0."""

    inner: float
    outer: float


# ---------------------------------------------------------------- PNG export
def to_png(figure: Figure, dpi: float = 100) -> bytes:
    """The PNG image of a matplotlib `figure`, whatever the backend (no pyplot needed).

    Examples
    --------
    >>> to_png(Figure(figsize=(1, 1)))[:4]
    b'\\x89PNG'
    """
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi)
    return buffer.getvalue()


@dataclass(frozen=True)
class AltImage:
    """A PNG image and its alternative text: a sentence saying what it shows, for a reader
    who cannot see it (a screen reader reads it; ``nbconvert`` keeps it in the ``alt`` of
    the exported ``<img>``).

    A notebook shows it as HTML (``<img alt=…>``), and as its sentence where only text can
    be shown.

    Examples
    --------
    >>> image = AltImage(to_png(Figure(figsize=(1, 1))), 'An empty "square"')
    >>> image._repr_mimebundle_()["text/html"].endswith('alt="An empty &quot;square&quot;">')
    True
    """

    png: bytes
    alt: str

    def _repr_mimebundle_(self, include=None, exclude=None) -> dict[str, str]:
        source = "data:image/png;base64," + base64.b64encode(self.png).decode("ascii")
        html_image = f'<img src="{source}" alt="{html.escape(self.alt, quote=True)}">'
        return {"text/html": html_image, "text/plain": self.alt}


class CourseFigure(Figure):
    """A matplotlib Figure that shows itself as a PNG with its alternative text `alt` in a
    notebook (:class:`AltImage`), whatever the backend.

    The course's figures are built without pyplot; this display lets Jupyter show them
    even when no matplotlib backend was set up. Each figure of the course sets `alt` to a
    sentence, in the notebook's language, saying what it shows (without one, its titles).

    Examples
    --------
    >>> CourseFigure(figsize=(1, 1))._repr_png_()[:4]
    b'\\x89PNG'
    >>> figure = CourseFigure(alt="A watch showing 2:15")
    >>> figure.image().alt
    'A watch showing 2:15'
    """

    def __init__(self, *args, alt: str = "", **kwargs) -> None:
        super().__init__(*args, **kwargs)
        # Its own Agg canvas keeps one renderer for the layout (spread_labels) and the
        # PNG: the texts' sizes (mathtext) are measured once, not again for the picture.
        FigureCanvasAgg(self)
        self.alt = alt

    def _repr_png_(self) -> bytes:
        return to_png(self)

    def alt_text(self) -> str:
        """`alt`, or else the titles of the figure and of its axes."""
        titles = [self.get_suptitle(), *(ax.get_title() for ax in self.axes)]
        return self.alt or "; ".join(t for t in titles if t)

    def tell(self, sentence: str) -> None:
        """Add `sentence` (e.g. why a panel shows a message) to the alternative text."""
        self.alt = f"{self.alt_text()} {sentence}".strip()

    def image(self) -> AltImage:
        """The figure as an :class:`AltImage`."""
        return AltImage(to_png(self), self.alt_text())

    def _ipython_display_(self) -> None:
        from IPython.display import display  # only where a notebook shows the figure

        display(self.image()._repr_mimebundle_(), raw=True)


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
    points = as_chain_points(points)
    edge = PALETTE.ghost if ghost else (color or PALETTE.bar_edge)
    color = PALETTE.ghost if ghost else (color or PALETTE.bar)
    zorder = 3 if ghost else 6
    ax.plot(points[:, 0], points[:, 1], color=color, lw=PALETTE.bar_width,
            solid_capstyle="round", zorder=zorder, label=legend)
    if root_mount and not ghost:
        _draw_mount(ax, points)
    _draw_joints(ax, points, edge, ghost, zorder)
    if labels is not False and not ghost:
        names = default_labels(len(points)) if labels is True else list(labels)
        _label_points(ax, points, names, target)
    if target is not None:
        draw_target(ax, target, effector=points[-1], ghost=ghost)


def _draw_joints(ax: Axes, points: np.ndarray, edge: str, ghost: bool, zorder: int) -> None:
    size = PALETTE.joint_size * (0.8 if ghost else 1.0)
    ax.plot(points[:-1, 0], points[:-1, 1], "o", ms=size, mfc=PALETTE.joint_face,
            mec=edge, mew=2.5, zorder=zorder + 1)
    face, rim = (PALETTE.ghost, PALETTE.ghost) if ghost else (PALETTE.effector,
                                                             PALETTE.effector_edge)
    ax.plot(*points[-1], "o", ms=size * 0.8, mfc=face, mec=rim, mew=1.5, zorder=zorder + 1)


def _draw_mount(ax: Axes, points: np.ndarray) -> None:
    """A small triangle and its ground line under the root q_0 (fixed size on screen)."""
    root = points[0]
    for dy, marker, size in ((-9, "^", 17), (-17, "_", 30)):
        shifted = offset_copy(ax.transData, fig=ax.figure, y=dy, units="points")
        ax.plot(*root, marker=marker, ms=size, color=PALETTE.root, mew=3, ls="",
                transform=shifted, zorder=5)


def _label_points(ax: Axes, points: np.ndarray, names: Sequence[str], target=None) -> None:
    if len(names) != len(points):
        raise ValueError(say("figures.drawing.one_name_per_point", points=len(points),
                             names=len(names)))
    directions = _label_directions(points)
    if target is not None:
        directions[-1] = _dodge(directions[-1], np.asarray(target, float) - points[-1])
    for point, name, away in zip(points, names, directions, strict=True):
        if name:
            ax.annotate(name, point, xytext=22 * away, textcoords="offset points",
                        ha="center", va="center", fontsize=PALETTE.text_size,
                        color=PALETTE.effector if name == "$e$" else PALETTE.text, zorder=9)


def _label_directions(points: np.ndarray) -> np.ndarray:
    """For each point, a unit direction pointing away from its bars."""
    bars = np.diff(points, axis=0)
    bars = bars / np.linalg.norm(bars, axis=1)[:, None]
    away = np.empty_like(points)
    away[0] = unit(-bars[0] + 0.6 * perpendicular(bars[0]))
    away[-1] = bars[-1]
    for i in range(1, len(points) - 1):
        bend = bars[i - 1] - bars[i]
        away[i] = unit(bend) if np.linalg.norm(bend) > 1e-3 else -perpendicular(bars[i])
    return away


def _dodge(away: np.ndarray, to_target: np.ndarray) -> np.ndarray:
    """Turn the effector's label away from a target that sits where the label would."""
    distance = float(np.linalg.norm(to_target))
    if distance < ZERO_LENGTH or (distance < 1.0 and away @ to_target > 0.5 * distance):
        return -perpendicular(away) if distance < ZERO_LENGTH else -perpendicular(unit(to_target))
    return away


def draw_target(ax: Axes, target, effector=None, ghost: bool = False,
                label: str = "$t$") -> None:
    """Draw the target t as a square, labelled away from the effector if it is close."""
    target = as_vector(target, 2, "target")
    ax.plot(*target, "s", ms=PALETTE.joint_size, mfc=PALETTE.target,
            mec=PALETTE.target_edge, mew=1.5, alpha=0.35 if ghost else 1.0, zorder=8)
    if ghost or not label:
        return
    shift = np.array([0.7, 0.7])
    if effector is not None and distance_between(effector, target) >= ZERO_LENGTH:
        shift = unit(target - np.asarray(effector, dtype=float))
    ax.annotate(label, target, xytext=22 * shift, textcoords="offset points", ha="center",
                va="center", fontsize=PALETTE.text_size, color=PALETTE.target, zorder=9)


def draw_distance(ax: Axes, effector, target, where=(0.98, 0.98)) -> float:
    """Draw the segment p_e p_t (dotted) and write |p_e p_t| in a corner; return it."""
    effector, target = as_vector(effector, 2, "effector"), as_vector(target, 2, "target")
    distance = distance_between(effector, target)
    ax.plot(*np.transpose([effector, target]), ":", color=PALETTE.target, lw=2, zorder=4)
    shown = f"{distance:.3f}" if distance >= 0.01 else f"{distance:.1e}"
    if DECIMAL_MARKS[language()] == ",":  # French: a decimal comma, unspaced in mathtext
        shown = shown.replace(".", "{,}")
    ax.text(*where, rf"$|p_e p_t| = {shown}$", transform=ax.transAxes,
            fontsize=PALETTE.small_text + 1, color=PALETTE.text, ha="right", va="top",
            bbox=dict(boxstyle="round", facecolor=PALETTE.paper, edgecolor=PALETTE.ghost))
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
    a, b = unit(np.asarray(a, dtype=float)), unit(np.asarray(b, dtype=float))
    middle = a + b
    if np.linalg.norm(middle) < ZERO_LENGTH:
        middle = perpendicular(a) if a.size == 2 else any_perpendicular(a)
    middle = unit(middle)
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
    if min(np.linalg.norm(a), np.linalg.norm(b)) < ZERO_LENGTH:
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
    if label and np.linalg.norm(end - start) >= ZERO_LENGTH:
        normal = side * perpendicular(unit(end - start))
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
    chain = Chain.straight(lengths)
    longest = float(chain.lengths.max())
    return Workspace(inner=max(0.0, 2.0 * longest - chain.reach), outer=chain.reach)


def draw_workspace(ax: Axes, lengths, root=(0.0, 0.0), label: str | None = None) -> Workspace:
    """Shade the reachable workspace of a chain of bars `lengths` rooted at `root`."""
    radii = workspace_radii(lengths)
    root = as_vector(root, 2, "root")
    style = dict(facecolor=PALETTE.workspace, edgecolor=PALETTE.workspace_edge, lw=1.8,
                 ls="--", zorder=0, label=label)
    if radii.inner >= ZERO_LENGTH:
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
    before, after = as_chain_points(before), as_chain_points(after)
    target = as_vector(target, 2, "target")
    if not 0 <= joint < len(before) - 1:
        raise ValueError(say("figures.drawing.joint_range", last=len(before) - 2, joint=joint))
    q = before[joint]
    draw_chain(ax, before, ghost=True)
    names = [f"$q_{{{joint}}}$" if i == joint else "" for i in range(len(after) - 1)]
    draw_chain(ax, after, target, labels=names + ["$e$"])
    names = (f"$q_{{{joint}}} p_e$", f"$q_{{{joint}}} p_t$") if vector_labels else ("", "")
    draw_vector(ax, q, before[-1], names[0], PALETTE.effector, side=-1.0, style="--")
    draw_vector(ax, q, target, names[1], PALETTE.target)
    radius = 0.3 * min(distance_between(q, before[-1]), distance_between(q, target), 1.5)
    draw_angle(ax, q, before[-1] - q, target - q, r"$\alpha$", radius=max(radius, 0.12))
    if title:
        ax.set_title(title, fontsize=PALETTE.small_text + 1)
    return draw_distance(ax, after[-1], target)


# ------------------------------------------------------------------ helpers
def _arrow(ax: Axes, start, end, color: str, width: float = 2.0, head: float = 16,
           style: str = "-", zorder: float = 7) -> None:
    ax.annotate("", xy=tuple(end), xytext=tuple(start), zorder=zorder,
                arrowprops=dict(arrowstyle="-|>", color=color, lw=width, shrinkA=0,
                                shrinkB=0, mutation_scale=head, linestyle=style))


def as_chain_points(points, dim: int = 2) -> np.ndarray:
    """`points` as a finite ``(n + 1, dim)`` float array, n ≥ 1, or a ValueError."""
    array = np.asarray(points, dtype=float)
    if array.ndim != 2 or array.shape[1] != dim or array.shape[0] < 2 \
            or not np.all(np.isfinite(array)):
        raise ValueError(say("figures.drawing.chain_points", dim=dim, shape=array.shape))
    return array
