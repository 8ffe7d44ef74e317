"""The browser-drawn canvas shared by every live scene (an ``anywidget`` widget).

The kernel syncs ``config`` (what does not change: sizes, extent of the view, the
palette's colours, the words written under the canvas) and ``first_frame`` (what a view
draws when it opens). Every later frame (the points q_0 … e, the target t, the readouts,
the banner) travels as a custom message ``{"type": "frame", "frame": {...}}``, drawn by
``static/scene.js`` at the next animation frame (frames arriving together are drawn one per
animation frame, in turn; two wait at most, the older ones dropped, so that a frame, the
answer to an input too, is drawn at most one animation frame late). Key presses come back as
custom messages ``{"type": "key", "key": ..., "seq": n}``, and the target dragged
with a slider or the pointer as ``{"type": "move", "target": [...], "axis": k, "seq": n}``
(``axis``: the slider's, -1 for the pointer), numbered in the same sequence as the keys:
each view numbers its own inputs, and each frame carries ``inputs``, for each view, the
sequence number of the last input it answers (and ``keys``, the last of any view's). A key
let go, or the pointer, comes back as ``{"type": "release"}``. The page draws the moved
target at once and reconciles with these frames (``static/scene.js``). Each frame sent is
numbered too (``sent``), and each input says the number of the last frame its view received
(``got``): while inputs keep coming, the canvas knows how many frames are still on their way
to that view (:attr:`SceneCanvas.lagging`), and a scene holds back its frame loop's steps
rather than pile up frames the page cannot draw yet (a busy machine or network).

Each view says ``{"type": "view", "open": true, "id": ...}`` when it opens,
``{"type": "beat", "id": ...}`` every :data:`BEAT` seconds while it lives, and
``open: false`` when it is removed. A view silent for :data:`VIEW_SILENCE` seconds (a
closed tab, a notebook closed in JupyterLab, a browser gone) counts as gone; when it speaks
again (a tab shown again), it is sent the latest frame. Nothing here knows
about CCD: the scenes of :mod:`ccd.scenes` drive it.
"""

from __future__ import annotations

import pathlib
import time
from collections.abc import Callable

import anywidget
import traitlets

STATIC = pathlib.Path(__file__).parent / "static"
KINDS = ("chain2d", "chain3d", "watch", "teach", "race", "limits")
BEAT = 5.0
"""Seconds between a view's heartbeats (``BEAT_MS`` in ``static/scene.js``). Each message
turns the kernel busy then idle, and, in a JupyterLab started without the course's settings
(``jupyter lab``, not ``python -m ccd lab``: :mod:`ccd.course.lab`), JupyterLab then fetches
its busy favicon: there, a beat every second cost a resting page about 1 % of a core
(``benchmarks/class_capacity.py``)."""
VIEW_SILENCE = 12.0
"""Seconds without a message from a view after which it counts as gone: two beats missed,
and 2 s more (a hidden tab's timers wake at most once a second, a busy kernel reads its
messages late). After 5 minutes hidden, Chromium wakes a tab's timers once a minute: its
view then counts as gone, and comes back with each beat."""
IN_FLIGHT = 6
"""Frames sent that a view has not received yet beyond which the canvas is
:attr:`SceneCanvas.lagging` (six frames: 0.1 s at 60 frames a second)."""
SAID_FOR = 0.1
"""Seconds during which what an input said of the frames its view received still holds."""


class SceneCanvas(anywidget.AnyWidget):
    """The canvas of a scene, drawn in the browser from `config` and the frames shown.

    Parameters
    ----------
    kind : str
        The drawing mode: ``"chain2d"``, ``"chain3d"``, ``"watch"`` or ``"teach"``.
    config : dict
        Static settings (``width``, ``height``, ``extent``, ``reach``, ``center``,
        ``colours``, ``texts``: the hint lines, ``hint`` and ``unfocused``).
    on_key : callable, optional
        Called with ``"left"``, ``"right"``, ``"up"``, ``"down"``, ``"v"`` or ``"b"``
        at each key press on the canvas (auto-repeats included), and with ``"release"``
        when the key (or the target dragged by the pointer) is let go.
    on_move : callable, optional
        Called with ``(target, axis)`` when the page moved the target: a list of numbers,
        and the slider's axis (None for the pointer).
    on_views : callable, optional
        Called with the number of live views when a view opens, comes back or closes.
    clock : callable, optional
        Seconds, monotonic (tests give their own).

    Examples
    --------
    >>> canvas = SceneCanvas("watch", {"width": 400, "height": 400})
    >>> canvas.show({"points": [[0, 0], [1, 0]]})
    >>> canvas.frame["points"]
    [[0, 0], [1, 0]]
    >>> canvas.key_seq, canvas.views     # no key pressed yet, no view open
    (0, 0)
    >>> canvas.receive({"type": "view", "open": True, "id": "a"})
    >>> canvas.views
    1
    """

    _esm = STATIC / "scene.js"
    _css = STATIC / "scene.css"
    kind = traitlets.Unicode("chain2d").tag(sync=True)
    config = traitlets.Dict().tag(sync=True)
    first_frame = traitlets.Dict().tag(sync=True)

    def __init__(self, kind: str, config: dict, on_key: Callable[[str], None] | None = None,
                 on_move: Callable[[list, int | None], None] | None = None,
                 on_views: Callable[[int], None] | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        super().__init__(kind=kind, config=dict(config))
        self._on_key = on_key
        self._on_move = on_move
        self._inputs: dict[str, int] = {}  # view id → the number of its last input
        self._on_views = on_views
        self._clock = clock
        self._frame: dict = {}
        self._seen: dict[str, float] = {}  # view id → when it last said it lives
        self._sent = 0  # frames sent to the views
        self._got: dict[str, tuple[int, float]] = {}  # view id → (its last frame, said when)
        self.key_seq = 0
        self.on_msg(lambda _widget, content, _buffers: self.receive(content))

    @property
    def frame(self) -> dict:
        """The frame drawn now (the last one given to :meth:`show`)."""
        return self._frame

    @property
    def views(self) -> int:
        """How many views are alive (heard from in the last :data:`VIEW_SILENCE` s)."""
        now = self._clock()
        return sum(now - seen < VIEW_SILENCE for seen in self._seen.values())

    def show(self, frame: dict) -> None:
        """Draw `frame` in every live view.

        While no view lives, it is kept in `first_frame` instead: the frame a
        view draws when it opens (an opening view then asks for the latest).
        """
        self._frame = dict(frame, keys=self.key_seq, inputs=dict(self._inputs))
        if self.views:
            self._sent += 1
            self._frame["sent"] = self._sent
            self.send({"type": "frame", "frame": self._frame})
        else:
            self.first_frame = self._frame

    @property
    def lagging(self) -> bool:
        """True when an input of the last :data:`SAID_FOR` seconds said that its view has
        not received more than :data:`IN_FLIGHT` of the frames sent since.

        Examples
        --------
        >>> now = [0.0]
        >>> canvas = SceneCanvas("chain2d", {}, on_key=lambda key: None, clock=lambda: now[0])
        >>> canvas.send = lambda content, buffers=None: None
        >>> canvas.receive({"type": "view", "open": True, "id": "a"})
        >>> for _ in range(10):
        ...     canvas.show({"points": []})
        >>> canvas.receive({"type": "key", "key": "up", "seq": 1, "got": 2, "id": "a"})
        >>> canvas.lagging                   # frames 3 … 10 are on their way
        True
        >>> now[0] = 0.2                     # no input said anything since
        >>> canvas.lagging
        False
        """
        now = self._clock()
        return any(now - said < SAID_FOR and self._sent - got > IN_FLIGHT
                   for got, said in self._got.values())

    def receive(self, content) -> None:
        """Handle a message a view sent: a key, a heartbeat, a view opened or closed.

        Every message carries the view's ``id``: any of them says the view lives.
        """
        if not isinstance(content, dict):
            return
        kind, view = content.get("type"), str(content.get("id", ""))
        if kind == "view" and not content.get("open"):
            self._view_closed(view)
            return
        self._alive(view, opened=kind == "view")
        if kind == "key" and self._on_key is not None:
            self._numbered(view, content)
            self._on_key(str(content.get("key", "")))
        elif kind == "move" and self._on_move is not None:
            self._numbered(view, content)
            axis = content.get("axis")
            self._on_move(content.get("target"), axis if isinstance(axis, int) and axis >= 0
                          else None)
        elif kind == "release" and self._on_key is not None:
            self._on_key("release")

    def _numbered(self, view: str, content: dict) -> None:
        """An input of `view` arrived: the frames from now on answer it."""
        seq, got = content.get("seq"), content.get("got")
        self.key_seq = int(seq) if isinstance(seq, int) else self.key_seq + 1
        self._inputs[view] = self.key_seq
        if isinstance(got, int) and not isinstance(got, bool):
            self._got[view] = (got, self._clock())

    def _alive(self, view: str, opened: bool) -> None:
        returning = self.views == 0  # a silent view speaks again (a tab shown again)
        self._seen[view] = self._clock()
        if opened or returning:
            self.send({"type": "frame", "frame": self._frame})
            if self._on_views is not None:
                self._on_views(self.views)

    def _view_closed(self, view: str) -> None:
        self._seen.pop(view, None)
        self._inputs.pop(view, None)
        self._got.pop(view, None)
        if not self.views:
            self.first_frame = self._frame
        if self._on_views is not None:
            self._on_views(self.views)
