"""The workload is told: notebook 00 gives a time for each notebook, 05 says it is optional,
and so does the teacher kit's README, in both editions."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from quoted_numbers import markdown_cells

ROOT = Path(__file__).resolve().parents[1]
EDITIONS = {"en": ROOT / "notebooks", "fr": ROOT / "notebooks" / "fr"}
OPTIONAL = {"en": "optional", "fr": "facultatif"}
SESSION = (180, 240)
"""The practical session's 3 to 4 hours, in minutes."""
DURATION = {
    "en": re.compile(r"about (\d+) min"),
    "fr": re.compile(r"environ (\d+)(?:[\u00a0\u202f]h(?:[\u00a0\u202f](\d+))?|[\u00a0\u202f]min)"),
}


def minutes(text: str, language: str) -> list[int]:
    """The durations written in `text`, in minutes ("about 40 min", « environ 1 h 15 »).

    Examples
    --------
    >>> minutes("about 75 min", "en"), minutes("environ 1\\u00a0h\\u00a015", "fr")
    ([75], [75])
    >>> minutes("environ 40\\u00a0min, environ 1\\u00a0h", "fr")
    [40, 60]
    """
    found = []
    for match in DURATION[language].finditer(text):
        if language == "en" or "min" in match.group(0):
            found.append(int(match.group(1)))
        else:
            found.append(60 * int(match.group(1)) + int(match.group(2) or 0))
    return found


def table_rows(language: str) -> dict[str, str]:
    """The rows of 00's table of notebooks, by the notebook's number."""
    text = "\n".join(markdown_cells(EDITIONS[language] / "00_start_here.py"))
    return {m.group(1): m.group(0) for m in re.finditer(r"^\| \*\*(\d\d) · .*$", text, re.M)}


@pytest.mark.parametrize("language", EDITIONS)
def test_00_gives_a_time_for_each_notebook_and_00_to_04_fit_the_session(language):
    rows = table_rows(language)
    assert sorted(rows) == ["00", "01", "02", "03", "04", "05"]
    times = {number: minutes(row, language) for number, row in rows.items()}
    assert all(len(found) == 1 for found in times.values()), times
    session = sum(times[n][0] for n in ("00", "01", "02", "03", "04"))
    assert SESSION[0] <= session <= SESSION[1]
    assert OPTIONAL[language] in rows["05"]


def test_the_editions_give_the_same_times():
    english, french = table_rows("en"), table_rows("fr")
    assert {n: minutes(r, "en") for n, r in english.items()} == {
        n: minutes(r, "fr") for n, r in french.items()}


@pytest.mark.parametrize("language", EDITIONS)
def test_05_opens_by_saying_it_is_optional_beyond_the_session(language):
    opening = markdown_cells(EDITIONS[language] / "05_beyond.py")[0].lower()
    assert OPTIONAL[language] in opening
    assert {"en": "beyond it", "fr": "au-delà"}[language] in opening


@pytest.mark.parametrize("language", EDITIONS)
def test_00_states_the_sum_of_its_times(language):
    rows = table_rows(language)
    text = "\n".join(markdown_cells(EDITIONS[language] / "00_start_here.py"))
    outside = "\n".join(line for line in text.splitlines() if not line.startswith("|"))
    session = sum(minutes(rows[n], language)[0] for n in ("00", "01", "02", "03", "04"))
    assert minutes(outside, language) == [session]


@pytest.mark.parametrize(("readme", "word"), [("KIT_README.md", "optional"),
                                              ("KIT_README.fr.md", "facultatif")])
def test_the_teacher_kit_says_beyond_is_optional(readme, word):
    text = (ROOT / "ccd" / "course" / readme).read_text()
    assert re.search(rf"`beyond`[^.]*\*\*{word}\*\*", text)
