"""How fast are the course's solvers? The batch CCD against the reference CCD, and ikpy.

Two measurements, in one run, on the planar 4-bar chain of lengths 1.0, 0.8, 0.6, 0.4
starting straight along Ox:

- **batch**: :func:`ccd.solvers.batch_ccd` on 10^4 targets (seeded, uniform in the disc
  of radius 1.1 Σ l_i, so some are out of reach) × 30 sweeps, in the session's order
  q_{n−1} … q_0. The same work looped target by target with the reference CCD on a
  ``Chain`` (:func:`ccd.solvers.ccd.ccd_sweeps`) is timed on a sample and scaled to all the
  targets; the two must agree within 1e-9 (distances after every sweep, final θ_i).
- **per solve**: 1,000 reachable targets (effectors of seeded random poses), each solved
  from the straight pose until |p_e p_t| ≤ 1e-3 (or a stall, or 1,000 iterations): the
  course's CCD, FABRIK, damped least squares, the batch CCD (200 sweeps), and ikpy (its
  ``Chain`` of URDF-like links with z-axis revolute joints, ``inverse_kinematics`` with
  its defaults). Median time per solve (the batch: its time over the targets), and the
  share of targets reached within 1e-3 (checked by the course's forward kinematics).

Goals (2-core machine): batch < 0.5 s, ≥ 50× faster than the loop, agreeing within 1e-9.

Run: ``python benchmarks/solver_speed.py [--json]`` (about 20 s; ikpy from the bench extra).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
import warnings

import numpy as np

from ccd.chain import Chain
from ccd.solvers import batch_ccd, solve_dls, solve_fabrik
from ccd.solvers.ccd import ccd_sweeps, solve_ccd

LENGTHS = (1.0, 0.8, 0.6, 0.4)
TOLERANCE = 1e-3
LIMIT = 1000
"""Iterations a course solver may take per solve (a stall or ε stops it sooner)."""
BATCH_SWEEPS = 200
"""Sweeps of the batch solver in the per-solve comparison (it has no early stop)."""
GOAL = {"batch_seconds": 0.5, "speedup_vs_scalar": 50.0, "agreement": 1e-9}


def batch_figures(targets: np.ndarray, sweeps: int, sample: int, repeats: int) -> dict:
    """Time the batch solver (median of `repeats`) and the reference loop on a sample."""
    start = np.zeros(len(LENGTHS))
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        result = batch_ccd(LENGTHS, start, targets, sweeps)
        times.append(time.perf_counter() - began)
    began = time.perf_counter()
    finals, histories = [], []
    for target in targets[:sample]:
        chain = Chain.from_angles(LENGTHS, start)
        histories.append(ccd_sweeps(chain, target, sweeps))
        finals.append(chain.thetas)
    scalar = (time.perf_counter() - began) * len(targets) / sample
    batch = statistics.median(times)
    turned = np.angle(np.exp(1j * (np.array(finals) - result.thetas[:sample])))
    return {"batch_seconds": batch, "scalar_seconds_scaled": scalar,
            "speedup_vs_scalar": scalar / batch,
            "agreement_max_distance_error": float(np.abs(np.array(histories)
                                                         - result.distances[:sample]).max()),
            "agreement_max_theta_error": float(np.abs(turned).max())}


def reachable_targets(rng: np.random.Generator, count: int) -> np.ndarray:
    """Effectors of `count` random poses θ_i ∈ [−π, π): targets known to be reachable."""
    poses = rng.uniform(-np.pi, np.pi, (count, len(LENGTHS)))
    return np.array([Chain.from_angles(LENGTHS, pose).effector for pose in poses])


def time_solves(solve, targets: np.ndarray) -> tuple[float, float]:
    """Median milliseconds per solve and the share of targets reached within ε."""
    times, reached = [], []
    for target in targets:
        began = time.perf_counter()
        thetas = solve(target)
        times.append(time.perf_counter() - began)
        reached.append(Chain.from_angles(LENGTHS, thetas).distance_to(target) <= TOLERANCE)
    return statistics.median(times) * 1e3, float(np.mean(reached))


def course_solvers() -> dict:
    """The package's solvers as functions target → final θ, from the straight pose."""
    def start():
        return Chain.straight(LENGTHS)
    return {
        "ccd": lambda t: solve_ccd(start(), t, tolerance=TOLERANCE, max_sweeps=LIMIT).thetas,
        "fabrik": lambda t: solve_fabrik(start(), t, tolerance=TOLERANCE,
                                         max_iterations=LIMIT).thetas,
        "dls": lambda t: solve_dls(start(), t, tolerance=TOLERANCE, max_iterations=LIMIT).thetas,
    }


def ikpy_solver():
    """ikpy's solver for the same chain (target → θ), and ikpy's version; None if absent."""
    try:
        import ikpy
        from ikpy.chain import Chain as IkpyChain
        from ikpy.link import OriginLink, URDFLink
    except ImportError:
        return None, None
    offsets = (0.0, *LENGTHS[:-1])
    links = [OriginLink()] + [
        URDFLink(name=f"q_{i}", origin_translation=np.array([offset, 0.0, 0.0]),
                 origin_orientation=np.zeros(3), rotation=np.array([0.0, 0.0, 1.0]))
        for i, offset in enumerate(offsets)]
    links.append(URDFLink(name="effector", origin_translation=np.array([LENGTHS[-1], 0, 0]),
                          origin_orientation=np.zeros(3), joint_type="fixed"))
    chain = IkpyChain(links, active_links_mask=[False] + [True] * len(LENGTHS) + [False])
    return (lambda t: chain.inverse_kinematics(target_position=[t[0], t[1], 0.0])[1:-1],
            ikpy.__version__)


def batch_per_solve(targets: np.ndarray, sweeps: int) -> tuple[float, float]:
    """The batch solver on the same targets: milliseconds per target and share reached."""
    began = time.perf_counter()
    result = batch_ccd(LENGTHS, np.zeros(len(LENGTHS)), targets, sweeps)
    elapsed = time.perf_counter() - began
    return elapsed * 1e3 / len(targets), float(np.mean(result.final_distances <= TOLERANCE))


def measure(args: argparse.Namespace) -> dict:
    """Every figure of the benchmark, in one dictionary."""
    rng = np.random.default_rng(args.seed)
    radius = 1.1 * sum(LENGTHS) * np.sqrt(rng.uniform(0, 1, args.targets))
    angle = rng.uniform(-np.pi, np.pi, args.targets)
    disc = np.column_stack([radius * np.cos(angle), radius * np.sin(angle)])
    figures = {"lengths": list(LENGTHS), "targets": args.targets, "sweeps": args.sweeps,
               "scalar_sample": args.sample, "ik_targets": args.ik_targets,
               "cpu_count": os.cpu_count(), "numpy_version": np.__version__,
               "load_average_1min": os.getloadavg()[0]}
    figures.update(batch_figures(disc, args.sweeps, args.sample, args.repeats))
    reachable = reachable_targets(rng, args.ik_targets)
    for name, solve in course_solvers().items():
        figures[f"{name}_ms_per_solve"], figures[f"{name}_success"] = time_solves(solve, reachable)
    figures["batch_ms_per_solve"], figures["batch_success"] = batch_per_solve(reachable,
                                                                              BATCH_SWEEPS)
    solve, figures["ikpy_version"] = ikpy_solver()
    figures["ikpy_ms_per_solve"], figures["ikpy_success"] = (
        time_solves(solve, reachable) if solve else (None, None))
    figures["goals_met"] = goals_met(figures)
    return figures


def goals_met(figures: dict) -> dict:
    """Which of the goals the run met."""
    agreement = max(figures["agreement_max_distance_error"], figures["agreement_max_theta_error"])
    return {"batch_seconds": figures["batch_seconds"] < GOAL["batch_seconds"],
            "speedup_vs_scalar": figures["speedup_vs_scalar"] >= GOAL["speedup_vs_scalar"],
            "agreement": agreement <= GOAL["agreement"]}


def table(figures: dict) -> str:
    """The figures as two small text tables."""
    return "\n".join(batch_lines(figures) + [""] + solve_lines(figures))


def batch_lines(figures: dict) -> list[str]:
    """The batch solver against the looped reference CCD, with the goals."""
    met = {key: "✔" if value else "✘" for key, value in figures["goals_met"].items()}
    return [
        f"batch CCD: {figures['targets']} targets × {figures['sweeps']} sweeps, "
        f"4-bar chain {figures['lengths']} (load average {figures['load_average_1min']:.1f} "
        f"on {figures['cpu_count']} cores)",
        f"  batch solver            {figures['batch_seconds']:8.3f} s    goal < 0.5 s  "
        f"{met['batch_seconds']}",
        f"  reference CCD, looped   {figures['scalar_seconds_scaled']:8.2f} s    "
        f"(timed on {figures['scalar_sample']} targets, scaled)",
        f"  speed-up                {figures['speedup_vs_scalar']:8.0f} ×    goal ≥ 50 ×   "
        f"{met['speedup_vs_scalar']}",
        f"  agreement               {figures['agreement_max_distance_error']:8.1e} "
        f"(distances), {figures['agreement_max_theta_error']:.1e} (θ)   goal ≤ 1e-9  "
        f"{met['agreement']}",
    ]


def solve_lines(figures: dict) -> list[str]:
    """Median time per solve and share reached, per solver."""
    lines = [f"per solve: {figures['ik_targets']} reachable targets, from the straight pose, "
             f"ε = {TOLERANCE:g}, at most {LIMIT} iterations",
             f"  {'solver':<28}{'median ms/solve':>16}{'reached':>10}"]
    rows = [("CCD (ccd.solvers)", "ccd"), ("FABRIK (ccd.solvers)", "fabrik"),
            ("damped least squares", "dls"), (f"batch CCD, {BATCH_SWEEPS} sweeps (mean)", "batch"),
            (f"ikpy {figures['ikpy_version']}", "ikpy")]
    for label, key in rows:
        ms, share = figures[f"{key}_ms_per_solve"], figures[f"{key}_success"]
        lines.append(f"  {label:<28}{'—' if ms is None else f'{ms:.3f}':>16}"
                     f"{'—' if share is None else f'{share:.1%}':>10}")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object instead")
    parser.add_argument("--targets", type=int, default=10_000)
    parser.add_argument("--sweeps", type=int, default=30)
    parser.add_argument("--sample", type=int, default=200, help="targets the loop is timed on")
    parser.add_argument("--repeats", type=int, default=5, help="batch runs (median kept)")
    parser.add_argument("--ik-targets", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=2024)
    args = parser.parse_args(argv)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        figures = measure(args)
    print(json.dumps(figures) if args.json else table(figures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
