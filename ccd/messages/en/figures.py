"""Messages of ``figures``, in English: every key starts with ``figures.``.

The titles, labels, legends and captions of the figures (:mod:`ccd.figures`,
:mod:`ccd.figures_beyond`), the errors of the drawing layer (:mod:`ccd.drawing`) and the
sentences of notebook 05's runs (:mod:`ccd.beyond`). The notation (θ_i, q_i, p_e, α)
stays as the session writes it.
"""

MESSAGES = {
    # ------------------------------------------------------------ ccd.figures
    "figures.figures.watch_showing": "A watch showing {time}",
    "figures.figures.watch_with_frame": "The same watch with the frame (Ox, Oy)",
    "figures.figures.watch_shows": r"$\theta = -\pi/2$: the watch shows {time}",
    "figures.figures.root_q0": "root $q_0$",
    "figures.figures.effector": "effector",
    "figures.figures.one_bar": "The minute hand: a chain of one bar",
    "figures.figures.four_bars":
        r"A chain of four bars $c_i$, joints $q_i$, relative angles $\theta_i$",
    "figures.figures.reachable_workspace": "reachable workspace",
    "figures.figures.can_be_reached": "The target t can be reached",
    "figures.figures.cannot_be_reached": "The target t cannot be reached by e",
    "figures.figures.reach":
        r"$|q_0 t| = {distance:.2f}$,  reach $l_0 + \dots + l_{{n-1}} = {outer:.2f}$",
    "figures.figures.reach_and_hole":
        r"$|q_0 t| = {distance:.2f}$,  reach $l_0 + \dots + l_{{n-1}} = {outer:.2f}$,  "
        "hole radius {inner:.2f}",
    "figures.figures.elbow_up": "elbow up",
    "figures.figures.elbow_down": "elbow down",
    "figures.figures.pose_named": "θ = ({degrees}): {name}",
    "figures.figures.same_effector": "Different angles, same effector position e",
    "figures.figures.different_effectors":
        "Your forward_kinematics_2d puts e at different places for these angles",
    "figures.figures.student_returned":
        "{name} returned {reason}: the figure needs the points q_0 … q_{last} then e",
    "figures.figures.three_rotations": "A joint in 3D: three rotations",
    "figures.figures.parallel": "a and b must be non-zero and not parallel, so that a ∧ b ≠ 0",
    "figures.figures.one_rotation":
        r"One rotation of angle $\alpha$ about $\vec{{u}}$ turns $\vec{{a}}$ onto $\vec{{b}}$",
    "figures.figures.initial_pose": "initial pose",
    "figures.figures.rotation":
        r"rotation {k} (sweep {sweep}): $q_{{{joint}}}$, $\alpha = {degrees:.1f}°$",
    "figures.figures.pose_before": "pose before",
    "figures.figures.pose_after": "pose after",
    "figures.figures.effector_before": r"$q_i p_e$ (before)",
    "figures.figures.alpha_turns": r"$\alpha$: turns $q_i p_e$ onto $q_i p_t$",
    "figures.figures.target_t": "target t",
    "figures.figures.ccd_caption":
        r"CCD in 2D: 6 rotations ($q_2, q_1, q_0$, twice) bring e to t: "
        r"$|p_e p_t| = {distance:.5f} {verdict} \varepsilon = {epsilon}$",
    # ----------------------------------------------------- ccd.figures_beyond
    "figures.figures_beyond.target_reachable": "reachable",
    "figures.figures_beyond.target_near_the_edge": "near the edge",
    "figures.figures_beyond.target_out_of_reach": "out of reach",
    "figures.figures_beyond.solver_ccd": "CCD (your step)",
    "figures.figures_beyond.solver_dls": "damped least squares",
    "figures.figures_beyond.sweeps": "sweeps",
    "figures.figures_beyond.iterations": "iterations",
    "figures.figures_beyond.the_start": "the start: a straight chain",
    "figures.figures_beyond.your_step": "your ccd_step_2d, one sweep per frame",
    "figures.figures_beyond.effector_to_root": "effector → root",
    "figures.figures_beyond.root_to_effector": "root → effector",
    "figures.figures_beyond.joint_order": "the order of the joints in a sweep",
    "figures.figures_beyond.after_sweeps": "after {sweeps} sweeps",
    "figures.figures_beyond.distance_left": r"$|p_e\,p_t|$ left (log scale)",
    "figures.figures_beyond.target_named": "target {name}",
    "figures.figures_beyond.one_iteration":
        "one iteration: a CCD sweep, a FABRIK pass (backward, forward), a DLS step",
    "figures.figures_beyond.bends": "{solver}\nbends: {bends}",
    "figures.figures_beyond.exact_pose": "{name}: θ = ({degrees})",
    "figures.figures_beyond.your_ccd": "your CCD after {sweeps} sweeps",
    "figures.figures_beyond.two_exact_poses": "The two exact poses (law of cosines)",
    "figures.figures_beyond.within_limits": "after {sweeps} sweeps, each θ_i within its limits",
    "figures.figures_beyond.with_limits": "with the limits",
    "figures.figures_beyond.without_limits": "without limits (ccd_step_2d)",
    "figures.figures_beyond.your_limited_step": "your ccd_step_2d_limited",
    # -------------------------------------------------------------- ccd.beyond
    "figures.beyond.broken": "the step broke the chain: {problem}",
    # ------------------------------------------------------------- ccd.drawing
    "figures.drawing.one_name_per_point":
        "labels must give one name per point ({points}), got {names}",
    "figures.drawing.joint_range": "joint must be from 0 to {last}, got {joint}",
    "figures.drawing.chain_points":
        "points must be a finite (n + 1, {dim}) array with n ≥ 1 (q_0 … q_{{n−1}}, e), "
        "got shape {shape}",
    # ------------------------------------------------------------ alternative texts
    # What each figure shows, in one sentence, for a reader who cannot see it.
    "figures.alt.figure_1": "Figure 1: on the left, a watch showing {time}, its minute hand "
                            "pointing right; on the right, the same watch with the frame "
                            "(Ox, Oy) drawn from its centre O.",
    "figures.alt.figure_2": "Figure 2: at θ = −π/2 the watch shows {time}: its minute hand "
                            "points down and its tip, the effector e, is at (0, −1).",
    "figures.alt.figure_3": "Figure 3: the minute hand as a chain of one bar, from the root "
                            "q₀ at the centre O to the effector e, at the angle θ from Ox.",
    "figures.alt.figure_4": "Figure 4: a chain of four bars c₀ to c₃ from the root q₀; at "
                            "each joint q_i the angle θ_i is measured from the prolongation "
                            "of the previous bar (from Ox for q₀).",
    "figures.alt.figure_5": "Figure 5: the reachable workspace of a chain around its root "
                            "q₀, and the chain stretched toward the target t.",
    "figures.alt.figure_5_folded": "Figure 5: the reachable workspace of a chain around its "
                                   "root q₀, a ring, and the target t in its hole: the longest "
                                   "bar points toward t and the others fold back along it, as "
                                   "close to t as e gets.",
    "figures.alt.figure_6": "Figure 6: the poses your forward_kinematics_2d gives for two "
                            "combinations of angles, drawn on the same chain.",
    "figures.alt.figure_7": "Figure 7: a joint in 3D with the axes Ox, Oy and Oz: it can "
                            "turn about each of them, by the angles θ_x, θ_y and θ_z.",
    "figures.alt.figure_8": "Figure 8: the vectors a and b drawn from the same joint, the "
                            "axis u = a ∧ b perpendicular to both, and the angle α of the "
                            "one rotation about u that turns a onto b.",
    "figures.alt.figure_9": "Figure 9: CCD in 2D on a chain of three bars, panel by panel: "
                            "the initial pose, then the six rotations of two sweeps (q₂, q₁, "
                            "q₀, twice), each turning the effector e toward the target t by "
                            "its angle α; the last panel is the key.",
    "figures.alt.replay_initial": "The chain before the step, its effector e, the target t "
                                  "and the distance between them: {caption}.",
    "figures.alt.replay_rotation": "The chain before (pale) and after one rotation, which "
                                   "turns the effector e toward the target t: {caption}.",
    "figures.alt.convergence": "On the left, the straight chain of notebook 03 and the three "
                               "targets ({targets}); on the right, the distance |p_e p_t| "
                               "after each of {sweeps} sweeps of your ccd_step_2d, on a "
                               "logarithmic scale, one curve per target.",
    "figures.alt.sweep_order": "The distance |p_e p_t| after each of {sweeps} sweeps of CCD "
                               "for the three targets, on a logarithmic scale: solid lines "
                               "for the session's order (q_{{n−1}} first), dashed lines for "
                               "root first.",
    "figures.alt.distance_map": "Maps of the plane around a chain of bars {lengths}, one per "
                                "panel ({panels}): each point is coloured by the "
                                "distance CCD leaves to it as a target (dark: reached); dashed "
                                "circles mark the edges of the reachable workspace.",
    "figures.alt.rivals": "One panel per target ({targets}): the distance |p_e p_t| after each "
                          "iteration of CCD (your step), FABRIK and damped least squares, on a "
                          "logarithmic scale.",
    "figures.alt.shapes": "Three panels: the pose CCD (your step), FABRIK and damped least "
                          "squares each leave on a chain of {bars} bars, from the same "
                          "straight chain, for the same target t.",
    "figures.alt.two_bar": "Figure 6 solved: the two poses of the two-bar chain that reach "
                           "the target t, elbow up and elbow down (by the law of cosines), and "
                           "the pose where {sweeps} sweeps of your CCD land.",
    "figures.alt.limits": "On the left, the pose your ccd_step_2d_limited leaves, the limits "
                          "of each joint drawn as a wedge; on the right, the distance "
                          "|p_e p_t| after each sweep, on a logarithmic scale.",
}
