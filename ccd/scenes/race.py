"""The race of notebook 05: the student's CCD, FABRIK and damped least squares chasing
the same target, live.

Three chains of the same bars start straight along Ox; at every frame the student's
``ccd_step_2d`` makes one sweep on the first (through the guard, as in
:class:`~ccd.scenes.ChainScene2D`, whose keys, sliders and buttons this scene keeps), and the
package's :func:`~ccd.solvers.fabrik_step` and :func:`~ccd.solvers.dls_step` make one
iteration each on the others. The readouts say, per solver, the distance |p_e p_t| and
how many frames it took to come within :data:`REACHED` of the target since it last moved.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..chain import Chain
from ..messages import counted, say
from ..solvers import dls_step, fabrik_step
from .chain_scenes import ChainScene2D
from .frame_diff import moved

REACHED = 1e-3
"""|p_e p_t| under which a solver has reached the target (the race's finish line)."""
SOLVERS = ("ccd", "fabrik", "dls")
COLOURS = {"ccd": "bar", "fabrik": "fabrik", "dls": "dls"}
"""The palette's colour of each solver (:mod:`ccd.palette`)."""
RIVALS: dict[str, Callable] = {"fabrik": fabrik_step, "dls": dls_step}


class RaceScene2D(ChainScene2D):
    """The student's ``ccd_step_2d``, FABRIK and damped least squares on one target.

    Parameters
    ----------
    step : callable
        The student's ``ccd_step_2d(chain, target, joint)``.
    lengths : sequence of float
        The bars of the three chains (each straight along Ox at the start).
    target : (x, y)
        Where the target t starts.
    play : bool
        Start the frame loop at once.

    Examples
    --------
    >>> def ccd_step_2d(chain, target, joint):
    ...     pass
    >>> scene = RaceScene2D(ccd_step_2d, lengths=(1.0, 1.0), target=(1.0, 1.0), play=False)
    >>> for _ in range(30):
    ...     _ = scene.step()
    >>> scene.frames_to_reach()["ccd"] is None, scene.frames_to_reach()["fabrik"] is not None
    (True, True)
    >>> round(scene.distances()["fabrik"], 6)
    0.0
    """

    kind = "race"
    offline_name_key = "scenes.offline.race"

    def __init__(self, step: Callable, lengths=(1.0, 0.8, 0.6, 0.4), target=(1.2, 1.0),
                 play: bool = True) -> None:
        self.rivals = {name: Chain.straight(lengths) for name in RIVALS}
        self._race_start, self._reached = 0, {}
        super().__init__(step, lengths, target, play)

    # ------------------------------------------------------------ public API
    def chains(self) -> dict[str, Chain]:
        """The three chains by solver: ``"ccd"`` (the student's), ``"fabrik"``, ``"dls"``."""
        return {"ccd": self.chain, **self.rivals}

    def distances(self) -> dict[str, float]:
        """|p_e p_t| for each solver."""
        target = self._target
        return {name: float(np.hypot(*(chain.effector - target)))
                for name, chain in self.chains().items()}

    def frames_to_reach(self) -> dict[str, int | None]:
        """Per solver, the frames it took to come within :data:`REACHED` of the target since
        the target last moved (None: not yet)."""
        self._note_reached(self.distances())
        return {name: self._reached.get(name) for name in SOLVERS}

    def reset(self) -> None:
        """Straighten the three chains, set the frame count to 0, clear the banner."""
        self.rivals = {name: Chain.straight(self._lengths) for name in RIVALS}
        self._race_start, self._reached = 0, {}
        super().reset()

    # ------------------------------------------------------------ one frame
    def _advance(self) -> None:
        """One frame: one iteration of each rival, then the student's sweep (the scene's)."""
        rivals_moved = False
        for name, iteration in RIVALS.items():
            before = np.array(self.rivals[name].points)
            iteration(self.rivals[name], self._target)
            rivals_moved |= moved(before, self.rivals[name].points)
        super()._advance()
        if rivals_moved:
            self._still = 0

    def _target_moved(self) -> None:
        self._race_start, self._reached = self._frame_count, {}
        super()._target_moved()

    def _note_reached(self, distances: dict[str, float]) -> None:
        for name, distance in distances.items():
            if name not in self._reached and distance <= REACHED:
                self._reached[name] = self._frame_count - self._race_start

    # ------------------------------------------------------------ drawing
    def _redraw(self, force: bool = False) -> None:
        distances = self.distances()
        self._note_reached(distances)
        every = np.concatenate([np.array(chain.points) for chain in self.chains().values()])
        if not self._frame_due(every, force):
            return
        self._draw({
            "points": np.array(self.chain.points).tolist(), "target": self._target.tolist(),
            "frame": self._frame_count, "distance": self.distance, "playing": self._playing,
            "rivals": [{"colour": COLOURS[name], "points": np.array(chain.points).tolist()}
                       for name, chain in self.rivals.items()],
            "racers": self._racers(distances), "lines": self._lines(distances),
        })

    def _racers(self, distances: dict[str, float]) -> list[dict]:
        """One row of the panel per solver; ``text`` is what the row says."""
        names, rows = solver_names(), []
        for name in SOLVERS:
            frames = self._reached.get(name)
            shown = "…" if frames is None else _frames(frames)
            rows.append({"name": names[name], "colour": COLOURS[name],
                         "distance": distances[name], "frames": frames,
                         "text": f"{names[name]}  {distances[name]:.3f}  {shown}"})
        return rows

    def _readout_lines(self) -> list[str]:
        return self._lines(self.distances())

    def _lines(self, distances: dict[str, float]) -> list[str]:
        frames, names = self._reached, solver_names()
        return [say("scenes.race.line_reached", name=names[name], distance=distances[name],
                    frames=_frames(frames[name])) if name in frames else
                say("scenes.race.line", name=names[name], distance=distances[name])
                for name in SOLVERS] + [say("scenes.chain.readout_frame", count=self._frame_count)]


def solver_names() -> dict[str, str]:
    """The name of each solver in the race, in the notebook's language.

    Examples
    --------
    >>> solver_names()
    {'ccd': 'CCD (yours)', 'fabrik': 'FABRIK', 'dls': 'damped least squares'}
    """
    return {"ccd": say("scenes.race.ccd"), "fabrik": "FABRIK", "dls": say("scenes.race.dls")}


def _frames(count: int) -> str:
    """"1 frame", "3 frames" (in French, "0 image" and "1 image" are singular).

    Examples
    --------
    >>> _frames(1), _frames(0)
    ('1 frame', '0 frames')
    """
    return counted("scenes.race.frames", count, count=count)
