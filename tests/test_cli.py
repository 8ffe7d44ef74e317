"""The command line, through ``main(argv)``: options per subcommand, one-line errors."""

import json
import shutil
import sys
from pathlib import Path

import pytest

from ccd.course.__main__ import main
from ccd.course.lab import CHANNELS, untracked_message_types

ROOT = Path(__file__).resolve().parents[1]


def run(capsys, *argv):
    status = main(list(argv))
    out, err = capsys.readouterr()
    return status, out, err


def one_line_error(err, *words):
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert err.startswith("python -m ccd") and ": error: " in err
    for word in words:
        assert word in err


def test_build_check_takes_its_own_root_and_passes_on_the_repository(capsys):
    assert run(capsys, "build", "--check", "--root", str(ROOT)) == (0, "", "")


def test_build_check_fails_on_a_stale_notebook(capsys, tmp_path):
    for folder in ("notebooks", "exercises", "solutions"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    (tmp_path / "exercises" / "01_clock_hand.ipynb").unlink()
    status, out, err = run(capsys, "build", "--check", "--root", str(tmp_path))
    assert status == 1 and out == ""
    assert "exercises/01_clock_hand.ipynb: missing" in err and "python -m ccd build" in err


def test_build_only_a_pattern_that_matches_nothing_is_a_usage_error(capsys):
    status, out, err = run(capsys, "build", "--check", "--only", "nomatch", "--root", str(ROOT))
    assert status == 2 and out == ""
    one_line_error(err, "'nomatch'")


def test_build_only_writes_the_matching_notebooks(capsys, tmp_path):
    for folder in ("notebooks", "exercises", "solutions"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    status, out, err = run(capsys, "build", "--no-execute", "--only", "02_",
                           "--root", str(tmp_path))
    assert status == 0 and err == ""
    assert sorted(str(Path(line.removeprefix("wrote ")).relative_to(tmp_path).parent)
                  for line in out.splitlines()) == ["exercises", "exercises/fr", "solutions",
                                                    "solutions/fr"]


def test_build_of_a_source_with_an_open_solution_region_is_a_one_line_error(capsys, tmp_path):
    (tmp_path / "notebooks").mkdir()
    (tmp_path / "notebooks" / "01_broken.py").write_text(
        "# %%\ndef f():\n    ### BEGIN SOLUTION\n    return 1\n", encoding="utf-8")
    status, out, err = run(capsys, "build", "--check", "--root", str(tmp_path))
    assert status == 2 and out == ""
    one_line_error(err, "notebooks/01_broken.py", "no end solution")


def test_build_outside_a_clone_is_a_one_line_error(capsys, tmp_path):
    status, out, err = run(capsys, "build", "--check", "--root", str(tmp_path))
    assert status == 2 and out == ""
    one_line_error(err, "not a clone of the course")


def test_handout_writes_the_folder_and_the_zip(capsys, tmp_path):
    status, out, err = run(capsys, "handout", str(tmp_path / "course"), "--zip",
                           "--root", str(ROOT))
    assert status == 0 and err == ""
    assert "wrote the student handout in" in out and (tmp_path / "course.zip").is_file()


@pytest.mark.parametrize("dest", [".", "ccd/handout"])
def test_handout_inside_the_repository_is_a_one_line_error(capsys, monkeypatch, dest):
    monkeypatch.chdir(ROOT)
    status, out, err = run(capsys, "handout", dest, "--zip")
    assert status == 2 and out == ""
    one_line_error(err, "inside the")
    assert not (ROOT / "ccd" / "handout").exists()
    assert not ROOT.with_name(ROOT.name + ".zip").exists()


def test_handout_outside_a_clone_is_a_one_line_error(capsys, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    status, out, err = run(capsys, "handout", "course")
    assert status == 2 and out == ""
    one_line_error(err, "not a clone of the course", "--root")
    assert list(tmp_path.iterdir()) == []


def test_handout_over_an_existing_zip_is_a_one_line_error(capsys, tmp_path):
    (tmp_path / "course.zip").write_bytes(b"keep me")
    status, _, err = run(capsys, "handout", str(tmp_path / "course"), "--zip",
                         "--root", str(ROOT))
    assert status == 2
    one_line_error(err, "exists already")
    assert (tmp_path / "course.zip").read_bytes() == b"keep me"


@pytest.mark.parametrize("argv", [[], ["teach"], ["build", "--bogus"], ["handout"],
                                  ["handout", "a", "b"]])
def test_bad_usage_is_a_one_line_error_with_status_2(capsys, argv):
    status, out, err = run(capsys, *argv)
    assert status == 2 and out == ""
    one_line_error(err, "--help")


def test_help_names_every_command(capsys):
    status, out, _ = run(capsys, "--help")
    assert status == 0
    assert out.startswith("usage: python -m ccd")
    assert all(command in out for command in ("lab", "server-config", "build", "handout",
                                              "teacher-kit"))


def test_server_config_writes_the_settings_of_the_course_lab_and_keeps_the_others(
        capsys, tmp_path):
    path = tmp_path / "etc" / "jupyter_server_config.json"
    status, out, err = run(capsys, "server-config", str(path))  # made
    assert status == 0 and err == "" and str(path) in out
    path.write_text(json.dumps({**json.loads(path.read_text()),
                                "ServerApp": {"jpserver_extensions": {"x": True}}}))
    assert run(capsys, "server-config", str(path))[0] == 0
    config = json.loads(path.read_text())
    assert config["ServerApp"] == {"jpserver_extensions": {"x": True},
                                   "kernel_websocket_connection_class": CHANNELS}
    assert config["MappingKernelManager"]["untracked_message_types"] == untracked_message_types()


@pytest.mark.parametrize("text", ["{not json", "[1, 2]", '{"MappingKernelManager": 3}',
                                  '{"ServerApp": []}'])
def test_server_config_refuses_a_file_that_is_no_configuration(capsys, tmp_path, text):
    path = tmp_path / "jupyter_server_config.json"
    path.write_text(text)
    status, out, err = run(capsys, "server-config", str(path))
    assert status == 2 and out == "" and path.read_text() == text
    one_line_error(err, str(path))


def test_teacher_kit_writes_an_nbgrader_course_directory(capsys, tmp_path):
    status, out, err = run(capsys, "teacher-kit", str(tmp_path / "kit"), "--root", str(ROOT))
    assert status == 0 and err == ""
    assert "wrote the nbgrader course directory in" in out
    kit = tmp_path / "kit"
    assert (kit / "nbgrader_config.py").is_file() and (kit / "not_graded.py").is_file()
    assert (kit / "source" / "ccd" / "04_ccd_3d.ipynb").is_file()


@pytest.mark.parametrize("existing", ["a file", "a folder with a file"])
def test_teacher_kit_over_an_existing_dest_is_a_one_line_error(capsys, tmp_path, existing):
    dest = tmp_path / "kit"
    if existing == "a file":
        dest.write_text("keep me")
    else:
        dest.mkdir()
        (dest / "notes.txt").write_text("keep me")
    status, out, err = run(capsys, "teacher-kit", str(dest), "--root", str(ROOT))
    assert status == 2 and out == ""
    one_line_error(err, str(dest))
    assert sorted(p.name for p in tmp_path.rglob("*")) == sorted(
        ["kit"] + (["notes.txt"] if existing != "a file" else []))


def test_teacher_kit_inside_the_repository_is_a_one_line_error(capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    status, out, err = run(capsys, "teacher-kit", "kit")
    assert status == 2 and out == ""
    one_line_error(err, "inside the course repository")
    assert not (ROOT / "kit").exists()


def test_python_dash_m_ccd_is_the_same_command_line():
    import ccd.__main__

    assert ccd.__main__.main is main


def test_build_without_nbgrader_is_a_one_line_error(capsys, monkeypatch):
    for module in ("ccd.course.build", "ccd.course.notebooks"):
        monkeypatch.delitem(sys.modules, module, raising=False)
    monkeypatch.setitem(sys.modules, "nbgrader.preprocessors", None)
    status, out, err = run(capsys, "build", "--check", "--root", str(ROOT))
    assert status == 2 and out == ""
    one_line_error(err, "building needs nbgrader", ".[teacher]")
