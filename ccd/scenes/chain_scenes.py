"""The live chain scenes: the counterpart of the Unity scene, ``TargetController.cs``
and ``Update()``.

A chain drawn as bars and joints, a target t moved by sliders or the keyboard
(← ↑ → ↓ in x and y, V and B along Oz in 3D), and a frame loop that calls the
student's step ``step(chain, target, chain.n_joints - 1)`` once per frame, so the
effector e visibly converges on t over the frames.

Each frame runs the step on a copy of the chain through
:func:`ccd.sandbox.call_student` with a limit of :data:`STEP_LIMIT` seconds, then checks
that copy (:mod:`ccd.scenes.verify`): a step that raises, runs too long or breaks the
chain pauses the scene with a banner saying so, the chain shown as it was before that
frame. Once nothing moves any more
(the chain converged, the target still), the frame loop rests until a key, a
slider, a button or a new definition of the step wakes it; it stops while no view
of the scene is alive.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable

import ipywidgets
import numpy as np

from ..chain import Chain
from ..geometry import as_vector
from ..messages import say
from ..sandbox import StudentError, call_student
from .base import Scene, function_name, guarded, latest_definition, scene_error
from .loop import FrameLoop
from .target_sliders import SLIDER_QUIET, TargetSliders
from .verify import LockedChain, chain_problem

KEY_STEP = 0.05
"""How far one key press moves the target."""
KEY_MOVES = {"left": (0, -1), "right": (0, 1), "down": (1, -1), "up": (1, 1),
             "b": (2, -1), "v": (2, 1)}
"""Key → (axis, sign); V moves the target up Oz, B down (as TargetController.cs)."""
STILL = 1e-6
"""Points that moved less than this are not sent again."""
COUNTER_EVERY = 30
"""While nothing moves, the frame counter is still sent every that many frames."""
REST_AFTER = 30
"""After that many frames in a row in which nothing moved, the frame loop rests."""
STEP_LIMIT = 0.3
"""Seconds one call of the student's step may take, in one frame."""


def play_labels() -> tuple[str, str]:
    """The Play button's two labels, not playing then playing, in the notebook's language.

    Examples
    --------
    >>> play_labels()
    ('Play', 'Pause')
    """
    return say("scenes.chain.button_play"), say("scenes.chain.button_pause")


class ChainScene(Scene):
    """A live chain scene in `dim` dimensions (use :class:`ChainScene2D` or
    :class:`ChainScene3D`)."""

    dim = 2
    kind = "chain2d"

    def __init__(self, step: Callable, lengths=(1.0, 0.8, 0.6, 0.4), target=None,
                 play: bool = True) -> None:
        if not callable(step):
            raise ValueError(say("scenes.chain.not_a_step", dim=self.dim, got=repr(step)))
        self.chain = Chain.straight(lengths, dim=self.dim)
        self._lengths, self._root = self.chain.lengths, self.chain.root
        self._step = step
        self._target = as_vector(target, self.dim, "target")
        self._frame_count = self._still = self._unsent = 0
        self._playing = self._syncing = False
        self._sent: tuple | None = None
        self._loop = FrameLoop(self._tick)
        self._sliders = TargetSliders(self._target, self._bound(), self._slider_moved)
        super().__init__(self.kind, self._config(), self._controls(), on_key=self.press)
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
        self._sliders.follow(self._target)

    @property
    def sliders(self) -> list[ipywidgets.FloatSlider]:
        """The sliders "target x", "target y" (and "target z" in 3D; "cible x" … in
        French)."""
        return list(self._sliders.widgets)

    @property
    def playing(self) -> bool:
        """True while the scene plays (the Play button shows Pause)."""
        return self._playing

    @property
    def ticking(self) -> bool:
        """True while the frame loop steps the chain at the frame rate (playing, a view
        alive, something moving)."""
        return self._loop.running and not self._loop.resting

    @property
    def resting(self) -> bool:
        """True while the loop, playing, rests because nothing moves."""
        return self._loop.running and self._loop.resting

    @property
    def frame_count(self) -> int:
        """How many frames (calls of the step) since the start or the last reset."""
        return self._frame_count

    @property
    def distance(self) -> float:
        """|p_e p_t|, the distance from the effector to the target."""
        return self.chain.distance_to(self._target)

    def play(self) -> None:
        """Start the frame loop, with the latest definition of the step (see
        :func:`~ccd.scenes.base.latest_definition`) and the banner cleared."""
        self._step = latest_definition(self._step)
        self.error = None
        self._playing = True
        self._wake()
        self._sync_button()
        self._redraw(force=True)

    def pause(self) -> None:
        """Stop the frame loop (the chain stays where it is)."""
        self._playing = False
        self._loop.stop()
        self._sync_button()
        self._redraw(force=True)

    def step(self) -> float:
        """What the Step button does: pause, then run one frame (one call of the latest
        definition of the step) with the banner cleared; return |p_e p_t|."""
        if self._playing:
            self.pause()
        self.error = None
        self._advance()
        return self.distance

    def reset(self) -> None:
        """Straighten the chain along Ox, set the frame count to 0, clear the banner."""
        self.chain = Chain.straight(self._lengths, dim=self.dim)
        self._frame_count = 0
        self.error = None
        self._wake()
        self._redraw(force=True)

    @guarded
    def press(self, key: str) -> None:
        """A key pressed on the canvas: ``"left"``, ``"right"``, ``"up"``, ``"down"`` (and
        ``"v"``, ``"b"`` along Oz in 3D) move the target by :data:`KEY_STEP`."""
        if key not in KEY_MOVES or KEY_MOVES[key][0] >= self.dim:
            return
        self._target = self._moved(self._target, key)
        self._target_moved()  # the frame is sent now; the sliders follow later
        self._sliders.keys_moved()
        if not self._playing:  # no frame loop to bring the sliders along: a timer does
            self._follow_later()

    # ------------------------------------------------------------ one frame
    def _advance(self) -> None:
        """One frame: the step turns a copy of the chain, which replaces the chain only if
        the step returned in time and left it sound (a step stopped by its limit may still
        be running, in its own thread: it never touches the scene's chain)."""
        self._step = latest_definition(self._step)
        work = self.chain.copy()
        outcome = call_student(self._step, work, *self._step_args(), limit=STEP_LIMIT)
        self._frame_count += 1
        error = outcome.error or self._broken(work) or self._problem(work)
        if error is not None:
            self.error = error
            self.pause()
            return
        moved = float(np.max(np.abs(work.points - self.chain.points))) > STILL
        self.chain = work
        self._still = 0 if moved else self._still + 1
        self._redraw()

    def _step_args(self) -> tuple:
        """The step's arguments after the chain: fresh copies, (target, joint) here."""
        return self._target.copy(), self.chain.n_joints - 1

    def _problem(self, chain: Chain) -> StudentError | None:
        """A scene's own rule the step may break (none here; joint limits, say)."""
        return None

    def _broken(self, chain: Chain) -> StudentError | None:
        """The error of a step that broke `chain` (the scene keeps its own), or None.

        The step is run once more on a locked copy of the scene's chain, where writing
        into the chain raises: its error names the student's line that did it."""
        problem = chain_problem(chain, self._lengths, self._root)
        if not problem:
            return None
        again = call_student(self._step, LockedChain.of(self.chain), *self._step_args(),
                             limit=STEP_LIMIT)
        number, line = (again.error.line_number, again.error.line) if again.error else (None, "")
        return scene_error(self._step, "broken_chain",
                           say("scenes.chain.broke", function=function_name(self._step),
                               problem=problem), number, line)

    @guarded
    def _tick(self) -> None:
        if not (self._playing and self.canvas.views):
            self._loop.stop()  # a view coming back starts it again
        elif self._loop.resting:
            if latest_definition(self._step) is not self._step:
                self._wake()
        else:
            self._advance()
            if self._still >= REST_AFTER:
                self._loop.rest()
                self._redraw(force=True)  # the frame count as it rests
        self._follow_if_due()

    def _wake(self) -> None:
        self._still = 0
        if self._playing and self.canvas.views:
            self._loop.start()

    def _moved(self, target: np.ndarray, key: str) -> np.ndarray:
        target, bound = target.copy(), self._bound()
        axis, sign = KEY_MOVES[key]
        target[axis] = float(np.clip(target[axis] + sign * KEY_STEP, -bound, bound))
        return target

    def _target_moved(self) -> None:
        if self._playing:
            self._wake()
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
        return [f"|p_e p_t| = {self.distance:.3f}",
                say("scenes.chain.readout_frame", count=self._frame_count)]

    def _config(self) -> dict:
        reach = self.chain.reach
        extent = self._bound() + 0.15
        return {"width": 640, "height": 480, "extent": extent, "reach": reach,
                "center": [0.0, 0.0, reach * 0.3]}

    def _bound(self) -> float:
        return round(self.chain.reach + 0.5, 1)

    def _internal_error(self, exc: BaseException) -> None:
        self._playing = False
        self._loop.stop()
        super()._internal_error(exc)
        self._sync_button()

    def _views_changed(self, views: int) -> None:
        if views:
            self._wake()  # a view opened or came back: play on, if playing
            self._redraw(force=True)
        else:
            self._loop.stop()  # no one looks: stop computing (still playing)

    # ------------------------------------------------------------ controls
    def _controls(self) -> list:
        self._play_labels = play_labels()
        self._play_button = ipywidgets.ToggleButton(value=False,
                                                    description=self._play_labels[0],
                                                    icon="play",
                                                    tooltip=say("scenes.chain.play_pause"))
        self._play_button.observe(self._on_play_button, names="value")
        step = ipywidgets.Button(description=say("scenes.chain.button_step"),
                                 icon="step-forward", tooltip=say("scenes.chain.tooltip_step"))
        step.on_click(self._on_step)
        reset = ipywidgets.Button(description=say("scenes.chain.button_reset"), icon="undo",
                                  tooltip=say("scenes.chain.tooltip_reset"))
        reset.on_click(self._on_reset)
        return [ipywidgets.HBox([self._play_button, step, reset]), *self._sliders.widgets]

    @guarded
    def _slider_moved(self, axis: int, value: float) -> None:
        target = self._target.copy()
        target[axis] = value
        self._target = target
        if self._sliders.behind:
            # The keys moved t since the sliders last followed: catch the others up now,
            # rather than later, in the middle of the student's use of the sliders.
            self._sliders.follow(self._target, skip=axis)
        self._target_moved()

    @guarded
    def _follow_if_due(self) -> None:
        if self._sliders.due():
            self._sliders.follow(self._target)

    def _follow_later(self) -> None:
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:  # plain Python, tests: nothing to wait for
            self._sliders.follow(self._target)
            return
        loop.call_later(SLIDER_QUIET, self._follow_if_due)

    def _sync_button(self) -> None:
        self._syncing = True
        try:
            self._play_button.value = self._playing
            self._play_button.description = self._play_labels[self._playing]
            self._play_button.icon = "pause" if self._playing else "play"
        finally:
            self._syncing = False

    @guarded
    def _on_play_button(self, change) -> None:
        if not self._syncing:
            self.play() if change["new"] else self.pause()

    @guarded
    def _on_step(self, _button) -> None:
        self.step()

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
    >>> scene.step()
    1.4142135623730951
    >>> scene.frame_count
    1
    >>> scene.press("up")
    >>> scene.target, scene.sliders[1].value
    (array([1.  , 1.05]), 1.05)
    """

    offline_name_key = "scenes.offline.chain2d"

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

    offline_name_key = "scenes.offline.chain3d"

    dim = 3
    kind = "chain3d"

    def __init__(self, step: Callable, lengths=(1.0, 0.8, 0.6, 0.4), target=(1.0, 0.8, 0.6),
                 play: bool = True) -> None:
        super().__init__(step, lengths, target, play)
