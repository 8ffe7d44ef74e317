"""The check report as HTML (for a notebook) and as plain text (for ``print``).

Failing cases come first, each with its input, what was expected, what came
back and the likely mistake (at least one case of each mistake is shown; the other failing
cases are folded away, as the passing ones are). A report shows the hints' words, never
their codes (:attr:`~ccd.checks.report.CheckReport.hint_codes` keeps those).

The messages write code between backquotes (`` `chain.effector` ``) and the course's
notation as ``q_1``, ``p_e``, ``θ_i``: the HTML report sets the code as ``<code>`` and the
notation with subscripts, as the notebooks' prose does; the plain text drops the backquotes
and keeps the notation in ASCII.
"""

from __future__ import annotations

import re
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
        lines.append(f"{say('checks.render.most_likely')} {plain(report.main_hint.message)}")
    shown = shown_failures(report)
    expected, got = _aligned_labels(say("checks.render.expected"), say("checks.render.got"))
    for result in shown:
        lines += ["", f"✘ {result.case.call}    [{result.case.note}]",
                  f"    {expected}{plain(result.expected)}", f"    {got}{plain(result.got)}"]
        lines += [f"    {label} {line}" for label, line in _places(result)]
        lines += ["    " + say("checks.render.hint", text=plain(hint_text(h, report.main_hint)))
                  for h in result.hints]
    rest = len(report.failures) - len(shown)
    if rest:
        lines += ["", counted("checks.render.more_failures", rest, count=rest)]
    passing = [r for r in report.cases if r.passed]
    if passing and report.failures:
        lines += ["", "✔ " + counted("checks.render.others_passed", len(passing),
                                     count=len(passing))]
    return "\n".join(lines + [""] + [plain(note) for note in report.notes]).rstrip()


def shown_failures(report: CheckReport) -> tuple[CaseResult, ...]:
    """The failing cases shown in full: the first case of each mistake, then the next
    failing cases up to :data:`SHOWN_FAILURES`, in the order they ran.

    Examples
    --------
    >>> from ccd.checks.report import Case, CaseResult, CheckReport, Hint
    >>> wrong = [CaseResult(Case(f"f({n})", (n,)), False, hints=(Hint(code, ""),))
    ...          for n, code in enumerate(["a"] * 7 + ["b"])]
    >>> [r.case.call for r in shown_failures(CheckReport("f", "failed", tuple(wrong)))]
    ['f(0)', 'f(1)', 'f(2)', 'f(3)', 'f(7)']
    """
    failures = report.failures
    chosen: list[int] = []
    for code in report.hint_codes:
        chosen.append(next(n for n, r in enumerate(failures) if code in r.codes))
    for n in range(len(failures)):
        if len(set(chosen)) >= SHOWN_FAILURES:
            break
        chosen.append(n)
    return tuple(failures[n] for n in sorted(set(chosen)))


def _places(result: CaseResult) -> list[tuple[str, str]]:
    """(label, line of code) of where the student's code raised or was stopped: the line
    of the function checked, then the line inside the function it was running then."""
    error = result.error
    if error is None or not error.line_number:
        return []
    places = [(say("checks.render.at_line", number=error.line_number), error.line)]
    if error.within is not None and error.within.number:
        places.append((say("checks.render.inside", function=error.within.function,
                           number=error.within.number), error.within.line))
    return [(label if line else label.rstrip(" :\u202f"), line) for label, line in places]


def _aligned_labels(*labels: str) -> list[str]:
    """The labels padded to one width, a space after the longest (their values line up)."""
    width = max(len(label) for label in labels) + 1
    return [label.ljust(width) for label in labels]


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
                     f'</b> {typeset(report.main_hint.message)}</div>')
    shown = shown_failures(report)
    if shown:
        parts.append(_failure_table(shown, report.main_hint))
    parts.append(_more_failures_block(report, shown))
    parts.append(_passing_block(report))
    parts += [f'<div style="color:{_MUTED};margin-top:4px">{typeset(n)}</div>'
              for n in report.notes]
    return "".join(parts) + "</div>"


_TEXT, _MUTED = PALETTE.text, PALETTE.muted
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


_QUOTED = re.compile(r"`([^`\n]*)`")
"""Code in a message, between backquotes."""
_NOTATION = re.compile(r"(?<![\w.])([a-zα-ωθφ])_(\{[^{}<>]*\}|[0-9a-z]+)(?![\w(])")
"""The course's notation written in ASCII, a letter and its index: q_1, p_e, θ_i, q_{n−1}."""


def plain(text: str) -> str:
    """A message as plain text: its code without the backquotes.

    Examples
    --------
    >>> plain("Read `chain.effector` again.")
    'Read chain.effector again.'
    """
    return _QUOTED.sub(lambda match: match.group(1), text)


def typeset(text: str) -> str:
    """A message as HTML, escaped: its code (between backquotes) as ``<code>``, the course's
    notation with subscripts (q_1 → q₁, p_e, θ_i, q_{n−1}) as the notebooks' prose sets it.

    Examples
    --------
    >>> typeset("q_1 p_e < 1")
    '<i>q</i><sub>1</sub> <i>p</i><sub><i>e</i></sub> &lt; 1'
    >>> typeset("θ_{i−1}, then `ccd_step_2d`")[:31]
    '<i>θ</i><sub><i>i</i>−1</sub>, '
    >>> "compute_angle_2d" in typeset("check compute_angle_2d first")
    True
    """
    parts = _QUOTED.split(text)  # prose, code, prose, code, …
    return "".join(_code(part) if n % 2 else _subscripts(escape(part))
                   for n, part in enumerate(parts))


def _subscripts(escaped: str) -> str:
    """The notation of escaped prose set with subscripts, letters in italics."""
    def sub(match: re.Match) -> str:
        index = match.group(2).strip("{}")
        index = re.sub(r"(?<![\w])([a-z])(?![\w])", r"<i>\1</i>", index)
        return f"<i>{match.group(1)}</i><sub>{index}</sub>"
    return _NOTATION.sub(sub, escaped)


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
           f'{typeset(result.case.note)}</span>'
    got = typeset(result.got) + "".join(
        f'<br><span style="color:{_MUTED}">{escape(label)}</span> {_code(line)}'
        for label, line in _places(result))
    hints = "<br>".join(typeset(hint_text(h, main)) for h in result.hints)
    cells = [f'<span style="color:{_FAILED};font-weight:bold">✘</span>', call,
             typeset(result.expected), got, hints]
    return "<tr>" + "".join(f'<td style="{_CELL}">{cell}</td>' for cell in cells) + "</tr>"


def _more_failures_block(report: CheckReport, shown: tuple[CaseResult, ...]) -> str:
    """The failing cases not shown in full, folded: each with its input and its mistakes."""
    seen = {id(result) for result in shown}
    rest = [result for result in report.failures if id(result) not in seen]
    if not rest:
        return ""
    items = "".join(f'<div><span style="color:{_FAILED}">✘</span> {_code(r.case.call)}'
                    f' <span style="color:{_MUTED}">{typeset(r.case.note)}</span> — '
                    + " ".join(typeset(hint_text(h, report.main_hint)) for h in r.hints)
                    + "</div>" for r in rest)
    label = escape(counted("checks.render.more_failures_fold", len(rest), count=len(rest)))
    return (f'<details style="margin-top:6px"><summary style="cursor:pointer">{label}'
            f'</summary><div style="max-height:16em;overflow:auto;font-size:13px">{items}'
            "</div></details>")


def _passing_block(report: CheckReport) -> str:
    passing = [r for r in report.cases if r.passed]
    if not passing:
        return ""
    items = "".join(f'<div><span style="color:{_PASSED}">✔</span> {_code(r.case.call)}'
                    f' <span style="color:{_MUTED}">{typeset(r.case.note)}</span></div>'
                    for r in passing)
    key = "checks.render.passing" if report.failures else "checks.render.all_passing"
    label = escape(counted(key, len(passing), count=len(passing)))
    return (f'<details style="margin-top:6px"><summary style="cursor:pointer">'
            f'<span style="color:{_PASSED}">✔</span> {label}</summary>'
            f'<div style="max-height:16em;overflow:auto;font-size:13px">{items}</div>'
            "</details>")
