# %% [markdown]
# # 4 · CCD in 3D
#
# *Practical session, §1.3, §2 and questions 6 and 7.*
#
# In 2D every joint turns about the same axis, $\vec{Oz}$. In 3D a joint can turn about any
# axis. That sounds like three times more work; one good idea — a single rotation about a
# well-chosen axis — keeps it to one rotation per joint, as in 2D. The CCD step hardly
# changes; computing that one rotation, special cases included, is the hardest function of
# the course.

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
# The cross product gives the axis,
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
# ### Where the formula breaks
#
# Code that only transcribes these two formulas breaks on three kinds of input, and the
# check tries all three:
#
# - **almost parallel** vectors: with rounding, the quotient
#   $\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}$ can come out as
#   `1.0000000000000002`, and `np.arccos` of it is NaN;
# - **parallel or opposite** vectors: $\vec a \wedge \vec b$ is zero, and $\vec u$ has no
#   direction; with rounding it is often not exactly zero but a tiny vector pointing
#   anywhere: for $\vec a = (-2.8, -1.88, 1.05)$ and $\vec b = -2.4\,\vec a$,
#   `np.cross(a, b)` has a length of about $2 \cdot 10^{-15}$;
# - a **zero vector** (the target or the effector on the joint): no direction at all.
#
# Whatever the input, the function must return an axis of length 1 (`rotate_around` refuses
# a zero axis) and an angle in $[0, \pi]$. Work out each case yourself; if you are stuck,
# open the hints one at a time.
#
# <details><summary>Hint 1: a question</summary>
#
# In 2D, `compute_angle_2d` found $\alpha$ from two numbers, without a quotient and without
# acos. Which two numbers play that role in 3D, now that $\vec a \wedge \vec b$ is a vector?
# And when $\vec a \wedge \vec b$ is (almost) zero: what is the right answer if $\vec a$ and
# $\vec b$ point the same way? If they point opposite ways, how many axes can a half turn
# take $\vec a$ onto $\vec b$ about? How small must $\vec a \wedge \vec b$ be before you
# treat it as zero, if the answer must not depend on the lengths of the bars?
#
# </details>
#
# <details><summary>Hint 2: the idea</summary>
#
# $\|\vec a \wedge \vec b\| = \|\vec a\|\,\|\vec b\| \sin\alpha$ and
# $\vec a \cdot \vec b = \|\vec a\|\,\|\vec b\| \cos\alpha$: the same numpy function as in
# 2D gives $\alpha$ from them, with nothing to round past 1 (or keep acos, but bring the
# quotient back into $[-1, 1]$ first). Same way: $\alpha = 0$, and any unit axis will do.
# Opposite ways: $\alpha = \pi$, and *every* axis perpendicular to $\vec a$ works: build one
# with a cross product of $\vec a$ and a vector that is not parallel to it. A zero vector:
# nothing to align, $\alpha = 0$ and any unit axis. Never test `== 0`: compare
# $\|\vec a \wedge \vec b\|$ with a small fraction of $\|\vec a\|\,\|\vec b\|$.
#
# </details>
#
# <details><summary>Hint 3: the formula</summary>
#
# - the angle: `np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))`, in $[0, \pi]$
#   (or `np.arccos` of the quotient passed through `np.clip(..., -1, 1)`);
# - a zero vector, $\|\vec a\| < 10^{-9}$ or $\|\vec b\| < 10^{-9}$: return the axis
#   $\vec{Oz} = (0, 0, 1)$ and the angle 0;
# - parallel or opposite, $\|\vec a \wedge \vec b\| \le 10^{-9}\, \|\vec a\|\,\|\vec b\|$:
#   take $\vec a \wedge \vec{Ox}$, or $\vec a \wedge \vec{Oy}$ if $\vec a$ is along $\vec{Ox}$,
#   divided by its length; the angle above is then 0 or $\pi$ by itself.
#
# </details>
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
from ccd.checks.hidden_test import hidden_test
hidden_test(report, compute_rotation_3d)
### END HIDDEN TESTS

# %% [markdown]
# ## The step in 3D
#
# The 3D scene of Exercise 4.4 is the frame loop, as in 2D: at every frame it calls
# `ccd_step_3d(chain, target, chain.n_joints - 1)` once, on a chain whose points have three
# coordinates. (In the session's Unity project, this is where `CCD2d.cs` is switched off and
# `CCD3d.cs` attached to the same object of the scene as before.)
#
# ### Exercise 4.2 — the first rotation of a sweep *(session, question 6; a written answer)*
#
# A straight chain of three bars of length 1 lies along $\vec{Ox}$: $p_0 = (0, 0, 0)$,
# $p_1 = (1, 0, 0)$, $p_2 = (2, 0, 0)$, $p_e = (3, 0, 0)$, and the target is
# $p_t = (2, 0, 1)$. Which joint does one call of the 3D step turn first? About which axis
# $\vec u = \vec a \wedge \vec b$, by which angle $\alpha$, and where is $p_e$ after that
# rotation? What do the other rotations of the sweep then do? (You may compute with
# `np.cross` in a code cell of your own, or run your step on this chain once you have
# written it.)

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# First $q_2$, the effector's parent (`joint` $= n - 1 = 2$). There
# $\vec a = p_e - p_2 = (1, 0, 0)$ and $\vec b = p_t - p_2 = (0, 0, 1)$:
# $\vec u = \vec a \wedge \vec b = (0, -1, 0)$, that is $-\vec{Oy}$, and $\alpha = \pi/2$
# ($\vec a \cdot \vec b = 0$). A quarter turn about $-\vec{Oy}$ through $p_2$ (right-hand
# rule) takes $p_e$ to $p_2 + (0, 0, 1) = (2, 0, 1)$: the effector is on the target after the
# first rotation. Then $q_1$ sees $\vec a = \vec b = (1, 0, 1)$ and $q_0$ sees
# $\vec a = \vec b = (2, 0, 1)$: $\alpha = 0$, they do not turn. The sweep ends with the
# chain bent at $q_2$, its last bar pointing straight up.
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
from ccd.checks.hidden_test import hidden_test
hidden_test(report, ccd_step_3d)
### END HIDDEN TESTS

# %% [markdown]
# ## "Even easier in 3D"?
#
# Question 6 of the session ends with a joke: "in Unity, it is even easier to work in 3D than
# in 2D". In Unity it is: `Vector3.Cross`, `Vector3.Angle` and `Quaternion.AngleAxis` hand
# you the axis, the angle and the rotation, and `Quaternion.FromToRotation` even the whole
# rotation from one vector to another at once. In numpy you wrote them yourself, and
# `compute_rotation_3d` is the hardest function of the course.
#
# What is true is that the 3D step never needs a signed angle. On a flat chain (every
# $z = 0$) with a target in the same plane, $\vec a \wedge \vec b$ points along $+\vec{Oz}$
# when the turn from $\vec a$ to $\vec b$ is counter-clockwise and along $-\vec{Oz}$ when it
# is clockwise: the direction of the axis plays the role of the sign of the 2D angle. The
# cell below takes **your** `compute_angle_2d` and `ccd_step_2d` from the file
# `03_ccd_2d.ipynb` (as you last **saved** it: save notebook 03 first), runs one sweep of
# each on the same flat chain, prints the points after it, and compares. If it says that
# `ccd_step_2d` or `compute_angle_2d` is not implemented yet, write it in notebook 03, save
# that notebook, and run this cell again.

# %%
def compare_2d_and_3d(step_2d, step_3d, points, target, joint):
    """Points after one 2D sweep and after one 3D sweep, from `joint`, on the same flat chain."""
    flat = Chain.from_points(points)
    space = Chain.from_points([[x, y, 0.0] for x, y in points])
    step_2d(flat, np.array(target, dtype=float), joint)
    step_3d(space, np.array([*target, 0.0]), joint)
    print("2D step:", (np.round(flat.points, 3) + 0.0).tolist())
    print("3D step:", (np.round(space.points, 3) + 0.0).tolist())
    return bool(np.allclose(space.points[:, :2], flat.points, atol=1e-9)
                and np.allclose(space.points[:, 2], 0, atol=1e-9))


mine = functions_from("03_ccd_2d.ipynb", "compute_angle_2d", "ccd_step_2d")
straight = [[0.0, 0.0], [1.0, 0.0], [1.8, 0.0], [2.4, 0.0]]
try_it(compare_2d_and_3d, mine["ccd_step_2d"], ccd_step_3d, straight, (0.4, 1.5), 2)

# %% [markdown]
# You should read `True`: the same pose.
#
# Not for opposite vectors, though. On the chain $(0, 0)$, $(1, 0)$, $(1, 1)$, $(2, 1)$, a
# sweep from $q_1$ toward the target $p_t = (0, -1)$ starts with opposite vectors:
# $\overrightarrow{q_1 p_e} = (1, 1)$ and $\overrightarrow{q_1 p_t} = (-1, -1)$. The 2D step
# turns by $\pi$ about $\vec{Oz}$; the 3D step turns by $\pi$ about the axis **your**
# `compute_rotation_3d` picked, and every axis perpendicular to $\vec a$ is a right answer.

# %%
bent = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [2.0, 1.0]]
try_it(compare_2d_and_3d, mine["ccd_step_2d"], ccd_step_3d, bent, (0.0, -1.0), 1)

# %% [markdown]
# Both steps put the effector on the target, at $(0, -1)$. If your axis is $\pm\vec{Oz}$,
# the two poses are the same and you read `True`. With any other axis perpendicular to
# $\vec a$ (the course's solution picks $\vec a \wedge \vec{Oz}$, that is
# $(1, -1, 0)/\sqrt 2$, in the plane), the half turn flips the bars after $q_1$ over,
# through space, back into the plane: $q_2$ lands at $(0, 0)$ instead of $(1, -1)$, its
# mirror image across the line from $q_1$ to the target, and you read `False`. Both poses
# reach the target: the 3D step turns the chain as the 2D step does, except where the 2D
# step turns by $\pi$.

# %% [markdown]
# ### Exercise 4.4 — the live 3D scene *(session, question 7)*
#
# The scene calls **your** `ccd_step_3d` once per frame. Drag the target with the mouse to
# move it in its horizontal plane; drag anywhere else to turn the view. Point at the scene, or click it, then move the target: the arrow keys move it in the horizontal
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
