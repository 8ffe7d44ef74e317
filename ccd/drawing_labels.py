"""Moving the labels of a finished figure off one another (and off its joints and lines).

When joints bunch up (the last rotations of CCD, a target next to the effector), the
labels :mod:`ccd.drawing` puts beside each point fall on one another:
:func:`spread_labels` gives each label the least crowded of a few places around its
point, on the screen, once the figure is laid out.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.text import Annotation, Text

__all__ = ["LABEL_GAP", "label_centre", "spread_labels"]

LABEL_GAP = 18.0
"""The least distance, in points, between the centres of two labels (about a line of text)."""


def spread_labels(figure: Figure, gap: float = LABEL_GAP, passes: int = 2) -> None:
    """Move the labels of every 2D Axes of `figure` off one another, off the joints,
    effectors and targets, and off the bars and vectors, where they can.

    Each label tries a few places around its point (at the distance it was put) and
    takes the least crowded, on the screen: two labels want their centres `gap` points
    apart, a label wants 0.7 `gap` from a marker or a line. Labels in Axes coordinates
    (such as the |p_e p_t| box) stay. Call it when the figure is complete: it lays the
    figure out first.

    Examples
    --------
    >>> figure = Figure(figsize=(2, 2))
    >>> ax = figure.subplots()
    >>> labels = [ax.text(0.5, 0.5, "a"), ax.text(0.5, 0.5, "b")]
    >>> spread_labels(figure)
    >>> labels[0].get_position() != labels[1].get_position()
    True
    """
    if figure.get_layout_engine() is not None:
        figure.get_layout_engine().execute(figure)
    for ax in figure.axes:
        if ax.name == "rectilinear":
            _spread_axes_labels(ax, gap * figure.dpi / 72.0, passes)


def _spread_axes_labels(ax: Axes, gap: float, passes: int) -> None:
    labels = [t for t in ax.texts if t.get_text() and _is_movable(t)]
    obstacles = np.vstack([_marker_centres(ax), *_line_samples(ax, gap / 4)])
    centres = np.array([label_centre(ax, label) for label in labels]).reshape(-1, 2)
    for _ in range(passes):
        for k, label in enumerate(labels):
            others = np.delete(centres, k, axis=0)
            options = _candidates(ax, label, centres[k], gap)
            cost = (_crowding(options, others, gap) + _crowding(options, obstacles, 0.7 * gap)
                    + 0.002 * np.sum((options - centres[k]) ** 2, axis=1))
            centres[k] = options[int(np.argmin(cost))]
    for label, centre in zip(labels, centres, strict=True):
        _move_label(ax, label, centre)


def _candidates(ax: Axes, label: Text, centre: np.ndarray, gap: float) -> np.ndarray:
    """Places a label may take: around its point at the same distance (an annotation),
    or near where it is (a text); where it is comes first."""
    turns = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
    around = np.column_stack([np.cos(turns), np.sin(turns)])
    if isinstance(label, Annotation):
        point = ax.transData.transform(label.xy)
        radius = max(float(np.linalg.norm(centre - point)), gap)
        return np.vstack([centre, point + radius * around])
    return np.vstack([centre, centre + 0.5 * gap * around, centre + gap * around])


def _crowding(options: np.ndarray, others: np.ndarray, gap: float) -> np.ndarray:
    """For each option, the sum of the squared overlaps (distances short of `gap`)."""
    if not len(others):
        return np.zeros(len(options))
    distance = np.linalg.norm(options[:, None, :] - others[None, :, :], axis=2)
    return np.sum(np.clip(gap - distance, 0.0, None) ** 2, axis=1)


def label_centre(ax: Axes, label: Text) -> np.ndarray:
    """Where a label placed in data coordinates (or offset from a data point) is centred
    on the screen, in pixels."""
    if isinstance(label, Annotation):
        offset = np.asarray(label.xyann, dtype=float) * ax.figure.dpi / 72.0
        return ax.transData.transform(label.xy) + offset
    return ax.transData.transform(label.get_position())


def _is_movable(label: Text) -> bool:
    if isinstance(label, Annotation):
        return label.xycoords == "data" and label.anncoords == "offset points"
    return label.get_transform() == label.axes.transData


def _move_label(ax: Axes, label: Text, centre: np.ndarray) -> None:
    if isinstance(label, Annotation):
        offset = centre - ax.transData.transform(label.xy)
        label.xyann = tuple(offset * 72.0 / ax.figure.dpi)
    else:
        label.set_position(tuple(ax.transData.inverted().transform(centre)))


def _marker_centres(ax: Axes) -> np.ndarray:
    """On the screen, the joints, effectors, targets and mounts drawn as markers."""
    found = [line.get_transform().transform(line.get_xydata()) for line in ax.lines
             if line.get_marker() in ("o", "s", "^", "_")]
    return np.vstack(found) if found else np.empty((0, 2))


def _line_samples(ax: Axes, step: float) -> list[np.ndarray]:
    """On the screen, points every `step` pixels along each bar, arc, arrow and edge
    of a patch (the workspace's circles)."""
    paths = [line.get_xydata() for line in ax.lines
             if line.get_linestyle() not in ("None", "") and line.get_transform() == ax.transData]
    paths += [np.array([t.xyann, t.xy], dtype=float) for t in ax.texts
              if isinstance(t, Annotation) and not t.get_text() and t.anncoords == "data"]
    screen = [ax.transData.transform(path) for path in paths if len(path)]
    for patch in ax.patches:
        if patch.get_linewidth() > 0:
            screen += patch.get_transform().transform_path(patch.get_path()).to_polygons()
    return [_sample_path(path, step) for path in screen]


def _sample_path(path: np.ndarray, step: float) -> np.ndarray:
    pieces = [path[:1]]
    for a, b in zip(path[:-1], path[1:], strict=True):
        count = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        pieces.append(a + np.linspace(0.0, 1.0, count + 1)[1:, None] * (b - a))
    return np.vstack(pieces)
