"""The machine-readable record of a check report, left in the notebook beside the report.

A check report is displayed as HTML (what the student reads) and, in the same output, as a
record of MIME type :data:`RECORD_MIME`: which function, whether it passed, and the likely
mistake (its stable code, and its words as the student read them). Notebook front ends
ignore a MIME type they cannot draw, so the student sees nothing more; nbgrader keeps
the output in the graded notebook, where ``python -m ccd class-report`` reads it back
(:mod:`ccd.course.class_report`) without ever reading the displayed text.

Examples
--------
>>> from ccd.checks.report import CaseResult, Case, CheckReport, Hint
>>> wrong = CaseResult(Case("f(1)", (1,)), False, hints=(Hint("degrees", "In `degrees`."),))
>>> record = report_record(CheckReport("compute_angle_2d", "failed", (wrong,)))
>>> record["passed"], record["mistake"], record["words"]
(False, 'degrees', 'In degrees.')
"""

from __future__ import annotations

from collections import Counter
from typing import TYPE_CHECKING

from ..messages import language
from .render import plain
from .statuses import PASSED

if TYPE_CHECKING:  # the report imports this module, never the other way round
    from .report import CheckReport

RECORD_MIME = "application/vnd.ccd.report+json"
"""The MIME type of a check's record in a notebook's output."""
RECORD_VERSION = 1


def report_record(report: CheckReport) -> dict:
    """The record of `report`: plain JSON data (see the module's docstring)."""
    main = report.main_hint
    return {
        "version": RECORD_VERSION,
        "function": report.function,
        "status": report.status,
        "passed": report.status == PASSED,  # its field, not a property a cell could patch
        "cases": len(report.cases),
        "failed": len(report.failures),
        "mistake": main.code if main else None,
        "words": plain(main.message) if main else None,
        "mistakes": _mistakes(report),
        "language": language(),
    }


def _mistakes(report: CheckReport) -> list[dict]:
    """Every likely mistake of the failing cases: code, words, how many cases showed it."""
    counts = Counter(code for result in report.failures for code in result.codes)
    words = {hint.code: plain(hint.message) for result in report.failures
             for hint in reversed(result.hints)}
    return [{"key": code, "words": words[code], "cases": count}
            for code, count in counts.most_common()]
