"""The students' link: one address that puts the handout in their home on the hub.

``python -m ccd hub-link HUB_URL REPO_URL`` prints an nbgitpuller link: opened by a
student logged in to the hub, nbgitpuller (installed in the hub's single-user environment,
``deploy/requirements.txt``) clones REPO_URL, a git repository of the handout
(``python -m ccd handout``), into a folder of the student's home, or pulls what changed
since, and opens its ``00_start_here.ipynb`` in JupyterLab. Both editions of the handout
have the same layout (``notebooks/``), so ``--lang`` only checks that the edition has it.
"""

from __future__ import annotations

from urllib.parse import urlencode, urlsplit

from .layout import ENGLISH, LANGUAGES, CourseError

START_HERE = "notebooks/00_start_here.ipynb"
"""The first notebook, in a handout (:mod:`.handout`), in either edition."""


def repository_folder(repo_url: str) -> str:
    """The folder nbgitpuller makes for `repo_url` in the student's home: its last name,
    less ``.git``.

    Examples
    --------
    >>> repository_folder("https://example.org/teacher/ccd-handout.git")
    'ccd-handout'
    >>> repository_folder("/srv/git/handout/")
    'handout'
    """
    name = repo_url.rstrip("/").rsplit("/", 1)[-1]
    return name.removesuffix(".git")


def hub_link(hub_url: str, repo_url: str, language: str = ENGLISH,
             branch: str | None = None) -> str:
    """The nbgitpuller link of the hub at `hub_url` that opens the first notebook of the
    handout in `repo_url`.

    Examples
    --------
    >>> hub_link("https://hub.example.org", "https://example.org/t/handout.git")
    'https://hub.example.org/hub/user-redirect/git-pull?repo=https%3A%2F%2Fexample.org%2Ft%2Fhandout.git&targetpath=handout&urlpath=lab%2Ftree%2Fhandout%2Fnotebooks%2F00_start_here.ipynb'
    >>> hub_link("hub.example.org", "x.git")
    Traceback (most recent call last):
    ...
    ccd.course.layout.CourseError: the hub's address starts with https://, not 'hub.example.org'
    """
    if urlsplit(hub_url).scheme not in ("http", "https"):
        raise CourseError(f"the hub's address starts with https://, not {hub_url!r}")
    if language not in LANGUAGES:
        raise CourseError(f"the edition must be one of {', '.join(LANGUAGES)}, not {language!r}")
    folder = repository_folder(repo_url)
    if not folder:
        raise CourseError(f"no repository name in {repo_url!r}")
    query = {"repo": repo_url, **({"branch": branch} if branch else {}),
             "targetpath": folder, "urlpath": f"lab/tree/{folder}/{START_HERE}"}
    return f"{hub_url.rstrip('/')}/hub/user-redirect/git-pull?{urlencode(query)}"
