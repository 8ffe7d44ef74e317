"""The course's one palette: the colours of the figures (matplotlib) and of the live
scenes (the browser's canvas), defined once.

The figures read :data:`PALETTE` directly; the scenes send :func:`scene_colours` to
the browser with their configuration, so ``scene.js`` holds no colour of its own.

Examples
--------
>>> PALETTE.effector == scene_colours()["effector"]
True
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields


@dataclass(frozen=True)
class Palette:
    """Colours (CSS strings) and sizes shared by every picture of the course.

    Readable on a projector; the same bar, joint, effector and target colours in a
    figure and in a scene. A check's report (its ink and paper: `passed`, `error`, `calm`
    for a function not written yet; `muted` and `faint` text, `rule` lines, `code_paper`)
    and the notice of a widget read without its kernel (`notice_edge`, `notice_text`)
    take theirs from here too.
    """

    paper: str = "#ffffff"
    text: str = "#1f2933"
    grid: str = "#e8ecf2"
    axis: str = "#5b6675"
    bar: str = "#2f6db5"
    bar_edge: str = "#1d4a80"
    joint_face: str = "#ffffff"
    root: str = "#1f2933"
    effector: str = "#1e8a4c"
    effector_edge: str = "#145c33"
    target: str = "#d7263d"
    target_edge: str = "#8a1526"
    angle: str = "#7b2cbf"
    frame: str = "#222222"
    ghost: str = "#b8c0c8"
    workspace: str = "#d7e8f7"
    workspace_edge: str = "#3b7dbf"
    reach: str = "#b8c4d6"
    shadow: str = "rgba(31, 41, 51, 0.18)"
    dial: str = "#fbf8ef"
    hour_hand: str = "#1f2933"
    minute_hand: str = "#2f6db5"
    axis_u: str = "#c2185b"
    error: str = "#b03a2e"
    calm: str = "#2f5f8f"
    message_paper: str = "#fff4ec"
    dial_edge: str = "#3d4651"
    pose_2: str = "#9c6b30"
    pose_3: str = "#6a4c93"
    pose_4: str = "#5b6675"
    axis_x: str = "#c62828"
    axis_y: str = "#2e7d32"
    axis_z: str = "#1565c0"
    fabrik: str = "#d9822b"
    dls: str = "#8e44ad"
    limit: str = "#e0a526"
    passed: str = "#1b7f3b"
    passed_paper: str = "#eef8f0"
    error_paper: str = "#fdf0ee"
    calm_paper: str = "#eef3f9"
    neutral_paper: str = "#f3f4f6"
    muted: str = "#5a6470"
    faint: str = "#8a939c"
    rule: str = "#d8dce0"
    code_paper: str = "#eef0f2"
    notice_edge: str = "#9aa5b1"
    notice_text: str = "#52606d"
    text_size: float = 15.0
    small_text: float = 12.0
    bar_width: float = 5.0
    joint_size: float = 13.0


PALETTE = Palette()
"""The palette of the course."""


def scene_colours(palette: Palette = PALETTE) -> dict[str, str]:
    """The colours of `palette` (not its sizes), by name, for the browser side of a scene.

    Examples
    --------
    >>> scene_colours()["target"]
    '#d7263d'
    """
    colours = {f.name for f in fields(palette) if f.type in ("str", str)}
    return {name: value for name, value in asdict(palette).items() if name in colours}
