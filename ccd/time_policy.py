"""The course's time policy: how long each kind of run of the student's code may take.

One table, each entry with its reason. A student reads three of these numbers in the
README and in the course (1 s a call, 2 s a whole check, 0.3 s a frame of a scene), a
teacher a fourth (60 s a cell when nbgrader grades); every module that stops the
student's code, or a notebook's cell, reads its limit here.

Examples
--------
>>> CHECK_BUDGET < 2.0 and SCENE_STEP < 1.0 / 3
True
"""

CALL = 1.0
"""Seconds one guarded call of the student's function may take (the default of
:func:`ccd.sandbox.call_student`): any exercise's answer takes milliseconds, so a second
only ever stops an endless loop, and the student is not kept waiting."""
CHECK_BUDGET = 1.8
"""Seconds all the calls of one check of a function may take together: with the report's own
work, a whole check ends within the 2 s the course promises."""
JUDGE = 1.0
"""Seconds a check's judge may take to read what the student's function returned (a
student's object whose methods may loop)."""
SCENE_STEP = 0.3
"""Seconds one call of the student's step may take in one frame of a live scene: longer,
and the scene would no longer look live; a step stopped so pauses the scene."""
PANEL_CALL = 0.5
"""Seconds one call of the student's function may take when a slider of the watch or
teach panel moves: the panel answers each move within half a second."""
REPLAY_STEP = 0.5
"""Seconds one call of the student's step may take when a replay records it, rotation
by rotation, before its panels are drawn."""
BEYOND_STEP = 1.0
"""Seconds one call of the student's step may take in notebook 05's comparisons, which
run the step many times on larger chains."""
OTHER_NOTEBOOK_CELL = 10.0
"""Seconds one cell of another notebook may take when ``functions_from`` runs it (its
imports included, which may take seconds the first time)."""
GRADING_CELL = 60
"""Seconds nbgrader lets one cell of a student's notebook run. Every cell that runs the
student's code has its own limit of a few seconds above; this is the backstop for the
rest, short enough that a class's grading does not stall on one notebook."""
BUILD_CELL = 300
"""Seconds ``python -m ccd build`` lets one cell of a teacher's notebook run while it
executes the solutions: it runs the course's own figures and comparisons whole, longer
than a student's cell, on a machine that may be busy with other work; it only fails a
build whose cell hangs."""
