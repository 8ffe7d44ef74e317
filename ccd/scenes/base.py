"""What every live scene shares: the canvas, the banner, guarded callbacks.

A widget callback that raises sends its traceback to a log students never
open; so every callback of a scene goes through :func:`guarded`, and the
student's mistakes are shown *in* the scene, on its banner. A scene keeps one
error, :attr:`Scene.error`: what went wrong in the student's function (or, for
the codes of :data:`SCENE_CODES`, what the scene found wrong with its result).

Every word a scene shows is a message of :mod:`ccd.messages`, said when it is shown: the
banner, the readouts, the buttons and sliders, and the hint lines under the canvas, which
travel to the browser in the canvas's ``config`` (:func:`scene_texts`) with the palette's
colours.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import Any

import ipywidgets

from ..messages import say
from ..offline import OfflineNotice
from ..palette import scene_colours
from ..sandbox import Outcome, StudentError
from .canvas import SceneCanvas

SCENE_CODES = ("broken_chain", "wrong_value", "wrong_length", "scene")
"""Codes of the errors a scene finds itself (its banner shows their sentence as is)."""
KEYED_KINDS = ("chain2d", "chain3d", "race", "limits")
"""The kinds of scene driven by the keys, whose hint changes with the focus (the keys move
JupyterLab's cells until the scene has the keyboard); scene.js's KEYED."""


def latest_definition(function: Callable) -> Callable:
    """The current definition of `function` in the notebook, if it was defined there.

    A student who fixes a function re-runs its cell, which binds the *name* to a
    new function object; the scene still holds the old one. For a function
    defined in ``__main__`` (a notebook cell), this returns whatever that name is
    bound to now in ``sys.modules['__main__']``; any other function is returned
    unchanged.

    Examples
    --------
    >>> latest_definition(abs) is abs
    True
    """
    main = sys.modules.get("__main__")
    name = getattr(function, "__name__", None)
    if getattr(function, "__module__", None) != "__main__" or main is None or not name:
        return function
    current = getattr(main, name, function)
    return current if callable(current) else function


def scene_error(function: Callable | str, code: str, sentence: str,
                line_number: int | None = None, line: str = "") -> StudentError:
    """An error the scene found in what the student's `function` did (no traceback),
    with the student's line when the scene could find it.

    Examples
    --------
    >>> scene_error("ccd_step_2d", "broken_chain", "q_1 is NaN").line_number is None
    True
    """
    name = function if isinstance(function, str) else function_name(function)
    return StudentError(function=name, code=code, exception=sentence,
                        line_number=line_number, line=line)


def banner_text(error: StudentError | None) -> str:
    """The sentence on a scene's banner for `error` ("" for none).

    Examples
    --------
    >>> banner_text(scene_error("fk", "wrong_length", "bar c_0 has length 2"))
    'bar c_0 has length 2'
    >>> banner_text(scene_error("step", "broken_chain", "q_1 is NaN.", 3, "chain._points[1] = 0"))
    'q_1 is NaN. At line 3: chain._points[1] = 0'
    >>> banner_text(None)
    ''
    """
    if error is None:
        return ""
    if error.code not in SCENE_CODES:
        return error.summary
    if not error.line_number:
        return error.exception
    return say("scenes.banner.at_line", sentence=error.exception, number=error.line_number,
               line=error.line)


def scene_texts(kind: str) -> dict[str, str]:
    """The words the browser writes under a scene of `kind`, in the notebook's language:
    ``hint``, the line under the canvas, and for the scenes driven by the keys
    ``unfocused``, that line while the keys do not reach the scene, and ``away``, the badge
    on the canvas that says so.

    Examples
    --------
    >>> scene_texts("teach")
    {'hint': 'move the sliders θ_i'}
    >>> sorted(scene_texts("chain2d"))
    ['away', 'hint', 'unfocused']
    """
    texts = {"hint": say(f"scenes.hint.{kind}")}
    if kind in KEYED_KINDS:
        texts["unfocused"] = say(f"scenes.hint.{kind}_unfocused")
        texts["away"] = say("scenes.hint.keys_away")
    return texts


def widened(slider: ipywidgets.FloatSlider, width: int,
            label_width: str | None = None) -> ipywidgets.FloatSlider:
    """`slider`, made `width` pixels wide (its track takes what its label, `label_width` if
    given, and its readout leave), so that one pixel of the track is a small step.

    Examples
    --------
    >>> widened(ipywidgets.FloatSlider(), 640, "24px").layout.width
    '640px'
    """
    slider.layout.width = f"{width}px"
    if label_width is not None:
        slider.style.description_width = label_width
    return slider


def function_name(function: Callable) -> str:
    """The name a banner gives the student's `function`.

    Examples
    --------
    >>> function_name(abs)
    'abs'
    """
    return getattr(function, "__name__", None) or say("scenes.banner.the_function")


def checked(outcome: Outcome, validate: Callable[[Any, str], Any],
            function: Callable) -> tuple[Any, StudentError | None]:
    """The value the student's `function` returned, made usable by `validate`, or the
    error saying why not: ``(value, None)`` or ``(None, error)``.

    `validate(value, name)` is one of :mod:`ccd.scenes.returns`; its ValueError becomes
    the banner's sentence.

    Examples
    --------
    >>> from ccd.sandbox import call_student
    >>> from ccd.scenes.returns import as_theta
    >>> def clock_inverse(x, y):
    ...     return None
    >>> value, error = checked(call_student(clock_inverse, 1.0, 0.0), as_theta, clock_inverse)
    >>> value, banner_text(error).endswith("(did you forget the `return` statement?)")
    (None, True)
    """
    if not outcome.ok:
        return None, outcome.error
    try:
        return validate(outcome.value, function_name(function)), None
    except Exception as exc:  # a value of the student's may raise anything
        sentence = str(exc) if isinstance(exc, ValueError) else say(
            "scenes.banner.not_numbers", function=function_name(function),
            problem=f"{type(exc).__name__}: {exc}")
        return None, scene_error(function, "wrong_value", sentence)


def guarded(method: Callable) -> Callable:
    """Wrap a scene's callback so that nothing it raises escapes to the widget log.

    An unexpected exception (any ``BaseException``: a callback of the frame loop
    must not stop the kernel's event loop) is shown on the scene's banner instead,
    and the frame loop, if any, is paused.
    """

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        return _contained(self, method, self, *args, **kwargs)

    return wrapper


def guard(scene: Scene, function: Callable) -> Callable:
    """`function` as a callback of `scene`'s widgets, guarded as :func:`guarded` says.

    Examples
    --------
    >>> guard(None, abs)(-2)
    2
    """

    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        return _contained(scene, function, *args, **kwargs)

    return wrapper


def _contained(scene: Scene, function: Callable, *args, **kwargs):
    try:
        return function(*args, **kwargs)
    except BaseException as exc:  # a callback must never fail silently
        try:
            scene._internal_error(exc)
        except BaseException:  # not even the banner can be shown: keep the kernel going
            pass
        return None


class Scene(OfflineNotice, ipywidgets.VBox):
    """Base of the scenes: a :class:`SceneCanvas` above a row of controls.

    Parameters
    ----------
    kind : str
        The canvas's drawing mode (see :class:`~ccd.scenes.canvas.SceneCanvas`).
    config : dict
        The canvas's static settings; the palette's colours are added to them.
    controls : list of widgets
        What goes under the canvas.
    on_key : callable, optional
        Called with each key pressed on the canvas.
    on_move : callable, optional
        Called with ``(target, axis)`` when the page moved the target (a slider's axis, or
        None for the pointer).

    Subclasses call :meth:`_draw` with the points, target and readout lines of
    the current frame, and set :attr:`error` when the student's function fails.
    """

    offline_name_key = "scenes.offline.scene"

    def __init__(self, kind: str, config: dict, controls: list,
                 on_key: Callable[[str], None] | None = None,
                 on_move: Callable[[list, int | None], None] | None = None) -> None:
        self.error: StudentError | None = None
        config = dict(config, colours=scene_colours(), texts=scene_texts(kind))
        self.canvas = SceneCanvas(kind, config, on_key=on_key, on_move=on_move,
                                  on_views=self._views_changed)
        super().__init__(children=[self.canvas, *controls])
        self.add_class("ccd-scene-box")

    @property
    def banner(self) -> str:
        """The text on the scene's banner ("" when there is none)."""
        return banner_text(self.error)

    def _draw(self, frame: dict) -> None:
        error = self.error
        frame = dict(frame, error=self.banner,
                     calm=bool(error is not None and error.not_implemented))
        self.canvas.show(frame)

    def _internal_error(self, exc: BaseException) -> None:
        error = scene_error(say("scenes.banner.the_scene"), "scene",
                            say("scenes.banner.unexpected",
                                problem=f"{type(exc).__name__}: {exc}"))
        try:
            self._redraw()
        except Exception:  # drawing itself failed: the banner alone will say it
            pass
        self.error = error
        self.canvas.show(dict(self.canvas.frame, error=self.banner, calm=False))

    def _redraw(self) -> None:
        """Send the current state to the canvas (subclasses)."""
        raise NotImplementedError

    def _views_changed(self, views: int) -> None:
        """Called when a view opens or closes (subclasses may stop computing)."""
