"""The controls of a chain scene: the keys that move the target t, and the buttons
Play/Pause, Step and Reset (counterparts of ``TargetController.cs`` and the Unity editor's
Play button).

The keys ← ↑ → ↓ move t in x and y, V and B along Oz in 3D (V up, as in
``TargetController.cs``); the sliders that follow t are :mod:`ccd.scenes.target_sliders`.
"""

from __future__ import annotations

from collections.abc import Callable

import ipywidgets
import numpy as np

from ..messages import say

KEY_STEP = 0.05
"""How far one key press moves the target."""
KEY_MOVES = {"left": (0, -1), "right": (0, 1), "down": (1, -1), "up": (1, 1),
             "b": (2, -1), "v": (2, 1)}
"""Key → (axis, sign); V moves the target up Oz, B down (as TargetController.cs)."""
RELEASE = "release"
"""What the canvas sends when the key that moved the target is let go."""


def key_moved(target: np.ndarray, key: str, bound: float) -> np.ndarray | None:
    """Where `key` moves `target` (kept within ±`bound`), or None for a key that does not
    move a target of its dimension.

    Examples
    --------
    >>> key_moved(np.array([1.0, 1.0]), "up", 3.0)
    array([1.  , 1.05])
    >>> key_moved(np.array([1.0, 1.0]), "v", 3.0) is None
    True
    """
    if key not in KEY_MOVES or KEY_MOVES[key][0] >= len(target):
        return None
    moved = np.array(target, dtype=float)
    axis, sign = KEY_MOVES[key]
    moved[axis] = float(np.clip(moved[axis] + sign * KEY_STEP, -bound, bound))
    return moved


def moved_to(target: np.ndarray, values, bound: float) -> np.ndarray | None:
    """Where the page's slider or pointer moved `target`: `values` kept within ±`bound`
    (as the page keeps them), or None for values that are not as many finite numbers.

    Examples
    --------
    >>> moved_to(np.array([1.0, 1.0]), [0.5, 9.0], 3.0)
    array([0.5, 3. ])
    >>> moved_to(np.array([1.0, 1.0]), [0.5, None], 3.0) is None
    True
    """
    try:
        moved = np.array(values, dtype=float)
    except (TypeError, ValueError):
        return None
    if moved.shape != np.shape(target) or not np.all(np.isfinite(moved)):
        return None
    return np.clip(moved, -bound, bound)


def key_map() -> dict:
    """What the page needs to move the target itself as the kernel does: the key step and
    each key's (axis, sign).

    Examples
    --------
    >>> key_map()["moves"]["up"], key_map()["step"]
    ([1, 1], 0.05)
    """
    return {"step": KEY_STEP, "moves": {key: list(move) for key, move in KEY_MOVES.items()}}


def play_labels() -> tuple[str, str]:
    """The Play button's two labels, not playing then playing, in the notebook's language.

    Examples
    --------
    >>> play_labels()
    ('Play', 'Pause')
    """
    return say("scenes.chain.button_play"), say("scenes.chain.button_pause")


class ChainButtons:
    """The row Play/Pause · Step · Reset of a chain scene.

    Parameters
    ----------
    on_play : callable
        Called with True when the student presses Play, False when they press Pause.
    on_step, on_reset : callable
        Called when the student presses Step, Reset.

    Examples
    --------
    >>> pressed = []
    >>> buttons = ChainButtons(pressed.append, lambda: None, lambda: None)
    >>> buttons.play.value = True                # the student presses Play
    >>> buttons.show_playing(False)              # the scene paused by itself
    >>> pressed, buttons.play.description
    ([True], 'Play')
    """

    def __init__(self, on_play: Callable[[bool], None], on_step: Callable[[], None],
                 on_reset: Callable[[], None]) -> None:
        self._labels = play_labels()
        self._on_play = on_play
        self._showing = False
        self.play = ipywidgets.ToggleButton(value=False, description=self._labels[0],
                                            icon="play", tooltip=say("scenes.chain.play_pause"))
        self.play.observe(self._toggled, names="value")
        step = ipywidgets.Button(description=say("scenes.chain.button_step"),
                                 icon="step-forward", tooltip=say("scenes.chain.tooltip_step"))
        step.on_click(lambda _button: on_step())
        reset = ipywidgets.Button(description=say("scenes.chain.button_reset"), icon="undo",
                                  tooltip=say("scenes.chain.tooltip_reset"))
        reset.on_click(lambda _button: on_reset())
        self.row = ipywidgets.HBox([self.play, step, reset])

    def show_playing(self, playing: bool) -> None:
        """Show the Play button as `playing` (Pause) or not (Play), calling no one."""
        self._showing = True
        try:
            self.play.value = playing
            self.play.description = self._labels[playing]
            self.play.icon = "pause" if playing else "play"
        finally:
            self._showing = False

    def _toggled(self, change) -> None:
        if not self._showing:
            self._on_play(change["new"])
