"""The target sliders of a chain scene, kept in step with a target the keys move.

The keys move the target t at once (the canvas shows it in the next frame); the
sliders "target x/y/z" follow in a frame of their own, :data:`AFTER_RELEASE` seconds
after the key is let go (the canvas has drawn its answer by then, and the next key
press is still to come), or, while a key is held, :data:`SLIDER_PERIOD` seconds after the
first key that left them behind: a slider update arriving with a key's frame costs the
browser more than drawing that frame. Held (auto-repeat at about 30 Hz, one
:data:`~ccd.scenes.chain_controls.KEY_STEP` each), the sliders are never more than about
eight steps (0.40) behind t, and land on it once the key is released. A value the browser
sends back (one set here in the last :data:`ECHO_WINDOW` seconds, rounded to the slider's
step) is not taken for the student's move: the browser holds its updates back while the
kernel is busy, so an echo may come back after a newer value was set.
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
ECHO_WINDOW = 2.0
"""Seconds during which a value set here, coming back from the browser, is its echo."""
SLIDER_STEP = 0.01
"""The sliders' step; a slider value within half a step of the one last set here is
that value coming back from the browser (rounded to the step), not the student's move."""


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
    >>> sliders.widgets[1].value = -0.5          # the student drags "target y"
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
        # the values set from here (or moved to by the student), with when: their echoes
        self._set: list[list[tuple[float, float]]] = [[(clock(), slider.value)]
                                                      for slider in self.widgets]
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
                    value = float(np.clip(value, slider.min, slider.max))
                    self._remember(axis, value)
                    slider.value = value
        finally:
            self._setting = False

    def _remember(self, axis: int, value: float) -> None:
        now = self._clock()
        self._set[axis] = [(when, v) for when, v in self._set[axis]
                           if now - when < ECHO_WINDOW] + [(now, value)]

    def _echo(self, axis: int, value: float) -> bool:
        """True when `value` is one set from here lately, coming back from the browser."""
        now = self._clock()
        return any(now - when < ECHO_WINDOW and abs(value - v) < SLIDER_STEP / 2
                   for when, v in self._set[axis])

    def _changed(self, axis: int, value: float) -> None:
        if self._setting or self._echo(axis, value):
            return  # a value set from here, echoed: the keys may have moved t since
        self._remember(axis, value)
        self._on_move(axis, value)
