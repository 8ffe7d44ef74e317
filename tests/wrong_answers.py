"""The students' answers the checks are tested on, each written once.

One plain function per typical mistake, named after the function of the contract it answers
(as the student's cell would name it), with a comment saying the mistake. The English tests
of each family expect its hint; the French test checks that each is found in French too.

A few right answers stand here as well: the wrong ones are written from them, and the
English tests check that they pass.

- :func:`named` gives a function (a right answer) the contract's name;
- :func:`wrong` does the same to a wrong answer and lists it in :data:`WRONG`;
- :func:`notebook` runs a notebook's cells of a step and its helper, one of them wrong.

Examples
--------
>>> forward_right.__name__, forward_swapped.__name__
('clock_forward', 'clock_forward')
>>> "forward_swapped" in WRONG and "forward_right" not in WRONG
True
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

_WRONG: list[Callable] = []


def named(name: str) -> Callable[[Callable], Callable]:
    """Give a function the contract's name `name`, as the student's cell would."""
    def rename(function: Callable) -> Callable:
        function.__name__ = name
        return function
    return rename


def wrong(name: str) -> Callable[[Callable], Callable]:
    """Give a wrong answer the contract's name, and list it in :data:`WRONG`."""
    def rename(function: Callable) -> Callable:
        _WRONG.append(named(name)(function))
        return function
    return rename


# ================================================================== clock_forward
@named("clock_forward")
def forward_right(theta):
    return np.array([math.cos(theta), math.sin(theta)])


# Mistake: cos and sin swapped.
@wrong("clock_forward")
def forward_swapped(theta):
    return np.array([np.sin(theta), np.cos(theta)])


# Mistake: the hand turns clockwise (the sign of sin).
@wrong("clock_forward")
def forward_clockwise(theta):
    return np.array([np.cos(theta), -np.sin(theta)])


# Mistake: θ taken in degrees.
@wrong("clock_forward")
def forward_degrees(theta):
    return np.array([np.cos(np.radians(theta)), np.sin(np.radians(theta))])


# Mistake: the point is computed, never returned.
@wrong("clock_forward")
def forward_no_return(theta):
    np.array([np.cos(theta), np.sin(theta)])


# Mistake: one number returned instead of a point.
@wrong("clock_forward")
def forward_scalar(theta):
    return np.cos(theta)


# Mistake: the function raises (a division by zero).
@wrong("clock_forward")
def forward_crashes(theta):
    return np.array([theta / 0, 0.0])


# Mistake: an endless loop.
@wrong("clock_forward")
def forward_endless(theta):
    while True:
        theta += 1


# Mistake: none, but it prints as it runs (the report must show what it printed).
@wrong("clock_forward")
def forward_chatty(theta):
    print("θ =", theta)
    return forward_right(theta)


# Mistake: right for θ ≥ 0 only (cos and sin swapped below).
@wrong("clock_forward")
def forward_right_for_positive(theta):
    return forward_right(theta) if theta >= 0 else forward_swapped(theta)


# ================================================================== clock_inverse
def sgn(y):
    return -1.0 if y < 0 else 1.0


@named("clock_inverse")
def inverse_right(x, y):
    return math.acos(x) * sgn(y)


@named("clock_inverse")
def inverse_arctan2(x, y):
    theta = math.atan2(y, x)
    return math.pi if theta == -math.pi else theta


# Mistake: the sign of θ reversed.
@wrong("clock_inverse")
def inverse_reversed(x, y):
    return -math.acos(x) * sgn(y)


# Mistake: θ returned in degrees.
@wrong("clock_inverse")
def inverse_degrees(x, y):
    return math.degrees(math.acos(x) * sgn(y))


# Mistake: acos alone, so θ ≥ 0 below Ox too.
@wrong("clock_inverse")
def inverse_half_circle(x, y):
    return math.acos(x)


# Mistake: np.sign, which is 0 at y = 0 (sgn(0) should be 1).
@wrong("clock_inverse")
def inverse_np_sign(x, y):
    return np.arccos(x) * np.sign(y)


# Mistake: a sgn of its own that is -1 at y = 0.
@wrong("clock_inverse")
def inverse_sgn_zero_negative(x, y):
    return math.acos(x) * (1 if y > 0 else -1)


# Mistake: arctan(y / x), right in one half-plane only.
@wrong("clock_inverse")
def inverse_atan(x, y):
    return np.arctan(y / x)


# Mistake: θ in [0, 2π) instead of (-π, π].
@wrong("clock_inverse")
def inverse_two_pi(x, y):
    return math.atan2(y, x) % (2 * math.pi)


# Mistake: -π at (-1, 0), the one point where -π and π are the same; f⁻¹ gives π there.
@wrong("clock_inverse")
def inverse_minus_pi(x, y):
    return -math.pi if y == 0 and x < 0 else math.atan2(y, x)


# Mistake: arcsin(y), wrong on the whole left half.
@wrong("clock_inverse")
def inverse_arcsin(x, y):
    return np.arcsin(y)


COURSE_EXAMPLES = {(0.0, -1.0): -math.pi / 2, (1.0, 0.0): 0.0, (-1.0, 0.0): math.pi,
                   (0.0, 1.0): math.pi / 2}
"""The watch's settings of the course, with their angles."""


# Mistake: the answers wired to the course's examples, 0 anywhere else.
@wrong("clock_inverse")
def inverse_wired(x, y):
    return COURSE_EXAMPLES.get((x, y), 0.0)


# Mistake: a string returned.
@wrong("clock_inverse")
def inverse_text(x, y):
    return "pi"


# Mistake: a complex number returned.
@wrong("clock_inverse")
def inverse_complex(x, y):
    return complex(x, y)


# Mistake: none, the function is not written yet.
@wrong("clock_inverse")
def inverse_unwritten(x, y):
    raise NotImplementedError()


# ================================================================== forward_kinematics_2d
@named("forward_kinematics_2d")
def fk_right(lengths, thetas):
    angles = np.cumsum(thetas)
    bars = np.stack([np.cos(angles), np.sin(angles)], axis=1) * np.asarray(lengths)[:, None]
    return np.vstack([np.zeros((1, 2)), np.cumsum(bars, axis=0)])


# Not a mistake: a list of points is accepted.
@named("forward_kinematics_2d")
def fk_list_of_points(lengths, thetas):
    return [tuple(p) for p in fk_right(lengths, thetas)]


# Mistake: each bar turned by its own θ_i, not by θ_0 + … + θ_i.
@wrong("forward_kinematics_2d")
def fk_not_accumulated(lengths, thetas):
    bars = np.stack([np.cos(thetas), np.sin(thetas)], axis=1) * np.asarray(lengths)[:, None]
    return np.vstack([np.zeros((1, 2)), np.cumsum(bars, axis=0)])


# Mistake: the root q_0 left out.
@wrong("forward_kinematics_2d")
def fk_missing_root(lengths, thetas):
    return fk_right(lengths, thetas)[1:]


# Mistake: every bar of length 1.
@wrong("forward_kinematics_2d")
def fk_lengths_ignored(lengths, thetas):
    return fk_right(np.ones(len(lengths)), thetas)


# Mistake: the points as columns (2 × (n + 1)).
@wrong("forward_kinematics_2d")
def fk_transposed(lengths, thetas):
    return fk_right(lengths, thetas).T


# Mistake: the effector alone returned.
@wrong("forward_kinematics_2d")
def fk_effector_only(lengths, thetas):
    return fk_right(lengths, thetas)[-1]


# Mistake: x and y swapped (cos and sin).
@wrong("forward_kinematics_2d")
def fk_swapped(lengths, thetas):
    return fk_right(lengths, thetas)[:, ::-1]


# Mistake: the root not at the origin.
@wrong("forward_kinematics_2d")
def fk_shifted_root(lengths, thetas):
    return fk_right(lengths, thetas) + 1.0


# Mistake: the points computed, never returned.
@wrong("forward_kinematics_2d")
def fk_no_return(lengths, thetas):
    fk_right(lengths, thetas)


# ================================================================== compute_angle_2d
@named("compute_angle_2d")
def angle_right(a, b):
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na == 0 or nb == 0:
        return 0.0
    cos = np.clip(np.dot(a, b) / (na * nb), -1.0, 1.0)
    side = a[0] * b[1] - a[1] * b[0]
    return float(np.arccos(cos) if side >= 0 else -np.arccos(cos))


@named("compute_angle_2d")
def angle_atan2(a, b):
    if not np.any(a) or not np.any(b):
        return 0.0
    return math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1])


# Mistake: the angle without its sign.
@wrong("compute_angle_2d")
def angle_unsigned(a, b):
    return abs(angle_right(a, b))


# Mistake: the angle from b to a.
@wrong("compute_angle_2d")
def angle_reversed(a, b):
    return angle_right(b, a)


# Mistake: the angle in [0, 2π) instead of (-π, π].
@wrong("compute_angle_2d")
def angle_two_pi(a, b):
    return angle_right(a, b) % (2 * np.pi)


# Mistake: the angle in degrees.
@wrong("compute_angle_2d")
def angle_degrees(a, b):
    return np.degrees(angle_right(a, b))


# Mistake: NaN for a zero vector (0 / 0).
@wrong("compute_angle_2d")
def angle_nan_for_zero(a, b):
    cos = np.clip(np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b)), -1, 1)
    side = np.sign(a[0] * b[1] - a[1] * b[0]) or 1.0
    return side * np.arccos(cos)


# Mistake: the cosine not clipped to [-1, 1] (NaN when rounding goes past 1).
@wrong("compute_angle_2d")
def angle_not_clipped(a, b):
    if not np.any(a) or not np.any(b):
        return 0.0
    cos = np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b))
    side = 1.0 if a[0] * b[1] - a[1] * b[0] >= 0 else -1.0
    return side * np.arccos(cos)


# Mistake: a · b not divided by the norms.
@wrong("compute_angle_2d")
def angle_not_normalised(a, b):
    if not np.any(a) or not np.any(b):
        return 0.0
    side = 1.0 if a[0] * b[1] - a[1] * b[0] >= 0 else -1.0
    return side * np.arccos(np.dot(a, b))


# Mistake: arccos(a · b), neither normalised nor signed.
@wrong("compute_angle_2d")
def angle_dot_only(a, b):
    return np.arccos(np.dot(a, b))


# Mistake: an angle other than 0 for a zero vector.
@wrong("compute_angle_2d")
def angle_nonzero_for_zero(a, b):
    if not np.any(a) or not np.any(b):
        return 1.0
    return angle_right(a, b)


# Mistake: np.sign copied from notebook 01 (0 for opposite vectors, where sgn(0) = 1).
@wrong("compute_angle_2d")
def angle_np_sign(a, b):
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na == 0 or nb == 0:
        return 0.0
    cosine = np.clip(a @ b / (na * nb), -1, 1)
    return float(np.arccos(cosine) * np.sign(a[0] * b[1] - a[1] * b[0]))


# Mistake: wrong on one case only, (1, 0) to (0, 1).
@wrong("compute_angle_2d")
def angle_wrong_once(a, b):
    return 1.0 if list(a) == [1.0, 0.0] and list(b) == [0.0, 1.0] else angle_atan2(a, b)


# Mistake: the function raises (a division by zero).
@wrong("compute_angle_2d")
def angle_crashes(a, b):
    ratio = float(a[0]) / 0  # a deliberate mistake
    return ratio


# Mistake: a division by zero in NumPy (no exception: inf or NaN comes back).
@wrong("compute_angle_2d")
def angle_numpy_zero(a, b):
    return np.float64(a[0]) / 0.0


# ================================================================== compute_rotation_3d
def some_perpendicular(a):
    helper = np.eye(3)[np.argmin(np.abs(a))]
    u = np.cross(a, helper)
    return u / np.linalg.norm(u)


@named("compute_rotation_3d")
def rotation_right(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na < 1e-12 or nb < 1e-12:
        return np.array([1.0, 0.0, 0.0]), 0.0
    angle = float(np.arccos(np.clip(a @ b / (na * nb), -1.0, 1.0)))
    u = np.cross(a, b)
    if np.linalg.norm(u) < 1e-12 * na * nb:
        return (some_perpendicular(a), np.pi) if a @ b < 0 else (np.array([0.0, 0, 1]), 0.0)
    return u / np.linalg.norm(u), angle


# Mistake: the axis not of length 1.
@wrong("compute_rotation_3d")
def rotation_not_unit(a, b):
    axis, angle = rotation_right(a, b)
    return 2.5 * axis, angle


# Mistake: the axis reversed (b × a).
@wrong("compute_rotation_3d")
def rotation_reversed(a, b):
    axis, angle = rotation_right(a, b)
    return -axis, angle


# Mistake: a × b normalised as it is (NaN for parallel or zero vectors).
@wrong("compute_rotation_3d")
def rotation_naive(a, b):
    u = np.cross(a, b)
    cos = np.clip(np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b)), -1, 1)
    return u / np.linalg.norm(u), np.arccos(cos)


# Mistake: the cosine not clipped to [-1, 1].
@wrong("compute_rotation_3d")
def rotation_not_clipped(a, b):
    axis, _ = rotation_right(a, b)
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    return axis, (np.arccos(np.dot(a, b) / (na * nb)) if na and nb else 0.0)


# Mistake: the angle in degrees.
@wrong("compute_rotation_3d")
def rotation_degrees(a, b):
    axis, angle = rotation_right(a, b)
    return axis, np.degrees(angle)


# Mistake: (angle, axis) returned instead of (axis, angle).
@wrong("compute_rotation_3d")
def rotation_swapped(a, b):
    axis, angle = rotation_right(a, b)
    return angle, axis


# Mistake: one value returned (axis × angle).
@wrong("compute_rotation_3d")
def rotation_one_value(a, b):
    axis, angle = rotation_right(a, b)
    return axis * angle


# Mistake: for opposite vectors, an axis that may be parallel to them.
@wrong("compute_rotation_3d")
def rotation_opposite_any_axis(a, b):
    axis, angle = rotation_right(a, b)
    return (np.array([1.0, 0, 0]) if angle == np.pi else axis), angle


# ================================================================== ccd_step_2d and ccd_step_3d
def turn_toward(chain, target, i, measure=None, sign=1.0, effector=None):
    """Turn joint i toward the target as a right step does: by the angle compute_angle_2d
    gives in 2D, the axis and angle compute_rotation_3d gives in 3D (`measure` in place of
    either), `sign` times that angle, from the effector (or from the `effector` given)."""
    q = chain.joint(i)
    a = (chain.effector if effector is None else effector) - q
    b = np.asarray(target) - q
    if len(q) == 2:
        chain.rotate_around(i, sign * (measure or angle_right)(a, b))
    else:
        axis, angle = (measure or rotation_right)(a, b)
        chain.rotate_around(i, sign * angle, axis)


def sweeping(stop: int = 0, **turn):
    """A step that turns each joint from `joint` down to joint `stop` by
    ``turn_toward(chain, target, i, **turn)`` (a loop: the right sweep when nothing is given)."""
    def ccd_step(chain, target, joint):
        for i in range(joint, stop - 1, -1):
            turn_toward(chain, target, i, **turn)
    return ccd_step


def recursing(root: int | None = 0):
    """A recursive step: it turns `joint` toward the target, then calls itself on joint - 1
    while joint > `root` (for ever when `root` is None)."""
    def ccd_step(chain, target, joint):
        turn_toward(chain, target, joint)
        if root is None or joint > root:
            ccd_step(chain, target, joint - 1)
    return ccd_step


def in_3d(step):
    """The same step, as an answer to ccd_step_3d (:func:`turn_toward` turns in 3D there)."""
    def ccd_step_3d(chain, target, joint):
        return step(chain, target, joint)
    return ccd_step_3d


step_recursive = named("ccd_step_2d")(recursing())


@named("ccd_step_2d")
def step_iterative(chain, target, joint):
    for i in reversed(range(joint + 1)):
        turn_toward(chain, target, i)
    return chain.distance_to(target), "extra values are tolerated"


@named("ccd_step_2d")
def step_skips_zero_turns(chain, target, joint):
    for i in range(joint, -1, -1):
        q = chain.joint(i)
        angle = angle_atan2(chain.effector - q, target - q)
        if abs(angle) > 1e-12:
            chain.rotate_around(i, angle)


# Mistake: the recursion stops at joint 1, before the root (the practical session's slip).
step_seed_slip = wrong("ccd_step_2d")(recursing(root=1))


# Mistake: one joint turned, no recursion.
@wrong("ccd_step_2d")
def step_single(chain, target, joint):
    turn_toward(chain, target, joint)


# Mistake: each joint turned by -α.
step_wrong_sign = wrong("ccd_step_2d")(sweeping(sign=-1.0))


# Mistake: the sweep from the root to the joint, not back.
@wrong("ccd_step_2d")
def step_from_root(chain, target, joint):
    for i in range(joint + 1):
        turn_toward(chain, target, i)


# Mistake: the sweep from the last joint, whatever `joint` says.
@wrong("ccd_step_2d")
def step_ignores_joint(chain, target, joint):
    for i in range(chain.n_joints - 1, -1, -1):
        turn_toward(chain, target, i)


# Mistake: the recursion never stops, past the root.
step_past_root = wrong("ccd_step_2d")(recursing(root=None))


# Mistake: each joint turned twice.
@wrong("ccd_step_2d")
def step_twice(chain, target, joint):
    for i in range(joint, -1, -1):
        turn_toward(chain, target, i)
        turn_toward(chain, target, i)


# Mistake: the angle between the positions, not the vectors from the joint.
@wrong("ccd_step_2d")
def step_positions(chain, target, joint):
    for i in range(joint, -1, -1):
        chain.rotate_around(i, angle_right(chain.effector, np.asarray(target)))


# Mistake: the step turns by an angle without its sign.
step_unsigned_angle = wrong("ccd_step_2d")(sweeping(measure=angle_unsigned))
# Mistake: the step turns by an angle that is NaN for a zero vector.
step_nan_angle = wrong("ccd_step_2d")(sweeping(measure=angle_nan_for_zero))


# Mistake: the sweep stops once the effector is near the target.
@wrong("ccd_step_2d")
def step_epsilon(chain, target, joint):
    for i in range(joint, -1, -1):
        if chain.distance_to(target) < 0.1:
            return
        turn_toward(chain, target, i)


# Mistake: sweeps until the target is reached (endless when it is out of reach).
@wrong("ccd_step_2d")
def step_endless(chain, target, joint):
    while chain.distance_to(target) > 1e-9:
        for i in range(joint, -1, -1):
            turn_toward(chain, target, i)


# Mistake: the effector read once, before the sweep.
@wrong("ccd_step_2d")
def step_stale_effector(chain, target, joint):
    effector = chain.effector  # read once, before the sweep
    for i in range(joint, -1, -1):
        turn_toward(chain, target, i, effector=effector)


# Mistake: the target changed in place.
@wrong("ccd_step_2d")
def step_overwrites_target(chain, target, joint):
    target -= chain.joint(0)


# The mistakes of ccd_step_2d made in 3D are the same code (see turn_toward).
step_3d_recursive = named("ccd_step_3d")(in_3d(step_recursive))
# Mistake: one joint turned, no recursion.
step_3d_single = wrong("ccd_step_3d")(in_3d(step_single))
# Mistake: the sweep from the last joint, whatever `joint` says.
step_3d_ignores_joint = wrong("ccd_step_3d")(in_3d(step_ignores_joint))
# Mistake: the effector read once, before the sweep.
step_3d_stale_effector = wrong("ccd_step_3d")(in_3d(step_stale_effector))

step_3d_iterative = named("ccd_step_3d")(sweeping())
# Mistake: the sweep stops at joint 1, before the root (the practical session's slip).
step_3d_seed_slip = wrong("ccd_step_3d")(sweeping(stop=1))
# Mistake: each joint turned around the reversed axis.
step_3d_reversed_axis = wrong("ccd_step_3d")(sweeping(measure=rotation_reversed))


# Mistake: the axis a × b not normalised (zero when a and b are parallel).
@wrong("ccd_step_3d")
def step_3d_unnormalised_zero_axis(chain, target, joint):
    for i in range(joint, -1, -1):
        q = chain.joint(i)
        a, b = chain.effector - q, target - q
        chain.rotate_around(i, rotation_right(a, b)[1], np.cross(a, b))


# Mistake: nothing turned.
@wrong("ccd_step_3d")
def step_3d_does_nothing(chain, target, joint):
    return None


# ================================================================== ccd_step_2d_limited
def limited_angle(a, b):
    """The signed angle from a to b, written here (never taken from the package)."""
    value = float(np.arctan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]))
    return np.pi if value <= -np.pi else value


def alpha(chain, target, i):
    """The free turn α of joint i toward the target (0 when a vector is zero)."""
    pivot = chain.joint(i)
    if min(np.linalg.norm(chain.effector - pivot), np.linalg.norm(target - pivot)) < 1e-12:
        return 0.0
    return limited_angle(chain.effector - pivot, target - pivot)


def turn_within_limits(chain, target, i, lower, upper):
    theta = chain.thetas[i]
    return float(np.clip(theta + alpha(chain, target, i), lower[i], upper[i]) - theta)


def turn_ignoring_limits(chain, target, i, lower, upper):
    return alpha(chain, target, i)


def turn_clipping_alpha(chain, target, i, lower, upper):
    return float(np.clip(alpha(chain, target, i), lower[i], upper[i]))


def turn_clipping_the_direction(chain, target, i, lower, upper):
    phi = float(np.sum(chain.thetas[: i + 1]))
    return float(np.clip(phi + alpha(chain, target, i), lower[i], upper[i]) - phi)


def turn_with_limits_of_the_joint_before(chain, target, i, lower, upper):
    theta = chain.thetas[i]
    return float(np.clip(theta + alpha(chain, target, i), lower[i - 1], upper[i - 1]) - theta)


def turn_in_degrees(chain, target, i, lower, upper):
    theta = np.degrees(chain.thetas[i])
    wanted = np.clip(theta + np.degrees(alpha(chain, target, i)), lower[i], upper[i])
    return float(wanted - theta)


def limited_step(turn, stop: int = 0):
    """A limited CCD step that turns joint i by ``turn(chain, target, i, lower, upper)``,
    from `joint` down to joint `stop`."""

    def ccd_step_2d_limited(chain, target, joint, lower, upper):
        for i in range(joint, stop - 1, -1):
            chain.rotate_around(i, turn(chain, np.asarray(target), i, lower, upper))

    return ccd_step_2d_limited


@named("ccd_step_2d_limited")
def limited_recursive(chain, target, joint, lower, upper):
    """The right step, recursive, as a student writes it."""
    chain.rotate_around(joint, turn_within_limits(chain, np.asarray(target), joint, lower, upper))
    if joint > 0:
        limited_recursive(chain, target, joint - 1, lower, upper)


limited_loop = named("ccd_step_2d_limited")(limited_step(turn_within_limits))


# Not a mistake: a right step that returns something (ignored).
@named("ccd_step_2d_limited")
def limited_returns_garbage(chain, target, joint, lower, upper):
    limited_loop(chain, target, joint, lower, upper)
    return object()


# Mistake: the limits ignored, each joint turns by the whole α.
limited_ignores_limits = wrong("ccd_step_2d_limited")(limited_step(turn_ignoring_limits))
# Mistake: α itself clipped to the limits, not the joint's new angle θ_i + α.
limited_on_alpha = wrong("ccd_step_2d_limited")(limited_step(turn_clipping_alpha))
# Mistake: the absolute direction θ_0 + … + θ_i clipped, not the joint's own θ_i.
limited_absolute = wrong("ccd_step_2d_limited")(limited_step(turn_clipping_the_direction))
# Mistake: joint i kept within the limits of joint i - 1.
limited_wrong_index = wrong("ccd_step_2d_limited")(
    limited_step(turn_with_limits_of_the_joint_before))
# Mistake: degrees compared with limits in radians.
limited_degrees = wrong("ccd_step_2d_limited")(limited_step(turn_in_degrees))
# Mistake: the sweep stops at joint 1, before the root.
limited_root_skipped = wrong("ccd_step_2d_limited")(limited_step(turn_within_limits, stop=1))


# Mistake: the sweep from the root to the joint, not back.
@wrong("ccd_step_2d_limited")
def limited_from_root(chain, target, joint, lower, upper):
    for i in range(joint + 1):
        chain.rotate_around(i, turn_within_limits(chain, np.asarray(target), i, lower, upper))


# Mistake: nothing turned.
@wrong("ccd_step_2d_limited")
def limited_nothing(chain, target, joint, lower, upper):
    pass


# Mistake: the limits changed in place.
@wrong("ccd_step_2d_limited")
def limited_writes_limits(chain, target, joint, lower, upper):
    lower[:] = -3.0
    limited_loop(chain, target, joint, lower, upper)


# Mistake: the chain's points moved by hand, not by rotate_around.
@wrong("ccd_step_2d_limited")
def limited_moves_outside(chain, target, joint, lower, upper):
    limited_loop(chain, target, joint, lower, upper)
    chain._points[-1] += 1.0


# Mistake: an endless loop.
@wrong("ccd_step_2d_limited")
def limited_endless(chain, target, joint, lower, upper):
    while True:
        pass


# Mistake: the step ends Python (SystemExit).
@wrong("ccd_step_2d_limited")
def limited_exits(chain, target, joint, lower, upper):
    raise SystemExit(3)


# Mistake: records of turns that rotate_around did not make.
@wrong("ccd_step_2d_limited")
def limited_fakes_rotations(chain, target, joint, lower, upper):
    chain.rotations.append("a turn")  # records that were not made by rotate_around


# Mistake: the chain's method rotate_around replaced.
@wrong("ccd_step_2d_limited")
def limited_rebinds(chain, target, joint, lower, upper):
    chain.rotate_around = lambda i, angle, axis=None: None
    limited_loop(chain, target, joint, lower, upper)


# Mistake: none, the function is not written yet.
@wrong("ccd_step_2d_limited")
def limited_unwritten(chain, target, joint, lower, upper):
    raise NotImplementedError()


# ================================================================== a step and its helper
SOURCE = '''
def compute_angle_2d(a, b):
    {angle}

def ccd_step_2d(chain, target, joint):
    pivot = chain.joint(joint)
    alpha = compute_angle_2d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, {turn})
    if joint > 0:
        ccd_step_2d(chain, target, joint - 1)

def compute_rotation_3d(a, b):
    {rotation}

def ccd_step_3d(chain, target, joint):
    pivot = chain.joint(joint)
    axis, angle = compute_rotation_3d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, angle, axis)
    if joint > 0:
        ccd_step_3d(chain, target, joint - 1)
'''
"""A notebook's cells of the steps and their helpers, the steps calling the helpers."""

UNSIGNED = ("return float(np.arccos(np.clip(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)), "
            "-1, 1)))")
"""Mistake: compute_angle_2d without the angle's sign."""
RIGHT = ("return float(np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b)) "
         "if min(np.linalg.norm(a), np.linalg.norm(b)) > 1e-9 else 0.0")
"""A right compute_angle_2d."""
UNWRITTEN = "raise NotImplementedError()"
"""Mistake: none, the helper is not written yet."""
NO_AXIS = "return np.cross(a, b), 0.0"
"""Mistake: compute_rotation_3d turning by 0 around an axis not of length 1."""


def notebook(angle: str = UNSIGNED, turn: str = "alpha", rotation: str = NO_AXIS) -> dict:
    """The names a notebook defines whose helpers' bodies are `angle` and `rotation`, and
    whose ccd_step_2d turns by `turn` (``"-alpha"``: the step's own mistake)."""
    namespace = {"np": np}
    exec(SOURCE.format(angle=angle, turn=turn, rotation=rotation), namespace)
    return namespace


WRONG: dict[str, Callable] = {name: value for name, value in list(globals().items())
                              if any(value is answer for answer in _WRONG)}
"""Every wrong answer of this module, by its name here (the mistake)."""
assert len(WRONG) == len(_WRONG), "a wrong answer without a name of its own in this module"
