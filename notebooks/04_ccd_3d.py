# %% [markdown]
# # 4 · CCD in 3D
#
# *Practical session, §1.3, §2 and questions 6 and 7.*
#
# In 2D every joint turns about the same axis, Oz. In 3D a joint can turn about any axis.
# That sounds like three times more work; with one good idea — a single rotation about a
# well-chosen axis — it is even simpler than 2D.

# %%
import numpy as np

from ccd import Chain, check, try_it
from ccd.figures import figure_7, figure_8
from ccd.scenes import ChainScene3D
from ccd.student import functions_from

# %% [markdown]
# ## Three rotations, or one
#
# In 2D we only turned about Oz = Ox ∧ Oy. In 3D, a joint can also turn about Ox and about
# Oy (Figure 7): in theory, three angles per joint, three times more unknowns.

# %%
figure_7()

# %% [markdown]
# Another way of seeing it: any combination of these three rotations is **one** rotation,
# of some angle α, about some axis u. And for CCD we know which one we want: the one that
# turns the vector a = q_i p_e onto the direction of b = q_i p_t. As in 2D, the cross
# product gives the axis,
#
# $$\vec u = \vec a \wedge \vec b,$$
#
# perpendicular to both a and b, and the angle is the (unsigned) angle between them,
#
# $$\alpha = \operatorname{acos}\left(\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}\right)
# \in [0, \pi].$$
#
# No sign to worry about this time: the direction of u carries it (right-hand rule: turning
# about u by α takes a to b; turning about −u would take b to a). Figure 8 shows it.

# %%
figure_8()

# %% [markdown]
# ### When a ∧ b = 0
#
# The cross product is the zero vector when a and b are **parallel**, and then u has no
# direction. Three cases:
#
# - a and b point the **same way**: α = 0, nothing to turn (any axis will do);
# - a and b point **opposite ways**: α = π, and *any* axis perpendicular to a works — pick
#   one, for example a ∧ Ox, or a ∧ Oy if a is along Ox;
# - a or b is the **zero vector** (the target or the effector on the joint): no direction,
#   α = 0.
#
# One more trap: with rounding, a·b / (|a||b|) can come out as 1.0000000000000002 for
# almost parallel vectors, and `np.arccos` of it is NaN. Clip it into [−1, 1] first
# (`np.clip`).
#
# ### Exercise 6 — `compute_rotation_3d(a, b)`
#
# Return the pair `(axis, angle)`: a unit vector `axis` (numpy array of 3 numbers) and an
# `angle` in [0, π], such that turning a by `angle` about `axis` aligns it with b.

# %%
def compute_rotation_3d(a, b):
    """Unit axis and angle in [0, pi] of the rotation that turns vector a onto b's direction."""
    ### BEGIN SOLUTION
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    norm_a, norm_b = np.linalg.norm(a), np.linalg.norm(b)
    if norm_a < 1e-9 or norm_b < 1e-9:  # a zero vector: nothing to align
        return np.array([0.0, 0.0, 1.0]), 0.0
    axis = np.cross(a, b)
    sine, cosine = np.linalg.norm(axis), np.dot(a, b)  # |a||b| sin α and |a||b| cos α
    if sine <= 1e-9 * norm_a * norm_b:  # parallel or opposite: a ∧ b is (nearly) zero
        shortest = np.eye(3)[np.argmin(np.abs(a))]  # the axis a has least of
        axis = np.cross(a, shortest)  # perpendicular to a
    return axis / np.linalg.norm(axis), float(np.arctan2(sine, cosine))
    ### END SOLUTION


# %%
report = check(compute_rotation_3d, show=True)
### BEGIN HIDDEN TESTS
assert report.passed, report.headline
### END HIDDEN TESTS

# %% [markdown]
# ## Question 6 — `ccd_step_3d(chain, target, joint)`
#
# The step is the one of 2D, with one change: the rotation about q_i is given by your
# `compute_rotation_3d`, and `chain.rotate_around(i, angle, axis)` takes the axis as a third
# argument (it turns by the right-hand rule about the axis through p_i).
#
# ### Exercise 7 — `ccd_step_3d(chain, target, joint)`

# %%
def ccd_step_3d(chain, target, joint):
    """One CCD sweep in 3D, from q_joint down to the root q_0, toward target."""
    ### BEGIN SOLUTION
    pivot = chain.joint(joint)
    axis, angle = compute_rotation_3d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, angle, axis)
    if joint > 0:
        ccd_step_3d(chain, target, joint - 1)
    ### END SOLUTION


# %%
report = check(ccd_step_3d, show=True)
### BEGIN HIDDEN TESTS
assert report.passed, report.headline
### END HIDDEN TESTS

# %% [markdown]
# ## 3D is even easier than 2D
#
# The session ends with a remark: "in Unity, it is even easier to work in 3D than in 2D".
# Let us make it concrete. A flat chain (every z = 0) and a target in the same plane: the
# 3D step, which never computed a signed angle, should turn the chain exactly as the 2D
# step did. The cell below takes **your** `compute_angle_2d` and `ccd_step_2d` from the
# file `03_ccd_2d.ipynb` (as you last **saved** it: save notebook 03 first), runs one step
# of each, and compares. If it says that `ccd_step_2d` or `compute_angle_2d` is not
# implemented yet, write it in notebook 03, save that notebook, and run this cell again.

# %%
def compare_2d_and_3d(step_2d, step_3d, lengths=(1.0, 0.8, 0.6), target=(0.4, 1.5)):
    """Points after one 2D step and after one 3D step on the same flat chain."""
    flat = Chain.straight(lengths)
    space = Chain.straight(lengths, dim=3)
    step_2d(flat, np.array(target), flat.n_joints - 1)
    step_3d(space, np.array([*target, 0.0]), space.n_joints - 1)
    print("2D step, effector:", np.round(flat.effector, 6))
    print("3D step, effector:", np.round(space.effector, 6))
    return bool(np.allclose(space.points[:, :2], flat.points, atol=1e-9)
                and np.allclose(space.points[:, 2], 0, atol=1e-9))


mine = functions_from("03_ccd_2d.ipynb", "compute_angle_2d", "ccd_step_2d")
try_it(compare_2d_and_3d, mine["ccd_step_2d"], ccd_step_3d)

# %% [markdown]
# You should read `True`: the same chain. In the plane z = 0, a ∧ b points along +Oz when the
# turn from a to b is counter-clockwise and along −Oz when it is clockwise: the direction of
# the axis plays the role of the sign of the 2D angle. The 3D version needs no sign at all.

# %% [markdown]
# ## Question 7 — the live 3D scene
#
# The scene calls **your** `ccd_step_3d` once per frame. Drag with the mouse to turn the
# view. Click the scene, then move the target: the arrow keys move it in the horizontal
# plane (Ox, Oy), **V** and **B** along Oz, as `TargetController.cs` did in Unity; the sliders
# do the same.

# %%
scene = ChainScene3D(ccd_step_3d, lengths=[1.0, 0.8, 0.6, 0.4], target=(1.0, 0.8, 0.6))
scene

# %% [markdown]
# ## What we saw
#
# - In 3D, a joint's three rotations can be replaced by one rotation about the axis
#   u = a ∧ b, by the angle between a and b.
# - Parallel and opposite vectors, zero vectors and rounding need care: that is where 3D
#   code breaks.
# - The CCD step itself does not change: one sweep per frame, from the effector's parent
#   down to the root.
#
# You have written a complete inverse-kinematics solver, the one many games use.
