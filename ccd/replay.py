"""Replaying CCD rotation by rotation: a small widget (slider + previous/next).

:class:`RotationReplay` shows one panel per recorded rotation (the joint q_i,
the vectors q_i p_e and q_i p_t, the angle α, and |p_e p_t| after it), drawn
with :mod:`ccd.drawing` into an ``Output`` as a PNG image, whatever the
matplotlib backend. :func:`replay_step` records the student's ``ccd_step_2d``
on a :class:`~ccd.recording.RecordingChain` and replays it.

Examples
--------
>>> replay = replay_figure_9()
>>> replay.n_rotations
6
>>> replay.slider.value = 3
>>> replay.label.value
'rotation 3 of 6: q₀, α = 61.9°'
"""

from __future__ import annotations

import html
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

from . import time_policy
from .chain import Chain
from .drawing import PALETTE, AltImage, draw_chain, draw_distance, draw_rotation, tidy_axes, to_png
from .geometry import as_vector
from .messages import say
from .offline import OfflineNotice
from .recording import RecordingChain, Rotation
from .sandbox import call_student

REPLAY_DPI = 90
"""Resolution of a replay's panel (a little smaller than a figure's)."""

_SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


class RotationReplay(OfflineNotice, widgets.VBox):
    """A slider "rotation k of N", previous/next buttons, and the panel of rotation k.

    Parameters
    ----------
    rotations : sequence of Rotation
        Recorded rotations of a 2D chain (``ccd.recording.Rotation``).
    target : array_like
        p_t.
    start : array_like, optional
        The initial points, needed only when `rotations` is empty.

    Rotation 0 is the initial pose.
    """

    offline_name_key = "student.offline.replay"

    def __init__(self, rotations: Sequence[Rotation], target, start=None) -> None:
        self.rotations = list(rotations)
        self.target = as_vector(target, 2, "target")
        if not self.rotations and start is None:
            raise ValueError(say("student.replay.no_start"))
        self.start = np.array(self.rotations[0].before if self.rotations else start, float)
        n = len(self.rotations)
        self.slider = widgets.IntSlider(value=0, min=0, max=n,
                                        description=say("student.replay.slider"),
                                        continuous_update=True)
        self.previous = widgets.Button(description=say("student.replay.previous"),
                                       layout={"width": "110px"})
        self.next = widgets.Button(description=say("student.replay.next"),
                                   layout={"width": "110px"})
        self.label = widgets.Label()
        self.output = widgets.Output()
        self.previous.on_click(lambda _: self._step(-1))
        self.next.on_click(lambda _: self._step(+1))
        self.slider.observe(lambda change: self.show(change["new"]), names="value")
        controls = widgets.HBox([self.previous, self.slider, self.next, self.label])
        super().__init__([controls, self.output])
        self.show(0)

    @property
    def n_rotations(self) -> int:
        """N, the number of recorded rotations."""
        return len(self.rotations)

    def _step(self, delta: int) -> None:
        self.slider.value = int(np.clip(self.slider.value + delta, 0, self.n_rotations))

    def figure(self, k: int) -> Figure:
        """The panel of rotation k (0: the initial pose), as a matplotlib Figure."""
        if not 0 <= k <= self.n_rotations:
            raise ValueError(say("student.replay.k_range", count=self.n_rotations, k=k))
        fig = Figure(figsize=(6.5, 5), layout="constrained")
        ax = fig.subplots()
        view = [self.start, self.target] + [r.after for r in self.rotations]
        if k == 0:
            draw_chain(ax, self.start, self.target)
            draw_distance(ax, self.start[-1], self.target)
        else:
            r = self.rotations[k - 1]
            draw_rotation(ax, r.before, r.after, r.joint, self.target)
        ax.set_title(self._caption(k), fontsize=PALETTE.text_size)
        tidy_axes(ax, view, margin=0.35)
        return fig

    def _caption(self, k: int) -> str:
        if k == 0:
            return say("student.replay.initial", count=self.n_rotations)
        r = self.rotations[k - 1]
        joint = str(r.joint).translate(_SUBSCRIPTS)
        return say("student.replay.rotation", k=k, count=self.n_rotations, joint=joint,
                   angle=float(np.degrees(r.angle)))

    def show(self, k: int) -> None:
        """Show rotation k in the Output (as a PNG image) and in the label."""
        self.label.value = self._caption(k)
        self.output.outputs = ()
        image = AltImage(to_png(self.figure(k), dpi=REPLAY_DPI), self.alt_text(k))
        self._shown = image.png
        self.output.append_display_data(image)

    def offline_picture(self) -> bytes:
        """The panel shown now, as a PNG: what a static rendering of the notebook shows."""
        return self._shown

    def alt_text(self, k: int) -> str:
        """What the panel of rotation k shows, in one sentence (its alternative text)."""
        key = "figures.alt.replay_initial" if k == 0 else "figures.alt.replay_rotation"
        return say(key, caption=self._caption(k))


def replay_figure_9() -> RotationReplay:
    """The replay of Figure 9: the 6 recorded rotations of two sweeps over q_2, q_1, q_0."""
    from .figures import FIGURE_9_TARGET, figure_9_rotations

    return RotationReplay(figure_9_rotations(), FIGURE_9_TARGET)


def replay_step(step: Callable, chain: Chain, target,
                sweeps: int = 2) -> RotationReplay | ReplayMessage:
    """Run the student's ``ccd_step_2d`` `sweeps` times and replay its rotations.

    Each sweep calls ``step(chain, target, n − 1)`` on a recording copy of
    `chain` (which is not moved). If the step is unwritten or raises, a
    :class:`ReplayMessage` says so instead (calm when it is only not written yet).
    """
    if isinstance(sweeps, bool) or not isinstance(sweeps, int) or sweeps < 1:
        raise ValueError(say("student.replay.sweeps", got=repr(sweeps)))
    target = as_vector(target, 2, "target")
    recording = RecordingChain.recording(chain)
    for _ in range(sweeps):
        outcome = call_student(step, recording, target.copy(), recording.n_joints - 1,
                               limit=time_policy.REPLAY_STEP)
        if not outcome.ok:
            return ReplayMessage(outcome.error.summary,
                                 calm=outcome.error.not_implemented)
    if not recording.rotations:
        name = getattr(step, "__name__", None) or say("student.replay.the_step")
        return ReplayMessage(say("student.replay.no_rotation", function=name))
    return RotationReplay(recording.rotations, target, start=chain.points)


@dataclass(frozen=True)
class ReplayMessage:
    """What the replay shows instead of the rotations: calm blue when the step is only not
    written yet (as the checks and the scenes say it), red when it went wrong.

    Not a widget: a notebook saved and opened again still shows it.

    Examples
    --------
    >>> ReplayMessage("ccd_step_2d is not implemented yet", calm=True)
    ccd_step_2d is not implemented yet
    """

    text: str
    calm: bool = False

    def __repr__(self) -> str:
        return self.text

    def _repr_html_(self) -> str:
        colour = PALETTE.calm if self.calm else PALETTE.error
        style = (f"color:{colour};border-left:5px solid {colour};padding:8px 12px;"
                 f"background:color-mix(in srgb, {colour} 10%, white);font-size:15px;"
                 "max-width:640px")
        return f'<div style="{style}">{html.escape(self.text)}</div>'
