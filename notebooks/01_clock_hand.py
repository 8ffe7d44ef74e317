# %% [markdown]
# # 1 · The clock hand
#
# *Practical session, §1.1 — an introductory example: setting the time.*
#
# Before chains of many bars, one bar: the minute hand of a watch. With it we meet the two
# problems of the course.
#
# - **Forward kinematics** *(cinématique directe)*: from an angle $\theta$, where is the tip
#   of the hand?
# - **Inverse kinematics** *(cinématique inverse)*: the tip must be at a given point; which
#   angle $\theta$ puts it there?
#
# You will write `clock_forward` and `clock_inverse`, check them, then drive a live watch
# with them.

# %%
import numpy as np

from ccd import check, try_it, use_language
from ccd.figures import figure_1, figure_2
from ccd.scenes import WatchScene

use_language("en")  # the language of the checks, scenes and figures

# %% [markdown]
# ## The watch and its frame
#
# Figure 1 shows a watch reading 2:15 (left), then the same watch with a Cartesian frame
# *(repère cartésien)* $(\vec{Ox}, \vec{Oy})$ whose origin $O$ is the centre of the watch
# (right). The unit of length is the length of the minute hand: the hand has length 1.
#
# We call the free end of the hand the **effector** *(effecteur)*. When the hand turns,
# the effector moves along the unit circle of the frame: the hand turns by an angle
# $\theta$ about a third axis, $\vec{Oz} = \vec{Ox} \wedge \vec{Oy}$, which comes out of the
# screen at $O$.

# %%
figure_1()

# %% [markdown]
# ## Forward kinematics
#
# The angle $\theta$ is measured from $\vec{Ox}$, counter-clockwise, in **radians**. The
# effector is at
#
# $$f(\theta) = \begin{pmatrix} \cos\theta \\ \sin\theta \end{pmatrix},
# \qquad \theta \in [-2\pi, 2\pi).$$
#
# At $\theta = 0$ the hand points along $\vec{Ox}$, to the 3 of the dial: the watch reads
# 2:15. Turning the other way, $\theta = -\pi/2$ puts the effector at $(0, -1)$: the watch
# reads 2:30 (Figure 2).

# %%
figure_2()

# %% [markdown]
# ### Exercise 1.1 — `clock_forward(theta)`
#
# Write `clock_forward(theta)`: it returns the position of the effector, $f(\theta)$, as a
# numpy array of two numbers `[x, y]`. `np.cos`, `np.sin` and `np.array` are all you need.

# %%
def clock_forward(theta):
    """Position (x, y) of the tip of a minute hand of length 1 at angle theta (radians)."""
    ### BEGIN SOLUTION
    return np.array([np.cos(theta), np.sin(theta)])
    ### END SOLUTION


# %%
report = check(clock_forward, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, clock_forward)
### END HIDDEN TESTS

# %% [markdown]
# ### The live watch
#
# The watch below draws its minute hand with **your** `clock_forward`: move the $\theta$ slider
# and read the time. Try $\theta = 0$ and $\theta = -\pi/2 \approx -1.571$; then go all the
# way from $-2\pi$ to $2\pi$ and watch the hour hand.

# %%
WatchScene(clock_forward)

# %% [markdown]
# ## Inverse kinematics
#
# Now the other way round: we want to set the watch to 2:30, that is, to put the
# effector at $(0, -1)$. Which angle $\theta$ does it?
#
# The session defines
#
# $$f^{-1}(x, y) = \operatorname{acos}(x) \cdot \operatorname{sgn}(y),
# \qquad \operatorname{sgn}(y) = \begin{cases} -1 & \text{if } y < 0 \\ 1 &
# \text{otherwise.} \end{cases}$$
#
# Why does it work? $\operatorname{acos}(x)$ gives an angle in $[0, \pi]$: the upper half
# of the circle, where $y \ge 0$. A point of the lower half ($y < 0$) has the same $x$ as its
# mirror image in $\vec{Ox}$, at the opposite angle: multiplying by $\operatorname{sgn}(y) =
# -1$ gives it. Note the convention $\operatorname{sgn}(0) = 1$: the point $(-1, 0)$ gets
# $\theta = \pi$, not $-\pi$. So $f^{-1}$ answers in $(-\pi, \pi]$: $\pi$ is in, $-\pi$ is
# not, and every point of the circle gets exactly one angle. (So `np.sign` is not $\operatorname{sgn}$: `np.sign(0)` is 0.)
#
# ⚠ This formula holds **for points of the unit circle only** (the only points the hand
# can reach). For another point, $\operatorname{acos}(x)$ ignores how far the point is:
# $(0.5, 0.1)$ and $(0.5, 0.8)$ would get the same angle — and $\operatorname{acos}(x)$ is
# not even defined when $|x| > 1$.
#
# ### Exercise 1.2 — `clock_inverse(x, y)`
#
# Write `clock_inverse(x, y)`: it returns $f^{-1}(x, y)$, the angle in $(-\pi, \pi]$, for a
# point $(x, y)$ of the unit circle (so $\pi$ at $(-1, 0)$, not $-\pi$). `np.arccos` is acos.

# %%
def clock_inverse(x, y):
    """The angle theta, in (-pi, pi], that puts the minute hand's tip at (x, y)."""
    ### BEGIN SOLUTION
    sign = -1.0 if y < 0 else 1.0
    return float(np.arccos(np.clip(x, -1.0, 1.0)) * sign)
    ### END SOLUTION


# %%
report = check(clock_inverse, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, clock_inverse)
### END HIDDEN TESTS

# %% [markdown]
# ## Setting the watch
#
# With your `clock_inverse`, setting the watch to 2:30 is one call: the effector must go to
# $(0, -1)$.

# %%
try_it(clock_inverse, 0.0, -1.0)

# %% [markdown]
# You should read −1.5708…, that is $-\pi/2$: the angle of Figure 2.
#
# In the watch below, choose a time and press **Set the watch**: the watch computes where
# the tip of the minute hand must be for that time, asks **your** `clock_inverse` for the
# angle, and puts the hand at that angle $\theta$.

# %%
WatchScene(clock_forward, clock_inverse)

# %% [markdown]
# ## One position, two angles
#
# The session lets $\theta$ range over $[-2\pi, 2\pi)$, two full turns, while $f^{-1}$
# answers in $(-\pi, \pi]$, one turn. Over two turns, every position of the effector is
# reached by **two** angles, $\theta$ and $\theta + 2\pi$ (or $\theta - 2\pi$): $f$ is not
# one-to-one, and an inverse has to *choose* one of them. $f^{-1}$ chooses the one in
# $(-\pi, \pi]$.
#
# On the watch the choice shows: the minute hand is at the same place, but the hour hand
# is not. Try it on the live watch above.
#
# ### Exercise 1.3 — one position, two angles (a written answer)
#
# Which two angles of $[-2\pi, 2\pi)$ put the effector at $(0, -1)$? Which times does the
# watch read for each? Which one does $f^{-1}$ return? Write your answer in the cell below
# (double-click it to edit it).

# %% [markdown]
# **Your answer:**
#
# ### BEGIN SOLUTION
# $\theta = -\pi/2$ and $\theta = -\pi/2 + 2\pi = 3\pi/2$ both put the effector at
# $(0, -1)$: cos and sin do not change when $2\pi$ is added to the angle. With $\theta = 0$
# reading 2:15 and a quarter turn clockwise ($-\pi/2$) being 15 minutes, $\theta = -\pi/2$
# reads **2:30** and $\theta = 3\pi/2$ (three quarter turns counter-clockwise, 45 minutes
# back) reads **1:30**. $f^{-1}(0, -1) = \operatorname{acos}(0) \cdot \operatorname{sgn}(-1)
# = -\pi/2$: it returns the angle in $(-\pi, \pi]$, the 2:30 one. The position of the minute hand
# alone cannot tell the two times apart; that is why inverse kinematics can have several
# solutions.
# ### END SOLUTION

# %% [markdown]
# ## What we saw
#
# - Forward kinematics goes from the angle to the position:
#   $f(\theta) = (\cos\theta, \sin\theta)$.
# - Inverse kinematics goes from the position to the angle; here a formula exists,
#   $f^{-1}(x, y) = \operatorname{acos}(x) \cdot \operatorname{sgn}(y)$, valid on the unit
#   circle.
# - Several angles can give the same position: an inverse has to choose.
#
# With several bars, no such simple formula exists in general. **02 · Kinematic chains in
# 2D** shows why, and **03** solves it step by step with CCD.
