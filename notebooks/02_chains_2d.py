# %% [markdown]
# # 2 · Kinematic chains in 2D
#
# *Practical session, §1.2 — kinematics in two dimensions.*
#
# Our watch has one hand; an arm has a shoulder, an elbow, a wrist. We now chain several
# bars, write their forward kinematics, and see why the inverse problem gets hard.

# %%
import numpy as np

from ccd import check, use_language
from ccd.figures import figure_3, figure_4, figure_5, figure_6
from ccd.scenes import TeachPanel

use_language("en")  # the language of the checks, scenes and figures

# %% [markdown]
# ## What a kinematic chain is
#
# In this course, a **kinematic chain** *(chaîne cinématique)* is a set of $n$ **rigid
# bars** *(barres rigides)* $c_i$, $i = 0, 1, \dots, n - 1$, held together two by two at
# their ends by **joints** *(articulations)* $q_i$:
#
# - the joint $q_j$, $j = 1, \dots, n - 1$, connects the bars $c_{j-1}$ and $c_j$;
# - the joint $q_0$ connects the first bar to the world around it: it is the **root**
#   *(racine)*: it can turn, but it stays in place;
# - the last bar is connected at one end only; its free end is the **effector**
#   *(effecteur)* $e$.
#
# We write $l_i$ for the length of the bar $c_i$, $p_i$ for the position of the joint $q_i$
# (a point of the plane) and $p_e$ for the position of the effector.
#
# The minute hand of the watch is a chain of a single bar: its root is the centre of the
# watch and its effector the tip of the hand (Figure 3).

# %%
figure_3()

# %% [markdown]
# Each joint $q_i$ turns by an angle $\theta_i$. $\theta_0$ is measured from $\vec{Ox}$; each
# following $\theta_i$ is **relative**: it is measured from the direction of the bar before,
# $c_{i-1}$. When $\theta_1 = 0$ the bar $c_1$ continues $c_0$ in a straight line. Figure 4
# shows a chain of four bars.

# %%
figure_4()

# %% [markdown]
# ## Forward kinematics of a chain
#
# Forward kinematics finds the position of the effector from the angles:
#
# $$f\begin{pmatrix}\theta_0 \\ \vdots \\ \theta_{n-1}\end{pmatrix} =
# \begin{pmatrix} x_e \\ y_e \end{pmatrix}.$$
#
# Because the angles are relative, the direction of the bar $c_i$ is the **sum** of the
# angles up to it, $\varphi_i = \theta_0 + \theta_1 + \dots + \theta_i$. Starting from the
# root $p_0 = (0, 0)$, each bar $c_i$, of length $l_i$, adds its own clock hand:
#
# $$p_{i+1} = p_i + l_i \begin{pmatrix} \cos\varphi_i \\ \sin\varphi_i \end{pmatrix}.$$
#
# The last point, $p_n$, is the effector: $p_e = p_n$.
#
# ### Exercise 2.1 — `forward_kinematics_2d(lengths, thetas)`
#
# Write `forward_kinematics_2d(lengths, thetas)`: given the $n$ bar lengths $l_i$ and the
# $n$ relative angles $\theta_i$, it returns all $n + 1$ points $p_0, p_1, \dots, p_{n-1}, p_e$
# (the joints $q_0 \dots q_{n-1}$, then the effector $e$) as a numpy array of shape
# `(n + 1, 2)`, the root first, at the origin. `np.cumsum` computes running sums.

# %%
def forward_kinematics_2d(lengths, thetas):
    """Points q_0 ... q_{n-1}, e of a chain with the given bar lengths and relative angles."""
    ### BEGIN SOLUTION
    directions = np.cumsum(np.asarray(thetas, dtype=float))
    steps = np.asarray(lengths, dtype=float)[:, None] * np.column_stack(
        [np.cos(directions), np.sin(directions)])
    return np.vstack([np.zeros(2), np.cumsum(steps, axis=0)])
    ### END SOLUTION


# %%
report = check(forward_kinematics_2d, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, forward_kinematics_2d)
### END HIDDEN TESTS

# %% [markdown]
# ### Teach the chain
#
# Robot programmers "teach" a robot by turning its joints one by one. Below, one slider
# per joint angle $\theta_i$; the chain is drawn from the points **your**
# `forward_kinematics_2d` returns. Turn $\theta_0$: the whole chain turns. Turn $\theta_3$:
# only the last bar moves. That is what "relative angles" means.

# %%
TeachPanel(forward_kinematics_2d, lengths=[1.0, 0.8, 0.6, 0.4])

# %% [markdown]
# ## Inverse kinematics of a chain
#
# The inverse problem looks for angles that put the effector at a chosen point:
#
# $$f^{-1}\begin{pmatrix} x_e \\ y_e \end{pmatrix} =
# \begin{pmatrix}\theta_0 \\ \vdots \\ \theta_{n-1}\end{pmatrix}.$$
#
# For the clock hand we had a formula. The trouble is that, in complex cases, $f$ is not a
# bijection *(bijective)*, in two ways.
#
# **$f$ is not onto** *(pas surjective)*: $f^{-1}$ is not necessarily defined everywhere.
# A point farther from the root than the sum of the lengths is out of reach. And when one
# bar is longer than all the others together, the points too close to the root are out of
# reach too: the reachable **workspace** is then a ring, with a hole in the middle. In
# Figure 5, the target $t$ cannot be reached by the effector $e$.

# %%
figure_5()

# %% [markdown]
# Here the first bar is longer than the two others together, and the target $t$ is close
# to the root: it is in the hole of the ring. The closest $e$ gets is the folded pose
# below.

# %%
figure_5(lengths=(1.6, 0.5, 0.4), target=(-0.45, 0.25))

# %% [markdown]
# **$f$ is not one-to-one** *(pas injective)*: several combinations of angles can put the
# effector at the same point. In Figure 6, drawn with **your** `forward_kinematics_2d`,
# an "elbow up" and an "elbow down" pose of the same chain reach the same point.

# %%
figure_6(forward_kinematics_2d)

# %% [markdown]
# ### Exercise 2.2 — the workspace (a written answer)
#
# A chain has bars of lengths 3, 1 and 0.5, its root at the origin. What are the smallest
# and the largest distance from the root that its effector can reach? Is the point
# $(1, 0)$ reachable? And the point $(3, 3)$? Explain how you found them.

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# The largest distance is the chain stretched out: 3 + 1 + 0.5 = **4.5**. The bar of
# length 3 is longer than the two others together (1 + 0.5 = 1.5): even folding them back
# completely along it, the effector stays at least 3 − 1.5 = **1.5** from the root. The
# workspace is the ring $1.5 \le \|\overrightarrow{p_0 p_e}\| \le 4.5$: $(1, 0)$, at
# distance 1, is **not reachable** (it is in the hole), and $(3, 3)$, at distance
# $3\sqrt 2 \approx 4.24$, **is reachable**.
# ### END SOLUTION

# %% [markdown]
# ## What we saw
#
# - A chain is $n$ bars $c_i$, $n$ joints $q_0 \dots q_{n-1}$ (the root $q_0$ first) and an
#   effector $e$.
# - Forward kinematics adds up the relative angles along the chain: easy.
# - Inverse kinematics may have no solution (out of the workspace) or many (elbow up,
#   elbow down). When a chain gets complex, writing $f^{-1}$ as a formula becomes hard, or
#   impossible.
#
# That is why numerical methods were invented to compute $f^{-1}$, like the one of the next
# notebook: **03 · CCD in 2D**.
