"""nbgrader's exchange in the teacher kit: where releases, submissions and feedback travel.

On a hub every user's server shares one folder, nbgrader's exchange, writable by all
(mode 1777, made once by the hub's administrator). The kit writes its root and the
course id into the teacher's ``nbgrader_config.py`` and into
``students_nbgrader_config.py``, the file for the students' environment
(``<env>/etc/jupyter/nbgrader_config.py``). Without a hub (``teacher-kit --local-exchange``)
the exchange is a folder of the kit itself, ``DEST/exchange``: Formgrader finds it, so
it shows no banner about a missing exchange.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from ..messages import say

COURSE_ID = "ccd-course"
"""The course id of the kit, unless told otherwise (nbgrader's ``CourseDirectory.course_id``)."""
HUB_ROOT = "/usr/local/share/nbgrader/exchange"
"""nbgrader's default ``Exchange.root``: where a hub's users look when nothing says otherwise."""
LOCAL_FOLDER = "exchange"
"""The local exchange's folder, inside the kit."""
STUDENTS_CONFIG = "students_nbgrader_config.py"
"""The kit's file for the students' environment."""
SHARED_MODE = 0o1777
"""A shared exchange's mode: everyone writes, only a file's owner deletes it (sticky bit)."""


@dataclass(frozen=True)
class Exchange:
    """nbgrader's exchange of a kit: its root folder, the course id, whether it is local.

    Examples
    --------
    >>> Exchange().root == HUB_ROOT
    True
    >>> Exchange(local=True).placed(Path("/tmp/kit")).root
    '/tmp/kit/exchange'
    """

    root: str = HUB_ROOT
    course_id: str = COURSE_ID
    local: bool = False

    def placed(self, kit: Path) -> Exchange:
        """This exchange for the kit written in `kit`: a local one lives in the kit."""
        if not self.local:
            return self
        return replace(self, root=str(Path(kit) / LOCAL_FOLDER))


def exchange_settings(exchange: Exchange) -> str:
    """The lines of an ``nbgrader_config.py`` that set the exchange, after its comment.

    Examples
    --------
    >>> print(exchange_settings(Exchange(root="/srv/exchange")).splitlines()[-1])
    c.Exchange.root = '/srv/exchange'
    """
    comment = say("course.exchange.local" if exchange.local else "course.exchange.hub",
                  root=exchange.root)
    return f"{comment}\nc.Exchange.root = {exchange.root!r}\n"


def students_config(exchange: Exchange) -> str:
    """``students_nbgrader_config.py``: the exchange and the course id, for the students."""
    doc = say("course.exchange.students_doc", course_id=exchange.course_id,
              file=STUDENTS_CONFIG)
    return (f'"""{doc}"""\n\nc = get_config()  # noqa: F821 - nbgrader defines it\n\n'
            f"c.CourseDirectory.course_id = {exchange.course_id!r}\n"
            f"{exchange_settings(exchange)}")


def add_exchange(folder: Path, exchange: Exchange) -> None:
    """Set `exchange` in the kit being written in `folder`: its settings at the end of
    ``nbgrader_config.py``, the students' file, and the local exchange's folder."""
    config = folder / "nbgrader_config.py"
    config.write_text(config.read_text(encoding="utf-8") + "\n" + exchange_settings(exchange),
                      encoding="utf-8")
    (folder / STUDENTS_CONFIG).write_text(students_config(exchange), encoding="utf-8")
    if exchange.local:
        (folder / LOCAL_FOLDER).mkdir()
