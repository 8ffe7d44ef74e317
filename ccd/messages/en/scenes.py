"""Messages of ``scenes``, in English: every key starts with ``scenes.``."""

MESSAGES = {
    # ---------------------------------------------------------------- the banner
    "scenes.banner.at_line": "{sentence} At line {number}: {line}",
    "scenes.banner.not_numbers": "{function} returned a value that is not numbers: {problem}",
    "scenes.banner.unexpected": "the scene hit an unexpected problem: {problem}",
    "scenes.banner.the_scene": "the scene",
    "scenes.banner.the_function": "the function",
    # ---------------------------------------------------------------- offline, the names
    "scenes.offline.scene": "A live scene",
    "scenes.offline.chain2d": "The live 2D scene",
    "scenes.offline.chain3d": "The live 3D scene",
    "scenes.offline.watch": "The live watch",
    "scenes.offline.teach": "The teach panel (one slider per joint angle)",
    "scenes.offline.race": "The live race of CCD, FABRIK and damped least squares",
    "scenes.offline.limits": "The live scene with joint limits",
    # ---------------------------------------------------------------- the hint lines
    "scenes.hint.chain2d": "← ↑ → ↓ move the target · Esc, or a click outside the scene, "
                           "gives the keys back to JupyterLab",
    "scenes.hint.chain2d_unfocused": "put the pointer on the scene, or click it, to move the "
                                     "target with ← ↑ → ↓ (until then, they move JupyterLab's "
                                     "selection from cell to cell)",
    "scenes.hint.chain3d": "← ↑ → ↓ move the target, V / B along Oz · drag to orbit · Esc, or "
                           "a click outside, gives the keys back to JupyterLab",
    "scenes.hint.chain3d_unfocused": "put the pointer on the scene, or click it, to move the "
                                     "target with ← ↑ → ↓, V / B (until then, JupyterLab takes "
                                     "them: the arrows move from cell to cell, V and B paste "
                                     "or insert cells) · drag to orbit",
    # the badge on the canvas while the keys do not reach the scene
    "scenes.hint.keys_away": "the keys go to JupyterLab, not to the target",
    "scenes.hint.teach": "move the sliders θ_i",
    "scenes.hint.watch": "move θ with the slider, or set the watch to a time",
    "scenes.hint.watch_slider": "move θ with the slider",
    "scenes.hint.race": "← ↑ → ↓ move the target: three solvers chase it · Esc, or a click "
                        "outside the scene, gives the keys back to JupyterLab",
    "scenes.hint.race_unfocused": "put the pointer on the scene, or click it, to move the "
                                  "target with ← ↑ → ↓: three solvers chase it (until then, "
                                  "the arrows move JupyterLab's selection from cell to cell)",
    "scenes.hint.limits": "← ↑ → ↓ move the target · arcs: the joints' limits · Esc, or a "
                          "click outside the scene, gives the keys back to JupyterLab",
    "scenes.hint.limits_unfocused": "put the pointer on the scene, or click it, to move the "
                                    "target with ← ↑ → ↓ (until then, they move JupyterLab's "
                                    "selection from cell to cell) · arcs: the joints' limits",
    # ---------------------------------------------------------------- the chain scenes
    # the Play button's tooltip, which names its two labels (not playing / playing) on
    # each side of " / "
    "scenes.chain.play_pause": "Play / Pause",
    "scenes.chain.button_play": "Play",
    "scenes.chain.button_pause": "Pause",
    "scenes.chain.button_step": "Step",
    "scenes.chain.tooltip_step": "pause, then one frame: one call of the step",
    "scenes.chain.button_reset": "Reset",
    "scenes.chain.tooltip_reset": "straight chain, frame count 0",
    "scenes.chain.slider_target": "target {axis}",
    "scenes.chain.readout_frame": "frame {count}",
    "scenes.chain.broke": "{function} broke the chain: {problem}. The scene shows the chain as "
                          "it was before this frame.",
    "scenes.chain.stuck": "CCD is stuck: seen from every joint, e and t lie in the same "
                          "direction, so no rotation brings e closer to t. Move the target "
                          "(keys or sliders) to get it going again.",
    "scenes.chain.not_a_step": "step must be the CCD step function, e.g. ccd_step_{dim}d, "
                               "got {got}",
    # ---------------------------------------------------------------- what broke a chain
    "scenes.verify.not_numbers": "the chain's points are no longer numbers",
    "scenes.verify.bars": "the chain no longer has {n} bars in {dim}D",
    "scenes.verify.effector": "the effector e",
    "scenes.verify.root": "the root q_0",
    "scenes.verify.joint": "the joint q_{i}",
    "scenes.verify.not_finite": "{point} is NaN or infinite",
    "scenes.verify.root_moved": "the root q_0 moved to {where}: it must stay fixed",
    "scenes.verify.directions": "its bar directions no longer match its points",
    "scenes.verify.bar_length": "bar c_{i} has length {found:.3f} instead of {length:.3f}: a "
                                "rotation keeps every bar's length",
    "scenes.verify.said_length": "its bar lengths say bar c_{i} has length {found:.3f} instead "
                                 "of {length:.3f}: a rotation keeps every bar's length",
    "scenes.verify.locked": "chain.{name} belongs to the chain: a CCD step only turns joints, "
                            "with chain.rotate_around",
    # ---------------------------------------------------------------- what a function returned
    "scenes.returns.refused": "{function} must return {what}; it returned {reason}",
    "scenes.returns.tip": "the point (x, y), an array of 2 numbers",
    "scenes.returns.theta": "an angle θ in radians in [−2π, 2π)",
    "scenes.returns.points": "the {count} points q_0 … e, an array of shape ({count}, 2)",
    "scenes.returns.root_off": "q_0 (row 0) at ({x:g}, {y:g}): the root must be at the "
                               "origin (0, 0)",
    "scenes.returns.bar_length": "bar c_{i} has length {drawn:.3f} but lengths[{i}] = "
                                 "{length:.3f}",
    # ---------------------------------------------------------------- the teach panel
    "scenes.teach.thetas": "thetas must be {n} finite angles θ_0 … θ_{last}, got {got}",
    "scenes.teach.range": "every θ_i must be in [−π, π], got {got}",
    # ---------------------------------------------------------------- the watch
    "scenes.watch.reads": "the watch reads {time}",
    "scenes.watch.button_set": "Set the watch",
    # the words of the row where a time is typed, around its two boxes (hours, minutes)
    "scenes.watch.set_to": "set to",
    "scenes.watch.hours": ":",  # set to 2 : 30, as English writes 2:30
    "scenes.watch.no_inverse": "give WatchScene your clock_inverse to set the watch to a time",
    "scenes.watch.asked": "{time}: the minute hand's tip is at ({x:.3f}, {y:.3f}); "
                          "clock_inverse gives θ = {theta:.3f}",
    "scenes.watch.right": "{asked}, and the watch reads {reads}.",
    "scenes.watch.wrong_minutes": "{asked}: the minute hand is not at ({x:.3f}, {y:.3f}) but "
                                  "at ({cx:.3f}, {cy:.3f}), and the watch reads {reads}. Check "
                                  "clock_inverse with check(clock_inverse).",
    "scenes.watch.wrong_hour": "{asked}: the minute hand is in the right place, but the watch "
                               "reads {reads}, not {time}: f⁻¹ only sees where the minute hand "
                               "is, not the hour.",
    "scenes.watch.theta_range": "θ must be in [−2π, 2π), got {got}",
    "scenes.watch.time_range": "a time is 1 … 12 hours and 0 … 59 minutes, got "
                               "{hours}:{minutes}",
    # ---------------------------------------------------------------- the race
    "scenes.race.ccd": "CCD (yours)",
    "scenes.race.dls": "damped least squares",
    "scenes.race.line": "{name}: {distance:.3f}",
    "scenes.race.line_reached": "{name}: {distance:.3f} (reached in {frames})",
    "scenes.race.frames_one": "{count} frame",
    "scenes.race.frames": "{count} frames",
    # ---------------------------------------------------------------- the joint limits
    "scenes.limits.outside": "{function} let θ_{joint} = {theta:.3g} leave its limits "
                             "[{lower:.3g}, {upper:.3g}]. The scene shows the chain as it was "
                             "before this frame.",
    "scenes.limits.bad": "the limits must be n = {n} angles each, with -π < lower[i] ≤ "
                         "upper[i] < π (radians), got lower {lower}, upper {upper}",
    "scenes.limits.not_zero": "the chain starts straight (every θ_i = 0): the limits must "
                              "allow 0, got lower {lower}, upper {upper}",
}
