"""The live chain scenes: the counterpart of the Unity scene, ``TargetController.cs``
and ``Update()``.

A chain drawn as bars and joints, a target t moved by sliders or the keyboard
(← ↑ → ↓ in x and y, V and B along Oz in 3D), and a frame loop that calls the
student's step ``step(chain, target, chain.n_joints - 1)`` once per frame, so the
effector e visibly converges on t over the frames.
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import Callable

import ipywidgets
import numpy as np

from ..chain import Chain
from ..geometry import as_vector
from ..student import call_student
from .base import Scene, guarded, latest_definition
from .loop import FrameLoop

KEY_STEP = 0.05
"""How far one key press moves the target."""
SLIDER_QUIET = 0.6
"""The sliders follow the keys' target once no key has moved it for this long (seconds):
the canvas shows t at once, and a slider update landing next to a key's frame would
cost the browser more than drawing that frame (measured: with 0.2 s the key → redraw p90
went from 23 to 55 ms, benchmarks/scene_speed.py)."""
SLIDER_PERIOD = 3.0
"""While a key is held, the sliders still follow at least this often (seconds)."""
SLIDER_STEP = 0.01
"""The sliders' step; a slider value within half a step of the one the scene last set is
that value coming back from the browser (rounded to the step), not the student's move."""
KEY_MOVES = {"left": (0, -1), "right": (0, 1), "down": (1, -1), "up": (1, 1),
             "b": (2, -1), "v": (2, 1)}
"""Key → (axis, sign); V moves the target up Oz, B down (as TargetController.cs)."""
STILL = 1e-6
"""Points that moved less than this are not sent again."""
COUNTER_EVERY = 30
"""While nothing moves, the frame counter is still sent every that many frames."""


class ChainScene(Scene):
    """A live chain scene in `dim` dimensions (use :class:`ChainScene2D` or
    :class:`ChainScene3D`)."""

    dim = 2
    kind = "chain2d"

    def __init__(self, step: Callable, lengths=(1.0, 0.8, 0.6, 0.4), target=None,
                 play: bool = True) -> None:
        if not callable(step):
            raise ValueError(f"step must be the CCD step function, e.g. ccd_step_{self.dim}d, "
                             f"got {step!r}")
        self.chain = Chain.straight(lengths, dim=self.dim)
        self._lengths = self.chain.lengths
        self._step = step
        self._target = as_vector(target, self.dim, "target")
        self._frame_count = 0
        self._playing = False
        self._syncing = False
        self._stale_since: float | None = None  # sliders behind the target since then
        self._key_moved_at = 0.0
        self._sent: tuple | None = None
        self._unsent = 0
        self._loop = FrameLoop(self._tick)
        self._build(self.kind, self._config(), self._controls(), on_key=self._on_key)
        self._redraw(force=True)
        if play:
            self.play()

    # ------------------------------------------------------------ public API
    @property
    def target(self) -> np.ndarray:
        """p_t, the target's position (a copy; assign to move it)."""
        return self._target.copy()

    @target.setter
    def target(self, value) -> None:
        self._target = as_vector(value, self.dim, "target")
        self._target_moved()  # the frame first, the sliders after: the chain answers sooner
        self._sync_sliders()

    @property
    def playing(self) -> bool:
        """True while the frame loop is meant to run."""
        return self._playing

    @property
    def frame_count(self) -> int:
        """How many frames (calls of the step) since the start or the last reset."""
        return self._frame_count

    @property
    def distance(self) -> float:
        """|p_e p_t|, the distance from the effector to the target."""
        return float(np.linalg.norm(self._target - self.chain.points[-1]))

    def play(self) -> None:
        """Start the frame loop, with the latest definition of the step (see
        :func:`~ccd.scenes.base.latest_definition`) and the banner cleared."""
        self._step = latest_definition(self._step)
        self._error, self._note = None, ""
        self._playing = True
        self._loop.start()
        self._sync_button()
        self._redraw(force=True)

    def pause(self) -> None:
        """Stop the frame loop (the chain stays where it is)."""
        self._playing = False
        self._loop.stop()
        self._sync_button()
        self._redraw(force=True)

    def reset(self) -> None:
        """Straighten the chain along Ox, set the frame count to 0, clear the banner."""
        self.chain = Chain.straight(self._lengths, dim=self.dim)
        self._frame_count = 0
        self._error, self._note = None, ""
        self._redraw(force=True)

    def step_once(self) -> float:
        """Run one frame now (one call of the step) and return |p_e p_t|.

        This is what the frame loop does at each tick; tests, and Python
        without a front end, call it directly.
        """
        self._advance()
        return self.distance

    # ------------------------------------------------------------ one frame
    def _advance(self) -> None:
        joint = self.chain.n_joints - 1
        outcome = call_student(self._step, self.chain, self._target.copy(), joint)
        self._frame_count += 1
        if outcome.error is not None:
            self._error = outcome.error
            self.pause()
        else:
            self._redraw()

    @guarded
    def _tick(self) -> None:
        if not self._playing:
            return
        self._advance()
        self._sync_stale_sliders()

    def _moved(self, target: np.ndarray, keys, distance: float) -> np.ndarray:
        target, bound = target.copy(), self._bound()
        for key in keys:
            axis, sign = KEY_MOVES[key]
            if axis < self.dim:
                target[axis] = float(np.clip(target[axis] + sign * distance, -bound, bound))
        return target

    def _target_moved(self) -> None:
        if self._playing:
            self._advance()
        else:
            self._redraw()

    # ------------------------------------------------------------ drawing
    def _redraw(self, force: bool = False) -> None:
        points = np.array(self.chain.points)
        state = (points, self._target.copy(), self._playing, self.banner, self.canvas.key_seq)
        self._unsent += 1
        if not (force or self._changed(state) or self._unsent >= COUNTER_EVERY):
            return
        self._sent, self._unsent = state, 0
        self._draw({
            "points": points.tolist(), "target": self._target.tolist(),
            "frame": self._frame_count, "distance": self.distance,
            "playing": self._playing, "lines": self._readout_lines(),
        })

    def _changed(self, state: tuple) -> bool:
        if self._sent is None:
            return True
        points, target, playing, banner, key_seq = state
        old_points, old_target, old_playing, old_banner, old_key_seq = self._sent
        return (playing != old_playing or banner != old_banner or key_seq != old_key_seq
                or not np.array_equal(target, old_target)
                or points.shape != old_points.shape
                or float(np.max(np.abs(points - old_points))) > STILL)

    def _readout_lines(self) -> list[str]:
        return [f"|p_e p_t| = {self.distance:.3f}", f"frame {self._frame_count}"]

    def _config(self) -> dict:
        reach = self.chain.reach
        extent = self._bound() + 0.15
        return {"width": 640, "height": 480, "extent": extent, "reach": reach,
                "center": [0.0, 0.0, reach * 0.3]}

    def _bound(self) -> float:
        return round(self.chain.reach + 0.5, 1)

    def _internal_error(self, exc: Exception) -> None:
        self._playing = False
        self._loop.stop()
        super()._internal_error(exc)
        self._sync_button()

    def _views_changed(self, views: int) -> None:
        if views == 0 and self._playing:
            self.pause()  # the output was cleared or the cell re-run: stop computing

    # ------------------------------------------------------------ controls
    def _controls(self) -> list:
        bound = self._bound()
        self._sliders = [
            ipywidgets.FloatSlider(value=float(np.clip(v, -bound, bound)), min=-bound,
                                   max=bound, step=SLIDER_STEP, description=f"target {axis}",
                                   continuous_update=True, readout_format=".2f")
            for axis, v in zip("xyz"[:self.dim], self._target, strict=True)
        ]
        self._slider_values = [slider.value for slider in self._sliders]
        for slider in self._sliders:
            slider.observe(self._on_slider, names="value")
        self._play_button = ipywidgets.ToggleButton(value=False, description="Play",
                                                    icon="play", tooltip="Play / Pause")
        self._play_button.observe(self._on_play_button, names="value")
        step = ipywidgets.Button(description="Step", icon="step-forward",
                                 tooltip="pause, then one frame: one call of the step")
        step.on_click(self._on_step)
        reset = ipywidgets.Button(description="Reset", icon="undo",
                                  tooltip="straight chain, frame count 0")
        reset.on_click(self._on_reset)
        return [ipywidgets.HBox([self._play_button, step, reset]), *self._sliders]

    def _sync_sliders(self, skip: int | None = None) -> None:
        """Set the sliders to the target (all but the slider `skip`, which the student holds)."""
        self._stale_since = None
        values = [float(np.clip(v, s.min, s.max))
                  for s, v in zip(self._sliders, self._target, strict=True)]
        self._syncing = True
        try:
            for axis, (slider, value) in enumerate(zip(self._sliders, values, strict=True)):
                if axis != skip:
                    slider.value = self._slider_values[axis] = value
        finally:
            self._syncing = False

    @guarded
    def _sync_stale_sliders(self) -> None:
        now = time.monotonic()
        if self._stale_since is not None and (now - self._key_moved_at >= SLIDER_QUIET
                                              or now - self._stale_since >= SLIDER_PERIOD):
            self._sync_sliders()

    def _sync_sliders_later(self) -> None:
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:  # plain Python, tests: nothing to wait for
            self._sync_sliders()
            return
        loop.call_later(SLIDER_QUIET, self._sync_stale_sliders)

    def _sync_button(self) -> None:
        self._syncing = True
        try:
            self._play_button.value = self._playing
            self._play_button.description = "Pause" if self._playing else "Play"
            self._play_button.icon = "pause" if self._playing else "play"
        finally:
            self._syncing = False

    @guarded
    def _on_slider(self, change) -> None:
        axis = self._sliders.index(change["owner"])
        if self._syncing or abs(change["new"] - self._slider_values[axis]) < SLIDER_STEP / 2:
            return  # the scene's own value, echoed: the keys may have moved t since
        self._slider_values[axis] = change["new"]
        target = self._target.copy()
        target[axis] = change["new"]
        self._target = target
        if self._stale_since is not None:
            # The keys moved t since the sliders last followed: catch the others up now,
            # rather than later, in the middle of the student's use of the sliders.
            self._sync_sliders(skip=axis)
        self._target_moved()

    @guarded
    def _on_key(self, key: str) -> None:
        """A key pressed on the canvas: ← → ↑ ↓ (and V B in 3D) move the target."""
        if key not in KEY_MOVES or KEY_MOVES[key][0] >= self.dim:
            return
        self._target = self._moved(self._target, [key], KEY_STEP)
        self._target_moved()  # the frame is sent now; the sliders follow later
        self._key_moved_at = time.monotonic()
        if self._stale_since is None:
            self._stale_since = self._key_moved_at
        if not self._playing:  # no frame loop to sync them: a timer does
            self._sync_sliders_later()

    @guarded
    def _on_play_button(self, change) -> None:
        if not self._syncing:
            self.play() if change["new"] else self.pause()

    @guarded
    def _on_step(self, _button) -> None:
        if self._playing:
            self.pause()
        self._step = latest_definition(self._step)
        self._error, self._note = None, ""
        self.step_once()

    @guarded
    def _on_reset(self, _button) -> None:
        self.reset()


class ChainScene2D(ChainScene):
    """The live 2D scene: the student's ``ccd_step_2d`` chasing a target in the plane.

    Parameters
    ----------
    step : callable
        ``step(chain, target, joint)``, e.g. the student's ``ccd_step_2d``.
    lengths : sequence of float
        The bar lengths of the chain (straight along Ox at the start).
    target : (x, y)
        Where the target t starts.
    play : bool
        Start the frame loop at once.

    Examples
    --------
    >>> def still(chain, target, joint):
    ...     pass
    >>> scene = ChainScene2D(still, lengths=(1.0, 1.0), target=(1.0, 1.0), play=False)
    >>> scene.step_once()
    1.4142135623730951
    >>> scene.frame_count
    1
    """

    offline_notice = "The live 2D scene"

    dim = 2
    kind = "chain2d"

    def __init__(self, step: Callable, lengths=(1.0, 0.8, 0.6, 0.4), target=(1.2, 1.0),
                 play: bool = True) -> None:
        super().__init__(step, lengths, target, play)


class ChainScene3D(ChainScene):
    """The live 3D scene: ``ccd_step_3d`` chasing a target in space (z is up).

    Drag the scene to orbit the view (drawn in the browser alone); V and B move
    the target along Oz.

    Examples
    --------
    >>> def still(chain, target, joint):
    ...     pass
    >>> scene = ChainScene3D(still, lengths=(1.0,), target=(0.0, 0.0, 2.0), play=False)
    >>> scene.distance
    2.23606797749979
    """

    offline_notice = "The live 3D scene"

    dim = 3
    kind = "chain3d"

    def __init__(self, step: Callable, lengths=(1.0, 0.8, 0.6, 0.4), target=(1.0, 0.8, 0.6),
                 play: bool = True) -> None:
        super().__init__(step, lengths, target, play)
