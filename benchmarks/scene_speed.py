"""How fast do the live scenes answer? ccd.scenes against a naive ipympl figure.

Starts JupyterLab on 127.0.0.1, opens a generated notebook in headless Chromium
and measures, in the same run:

- latency: a key press on the focused scene → the chain redrawn on screen
  (a requestAnimationFrame loop in the page watches the canvas pixels; the same
  detection for ours and for the baseline);
- frames per second while the target keeps moving (held keys, auto-repeat at 30 Hz):
  redraws seen on screen, and for our scenes the frame loop's own rate.

Run: ``/work/venv/bin/python benchmarks/scene_speed.py`` (about 1–2 minutes).
"""

from __future__ import annotations

import contextlib
import secrets
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from dataclasses import dataclass
from pathlib import Path

import nbformat

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]
PRESSES = 40
GOAL = {"median_ms": 25.0, "p90_ms": 45.0, "fps": 50.0}

STEPS = '''\
import numpy as np
from ccd.scenes import ChainScene2D, ChainScene3D

def ccd_step_2d(chain, target, joint):
    a = chain.effector - chain.joint(joint)
    b = np.asarray(target) - chain.joint(joint)
    if np.linalg.norm(a) > 1e-12 and np.linalg.norm(b) > 1e-12:
        chain.rotate_around(joint, np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b))
    if joint > 0:
        ccd_step_2d(chain, target, joint - 1)

def ccd_step_3d(chain, target, joint):
    a = chain.effector - chain.joint(joint)
    b = np.asarray(target) - chain.joint(joint)
    axis = np.cross(a, b)
    if np.linalg.norm(axis) > 1e-12:
        chain.rotate_around(joint, np.arctan2(np.linalg.norm(axis), a @ b), axis)
    if joint > 0:
        ccd_step_3d(chain, target, joint - 1)
'''

BASELINE = '''\
%matplotlib widget
import matplotlib
import matplotlib.pyplot as plt
from ccd import Chain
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


def bench_notebook() -> nbformat.NotebookNode:
    """The notebook: (a) ChainScene2D, (b) ChainScene3D, (c) the ipympl baseline."""
    cells = [STEPS, "scene_2d = ChainScene2D(ccd_step_2d)\nscene_2d",
             "scene_3d = ChainScene3D(ccd_step_3d)\nscene_3d", BASELINE]
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    return nb


# --------------------------------------------------------------------- JupyterLab
@dataclass
class Lab:
    """A running JupyterLab server."""

    process: subprocess.Popen
    url: str
    token: str
    root: Path

    def notebook_url(self, name: str) -> str:
        return f"{self.url}/lab/tree/{name}?token={self.token}&reset"


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@contextlib.contextmanager
def jupyter_lab(root: Path):
    """Run JupyterLab on a free port of 127.0.0.1 in `root`; stop it on exit."""
    port, token = free_port(), secrets.token_hex(16)
    command = [str(Path(sys.executable).parent / "jupyter-lab"), "--no-browser", "--allow-root",
               "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={port}",
               f"--ServerApp.token={token}", f"--ServerApp.root_dir={root}",
               "--LabApp.expose_app_in_browser=True", "--LabApp.news_url=",
               "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"]
    log = open(root / "lab.log", "w")
    process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, cwd=root)
    lab = Lab(process, f"http://127.0.0.1:{port}", token, root)
    try:
        wait_for_server(lab)
        yield lab
    finally:
        process.terminate()
        with contextlib.suppress(subprocess.TimeoutExpired):
            process.wait(timeout=10)
        if process.poll() is None:
            process.kill()
        log.close()


def wait_for_server(lab: Lab, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with contextlib.suppress(OSError):
            with urllib.request.urlopen(f"{lab.url}/api/status?token={lab.token}", timeout=2):
                return
        if lab.process.poll() is not None:
            raise RuntimeError(f"JupyterLab exited: see {lab.root / 'lab.log'}")
        time.sleep(0.3)
    raise RuntimeError("JupyterLab did not start in time")


# --------------------------------------------------------------------- the page
KERNEL_IDLE = """() => {
  const status = [...document.querySelectorAll('.jp-StatusBar-TextItem, .jp-KernelStatus')]
    .map(e => e.textContent).join(' ');
  return status.includes('Idle');
}"""
CELLS_RAN = """() => {
  const prompts = [...document.querySelectorAll('.jp-CodeCell .jp-InputArea-prompt')];
  return prompts.length > 0 && prompts.every(p => /\\[\\d+\\]/.test(p.textContent));
}"""


def run_all(page, timeout: float = 60.0) -> None:
    """Run every cell, again if a fresh JupyterLab left them unexecuted."""
    page.wait_for_selector(".jp-Notebook .jp-CodeCell", timeout=60000)
    page.wait_for_function(KERNEL_IDLE, timeout=60000)
    for _attempt in range(3):
        page.evaluate("() => window.jupyterapp.commands.execute('runmenu:run-all')")
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            page.wait_for_timeout(500)
            if page.evaluate(CELLS_RAN) and page.evaluate(KERNEL_IDLE):
                return
        page.wait_for_timeout(1000)
    raise RuntimeError("the notebook's cells did not run")


def open_notebook(browser, lab: Lab, name: str, width: int = 1300, height: int = 1000):
    page = browser.new_page(viewport={"width": width, "height": height})
    page.goto(lab.notebook_url(name))
    run_all(page)
    return page


# --------------------------------------------------------------------- measuring
WATCHER = """(canvas) => {
  // The watched canvas is copied at a quarter of its size, then hashed: cheap
  // enough not to slow the page down, fine enough to see the chain move.
  const small = document.createElement('canvas');
  small.width = Math.max(1, Math.round(canvas.width / 4));
  small.height = Math.max(1, Math.round(canvas.height / 4));
  const ctx = small.getContext('2d', { willReadFrequently: true });
  const hash = () => {
    ctx.drawImage(canvas, 0, 0, small.width, small.height);
    const data = ctx.getImageData(0, 0, small.width, small.height).data;
    let h = 0;
    for (let i = 0; i < data.length; i += 4) h = (h * 31 + data[i] + 7 * data[i + 1] + 13 * data[i + 2]) | 0;
    return h;
  };
  const w = { last: hash(), t0: null, latencies: [], changes: 0, stop: false };
  window.__watch = w;
  window.addEventListener('keydown', () => { if (w.t0 === null) w.t0 = performance.now(); }, true);
  const loop = () => {
    if (w.stop) return;
    const h = hash();
    if (h !== w.last) {
      w.changes += 1;
      if (w.t0 !== null) { w.latencies.push(performance.now() - w.t0); w.t0 = null; }
      w.last = h;
    }
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
}"""
FLOOD = """async ([target, seconds, rate]) => {
  // What a held key sends: keydown, auto-repeated keydowns (repeat: true) at `rate`,
  // keyup; a new key every 0.75 s. The same event stream for ours and the baseline.
  const w = window.__watch, root = target.closest('.ccd-scene');
  const frame = () => (root ? Number(root.dataset.frame) : 0);
  const keys = ['ArrowRight', 'ArrowUp', 'ArrowLeft', 'ArrowDown'];
  const fire = (type, key, repeat) => target.dispatchEvent(
    new KeyboardEvent(type, { key, repeat, bubbles: true, cancelable: true }));
  w.t0 = -1;
  const changes0 = w.changes, frame0 = frame(), t0 = performance.now();
  let presses = 0, current = null, sent = 0;
  await new Promise(done => {
    const timer = setInterval(() => {
      const elapsed = performance.now() - t0;
      const key = keys[Math.floor(elapsed / 750) % 4];
      if (key !== current) {
        if (current) fire('keyup', current, false);
        current = key; presses += 1; fire('keydown', key, false);
      } else fire('keydown', key, true);
      sent += 1;
      if (elapsed > seconds * 1000) { fire('keyup', current, false); clearInterval(timer); done(); }
    }, 1000 / rate);
  });
  const dt = (performance.now() - t0) / 1000;
  w.t0 = null;
  return { redraws: (w.changes - changes0) / dt, loop: (frame() - frame0 - sent) / dt, presses, sent };
}"""


def settle(page, quiet_ms: int = 150, timeout_ms: int = 3000) -> None:
    """Wait until the watched canvas has not changed for `quiet_ms`."""
    page.evaluate("""([quiet, timeout]) => new Promise(done => {
      const w = window.__watch, start = performance.now();
      let changes = w.changes, since = performance.now();
      const check = () => {
        if (w.changes !== changes) { changes = w.changes; since = performance.now(); }
        if (performance.now() - since > quiet || performance.now() - start > timeout) done();
        else setTimeout(check, 10);
      };
      check();
    })""", [quiet_ms, timeout_ms])


def measure_latency(page, canvas, focus, presses: int = PRESSES) -> list[float]:
    """Milliseconds from each key press to the next change of the canvas pixels."""
    focus.scroll_into_view_if_needed()
    focus.click(position={"x": 5, "y": 5})
    page.evaluate(WATCHER, canvas)
    settle(page)
    page.evaluate("() => { window.__watch.latencies = []; window.__watch.t0 = null; }")
    for i in range(presses):
        page.keyboard.press("ArrowRight" if (i // 10) % 2 == 0 else "ArrowLeft")
        page.wait_for_function("(n) => window.__watch.latencies.length > n", arg=i,
                               timeout=5000)
        settle(page, quiet_ms=120)
    latencies = page.evaluate("() => window.__watch.latencies")
    page.evaluate("() => { window.__watch.stop = true; }")
    return latencies


def measure_fps(page, canvas, focus, seconds: float = 3.0) -> dict:
    """Redraws per second while held keys move the target (and our loop's rate)."""
    page.evaluate(WATCHER, canvas)
    result = page.evaluate(FLOOD, [focus, seconds, 30])
    page.evaluate("() => { window.__watch.stop = true; }")
    return result


# --------------------------------------------------------------------- report
@dataclass
class Row:
    name: str
    median: float
    p90: float
    fps: float
    loop_fps: float | None


def summarise(name: str, latencies: list[float], fps: dict, ours: bool) -> Row:
    ordered = sorted(latencies)
    p90 = ordered[min(len(ordered) - 1, int(round(0.9 * (len(ordered) - 1))))]
    return Row(name, statistics.median(ordered), p90, fps["redraws"],
               fps["loop"] if ours else None)


def print_table(rows: list[Row]) -> None:
    base = rows[-1]
    print(f"\n{'scene':<16}{'median ms':>10}{'p90 ms':>9}{'redraws/s':>11}{'loop fps':>10}"
          f"{'median ×':>10}{'redraws ×':>11}")
    for row in rows:
        loop = f"{row.loop_fps:.1f}" if row.loop_fps is not None else "—"
        print(f"{row.name:<16}{row.median:>10.1f}{row.p90:>9.1f}{row.fps:>11.1f}{loop:>10}"
              f"{base.median / row.median:>10.2f}{row.fps / base.fps:>11.2f}")
    print(f"goal: median ≤ {GOAL['median_ms']:.0f} ms, p90 ≤ {GOAL['p90_ms']:.0f} ms, "
          f"loop ≥ {GOAL['fps']:.0f} frames/s ('×' = baseline / ours for latency, "
          "ours / baseline for redraws)")


def measure_all(page) -> list[Row]:
    scenes = page.locator(".ccd-scene")
    page.wait_for_function("() => document.querySelectorAll('.ccd-scene').length >= 2")
    page.wait_for_selector(".jupyter-matplotlib-canvas-div canvas")
    rows = []
    for k, name in enumerate(["ChainScene2D", "ChainScene3D"]):
        canvas = scenes.nth(k).locator("canvas")
        latencies = measure_latency(page, canvas.element_handle(), canvas)
        rows.append(summarise(name, latencies, measure_fps(page, canvas.element_handle(),
                                                           canvas.element_handle()), True))
    div = page.locator(".jupyter-matplotlib-canvas-div").first
    canvas = div.locator("canvas").first.element_handle()
    latencies = measure_latency(page, canvas, div)
    rows.append(summarise("ipympl baseline", latencies,
                          measure_fps(page, canvas, div.element_handle()), False))
    return rows


def main() -> int:
    from playwright.sync_api import sync_playwright

    started = time.monotonic()
    with tempfile.TemporaryDirectory() as tmp, jupyter_lab(Path(tmp)) as lab:
        nbformat.write(bench_notebook(), Path(tmp) / "bench.ipynb")
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
            try:
                page = open_notebook(browser, lab, "bench.ipynb")
                rows = measure_all(page)
            finally:
                browser.close()
    print_table(rows)
    print(f"(measured in {time.monotonic() - started:.0f} s, {PRESSES} presses per scene)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
