"""nbgrader's exchange in the teacher kit, read by nbgrader's own API (no kernel started):
a hub's shared folder by default, the kit's own folder with ``--local-exchange``."""

from __future__ import annotations

from pathlib import Path

import pytest
from traitlets.config import Config

from ccd.course.__main__ import main
from ccd.course.exchange import COURSE_ID, HUB_ROOT, LOCAL_FOLDER, STUDENTS_CONFIG, Exchange
from ccd.course.kit import write_kit

ROOT = Path(__file__).resolve().parents[1]

pytest.importorskip("nbgrader")


def read_config(path: Path) -> Config:
    config = Config()
    exec(path.read_text(encoding="utf-8"), {"get_config": lambda: config})
    return config


def formgrader_api(kit: Path):
    """nbgrader's API as Formgrader makes it for a server started in the kit's folder."""
    from nbgrader.apps import NbGraderAPI
    from nbgrader.coursedir import CourseDirectory

    config = read_config(kit / "nbgrader_config.py")
    config.CourseDirectory.root = str(kit)
    return NbGraderAPI(CourseDirectory(config=config), config=config)


@pytest.fixture(scope="module")
def local_kit(tmp_path_factory) -> Path:
    dest = tmp_path_factory.mktemp("local") / "course"
    assert main(["teacher-kit", str(dest), "--root", str(ROOT), "--local-exchange",
                 "--course-id", "ik-101"]) == 0
    return dest


def test_a_local_exchange_needs_no_hint(tmp_path, capsys):
    assert main(["teacher-kit", str(tmp_path / "k"), "--root", str(ROOT),
                 "--local-exchange"]) == 0
    printed = capsys.readouterr().out
    assert f"nbgrader's exchange: {tmp_path / 'k' / LOCAL_FOLDER}\n" in printed
    assert "does not exist" not in printed


def test_by_default_the_exchange_is_the_hubs_and_the_students_share_it(tmp_path):
    kit = write_kit(ROOT, tmp_path / "course").folder
    teacher, students = (read_config(kit / name) for name in ("nbgrader_config.py",
                                                              STUDENTS_CONFIG))
    assert teacher.Exchange.root == students.Exchange.root == HUB_ROOT
    assert teacher.CourseDirectory.course_id == students.CourseDirectory.course_id == COURSE_ID
    assert not (kit / LOCAL_FOLDER).exists()


def test_the_exchange_root_and_the_course_id_are_options(tmp_path, capsys):
    dest = tmp_path / "course"
    assert main(["teacher-kit", str(dest), "--root", str(ROOT), "--exchange", "/srv/ex",
                 "--course-id", "ik-101", "--lang", "fr"]) == 0
    for name in ("nbgrader_config.py", STUDENTS_CONFIG):
        config = read_config(dest / name)
        assert (config.Exchange.root, config.CourseDirectory.course_id) == ("/srv/ex", "ik-101")
    assert "sudo install -d -m 1777 /srv/ex" in (dest / "nbgrader_config.py").read_text()
    printed = capsys.readouterr().out
    assert "nbgrader's exchange: /srv/ex\nit does not exist yet" in printed
    assert "sudo install -d -m 1777 /srv/ex" in printed


def test_a_local_exchange_is_the_kits_folder_and_formgrader_finds_it(local_kit):
    config = read_config(local_kit / "nbgrader_config.py")
    assert config.Exchange.root == str(local_kit / LOCAL_FOLDER)
    api = formgrader_api(local_kit)
    assert api.exchange_missing is False and api.exchange_is_functional
    assert api.course_id == "ik-101"


def test_a_missing_hub_exchange_is_formgraders_banner(tmp_path):
    """The banner of issue 19: a kit for a hub whose administrator has not made the exchange."""
    kit = write_kit(ROOT, tmp_path / "course",
                    exchange=Exchange(root=str(tmp_path / "not-made"))).folder
    assert formgrader_api(kit).exchange_missing is True


def test_a_local_exchange_takes_no_root(tmp_path, capsys):
    assert main(["teacher-kit", str(tmp_path / "k"), "--root", str(ROOT), "--local-exchange",
                 "--exchange", "/srv/ex"]) == 2
    assert "give no --exchange" in capsys.readouterr().err
    assert not (tmp_path / "k").exists()


def test_hub_link_prints_the_link(capsys):
    assert main(["hub-link", "https://hub.example.org", "/srv/git/handout.git"]) == 0
    assert capsys.readouterr().out == (
        "https://hub.example.org/hub/user-redirect/git-pull?repo=%2Fsrv%2Fgit%2Fhandout.git"
        "&targetpath=handout&urlpath=lab%2Ftree%2Fhandout%2Fnotebooks%2F00_start_here.ipynb\n")
    assert main(["hub-link", "hub.example.org", "x.git"]) == 2
    assert "starts with https://" in capsys.readouterr().err

