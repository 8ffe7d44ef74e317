# %% [markdown]
# # 3 · CCD in 2D
#
# *Practical session, §2 and questions 1 to 5.*
#
# **CCD** (*Cyclic Coordinate Descent*) solves inverse kinematics one joint at a time.
# It is simple, fast and stable, which is why video games use it so much. You will write
# it in two functions, then watch it chase a target you move with the keyboard.

# %%
import numpy as np

from ccd import Chain, check
from ccd.figures import FIGURE_9_POINTS, FIGURE_9_TARGET, figure_9
from ccd.replay import replay_figure_9, replay_step
from ccd.scenes import ChainScene2D

# %% [markdown]
# ## The algorithm
#
# Notation:
#
# - p_i is the position of the joint q_i;
# - p_e is the position of the effector e;
# - p_t is the position of the **target** *(cible)* t to reach.
#
# We start with the joint closest to the effector, q_i = $q_{n-1}$.
#
# 1. Compute the angle α between the vectors q_i p_e (from the joint to the effector) and
#    q_i p_t (from the joint to the target).
# 2. Turn the chain about p_i by α, so that q_i p_e points toward the target. (The bars
#    before q_i do not move; the bars after it turn as one block.)
# 3. If the distance |p_e p_t| from the effector to the target is smaller than a number
#    ε, stop: the target is reached.
# 4. Otherwise, if i > 0, do it again with the joint $q_{i-1}$; if i = 0, we have reached
#    the root: start again from $q_{n-1}$.
#
# ⚠ The session writes "if i > 1, repeat with $q_{i-1}$; otherwise we have reached the
# root". Taken to the letter, that would never turn the root q_0, and a chain whose root
# never turns cannot reach a target on the other side of it. The root q_0 turns too: the
# sweep goes $q_{n-1}$, $q_{n-2}$, …, q_1, q_0.
#
# Figure 9 shows CCD on a chain of three bars: each panel is one rotation, and 6 rotations
# (two sweeps) bring the effector onto the target.

# %%
figure_9()

# %% [markdown]
# Step through the same example one rotation at a time: for each, the joint q_i that
# turns, the vectors q_i p_e and q_i p_t, the angle α, and the distance |p_e p_t| after.

# %%
replay_figure_9()

# %% [markdown]
# ## Question 1 — what the step receives
#
# In Unity, the script `CCD2d.cs` received the scene's objects. Here, your step receives:
#
# | parameter | what it is | what you can use |
# |---|---|---|
# | `chain` | the chain (a `ccd.Chain`) | `chain.n_joints` (n), `chain.joint(i)` (p_i), `chain.effector` (p_e), `chain.rotate_around(i, angle)` |
# | `target` | p_t, a numpy array `[x, y]` | |
# | `joint` | the index i of the joint to turn now | |
#
# `chain.rotate_around(i, angle)` turns everything after q_i ($q_{i+1}$, …, e) about p_i by
# `angle` radians, counter-clockwise, as Unity's `Transform.RotateAround` turns the
# children of a joint. Positions are numpy arrays, so `chain.effector - chain.joint(i)`
# is the vector q_i p_e. Try it:

# %%
chain = Chain.straight([1.0, 1.0, 1.0])
print("n =", chain.n_joints, " p_1 =", chain.joint(1), " p_e =", chain.effector)
chain.rotate_around(1, np.pi / 2)
print("after turning q_1 by π/2: p_e =", np.round(chain.effector, 3))

# %% [markdown]
# ## Question 2 — the signed angle, `compute_angle_2d(a, b)`
#
# Step 1 of the algorithm needs the angle that turns the vector a onto the direction of the
# vector b. It must be **signed**: positive when the turn is counter-clockwise, negative
# when it is clockwise, in (−π, π]. The angle between the two vectors, acos(a·b / |a||b|),
# is not enough: it is always positive, and cannot tell a left turn from a right turn.
#
# Two numbers tell all: the dot product a·b = a_x b_x + a_y b_y (it is |a||b| cos α) and
# the 2D cross product *(produit vectoriel)* a ∧ b = a_x b_y − a_y b_x (it is |a||b| sin α). From the cosine and
# the sine, `np.arctan2(sin, cos)` gives the angle in (−π, π]. When a or b is the zero
# vector there is no direction: return 0 (no rotation).
#
# ### Exercise 4 — `compute_angle_2d(a, b)`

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
# ## Question 3 — a recursive step, once per frame
#
# In Unity, `Update()` is called once per frame, and calls `CCDStep2D`. The step is
# **recursive**: after turning the joint it was given, it calls itself with the parent of
# that joint, and so on down to the root. Here the live scene plays the role of
# `Update()`: at every frame it calls
#
# ```python
# ccd_step_2d(chain, target, chain.n_joints - 1)
# ```
#
# **Question.** In Unity, the script was attached to a `gameObject`, and the first joint
# the step turns is that object's parent. Which object of the chain is `gameObject`? What
# plays its role here?

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# `gameObject` is the **effector** e, the last sphere of the hierarchy: the script is
# attached to it, the step starts from its parent $q_{n-1}$, the joint closest to the
# effector, and climbs the hierarchy of parents up to the root. Here there are no game
# objects: the effector is `chain.effector`, and the call
# `ccd_step_2d(chain, target, chain.n_joints - 1)` starts at the index of its parent,
# $q_{n-1}$.
# ### END SOLUTION

# %% [markdown]
# ## Question 4 — `ccd_step_2d(chain, target, joint)`
#
# Write the step: about the joint `joint`,
#
# 1. compute the signed angle α from q_i p_e to q_i p_t with your `compute_angle_2d`;
# 2. turn the chain by α about q_i with `chain.rotate_around`;
# 3. if this joint is not the root, call `ccd_step_2d` again with `joint - 1`.
#
# The function returns nothing: it moves the chain. (A loop from `joint` down to 0 is fine
# too; the check accepts both.)
#
# ### Exercise 5 — `ccd_step_2d(chain, target, joint)`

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
# ## The stop condition ε
#
# The algorithm stops when |p_e p_t| < ε, but your step does not test it: it sweeps once,
# from $q_{n-1}$ to q_0, and returns.
#
# **Question.** Why is dropping this stop condition not dangerous here?

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# Because the step never loops until the target is reached: each call makes exactly one
# sweep, n rotations, and the recursion ends at the root. The "start again" of the
# algorithm is the next frame, so the program can never get stuck, even when the target is
# out of reach (a loop waiting for |p_e p_t| < ε would then never end). And when the
# target is reached, every angle α is (almost) 0: the rotations change nothing, so going on
# costs a few operations per frame and cannot make things worse — each rotation only
# brings the effector closer to the target, or leaves it where it is. Going on is even
# what we want: when the target moves, the chain follows at once.
# ### END SOLUTION

# %% [markdown]
# ## Question 5 — the live scene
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
# - Each rotation is a small problem with an exact answer: a signed angle.
# - One sweep per frame, forever: no stop condition needed, and the chain follows a moving
#   target.
#
# Next, **04 · CCD in 3D**: the same algorithm, with one rotation about an axis per joint.
