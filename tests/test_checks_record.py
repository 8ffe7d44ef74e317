"""The record a check leaves beside its report: what ``class-report`` reads back."""

import json

import numpy as np
from IPython.core.formatters import DisplayFormatter

from ccd.checks import check
from ccd.checks.record import RECORD_MIME
from ccd.messages import speaking


def compute_angle_2d(a, b):  # the angle's size, never its sign
    a, b = np.asarray(a, float), np.asarray(b, float)
    if np.linalg.norm(a) < 1e-9 or np.linalg.norm(b) < 1e-9:
        return 0.0
    return float(np.arccos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1)))


def clock_forward(theta):
    return np.array([np.cos(theta), np.sin(theta)])


def shown(report) -> dict:
    """What IPython puts in the output of a cell that displays `report`."""
    data, _ = DisplayFormatter().format(report)
    return data


def test_a_displayed_report_carries_its_record_beside_its_html_and_text():
    report = check(compute_angle_2d)
    data = shown(report)
    assert {"text/html", "text/plain", RECORD_MIME} <= set(data)
    record = json.loads(json.dumps(data[RECORD_MIME]))  # plain JSON, as a notebook stores it
    assert record["function"] == "compute_angle_2d" and record["passed"] is False
    assert record["mistake"] == report.main_hint.code == "unsigned"
    assert record["words"].startswith("Your angle is never negative")
    assert "`" not in record["words"]
    assert [m["key"] for m in record["mistakes"]] == list(report.hint_codes)
    assert record["failed"] == len(report.failures)


def test_a_passing_report_records_no_mistake():
    record = shown(check(clock_forward))[RECORD_MIME]
    assert record["passed"] is True and record["mistake"] is None and record["mistakes"] == []


def test_an_unwritten_function_records_its_status():
    def ccd_step_2d(chain, target, joint):
        raise NotImplementedError()

    record = shown(check(ccd_step_2d))[RECORD_MIME]
    assert (record["status"], record["passed"], record["mistake"]) == (
        "not_implemented", False, None)


def test_the_record_keeps_the_words_in_the_notebooks_language():
    with speaking("fr"):
        record = shown(check(compute_angle_2d))[RECORD_MIME]
    assert record["language"] == "fr" and record["mistake"] == "unsigned"
    assert record["words"].startswith("Votre angle n'est jamais négatif")
