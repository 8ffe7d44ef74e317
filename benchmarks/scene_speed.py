"""How fast do the live scenes answer? ccd.scenes against a minimal floor and ipympl.

Starts JupyterLab on 127.0.0.1 and, for each subject in turn, opens a notebook that
shows that subject *alone* (its own page and kernel, both closed before the next), in
headless Chromium:

- ``ChainScene2D``, ``ChainScene3D``: the course's scenes, frame loop playing;
- ``RaceScene2D``: notebook 05's race (the same CCD step, FABRIK and damped least squares
  each frame, three chains drawn): its latency must stay within
  :data:`RACE_MARGIN_MS` of ChainScene2D's, its frame loop at 50 frames/s or more;
- ``minimal floor``: the least a kernel-driven canvas can do — an anywidget canvas whose
  key press goes to the kernel as a custom message, the kernel runs the same CCD step
  and sends the points back as a custom message, JavaScript draws them; a bare asyncio
  loop steps it 60 times a second. No scene can answer faster on this machine;
- ``ipympl baseline``: a naive ``%matplotlib widget`` figure redrawn on each key.

Measured for each:

- latency: a real key press (CDP input) on the focused canvas → the first animation
  frame whose canvas shows the chain moved by it. A ``requestAnimationFrame`` loop of
  the page reads, once per frame, what the canvas shows: for ours and the floor, the
  key sequence number that the drawn frame answers (``data-keys``, written by the draw
  itself: cheap, and exact even while the loop keeps drawing); for ipympl, whose
  drawing we do not own, a hash of the canvas pixels. A scene that draws in an
  animation frame callback (ours) draws after that loop's read of the same frame: a
  MutationObserver on ``data-keys`` dates such a draw to the frame it is painted in.
  ``--cross-check`` also measures ChainScene2D with the pixel detector (which sees such
  a draw one frame late);
- redraws/s: animation frames whose canvas changed, per second, while held keys
  (auto-repeat at 30 Hz) keep the target moving; and the kernel's frame loop rate;
- the kernel's CPU (% of one core) while the scene rests (the chain converged, the
  target still, the page open), then once the page is closed (no view any more).

JupyterLab and Chromium are driven by the browser tests' harness,
``tests/browser/jupyterlab.py``. Run from the repository's root:
``python -m benchmarks.scene_speed [--presses N] [--only NAME ...] [--load N] [--plain-lab]
[--json]``
(about 3 minutes, twice that with ``--load``; the server, the browser and the busy
processes are stopped at the end).

- ``--load N``: after the quiet run, the same run again with N busy processes of the
  benchmark's own (one core's worth of work each) for its whole length;
- ``--plain-lab``: JupyterLab started as ``jupyter lab`` starts it, without the course's
  settings (``python -m ccd lab``, :mod:`ccd.course.lab`: JupyterLab does not show the
  kernel busy for a widget's messages, and the kernel's websocket sends each message at
  once), for every subject;
- ``--json``: one JSON object on stdout (the tables on stderr): ``target_median_ms``,
  ``target_p90_ms`` (key -> the target the page moves itself, on screen),
  ``chain_median_ms``, ``chain_p90_ms`` (ChainScene2D, key -> the chain on screen),
  ``floor_median_ms``, ``floor_p90_ms``, ``chain_way`` and ``floor_way`` (key -> the page
  received the kernel's frame answering it: ``received_median_ms``, ``received_p90_ms``),
  ``ipympl_median_ms``, ``ipympl_p90_ms``, ``held_frames_per_s`` (draws while keys are
  held), ``held_moving_frames_per_s`` (the kernel's frames received in that window in which
  the chain or the target moved), ``scenes`` (the same per scene of ours, and where the
  chain's time goes: the kernel's frame, key -> frame received, received -> drawn, a draw),
  ``load_average``, ``lab`` (the command that started JupyterLab); with ``--load``,
  ``load``: the same figures under that load.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import nbformat

from benchmarks import held_keys
from ccd.scenes.canvas import VIEW_SILENCE
from tests.browser import jupyterlab as lab

PRESSES = 40
ROUNDS = 2
GOAL = {"median_ms": 25.0, "p90_ms": 45.0, "fps": 50.0, "rest_cpu": 1.0}
RACE_MARGIN_MS = 5.0
"""The race's key → on screen median may exceed ChainScene2D's by at most this much."""
STILL_WAIT = 3.0
"""Seconds left to the scene to converge and rest before its CPU is read."""
GONE_WAIT = VIEW_SILENCE + 1.5
"""Seconds after the page is closed before the kernel's CPU is read (a view silent for
:data:`~ccd.scenes.canvas.VIEW_SILENCE` s is gone)."""
CPU_SECONDS = 5.0
"""Seconds over which the kernel's CPU is read."""

STEPS = '''\
import numpy as np
from ccd import Chain
from ccd.scenes import ChainScene2D, ChainScene3D
from ccd.scenes.race import RaceScene2D
from ccd.solvers.ccd import ccd_step_2d, ccd_step_3d
'''

FLOOR_JS = r'''
export default { render({ model, el }) {
  const root = document.createElement("div"); root.className = "floor-scene"; el.appendChild(root);
  const canvas = document.createElement("canvas"); canvas.width = 640; canvas.height = 480;
  canvas.tabIndex = 0; root.appendChild(canvas);
  const ctx = canvas.getContext("2d");
  let keys = 0;
  canvas.addEventListener("keydown", (e) => {
    if (!e.key.startsWith("Arrow")) return;
    e.preventDefault(); e.stopPropagation(); keys += 1;
    model.send({ key: e.key, seq: keys });
  });
  const screen = (p) => [320 + p[0] * 70, 240 - p[1] * 70];
  model.on("msg:custom", (m) => {
    root.__received = performance.now();
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, 640, 480);
    ctx.lineWidth = 9; ctx.strokeStyle = "#2f6db5"; ctx.beginPath();
    m.points.map(screen).forEach((s, i) => (i ? ctx.lineTo(s[0], s[1]) : ctx.moveTo(s[0], s[1])));
    ctx.stroke();
    const t = screen(m.target);
    ctx.strokeStyle = "#d7263d"; ctx.strokeRect(t[0] - 10, t[1] - 10, 20, 20);
    root.dataset.frame = String(m.frame); root.dataset.keys = String(m.keys);
  });
} };
'''

FLOOR = '''\
import asyncio
import anywidget

class Floor(anywidget.AnyWidget):
    """Key → custom message → the kernel steps and sends the points → JS draws."""
    _esm = FLOOR_JS
    MOVES = {"ArrowLeft": (0, -1), "ArrowRight": (0, 1), "ArrowDown": (1, -1), "ArrowUp": (1, 1)}

    def __init__(self):
        super().__init__()
        self.chain, self.target = Chain.straight([1.0, 0.8, 0.6, 0.4]), np.array([1.2, 1.0])
        self.frame = self.key_seq = 0
        self.sent = None
        self.on_msg(self.on_key)
        self.task = asyncio.get_running_loop().create_task(self.loop())

    def on_key(self, _widget, content, _buffers):
        axis, sign = self.MOVES[content["key"]]
        self.target[axis] += 0.05 * sign
        self.key_seq = content["seq"]
        self.step()

    def step(self):
        ccd_step_2d(self.chain, self.target, self.chain.n_joints - 1)
        self.frame += 1
        state = (self.chain.points.copy(), self.target.copy(), self.key_seq)
        if (self.sent is None or self.sent[2] != state[2]
                or np.max(np.abs(state[0] - self.sent[0])) > 1e-6):
            self.sent = state
            self.send({"points": state[0].tolist(), "target": state[1].tolist(),
                       "frame": self.frame, "keys": self.key_seq})

    async def loop(self):
        while True:
            self.step()
            await asyncio.sleep(1 / 60)

floor = Floor()
floor
'''

BASELINE = '''\
%matplotlib widget
import matplotlib
import matplotlib.pyplot as plt
for name in ("keymap.back", "keymap.forward", "keymap.pan", "keymap.zoom"):
    matplotlib.rcParams[name] = []
base_chain = Chain.straight([1.0, 0.8, 0.6, 0.4])
base_target = np.array([1.2, 1.0])
fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=100)
ax.set_xlim(-3.5, 3.5); ax.set_ylim(-3, 3); ax.set_aspect("equal")
(base_line,) = ax.plot(*base_chain.points.T, "o-", lw=6, ms=10)
(base_marker,) = ax.plot(*base_target, "rs", ms=14)
MOVES = {"left": (0, -1), "right": (0, 1), "up": (1, 1), "down": (1, -1)}

def on_key(event):
    if event.key in MOVES:
        axis, sign = MOVES[event.key]
        base_target[axis] += 0.05 * sign
        ccd_step_2d(base_chain, base_target, base_chain.n_joints - 1)
        base_line.set_data(*base_chain.points.T)
        base_marker.set_data([base_target[0]], [base_target[1]])
        fig.canvas.draw_idle()

fig.canvas.mpl_connect("key_press_event", on_key)
fig.canvas.header_visible = False
fig.canvas
'''


@dataclass(frozen=True)
class Subject:
    """One thing measured: the notebook cell that shows it and how its redraws are seen.

    `root` is the element whose ``data-keys`` / ``data-frame`` the drawing code writes
    (None: ipympl, seen by its pixels); `canvas` and `focus` are CSS selectors.
    """

    name: str
    cell: str
    canvas: str
    focus: str
    root: str | None
    ours: bool

    @property
    def detector(self) -> str:
        return "data-keys at rAF" if self.root else "pixel hash at rAF"


SUBJECTS = [
    Subject("minimal floor", "FLOOR_JS = " + repr(FLOOR_JS) + "\n" + FLOOR,
            ".floor-scene canvas", ".floor-scene canvas", ".floor-scene", False),
    Subject("ChainScene2D", "scene = ChainScene2D(ccd_step_2d)\nscene",
            ".ccd-scene canvas", ".ccd-scene canvas", ".ccd-scene", True),
    Subject("RaceScene2D", "scene = RaceScene2D(ccd_step_2d)\nscene",
            ".ccd-scene canvas", ".ccd-scene canvas", ".ccd-scene", True),
    Subject("ChainScene3D", "scene = ChainScene3D(ccd_step_3d)\nscene",
            ".ccd-scene canvas", ".ccd-scene canvas", ".ccd-scene", True),
    Subject("ipympl baseline", BASELINE, ".jupyter-matplotlib-canvas-div canvas",
            ".jupyter-matplotlib-canvas-div", None, False),
]


def notebook(subject: Subject) -> nbformat.NotebookNode:
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c)
                                         for c in (STEPS, subject.cell)])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    return nb


# --------------------------------------------------------------------- the page
def open_notebook(browser, server: lab.LabServer, name: str, width: int = 1300,
                  height: int = 1000):
    """A new page showing notebook `name`, all its cells run (the harness's Run All)."""
    page = browser.new_page(viewport={"width": width, "height": height})
    lab.open_notebook(page, server, name)
    result = lab.run_all(page)
    if result.unexecuted:
        raise RuntimeError(f"cells {result.unexecuted} of {name} did not run")
    return page


# --------------------------------------------------------------------- measuring
WATCHER = """([canvas, root]) => {
  // Once per animation frame, read what the canvas shows: the key sequence number its
  // drawn frame answers and its frame number (root's data-keys, data-frame), or, with
  // no root, a hash of its pixels (copied at a quarter of the size).
  let pixels = null;
  if (!root) {
    const small = document.createElement('canvas');
    small.width = Math.max(1, Math.round(canvas.width / 4));
    small.height = Math.max(1, Math.round(canvas.height / 4));
    const ctx = small.getContext('2d', { willReadFrequently: true });
    pixels = () => {
      ctx.drawImage(canvas, 0, 0, small.width, small.height);
      const data = ctx.getImageData(0, 0, small.width, small.height).data;
      let h = 0;
      for (let i = 0; i < data.length; i += 4) {
        h = (h * 31 + data[i] + 7 * data[i + 1] + 13 * data[i + 2]) | 0;
      }
      return h;
    };
  }
  const read = pixels ? () => { const h = pixels(); return [h, h]; }
                      : () => [root.dataset.keys, root.dataset.frame];
  if (window.__watch) window.__watch.stop = true;
  const [key, shown] = read();
  const w = { key, shown, t0: null, latencies: [], changes: 0, changedAt: performance.now(),
              record: true, stop: false, d0: null, drawn: [], pressedAt: null,
              frameAt: 0, inFrame: false, read, received: [],
              target: root ? root.dataset.shown : undefined, s0: null, targets: [] };
  window.__watch = w;
  if (root) {
    // The moment the draw itself runs: it writes data-keys right after drawing the
    // canvas, and a MutationObserver sees it before the browser paints the frame. A
    // draw run by an animation frame callback (after this loop's own, in the same frame)
    // is painted in that frame: it is on screen at that frame's time.
    if (window.__drawObserver) window.__drawObserver.disconnect();
    window.__drawObserver = new MutationObserver(() => {
      const v = window.__watch, k = root.dataset.keys, t = root.dataset.shown;
      if (v.d0 !== null && k !== v.pressedAt) {
        v.drawn.push(performance.now() - v.d0);
        const at = root.__ccd ? root.__ccd.receivedAt : root.__received;
        if (at !== undefined) v.received.push(at - v.d0);
        v.d0 = null;
      }
      if (v.inFrame && k !== v.key) {
        v.key = k;
        if (v.t0 !== null) { v.latencies.push(v.frameAt - v.t0); v.t0 = null; }
      }
      // The target the page moves itself (ours only): data-shown, the last input drawn.
      if (t !== undefined && t !== v.target) {
        v.target = t;
        if (v.s0 !== null) {
          v.targets.push((v.inFrame ? v.frameAt : performance.now()) - v.s0); v.s0 = null;
        }
      }
    });
    window.__drawObserver.observe(root, { attributes: true,
                                          attributeFilter: ['data-keys', 'data-shown'] });
  }
  if (!window.__keyListener) {
    window.__keyListener = true;
    window.addEventListener('keydown', () => {
      const v = window.__watch;
      if (v.record && v.t0 === null) {
        v.t0 = performance.now(); v.d0 = v.t0; v.pressedAt = v.read()[0];
        if (v.target !== undefined) v.s0 = v.t0;
      }
    }, true);
  }
  // inFrame: from this loop's callback to the first task after the frame's rendering.
  const after = new MessageChannel();
  after.port1.onmessage = () => { w.inFrame = false; };
  const loop = () => {
    if (w.stop) return;
    const now = performance.now(), [k, s] = read();
    w.frameAt = now; w.inFrame = true; after.port2.postMessage(0);
    if (s !== w.shown) { w.shown = s; w.changes += 1; w.changedAt = now; }
    if (k !== w.key) {
      w.key = k;
      if (w.t0 !== null) { w.latencies.push(now - w.t0); w.t0 = null; }
    }
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
}"""
SETTLE = """([quiet, timeout]) => new Promise(done => {
  // Until the canvas has not changed for `quiet` ms (at most `timeout` ms).
  const w = window.__watch, start = performance.now();
  const check = () => {
    const now = performance.now();
    if ((now - w.changedAt > quiet && w.t0 === null && w.s0 === null)
        || now - start > timeout) done();
    else setTimeout(check, 10);
  };
  check();
})"""
FLOOD = held_keys.page_function("""
  // What a held key sends (benchmarks/held_keys.py): the same event stream for every
  // subject.
  const w = window.__watch, root = target.closest('.ccd-scene, .floor-scene');
  const frame = () => (root ? Number(root.dataset.frame) : 0);
  w.record = false;
  const counts = () => (root && root.__ccd ? { ...root.__ccd } : null);
  const changes0 = w.changes, frame0 = frame(), t0 = performance.now(), before = counts();
  const sent = await holdKeys(target, seconds, rate);
  const dt = (performance.now() - t0) / 1000, after = counts();
  w.record = true;
  const draws = after ? after.draws - before.draws : 0;
  const held = after ? { draws: draws / dt, moving: (after.moving - before.moving) / dt,
                         drawMs: (after.drawing - before.drawing) / Math.max(1, draws) } : null;
  return { redraws: (w.changes - changes0) / dt, loop: (frame() - frame0 - sent) / dt, sent, held };
""")


def watch(page, subject: Subject) -> None:
    canvas = page.locator(subject.canvas).first.element_handle()
    root = page.locator(subject.root).first.element_handle() if subject.root else None
    page.evaluate(WATCHER, [canvas, root])


def settle(page, quiet_ms: int = 100, timeout_ms: int = 1500) -> None:
    page.evaluate(SETTLE, [quiet_ms, timeout_ms])


def measure_latency(page, subject: Subject, presses: int) -> list[float]:
    """Milliseconds from each key press to the first animation frame showing its answer."""
    focus = page.locator(subject.focus).first
    focus.scroll_into_view_if_needed()
    try:
        focus.click(position={"x": 5, "y": 5}, timeout=10000)
    except lab_errors() as exc:  # ipympl's toolbar, faded in down that side, took it
        print(f"  {subject.name}: clicked in the middle ({type(exc).__name__})",
              file=sys.stderr)
        box = focus.bounding_box()
        focus.click(position={"x": box["width"] / 2, "y": box["height"] / 2}, force=True)
    watch(page, subject)
    settle(page)
    page.evaluate("() => { const w = window.__watch; w.latencies = []; w.drawn = [];"
                  " w.t0 = null; w.d0 = null; w.s0 = null; w.targets = []; w.received = []; }")
    for i in range(presses):
        page.keyboard.press("ArrowRight" if (i // 10) % 2 == 0 else "ArrowLeft")
        page.wait_for_function("(n) => window.__watch.latencies.length > n", arg=i,
                               timeout=5000)
        settle(page)
    return page.evaluate("() => { const w = window.__watch;"
                         " return [w.latencies, w.drawn, w.targets, w.received]; }")


def lab_errors() -> type[Exception]:
    """What a click that another element intercepts raises (Playwright's timeout)."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    return PlaywrightTimeout


def measure_fps(page, subject: Subject, seconds: float = 3.0) -> dict:
    """Redraws on screen per second while held keys move the target (and the loop's rate)."""
    watch(page, subject)
    focus = page.locator(subject.canvas).first.element_handle()
    return page.evaluate(FLOOD, [focus, seconds, 30])


# --------------------------------------------------------------------- report
def percentile_90(values: list[float]) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(0.9 * (len(ordered) - 1))))]


@dataclass
class Row:
    name: str
    detector: str
    latencies: list[float]
    fps: list[float]
    loop_fps: list[float] | None
    drawn: list[float] = field(default_factory=list)
    rest_cpu: list[float] = field(default_factory=list)
    closed_cpu: list[float] = field(default_factory=list)
    targets: list[float] = field(default_factory=list)
    """Ours: key press -> first animation frame showing the target moved (the page's)."""
    received: list[float] = field(default_factory=list)
    """Ours and the floor: key press -> the page received the kernel's frame answering it."""
    held: list[dict] = field(default_factory=list)
    """Ours, keys held: draws/s, kernel frames that moved/s, ms per draw."""
    step_ms: list[float] = field(default_factory=list)
    """Ours: the kernel's frame (the step, its checks, the message sent), ms."""

    @property
    def median(self) -> float:
        return statistics.median(self.latencies)

    @property
    def p90(self) -> float:
        return percentile_90(self.latencies)

    @property
    def drawn_median(self) -> float | None:
        return statistics.median(self.drawn) if self.drawn else None

    @property
    def drawn_p90(self) -> float | None:
        return percentile_90(self.drawn) if self.drawn else None

    @property
    def redraws(self) -> float | None:
        return statistics.mean(self.fps) if self.fps else None

    @property
    def loop(self) -> float | None:
        return statistics.mean(self.loop_fps) if self.loop_fps else None

    @property
    def resting(self) -> float | None:
        return statistics.mean(self.rest_cpu) if self.rest_cpu else None

    @property
    def closed(self) -> float | None:
        return statistics.mean(self.closed_cpu) if self.closed_cpu else None


def kernel_cpu(server: lab.LabServer, wait: float) -> float:
    """The kernel's CPU (% of one core) over :data:`CPU_SECONDS`, after `wait` seconds."""
    time.sleep(wait)
    return lab.cpu_percent(lab.kernel_process(server), CPU_SECONDS)


def measure(browser, server: lab.LabServer, subject: Subject, presses: int,
            cross_check: bool) -> list[Row]:
    """Open `subject` alone in a fresh page and kernel, measure it, close both."""
    name = subject.name.replace(" ", "_") + ".ipynb"
    nbformat.write(notebook(subject), server.root_dir / name)
    started = time.monotonic()
    page = open_notebook(browser, server, name)
    try:
        page.wait_for_selector(subject.canvas, timeout=30000)
        page.wait_for_timeout(500)
        opened = time.monotonic()
        latencies, drawn, targets, received = measure_latency(page, subject, presses)
        fps = measure_fps(page, subject)
        row = Row(subject.name, subject.detector, latencies, [fps["redraws"]],
                  [fps["loop"]] if subject.root else None, drawn, targets=targets,
                  received=received, held=[fps["held"]] if fps.get("held") else [])
        if subject.ours:
            row.step_ms.append(kernel_frame_ms(server))
        rows = [row]
        if cross_check and subject.root:
            pixels = Subject(subject.name + " (px)", subject.cell, subject.canvas,
                             subject.focus, None, subject.ours)
            settle(page, timeout_ms=3000)
            rows.append(Row(pixels.name, pixels.detector,
                            measure_latency(page, pixels, presses)[0], [], None))
        row.rest_cpu.append(kernel_cpu(server, STILL_WAIT))
        page.close()
        row.closed_cpu.append(kernel_cpu(server, GONE_WAIT))
        print(f"  {subject.name}: opened in {opened - started:.0f} s, measured in "
              f"{time.monotonic() - opened:.0f} s", file=sys.stderr)
        return rows
    finally:
        if not page.is_closed():
            page.close()
        lab.shutdown_kernels(server)


FRAME_COST = """(lambda t, n: (t.perf_counter(), [scene._advance() for _ in range(n)],
  t.perf_counter()))(__import__('time'), 100)"""


def kernel_frame_ms(server: lab.LabServer) -> float:
    """What one frame of the scene costs the kernel (its step, checks, message), ms."""
    client = lab.kernel_client(server)
    try:
        start, _, end = lab.kernel_eval(client, FRAME_COST.replace("\n", " "), timeout=30)
    except (RuntimeError, TimeoutError, ValueError, SyntaxError):
        return float("nan")
    finally:
        client.stop_channels()
    return (end - start) * 1000 / 100


def merge(rows: list[Row]) -> list[Row]:
    """The rows of all rounds, one per subject (latencies pooled, rates averaged)."""
    merged: dict[str, Row] = {}
    for row in rows:
        if row.name not in merged:
            merged[row.name] = Row(row.name, row.detector, [], [], None)
        into = merged[row.name]
        into.latencies += row.latencies
        into.drawn += row.drawn
        into.fps += row.fps
        into.rest_cpu += row.rest_cpu
        into.closed_cpu += row.closed_cpu
        into.targets += row.targets
        into.received += row.received
        into.held += row.held
        into.step_ms += row.step_ms
        if row.loop_fps is not None:
            into.loop_fps = (into.loop_fps or []) + row.loop_fps
    return list(merged.values())


def print_table(rows: list[Row]) -> None:
    base = next((r for r in rows if r.name == "ipympl baseline"), None)
    floor = next((r for r in rows if r.name == "minimal floor"), None)
    print(f"\n{'subject':<20}{'presses':>8}{'drawn':>7}{'p90':>6}{'screen':>8}{'p90':>6}"
          f"{'redraws/s':>10}{'loop fps':>9}{'- floor':>9}{'base/ours':>10}{'ours/base':>10}"
          f"{'rest':>7}{'closed':>7}  detected by")
    print(f"{'':<20}{'':>8}{'ms':>7}{'ms':>6}{'ms':>8}{'ms':>6}{'':>10}{'':>9}{'ms':>9}"
          f"{'latency':>10}{'redraws':>10}{'CPU %':>7}{'CPU %':>7}")
    for row in rows:
        redraws, loop = row.redraws, row.loop
        cells = [f"{redraws:.1f}" if redraws is not None else "—",
                 f"{loop:.1f}" if loop is not None else "—",
                 f"{row.median - floor.median:+.1f}" if floor else "—",
                 f"{base.median / row.median:.2f}" if base else "—",
                 f"{redraws / base.redraws:.1f}" if base and redraws is not None else "—"]
        drawn = (f"{row.drawn_median:>7.1f}{row.drawn_p90:>6.1f}" if row.drawn
                 else f"{'—':>7}{'—':>6}")
        cpu = "".join(f"{value:>7.1f}" if value is not None else f"{'—':>7}"
                      for value in (row.resting, row.closed))
        print(f"{row.name:<20}{len(row.latencies):>8}{drawn}{row.median:>8.1f}{row.p90:>6.1f}"
              f"{cells[0]:>10}{cells[1]:>9}{cells[2]:>9}{cells[3]:>10}{cells[4]:>10}{cpu}"
              f"  {row.detector}")
    print(f"goal: median <= {GOAL['median_ms']:.0f} ms, p90 <= {GOAL['p90_ms']:.0f} ms, "
          f"frame loop >= {GOAL['fps']:.0f} frames/s, resting kernel < {GOAL['rest_cpu']:.0f} %"
          " of a core.\n"
          "drawn: real key press -> the scene's draw of the answer has run (a MutationObserver "
          "on data-keys);\nscreen: key press -> first animation frame showing it; '- floor': "
          "screen median minus the floor's;\nredraws/s: animation frames whose canvas changed "
          "while keys are held (auto-repeat 30 Hz); loop fps: steps of the kernel's frame loop;\n"
          "rest / closed CPU %: the kernel's share of one core, the scene still and its page "
          "open / the page closed.")
    print_race(rows)


def print_race(rows: list[Row]) -> None:
    """Notebook 05's goal: the race as quick to answer as notebook 03's scene, 50 frames/s."""
    race = next((r for r in rows if r.name == "RaceScene2D"), None)
    plain = next((r for r in rows if r.name == "ChainScene2D"), None)
    if race is None or plain is None:
        return
    margin = race.median - plain.median
    loop = race.loop if race.loop is not None else float("nan")
    verdict = "met" if margin <= RACE_MARGIN_MS and loop >= GOAL["fps"] else "NOT met"
    print(f"race vs ChainScene2D: key -> on screen median {margin:+.1f} ms (goal <= "
          f"+{RACE_MARGIN_MS:.0f} ms), race frame loop {loop:.1f} frames/s (goal >= "
          f"{GOAL['fps']:.0f}): {verdict}")


def print_breakdown(rows: list[Row]) -> None:
    """The floor's and ours: key -> the kernel's frame received, and on screen; ours: the
    target the page moves, and where the rest of the chain's time goes."""
    for row in rows:
        if row.received:
            way = message_way(row)
            print(f"{row.name}: key -> kernel's frame received {way['received_median_ms']:.1f} / "
                  f"{way['received_p90_ms']:.1f} ms, -> on screen {row.median:.1f} / "
                  f"{row.p90:.1f} ms (median / p90)")
        if not row.targets:
            continue
        parts = breakdown(row)
        print(f"{row.name}: key -> target on screen {median_of(row.targets):.1f} / "
              f"{p90_of(row.targets):.1f} ms (median / p90); held keys: "
              f"{parts['held_frames_per_s']:.1f} draws/s for "
              f"{parts['held_moving_frames_per_s']:.1f} kernel frames/s that moved; the "
              f"chain: kernel frame {parts['kernel_frame_ms']:.2f} ms, frame received -> drawn "
              f"{parts['received_to_drawn_ms']:.1f} ms (a draw takes {parts['draw_ms']:.2f} ms)")


def median_of(values: list[float]) -> float:
    return statistics.median(values) if values else float("nan")


def p90_of(values: list[float]) -> float:
    return percentile_90(values) if values else float("nan")


def breakdown(row: Row) -> dict:
    """Where the time of `row` (ours) goes, medians in ms, and its held-key rates."""
    return {
        "kernel_frame_ms": median_of(row.step_ms),
        "key_to_frame_received_ms": median_of(row.received),
        "received_to_drawn_ms": median_of(row.drawn) - median_of(row.received),
        "draw_ms": median_of([h["drawMs"] for h in row.held]),
        "held_frames_per_s": median_of([h["draws"] for h in row.held]),
        "held_moving_frames_per_s": median_of([h["moving"] for h in row.held]),
    }


def message_way(row: Row) -> dict:
    """Key press -> the page received the kernel's frame answering it: median and p90, ms."""
    return {"received_median_ms": median_of(row.received),
            "received_p90_ms": p90_of(row.received)}


def summary(rows: list[Row]) -> dict:
    """The figures of the issue's goals (``--json``): ChainScene2D's, the floor's, ipympl's;
    and, per scene of ours, the same and where the time goes."""
    by_name = {row.name: row for row in rows}
    chain = by_name.get("ChainScene2D")
    floor, base = by_name.get("minimal floor"), by_name.get("ipympl baseline")
    out: dict = {}
    if chain is not None:
        parts = breakdown(chain)
        out.update(target_median_ms=median_of(chain.targets), target_p90_ms=p90_of(chain.targets),
                   chain_median_ms=chain.median, chain_p90_ms=chain.p90,
                   held_frames_per_s=parts["held_frames_per_s"],
                   held_moving_frames_per_s=parts["held_moving_frames_per_s"])
    if floor is not None:
        out.update(floor_median_ms=floor.median, floor_p90_ms=floor.p90,
                   floor_way=message_way(floor))
    if chain is not None:
        out["chain_way"] = message_way(chain)
    if base is not None:
        out.update(ipympl_median_ms=base.median, ipympl_p90_ms=base.p90)
    out["scenes"] = {row.name: {"target_median_ms": median_of(row.targets),
                                "target_p90_ms": p90_of(row.targets),
                                "chain_median_ms": row.median, "chain_p90_ms": row.p90,
                                **breakdown(row)}
                     for row in rows if row.targets}
    return out


def burn() -> None:
    """One busy process of ``--load``: a core's worth of work, until stopped."""
    while True:
        pass


def start_load(processes: int) -> list:
    """`processes` busy processes (``--load``), the same for every subject."""
    import multiprocessing

    busy = [multiprocessing.Process(target=burn, daemon=True) for _ in range(processes)]
    for process in busy:
        process.start()
    return busy


def stop_load(busy: list) -> None:
    for process in busy:
        process.terminate()
        process.join(5)


def run_subjects(browser, server: lab.LabServer, subjects: list[Subject], rounds: int,
                 presses: int, cross_check: bool) -> tuple[list[Row], list[float]]:
    """Every subject, `rounds` times in turn; the rows merged, and the load averages (1 min)
    before and after."""
    before, rows = os.getloadavg()[0], []
    for _round in range(rounds):
        for subject in subjects:
            rows += measure(browser, server, subject, presses,
                            cross_check and subject.name == "ChainScene2D")
    return merge(rows), [before, os.getloadavg()[0]]


def report(rows: list[Row], load: list[float], title: str) -> None:
    print(f"\n== {title} (load average {load[0]:.1f} -> {load[1]:.1f} on "
          f"{os.cpu_count()} cores)")
    print_table(rows)
    print_breakdown(rows)


def main(argv: list[str] | None = None) -> int:
    from playwright.sync_api import sync_playwright

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--presses", type=int, default=PRESSES,
                        help="key presses per subject, split over the rounds")
    parser.add_argument("--rounds", type=int, default=ROUNDS,
                        help="the subjects are measured in turn, this many times")
    parser.add_argument("--only", nargs="*", help="names of subjects to measure, in order")
    parser.add_argument("--cross-check", action="store_true",
                        help="also measure ChainScene2D with the pixel detector")
    parser.add_argument("--load", type=int, default=0, metavar="N",
                        help="measure again with N busy processes of the benchmark's own")
    parser.add_argument("--plain-lab", action="store_true",
                        help="start JupyterLab as `jupyter lab` does, not as `python -m ccd lab`")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object of the figures (the tables go to stderr)")
    args = parser.parse_args(argv)
    by_name = {s.name: s for s in SUBJECTS}
    unknown = [name for name in args.only or [] if name not in by_name]
    if unknown:
        parser.error(f"unknown subjects {unknown}; choose among {list(by_name)}")
    subjects = [by_name[name] for name in args.only] if args.only else SUBJECTS
    per_round = max(1, -(-args.presses // args.rounds))
    started = time.monotonic()
    phases: list[tuple[str, list[Row], list[float]]] = []
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp) / "root"
        root.mkdir()
        server = lab.start_lab(root, Path(tmp) / "state", plain=args.plain_lab)
        try:
            with sync_playwright() as p:
                browser = lab.launch_chromium(p)
                try:
                    run = (browser, server, subjects, args.rounds, per_round, args.cross_check)
                    phases.append(("quiet", *run_subjects(*run)))
                    if args.load:
                        busy = start_load(args.load)
                        try:
                            phases.append((f"--load {args.load}", *run_subjects(*run)))
                        finally:
                            stop_load(busy)
                finally:
                    browser.close()
        finally:
            lab.stop_lab(server)
    out = sys.stderr if args.json else sys.stdout
    command = "jupyter lab" if args.plain_lab else "python -m ccd lab"
    with contextlib.redirect_stdout(out):
        print(f"JupyterLab started by {command}")
        for title, rows, load in phases:
            report(rows, load, title)
        print(f"(measured in {time.monotonic() - started:.0f} s: {args.rounds} rounds, each "
              f"subject alone in a fresh page and kernel)")
    if args.json:
        figures = dict(summary(phases[0][1]), load_average=phases[0][2], lab=command)
        if args.load:
            figures["load"] = dict(summary(phases[1][1]), processes=args.load,
                                   load_average=phases[1][2])
        print(json.dumps(figures, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
