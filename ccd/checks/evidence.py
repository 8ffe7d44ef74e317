"""What a step did, read from the chain it was given without trusting that chain.

The student's step gets a :class:`~ccd.recording.RecordingChain`. Its record of turns is
only the student's claim: :func:`turns_made` replays the joints, angles and axes of the
record from the case's own points on a chain of the check's own, and the student's chain
must end where that replay ends, still sound (:func:`ccd.soundness.chain_problem`).
Anything else written into the chain (its points, its lengths, its directions, fake
records, another class) shows as tampering.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..messages import say
from ..recording import RecordingChain, Rotation, replayed
from ..soundness import chain_problem, stored
from .report import Hint


def moved_outside() -> Hint:
    """The hint for a chain that moved otherwise than by ``chain.rotate_around``."""
    return Hint("moved_outside", say("checks.evidence.moved_outside"))


def target_changed() -> Hint:
    """The hint for a step that wrote into the target array it was given."""
    return Hint("target_changed", say("checks.evidence.target_changed"))


@dataclass(frozen=True)
class Turns:
    """The turns a step made, recomputed (`rotations`), and whether the chain was tampered."""

    rotations: tuple[Rotation, ...]
    tampered: bool


def turns_made(chain, start: np.ndarray) -> Turns:
    """The turns recorded by `chain`, replayed from `start` (see the module's docstring).

    Examples
    --------
    >>> chain = RecordingChain.straight([1.0])
    >>> chain.rotate_around(0, np.pi / 2)
    >>> turns = turns_made(chain, np.array([[0.0, 0.0], [1.0, 0.0]]))
    >>> len(turns.rotations), turns.tampered
    (1, False)
    """
    rotations = replayed(start, _records(chain))
    if rotations is None:
        return Turns((), True)
    end = rotations[-1].after if rotations else start
    tampered = type(chain) is not RecordingChain or _moved_otherwise(chain, end)
    return Turns(tuple(rotations), tampered)


def unchanged(given, original: np.ndarray) -> bool:
    """True when the array `given` to the student still holds `original`."""
    return type(given) is np.ndarray and given.shape == original.shape and bool(
        np.array_equal(given, original))


def _records(chain) -> list:
    if type(chain) is not RecordingChain:
        return []
    records = vars(chain).get("rotations")
    return list(records)[:1000] if type(records) is list else []


def _moved_otherwise(chain, end: np.ndarray) -> bool:
    """True unless `chain` is sound and stands where the replay ended (`end`)."""
    lengths = np.linalg.norm(np.diff(end, axis=0), axis=1)
    return bool(chain_problem(chain, lengths, end[0])) or not _same_points(
        stored(chain, "_points"), end)


def _same_points(points, wanted: np.ndarray) -> bool:
    return points is not None and points.shape == wanted.shape and bool(
        np.all(np.abs(points - wanted) <= 1e-9 * (1 + np.abs(wanted))))
