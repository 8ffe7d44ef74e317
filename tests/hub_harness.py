"""A real JupyterHub for the tests: Unix users, the single-user environment of deploy/, the
hub on 127.0.0.1 with deploy/jupyterhub_config.py, and calls to each user's own server.

Only root can make Unix users and start servers as them: :func:`why_no_hub` says what is
missing, and the test is skipped with that reason.
"""

from __future__ import annotations

import hashlib
import json
import os
import pwd
import re
import shutil
import socket
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import requests

ROOT = Path(__file__).resolve().parents[1]
DEPLOY = ROOT / "deploy"
SYSTEM_PYTHON = Path("/usr/bin/python3")
"""A Python every user can execute (the one of the tests may sit in root's home, mode 700)."""
CACHE = Path("/var/cache/ccd-course")
"""Outside root's home, so that the users read the environment made there."""
PROXY_VERSION = "5.3.0"


def why_no_hub() -> str | None:
    """Why a real hub cannot run here, or None."""
    if os.geteuid() != 0:
        return "a hub with Unix users needs root (useradd, servers started as each user)"
    for tool in ("useradd", "userdel", "runuser", "npm", "git"):
        if shutil.which(tool) is None:
            return f"the hub test needs {tool}"
    if not SYSTEM_PYTHON.exists():
        return f"the users' servers need {SYSTEM_PYTHON}"
    return None


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def wait_for_port(port: int, wait: float = 30) -> None:
    """Wait until something listens on `port` of 127.0.0.1."""
    deadline = time.monotonic() + wait
    while time.monotonic() < deadline:
        with socket.socket() as sock:
            if sock.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.2)
    raise AssertionError(f"nothing listens on port {port}")


def proxy_command() -> str:
    """configurable-http-proxy, installed from npm into the cache the first time."""
    folder = CACHE / f"proxy-{PROXY_VERSION}"
    command = folder / "node_modules" / ".bin" / "configurable-http-proxy"
    if not command.exists():
        subprocess.run(["npm", "install", "--prefix", str(folder), "--no-fund", "--no-audit",
                        f"configurable-http-proxy@{PROXY_VERSION}"], check=True,
                       capture_output=True, timeout=600)
    return str(command)


def single_user_env() -> Path:
    """deploy/'s single-user environment, made once per version of its files and of the
    course's dependencies (about a minute of processor), then given this clone's course
    package and its server settings (a few seconds), as deploy/README.md says to update
    the course on a hub."""
    made_by = [(DEPLOY / name).read_bytes() for name in ("requirements.txt",
                                                         "single_user_env.sh")]
    project = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    made_by.append(project.split("dependencies = [", 1)[1].split("]", 1)[0].encode())
    key = hashlib.sha256(b"".join(made_by)).hexdigest()[:12]
    env = CACHE / f"hub-env-{key}"
    if not (env / "bin" / "jupyterhub-singleuser").exists():
        shutil.rmtree(env, ignore_errors=True)
        CACHE.mkdir(parents=True, exist_ok=True)
        subprocess.run(["bash", str(DEPLOY / "single_user_env.sh"), str(env), str(ROOT)],
                       check=True, capture_output=True, timeout=1500)
    stamp, course = env / "ccd-course.sha256", course_digest()
    if not stamp.exists() or stamp.read_text() != course:  # `prepare` installed it already
        subprocess.run([str(env / "bin" / "python"), "-m", "pip", "install", "-q",
                        "--no-deps", "--force-reinstall", str(ROOT)], check=True,
                       capture_output=True, timeout=600)
        subprocess.run([str(env / "bin" / "python"), "-m", "ccd", "server-config",  # its own
                        str(env / "etc" / "jupyter" / "jupyter_server_config.json")],
                       check=True, capture_output=True, timeout=120)
        subprocess.run(["chmod", "-R", "a+rX", str(env)], check=True)
        stamp.write_text(course)
    return env


def course_digest() -> str:
    """A digest of what pip installs from this clone (the package and pyproject.toml): the
    environment is given the course again only when it changed (pip takes ~12 s of CPU)."""
    files = [ROOT / "pyproject.toml", *sorted(
        path for path in (ROOT / "ccd").rglob("*")
        if path.is_file() and "__pycache__" not in path.parts)]
    digest = hashlib.sha256()
    for path in files:
        digest.update(str(path.relative_to(ROOT)).encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def prepare() -> str:
    """Install what the hub test needs before the tests run (`.ci/run` calls it, so the
    minute of installing is not counted as the tests' time); say what was done."""
    reason = why_no_hub()
    if reason:
        return f"no hub test here: {reason}"
    return f"hub test ready: {proxy_command()}, {single_user_env()}"


def make_user(name: str) -> pwd.struct_passwd:
    """A new Unix user with a home (an old one of the same name is removed first)."""
    remove_user(name)
    subprocess.run(["useradd", "--create-home", "--shell", "/bin/bash", name], check=True,
                   capture_output=True)
    return pwd.getpwnam(name)


def remove_user(name: str) -> None:
    try:
        pwd.getpwnam(name)
    except KeyError:
        return
    end_processes(name)
    subprocess.run(["userdel", "--remove", name], capture_output=True)


def end_processes(name: str) -> None:
    """Kill every process of the test's user `name` (their server and its kernels): the hub
    then stops at once, without waiting on each server's own shutdown."""
    subprocess.run(["pkill", "-KILL", "-u", name], capture_output=True)


def as_user(name: str, command: list[str], cwd: Path, env: Path,
            timeout: float = 600) -> subprocess.CompletedProcess:
    """Run `command` as the Unix user `name`, in `cwd`, with the single-user environment."""
    home = pwd.getpwnam(name).pw_dir
    path = f"{env}/bin:/usr/bin:/bin"
    return subprocess.run(["runuser", "-u", name, "--", "env", f"HOME={home}", f"PATH={path}",
                           f"USER={name}", *command], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout)


@dataclass
class Hub:
    """A running hub: its address, the token of the test's service, its process."""

    url: str
    token: str
    process: subprocess.Popen
    log: Path

    def api(self, method: str, path: str, **options) -> requests.Response:
        """Call the hub's REST API (``/hub/api/…``) as the test's service."""
        return requests.request(method, f"{self.url}/hub/api/{path}", timeout=60,
                                headers={"Authorization": f"token {self.token}"}, **options)

    def server(self, user: str, method: str, path: str, **options) -> requests.Response:
        """Call `user`'s own server (``/user/<user>/<path>``), through the hub's proxy."""
        return requests.request(method, f"{self.url}/user/{user}/{path}", timeout=600,
                                headers={"Authorization": f"token {self.token}"}, **options)

    def spawn(self, users: list[str]) -> None:
        """Ask the hub to start the servers of `users`, without waiting: they start side by
        side while the test goes on (:meth:`wait_ready` waits for them)."""
        for user in users:
            started = self.api("POST", f"users/{user}/server")
            assert started.status_code in (201, 202), started.text

    def wait_ready(self, users: list[str], wait: float = 600) -> None:
        """Wait until the hub says each server of `users` is ready (polled every 0.2 s).

        A server the hub gave up on is asked for once more (a start that failed once on a
        busy machine, its log printed); a second failure fails the test, with the log."""
        deadline = time.monotonic() + wait
        waiting, asked_again = list(users), set()
        while waiting and time.monotonic() < deadline:
            user = waiting[0]
            server = self.api("GET", f"users/{user}").json().get("servers", {}).get("")
            if server is None:  # neither starting nor ready: the hub gave up on it
                gave_up = f"the hub did not start {user}'s server:\n{self.log_lines()}"
                assert user not in asked_again, gave_up
                print(gave_up, "\nasked once more", file=sys.stderr)
                asked_again.add(user)
                self.spawn([user])
            elif server.get("ready"):
                waiting.pop(0)
            else:
                time.sleep(0.2)
        assert not waiting, f"no server for {waiting} in {wait} s:\n{self.log_lines()}"

    def log_lines(self, last: int = 60) -> str:
        """The hub's last `last` log lines but the routine ones (the test's polling, the
        servers' activity reports): what a failure is read from."""
        routine = re.compile(r"\] 20\d (GET|POST) /hub/api/users/")
        lines = [line for line in self.log.read_text(errors="replace").splitlines()
                 if not routine.search(line)]
        return "\n".join(lines[-last:])

    def stop(self) -> None:
        self.process.terminate()
        try:
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()


TEST_CONFIG = """
c = get_config()  # noqa: F821
load_subconfig({deploy!r})
# What only a test sets: ports on 127.0.0.1, its own files, its users, an authenticator it
# drives (any password), a service token to call the hub's API and the users' servers, and
# JupyterLab's state open to the browser test.
c.JupyterHub.ip = "127.0.0.1"
c.JupyterHub.port = {port}
c.JupyterHub.hub_port = {hub_port}
c.ConfigurableHTTPProxy.api_url = "http://127.0.0.1:{proxy_port}"
c.ConfigurableHTTPProxy.command = [{proxy!r}]
c.JupyterHub.db_url = "sqlite:///{folder}/jupyterhub.sqlite"
c.JupyterHub.cookie_secret_file = "{folder}/cookie_secret"
c.JupyterHub.pid_file = "{folder}/jupyterhub.pid"
c.JupyterHub.authenticator_class = "dummy"
c.Authenticator.allowed_users = {users!r}
c.Authenticator.admin_users = {{{teacher!r}}}
c.JupyterHub.services = [{{"name": "course-test", "api_token": {token!r}}}]
c.JupyterHub.load_roles = [{{"name": "course-test", "services": ["course-test"],
    "scopes": ["admin:users", "admin:servers", "access:servers", "read:users"]}}]
c.Spawner.http_timeout = 180
# The API answers a server's start at once (202) and the test polls, so that the servers
# start side by side (zero-to-jupyterhub sets the same; the default waits up to 10 s each).
c.JupyterHub.tornado_settings = {{"slow_spawn_timeout": 0}}
c.Spawner.args = ["--LabApp.expose_app_in_browser=True"]  # the browser test reads JupyterLab
c.Spawner.start_timeout = 240
"""


def start_hub(folder: Path, teacher: str, users: set[str], env: Path) -> Hub:
    """The hub of deploy/jupyterhub_config.py on 127.0.0.1, with the test's settings."""
    port, token = free_port(), hashlib.sha256(os.urandom(16)).hexdigest()
    config = folder / "jupyterhub_config.py"
    config.write_text(TEST_CONFIG.format(
        deploy=str(DEPLOY / "jupyterhub_config.py"), port=port, hub_port=free_port(),
        proxy_port=free_port(), proxy=proxy_command(), folder=folder, users=users,
        teacher=teacher, token=token), encoding="utf-8")
    log = folder / "hub.log"
    with log.open("w") as output:  # the hub writes it; the test reads it on a failure
        process = subprocess.Popen([str(env / "bin" / "python"), "-m", "jupyterhub", "-f",
                                    str(config)],  # the hub of deploy/requirements.txt
                                   cwd=folder, stdout=output, stderr=subprocess.STDOUT,
                                   env={**os.environ, "CCD_COURSE_ENV": str(env)})
    hub = Hub(f"http://127.0.0.1:{port}", token, process, log)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and process.poll() is None:
        try:
            if hub.api("GET", "").ok:
                return hub
        except requests.ConnectionError:
            pass
        time.sleep(0.2)
    hub.stop()
    raise AssertionError(f"the hub did not start:\n{hub.log_lines()}")


def logged_in(hub: Hub, user: str) -> requests.Session:
    """A session logged in to the hub as `user` through its login form (the test's
    authenticator takes any password)."""
    session = requests.Session()
    session.get(f"{hub.url}/hub/login", timeout=60)
    done = session.post(f"{hub.url}/hub/login", timeout=120,
                        data={"username": user, "password": "any",
                              "_xsrf": session.cookies.get("_xsrf", "")})
    assert done.ok, (done.status_code, done.text[:500])
    return session


def notebook_of(hub: Hub, user: str, path: str) -> dict:
    """The notebook at `path` of `user`'s home, read through their server's contents API."""
    got = hub.server(user, "GET", f"api/contents/{path}", params={"content": 1})
    assert got.ok, (path, got.status_code, got.text[:500])
    return got.json()["content"]


def write_notebook(hub: Hub, user: str, path: str, notebook: dict) -> None:
    put = hub.server(user, "PUT", f"api/contents/{path}",
                     data=json.dumps({"type": "notebook", "format": "json",
                                      "content": notebook}))
    assert put.ok, (path, put.status_code, put.text[:500])


def assignments(hub: Hub, user: str, action: str, course: str, assignment: str) -> list:
    """What the Assignments tab calls: ``POST /assignments/<action>`` of nbgrader's
    server extension on `user`'s server; returns the assignments it then lists."""
    done = hub.server(user, "POST", f"assignments/{action}",
                      data={"course_id": course, "assignment_id": assignment})
    assert done.ok, (user, action, done.status_code, done.text[:500])
    answer = done.json()
    assert not (isinstance(answer, dict) and answer.get("success") is False), answer
    return answer["value"] if isinstance(answer, dict) else answer
