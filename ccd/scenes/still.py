"""A live chain scene as a still picture: what a rendering without widgets shows of it.

nbgrader's feedback page, nbconvert's HTML and a notebook viewed on a forge cannot draw the
scene's canvas (it needs the kernel and the browser's widget code). They show the output's
HTML instead, which :mod:`ccd.offline` makes this picture: the chain q_0 … e and the target
t as the scene drew them last, with |p_e p_t|, drawn by :mod:`ccd.drawing`.

Examples
--------
>>> png = chain_picture([[0, 0], [1, 0], [1.5, 0]], [1.0, 1.0])
>>> png[:4]
b'\\x89PNG'
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..drawing import draw_chain, draw_distance, tidy_axes, to_png
from ..drawing_3d import draw_chain_3d, tidy_axes_3d

STILL_SIZE = (4.2, 4.2)
"""Inches of the still picture (about the canvas's size on screen at :data:`STILL_DPI`)."""
STILL_DPI = 80


def chain_picture(points, target=None) -> bytes:
    """The PNG of a chain (points q_0 … e, 2D or 3D) and its target (if any), in a view
    that holds them all."""
    points = np.asarray(points, dtype=float)
    target = None if target is None else np.asarray(target, dtype=float)
    figure = Figure(figsize=STILL_SIZE)
    if points.shape[-1] == 3:
        ax3d = figure.add_axes((0, 0, 1, 1), projection="3d")
        draw_chain_3d(ax3d, points, target)
        every = np.vstack([points, target])
        low, high = every.min(axis=0), every.max(axis=0)
        tidy_axes_3d(ax3d, half_width=0.6 * float(np.max(high - low)) + 0.2,
                     center=(low + high) / 2, azim=-60.0, zoom=1.3)
    else:
        ax = figure.add_axes((0.02, 0.02, 0.96, 0.96))
        draw_chain(ax, points, target)
        if target is not None:
            draw_distance(ax, points[-1], target)
        tidy_axes(ax, [points] if target is None else [points, target], margin=0.5)
    return to_png(figure, dpi=STILL_DPI)
