# %% [markdown]
# # 3 · CCD in 2D
#
# *Practical session, §2 and questions 1 to 5.*
#
# **CCD** (*Cyclic Coordinate Descent*) solves inverse kinematics one joint at a time.
# It is simple and fast, which is why video games use it so much. (It has its faults: it
# tends to bend the joints close to the effector much more than those near the root, since
# they turn first, and the pose it ends in depends on the pose it started from.) You will write it in two functions, then watch it chase a
# target you move with the keyboard.

# %%
import numpy as np

from ccd import Chain, check, use_language
from ccd.figures import FIGURE_9_POINTS, FIGURE_9_TARGET, figure_9
from ccd.replay import replay_figure_9, replay_step
from ccd.scenes import ChainScene2D

use_language("en")  # the language of the checks, scenes and figures

# %% [markdown]
# ## The algorithm
#
# Notation:
#
# - $p_i$ is the position of the joint $q_i$;
# - $p_e$ is the position of the effector $e$;
# - $p_t$ is the position of the **target** *(cible)* $t$ to reach.
#
# We start with the joint closest to the effector, $q_i = q_{n-1}$.
#
# 1. Compute the angle $\alpha$ between the vectors $\overrightarrow{q_i p_e}$ (from the
#    joint to the effector) and $\overrightarrow{q_i p_t}$ (from the joint to the target).
# 2. Turn the chain about $p_i$ by $\alpha$, so that $\overrightarrow{q_i p_e}$ points toward
#    the target. (The bars before $q_i$ do not move; the bars after it turn as one block.)
# 3. If the distance $\|\overrightarrow{p_e p_t}\|$ from the effector to the target is
#    smaller than a number $\varepsilon$, stop: the target is reached.
# 4. Otherwise, if $i > 0$, do it again with the joint $q_{i-1}$; if $i = 0$, we have
#    reached the root: start again from $q_{n-1}$.
#
# ⚠ The session writes "if $i > 1$, repeat with $q_{i-1}$; otherwise we have reached the
# root". Taken to the letter, that would never turn the root $q_0$, and a chain whose root
# never turns cannot reach some targets: those the other joints cannot bring the effector
# to while the first bar stays where it is. The root $q_0$ turns too: the sweep goes
# $q_{n-1}, q_{n-2}, \dots, q_1, q_0$.
#
# Figure 9 shows CCD on a chain of three bars: after the initial pose, each panel is one
# rotation, and 6 rotations (two sweeps) bring the effector onto the target.

# %%
figure_9()

# %% [markdown]
# Step through the same example one rotation at a time: for each, the joint $q_i$ that
# turns, the vectors $\overrightarrow{q_i p_e}$ and $\overrightarrow{q_i p_t}$, the angle
# $\alpha$, and the distance $\|\overrightarrow{p_e p_t}\|$ after.

# %%
replay_figure_9()

# %% [markdown]
# ## The scene of the session
#
# The Unity project of the session had a scene, `testScene.unity`, whose hierarchy held a
# chain of spheres, each the child of the one before, and a cube:
#
# ```text
# testScene
# ├── root              the first sphere: the joint q_0
# │   └── sphere        q_1, a child of root
# │       └── sphere    q_2, a child of q_1
# │           └── …
# │               └── effector   the last sphere: the effector e
# └── target            the cube: the target t
# ```
#
# Turning a sphere turns all its children with it, as turning the joint $q_i$ turns the
# bars after it. The script `TargetController.cs` moved `target` with the keyboard.
#
# ### Exercise 3.1 — what the step receives, and what a rotation moves *(session, question 1; a written answer)*
#
# In Unity, the script `CCD2d.cs` received the scene's objects. Here, your step receives:
#
# | parameter | what it is | what you can use |
# |---|---|---|
# | `chain` | the chain (a `ccd.Chain`) | `chain.n_joints` ($n$), `chain.joint(i)` ($p_i$), `chain.effector` ($p_e$), `chain.rotate_around(i, angle)` |
# | `target` | $p_t$, a numpy array `[x, y]` | |
# | `joint` | the index $i$ of the joint to turn now | |
#
# `chain.rotate_around(i, angle)` turns everything after $q_i$ ($q_{i+1}, \dots, e$) about
# $p_i$ by `angle` radians, counter-clockwise, as Unity's `Transform.RotateAround` turns the
# children of a joint. Positions are numpy arrays, so `chain.effector - chain.joint(i)`
# is the vector $\overrightarrow{q_i p_e}$.
#
# The cell below makes a straight chain of three bars of length 1, $p_0 = (0, 0)$,
# $p_1 = (1, 0)$, $p_2 = (2, 0)$, $p_e = (3, 0)$, and turns it about $q_1$ by $\pi/2$.
# **Before you run it**, write down where you expect each point to be afterwards: which
# points move, which stay, and why? Then run it, compare, and explain any difference.

# %%
chain = Chain.straight([1.0, 1.0, 1.0])
print("n =", chain.n_joints, " points:", chain.points.tolist())
chain.rotate_around(1, np.pi / 2)
print("after turning q_1 by π/2:", (np.round(chain.points, 3) + 0.0).tolist())

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# $p_0 = (0, 0)$ and $p_1 = (1, 0)$ stay: the root, and $q_1$, the centre of the rotation
# (the bar $c_0$ comes before $q_1$). Everything after $q_1$ turns by a quarter turn,
# counter-clockwise, about $p_1$: $p_2$ goes from $(2, 0)$ to $(1, 1)$ and $p_e$ from
# $(3, 0)$ to $(1, 2)$. The bars $c_1$ and $c_2$ turn as one block: they still make a
# straight line, now along $\vec{Oy}$; only the angle $\theta_1$ has changed, by $\pi/2$.
# ### END SOLUTION

# %% [markdown]
# ## The signed angle
#
# Step 1 of the algorithm needs the angle that turns the vector $\vec a$ onto the direction
# of the vector $\vec b$. It must be **signed**: positive when the turn is counter-clockwise,
# negative when it is clockwise, in $(-\pi, \pi]$. The angle between the two vectors,
# $\operatorname{acos}\left(\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}\right)$, is not
# enough: it is always positive, and cannot tell a left turn from a right turn.
#
# Two conventions: for opposite vectors, turning by $-\pi$ or by $\pi$ is the same, and the
# course returns $\pi$ (the check accepts both); when $\vec a$ or $\vec b$ is the zero vector
# (shorter than $10^{-9}$), there is no direction: return 0 (no rotation).
#
# ### Exercise 3.2 — `compute_angle_2d(a, b)` *(session, question 2)*
#
# Find the angle from the coordinates $a_x, a_y, b_x, b_y$. If you are stuck, open the hints
# one at a time, and try again after each one.
#
# <details><summary>Hint 1: a question</summary>
#
# An angle is fixed by its cosine **and** its sine; either one alone leaves two angles. Which
# two numbers, computed from $a_x, a_y, b_x, b_y$ with products and sums only, are
# $\|\vec a\|\,\|\vec b\| \cos\alpha$ and $\|\vec a\|\,\|\vec b\| \sin\alpha$? Test your
# guess on $\vec a = (1, 0)$, $\vec b = (0, 1)$, where $\alpha = \pi/2$, and on
# $\vec b = (0, -1)$, where $\alpha = -\pi/2$.
#
# </details>
#
# <details><summary>Hint 2: the idea</summary>
#
# The first is the dot product $\vec a \cdot \vec b$. The second is the determinant of the
# two vectors, $\det(\vec a, \vec b)$, the one high school uses to tell whether two vectors
# are collinear: it is 0 when they are, positive when $\vec b$ is to the left of $\vec a$
# (a counter-clockwise turn), negative when it is to the right. Its sign is the sign of
# $\alpha$. Both numbers carry the same positive factor $\|\vec a\|\,\|\vec b\|$, and numpy
# has a function that gives the angle of a point $(x, y)$ whatever its distance to $O$.
#
# </details>
#
# <details><summary>Hint 3: the formula</summary>
#
# $\vec a \cdot \vec b = a_x b_x + a_y b_y$ and $\det(\vec a, \vec b) = a_x b_y - a_y b_x$
# (the 2D cross product $\vec a \wedge \vec b$). `np.arctan2(y, x)` is the angle of the point
# $(x, y)$, in $[-\pi, \pi]$, so $\alpha$ = `np.arctan2(det, dot)`. For opposite vectors it
# can give $-\pi$: the check accepts it, the course turns it into $\pi$.
#
# </details>

# %%
def compute_angle_2d(a, b):
    """Signed angle, in (-pi, pi], that turns vector a onto the direction of vector b."""
    ### BEGIN SOLUTION
    ax, ay = a
    bx, by = b
    if np.hypot(ax, ay) < 1e-9 or np.hypot(bx, by) < 1e-9:  # a zero vector: no direction
        return 0.0
    angle = float(np.arctan2(ax * by - ay * bx, ax * bx + ay * by))
    return angle if angle > -np.pi else np.pi  # opposite vectors: π, never -π
    ### END SOLUTION


# %%
report = check(compute_angle_2d, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, compute_angle_2d)
### END HIDDEN TESTS

# %% [markdown]
# ## A recursive step, once per frame
#
# In the session's Unity project, the method `Update()` of the script `CCD2d.cs` is called
# once per frame, and calls `CCDStep2D`. The step is **recursive**: after turning the joint
# it was given, it calls itself with the *parent* of that joint in the hierarchy, and so on.
# Here the live scene of Exercise 3.6 plays the role of `Update()`: it is the **frame loop**.
# At every frame it calls your step once, `ccd_step_2d(chain, target, joint)`, always with
# the same value of `joint`.
#
# ### Exercise 3.3 — the frame loop *(session, question 3; a written answer)*
#
# With which value of `joint` must the scene call your step, so that one call is one sweep
# of the algorithm above? Which joint does the step then turn first, and which last? What
# would a call with `joint = 0` do? (The session asks the same about its Unity scene: which
# object `gameObject`, the object the script is attached to, must be.)

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# `joint = chain.n_joints - 1`, that is $n - 1$: the step first turns $q_{n-1}$, the joint
# closest to the effector (the effector's parent), then calls itself with $q_{n-2}$, and so
# on; it turns the root $q_0$ last, and the recursion stops there, since the root has no
# parent. One call, $n$ rotations: one sweep. A call with `joint = 0` would turn the root
# only, once, and stop. The scene of Exercise 3.6 calls
# `ccd_step_2d(chain, target, chain.n_joints - 1)`. In the session's scene, `gameObject` is
# the effector $e$, the last sphere: the script is attached to it, and the step starts from
# its parent.
# ### END SOLUTION

# %% [markdown]
# ### Exercise 3.4 — `ccd_step_2d(chain, target, joint)` *(session, question 4)*
#
# Write the step: about the joint $q_i$, $i$ = `joint`,
#
# 1. compute the signed angle $\alpha$ from $\overrightarrow{q_i p_e}$ to
#    $\overrightarrow{q_i p_t}$ with your `compute_angle_2d`;
# 2. turn the chain by $\alpha$ about $p_i$ with `chain.rotate_around`;
# 3. if this joint is not the root, call `ccd_step_2d` again with `joint - 1`.
#
# The function returns nothing: it moves the chain. (A loop from `joint` down to 0 is fine
# too; the check accepts both.)

# %%
def ccd_step_2d(chain, target, joint):
    """One CCD sweep: turn q_joint, then q_(joint-1), ... down to the root q_0, toward target."""
    ### BEGIN SOLUTION
    pivot = chain.joint(joint)
    alpha = compute_angle_2d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, alpha)
    if joint > 0:
        ccd_step_2d(chain, target, joint - 1)
    ### END SOLUTION


# %%
report = check(ccd_step_2d, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, ccd_step_2d)
### END HIDDEN TESTS

# %% [markdown]
# Your step, replayed rotation by rotation on the chain of Figure 9 (two sweeps, that is,
# two frames): it should make the same rotations as the figure.

# %%
replay_step(ccd_step_2d, Chain.from_points(FIGURE_9_POINTS), FIGURE_9_TARGET, sweeps=2)

# %% [markdown]
# ## The stop condition $\varepsilon$
#
# The algorithm stops when $\|\overrightarrow{p_e p_t}\| < \varepsilon$, but your step does
# not test it.
#
# ### Exercise 3.5 — no stop condition *(session, question 4; a written answer)*
#
# Why is dropping this stop condition not dangerous here? Think of what one call of your
# step does, and of what calls it.

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# Because the step never loops until the target is reached: each call makes exactly one
# sweep, $n$ rotations, and the recursion ends at the root. The "start again" of the
# algorithm is the next frame, so the program can never get stuck, even when the target is
# out of reach (a loop waiting for $\|\overrightarrow{p_e p_t}\| < \varepsilon$ would then
# never end). And when the target is reached, every angle $\alpha$ is (almost) 0: the
# rotations change nothing, so going on costs a few operations per frame and cannot make
# things worse — each rotation only brings the effector closer to the target, or leaves it
# where it is: turning about $p_i$ keeps $e$ on a circle centred at $p_i$, and the aligned
# point, on the line from $p_i$ toward $t$, is the point of that circle closest to $t$.
# Going on is even what we want: when the target moves, the chain follows at once.
# ### END SOLUTION

# %% [markdown]
# ### Exercise 3.6 — the live scene *(session, question 5)*
#
# The scene below is the Unity scene: a chain, a target, and a frame loop that calls
# **your** `ccd_step_2d` once per frame. Point at it, or click it, then move the target with the arrow keys,
# drag the target itself, or drag the sliders. Things to try:
#
# - a target within reach, then one out of reach: what does the chain do?
# - a target very close to the root;
# - **Pause**, move the target, then press **Step** to advance one frame at a time (one call
#   of your step, one sweep): how many frames does CCD need?

# %%
scene = ChainScene2D(ccd_step_2d, lengths=[1.0, 0.8, 0.6, 0.4], target=(1.2, 1.0))
scene

# %% [markdown]
# ## What we saw
#
# - CCD turns one joint at a time, from the effector's parent down to the root, each time
#   aiming the effector at the target.
# - Each rotation is a small problem with an exact answer: a signed angle $\alpha$.
# - One sweep per frame, forever: no stop condition needed, and the chain follows a moving
#   target.
#
# Next, **04 · CCD in 3D**: the same algorithm, with one rotation about an axis per joint.
