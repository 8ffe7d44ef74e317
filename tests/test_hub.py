"""A class on a real JupyterHub: one teacher and three students, each a Unix user whose own
server the hub starts (deploy/jupyterhub_config.py), nbgrader's exchange in a shared folder.

The teacher runs nbgrader's commands as their own user in the kit
(``python -m ccd teacher-kit --exchange ROOT``); each student fetches, submits and fetches
the feedback through nbgrader's REST API on their own server, the one the Assignments tab
calls, and writes the work through the server's contents API. The cycle runs on the
smallest assignment, ``clock_hand`` (notebooks 00 and 01): the exchange does not depend on
the assignment. The students' link (``python -m ccd hub-link``) is opened on the same hub,
from a git repository of the handout served by git's daemon. Last, Chromium logs in as a
student and drives the live scene of their fetched 03 through the hub's proxy.
"""

from __future__ import annotations

import csv
import html
import json
import os
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from urllib.parse import parse_qsl, urlsplit

import hub_harness as harness
import pytest

from ccd.course.exchange import SHARED_MODE, STUDENTS_CONFIG, Exchange
from ccd.course.handout import write_handout
from ccd.course.hub_link import hub_link
from ccd.course.kit import write_kit
from ccd.course.lab import WIDGET_MESSAGE, server_settings

pytest.importorskip("jupyterhub")
pytest.importorskip("nbgrader")

ROOT = Path(__file__).resolve().parents[1]
ASSIGNMENT, COURSE = "clock_hand", "ccd-course"
TEACHER = "ccd-teacher"
INVERSE_WITHOUT_SIGN = '''
def clock_inverse(x, y):
    """The angle theta, in (-pi, pi], that puts the minute hand's tip at (x, y)."""
    return float(np.arccos(np.clip(x, -1.0, 1.0)))
'''
"""The typical mistake of 01: arccos alone, so every angle below the horizontal is wrong."""
CLASS = {"ccd-correct": ({}, 3.0), "ccd-mistake": ({"clock_inverse": INVERSE_WITHOUT_SIGN}, 1.0),
         "ccd-untouched": (None, 0.0)}
"""student: (the solution cells they replace, None when untouched; autograded score)."""
UNTRACKED_JS = """() => JSON.parse(document.getElementById('jupyter-config-data').textContent)
  .untracked_message_types"""
"""JavaScript: the message types whose status JupyterLab does not follow (its page config)."""


@pytest.fixture(scope="module")
def hub():
    """The running hub, its users made, their servers started; all removed after."""
    reason = harness.why_no_hub()
    if reason:
        pytest.skip(reason)
    env = harness.single_user_env()
    folder = Path(tempfile.mkdtemp(prefix="ccd-hub-", dir="/tmp"))
    os.chmod(folder, 0o755)
    exchange = folder / "exchange"
    exchange.mkdir()
    os.chmod(exchange, SHARED_MODE)
    users = [TEACHER, *CLASS]
    try:
        for user in users:
            harness.make_user(user)
        course = teacher_kit(folder, exchange)
        shutil.copy(course / STUDENTS_CONFIG, env / "etc" / "jupyter" / "nbgrader_config.py")
        running = harness.start_hub(folder, TEACHER, set(users), env)
        try:
            running.spawn(list(CLASS))  # the students' servers start while the teacher works
            done = harness.as_user(TEACHER, ["bash", str(harness.DEPLOY / "teacher_tools.sh"),
                                             str(env)], course, env)
            assert done.returncode == 0, done.stderr
            running.spawn([TEACHER])
            yield {"hub": running, "course": course, "env": env, "folder": folder}
        finally:
            for user in users:
                harness.end_processes(user)
            running.stop()
    finally:
        for user in users:
            harness.remove_user(user)
        shutil.rmtree(folder, ignore_errors=True)


def teacher_kit(folder: Path, exchange: Path) -> Path:
    """The kit in the teacher's home, theirs, with the test's exchange."""
    home = Path(os.path.expanduser(f"~{TEACHER}"))
    course = write_kit(ROOT, home / "course", exchange=Exchange(root=str(exchange))).folder
    subprocess.run(["chown", "-R", f"{TEACHER}:{TEACHER}", str(course)], check=True)
    return course


def teacher(hub, *args: str) -> subprocess.CompletedProcess:
    """nbgrader's command `args`, run by the teacher in the kit."""
    done = harness.as_user(TEACHER, ["nbgrader", *args], hub["course"], hub["env"])
    assert done.returncode == 0, (args, done.stderr[-3000:])
    return done


def student_work(fetched: dict, source: dict, replaced: dict | None) -> dict:
    """A student's notebook: the fetched one with the course's solutions (or `replaced`)."""
    solutions = {cell["metadata"]["nbgrader"]["grade_id"]: cell["source"]
                 for cell in source["cells"] if cell["metadata"].get("nbgrader", {}).get(
                     "solution") and cell["cell_type"] == "code"}
    for cell in fetched["cells"]:
        grade_id = cell["metadata"].get("nbgrader", {}).get("grade_id")
        if replaced is not None and grade_id in solutions:
            cell["source"] = replaced.get(grade_id, solutions[grade_id]).strip()
    return fetched


@pytest.fixture(scope="module")
def cycle(hub):
    """release → fetch → work → submit → collect → autograde → feedback → fetch_feedback."""
    import nbformat

    running, course = hub["hub"], hub["course"]
    teacher(hub, "generate_assignment", ASSIGNMENT, "--create")
    teacher(hub, "release_assignment", ASSIGNMENT)
    source = nbformat.read(course / "source" / ASSIGNMENT / "01_clock_hand.ipynb", 4)
    running.wait_ready(list(CLASS))

    def fetch_work_submit(student: str) -> list:
        replaced, path = CLASS[student][0], f"{ASSIGNMENT}/01_clock_hand.ipynb"
        listed = harness.assignments(running, student, "fetch", COURSE, ASSIGNMENT)
        if replaced is not None:
            work = student_work(harness.notebook_of(running, student, path), source, replaced)
            harness.write_notebook(running, student, path, work)
        harness.assignments(running, student, "submit", COURSE, ASSIGNMENT)
        return listed

    with ThreadPoolExecutor() as students:  # each on their own server, side by side
        fetched = dict(zip(CLASS, students.map(fetch_work_submit, CLASS), strict=True))
    teacher(hub, "collect", ASSIGNMENT)
    teacher(hub, "autograde", ASSIGNMENT, "--create")
    teacher(hub, "generate_feedback", ASSIGNMENT)
    teacher(hub, "release_feedback", ASSIGNMENT)
    teacher(hub, "export", "--to", "grades.csv")
    with ThreadPoolExecutor() as students:
        feedback = dict(zip(CLASS, students.map(lambda student: harness.assignments(
            running, student, "fetch_feedback", COURSE, ASSIGNMENT), CLASS), strict=True))
    return {"fetched": fetched, "feedback": feedback}


def test_each_student_fetches_00_with_the_first_assignment(hub, cycle):
    for student in CLASS:
        listing = hub["hub"].server(student, "GET", f"api/contents/{ASSIGNMENT}").json()
        names = sorted(item["name"] for item in listing["content"]
                       if item["type"] == "notebook")
        assert names == ["00_start_here.ipynb", "01_clock_hand.ipynb"], (student, names)


def test_nbgrader_names_each_student_by_their_unix_user(hub, cycle):
    submitted = sorted(p.name for p in (hub["course"] / "submitted").iterdir())
    assert submitted == sorted(CLASS)


def test_grades_csv_holds_the_expected_scores(hub, cycle):
    with (hub["course"] / "grades.csv").open(encoding="utf-8") as rows:
        scores = {row["student_id"]: float(row["score"]) for row in csv.DictReader(rows)
                  if row["assignment"] == ASSIGNMENT}
    assert scores == {student: score for student, (_, score) in CLASS.items()}


REPORTS = {"ccd-correct": "clock_inverse passed all 37 checks",
           "ccd-mistake": "clock_inverse failed 17 of 37 checks",
           "ccd-untouched": "clock_forward is not implemented yet"}
"""What the check's report says on each student's feedback page of notebook 01."""


def test_each_students_feedback_page_shows_the_checks_report(hub, cycle):
    for student in CLASS:
        submissions = [submitted for a in cycle["feedback"][student]
                       if a["assignment_id"] == ASSIGNMENT for submitted in a.get(
                           "submissions", [])]
        notebooks = [notebook for submitted in submissions for notebook in submitted["notebooks"]
                     if notebook["notebook_id"] == "01_clock_hand"
                     and notebook.get("local_feedback_path")]
        assert notebooks, (student, cycle["feedback"][student])
        page = relative(notebooks[-1]["local_feedback_path"])
        got = hub["hub"].server(student, "GET", f"files/{page}")
        assert got.ok, (student, page, got.status_code)
        assert REPORTS[student] in html.unescape(got.text), student


def relative(feedback_path: str) -> str:
    """A feedback page's path from the student's home (what their server serves)."""
    parts = Path(feedback_path).parts
    return "/".join(parts[parts.index(ASSIGNMENT):])


def test_students_do_not_see_formgrader_and_the_teacher_does(hub):
    hub["hub"].wait_ready([TEACHER, "ccd-correct"])
    assert hub["hub"].server(TEACHER, "GET", "formgrader").status_code == 200
    assert hub["hub"].server("ccd-correct", "GET", "formgrader").status_code == 404


@pytest.fixture(scope="module")
def served_handout(hub):
    """The handout as a git repository (a bare clone), served by git's daemon on 127.0.0.1."""
    folder = hub["folder"] / "git"
    folder.mkdir()
    handout = write_handout(ROOT, folder / "handout").folder
    git = ["git", "-c", "user.name=teacher", "-c", "user.email=teacher@example.org"]
    for command in (["init", "-q", "-b", "main"], ["add", "-A"], ["commit", "-q", "-m", "x"]):
        subprocess.run([*git, *command], cwd=handout, check=True, capture_output=True)
    bare = folder / "ccd-handout.git"
    subprocess.run(["git", "clone", "-q", "--bare", str(handout), str(bare)], check=True)
    port = harness.free_port()
    server = subprocess.Popen(["git", "daemon", "--export-all", "--reuseaddr",
                               f"--base-path={folder}", "--listen=127.0.0.1", f"--port={port}",
                               str(folder)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    harness.wait_for_port(port)
    yield f"git://127.0.0.1:{port}/ccd-handout.git"
    server.terminate()
    server.wait(timeout=30)


def test_the_students_link_puts_the_handout_in_their_home(hub, served_handout):
    running, student = hub["hub"], "ccd-untouched"
    running.wait_ready([student])
    browser = harness.logged_in(running, student)
    link = hub_link(running.url, served_handout)
    page = browser.get(link, timeout=120)  # the hub, then the student's server, then the page
    assert page.ok and urlsplit(page.url).path == f"/user/{student}/git-pull", page.url
    query = dict(parse_qsl(urlsplit(link).query))
    pulled = browser.get(f"{running.url}/user/{student}/git-pull/api", params=query,
                         timeout=300)  # what the page's script calls: the pull, streamed
    assert pulled.ok and '"phase": "finished"' in pulled.text, pulled.text[-2000:]
    notebook = query["urlpath"].removeprefix("lab/tree/")
    opened = running.server(student, "GET", f"api/contents/{notebook}")
    assert opened.ok, opened.text[:500]
    assert opened.json()["name"] == "00_start_here.ipynb"


@pytest.fixture(scope="module")
def fetched_03(hub):
    """The correct student's fetched 03 (assignment ``ccd``), their functions written."""
    import nbformat

    running, course, student = hub["hub"], hub["course"], "ccd-correct"
    teacher(hub, "generate_assignment", "ccd", "--create")
    teacher(hub, "release_assignment", "ccd")
    running.wait_ready([student])
    harness.assignments(running, student, "fetch", COURSE, "ccd")
    path = "ccd/03_ccd_2d.ipynb"
    source = nbformat.read(course / "source" / "ccd" / "03_ccd_2d.ipynb", 4)
    harness.write_notebook(running, student, path, student_work(
        harness.notebook_of(running, student, path), source, {}))
    return student, path


def test_the_students_servers_read_the_settings_of_python_m_ccd_lab(hub):
    """Jupyter in the single-user environment reads the course's server settings, as
    deploy/single_user_env.sh (and the update of deploy/README.md) writes them."""
    done = subprocess.run([str(hub["env"] / "bin" / "jupyter-server"), "--show-config-json"],
                          capture_output=True, text=True, timeout=120, check=True)
    config = json.loads(done.stdout)
    for owner, traits in server_settings().items():
        assert {name: config.get(owner, {}).get(name) for name in traits} == traits


@pytest.mark.browser
def test_the_live_scene_follows_the_arrow_keys_behind_the_hubs_proxy(hub, fetched_03):
    """Chromium logs in as the student, runs their fetched 03 through the hub's proxy:
    the scene's messages pass it (its keys and frames; the heartbeat takes the same comm
    channel), and the target follows the arrow keys. The student's JupyterLab has the
    course's setting (deploy/single_user_env.sh: the widgets' messages untracked)."""
    from browser import jupyterlab as lab
    from browser.test_live_scenes import check_arrow_keys
    from playwright.sync_api import sync_playwright

    if lab.skip_reason():
        pytest.skip(lab.skip_reason())
    student, path = fetched_03
    running = hub["hub"]
    with sync_playwright() as playwright:
        browser = lab.launch_chromium(playwright)
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.set_default_timeout(60_000)
            page.goto(f"{running.url}/hub/login")
            page.fill("#username_input", student)
            page.fill("#password_input", "any")
            page.click("#login_submit")
            page.goto(f"{running.url}/user/{student}/lab/tree/{path}", timeout=120_000)
            page.wait_for_function(lab.CURRENT_PATH_IS_JS, arg=path, timeout=120_000)
            lab.wait_kernel_idle(page, 120)
            assert WIDGET_MESSAGE in page.evaluate(UNTRACKED_JS)
            ran = lab.run_all(page, timeout=300)
            assert ran.unexecuted == [], ran
            scene = lab.scene_locator(page, "chain2d")
            lab.ensure_playing(page, scene)
            canvas = scene.locator("canvas").first
            canvas.click()
            check_arrow_keys(scene, canvas)
            assert not lab.error_outputs(page)
            lab.save_screenshot(lab.centre_in_view(scene).page, "hub-03_ccd_2d-scene")
        finally:
            browser.close()
