"""The check report as HTML (for a notebook) and as plain text (for ``print``).

Failing cases come first, each with its input, what was expected, what came
back and the likely mistake; passing cases are folded away.
"""

from __future__ import annotations

from collections import Counter
from html import escape
from typing import TYPE_CHECKING

from ..messages import counted, say
from ..palette import PALETTE, Palette
from .statuses import FAILED, NOT_IMPLEMENTED, PASSED

if TYPE_CHECKING:  # the report imports this module, never the other way round
    from .report import CaseResult, CheckReport, Hint

SHOWN_FAILURES = 5
"""At most this many failing cases are shown in full."""

_ICONS = {PASSED: "✔", FAILED: "✘", NOT_IMPLEMENTED: "✎"}


def headline(report: CheckReport) -> str:
    """One sentence on how the check went.

    Examples
    --------
    >>> from ccd.checks.report import CheckReport
    >>> headline(CheckReport("clock_forward", "passed", ()))
    '✔ clock_forward passed all 0 checks.'
    """
    icon = _ICONS.get(report.status, "?")
    total, failed = len(report.cases), len(report.failures)
    if report.status == PASSED:
        return f"{icon} {say('checks.headline.passed', function=report.function, total=total)}"
    if report.status == FAILED:
        return f"{icon} " + counted("checks.headline.failed", failed, function=report.function,
                                    failed=failed, total=total)
    if report.status == NOT_IMPLEMENTED:
        return f"{icon} {say('checks.headline.not_implemented', function=report.function)}"
    return f"{icon} {report.message}"


def to_text(report: CheckReport) -> str:
    """The report as plain text."""
    lines = [headline(report)]
    if report.main_hint is not None:
        lines.append(f"{say('checks.render.most_likely')} {report.main_hint.message}")
    shown = report.failures[:SHOWN_FAILURES]
    expected, got = _aligned_labels(say("checks.render.expected"), say("checks.render.got"))
    for result in shown:
        lines += ["", f"✘ {result.case.call}    [{result.case.note}]",
                  f"    {expected}{result.expected}", f"    {got}{result.got}"]
        if result.error is not None and result.error.line_number:
            at_line = say("checks.render.at_line", number=result.error.line_number)
            lines.append(f"    {at_line} {result.error.line}")
        lines += ["    " + say("checks.render.hint", code=h.code,
                                text=hint_text(h, report.main_hint)) for h in result.hints]
    lines += _more_failures(report, len(shown))
    passing = [r for r in report.cases if r.passed]
    if passing and report.failures:
        lines += ["", "✔ " + counted("checks.render.others_passed", len(passing),
                                     count=len(passing))]
    return "\n".join(lines + [""] + list(report.notes)).rstrip()


def _aligned_labels(*labels: str) -> list[str]:
    """The labels padded to one width, a space after the longest (their values line up)."""
    width = max(len(label) for label in labels) + 1
    return [label.ljust(width) for label in labels]


def _more_failures(report: CheckReport, shown: int) -> list[str]:
    rest = report.failures[shown:]
    if not rest:
        return []
    counts = Counter(code for result in rest for code in result.codes)
    detail = ", ".join(f"{code} ×{n}" for code, n in counts.most_common())
    return ["", counted("checks.render.more_failures", len(rest), count=len(rest),
                        detail=detail)]


def colours(status: str, palette: Palette = PALETTE) -> tuple[str, str]:
    """(ink, paper) of a report of `status`: green passed, red failed, calm blue not written.

    Examples
    --------
    >>> colours("not_implemented") == (PALETTE.calm, PALETTE.calm_paper)
    True
    """
    return {PASSED: (palette.passed, palette.passed_paper),
            FAILED: (palette.error, palette.error_paper),
            NOT_IMPLEMENTED: (palette.calm, palette.calm_paper)}.get(
        status, (palette.muted, palette.neutral_paper))


def to_html(report: CheckReport) -> str:
    """The report as a compact HTML block (inline styles, readable in light and dark themes)."""
    ink, paper = colours(report.status)
    parts = [f'<div style="border-left:5px solid {ink};background:{paper};color:{_TEXT};'
             'padding:8px 12px;margin:4px 0;font-family:sans-serif;font-size:14px;'
             'line-height:1.45;border-radius:4px;box-sizing:border-box;max-width:100%;'
             'overflow-x:auto;overflow-wrap:anywhere">',
             f'<div style="font-weight:bold;color:{ink};font-size:15px">'
             f'{escape(headline(report))}</div>']
    if report.main_hint is not None:
        parts.append(f'<div style="margin-top:4px"><b>{escape(say("checks.render.most_likely"))}'
                     f'</b> {escape(report.main_hint.message)}</div>')
    shown = report.failures[:SHOWN_FAILURES]
    if shown:
        parts.append(_failure_table(shown, report.main_hint))
    parts += [f"<div>{escape(line)}</div>" for line in _more_failures(report, len(shown)) if line]
    parts.append(_passing_block(report))
    parts += [f'<div style="color:{_MUTED};margin-top:4px">{escape(n)}</div>'
              for n in report.notes]
    return "".join(parts) + "</div>"


_TEXT, _MUTED, _FAINT = PALETTE.text, PALETTE.muted, PALETTE.faint
_PASSED, _FAILED = PALETTE.passed, PALETTE.error
_CELL = ("text-align:left;vertical-align:top;padding:4px 8px;"
         f"border-top:1px solid {PALETTE.rule};"
         "white-space:normal;overflow-wrap:anywhere;word-break:break-word")
_CODE = ("white-space:pre-wrap;overflow-wrap:anywhere;word-break:break-word;font-size:12.5px;"
         f"background:{PALETTE.code_paper};color:{_TEXT};padding:0 3px;border-radius:3px")
_WIDTHS = (("", "1.8em"), ("input", "30%"), ("expected", "21%"), ("got", "21%"),
           ("mistake", "auto"))
"""The columns of the failure table (the keys of their titles) and their widths (fixed
layout: long text wraps)."""


def _columns() -> list[tuple[str, str]]:
    """(title, width) of each column of the failure table, in the notebook's language."""
    return [(say(f"checks.render.column_{name}") if name else "", width)
            for name, width in _WIDTHS]


def _code(text: str) -> str:
    return f'<code style="{_CODE}">{escape(text)}</code>'


def _failure_table(results: tuple[CaseResult, ...], main: Hint | None) -> str:
    columns = _columns()
    cols = "".join(f'<col style="width:{width}">' for _, width in columns)
    head = "".join(f'<th style="{_CELL}">{escape(title)}</th>' for title, _ in columns)
    rows = "".join(_failure_row(result, main) for result in results)
    return ('<table style="border-collapse:collapse;table-layout:fixed;width:100%;'
            f'margin:6px 0 0 0;background:{PALETTE.paper};color:{_TEXT};font-size:13px">'
            f'<colgroup>{cols}</colgroup><thead><tr>{head}</tr></thead>'
            f'<tbody>{rows}</tbody></table>')


def same_as_main() -> str:
    """What a row says instead of repeating the headline's hint.

    Examples
    --------
    >>> same_as_main()
    'Same mistake as “Most likely” at the top.'
    """
    return say("checks.render.same_as_main")


def hint_text(hint: Hint, main: Hint | None) -> str:
    """The hint's message, or a pointer to the headline's "Most likely" when it is that hint.

    Examples
    --------
    >>> from ccd.checks.report import Hint
    >>> main = Hint("unsigned", "Your angle is never negative.")
    >>> hint_text(main, main) == same_as_main()
    True
    >>> hint_text(Hint("zero_vector", "Return 0."), main)
    'Return 0.'
    """
    return same_as_main() if main is not None and hint == main else hint.message


def _failure_row(result: CaseResult, main: Hint | None) -> str:
    call = f'{_code(result.case.call)}<br><span style="color:{_MUTED}">' \
           f'{escape(result.case.note)}</span>'
    got = escape(result.got)
    if result.error is not None and result.error.line_number:
        at_line = say("checks.render.at_line", number=result.error.line_number)
        got += (f'<br><span style="color:{_MUTED}">{escape(at_line)}</span> '
                f'{_code(result.error.line)}')
    hints = "<br>".join(f'{escape(hint_text(h, main))} <span style="color:{_FAINT}">[{h.code}]'
                        '</span>' for h in result.hints)
    cells = [f'<span style="color:{_FAILED};font-weight:bold">✘</span>', call,
             escape(result.expected), got, hints]
    return "<tr>" + "".join(f'<td style="{_CELL}">{cell}</td>' for cell in cells) + "</tr>"


def _passing_block(report: CheckReport) -> str:
    passing = [r for r in report.cases if r.passed]
    if not passing:
        return ""
    items = "".join(f'<div><span style="color:{_PASSED}">✔</span> {_code(r.case.call)}'
                    f' <span style="color:{_MUTED}">{escape(r.case.note)}</span></div>'
                    for r in passing)
    key = "checks.render.passing" if report.failures else "checks.render.all_passing"
    label = escape(counted(key, len(passing), count=len(passing)))
    return (f'<details style="margin-top:6px"><summary style="cursor:pointer">'
            f'<span style="color:{_PASSED}">✔</span> {label}</summary>'
            f'<div style="max-height:16em;overflow:auto;font-size:13px">{items}</div>'
            "</details>")
