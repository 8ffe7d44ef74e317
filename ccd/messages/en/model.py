"""Messages of ``model``, in English: every key starts with ``model.``.

The errors of the chain model (:mod:`ccd.geometry`, :mod:`ccd.chain`) and of the solvers'
inputs (:mod:`ccd.solvers`) that a student can meet.
"""

MESSAGES = {
    # ------------------------------------------------------------ ccd.geometry
    # how an error calls a value (as_vector, as_angle: the `name` the caller gives)
    "model.geometry.name_vector": "vector",
    "model.geometry.name_target": "target",
    "model.geometry.name_center": "center",
    "model.geometry.name_origin": "origin",
    "model.geometry.name_root": "root",
    "model.geometry.name_direction": "direction",
    "model.geometry.name_effector": "effector",
    "model.geometry.name_start": "start",
    "model.geometry.name_end": "end",
    "model.geometry.name_axis": "axis",
    "model.geometry.name_angle": "angle",
    "model.geometry.vector": "{name} must be a finite {dim}-vector {coords}, got {value}",
    "model.geometry.vector_shape":
        "{name} must be a finite {dim}-vector {coords}, got {value} (shape {shape})",
    "model.geometry.vector_largest":
        "{name} must be a finite {dim}-vector {coords} with coordinates of at most {largest} "
        "in size, got {value}",
    "model.geometry.complex": "{message}: complex numbers have an imaginary part",
    "model.geometry.angle": "{name} must be a finite number of radians, got {value}",
    "model.geometry.angle_complex":
        "{name} must be a finite number of radians, got {value} (complex numbers have an "
        "imaginary part)",
    "model.geometry.angle_nan":
        "{name} must be a finite number of radians, got nan: the angle was computed from a "
        "NaN, e.g. arccos of a value past ±1 (clip it), or 0/0 for a zero vector",
    "model.geometry.zero_axis":
        "axis must be a non-zero 3-vector, got {axis}: a ∧ b is zero when a and b are "
        "parallel or one of them is zero",
    # --------------------------------------------------------------- ccd.chain
    "model.chain.zero_bar":
        "bar c_{bar} has zero length: points {bar} and {next} are equal ({point}); every "
        "bar needs a positive length",
    "model.chain.dim": "dim must be 2 or 3, got {dim}",
    "model.chain.zero_direction": "direction must be a non-zero vector",
    "model.chain.thetas_2d_only": "relative angles θ_i are defined for 2D chains only",
    "model.chain.axis_in_2d":
        "a 2D chain turns about Oz only: call rotate_around(i, angle) without an axis "
        "(got axis={axis})",
    "model.chain.axis_needed": "a 3D chain needs an axis: call rotate_around(i, angle, axis)",
    "model.chain.joint_not_integer": "joint index must be an integer from 0 to {last}, got {index}",
    "model.chain.joint_out_of_range":
        "joint index {index} out of range: this chain has joints q_0 … q_{last}",
    "model.chain.joint_is_effector":
        "joint index {index} out of range: this chain has joints q_0 … q_{last} — the "
        "effector is chain.effector, not a joint",
    "model.chain.joint_past_root":
        "joint index {index} out of range: this chain has joints q_0 … q_{last} — did the "
        "recursion go past the root q_0?",
    "model.chain.points_type": "points must be an (n + 1, 2) or (n + 1, 3) array, got {value}",
    "model.chain.points_shape":
        "points must be an (n + 1, 2) or (n + 1, 3) array with n ≥ 1 (the joints "
        "q_0 … q_{{n−1}} then the effector e), got shape {shape}",
    "model.chain.points_finite": "points must be finite: found NaN or infinity",
    "model.chain.points_largest": "points must have coordinates of at most {largest} in size",
    "model.chain.lengths_type": "lengths must be a sequence of positive numbers, got {value}",
    "model.chain.lengths_shape": "lengths must be a non-empty 1-D sequence, got shape {shape}",
    "model.chain.lengths_positive":
        "every bar length must be a positive finite number, got {lengths}",
    "model.chain.thetas_type": "thetas must be a sequence of {n} angles in radians, got {value}",
    "model.chain.thetas_shape": "thetas must hold one angle per bar ({n}), got shape {shape}",
    "model.chain.thetas_finite": "every angle θ_i must be a finite number of radians, got {thetas}",
    # ------------------------------------------------------------- ccd.solvers
    "model.solvers.what_positive": "positive numbers",
    "model.solvers.what_angles": "angles θ_i in radians",
    "model.solvers.what_coordinates": "coordinates",
    "model.solvers.what_vectors": "{dim}-vectors",
    "model.solvers.not_array": "{name} must be an array of {what}, got {value}",
    "model.solvers.complex": "{name} must be real {what}: complex numbers have an imaginary part",
    "model.solvers.not_finite": "{name} must be finite: found NaN or infinity",
    "model.solvers.largest": "{name} must have values of at most {largest} in size",
    "model.solvers.start_thetas":
        "thetas must be one pose of {n} angles, shape ({n},), or one pose per target, "
        "shape ({m}, {n}), got shape {shape}",
    "model.solvers.points":
        "points must be an ({rows}, 2) or ({rows}, 3) array for {n} bars, got shape {shape}",
    "model.solvers.targets":
        "targets must be an (m, {dim}) array, one target per row with m ≥ 1, got shape {shape}",
    "model.solvers.count": "{name} must be an integer ≥ {minimum}, got {value}",
    "model.solvers.positive": "{name} must be a positive finite number, got {value}",
    "model.solvers.stall": "stall must be a finite number ≥ 0, got {value}",
    "model.solvers.order": "order must be one of {orders}, got {value}",
    "model.solvers.out_of_reach":
        "target {target} is out of reach: its distance to the root is {distance:.6g}, but a "
        "two-bar chain of lengths {lengths} reaches only the annulus "
        "{inner:.6g} ≤ |p_t| ≤ {outer:.6g} (its workspace)",
    "model.solvers.two_bars": "the analytic solution is for two bars, got {count} lengths",
    "model.solvers.grid_axis":
        "{name} must be a non-empty 1-D array of finite coordinates, got shape {shape}",
    "model.solvers.dls_2d":
        "damped least squares here works on 2D chains (relative angles θ_i), got a 3D chain",
    "model.solvers.fabrik_2d":
        "fabrik_step moves 2D chains (by their angles θ_i); in 3D, "
        "fabrik_iteration(points, lengths, target) moves the points",
    # ------------------------------------------------------------ ccd.watch
    "model.watch.time": "{hours}:{minutes:02d}",
}
