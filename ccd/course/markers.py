"""The course's nbgrader markers, stubs and points: what the build and the teacher kit share.

Imports nothing heavy (no nbgrader), so that the kit is written without it.
"""

from ..contract import CONTRACT

BEGIN_SOLUTION = "### BEGIN SOLUTION"
END_SOLUTION = "### END SOLUTION"
BEGIN_HIDDEN = "### BEGIN HIDDEN TESTS"
END_HIDDEN = "### END HIDDEN TESTS"
CODE_STUB = "# YOUR CODE HERE\nraise NotImplementedError()"
ANSWER_STUB = "YOUR ANSWER HERE"
STUBS = {"en": (CODE_STUB, ANSWER_STUB),
         "fr": ("# VOTRE CODE ICI\nraise NotImplementedError()", "VOTRE RÉPONSE ICI")}
"""What replaces a solution in the student version, by language: (code, written answer)."""
POINTS = {f.name: f.points for f in CONTRACT}
"""Points of each function's check cell (:data:`ccd.contract.CONTRACT` says why)."""
ANSWER_POINTS = 1
"""Points of a written answer (graded by hand; 0 automatically when left untouched)."""
OTHER_POINTS = 1
"""Points of a check cell of a function not in :data:`POINTS`."""
NBVAL_CHECK = "nbval-check-output"
"""nbval's own tag (not nbgrader's): under ``--nbval-lax``, compare this cell's outputs. The
build puts it on every code cell of the solutions, the reference outputs; the teacher kit
takes it off the notebooks it hands to nbgrader."""
HIDDEN_MARKER = "<!-- {} -->"
"""A marker in a Markdown cell of the teacher version: hidden when shown, read by nbgrader."""



def nbgrader_config(language: str = "en") -> dict:
    """What the course sets of nbgrader for the edition in `language`: the build uses it,
    the teacher kit writes it out.

    Examples
    --------
    >>> nbgrader_config("fr")["ClearSolutions"]["text_stub"]
    'VOTRE RÉPONSE ICI'
    """
    code_stub, answer_stub = STUBS[language]
    return {
        "ClearSolutions": {"code_stub": {"python": code_stub}, "text_stub": answer_stub,
                           "begin_solution_delimeter": BEGIN_SOLUTION,
                           "end_solution_delimeter": END_SOLUTION},
        "ClearHiddenTests": {"begin_test_delimeter": BEGIN_HIDDEN,
                             "end_test_delimeter": END_HIDDEN},
    }

