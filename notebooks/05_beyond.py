# %% [markdown]
# # 5 · Beyond the session
#
# *After the practical session: how well CCD works, joint limits, and its rivals.*
#
# **This notebook is optional.** The practical session ends with notebook 04; this one goes
# beyond it, for after the session, if you want to go further. Nothing in notebooks 00 to 04
# needs it.
#
# The practical session stops once your CCD chases the target in 3D. Game engines and
# robotics courses go further: they ask **how fast** CCD converges, **where**
# it gets stuck, how to give the joints **limits** *(butées articulaires)* as real elbows
# have, and how CCD compares with other solvers. In this notebook your own `ccd_step_2d`
# answers these questions, and races two rivals live.

# %%
import numpy as np

from ccd import Chain, check, use_language
from ccd.beyond import agreement, student_sweeps
from ccd.figures_beyond import (
    convergence_figure,
    distance_map_figure,
    limits_figure,
    rivals_figure,
    shapes_figure,
    sweep_order_figure,
    two_bar_figure,
)
from ccd.scenes.limits import LimitsScene2D
from ccd.scenes.race import RaceScene2D
from ccd.solvers import two_bar_solutions
from ccd.student import functions_from

use_language("en")  # the language of the checks, scenes and figures

# %% [markdown]
# ## Your CCD, from notebook 03
#
# The cell below takes **your** `compute_angle_2d` and `ccd_step_2d` from the file
# `03_ccd_2d.ipynb`, as you last **saved** it (save notebook 03 first). If the figures below
# say that a function is not written yet (or fails its check), fix it in notebook 03, save
# that notebook, and run this cell and the ones after it again.

# %%
mine = functions_from("03_ccd_2d.ipynb", "compute_angle_2d", "ccd_step_2d")
compute_angle_2d, ccd_step_2d = mine["compute_angle_2d"], mine["ccd_step_2d"]

# %% [markdown]
# ## How fast CCD converges
#
# One call of your step is one **sweep**: $q_{n-1}, \dots, q_1, q_0$ turn once each.
# The figure runs 25 sweeps of your `ccd_step_2d` from the straight chain of notebook 03, for
# three targets, and draws the distance $\|\overrightarrow{p_e p_t}\|$ after each sweep. The scale of the
# distances is **logarithmic**: each step down of the grid divides the distance by 100.

# %%
convergence_figure(ccd_step_2d)

# %% [markdown]
# ### Exercise 5.1 — how fast CCD converges (a written answer)
#
# What do the three curves show? How does the distance fall for the reachable
# target, for the one near the edge of the workspace, and for the one out of reach?

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# - **Reachable**: on the log scale the curve is almost a straight line: each sweep divides
#   the distance by about the same factor (here 15 to 18, after the first sweep), until,
#   after about a dozen sweeps, it reaches the size of the computer's rounding errors and
#   levels off.
#   3 sweeps bring $e$ within $\varepsilon = 0.01$ of $t$.
# - **Near the edge**: the first sweeps gain a lot, then the curve flattens: to reach a
#   point near the edge the chain must be almost straight, and CCD straightens it only a
#   little at each sweep (each joint sees a small angle $\alpha$). After 25 sweeps, 0.057 is
#   still left: CCD is slow near the edge of the workspace.
# - **Out of reach**: the distance falls toward $\|\overrightarrow{q_0 t}\| - \sum l_i = 0.554$
#   (the dotted line), the distance left when the chain points straight at $t$, and gets
#   there slowly (0.557 after 25 sweeps). CCD still never makes it worse, and as the step
#   never waits for $\|\overrightarrow{p_e p_t}\| < \varepsilon$, nothing loops forever.
# ### END SOLUTION

# %% [markdown]
# ### The order of a sweep
#
# The session turns the joints from the effector to the root: $q_{n-1}$ first, $q_0$ last.
# What if a sweep went the other way, root first? The figure compares the two orders on
# the same three targets (solid: the session's order; dashed: root first), computed by the
# package's CCD.

# %%
sweep_order_figure()

# %% [markdown]
# From the straight start, root first does all its work on the first sweep: $q_0$ aims the
# straight chain at $t$, and the joints after it fold it flat onto that line. There every
# joint sees $e$ and $t$ in the same direction, so every angle $\alpha$ is zero and nothing moves
# any more: the reachable target stays 0.038 away for good, the one near the edge 0.061
# away (the straight chain aimed at $t$ is that much too long). It is the stall of the map
# below, on another line. (The package's CCD counts nearly collinear vectors as collinear,
# so it never leaves that fold; a step without that rule can be pushed off it by rounding
# errors, after many sweeps.) The session's order gains less on the first sweep but keeps
# going, and reaches the reachable target. Out of reach, root first is better: its first
# sweep points the chain straight at $t$ (0.554, the best there is), where the session's
# order is still 0.557 after 25 sweeps; near the edge, the session's order is only a
# little better after 25 sweeps (0.057 against 0.061). No order wins everywhere.

# %% [markdown]
# ## Where CCD converges: a map
#
# Which targets does CCD reach, and how fast? To see it, we run CCD for **every** point of
# a grid of the plane (161 × 161 targets) and colour each point by the distance
# $\|\overrightarrow{p_e p_t}\|$ left after $k$ sweeps, from the straight chain: dark means reached. That is 25,921 runs of
# CCD: the package's **batch solver** does them all at once, with numpy, vectorised over
# the targets. The dashed circles are Figure 5's workspace. This chain has a long first bar
# (1.2, then 0.6 and 0.3), so its workspace has a hole around the root.

# %%
distance_map_figure()

# %% [markdown]
# The batch solver must do what your step does, up to the computer's rounding errors. The
# cell below runs your `ccd_step_2d` and the batch solver, 10 sweeps each, on 20 random
# targets, and gives the largest distance between the two effectors: a tiny number means
# they agree.

# %%
sample = np.random.default_rng(2005).uniform(-3.0, 3.0, size=(20, 2))
found = agreement(ccd_step_2d, (1.0, 0.8, 0.6, 0.4), sample, sweeps=10)
print(found.problem or f"largest gap between your step and the batch solver: "
      f"{found.largest_gap:.1e}")

# %% [markdown]
# ### Exercise 5.2 — where CCD converges (a written answer)
#
# On the map, find the hole, the slow edge, and the places where CCD stalls.
# Why does CCD stall on the line of $\vec{Ox}$ behind the root?

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# - **The hole**: around the root, within $\|\overrightarrow{q_0 t}\| < 1.2 - 0.6 - 0.3 = 0.3$, the map stays
#   light: no pose reaches there (Figure 5); CCD gets the effector as close as it can.
# - **The slow edge**: just inside the outer circle the colour is lighter after 3 sweeps and
#   still not dark everywhere after 30: near the edge the chain must be almost straight,
#   which CCD does slowly (the curve "near the edge" above).
# - **Stalls**: the line of $\vec{Ox}$ behind the root stays light. The chain starts straight along
#   $\vec{Ox}$: for a target on that line, every $\overrightarrow{q_i p_e}$ and
#   $\overrightarrow{q_i p_t}$ lie on the same line, so every angle $\alpha$ is 0 or $\pi$; the chain folds back onto the line and stays on it, a pose that CCD
#   never leaves (a fixed point). A target a hair off the line, or a chain that starts bent,
#   sets it free: the thin crescents of slow convergence beside the line are the folded
#   chains that take many sweeps to unfold.
# ### END SOLUTION

# %% [markdown]
# ## Joint limits
#
# A real elbow does not turn all the way round: each joint $q_i$ has limits, and its relative
# angle $\theta_i$ (`chain.thetas[i]`, from the direction of bar $c_{i-1}$, $\vec{Ox}$ for the
# root) must stay in $[\text{lower}_i, \text{upper}_i]$. Game engines give CCD such limits. The
# simplest rule, the one of this exercise: at each joint, the rotation $\alpha$ is **cut**, so
# that the joint turns toward $t$ as in `ccd_step_2d` but stops at the limit it meets on the
# way, and $\theta_i$ stays within its limits. The limits are angles in radians,
# $-\pi < \text{lower}_i \le \text{upper}_i < \pi$, and the chain starts within them.
#
# ### Exercise 5.3 — `ccd_step_2d_limited(chain, target, joint, lower, upper)`
#
# Write the sweep of your `ccd_step_2d` (recursive or a loop, from `joint` down to $q_0$),
# except that each rotation is cut as above. `lower` and `upper` are numpy arrays of $n$
# angles. Use your `compute_angle_2d` for $\alpha$. The function returns nothing: it moves the chain.
#
# <details><summary>Hint 1: a question</summary>
#
# Before the turn, the joint's angle is $\theta_i$ (`chain.thetas[joint]`). If the joint
# turned by $\alpha$, what would its angle become? When that angle is above
# $\text{upper}_i$, where must the joint stop, and by how much has it then turned?
#
# </details>
#
# <details><summary>Hint 2: the idea</summary>
#
# Work on the joint's angle, not on $\alpha$: find the angle $\theta_i'$ the joint ends at
# (the angle it would reach, brought back within its limits), then turn the joint by the
# difference $\theta_i' - \theta_i$, never by $\alpha$ itself.
#
# </details>
#
# <details><summary>Hint 3: the formula</summary>
#
# $$\theta_i' = \operatorname{clip}(\theta_i + \alpha,\ \text{lower}_i,\ \text{upper}_i),
# \qquad \text{rotation applied} = \theta_i' - \theta_i,$$
#
# where `np.clip(x, a, b)` is $x$ brought back into $[a, b]$ (`a` if $x < a$, `b` if $x > b$).
#
# </details>

# %%
def ccd_step_2d_limited(chain, target, joint, lower, upper):
    """One CCD sweep from q_joint down to q_0, each theta_i kept in [lower[i], upper[i]]."""
    ### BEGIN SOLUTION
    pivot = chain.joint(joint)
    alpha = compute_angle_2d(chain.effector - pivot, np.asarray(target) - pivot)
    theta = chain.thetas[joint]
    # The simplest rule. A better one, which the check accepts too, ends nearest the target:
    # theta + cut = ccd.beyond.nearest_within(theta + alpha, lower[joint], upper[joint]).
    cut = float(np.clip(theta + alpha, lower[joint], upper[joint]) - theta)
    chain.rotate_around(joint, cut)
    if joint > 0:
        ccd_step_2d_limited(chain, target, joint - 1, lower, upper)
    ### END SOLUTION


# %%
report = check(ccd_step_2d_limited, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, ccd_step_2d_limited)
### END HIDDEN TESTS

# %% [markdown]
# Your limited step on the chain of notebook 03, every joint within ±60° ($\pm\pi/3$), for a
# target below and behind the root — a target the chain reaches without limits. The
# orange sectors are the limits of each joint; the dashed curve is your `ccd_step_2d`.

# %%
limits_figure(ccd_step_2d_limited, free_step=ccd_step_2d)

# %% [markdown]
# ### What the simplest rule misses
#
# The joint turns the short way, by $\alpha$, and stops at the first limit it meets. Turning
# the other way round can end nearer. One bar, $\theta = 0$, $\alpha = −3.0$ (the target
# almost behind it), limits $[−0.1, 3.0]$: the simplest rule stops at $−0.1$, 1.99 away
# from $t$, while turning the other way round to the limit 3.0 ends 0.28 away. A better
# rule chooses, among the angles the limits allow, the one that ends nearest the target:
# the direction of $\theta_i + \alpha$ itself when the limits allow it (up to a whole turn),
# else the limit nearer to it around the circle. The check accepts both rules.

# %% [markdown]
# And live: the scene calls your `ccd_step_2d_limited` once per frame, with the limits
# drawn as arcs at the joints. Move the target with the arrow keys (point at the scene first, or click it)
# or the sliders; bring it behind the root, then close to it.

# %%
limits_scene = LimitsScene2D(ccd_step_2d_limited, lengths=[1.0, 0.8, 0.6, 0.4],
                             lower=[-np.pi / 3] * 4, upper=[np.pi / 3] * 4, target=(1.2, 1.0))
limits_scene

# %% [markdown]
# ### Exercise 5.4 — what the limits break (a written answer)
#
# What do the limits break? Find a target the chain could reach without
# limits that it no longer reaches, and say why CCD stalls there.

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# The limits shrink the workspace: a target behind the root or close to it needs bends
# sharper than ±60° (the figure: the chain curls up to its limits and stops 0.92 away
# from $t$, where `ccd_step_2d` reached it). They also break CCD's greed: each joint still
# turns as far as it may toward $t$, so $\|\overrightarrow{p_e p_t}\|$ never grows, but once the joints near the
# effector sit at their limits they cannot help any more, and the pose CCD drifts into can
# be a dead end — a pose with the joints bent the other way round would reach $t$, but CCD
# never goes through a worse pose to find it. The curve flattens: CCD **stalls** at a
# distance that no number of sweeps reduces.
# ### END SOLUTION

# %% [markdown]
# ## The rivals: FABRIK and damped least squares
#
# CCD is not the only solver. Two others are common:
#
# - **FABRIK** (*Forward And Backward Reaching Inverse Kinematics*, Aristidou and Lasenby,
#   2011) works on the points, not on angles: one iteration puts $e$ on $t$ and walks back
#   to the root, placing each joint on the line to the next at its bar's length, then puts
#   $q_0$ back on the root and walks out again.
# - **Damped least squares** (a *Jacobian* method) turns all the joints at once, each by a
#   small angle: the small changes $\Delta\theta$ that move $e$ best toward $t$, computed with
#   the matrix $J$ of how $e$ moves when each $\theta_i$ changes, and a damping $\lambda$ that
#   keeps the steps moderate.
#
# The figure runs your CCD, FABRIK and damped least squares on the three targets of the
# start, one iteration each at a time.

# %%
rivals_figure(ccd_step_2d)

# %% [markdown]
# The same target, from the same straight chain of six bars: the pose each solver leaves.

# %%
shapes_figure(ccd_step_2d)

# %% [markdown]
# ### The race, live
#
# Three chains, three colours: **your** CCD (blue), FABRIK (orange) and damped least squares
# (purple) chase **the same** target, one iteration each per frame. The same keys and
# sliders as in notebook 03 move the target; the panel says, for each solver, the distance
# $\|\overrightarrow{p_e p_t}\|$ and how many frames it took to reach the target since it last
# moved.

# %%
race = RaceScene2D(ccd_step_2d, lengths=[1.0, 0.8, 0.6, 0.4], target=(1.2, 1.0))
race

# %% [markdown]
# ### Exercise 5.5 — the shapes of the chain (a written answer)
#
# What does each solver do to the shape of the chain?

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# - **CCD** folds the end of the chain: the last joint turns first and the most, so the
#   bends pile up near the effector — here its last two joints fold the chain almost back
#   on itself (179° and 171°) — and the root turns too (27° here): each rotation only asks
#   which angle of one joint brings the effector closest, never what shape that leaves.
# - **FABRIK** moves the points, not the angles: here it turns the first bar by only 0.4°
#   and puts the bend in the middle of the chain (4° to 58°), with no fold; the pose looks
#   natural. It also needs the fewest iterations here to come within $\varepsilon = 0.01$
#   of $t$ (2, against 3 for CCD), and it keeps the bars' lengths exactly.
# - **Damped least squares** moves all the joints at once, smoothly, by small angles: no
#   fold, the most even pose (bends of 20° to 43°, the largest in the middle); but here it
#   needs the most iterations (8: each step is small, by the damping $\lambda$ and the clamp
#   of the error) and more work per step (the Jacobian and a small linear system). It is
#   not the slowest everywhere: near the edge, where CCD slows down, it ends below CCD and
#   FABRIK after 25 iterations in the rivals figure (0.0018, against 0.057 for CCD and
#   0.003 for FABRIK).
# ### END SOLUTION

# %% [markdown]
# ## Ground truth: the two-bar chain, exactly
#
# For a chain of **two** bars there is no need to iterate: the law of cosines gives the
# answer. A target at distance $d$ from the root is reached when
# $d^2 = l_0^2 + l_1^2 + 2\,l_0 l_1 \cos\theta_1$, so
# $\theta_1 = \pm\operatorname{acos}\left(\frac{d^2 - l_0^2 - l_1^2}{2\,l_0 l_1}\right)$: the two
# signs are the two poses of **Figure 6**, elbow up and elbow down, that reach the same point.
# Which one does your CCD find, from the straight chain?

# %%
poses = two_bar_solutions([1.0, 1.0], [1.0, 1.0])
print("elbow up:  ", np.round(np.degrees(poses.elbow_up), 3), "degrees")
print("elbow down:", np.round(np.degrees(poses.elbow_down), 3), "degrees")
run = student_sweeps(ccd_step_2d, [1.0, 1.0], [1.0, 1.0], 30)
print(run.problem or f"your CCD: {np.round(np.degrees(Chain.from_points(run.points).thetas), 3)}"
      " degrees")
two_bar_figure(ccd_step_2d)

# %% [markdown]
# From the straight chain, CCD finds one of the two exact poses (here elbow down,
# $\theta = (0°, 90°)$). Which one depends on where the chain starts, and CCD may change
# family on the way: with $l = (1, 1)$, starting at $\theta = (0°, 20°)$ (bent as elbow down
# is, $\theta_1 > 0$) with the target $(1, −1)$, 30 sweeps end at $\theta = (0°, −90°)$, which
# is elbow up: the elbow has changed side. A turn of CCD asks only where the effector goes,
# not which side the elbow is on.
#
# ## What we saw
#
# - CCD divides the distance by about the same factor at each sweep for a reachable
#   target, slows down near the edge, and creeps toward the best it can do out of reach.
# - A map of many runs, computed at once, shows where it converges and where it stalls.
# - The order of a sweep matters: root first folds the chain onto a line it never leaves.
# - The simplest joint limits are one `np.clip` per joint (a better rule turns the other
#   way round when that ends nearer), and they make CCD stall on targets it reached before.
# - FABRIK and damped least squares reach the same targets with other shapes of the chain,
#   and none of the three is the fastest everywhere.
