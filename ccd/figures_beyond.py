"""The figures of notebook 05, "Beyond the session": how fast and where CCD converges,
joint limits, and CCD next to FABRIK and damped least squares.

Each function returns a :class:`~ccd.drawing.CourseFigure` built without pyplot. The
student's steps run through :mod:`ccd.beyond` (the one guarded call); when a step is not
written yet or fails, the figure shows the sentence saying so instead of its curves.

Examples
--------
>>> def ccd_step_2d(chain, target, joint):
...     raise NotImplementedError()
>>> fig = convergence_figure(ccd_step_2d)
>>> "not implemented yet" in fig.axes[1].texts[0].get_text()
True
"""

from __future__ import annotations

import math
import textwrap
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields

import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import LogNorm
from matplotlib.patches import Circle, Wedge

from .beyond import (
    FLOOR,
    one_bar_limits,
    rival_distances,
    rival_poses,
    start_chain,
    student_sweeps,
)
from .chain import Chain
from .drawing import (
    EXTRA_COLOURS,
    CourseFigure,
    draw_chain,
    draw_target,
    draw_workspace,
    tidy_axes,
    workspace_radii,
)
from .messages import language, say
from .palette import PALETTE
from .solvers import batch_ccd, distance_map, two_bar_solutions

LENGTHS = (1.0, 0.8, 0.6, 0.4)
"""The chain of notebook 03's live scene (reach 2.8)."""
TARGETS = {"reachable": (1.2, 1.0), "near the edge": (-1.0, 2.55), "out of reach": (3.0, 1.5)}
"""Three targets of item 1: well inside, at 0.98 of the reach, beyond it (the figures show
their names in the notebook's language: :func:`target_name`)."""
MAP_LENGTHS = (1.2, 0.6, 0.3)
"""A chain with a hole: bar c_0 is longer than the others together (radius 0.3)."""
TARGET_COLOURS = (PALETTE.bar, EXTRA_COLOURS["pose_2"], PALETTE.target)
SOLVER_COLOURS = {"ccd": PALETTE.bar, "fabrik": PALETTE.fabrik, "dls": PALETTE.dls}
MAP_COLOURS = "viridis"
EPSILON = 0.01
"""The tolerance ε of notebook 03: the target counts as reached when |p_e p_t| < ε."""
SHAPES = {"lengths": (0.6,) * 6, "target": (0.6, 1.9), "iterations": 40}
"""The chain, target and iterations of :func:`shapes_figure`."""
TWO_BARS = {"lengths": (1.0, 1.0), "target": (1.0, 1.0), "sweeps": 30}
"""The chain, target and sweeps of :func:`two_bar_figure`."""
JUMP = {"thetas": (0.0, 20.0), "target": (1.0, -1.0)}
"""A two-bar run whose elbow changes side: the start θ (degrees) and the target."""
LIMITS = {"target": (-1.4, -0.6), "degrees": 60.0}
"""The target and the limits (±degrees on every joint) of :func:`limits_figure`."""
MAP = {"resolution": 161, "sweeps": (3, 30)}
"""The grid and the panels of :func:`distance_map_figure`."""
AGREEMENT = {"sweeps": 10, "targets": 20}
"""The sweeps and random targets of notebook 05's agreement cell."""


def target_name(name: str) -> str:
    """How a figure names the target `name` of :data:`TARGETS`, in the notebook's language
    (another name is shown as it is).

    Examples
    --------
    >>> from ccd.messages import speaking
    >>> with speaking("fr"):
    ...     target_name("out of reach"), target_name("mine")
    ('inatteignable', 'mine')
    """
    key = "figures.figures_beyond.target_" + name.replace(" ", "_")
    return say(key) if name in TARGETS else name


def solver_name(solver: str) -> str:
    """How a figure names the solver ``"ccd"``, ``"fabrik"`` or ``"dls"``.

    Examples
    --------
    >>> solver_name("ccd"), solver_name("fabrik")
    ('CCD (your step)', 'FABRIK')
    """
    return "FABRIK" if solver == "fabrik" else say(f"figures.figures_beyond.solver_{solver}")


# ---------------------------------------------------------------- shared pieces
def show_message(ax: Axes, message: str) -> None:
    """Write `message` in the middle of `ax` instead of a plot (and in the figure's
    alternative text)."""
    if isinstance(ax.figure, CourseFigure):
        ax.figure.tell(message)
    ax.set_axis_off()
    ax.text(0.5, 0.5, textwrap.fill(message, 44), transform=ax.transAxes, ha="center",
            va="center", fontsize=PALETTE.small_text + 1, color=PALETTE.calm,
            bbox=dict(boxstyle="round", facecolor=EXTRA_COLOURS["message_paper"],
                      edgecolor=PALETTE.calm))


def _names(targets: dict) -> str:
    """The targets' names, in the notebook's language, as one list."""
    return ", ".join(target_name(name) for name in targets)


def _listed(numbers) -> str:
    """Numbers as the notebook's language writes them in a sentence: ``(1.2, 0.6)`` in
    English, ``(1,2 ; 0,6)`` in French.

    Examples
    --------
    >>> from ccd.messages import speaking
    >>> with speaking("fr"):
    ...     _listed((1.2, 0.6, 3))
    '(1,2\u202f; 0,6\u202f; 3)'
    """
    texts = [f"{float(x):g}" for x in numbers]
    if language() == "fr":
        return "(" + "\u202f; ".join(t.replace(".", ",") for t in texts) + ")"
    return "(" + ", ".join(texts) + ")"


def curve_axes(ax: Axes, ylabel: str = r"$|p_e\,p_t|$", xlabel: str | None = None) -> None:
    """A log-scale axis of distances per sweep (`xlabel`: "sweeps" unless given)."""
    xlabel = say("figures.figures_beyond.sweeps") if xlabel is None else xlabel
    ax.set_yscale("log")
    ax.set_ylim(FLOOR / 10, 10)
    ax.set_xlabel(xlabel, fontsize=PALETTE.small_text + 1)
    ax.set_ylabel(ylabel, fontsize=PALETTE.small_text + 1)
    ax.grid(True, color=PALETTE.grid, which="major")
    ax.tick_params(labelsize=PALETTE.small_text)


def plot_curve(ax: Axes, distances, colour: str, label: str, style: str = "-") -> None:
    """Distances per sweep, 0 drawn at the floor of the log scale."""
    distances = np.maximum(np.asarray(distances, dtype=float), FLOOR)
    ax.plot(np.arange(distances.size), distances, style, color=colour, lw=2.2, marker="o",
            ms=3.5, label=label)


def draw_workspace_edges(ax: Axes, lengths) -> None:
    """Figure 5's workspace as its edges only: the circles of radius Σ l_i (and the hole)."""
    radii = workspace_radii(lengths)
    for radius in (radii.outer, radii.inner):
        if radius > 1e-12:
            ax.add_patch(Circle((0, 0), radius, fill=False, ec=PALETTE.paper, lw=3, zorder=4))
            ax.add_patch(Circle((0, 0), radius, fill=False, ec=PALETTE.workspace_edge, lw=1.8,
                                ls="--", zorder=4))


def _targets_panel(ax: Axes, lengths, targets: dict) -> None:
    draw_workspace(ax, lengths, label=say("figures.figures.reachable_workspace"))
    draw_chain(ax, start_chain(lengths).points, labels=False)
    for (name, target), colour in zip(targets.items(), TARGET_COLOURS, strict=False):
        draw_target(ax, target, label="")
        ax.annotate(target_name(name), target, xytext=(0, 14), textcoords="offset points",
                    ha="center", color=colour, fontsize=PALETTE.small_text)
    reach = workspace_radii(lengths).outer + 0.5
    tidy_axes(ax, [(-reach, -reach), (reach, reach)], margin=0.0)
    ax.set_title(say("figures.figures_beyond.the_start"), fontsize=PALETTE.small_text + 1)


# ---------------------------------------------------------------- item 1
def convergence_figure(step: Callable, lengths: Sequence[float] = LENGTHS,
                       targets: dict | None = None, sweeps: int = 25) -> CourseFigure:
    """|p_e p_t| after each sweep of the student's ``ccd_step_2d``, three targets, log scale."""
    targets = TARGETS if targets is None else targets
    fig = CourseFigure(figsize=(12, 5), layout="constrained",
                       alt=say("figures.alt.convergence", targets=_names(targets), sweeps=sweeps))
    left, right = fig.subplots(1, 2, width_ratios=(1, 1.5))
    _targets_panel(left, lengths, targets)
    runs = [student_sweeps(step, lengths, t, sweeps) for t in targets.values()]
    failed = next((run.problem for run in runs if not run.ok), "")
    if failed:
        show_message(right, failed)
        return fig
    curve_axes(right)
    reach = workspace_radii(lengths).outer
    for (name, target), run, colour in zip(targets.items(), runs, TARGET_COLOURS, strict=False):
        plot_curve(right, run.distances, colour, target_name(name))
        gap = float(np.hypot(*target)) - reach
        if gap > 0:
            right.axhline(gap, color=colour, ls=":", lw=1.5)
            right.annotate(r"$|q_0\,t| - \Sigma\,l_i$", (sweeps, gap), xytext=(-4, 6),
                           textcoords="offset points", ha="right", color=colour,
                           fontsize=PALETTE.small_text)
    right.legend(fontsize=PALETTE.small_text, frameon=False, loc="lower left")
    right.set_title(say("figures.figures_beyond.your_step"), fontsize=PALETTE.small_text + 1)
    return fig


def sweep_order_figure(lengths: Sequence[float] = LENGTHS, targets: dict | None = None,
                       sweeps: int = 25) -> CourseFigure:
    """The session's order (q_{n−1} → q_0) against root first (q_0 → q_{n−1}), batch CCD."""
    targets = TARGETS if targets is None else targets
    fig = CourseFigure(figsize=(8, 5), layout="constrained",
                       alt=say("figures.alt.sweep_order", sweeps=sweeps))
    ax = fig.subplots()
    curve_axes(ax)
    points = np.array(list(targets.values()), dtype=float)
    for order, style in (("effector_to_root", "-"), ("root_to_effector", "--")):
        words = say(f"figures.figures_beyond.{order}")
        result = batch_ccd(lengths, np.zeros(len(lengths)), points, sweeps, order)
        for (name, _), distances, colour in zip(targets.items(), result.distances,
                                                 TARGET_COLOURS, strict=False):
            plot_curve(ax, distances, colour, f"{target_name(name)}, {words}", style)
    ax.legend(fontsize=PALETTE.small_text - 1, frameon=False, loc="lower left", ncols=2)
    ax.set_title(say("figures.figures_beyond.joint_order"), fontsize=PALETTE.small_text + 1)
    return fig


# ---------------------------------------------------------------- item 2
def distance_map_figure(lengths: Sequence[float] = MAP_LENGTHS,
                        sweeps: Sequence[int] = MAP["sweeps"],
                        resolution: int = MAP["resolution"]) -> CourseFigure:
    """The plane coloured by |p_e p_t| left after k sweeps (batch CCD from the straight chain)."""
    fig = CourseFigure(figsize=(6 * len(sweeps) + 1, 5.6), layout="constrained",
                       alt=say("figures.alt.distance_map", lengths=_listed(lengths),
                               panels=", ".join(say("figures.figures_beyond.after_sweeps",
                                                    sweeps=k) for k in sweeps)))
    axes = np.atleast_1d(fig.subplots(1, len(sweeps)))
    extent = workspace_radii(lengths).outer + 0.4
    xs = ys = np.linspace(-extent, extent, resolution)
    grid = distance_map(lengths, np.zeros(len(lengths)), xs, ys, max(sweeps))
    norm = LogNorm(vmin=1e-6, vmax=max(float(grid.history[..., 0].max()), 1.0))
    for ax, k in zip(axes, sweeps, strict=True):
        image = ax.imshow(np.maximum(grid.history[..., k], 1e-6), origin="lower", norm=norm,
                          extent=(-extent, extent, -extent, extent), cmap=MAP_COLOURS, zorder=0)
        draw_workspace_edges(ax, lengths)
        draw_chain(ax, start_chain(lengths).points, labels=False)
        ax.set_xlim(-extent, extent)
        ax.set_ylim(-extent, extent)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(say("figures.figures_beyond.after_sweeps", sweeps=k),
                     fontsize=PALETTE.small_text + 1)
    bar = fig.colorbar(image, ax=list(axes), shrink=0.9)
    bar.set_label(say("figures.figures_beyond.distance_left"), fontsize=PALETTE.small_text + 1)
    return fig


# ---------------------------------------------------------------- item 4
def rivals_figure(step: Callable, lengths: Sequence[float] = LENGTHS,
                  targets: dict | None = None, iterations: int = 25) -> CourseFigure:
    """The convergence curves of item 1 for CCD (the student's), FABRIK and DLS."""
    targets = TARGETS if targets is None else targets
    fig = CourseFigure(figsize=(13, 4.6), layout="constrained",
                       alt=say("figures.alt.rivals", targets=_names(targets)))
    axes = fig.subplots(1, len(targets), sharey=True)
    for ax, (name, target) in zip(axes, targets.items(), strict=True):
        run = student_sweeps(step, lengths, target, iterations)
        if not run.ok:
            show_message(ax, run.problem)
            continue
        curve_axes(ax, xlabel=say("figures.figures_beyond.iterations"))
        curves = {"ccd": run.distances, **rival_distances(lengths, target, iterations)}
        for solver, distances in curves.items():
            plot_curve(ax, distances, SOLVER_COLOURS[solver], solver_name(solver))
        ax.set_title(say("figures.figures_beyond.target_named", name=target_name(name)),
                     fontsize=PALETTE.small_text + 1)
    drawn = [ax for ax in axes if ax.lines]
    if drawn:
        drawn[0].legend(fontsize=PALETTE.small_text, frameon=False, loc="lower left")
    fig.suptitle(say("figures.figures_beyond.one_iteration"), fontsize=PALETTE.small_text + 1)
    return fig


def shapes_figure(step: Callable, lengths: Sequence[float] = SHAPES["lengths"],
                  target: Sequence[float] = SHAPES["target"],
                  iterations: int = SHAPES["iterations"]) -> CourseFigure:
    """The pose each solver leaves, from the same straight chain, on the same target."""
    fig = CourseFigure(figsize=(13, 4.8), layout="constrained",
                       alt=say("figures.alt.shapes", bars=len(lengths)))
    axes = fig.subplots(1, 3)
    run = student_sweeps(step, lengths, target, iterations)
    poses = {"ccd": run.points, **rival_poses(lengths, target, iterations)}
    reach = float(np.sum(lengths))
    for ax, (solver, points) in zip(axes, poses.items(), strict=True):
        if solver == "ccd" and not run.ok:
            show_message(ax, run.problem)
            continue
        draw_chain(ax, start_chain(lengths).points, ghost=True)
        draw_chain(ax, points, target, labels=False, color=SOLVER_COLOURS[solver])
        bends = np.degrees(np.abs(Chain.from_points(points).thetas[1:]))
        ax.set_title(say("figures.figures_beyond.bends", solver=solver_name(solver),
                         bends=" ".join(f"{b:.0f}°" for b in bends)),
                     fontsize=PALETTE.small_text + 1, color=SOLVER_COLOURS[solver])
        tidy_axes(ax, [(-0.4, -0.6), (reach * 0.8, reach * 0.8)], margin=0.1)
    return fig


# ---------------------------------------------------------------- item 5
def two_bar_figure(step: Callable, lengths: Sequence[float] = TWO_BARS["lengths"],
                   target: Sequence[float] = TWO_BARS["target"],
                   sweeps: int = TWO_BARS["sweeps"]) -> CourseFigure:
    """Figure 6 solved: elbow up and elbow down by the law of cosines, and where CCD lands."""
    poses = two_bar_solutions(lengths, target)
    fig = CourseFigure(figsize=(7, 6), layout="constrained",
                       alt=say("figures.alt.two_bar", sweeps=sweeps))
    ax = fig.subplots()
    colours = (PALETTE.bar, EXTRA_COLOURS["pose_2"])  # Figure 6's: elbow down, elbow up
    for (name, thetas), colour in zip((("elbow_down", poses.elbow_down),
                                       ("elbow_up", poses.elbow_up)), colours, strict=True):
        degrees = ", ".join(f"{np.degrees(t):.0f}°" for t in thetas)
        legend = say("figures.figures_beyond.exact_pose", name=say(f"figures.figures.{name}"),
                     degrees=degrees)
        draw_chain(ax, start_chain(lengths, thetas).points, target, labels=False, color=colour,
                   legend=legend)
    run = student_sweeps(step, lengths, target, sweeps)
    if run.ok:
        ax.plot(run.points[:, 0], run.points[:, 1], ":", color=PALETTE.text, lw=2.5,
                label=say("figures.figures_beyond.your_ccd", sweeps=sweeps), zorder=9)
    ax.legend(loc="lower right", fontsize=PALETTE.small_text, frameon=False)
    title = say("figures.figures_beyond.two_exact_poses")
    ax.set_title(title if run.ok else title + "\n" + textwrap.fill(run.problem, 60),
                 fontsize=PALETTE.small_text + 1)
    tidy_axes(ax, [(-0.5, -0.5), (2.0, 2.0)], margin=0.1)
    return fig


# ---------------------------------------------------------------- item 3
def draw_limits(ax: Axes, points, lower, upper, radius: float = 0.4) -> None:
    """The limits of each joint q_i as a wedge about the direction of bar c_{i−1}."""
    points = np.asarray(points, dtype=float)
    directions = np.concatenate([[0.0], np.cumsum(Chain.from_points(points).thetas)])
    for i, (lo, hi) in enumerate(zip(lower, upper, strict=True)):
        base = np.degrees(directions[i])
        ax.add_patch(Wedge(points[i], radius, base + np.degrees(lo), base + np.degrees(hi),
                           fc=PALETTE.limit, ec=PALETTE.limit, alpha=0.6, zorder=2))


def limits_figure(limited_step: Callable, lengths: Sequence[float] = LENGTHS,
                  lower=None, upper=None, target: Sequence[float] = LIMITS["target"],
                  sweeps: int = 25, free_step: Callable | None = None) -> CourseFigure:
    """The student's ``ccd_step_2d_limited``: its pose with the limits drawn, and its curve
    (next to the curve of ``free_step``, the step without limits, when given)."""
    n = len(lengths)
    limit = math.radians(LIMITS["degrees"])
    lower = np.full(n, -limit) if lower is None else np.asarray(lower, dtype=float)
    upper = np.full(n, limit) if upper is None else np.asarray(upper, dtype=float)
    fig = CourseFigure(figsize=(12, 5), layout="constrained", alt=say("figures.alt.limits"))
    left, right = fig.subplots(1, 2)
    run = student_sweeps(limited_step, lengths, target, sweeps, extra=(lower, upper))
    if not run.ok:
        show_message(left, run.problem)
        right.set_axis_off()
        return fig
    draw_workspace(left, lengths)
    draw_limits(left, run.points, lower, upper)
    draw_chain(left, run.points, target)
    reach = workspace_radii(lengths).outer + 0.3
    tidy_axes(left, [(-reach, -reach), (reach, reach)], margin=0.0)
    left.set_title(say("figures.figures_beyond.within_limits", sweeps=sweeps),
                   fontsize=PALETTE.small_text + 1)
    curve_axes(right)
    plot_curve(right, run.distances, PALETTE.limit, say("figures.figures_beyond.with_limits"))
    free = None if free_step is None else student_sweeps(free_step, lengths, target, sweeps)
    if free is not None and free.ok:
        plot_curve(right, free.distances, PALETTE.bar,
                   say("figures.figures_beyond.without_limits"), "--")
    right.legend(fontsize=PALETTE.small_text, frameon=False, loc="lower left")
    right.set_title(say("figures.figures_beyond.your_limited_step"),
                    fontsize=PALETTE.small_text + 1)
    return fig


# ---------------------------------------------------------------- what the prose quotes
@dataclass(frozen=True)
class Facts:
    """The numbers notebook 05's prose quotes, as its figures and runs compute them.

    Every field is a number or a tuple of numbers; a test reads every Markdown cell of both
    editions of notebook 05 and asks that each number it quotes is one of them.
    """

    settings: tuple[float, ...]
    convergence: tuple[float, ...]
    sweep_order: tuple[float, ...]
    distance_map: tuple[float, ...]
    limits: tuple[float, ...]
    rivals: tuple[float, ...]
    shapes: tuple[float, ...]
    two_bars: tuple[float, ...]

    def numbers(self, *names: str) -> tuple[float, ...]:
        """Every number of the fields `names` (of every field when none is named)."""
        names = names or tuple(f.name for f in fields(self))
        return tuple(x for name in names for x in getattr(self, name))


def notebook_facts(step: Callable, limited_step: Callable) -> Facts:
    """The numbers of notebook 05's figures, drawn with a right ``ccd_step_2d`` (`step`) and a
    right ``ccd_step_2d_limited`` (`limited_step`); see :class:`Facts`."""
    settings = (*LENGTHS, len(LENGTHS), EPSILON, FLOOR, grid_factor(step))
    distances = (*MAP_LENGTHS, workspace_radii(MAP_LENGTHS).inner, MAP["resolution"],
                 MAP["resolution"] ** 2, *MAP["sweeps"], *AGREEMENT.values())
    return Facts(settings, convergence_facts(step), sweep_order_facts(), distances,
                 limit_facts(limited_step, step), rival_facts(step), shape_facts(step),
                 two_bar_facts(step))


def grid_factor(step: Callable, sweeps: int = 25) -> float:
    """How much one step down of the convergence figure's grid divides a distance by."""
    ticks = convergence_figure(step, sweeps=sweeps).axes[1].get_yticks()
    return float(ticks[1] / ticks[0])


def reached_after(distances, tolerance: float = EPSILON) -> int:
    """The first iteration after which |p_e p_t| < `tolerance` (−1: never).

    Examples
    --------
    >>> reached_after([2.0, 0.5, 0.001, 0.0])
    2
    """
    below = np.asarray(distances) < tolerance
    return int(np.argmax(below)) if below.any() else -1


def convergence_facts(step: Callable, sweeps: int = 25) -> tuple[float, ...]:
    """The convergence figure: 25 sweeps; for the reachable target the smallest and largest
    factor a sweep divides |p_e p_t| by (from the second sweep, while above 1e-12), the
    sweeps to ε and to the rounding errors (1e-15); near the edge and out of reach, the
    distance left after the sweeps, and |q_0 t| − Σ l_i."""
    runs = {name: student_sweeps(step, LENGTHS, t, sweeps).distances
            for name, t in TARGETS.items()}
    near = runs["reachable"]
    above = near[1:][near[1:] > 1e-12]
    factors = above[:-1] / above[1:]
    gap = float(np.hypot(*TARGETS["out of reach"])) - workspace_radii(LENGTHS).outer
    return (sweeps, float(factors.min()), float(factors.max()), reached_after(near),
            reached_after(near, 1e-15), float(runs["near the edge"][-1]),
            float(runs["out of reach"][-1]), gap)


def sweep_order_facts(sweeps: int = 25) -> tuple[float, ...]:
    """Root first, batch CCD: |p_e p_t| after one sweep and after `sweeps` for the three
    targets, then the session's order after `sweeps`; and the straight chain's overshoot
    Σ l_i − |q_0 t| for the target near the edge."""
    points = np.array(list(TARGETS.values()), dtype=float)
    root = batch_ccd(LENGTHS, np.zeros(len(LENGTHS)), points, sweeps, "root_to_effector")
    session = batch_ccd(LENGTHS, np.zeros(len(LENGTHS)), points, sweeps)
    overshoot = workspace_radii(LENGTHS).outer - float(np.hypot(*TARGETS["near the edge"]))
    return (*root.distances[:, 1], *root.distances[:, -1], *session.distances[:, -1],
            overshoot)


def rival_facts(step: Callable, iterations: int = 25) -> tuple[float, ...]:
    """The rivals figure: its iterations; for each target, |p_e p_t| after them and the
    iterations to ε, of CCD (`step`), FABRIK and damped least squares, in this order."""
    found = [iterations]
    for target in TARGETS.values():
        curves = {"ccd": student_sweeps(step, LENGTHS, target, iterations).distances,
                  **rival_distances(LENGTHS, target, iterations)}
        found += [float(c[-1]) for c in curves.values()]
        found += [reached_after(c) for c in curves.values()]
    return tuple(found)


def shape_facts(step: Callable) -> tuple[float, ...]:
    """The shapes figure: its bars, their length and the iterations; for CCD, FABRIK and
    damped least squares, the turn of the root and the bends |θ_1| … |θ_5| (degrees),
    the smallest and largest bend, and the iterations to ε."""
    lengths, target, iterations = SHAPES.values()
    run = student_sweeps(step, lengths, target, iterations)
    poses = {"ccd": run.points, **rival_poses(lengths, target, iterations)}
    curves = {"ccd": run.distances, **rival_distances(lengths, target, iterations)}
    found = [len(lengths), lengths[0], iterations]
    for solver, points in poses.items():
        angles = np.degrees(np.abs(Chain.from_points(points).thetas))
        found += [*angles, angles[1:].min(), angles[1:].max(), reached_after(curves[solver])]
    return tuple(float(x) for x in found)


def two_bar_facts(step: Callable) -> tuple[float, ...]:
    """The two-bar chain: its lengths, target and sweeps; the exact poses (degrees), elbow up
    then down; where CCD ends from the straight chain; the start, target and end of
    :data:`JUMP`."""
    lengths, target, sweeps = TWO_BARS.values()
    poses = two_bar_solutions(lengths, target)
    straight = student_sweeps(step, lengths, target, sweeps)
    start, jump_target = np.radians(JUMP["thetas"]), JUMP["target"]
    jump = student_sweeps(step, lengths, jump_target, sweeps, thetas=start)
    return tuple(float(x) for x in (
        *lengths, *target, sweeps, *np.degrees(poses.elbow_up), *np.degrees(poses.elbow_down),
        *np.degrees(Chain.from_points(straight.points).thetas), *JUMP["thetas"],
        *jump_target, *np.degrees(Chain.from_points(jump.points).thetas)))


def limit_facts(limited_step: Callable, step: Callable, sweeps: int = 25) -> tuple[float, ...]:
    """The limits figure: the limits (degrees), |p_e p_t| left with and without them after
    `sweeps`; then the one-bar example of :func:`~ccd.beyond.one_bar_limits`."""
    n, limit = len(LENGTHS), math.radians(LIMITS["degrees"])
    extra = (np.full(n, -limit), np.full(n, limit))
    limited = student_sweeps(limited_step, LENGTHS, LIMITS["target"], sweeps, extra=extra)
    free = student_sweeps(step, LENGTHS, LIMITS["target"], sweeps)
    example = one_bar_limits()
    return (LIMITS["degrees"], float(limited.distances[-1]), float(free.distances[-1]),
            *(float(getattr(example, f.name)) for f in fields(example)))
