"""What a student costs a hub: memory and processor of their server and kernel.

Runs K student kernels on this machine (``--students K``, 8 by default), each running
notebook 03's solution (``solutions/03_ccd_2d.ipynb``) with its live scene:

- one *viewed* kernel, its notebook open in headless Chromium in JupyterLab (server A);
- K − 1 *unseen* kernels, started through the REST API of a second server (C) and run
  cell by cell with ``jupyter_client``: their scenes are playing but no view ever opens;
- one *idle* server (B): a single-user server with no kernel and no browser.

Four phases, each a window of ``--window`` seconds: *playing* (arrow keys held on the
viewed scene, auto-repeat at 30 Hz, the target and the chain moving), *resting* (the chain
converged, the target still, the page open), *closed* (the page closed: the viewed kernel
has no view any more) and *plain* (a page of server A showing a notebook with no scene,
its own kernel idle: what an open JupyterLab costs without the course, the baseline of
*resting*). The HTTP requests the viewed page makes while playing and resting are counted.
The processor use of each process is its own CPU time (user + system) over the window, as
a share of one core: the machine may be shared, so wall-clock throughput would say
nothing. Resident memory (RSS, and USS: the pages that process alone holds) is read at the
end of each phase, the largest kept.

A student costs one server and one kernel. From these figures the script prints the
per-student requests and limits of ``deploy/z2jh-values.yaml`` and how many students a
node holds (``--node-cores 16 --node-gb 64``); ``--json`` prints one object instead. It
also measures what each import costs in memory, in a fresh interpreter each.

Run from the repository's root: ``python -m benchmarks.class_capacity [--students K]
[--json]`` (a few minutes; servers, kernels and the browser are stopped at the end).
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from dataclasses import asdict, dataclass, field
from pathlib import Path

from benchmarks import held_keys
from ccd.scenes.canvas import BEAT, VIEW_SILENCE
from tests.browser import jupyterlab as lab

NOTEBOOK = lab.REPO_ROOT / "solutions" / "03_ccd_2d.ipynb"
STUDENTS = 8
WINDOW = 4 * BEAT
"""Seconds over which each phase's CPU time is read: four of a view's heartbeats, each of
which costs the resting page a kernel's busy and idle and a request."""
SETTLE = 4.0
"""Seconds left to a page to settle before its window; the viewed scene must also have
stopped drawing new frames (converged, resting) for :data:`STILL` seconds."""
STILL = 1.5
GONE = VIEW_SILENCE + 1.5
"""Seconds after the page is closed before the closed window (a view silent for
:data:`~ccd.scenes.canvas.VIEW_SILENCE` s is gone)."""
GOAL_REST = 1.0
"""A resting or unseen scene must cost at most this share of a core (%) per student."""
NODE_RESERVE = 0.10
"""Share of a node kept for its system (kubelet, the hub's own pods): not for students."""
MEMORY_STEP_MB = 64
CPU_STEP = 0.05
IMPORTS = {
    "numpy": "import numpy",
    "ipykernel (a kernel's base)": "import ipykernel.kernelapp",
    "matplotlib (pyplot)": "import matplotlib.pyplot",
    "ipywidgets": "import ipywidgets",
    "anywidget": "import anywidget",
    "ccd (the package)": "import ccd",
    "ccd.scenes (anywidget, ipywidgets)": "import ccd.scenes",
    "notebook 03's first cell": None,
    "jupyter_server": "import jupyter_server.serverapp",
    "jupyterlab (server side)": "import jupyterlab.labapp",
    "nbgrader's students' extensions, after jupyterlab": (
        "import jupyterlab.labapp",
        "import nbgrader.server_extensions.assignment_list, "
        "nbgrader.server_extensions.course_list, nbgrader.server_extensions.validate_assignment"),
    "nbgrader's formgrader (teacher), after those": (
        "import jupyterlab.labapp, nbgrader.server_extensions.assignment_list, "
        "nbgrader.server_extensions.course_list, nbgrader.server_extensions.validate_assignment",
        "import nbgrader.server_extensions.formgrader"),
}
"""What is imported in a fresh interpreter (None: notebook 03's first code cell); a pair is
(what is imported first, not counted; what is measured)."""

KEYS_HELD = held_keys.page_function("return holdKeys(target, seconds, rate);")
"""Held arrow keys on a canvas at a rate: the key stream of benchmarks/scene_speed.py."""


# --------------------------------------------------------------------- figures
@dataclass
class Measured:
    """One process: its role, its largest RSS / USS (MB) and its CPU (% of a core) by phase."""

    role: str
    pid: int
    rss_mb: float = 0.0
    uss_mb: float = 0.0
    cpu: dict[str, float] = field(default_factory=dict)

    def mean_cpu(self) -> float:
        """Its CPU over every phase measured (% of a core)."""
        return statistics.mean(self.cpu.values()) if self.cpu else 0.0


@dataclass(frozen=True)
class Student:
    """What one student costs: server + kernel, memory (MB) and CPU (% of a core)."""

    rss_mb: float
    uss_mb: float
    cpu_rest: float
    cpu_no_view: float
    cpu_playing: float
    cpu_plain_page: float = 0.0
    """Server and kernel with a notebook page open that shows no scene (the baseline)."""


@dataclass(frozen=True)
class Resources:
    """Per-student requests and limits for the hub (memory in MB, CPU in cores).

    Examples
    --------
    >>> Resources.for_student(Student(300.0, 200.0, 0.5, 0.2, 12.0))
    Resources(memory_request_mb=384, memory_limit_mb=768, cpu_request=0.2, cpu_limit=1.0)
    """

    memory_request_mb: int
    memory_limit_mb: int
    cpu_request: float
    cpu_limit: float

    @classmethod
    def for_student(cls, student: Student) -> Resources:
        """The request covers the measured footprint, server + kernel, while playing (one
        step of headroom, rounded up); the limit doubles the memory for the student's own
        arrays and gives a whole core to their own computations (a check, a sweep)."""
        memory = round_up(student.rss_mb + MEMORY_STEP_MB, MEMORY_STEP_MB)
        cpu = round_up(student.cpu_playing / 100 + CPU_STEP, CPU_STEP)
        return cls(int(memory), int(2 * memory), round(cpu, 2), 1.0)


def round_up(value: float, step: float) -> float:
    """`value` rounded up to a multiple of `step`.

    Examples
    --------
    >>> round_up(301, 64), round_up(0.121, 0.05)
    (320, 0.15)
    """
    return round(math.ceil(round(value / step, 9)) * step, 9)


@dataclass(frozen=True)
class Node:
    """A node of the hub: `cores` and `gb` of memory, :data:`NODE_RESERVE` kept aside.

    Examples
    --------
    >>> node = Node(16, 64)
    >>> node.students(Resources(384, 768, 0.15, 1.0))
    96
    >>> node.bounds(Resources(384, 768, 0.15, 1.0))
    {'memory': 153, 'cpu': 96}
    """

    cores: float
    gb: float

    def bounds(self, resources: Resources) -> dict[str, int]:
        """How many students' requests fit in its memory, and in its cores."""
        usable = 1.0 - NODE_RESERVE
        return {"memory": int(usable * self.gb * 1024 // resources.memory_request_mb),
                "cpu": int(round(usable * self.cores / resources.cpu_request, 9))}

    def students(self, resources: Resources) -> int:
        """How many students it holds: the smaller bound."""
        return min(self.bounds(resources).values())


def student_cost(measured: list[Measured]) -> Student:
    """One student's figures from the processes measured (see :func:`server_no_view`).

    The viewed student's server and kernel give the memory (the largest: the server
    relays the scene's messages), resting and playing; the unseen kernels give the CPU
    with no view (their mean), with the idle server's share.
    """
    by_role = roles(measured)
    server, kernel = by_role["server A (viewed)"][0], by_role["kernel (viewed)"][0]
    kernels = by_role["kernel (viewed)"] + by_role["kernel (unseen)"]
    plain = by_role.get("kernel (plain page)", [])
    unseen = [m.mean_cpu() for m in by_role["kernel (unseen)"]]
    return Student(
        rss_mb=server.rss_mb + statistics.median(m.rss_mb for m in kernels),
        uss_mb=server.uss_mb + statistics.median(m.uss_mb for m in kernels),
        cpu_rest=server.cpu["resting"] + kernel.cpu["resting"],
        cpu_no_view=server_no_view(by_role) + statistics.mean(unseen),
        cpu_playing=server.cpu["playing"] + kernel.cpu["playing"],
        cpu_plain_page=(server.cpu["plain"] + plain[0].cpu["plain"]) if plain else 0.0)


def server_no_view(by_role: dict[str, list[Measured]]) -> float:
    """A server's CPU for a student with no view: the idle server's, or the share of
    each unseen kernel in the CPU of the server that hosts them, whichever is larger."""
    hosted = by_role["server C (unseen kernels)"][0].mean_cpu()
    return max(by_role["server B (idle)"][0].mean_cpu(),
               hosted / max(1, len(by_role["kernel (unseen)"])))


def roles(measured: list[Measured]) -> dict[str, list[Measured]]:
    """The processes grouped by role."""
    grouped: dict[str, list[Measured]] = {}
    for m in measured:
        grouped.setdefault(m.role, []).append(m)
    return grouped


def summary(student: Student, node: Node, students: int) -> dict:
    """The ``--json`` object.

    Examples
    --------
    >>> out = summary(Student(300.0, 200.0, 0.5, 0.2, 12.0), Node(16, 64), 8)
    >>> out["students"], out["students_per_node"], out["resources"]["cpu_request"]
    (8, 72, 0.2)
    """
    resources = Resources.for_student(student)
    return {
        "students": students,
        "rss_mb_per_student": round(student.rss_mb, 1),
        "uss_mb_per_student": round(student.uss_mb, 1),
        "cpu_rest_percent_per_student": round(student.cpu_rest, 2),
        "cpu_no_view_percent_per_student": round(student.cpu_no_view, 2),
        "cpu_playing_percent_per_student": round(student.cpu_playing, 2),
        "cpu_plain_page_percent_per_student": round(student.cpu_plain_page, 2),
        "cpu_rest_scene_percent_per_student": round(student.cpu_rest - student.cpu_plain_page,
                                                    2),
        "students_per_node": node.students(resources),
        "node": {"cores": node.cores, "gb": node.gb, "reserve": NODE_RESERVE,
                 "bounds": node.bounds(resources)},
        "resources": asdict(resources),
        "goal_rest_percent": GOAL_REST,
        "goal_met": max(student.cpu_rest, student.cpu_no_view) <= GOAL_REST,
    }


# --------------------------------------------------------------------- processes
def memory_mb(process) -> tuple[float, float]:
    """RSS and USS of a ``psutil.Process``, in MB."""
    info = process.memory_full_info()
    return info.rss / 2**20, info.uss / 2**20


def cpu_seconds(process) -> float:
    """User + system CPU seconds of a ``psutil.Process`` so far."""
    times = process.cpu_times()
    return times.user + times.system


def measure_phase(phase: str, processes: dict, measured: list[Measured], action) -> None:
    """Run `action` (which lasts the window) and give each process its CPU share and
    memory for `phase`."""
    start = {pid: cpu_seconds(p) for pid, p in processes.items()}
    began = time.monotonic()
    action()
    elapsed = time.monotonic() - began
    for m in measured:
        process = processes[m.pid]
        m.cpu[phase] = 100.0 * (cpu_seconds(process) - start[m.pid]) / elapsed
        rss, uss = memory_mb(process)
        m.rss_mb, m.uss_mb = max(m.rss_mb, rss), max(m.uss_mb, uss)


def kernel_children(server: lab.LabServer) -> list:
    """The ``psutil.Process`` of each kernel the server started."""
    import psutil

    return [child for child in psutil.Process(server.process.pid).children(recursive=True)
            if "ipykernel" in " ".join(child.cmdline())]


# --------------------------------------------------------------------- the unseen kernels
def code_cells(path: Path) -> list[str]:
    """The sources of the notebook's code cells."""
    import nbformat

    return [cell.source for cell in nbformat.read(path, as_version=4).cells
            if cell.cell_type == "code"]


def start_kernel(server: lab.LabServer) -> str:
    """Start a kernel through the server's REST API (as JupyterLab does); its id."""
    request = urllib.request.Request(
        f"{server.base_url}/api/kernels", data=b'{"name": "python3"}', method="POST",
        headers={"Authorization": f"token {server.token}", "Content-Type": "application/json"})
    with urllib.request.urlopen(request, timeout=60) as answer:
        return json.load(answer)["id"]


def run_unseen(server: lab.LabServer, cells: list[str]) -> None:
    """A new kernel of `server` runs `cells` (notebook 03), then plays its scene."""
    client = lab.kernel_client(server, start_kernel(server))
    try:
        for source in [*cells, "scene.play()"]:
            reply = client.execute_interactive(source, timeout=180, store_history=False,
                                               output_hook=lambda message: None)
            if reply["content"]["status"] != "ok":
                raise RuntimeError(f"an unseen kernel failed on {source[:60]!r}: "
                                   f"{reply['content'].get('evalue')}")
    finally:
        client.stop_channels()


# --------------------------------------------------------------------- the viewed kernel
def open_viewed(browser, server: lab.LabServer):
    """A page showing notebook 03, all run, its scene playing; (page, scene)."""
    name = lab.copy_notebook(NOTEBOOK, server.root_dir, "03_ccd_2d.ipynb")
    page = browser.new_page(viewport={"width": 1300, "height": 1000})
    lab.open_notebook(page, server, name)
    result = lab.run_all(page, timeout=240)
    if result.unexecuted or lab.error_outputs(page):
        raise RuntimeError(f"notebook 03 did not run: cells {result.unexecuted}, "
                           f"{lab.error_outputs(page)}")
    scene = lab.scene_locator(page, "chain2d")
    lab.ensure_playing(page, scene)
    scene.locator("canvas").first.click()
    return page, scene


def hold_keys(page, scene, seconds: float) -> None:
    """Arrow keys held on the scene's canvas for `seconds`; the target must have moved."""
    before = lab.scene_state(scene)
    canvas = scene.locator("canvas").first.element_handle()
    page.evaluate(KEYS_HELD, [canvas, seconds, 30])
    after = lab.scene_state(scene)
    if after.target == before.target or after.frame <= before.frame:
        raise RuntimeError(f"the keys did not move the scene: {before} -> {after}")


def wait_resting(page, scene, timeout: float = 60.0) -> None:
    """Wait :data:`SETTLE` s, then until the scene's frame count has not changed for
    :data:`STILL` s (the chain converged: its frame loop rests)."""
    page.wait_for_timeout(SETTLE * 1000)

    def still() -> bool:
        before = lab.scene_state(scene).frame
        page.wait_for_timeout(STILL * 1000)
        return lab.scene_state(scene).frame == before
    lab.wait_until(still, timeout, "the scene to rest")


# --------------------------------------------------------------------- imports
def import_cost(statement: str, before: str = "") -> tuple[float, float]:
    """RSS (MB) a fresh interpreter adds by running `statement` (after `before`, not
    counted), and its CPU seconds."""
    probe = ("import time, os\n"
             f"exec({before!r})\n"
             "def rss():\n"
             "    return int(open('/proc/self/statm').read().split()[1]) * os.sysconf("
             "'SC_PAGE_SIZE') / 2**20\n"
             "base, t0 = rss(), time.process_time()\n"
             f"exec({statement!r})\n"
             "print(rss() - base, time.process_time() - t0)\n")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True, cwd=lab.REPO_ROOT, env=dict(os.environ, MPLBACKEND="agg"))
    mb, seconds = map(float, out.stdout.split())
    return mb, seconds


def import_costs() -> dict[str, dict[str, float]]:
    """:data:`IMPORTS`, each alone in a fresh interpreter: MB added, CPU seconds, and the
    bare interpreter's RSS under ``"python (bare)"``."""
    first = code_cells(NOTEBOOK)[0]
    costs = {}
    for what, statement in IMPORTS.items():
        before, statement = statement if isinstance(statement, tuple) else ("", statement)
        mb, seconds = import_cost(statement if statement is not None else first, before)
        costs[what] = {"mb": round(mb, 1), "cpu_s": round(seconds, 2)}
    return costs


# --------------------------------------------------------------------- report
def print_processes(measured: list[Measured]) -> None:
    """The table of processes: memory and CPU by phase."""
    phases = ["playing", "resting", "closed", "plain"]
    print(f"{'process':<28}{'RSS MB':>8}{'USS MB':>8}" + "".join(f"{p + ' %':>11}"
                                                               for p in phases))
    for role, group in roles(measured).items():
        rss = statistics.median(m.rss_mb for m in group)
        uss = statistics.median(m.uss_mb for m in group)
        cpus = "".join(f"{statistics.mean(m.cpu[p] for m in group):>11.2f}"
                       if p in group[0].cpu else f"{'—':>11}" for p in phases)
        label = f"{role} ×{len(group)}" if len(group) > 1 else role
        print(f"{label:<28}{rss:>8.0f}{uss:>8.0f}{cpus}")
    print("CPU: % of one core over each window (the process's own CPU time); unseen rows: "
          "the mean of the kernels, RSS / USS their median.\nclosed: the viewed page "
          "closed (the viewed kernel has no view any more); plain: server A shows a notebook\n"
          "with no scene (its own kernel idle), the baseline of resting.")


def print_summary(out: dict, costs: dict) -> None:
    """Per student, the node, the requests and limits, the imports."""
    r, node = out["resources"], out["node"]
    print(f"\nper student (server + kernel): RSS {out['rss_mb_per_student']:.0f} MB "
          f"(USS {out['uss_mb_per_student']:.0f} MB); CPU resting "
          f"{out['cpu_rest_percent_per_student']:.2f} %, no view "
          f"{out['cpu_no_view_percent_per_student']:.2f} %, playing "
          f"{out['cpu_playing_percent_per_student']:.2f} % of a core "
          f"(goal resting / no view <= {GOAL_REST:.0f} %: "
          f"{'met' if out['goal_met'] else 'NOT met'})")
    print(f"resting, the same server with a page that shows no scene: "
          f"{out['cpu_plain_page_percent_per_student']:.2f} %; the scene's own share at rest: "
          f"{out['cpu_rest_scene_percent_per_student']:.2f} %")
    for phase, rates in out["requests_per_second"].items():
        print(f"HTTP requests of the viewed page while {phase}, per second: " + ", ".join(
            f"{path} {rate:.2f}" for path, rate in rates.items()))
    print(f"requests / limits per student: memory {r['memory_request_mb']}M / "
          f"{r['memory_limit_mb']}M, CPU {r['cpu_request']} / {r['cpu_limit']}")
    print(f"a node of {node['cores']:g} cores, {node['gb']:g} GB ({node['reserve']:.0%} kept "
          f"for the system) holds {out['students_per_node']} students (memory allows "
          f"{node['bounds']['memory']}, CPU requests {node['bounds']['cpu']})")
    print("\nimport, alone in a fresh interpreter: MB of RSS added, CPU s")
    for what, cost in costs.items():
        print(f"  {what:<38}{cost['mb']:>7.1f}{cost['cpu_s']:>7.2f}")


# --------------------------------------------------------------------- main
def measure_all(tmp: Path, students: int, window: float) -> tuple[list[Measured], dict]:
    """Start the servers, the kernels and the browser; measure the three phases."""
    from playwright.sync_api import sync_playwright

    servers: dict[str, lab.LabServer] = {}
    try:
        for name in "ABC":
            (tmp / name / "root").mkdir(parents=True)
            servers[name] = lab.start_lab(tmp / name / "root", tmp / name / "state")
        cells = code_cells(NOTEBOOK)
        for _ in range(students - 1):
            run_unseen(servers["C"], cells)
        with sync_playwright() as p:
            browser = lab.launch_chromium(p)
            try:
                page, scene = open_viewed(browser, servers["A"])
                return run_phases(servers, browser, (page, scene), window)
            finally:
                browser.close()
    finally:
        for server in servers.values():
            lab.stop_lab(server)


def run_phases(servers: dict, browser, viewed: tuple, window: float
               ) -> tuple[list[Measured], dict[str, float]]:
    """Playing, resting, closed, plain: each process's CPU and memory; and the HTTP
    requests per second of the viewed page while playing and resting, by path."""
    import psutil

    processes = {servers[name].process.pid: psutil.Process(servers[name].process.pid)
                 for name in "ABC"}
    measured = [Measured("server A (viewed)", servers["A"].process.pid),
                Measured("server B (idle)", servers["B"].process.pid),
                Measured("server C (unseen kernels)", servers["C"].process.pid)]
    for role, server in (("kernel (viewed)", "A"), ("kernel (unseen)", "C")):
        for kernel in kernel_children(servers[server]):
            processes[kernel.pid] = kernel
            measured.append(Measured(role, kernel.pid))
    page, scene = viewed
    playing = counted_requests(page, servers["A"], lambda: measure_phase(
        "playing", processes, measured, lambda: hold_keys(page, scene, window)))
    wait_resting(page, scene)
    resting = counted_requests(page, servers["A"], lambda: measure_phase(
        "resting", processes, measured, lambda: page.wait_for_timeout(window * 1000)))
    page.close()
    time.sleep(GONE)
    measure_phase("closed", processes, measured, lambda: time.sleep(window))
    plain = open_plain(browser, servers["A"])
    kernel = next(k for k in kernel_children(servers["A"]) if k.pid not in processes)
    processes[kernel.pid] = kernel
    measured.append(Measured("kernel (plain page)", kernel.pid))
    time.sleep(SETTLE)
    measure_phase("plain", processes, measured, lambda: plain.wait_for_timeout(window * 1000))
    return measured, {phase: {path: n / window for path, n in seen.most_common()}
                      for phase, seen in (("playing", playing), ("resting", resting))}


def counted_requests(page, server: lab.LabServer, action) -> collections.Counter:
    """The HTTP requests `page` makes to `server` during `action`, by path."""
    seen: collections.Counter = collections.Counter()

    def count(request) -> None:
        seen[request.url.split("?")[0].removeprefix(server.base_url)] += 1
    page.on("request", count)
    action()
    page.remove_listener("request", count)
    return seen


def open_plain(browser, server: lab.LabServer):
    """A page showing a notebook of one cell that prints, run: no scene."""
    name = lab.write_notebook(server.root_dir, "plain.ipynb", ["print('no scene here')"])
    page = browser.new_page(viewport={"width": 1300, "height": 1000})
    lab.open_notebook(page, server, name)
    lab.run_all(page)
    return page


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=STUDENTS,
                        help="kernels measured: one viewed, the others unseen (at least 2)")
    parser.add_argument("--window", type=float, default=WINDOW, help="seconds per phase")
    parser.add_argument("--node-cores", type=float, default=16.0)
    parser.add_argument("--node-gb", type=float, default=64.0)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    if args.students < 2:
        parser.error("--students must be at least 2 (one viewed kernel, one unseen)")
    began, load = time.monotonic(), os.getloadavg()
    costs = import_costs()
    with tempfile.TemporaryDirectory() as tmp:
        measured, requests = measure_all(Path(tmp), args.students, args.window)
    out = summary(student_cost(measured), Node(args.node_cores, args.node_gb), args.students)
    out["requests_per_second"] = requests
    out["imports"] = costs
    out["machine"] = {"cores": os.cpu_count(), "load_average": [round(x, 1) for x in load],
                      "load_average_after": [round(x, 1) for x in os.getloadavg()],
                      "seconds": round(time.monotonic() - began)}
    out["processes"] = [asdict(m) for m in measured]
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    print_processes(measured)
    print_summary(out, costs)
    machine = out["machine"]
    print(f"\n(measured in {machine['seconds']} s on {machine['cores']} cores; load average "
          f"{machine['load_average'][0]} -> {machine['load_average_after'][0]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
