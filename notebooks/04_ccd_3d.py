# %% [markdown]
# # 4 · CCD in 3D
#
# *Practical session, §1.3, §2 and questions 6 and 7.*
#
# In 2D every joint turns about the same axis, $\vec{Oz}$. In 3D a joint can turn about any
# axis. That sounds like three times more work; with one good idea — a single rotation
# about a well-chosen axis — it is even simpler than 2D.

# %%
import numpy as np

from ccd import Chain, check, try_it, use_language
from ccd.figures import figure_7, figure_8
from ccd.scenes import ChainScene3D
from ccd.student import functions_from

use_language("en")  # the language of the checks, scenes and figures

# %% [markdown]
# ## Three rotations, or one
#
# In 2D we only turned about $\vec{Oz} = \vec{Ox} \wedge \vec{Oy}$. In 3D, a joint can also
# turn about $\vec{Ox}$ and about $\vec{Oy}$ (Figure 7): in theory, three angles per joint,
# three times more unknowns.

# %%
figure_7()

# %% [markdown]
# Another way of seeing it: any combination of these three rotations is **one** rotation,
# of some angle, about some axis $\vec u$. (The session calls this angle $\theta$; we call it
# $\alpha$, because it is the angle $\alpha$ of step 1 of the CCD algorithm, now in 3D.) And
# for CCD we know which rotation we want: the one that turns the vector
# $\vec a = \overrightarrow{q_i p_e}$ onto the direction of $\vec b = \overrightarrow{q_i p_t}$.
# As in 2D, the cross product gives the axis,
#
# $$\vec u = \vec a \wedge \vec b,$$
#
# perpendicular to both $\vec a$ and $\vec b$, and the angle is the (unsigned) angle between
# them,
#
# $$\alpha = \operatorname{acos}\left(\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}\right)
# \in [0, \pi].$$
#
# No sign to worry about this time: the direction of $\vec u$ carries it (right-hand rule:
# turning about $\vec u$ by $\alpha$ takes $\vec a$ to $\vec b$; turning about $-\vec u$ would
# turn it away from $\vec b$). Figure 8 shows it.

# %%
figure_8()

# %% [markdown]
# ### Computing the angle without traps
#
# With rounding, $\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}$ can come out as
# 1.0000000000000002 for almost parallel vectors, and `np.arccos` of it is NaN. As in 2D,
# two numbers give the angle with no such trap: $\|\vec a \wedge \vec b\| =
# \|\vec a\|\,\|\vec b\| \sin\alpha$ and $\vec a \cdot \vec b = \|\vec a\|\,\|\vec b\|
# \cos\alpha$, so that `np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))` is
# $\alpha$, in $[0, \pi]$. (`np.arccos` of the quotient works too, if you clip it into
# $[-1, 1]$ first with `np.clip`.)
#
# ### When $\vec a \wedge \vec b$ is (almost) zero
#
# The cross product is zero when $\vec a$ and $\vec b$ are **parallel**, and then $\vec u$
# has no direction. With rounding, it is often not exactly zero: for
# $\vec a = (-2.8, -1.88, 1.05)$ and $\vec b = -2.4\,\vec a$, `np.cross(a, b)` is a vector of
# length about $2 \cdot 10^{-15}$, pointing anywhere. So do not test `== 0`: treat $\vec a$ and $\vec b$ as parallel when
# $\|\vec a \wedge \vec b\| \le 10^{-9}\, \|\vec a\|\,\|\vec b\|$. Three cases:
#
# - $\vec a$ and $\vec b$ point the **same way** ($\vec a \cdot \vec b > 0$): $\alpha = 0$,
#   nothing to turn (any unit axis will do);
# - $\vec a$ and $\vec b$ point **opposite ways** ($\vec a \cdot \vec b < 0$): $\alpha = \pi$,
#   and *any* unit axis perpendicular to $\vec a$ works — pick one, for example
#   $\vec a \wedge \vec{Ox}$, or $\vec a \wedge \vec{Oy}$ if $\vec a$ is along $\vec{Ox}$,
#   divided by its length;
# - $\vec a$ or $\vec b$ is the **zero vector** (shorter than $10^{-9}$: the target or the
#   effector on the joint): no direction, $\alpha = 0$ and any unit axis, for example
#   $\vec{Oz} = (0, 0, 1)$ (the axis must still have length 1: `rotate_around` refuses a
#   zero axis).
#
# ### Exercise 4.1 — `compute_rotation_3d(a, b)` *(session, question 6)*
#
# Return the pair `(axis, angle)`: a unit vector `axis` (numpy array of 3 numbers) and an
# `angle` in $[0, \pi]$, such that turning $\vec a$ by `angle` about `axis` aligns it with
# $\vec b$.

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
# ## The step in 3D
#
# In Unity, the session now disables the script `CCD2d.cs` (in the **Inspector**) and adds
# the script `CCD3d.cs` to an object of the same scene, whose hierarchy has not changed.
#
# ### Exercise 4.2 — where the 3D script goes *(session, question 6; a written answer)*
#
# To which object of the scene must `CCD3d.cs` be added, and why? What plays the role of
# disabling `CCD2d.cs` and adding `CCD3d.cs` in this notebook?

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# To the **effector**, the last sphere of the hierarchy, as `CCD2d.cs` was: the 3D step
# starts, like the 2D one, from the parent of `gameObject`, the joint $q_{n-1}$ closest to
# the effector, and climbs the parents up to the root $q_0$. Attached to another sphere, the
# script would leave the joints after it still, and the effector would not be the point
# aimed at the target. Here, we give the scene `ChainScene3D` our `ccd_step_3d` instead of
# giving `ChainScene2D` our `ccd_step_2d`; the scene calls it with
# `joint = chain.n_joints - 1`, the index of the effector's parent.
# ### END SOLUTION

# %% [markdown]
# ### Exercise 4.3 — `ccd_step_3d(chain, target, joint)` *(session, question 6)*
#
# The step is the one of 2D, with one change: the rotation about $q_i$ is given by your
# `compute_rotation_3d`, and `chain.rotate_around(i, angle, axis)` takes the axis as a third
# argument (it turns by the right-hand rule about the axis through $p_i$).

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
# Question 6 of the session ends with a remark: "in Unity, it is even easier to work in 3D
# than in 2D". Let us make it concrete. A flat chain (every $z = 0$) and a target in the
# same plane: the
# 3D step, which never computes a signed angle, should turn the chain exactly as the 2D
# step does. The cell below takes **your** `compute_angle_2d` and `ccd_step_2d` from the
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
# You should read `True`: the same chain. In the plane $z = 0$, $\vec a \wedge \vec b$ points
# along $+\vec{Oz}$ when the turn from $\vec a$ to $\vec b$ is counter-clockwise and along
# $-\vec{Oz}$ when it is clockwise: the direction of the axis plays the role of the sign of
# the 2D angle. The 3D version needs no sign at all.

# %% [markdown]
# ### Exercise 4.4 — the live 3D scene *(session, question 7)*
#
# The scene calls **your** `ccd_step_3d` once per frame. Drag with the mouse to turn the
# view. Click the scene, then move the target: the arrow keys move it in the horizontal
# plane $(\vec{Ox}, \vec{Oy})$, **V** and **B** along $\vec{Oz}$, as `TargetController.cs` did
# in Unity; the sliders do the same. Check that your CCD works in 3D: put the target above
# the chain, below it, behind the root.

# %%
scene = ChainScene3D(ccd_step_3d, lengths=[1.0, 0.8, 0.6, 0.4], target=(1.0, 0.8, 0.6))
scene

# %% [markdown]
# ## What we saw
#
# - In 3D, a joint's three rotations can be replaced by one rotation about the axis
#   $\vec u = \vec a \wedge \vec b$, by the angle $\alpha$ between $\vec a$ and $\vec b$.
# - Parallel and opposite vectors, zero vectors and rounding need care: that is where 3D
#   code breaks.
# - The CCD step itself does not change: one sweep per frame, from the effector's parent
#   down to the root.
#
# You have written a complete inverse-kinematics solver, of the kind many games use.
