"""The target sliders of a chain scene, kept in step with a target the keys move.

The page moves the target itself, in the animation frame of the key press, the slider drag
or the pointer drag, and sets the sliders' handles and readouts to the target it draws
(``static/scene.js``); it sends each move to the kernel through the canvas, numbered
(:mod:`ccd.scenes.canvas`). So a slider value coming from the browser is never taken for
the student's move here (the canvas brought it already, in its place among the keys): only
a value set in the kernel (``scene.sliders[0].value = 1.0`` in a cell) is.

The kernel's own slider values follow the keys' target in a frame of their own,
:data:`AFTER_RELEASE` seconds after the key is let go, or, while a key is held,
:data:`SLIDER_PERIOD` seconds after the first key that left them behind: a slider update
arriving with a key's frame costs the browser more than drawing that frame.
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import Callable, Sequence

import ipywidgets
import numpy as np

from ..messages import say
from .base import widened

SLIDER_PERIOD = 0.25
"""While a key is held, the sliders follow the keys' target this long (seconds) after the
first key that left them behind: four times a second."""
AFTER_RELEASE = 0.05
"""The sliders follow this long (seconds) after the key that moved the target is let go."""
SLIDER_STEP = 0.01
"""The sliders' step."""


class TargetSliders:
    """One slider per coordinate of the target, and when they must follow the keys.

    Parameters
    ----------
    target : sequence of float
        Where the target starts (2 or 3 coordinates).
    bound : float
        The sliders go from −bound to bound.
    on_move : callable
        Called with ``(axis, value)`` when the student moves a slider.
    width : int
        Each slider's width in pixels (that of the scene's canvas).
    clock : callable, optional
        Seconds, monotonic (tests give their own).

    Examples
    --------
    >>> moves = []
    >>> sliders = TargetSliders([1.0, 0.5], 3.0, lambda axis, value: moves.append((axis, value)))
    >>> sliders.widgets[1].value = -0.5          # set in a cell of the notebook
    >>> moves
    [(1, -0.5)]
    >>> sliders.follow([1.2, 0.0])               # the scene sets them to its target
    >>> [s.value for s in sliders.widgets], moves
    ([1.2, 0.0], [(1, -0.5)])
    """

    def __init__(self, target: Sequence[float], bound: float,
                 on_move: Callable[[int, float], None], width: int = 640,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.widgets = [
            widened(ipywidgets.FloatSlider(
                value=float(np.clip(v, -bound, bound)), min=-bound, max=bound, step=SLIDER_STEP,
                description=say("scenes.chain.slider_target", axis=axis),
                continuous_update=True, readout_format=".2f"), width)
            for axis, v in zip("xyz", target, strict=False)
        ]
        self._on_move = on_move
        self._clock = clock
        self._setting = False
        self._behind_since: float | None = None  # behind the keys' target since then
        self._released_at: float | None = None  # the key let go then
        for axis, slider in enumerate(self.widgets):
            slider.observe(lambda change, axis=axis: self._changed(axis, change["new"]),
                           names="value")

    @property
    def behind(self) -> bool:
        """True while the keys have moved the target since the sliders last followed it."""
        return self._behind_since is not None

    def keys_moved(self) -> None:
        """A key has just moved the target: the sliders are behind it from now on."""
        self._released_at = None
        if self._behind_since is None:
            self._behind_since = self._clock()

    def keys_released(self) -> None:
        """The key that moved the target is let go: follow it :data:`AFTER_RELEASE` from
        now."""
        if self._behind_since is not None:
            self._released_at = self._clock()

    def wait(self) -> float | None:
        """Seconds until the sliders, behind, should follow (0: now), or None when they
        are not behind."""
        if self._behind_since is None:
            return None
        now = self._clock()
        wait = SLIDER_PERIOD - (now - self._behind_since)
        if self._released_at is not None:
            wait = min(wait, AFTER_RELEASE - (now - self._released_at))
        return max(0.0, wait)

    def due(self) -> bool:
        """True when the sliders, behind, should follow now: the key was let go
        :data:`AFTER_RELEASE` ago, or they have waited :data:`SLIDER_PERIOD` since the keys
        left them behind."""
        return self.wait() == 0.0

    def follow_if_due(self, target: Sequence[float]) -> None:
        """Follow `target` if the sliders should now (see :meth:`due`)."""
        if self.due():
            self.follow(target)

    def follow_later(self, target: Callable[[], Sequence[float]],
                     guard: Callable[[Callable], Callable] = lambda callback: callback) -> None:
        """Follow the target `target()` gives when the sliders are due (:meth:`wait`), on
        the running event loop (through `guard`, the scene's guard of its callbacks); at
        once where no event loop runs (plain Python, tests)."""
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:  # nothing to wait for
            self.follow(target())
            return
        wait = self.wait()
        if wait is not None:  # by then, the sliders are due (or have followed already)
            loop.call_later(wait, guard(lambda: self.follow_if_behind(target())))

    def follow_if_behind(self, target: Sequence[float]) -> None:
        """Follow `target` if the keys have moved it since the sliders last did."""
        if self.behind:
            self.follow(target)

    def follow(self, target: Sequence[float], skip: int | None = None) -> None:
        """Set the sliders to `target` (all but the slider `skip`, which the student holds)."""
        self._behind_since = self._released_at = None
        self._setting = True
        try:
            for axis, (slider, value) in enumerate(zip(self.widgets, target, strict=True)):
                if axis != skip:
                    slider.value = float(np.clip(value, slider.min, slider.max))
        finally:
            self._setting = False

    def _changed(self, axis: int, value: float) -> None:
        if self._setting or from_browser(self.widgets[axis]):
            return  # set here, or the page's (its canvas sent the move, in order)
        self._on_move(axis, value)


def from_browser(widget: ipywidgets.Widget, name: str = "value") -> bool:
    """True while `widget`'s trait `name` changes because a browser sent it (ipywidgets
    locks the property while its observers run).

    Examples
    --------
    >>> slider = ipywidgets.FloatSlider()
    >>> seen = []
    >>> slider.observe(lambda change: seen.append(from_browser(slider)), names="value")
    >>> slider.value = 0.5                       # set in the kernel
    >>> slider.set_state({"value": 0.25})        # what a browser's update does
    >>> seen
    [False, True]
    """
    return name in getattr(widget, "_property_lock", {})
