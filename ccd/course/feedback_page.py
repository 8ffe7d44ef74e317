"""nbgrader's feedback page in the kit's language: the exporter ``generate_feedback`` uses.

nbgrader writes each feedback page with nbconvert's HTML exporter and its own template,
``feedback/index.html.j2``, whose labels are English ("Student's answer", "Grade cell:",
"Comments:", "Score: …", and the comment "No response." that autograde stores). The kit's
``nbgrader_config.py`` (:mod:`ccd.course.feedback_labels`) makes :class:`CourseFeedback`
nbgrader's exporter: the same page, from a template of the course
(``feedback_template/ccd_feedback``, which extends nbgrader's), whose every label is a
message of the course's catalogues, said in the kit's language with its decimal mark.
"""

from __future__ import annotations

import copy
import html
import numbers
from pathlib import Path

from markupsafe import Markup, escape
from nbconvert.exporters import HTMLExporter
from traitlets import Unicode
from traitlets.config import Config

from ..messages import filled, speaking, template

TEMPLATES = Path(__file__).with_name("feedback_template")
"""The folder of the course's feedback template (``ccd_feedback``)."""
TEMPLATE_NAME = "ccd_feedback"
LABELS = ("course.feedback.score", "course.feedback.top", "course.feedback.answer",
          "course.feedback.task", "course.feedback.grade_cell", "course.feedback.comments",
          "course.feedback.no_response", "course.feedback.test_cell",
          "course.feedback.code_answer", "course.feedback.written_answer",
          "course.feedback.task_line", "course.feedback.comment_line", "course.feedback.late")
"""The messages the template says (``{{ "course.feedback.top" | ccd_say }}``)."""
NO_RESPONSE = "No response."
"""The comment nbgrader's autograde stores for an answer left as it was handed out."""


def nbgrader_templates() -> Path:
    """The folder of nbgrader's own templates (``feedback/``, which ours extends)."""
    import nbgrader

    return Path(nbgrader.__file__).parent / "server_extensions" / "formgrader" / "templates"


def nbgrader_style() -> Path:
    """The folder of the style sheet nbgrader's feedback page includes (bootstrap.min.css)."""
    return (nbgrader_templates().parent / "static" / "node_modules" / "bootstrap" / "dist"
            / "css")


class CourseFeedback(HTMLExporter):
    """nbgrader's feedback page, its labels in `language` (``c.CourseFeedback.language``)."""

    language = Unicode("en", help="the kit's language: en or fr").tag(config=True)

    def __init__(self, config: Config | None = None, **kwargs) -> None:
        parent = kwargs.get("parent")
        config = Config(copy.deepcopy(config if config is not None else
                                      getattr(parent, "config", None) or {}))
        nbgrader_own = str(nbgrader_templates())
        ours = config.CourseFeedback
        ours.template_name = TEMPLATE_NAME
        ours.extra_template_basedirs = [str(TEMPLATES), nbgrader_own]
        # `{% extends 'feedback/index.html.j2' %}` is found from nbgrader's folder itself
        # and the style sheet its page includes, where nbgrader keeps it
        ours.extra_template_paths = [*config.HTMLExporter.get("extra_template_paths", []),
                                     nbgrader_own, str(nbgrader_style())]
        super().__init__(config=config, **kwargs)
        self.register_filter("ccd_say", self.said)
        self.register_filter("ccd_number", self.number)
        self.register_filter("ccd_code", code)
        self.register_filter("ccd_comment", self.comment)

    def said(self, key: str, **fields: object) -> Markup:
        """The message `key` in the kit's language, as HTML (its text fields escaped)."""
        with speaking(self.language):
            text = html.escape(template(key), quote=False)
            safe = {name: value if isinstance(value, numbers.Number) else escape(value)
                    for name, value in fields.items()}
            return Markup(filled(text, safe))  # noqa: S704 - escaped just above

    def number(self, value: object) -> float:
        """A score as a number, rounded to 2 decimals (none: 0, as nbgrader shows it)."""
        return round(float(value or 0), 2)

    def comment(self, text: str) -> str:
        """A grader's comment; nbgrader's own "No response." said in the kit's language."""
        if text == NO_RESPONSE:
            return self.said("course.feedback.no_response").unescape()
        return text


def code(text: object) -> Markup:
    """`text` set as code (a cell's id)."""
    return Markup("<code>{}</code>").format(text)
