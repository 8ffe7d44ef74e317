"""What every live scene shares: the canvas, the banner, guarded callbacks.

A widget callback that raises sends its traceback to a log students never
open; so every callback of a scene goes through :func:`guarded`, and the
student's mistakes are shown *in* the scene, on its banner.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable

import ipywidgets

from ..student import StudentError
from .canvas import SceneCanvas
from .offline import OfflineNotice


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


def guarded(method: Callable) -> Callable:
    """Wrap a scene's callback so that nothing it raises escapes to the widget log.

    An unexpected exception is shown on the scene's banner instead (and the
    frame loop, if any, is paused).
    """

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        try:
            return method(self, *args, **kwargs)
        except Exception as exc:  # a callback must never fail silently
            self._internal_error(exc)
            return None

    return wrapper


class Scene(OfflineNotice, ipywidgets.VBox):
    """Base of the scenes: a :class:`SceneCanvas` above a row of controls.

    Subclasses call :meth:`_build` with their controls, and :meth:`_draw`
    with the points, target and readout lines of the current frame.
    """

    offline_notice = "A live scene"

    def _build(self, kind: str, config: dict, controls: list, on_key=None) -> None:
        self._error: StudentError | None = None
        self._note = ""
        self.canvas = SceneCanvas(kind, config, on_key=on_key, on_views=self._views_changed)
        super().__init__(children=[self.canvas, *controls])
        self.add_class("ccd-scene-box")

    @property
    def error(self) -> StudentError | None:
        """What went wrong the last time the student's function ran, or None."""
        return self._error

    @property
    def banner(self) -> str:
        """The text on the scene's banner ("" when there is none)."""
        error = self.error
        return error.summary if error is not None else self._note

    def _draw(self, frame: dict) -> None:
        error = self.error
        frame = dict(frame, error=self.banner,
                     calm=bool(error is not None and error.not_implemented))
        self.canvas.show(frame)

    def _internal_error(self, exc: Exception) -> None:
        self._note = f"the scene hit an unexpected problem: {type(exc).__name__}: {exc}"
        try:
            self._redraw()
        except Exception:  # drawing itself failed: keep the note only
            self.canvas.show(dict(self.canvas.frame, error=self._note))

    def _redraw(self) -> None:
        """Send the current state to the canvas (subclasses)."""
        raise NotImplementedError

    def _views_changed(self, views: int) -> None:
        """Called when the number of open views changes (subclasses may pause)."""
