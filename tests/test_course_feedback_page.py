"""The feedback page in the kit's language: the exporter the kit gives nbgrader, on a small
graded notebook (the real ``nbgrader generate_feedback`` runs in tests/test_teacher_kit*.py)."""

from __future__ import annotations

import nbformat
import pytest
from traitlets.config import Config

pytest.importorskip("nbgrader")

from ccd.course.feedback_labels import feedback_config  # noqa: E402
from ccd.course.feedback_page import LABELS, TEMPLATES, CourseFeedback  # noqa: E402

NBGRADER_WORDS = ("Student's answer", "Grade cell:", "Comments:", "No response.", "Score:",
                  "Test cell", "Written response", "(Top)")


def graded_notebook() -> nbformat.NotebookNode:
    """A check cell (2 of 2 points), a written answer left as it was (0 of 1, nbgrader's
    comment "No response."), as nbgrader's GetGrades leaves them for the template."""
    check = nbformat.v4.new_code_cell("report = check(compute_angle_2d, show=True)")
    check.metadata["nbgrader"] = {"grade": True, "solution": False, "grade_id":
                                  "check_compute_angle_2d", "score": 2.0, "points": 2.0}
    answer = nbformat.v4.new_markdown_cell("VOTRE RÉPONSE ICI")
    answer.metadata["nbgrader"] = {"grade": True, "solution": True, "grade_id": "answer_3_1",
                                   "score": 0.5, "points": 1.0, "comment": "No response."}
    return nbformat.v4.new_notebook(cells=[check, answer])


def page(language: str) -> str:
    exporter = CourseFeedback(config=Config(CourseFeedback={"language": language}))
    resources = {"nbgrader": {"notebook": "03_ccd_2d", "score": 2.5, "max_score": 3.0,
                              "late_penalty": 0}}
    body, _ = exporter.from_notebook_node(graded_notebook(), resources=resources)
    return body


def test_the_french_page_says_nbgraders_labels_in_french():
    body = page("fr")
    assert not [words for words in NBGRADER_WORDS if words in body]
    for words in ("Réponse de l'étudiant", "Cellule notée\u202f: <code>check_compute_angle_2d",
                  "Commentaires\u202f:", "Pas de réponse.", "Cellule de test", "Réponse écrite",
                  "(Haut de page)"):
        assert words in body, words
    assert "<h4>03_ccd_2d (Note\u202f: 2,5 / 3)</h4>" in body
    assert "Note\u202f: 0,5 / 1" in body  # the decimal comma of French prose


def test_the_english_page_keeps_nbgraders_words():
    body = page("en")
    assert all(words in body for words in NBGRADER_WORDS)
    assert "<h4>03_ccd_2d (Score: 2.5 / 3)</h4>" in body


def test_the_kit_config_names_the_exporter_and_keeps_no_widget_state():
    lines = feedback_config("fr").splitlines()
    assert "c.GenerateFeedback.exporter_class = 'ccd.course.feedback_page.CourseFeedback'" in lines
    assert "c.CourseFeedback.language = 'fr'" in lines
    assert "c.Execute.store_widget_state = False" in lines


def test_the_template_says_the_labels_the_exporter_lists():
    import re

    source = (TEMPLATES / "ccd_feedback" / "index.html.j2").read_text(encoding="utf-8")
    said = set(re.findall(r'"(course\.feedback\.\w+)" \| ccd_say', source))
    assert said | {"course.feedback.no_response"} == set(LABELS)  # no_response: by the code
