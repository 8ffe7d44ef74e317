"""The browser-drawn canvas shared by every live scene (an ``anywidget`` widget).

The kernel sets two synced dictionaries, ``config`` (what does not change: sizes,
extent of the view) and ``frame`` (what is drawn now: the points q_0 … e, the
target t, the readouts, the banner). The ES module ``static/scene.js`` draws
them; key presses come back as custom messages ``{"type": "key", "key": ...}``.
Nothing here knows about CCD: the scenes of :mod:`ccd.scenes` drive it.
"""

from __future__ import annotations

import pathlib
from collections.abc import Callable

import anywidget
import traitlets

STATIC = pathlib.Path(__file__).parent / "static"
KINDS = ("chain2d", "chain3d", "watch", "teach")


class SceneCanvas(anywidget.AnyWidget):
    """The canvas of a scene, drawn in the browser from `config` and `frame`.

    Parameters
    ----------
    kind : str
        The drawing mode: ``"chain2d"``, ``"chain3d"``, ``"watch"`` or ``"teach"``.
    config : dict
        Static settings (``width``, ``height``, ``extent``, ``reach``, ``center``).
    on_key : callable, optional
        Called with ``"left"``, ``"right"``, ``"up"``, ``"down"``, ``"v"`` or ``"b"``
        at each key press on the canvas (auto-repeats included).
    on_views : callable, optional
        Called with the number of views open in front ends, when it changes.

    Examples
    --------
    >>> canvas = SceneCanvas("watch", {"width": 400, "height": 400})
    >>> canvas.show({"points": [[0, 0], [1, 0]]})
    >>> canvas.frame["points"]
    [[0, 0], [1, 0]]
    """

    _esm = STATIC / "scene.js"
    _css = STATIC / "scene.css"
    kind = traitlets.Unicode("chain2d").tag(sync=True)
    config = traitlets.Dict().tag(sync=True)
    frame = traitlets.Dict().tag(sync=True)

    def __init__(self, kind: str, config: dict, on_key: Callable[[str], None] | None = None,
                 on_views: Callable[[int], None] | None = None) -> None:
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        super().__init__(kind=kind, config=dict(config))
        self._on_key = on_key
        self._on_views = on_views
        self.views = 0
        self.on_msg(self._receive)

    def show(self, frame: dict) -> None:
        """Draw `frame` (sent to the front end only if it differs from the last one)."""
        self.frame = frame

    def _receive(self, _widget, content, _buffers) -> None:
        kind = content.get("type") if isinstance(content, dict) else None
        if kind == "key" and self._on_key is not None:
            self._on_key(str(content.get("key", "")))
        elif kind == "view":
            self.views = max(0, self.views + (1 if content.get("open") else -1))
            if self._on_views is not None:
                self._on_views(self.views)
