"""Fixtures of the package's tests: the French edition's messages, a leak detector, and the
runs of a whole command or notebook (which make a test ``slow``, see conftest.py)."""

from __future__ import annotations

import re
import subprocess

import pytest

from ccd.messages import speaking

ENGLISH_ONLY = frozenset("""
the your you is are was were with and should must when then this that from after before
which what does did not of to it its has have there here got expected passed failed end
returned wrong first next click move drag turn turns turned reached reach joint joints
target effector step steps sweep chain bar bars angle's nothing yet write run
""".split())
"""English words that a French sentence of the course never holds (outside its code)."""

_CODE = re.compile(r"`[^`]*`|\S*[_(=\[]\S*|\S*\w\.\w\S*|\b[A-Z][a-z]+[A-Z]\w*")


def english_words(text: str) -> list[str]:
    """The English words left in `text`, once its code (``like_this``, ``f(x)``) is set aside.

    Examples
    --------
    >>> english_words("La cible est atteinte : `check(f)` the end")
    ['end', 'the']
    >>> english_words("l'itération n'est pas écrite")
    []
    """
    prose = _CODE.sub(" ", text)
    words = {w for w in re.findall(r"[^\W\d_]+", prose) if w.lower() in ENGLISH_ONLY}
    return sorted(words)


@pytest.fixture
def french():
    """The messages in French for the test, in English again after it."""
    with speaking("fr"):
        yield


@pytest.fixture
def english_left():
    """:func:`english_words`, for a test that reads French text."""
    return english_words


@pytest.fixture(scope="session")
def run_command():
    """Run a whole command (a script, ``python -m ccd``, pytest itself) in a subprocess, its
    output captured as text: a test that asks for it is ``slow`` (conftest.py)."""
    def run(command: list[str], **options) -> subprocess.CompletedProcess:
        return subprocess.run(command, capture_output=True, text=True,
                              **{"timeout": 900, **options})
    return run


@pytest.fixture(scope="session")
def run_notebook():
    """Execute a whole notebook in a new kernel: a test that asks for it is ``slow``."""
    from nbclient import NotebookClient

    def run(notebook):
        NotebookClient(notebook, timeout=120, kernel_name="python3").execute()
        return notebook
    return run
