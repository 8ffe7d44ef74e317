# %% [markdown]
# # 0 · Start here
#
# Welcome to **inverse kinematics** *(cinématique inverse)* with the **CCD** algorithm
# (*Cyclic Coordinate Descent*). In video games and animation, a character's arm has to
# reach for a door handle, a foot has to land on a step: we know where the end of the limb
# must go, and we look for the angles of its joints that take it there. That is the
# problem of inverse kinematics, and CCD is one of the simplest and most used ways of
# solving it.
#
# This course adapts a practical session written for the Unity engine (Steve Tonneau,
# IRISA). You need high-school maths (cosine, sine, vectors) and a little Python.
#
# ## The notebooks
#
# | notebook | what you learn | what you write | time |
# |---|---|---|---|
# | **00 · Start here** | how the notebooks work | nothing | about 10 min |
# | **01 · The clock hand** | forward and inverse kinematics of one bar | `clock_forward`, `clock_inverse` | about 40 min |
# | **02 · Kinematic chains in 2D** | bars, joints, angles; reachable points | `forward_kinematics_2d` | about 35 min |
# | **03 · CCD in 2D** | the CCD algorithm, a live scene | `compute_angle_2d`, `ccd_step_2d` | about 75 min |
# | **04 · CCD in 3D** | one rotation about an axis $\vec u = \vec a \wedge \vec b$ | `compute_rotation_3d`, `ccd_step_3d` | about 60 min |
# | **05 · Beyond the session** (optional) | how fast and where CCD converges, joint limits, two other solvers | `ccd_step_2d_limited` | about 90 min |
#
# Notebooks 00 to 04 are the practical session: about 220 min in all (3 hours 40 minutes),
# within the session's 3 to 4 hours. The times are estimates for a first reading; yours may
# differ. Notebook 05 goes beyond the session: it is optional, for after it.
#
# The exercises are numbered by notebook: Exercise 3.2 is the second exercise of notebook
# 03. Some ask for a function, some for a written answer (in the cell *Your answer*), some
# for trying a live scene. Where an exercise is one of the numbered questions of the
# practical session, its title says which one, for example *(session, question 2)*.
#
# Do notebooks 01 to 04 in order: each one builds on the ideas of the one before, and
# notebooks 04 and 05 run the 2D functions you wrote in notebook 03.

# %% [markdown]
# ## How each notebook works: read, fill, check, play
#
# 1. **Read** the explanation and the figures, top to bottom. Run each cell with
#    **Shift + Enter** (or the ▶ button).
# 2. **Fill** the skeleton functions. They look like this:
#
#    ```python
#    def clock_forward(theta):
#        # YOUR CODE HERE
#        raise NotImplementedError()
#    ```
#
#    Replace the two lines under the `def` by your code, then **run the cell**: Python only
#    knows the new version of your function once its cell has run.
# 3. **Check**: the cell after each function calls `check(...)` on it. It tries your
#    function on examples from the course and on many random cases, and shows ✔ or ✘ for
#    each, with, for a ✘, the input, what was expected, what your function gave, and a hint
#    about the likely mistake. Fix, re-run your function's cell, re-run the check.
# 4. **Play**: the live scenes use *your* functions. Sliders and the keyboard move the
#    target, and your code moves the chain after it, frame after frame.
#
# The first code cell of every notebook says which language the checks, scenes and figures
# speak: `use_language("en")` here. (The French edition of the course says
# `use_language("fr")`.)
#
# Let us see a check on a function that is not written yet: it says so, calmly.

# %%
from ccd import check, use_language

use_language("en")  # the language of the checks, scenes and figures


def clock_forward(theta):
    # YOUR CODE HERE  (you will write it in notebook 01)
    raise NotImplementedError()


check(clock_forward)

# %% [markdown]
# ## The live scenes and the keyboard
#
# The Unity session had a script, `TargetController.cs`, that moved the target (a cube)
# with the keyboard, and an `Update()` method called once per frame. The live scenes of
# this course do the same in the notebook:
#
# | you do | what happens |
# |---|---|
# | point at the scene, or click it | the scene listens to the keyboard: a blue outline shows it (until then, the arrow keys move JupyterLab's selection from cell to cell, and a badge on the scene says so); Esc, or a click outside the scene, gives the keys back to JupyterLab |
# | ← → | moves along $\vec{Ox}$ |
# | ↑ ↓ | moves along $\vec{Oy}$ |
# | V, B | moves along $\vec{Oz}$ (3D scene) |
# | drag the sliders *target x*, *target y*, *target z* | moves to the value you choose |
# | drag with the mouse (3D scene) | turns the view around the chain |
#
# **Play / Pause** starts and stops the frame loop: at each frame, your CCD step is
# called once. **Reset** puts the chain back straight. The readouts show the distance
# $\|\overrightarrow{p_e p_t}\|$ from the effector $e$ to the target $t$ and the number of
# frames.
#
# If your function raises an error while a scene plays, the scene pauses and shows the
# error with the line of *your* code where it happened. Fix the function, run its cell,
# and press **Play** again: the scene takes your new version.

# %% [markdown]
# ## When something goes wrong
#
# - **A cell seems stuck** (`[*]` beside it): *Kernel → Interrupt Kernel*.
# - **Strange results after many edits**: *Kernel → Restart Kernel and Run All Cells…*
#   starts again from a clean state with your current code.
# - **Save your work** with *File → Save Notebook* (Ctrl + S), under the notebook's own
#   name: notebooks 04 and 05 read your 2D functions from the file `03_ccd_2d.ipynb`.
# - **You want the original notebook back**: the handout your teacher gave out has a fresh
#   copy of every notebook.
# - **A check fails and you do not see why**: read the hint, then try your function by
#   hand in a new cell, on the input the check shows.
#
# Ready? Open **01 · The clock hand**.
