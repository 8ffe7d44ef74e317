"""The browser-drawn canvas shared by every live scene (an ``anywidget`` widget).

The kernel syncs ``config`` (what does not change: sizes, extent of the view) and
``first_frame`` (what a view draws when it opens). Every later frame (the points
q_0 … e, the target t, the readouts, the banner) travels as a custom message
``{"type": "frame", "frame": {...}}``: one message, no trait bookkeeping on either
side, drawn by ``static/scene.js`` as soon as it arrives. Key presses come back as
custom messages ``{"type": "key", "key": ..., "seq": n}``; each frame carries
``keys``, the sequence number of the last key it answers. Nothing here knows
about CCD: the scenes of :mod:`ccd.scenes` drive it.
"""

from __future__ import annotations

import pathlib
from collections.abc import Callable

import anywidget
import traitlets

STATIC = pathlib.Path(__file__).parent / "static"
KINDS = ("chain2d", "chain3d", "watch", "teach")


class SceneCanvas(anywidget.AnyWidget):
    """The canvas of a scene, drawn in the browser from `config` and the frames shown.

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
    >>> canvas.key_seq     # no key pressed yet
    0
    """

    _esm = STATIC / "scene.js"
    _css = STATIC / "scene.css"
    kind = traitlets.Unicode("chain2d").tag(sync=True)
    config = traitlets.Dict().tag(sync=True)
    first_frame = traitlets.Dict().tag(sync=True)

    def __init__(self, kind: str, config: dict, on_key: Callable[[str], None] | None = None,
                 on_views: Callable[[int], None] | None = None) -> None:
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        super().__init__(kind=kind, config=dict(config))
        self._on_key = on_key
        self._on_views = on_views
        self._frame: dict = {}
        self.views = 0
        self.key_seq = 0
        self.on_msg(self._receive)

    @property
    def frame(self) -> dict:
        """The frame drawn now (the last one given to :meth:`show`)."""
        return self._frame

    def show(self, frame: dict) -> None:
        """Draw `frame` in every open view, at once.

        While no view is open, it is kept in `first_frame` instead: the frame a
        view draws when it opens (an opening view then asks for the latest).
        """
        self._frame = dict(frame, keys=self.key_seq)
        if self.views:
            self.send({"type": "frame", "frame": self._frame})
        else:
            self.first_frame = self._frame

    def _receive(self, _widget, content, _buffers) -> None:
        kind = content.get("type") if isinstance(content, dict) else None
        if kind == "key" and self._on_key is not None:
            self.key_seq = int(content.get("seq", self.key_seq + 1))
            self._on_key(str(content.get("key", "")))
        elif kind == "view":
            self._view_opened() if content.get("open") else self._view_closed()

    def _view_opened(self) -> None:
        self.views += 1
        self.send({"type": "frame", "frame": self._frame})
        if self._on_views is not None:
            self._on_views(self.views)

    def _view_closed(self) -> None:
        self.views = max(0, self.views - 1)
        if not self.views:
            self.first_frame = self._frame
        if self._on_views is not None:
            self._on_views(self.views)
