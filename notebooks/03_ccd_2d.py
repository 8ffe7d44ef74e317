# %% [markdown]
# # 3 · CCD in 2D
#
# *Practical session, §2 and questions 1 to 5.*
#
# **CCD** (*Cyclic Coordinate Descent*) solves inverse kinematics one joint at a time.
# It is simple and fast, which is why video games use it so much. (It has its faults: near
# the target it can jitter, and it tends to bend the joints close to the effector much more
# than those near the root.) You will write it in two functions, then watch it chase a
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
# Figure 9 shows CCD on a chain of three bars: each panel is one rotation, and 6 rotations
# (two sweeps) bring the effector onto the target.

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
# ### Exercise 3.1 — what the step receives *(session, question 1)*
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
# is the vector $\overrightarrow{q_i p_e}$. Run the cell below and read what it prints:
# which point moved, and where to?

# %%
chain = Chain.straight([1.0, 1.0, 1.0])
print("n =", chain.n_joints, " p_1 =", chain.joint(1), " p_e =", chain.effector)
chain.rotate_around(1, np.pi / 2)
print("after turning q_1 by π/2: p_e =", np.round(chain.effector, 3))

# %% [markdown]
# ## The signed angle
#
# Step 1 of the algorithm needs the angle that turns the vector $\vec a$ onto the direction
# of the vector $\vec b$. It must be **signed**: positive when the turn is counter-clockwise,
# negative when it is clockwise, in $]-\pi, \pi]$. The angle between the two vectors,
# $\operatorname{acos}\left(\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}\right)$, is not
# enough: it is always positive, and cannot tell a left turn from a right turn.
#
# Two numbers tell all: the dot product $\vec a \cdot \vec b = a_x b_x + a_y b_y$ (it is
# $\|\vec a\|\,\|\vec b\| \cos\alpha$) and the 2D cross product *(produit vectoriel)*
# $\vec a \wedge \vec b = a_x b_y - a_y b_x$ (it is $\|\vec a\|\,\|\vec b\| \sin\alpha$). From
# the cosine and the sine, `np.arctan2(sin, cos)` gives the angle, in $[-\pi, \pi]$. For
# opposite vectors, turning by $-\pi$ or by $\pi$ is the same: the course returns $\pi$
# (the check accepts both). When
# $\vec a$ or $\vec b$ is the zero vector (shorter than $10^{-9}$), there is no direction:
# return 0 (no rotation).
#
# ### Exercise 3.2 — `compute_angle_2d(a, b)` *(session, question 2)*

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
assert report.passed, report.headline
### END HIDDEN TESTS

# %% [markdown]
# ## A recursive step, once per frame
#
# In Unity, the method `Update()` of the script `CCD2d.cs` is called once per frame, and
# calls `CCDStep2D`. The step is **recursive**: after turning the joint it was given, it
# calls itself with the *parent* of that joint in the hierarchy, and so on. In the script,
# `gameObject` is the object of the scene the script is attached to. Here the live scene
# plays the role of `Update()`: at every frame it calls
#
# ```python
# ccd_step_2d(chain, target, chain.n_joints - 1)
# ```
#
# ### Exercise 3.3 — `gameObject` *(session, question 3; a written answer)*
#
# Look at the hierarchy of the scene above and at the algorithm. To which object of the
# scene must the script `CCD2d.cs` be attached, that is, what does `gameObject` represent?
# Why? What plays its role here, in the call above?

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# `gameObject` is the **effector** $e$, the last sphere of the hierarchy: the script is
# attached to it, the step starts from its parent $q_{n-1}$, the joint closest to the
# effector, and climbs the hierarchy of parents up to the root. Here there are no game
# objects: the effector is `chain.effector`, and the call
# `ccd_step_2d(chain, target, chain.n_joints - 1)` starts at the index of its parent,
# $q_{n-1}$.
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
assert report.passed, report.headline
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
# not test it: it sweeps once, from $q_{n-1}$ to $q_0$, and returns.
#
# ### Exercise 3.5 — no stop condition *(session, question 4; a written answer)*
#
# Why is dropping this stop condition not dangerous here?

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
# **your** `ccd_step_2d` once per frame. Click it, then move the target with the arrow keys,
# or drag the sliders. Things to try:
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
