"""The lines of the kit's ``nbgrader_config.py`` that shape the students' feedback pages.

- ``generate_feedback`` writes each page with :class:`ccd.course.feedback_page.CourseFeedback`:
  nbgrader's page, its labels in the kit's language ("Réponse de l'étudiant",
  "Cellule notée", "Commentaires", "Pas de réponse.", "Note : 11 / 14").
- autograde keeps no widget state in the graded notebooks (``Execute.store_widget_state``):
  with a state, nbconvert chooses the widget's view for every replay and live scene, which
  a feedback page cannot draw (it loads no widget code), and the page showed nothing there.
  Without it, nbconvert takes the output's HTML: the picture of the scene as it stood,
  and its notice (:mod:`ccd.offline`).

The kit writes these lines (:func:`feedback_config`); they name the exporter by its import
path, so nbgrader imports ``ccd`` (installed where grading runs: the notebooks need it).

Examples
--------
>>> print(feedback_config("fr"))  # doctest: +ELLIPSIS
# ...
c.Execute.store_widget_state = False
c.GenerateFeedback.exporter_class = 'ccd.course.feedback_page.CourseFeedback'
c.CourseFeedback.language = 'fr'
"""

from __future__ import annotations

from ..messages import say

EXPORTER = "ccd.course.feedback_page.CourseFeedback"
"""nbgrader's exporter of feedback pages in the kit (an import path: nbgrader imports it)."""


def feedback_config(language: str) -> str:
    """The lines of ``nbgrader_config.py`` for the feedback pages, commented in the current
    language."""
    return "\n".join([
        f"# {say('course.kit.config_feedback')}",
        "c.Execute.store_widget_state = False",
        f"c.GenerateFeedback.exporter_class = {EXPORTER!r}",
        f"c.CourseFeedback.language = {language!r}",
    ])
