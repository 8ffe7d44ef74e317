"""The live chain scenes: the counterpart of the Unity scene, ``TargetController.cs``
and ``Update()``.

A chain drawn as bars and joints, a target t moved by sliders or the keyboard
(← ↑ → ↓ in x and y, V and B along Oz in 3D), and a frame loop that calls the
student's step ``step(chain, target, chain.n_joints - 1)`` once per frame, so the
effector e visibly converges on t over the frames.

Each frame runs the step on a copy of the chain through
:func:`ccd.sandbox.call_student` with a limit of :data:`ccd.time_policy.SCENE_STEP`
seconds, then checks
that copy (:mod:`ccd.scenes.verify`): a step that raises, runs too long or breaks the
chain pauses the scene with a banner saying so, the chain shown as it was before that
frame. Once nothing moves any more
(the chain converged, the target still), the frame loop rests until a key, a
slider, a button or a new definition of the step wakes it; it stops while no view
of the scene is alive. A key, a slider or the pointer is answered at once, in the handler
that receives it (the loop's next tick one period later); and while the inputs of a view say
that frames are still on their way to it (a busy machine:
:attr:`~ccd.scenes.canvas.SceneCanvas.lagging`), the loop holds its steps rather than pile
up frames the page cannot draw yet.

Its parts: :mod:`~ccd.scenes.chain_controls` (the keys and the buttons),
:mod:`~ccd.scenes.target_sliders` (the sliders that follow the target),
:mod:`~ccd.scenes.frame_diff` (which frames are sent), :mod:`~ccd.scenes.loop` (the frame
loop), :mod:`~ccd.scenes.verify` (the chain after each step) and :mod:`~ccd.scenes.stuck`
(when no CCD step can move the chain: the scene then says so, and that moving the target
gets it out).
"""

from __future__ import annotations

import functools
from collections.abc import Callable

import ipywidgets
import numpy as np

from .. import time_policy
from ..chain import Chain
from ..geometry import as_vector
from ..messages import say
from ..sandbox import StudentError, call_student
from .base import Scene, function_name, guard, guarded, latest_definition, scene_error
from .chain_controls import RELEASE, ChainButtons, key_map, key_moved, moved_to
from .frame_diff import FrameDiff, Picture, moved
from .loop import FrameLoop
from .still import chain_picture
from .stuck import StuckWatch
from .target_sliders import TargetSliders
from .verify import LockedChain, chain_problem

REST_AFTER = 30
"""After that many frames in a row in which nothing moved, the frame loop rests."""
CANVAS_SIZE = (640, 480)
"""The canvas's width and height in pixels (the sliders under it are as wide)."""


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
        self._frame_count = self._still = 0
        self._playing = False
        self._frames = FrameDiff()
        self._stuck = StuckWatch()
        self._loop = FrameLoop(self._tick)
        self._sliders = TargetSliders(self._target, self._bound(), self._slider_moved,
                                      width=CANVAS_SIZE[0])
        self._buttons = ChainButtons(
            guard(self, lambda playing: self.play() if playing else self.pause()),
            guard(self, self.step), guard(self, self.reset))
        super().__init__(self.kind, self._config(), [self._buttons.row, *self._sliders.widgets],
                         on_key=self.press, on_move=self.move_target)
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
    def stuck(self) -> bool:
        """True while CCD is stuck: for some frames, every joint has seen e and t in the same
        direction, t not reached (:mod:`~ccd.scenes.stuck`); the scene then says so."""
        return self._stuck.stuck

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
        self._buttons.show_playing(self._playing)
        self._redraw(force=True)

    def pause(self) -> None:
        """Stop the frame loop (the chain stays where it is)."""
        self._playing = False
        self._loop.stop()
        self._buttons.show_playing(self._playing)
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
        self._stuck.clear()
        self._wake()
        self._redraw(force=True)

    @guarded
    def press(self, key: str) -> None:
        """A key pressed on the canvas: ``"left"``, ``"right"``, ``"up"``, ``"down"`` (and
        ``"v"``, ``"b"`` along Oz in 3D) move the target by
        :data:`~ccd.scenes.chain_controls.KEY_STEP`; ``"release"``: the key is let go, the
        sliders follow the target soon."""
        if key == RELEASE:
            self._sliders.keys_released()
        else:
            target = key_moved(self._target, key, self._bound())
            if target is None:
                return
            self._target = target
            self._target_moved()  # the frame is sent now; the sliders follow later
            self._sliders.keys_moved()
            # After the frame: a kernel busy with keys leaves few ticks to bring them along.
            self._sliders.follow_if_due(self._target)
        if not self._playing:  # no frame loop to bring the sliders along: a timer does
            self._sliders.follow_later(lambda: self._target, functools.partial(guard, self))

    @guarded
    def move_target(self, target, axis: int | None = None) -> None:
        """The page moved the target to `target`: with the slider of `axis`, or with the
        pointer (None; the sliders follow as for the keys, ``"release"`` when let go).
        Values that are not the target's numbers are ignored."""
        moved = moved_to(self._target, target, self._bound())
        if moved is None:
            return
        self._target = moved
        self._target_moved()
        if axis is not None:  # the student holds that slider: the others catch up now
            self._sliders.follow(self._target, skip=axis)
            return
        self._sliders.keys_moved()
        self._sliders.follow_if_due(self._target)
        if not self._playing:
            self._sliders.follow_later(lambda: self._target, functools.partial(guard, self))

    # ------------------------------------------------------------ one frame
    def _advance(self) -> None:
        """One frame: the step turns a copy of the chain, which replaces the chain only if
        the step returned in time and left it sound (a step stopped by its limit may still
        be running, in its own thread: it never touches the scene's chain)."""
        self._step = latest_definition(self._step)
        work = self.chain.copy()
        outcome = call_student(self._step, work, *self._step_args(), limit=time_policy.SCENE_STEP)
        self._frame_count += 1
        error = outcome.error or self._broken(work) or self._problem(work)
        if error is not None:
            self.error = error
            self.pause()
            return
        still = not moved(self.chain.points, work.points)
        self.chain = work
        self._stuck.frame(work.points, self._target)
        self._still = self._still + 1 if still else 0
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
                             limit=time_policy.SCENE_STEP)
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
        elif self.canvas.lagging:
            pass  # frames still on their way to the page: no step it could not draw yet
        else:
            self._advance()
            if self._still >= REST_AFTER:
                self._loop.rest()
                self._redraw(force=True)  # the frame count as it rests
        self._sliders.follow_if_due(self._target)

    def _wake(self) -> None:
        self._still = 0
        if self._playing and self.canvas.views:
            self._loop.start()

    def _target_moved(self) -> None:
        """The target moved (an input): playing, the frame that answers it is stepped and
        sent now, and the frame loop's next tick comes one period after it."""
        self._stuck.clear()
        if not self._playing:
            self._redraw()
            return
        self._still = 0
        self._advance()
        if self._playing and self.canvas.views:  # the step may have paused the scene
            self._loop.answered()

    # ------------------------------------------------------------ drawing
    def _redraw(self, force: bool = False) -> None:
        points = np.array(self.chain.points)
        if not self._frame_due(points, force):
            return
        self._draw({
            "points": points.tolist(), "target": self._target.tolist(),
            "frame": self._frame_count, "distance": self.distance,
            "playing": self._playing, "lines": self._readout_lines(), "note": self._note(),
        })

    def _frame_due(self, points: np.ndarray, force: bool = False) -> bool:
        """True when the frame drawing `points` (and the target) must be sent."""
        picture = Picture(points, self._target.copy(), self._playing, self.banner,
                          self.canvas.key_seq, self._note())
        return self._frames.due(picture, force)

    def _note(self) -> str:
        """The calm line the scene shows over the canvas: what gets a stuck CCD out."""
        return say("scenes.chain.stuck") if self._stuck.stuck else ""

    def _readout_lines(self) -> list[str]:
        return [f"|p_e p_t| = {self.distance:.3f}",
                say("scenes.chain.readout_frame", count=self._frame_count)]

    def offline_picture(self) -> bytes:
        """The chain and the target as the scene drew them last, as a PNG (what a static
        rendering of the notebook shows, :mod:`ccd.scenes.still`)."""
        return chain_picture(self.canvas.frame["points"], self.canvas.frame["target"])

    def _config(self) -> dict:
        reach = self.chain.reach
        extent = self._bound() + 0.15
        return {"width": CANVAS_SIZE[0], "height": CANVAS_SIZE[1], "extent": extent,
                "reach": reach, "center": [0.0, 0.0, reach * 0.3],
                "keys": dict(key_map(), bound=self._bound(), dim=self.dim),
                "sliders": [slider.model_id for slider in self._sliders.widgets]}

    def _bound(self) -> float:
        return round(self.chain.reach + 0.5, 1)

    def _internal_error(self, exc: BaseException) -> None:
        self._playing = False
        self._loop.stop()
        super()._internal_error(exc)
        self._buttons.show_playing(self._playing)

    def _views_changed(self, views: int) -> None:
        if views:
            self._wake()  # a view opened or came back: play on, if playing
            self._redraw(force=True)
        else:
            self._loop.stop()  # no one looks: stop computing (still playing)

    # ------------------------------------------------------------ the sliders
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
