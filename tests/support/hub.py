"""A real JupyterHub on this machine, for the hub tests (``tests/hub/``) and ``make bench``'s hub
rows: JupyterHub from PyPI, its proxy configurable-http-proxy from npm (``tests/hub/proxy``,
installed by ``npm ci --prefix tests/hub/proxy``), the local-process spawner, loopback only.

It runs this repository's recipe: the hub loads ``deploy/jupyterhub_config.py`` and then changes
only what a test must (where it listens, the spawner, the authenticator, where homes are), and
every single-user server reads ``deploy/jupyter_server_config.json`` from its Jupyter config path
(``JUPYTER_CONFIG_PATH``, as an image's ``{sys.prefix}/etc/jupyter`` would hold it).

- Homes in a short temporary folder (``/tmp/p3h-XXXXXXXX/h/<user>``), the Jupyter runtime
  folders under ``.../r`` (the recipe's ``RUNTIME_ROOT``): a kernel's ipc socket path stays far
  below Linux's 107 bytes.
- Free loopback ports for the proxy, its API and the hub; ``DummyAuthenticator`` with a random
  password for every user (never anywhere but in tests).
- Users created through the REST API by a service token of the harness's own (``admin:users``,
  ``admin:servers``, ``tokens``, reading the services); the instructor's token has only the
  recipe's instructor scopes (:data:`INSTRUCTOR_SCOPES`, read from the recipe).
- Every process carries the test run's id and the hub's own (``PLANAR3R_RUN_IDS``, through the
  spawner's and the services' environment): :meth:`Hub.stop` stops the hub (which stops the
  servers and the proxy), then by pid whatever of the hub's id is still running
  (``reaper.reap``), whatever ended the test.

Deadlines are the reference machine's figures stretched by the pace factor; nothing waits a fixed
time. By hand, from ``tests/``::

    from support.hub import Hub
    hub = Hub.start(students=3); hub.start_servers(hub.students); ...; hub.stop()
"""

from __future__ import annotations

import concurrent.futures
import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.parse
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

from . import pace, reaper
from .browser import NOT_ANSWERING

ROOT = Path(__file__).resolve().parents[2]
DEPLOY = ROOT / "deploy"
HUB_CONFIG = DEPLOY / "jupyterhub_config.py"
SERVER_CONFIG = DEPLOY / "jupyter_server_config.json"
NOTEBOOKS = ROOT / "notebooks"
#: configurable-http-proxy, at the version tests/hub/proxy/package-lock.json pins.
PROXY_DIR = ROOT / "tests" / "hub" / "proxy"
PROXY = PROXY_DIR / "node_modules" / ".bin" / "configurable-http-proxy"
HOW_TO_GET_PROXY = ("configurable-http-proxy is not installed: npm ci --prefix tests/hub/proxy "
                    "--no-audit --no-fund (npm from Debian: apt-get install npm)")

#: Deadlines on the reference machine (stretched by the pace factor): the hub up, one server
#: ready when many start at once (the issue measured up to 96 s for 40 at once on 2 cores, at a
#: pace of about 3), the hub's API answering.
HUB_START_TIMEOUT = 60.0
SERVER_READY_TIMEOUT = 120.0
API_TIMEOUT = 30.0
#: The instructor's user name (the recipe's INSTRUCTORS is replaced by this one).
INSTRUCTOR = "instructor"


def _recipe_value(name: str):
    """A constant of ``deploy/jupyterhub_config.py`` (a literal), read without running it."""
    import ast

    tree = ast.parse(HUB_CONFIG.read_text())
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else \
            [node.target] if isinstance(node, ast.AnnAssign) else []
        if any(isinstance(t, ast.Name) and t.id == name for t in targets):
            return ast.literal_eval(node.value)
    raise KeyError(f"{name} is not assigned a literal in {HUB_CONFIG}")


#: The scopes of the instructor's role in the recipe: what the course commands may do.
INSTRUCTOR_SCOPES: list[str] = _recipe_value("INSTRUCTOR_SCOPES")


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def proxy_or_skip() -> str:
    """The proxy's executable, or a skip saying how to install it (a failure in CI, where
    ``PLANAR3R_REQUIRE_BROWSER=1``: CI installs everything the suite needs)."""
    if PROXY.exists():
        return str(PROXY)
    import pytest

    if os.environ.get("PLANAR3R_REQUIRE_BROWSER", "") not in ("", "0"):
        pytest.fail(HOW_TO_GET_PROXY, pytrace=False)
    pytest.skip(HOW_TO_GET_PROXY)


class HubError(AssertionError):
    """The hub or a server did not do what was asked (in time): says what, with the log's end."""


@dataclass
class Response:
    status: int
    body: bytes
    headers: dict[str, str]

    def json(self):
        return json.loads(self.body or b"null")


def request(method: str, url: str, token: str | None = None, body=None,
            timeout: float | None = None, headers: dict[str, str] | None = None) -> Response:
    """One HTTP request (``body``: JSON-able, or bytes); the response whatever its status."""
    data = body if isinstance(body, bytes) or body is None else json.dumps(body).encode()
    sent = {"Content-Type": "application/json"} if data is not None else {}
    if token:
        sent["Authorization"] = f"token {token}"
    sent.update(headers or {})
    req = urllib.request.Request(url, data=data, method=method, headers=sent)
    try:
        with urllib.request.urlopen(req, timeout=timeout or pace.seconds(API_TIMEOUT)) as answer:
            return Response(answer.status, answer.read(), dict(answer.headers))
    except urllib.error.HTTPError as error:
        return Response(error.code, error.read(), dict(error.headers or {}))


@dataclass
class Hub:
    """A running hub: its public URL (the proxy's) and everything a test needs to drive it."""

    base: Path
    url: str  # http://127.0.0.1:PORT/ (the proxy: what a browser and the course commands use)
    process: subprocess.Popen
    log: Path
    run_id: str
    service_token: str  # the harness's own: admin:users, admin:servers, tokens
    students: list[str]
    password: str  # every user's (DummyAuthenticator's one password)
    instructor: str = INSTRUCTOR
    instructor_token: str = ""
    _stopped: bool = field(default=False, repr=False)

    # -- starting ----------------------------------------------------------------------------------
    #: The course's repository for nbgitpuller: ``file://`` URL of a git repository of this
    #: working tree's notebooks (the recipe's COURSE_REPO is GitHub, which CI cannot reach).
    course_repo: str = ""

    @classmethod
    def start(cls, students: int = 10, base: Path | None = None, prefix: str = "p3h-",
              extra_config: str = "") -> Hub:
        """A hub with ``students`` users ``s01``, ``s02``, ... and the instructor, all with the
        one password :attr:`password`; the instructor's token made. ``base``: a short folder
        (default: a new one in /tmp). ``extra_config``: Python appended to the hub's config."""
        proxy = proxy_or_skip() if "pytest" in sys.modules else str(PROXY)
        base = Path(tempfile.mkdtemp(prefix=prefix, dir="/tmp")) if base is None else base
        run_id = secrets.token_hex(6)
        names = [f"s{i:02d}" for i in range(1, students + 1)]
        password = secrets.token_urlsafe(12)
        service_token = secrets.token_hex(32)
        port, hub_port, api_port = free_port(), free_port(), free_port()
        url = f"http://127.0.0.1:{port}/"
        (base / "h").mkdir(parents=True, exist_ok=True)
        (base / "r").mkdir(exist_ok=True)
        etc = base / "etc" / "jupyter"
        etc.mkdir(parents=True, exist_ok=True)
        # as an image installs it: the file itself, in a folder of the Jupyter config path
        shutil.copyfile(SERVER_CONFIG, etc / "jupyter_server_config.json")
        (base / "passwords.json").write_text(json.dumps({"password": password}))
        course_repo = make_course_repo(base / "course")
        config = base / "jupyterhub_config.py"
        config.write_text(_config(base=base, url=url, hub_port=hub_port, api_port=api_port,
                                  proxy=proxy, service_token=service_token,
                                  allowed=[*names, INSTRUCTOR], course_repo=course_repo)
                          + extra_config)
        env = dict(os.environ)
        for variable in ("MPLBACKEND", "PLANAR3R_UNDER_TEST", "JUPYTER_TOKEN",
                         "JUPYTERHUB_API_TOKEN", "JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR",
                         "JUPYTER_RUNTIME_DIR", "JUPYTER_CONFIG_PATH"):
            env.pop(variable, None)
        ids = [i for i in env.get(reaper.ENV, "").split(":") if i]
        env[reaper.ENV] = ":".join([*ids, run_id])
        env["PLANAR3R_RUNTIME_ROOT"] = str(base / "r")
        env["PLANAR3R_HUB_ETC"] = str(etc)
        env["PYTHONUNBUFFERED"] = "1"
        env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
        log = base / "jupyterhub.log"
        with open(log, "wb") as out:
            process = subprocess.Popen(
                [sys.executable, "-m", "jupyterhub", "-f", str(config)], cwd=base, env=env,
                stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                start_new_session=True, preexec_fn=_stopped_with_parent)
        hub = cls(base=base, url=url, process=process, log=log, run_id=run_id,
                  service_token=service_token, students=names, password=password,
                  course_repo=course_repo)
        try:
            hub._wait_up()
            hub.create_users([*names, INSTRUCTOR])
            hub.instructor_token = hub.new_token(INSTRUCTOR, INSTRUCTOR_SCOPES,
                                                 note="planar3r course commands (tests)")
        except BaseException:
            hub.stop()
            raise
        return hub

    def _wait_up(self) -> None:
        deadline = time.monotonic() + pace.seconds(HUB_START_TIMEOUT)
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise HubError(f"jupyterhub exited with {self.process.returncode}:\n"
                               f"{self.log_tail()}")
            try:
                if request("GET", self.api("")).status == 200:
                    return
            except NOT_ANSWERING:
                pass
            time.sleep(0.2)
        raise HubError(pace.describe() + f": the hub did not answer within "
                       f"{pace.seconds(HUB_START_TIMEOUT):.0f} s:\n{self.log_tail()}")

    # -- the REST API ------------------------------------------------------------------------------
    def api(self, path: str) -> str:
        """The hub API's URL of ``path`` (e.g. ``"users"``), through the proxy."""
        return urllib.parse.urljoin(self.url, "hub/api/" + path.lstrip("/"))

    def call(self, method: str, path: str, body=None, token: str | None = None,
             expect: tuple[int, ...] = (200, 201, 202, 204)):
        """A hub API call with the harness's token (or ``token``); its JSON answer, or a
        :class:`HubError` when the status is not one of ``expect``."""
        answer = request(method, self.api(path), token or self.service_token, body)
        if answer.status not in expect:
            raise HubError(f"{method} {path}: HTTP {answer.status} {answer.body[:500]!r}")
        return answer.json() if answer.body else None

    def create_users(self, names: list[str]) -> None:
        self.call("POST", "users", {"usernames": list(names)}, expect=(201, 409))

    def new_token(self, user: str, scopes: list[str], note: str = "") -> str:
        """A new API token of ``user`` with exactly ``scopes`` (a day long)."""
        made = self.call("POST", f"users/{user}/tokens",
                         {"scopes": list(scopes), "note": note, "expires_in": 86400})
        return made["token"]

    def user_model(self, name: str) -> dict:
        return self.call("GET", f"users/{name}")

    def server_model(self, name: str) -> dict | None:
        """The user's default server's model, None if it is not running nor starting."""
        return self.user_model(name).get("servers", {}).get("")

    def start_servers(self, names: list[str], wait: bool = True) -> dict[str, float]:
        """Ask the hub to start each user's server, all at once from one thread per user (as a
        login storm's browsers do: the hub answers a request when its server is up, or after
        10 s), and, with ``wait``, until every one is ready; the seconds each took."""
        with concurrent.futures.ThreadPoolExecutor(max(1, len(names))) as pool:
            asked = dict(pool.map(lambda name: (name, self._ask_start(name)), names))
        return self.wait_ready(names, asked) if wait else {}

    def _ask_start(self, name: str) -> float:
        when = time.monotonic()
        self.call("POST", f"users/{name}/server", expect=(201, 202, 400))
        return when

    def wait_ready(self, names: list[str], since: dict[str, float] | None = None,
                   timeout: float | None = None) -> dict[str, float]:
        """Until every server of ``names`` is ready (the hub's model says so and the server
        answers through the proxy); the seconds since ``since[name]`` (or now) for each."""
        start = time.monotonic()
        since = since or {name: start for name in names}
        timeout = pace.seconds(SERVER_READY_TIMEOUT) if timeout is None else timeout
        waiting, took = set(names), {}
        while waiting:
            users = {user["name"]: user for user in self.call("GET", "users")}
            for name in sorted(waiting):
                user = users.get(name, {})
                model = user.get("servers", {}).get("")
                if model and model.get("ready") and self._server_answers(name):
                    took[name] = time.monotonic() - since[name]
                    waiting.discard(name)
                elif model is None and not user.get("pending"):
                    raise HubError(f"{name}'s server is not starting (stopped, or failed):\n"
                                   f"{self.log_tail()}")
            if waiting and time.monotonic() - start > timeout:
                raise HubError(pace.describe() + f": after {timeout:.0f} s the servers of "
                               f"{sorted(waiting)} are not ready ({len(took)} are):\n"
                               f"{self.log_tail()}")
            if waiting:
                time.sleep(0.25)
        return took

    def _server_answers(self, name: str) -> bool:
        try:
            return request("GET", self.server_url(name, "api/status"),
                           self.instructor_token or None).status == 200
        except NOT_ANSWERING:
            return False

    def stop_servers(self, names: list[str], wait: bool = True) -> None:
        """Ask the hub to stop each user's server, all at once; with ``wait``, until stopped."""
        with concurrent.futures.ThreadPoolExecutor(max(1, len(names))) as pool:
            list(pool.map(lambda name: self.call("DELETE", f"users/{name}/server",
                                                 expect=(202, 204, 400)), names))
        deadline = time.monotonic() + pace.seconds(SERVER_READY_TIMEOUT)
        left = set(names)
        while wait and left:
            users = {user["name"]: user for user in self.call("GET", "users")}
            left = {name for name in left
                    if users[name].get("servers", {}).get("") or users[name].get("pending")}
            if left and time.monotonic() > deadline:
                raise HubError(pace.describe() + f": the servers of {sorted(left)} did not "
                               f"stop:\n{self.log_tail()}")
            if left:
                time.sleep(0.25)

    # -- a user's server ---------------------------------------------------------------------------
    def server_url(self, name: str, path: str = "") -> str:
        """``http://127.0.0.1:PORT/user/NAME/PATH``: the user's server through the proxy."""
        return urllib.parse.urljoin(self.url, f"user/{name}/{path.lstrip('/')}")

    def server_token(self, name: str) -> str:
        """A token that reaches ``name``'s server's API: the instructor's (``access:servers``);
        ``name``'s own for the instructor."""
        return self.instructor_token

    def pull_course(self, name: str) -> list[dict]:
        """What the recipe's link does at a student's first login, through the API: nbgitpuller
        pulls the course into ``~/planar3r`` of ``name``'s (running) server; its events."""
        query = urllib.parse.urlencode({"repo": self.course_repo, "branch": COURSE_BRANCH,
                                        "targetpath": COURSE_TARGET})
        answer = request("GET", self.server_url(name, f"git-pull/api?{query}"),
                         self.instructor_token, timeout=pace.seconds(SERVER_READY_TIMEOUT))
        events = [json.loads(line[len("data:"):]) for line in
                  answer.body.decode(errors="replace").splitlines() if line.startswith("data:")]
        if answer.status != 200 or not events or events[-1].get("phase") != "finished":
            raise HubError(f"nbgitpuller did not pull the course into {name}'s home: HTTP "
                           f"{answer.status}, {events[-3:]}")
        return events

    def kernel_client(self, name: str, kernel: str, timeout: float | None = None):
        """A client of kernel ``kernel`` of ``name``'s server, over the sockets its connection
        file (in the recipe's runtime folder) names, once the kernel has answered a
        ``kernel_info`` request: a ``jupyter_client.BlockingKernelClient``, channels started
        (``stop_channels()`` when done)."""
        from jupyter_client import BlockingKernelClient

        timeout = pace.seconds(60) if timeout is None else timeout
        connection = self.runtime_dir(name) / f"kernel-{kernel}.json"
        deadline = time.monotonic() + timeout
        while not connection.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        client = BlockingKernelClient(connection_file=str(connection))
        client.load_connection_file()
        client.start_channels()
        # not client.wait_for_ready(): without a kernel manager it takes a heartbeat not yet
        # beating (a busy machine) for a dead kernel
        while True:
            asked = client.kernel_info()
            try:
                while True:
                    reply = client.get_shell_msg(timeout=min(2.0, max(0.1, deadline -
                                                                      time.monotonic())))
                    if reply["parent_header"].get("msg_id") == asked:
                        return client
            except Exception:  # queue.Empty: ask again until the deadline
                if time.monotonic() > deadline:
                    client.stop_channels()
                    raise HubError(pace.describe() + f": kernel {kernel} of {name} did not "
                                   f"answer within {timeout:.0f} s") from None

    def home(self, name: str) -> Path:
        return self.base / "h" / name

    def runtime_dir(self, name: str) -> Path:
        """Where the recipe puts ``name``'s Jupyter runtime folder (connection files, sockets)."""
        import hashlib

        return self.base / "r" / hashlib.sha256(name.encode()).hexdigest()[:16]

    def server_pids(self) -> dict[int, str]:
        """Every live process of this hub (hub, proxy, services, servers, kernels): pid ->
        command line."""
        return reaper.processes(self.run_id)

    # -- in Chromium -------------------------------------------------------------------------------
    def log_in(self, page, name: str, next_path: str = "") -> None:
        """Log ``name`` in through the hub's login form in ``page`` (a Playwright page), as a
        student does; until the hub has sent the browser on (to ``next_path`` under the user's
        server, if given, else wherever the hub sends them)."""
        query = f"?next={urllib.parse.quote('/user/' + name + '/' + next_path)}" \
            if next_path else ""
        page.goto(urllib.parse.urljoin(self.url, "hub/login") + query)
        page.locator("#username_input").fill(name)
        page.locator("#password_input").fill(self.password)
        page.locator("#login_submit").click()
        page.wait_for_url(re.compile(rf"/user/{re.escape(name)}/|/hub/spawn"),
                          timeout=pace.ms(SERVER_READY_TIMEOUT * 1000))

    # -- the end -----------------------------------------------------------------------------------
    def log_tail(self, lines: int = 40) -> str:
        try:
            return "\n".join(self.log.read_text(errors="replace").splitlines()[-lines:])
        except OSError:
            return "(no log)"

    def stop(self) -> dict[int, str]:
        """SIGTERM to the hub (it stops every server and the proxy), then SIGTERM and SIGKILL,
        by pid, to whatever of this hub's run is still running; the temporary folder removed.
        Returns what had to be stopped by pid."""
        if self._stopped:
            return {}
        self._stopped = True
        if self.process.poll() is None:
            try:
                self.process.send_signal(signal.SIGTERM)
                self.process.wait(pace.seconds(30))
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(10)
        left = reaper.reap(self.run_id, grace=pace.seconds(5))
        shutil.rmtree(self.base, ignore_errors=True)
        return left


#: Where nbgitpuller puts the course in a home, and the branch it pulls (the recipe's).
COURSE_TARGET = "planar3r"
COURSE_BRANCH: str = _recipe_value("COURSE_BRANCH")


def default_url(repo: str) -> str:
    """The recipe's ``Spawner.default_url`` (the nbgitpuller link) with another repository."""
    return "/git-pull?" + urllib.parse.urlencode(
        {"repo": repo, "branch": _recipe_value("COURSE_BRANCH"), "targetpath": COURSE_TARGET,
         "urlpath": _recipe_value("FIRST_PAGE")})


def make_course_repo(folder: Path) -> str:
    """A git repository in ``folder`` holding this working tree's ``notebooks/`` (as the course's
    repository does), one commit on ``main``; its ``file://`` URL."""
    shutil.copytree(NOTEBOOKS, folder / "notebooks",
                    ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"))
    git = ["git", "-C", str(folder), "-c", "user.name=planar3r tests",
           "-c", "user.email=tests@planar3r.invalid", "-c", "commit.gpgsign=false"]
    for argv in (["init", "-q", "-b", COURSE_BRANCH], ["add", "-A"],
                 ["commit", "-q", "-m", "the course"]):
        subprocess.run(git + argv, check=True, capture_output=True)
    return folder.as_uri()


def _stopped_with_parent() -> None:
    """In the hub's process before it runs: SIGTERM when the process that started it dies, even
    by SIGKILL (Linux's PR_SET_PDEATHSIG)."""
    if sys.platform.startswith("linux"):
        import ctypes

        try:
            ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)
        except (OSError, AttributeError):
            pass


def _config(*, base: Path, url: str, hub_port: int, api_port: int, proxy: str,
            service_token: str, allowed: list[str], course_repo: str) -> str:
    """The test hub's config: the recipe, then what a test changes."""
    from .browser import LAB_SETTINGS  # JupyterLab's settings for a robot

    return f'''# written by tests/support/hub.py: the recipe, then what a test must change
import json, os
from pathlib import Path

c = get_config()  # noqa: F821
BASE = Path({str(base)!r})
load_subconfig({str(HUB_CONFIG)!r})  # noqa: F821

# servers as local processes, homes under BASE/h; DummyAuthenticator (below)
c.JupyterHub.spawner_class = "jupyterhub.spawner.SimpleLocalProcessSpawner"
c.JupyterHub.authenticator_class = "dummy"

c.JupyterHub.bind_url = {url!r}
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = {hub_port}
c.ConfigurableHTTPProxy.api_url = "http://127.0.0.1:{api_port}"
c.ConfigurableHTTPProxy.command = [{proxy!r}]
c.JupyterHub.db_url = f"sqlite:///{{BASE / 'jupyterhub.sqlite'}}"
c.JupyterHub.cookie_secret_file = str(BASE / "jupyterhub_cookie_secret")
c.JupyterHub.pid_file = str(BASE / "jupyterhub.pid")
c.ConfigurableHTTPProxy.pid_file = str(BASE / "proxy.pid")
c.JupyterHub.cleanup_servers = True

# the local-process spawner: we run as root, so the servers need --allow-root
c.SimpleLocalProcessSpawner.home_dir_template = str(BASE / "h" / "{{username}}")
c.Spawner.ip = "127.0.0.1"
c.Spawner.cmd = [{str(Path(sys.executable).parent / "jupyterhub-singleuser")!r}]
c.Spawner.args = ["--allow-root", "--LabApp.news_url=None",
                  "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"]
# the recipe's nbgitpuller link, from the course's repository as a local one (CI has no GitHub)
c.Spawner.default_url = {default_url(course_repo)!r}
RUN_IDS = os.environ["PLANAR3R_RUN_IDS"]
c.Spawner.environment.update({{
    "PLANAR3R_RUN_IDS": RUN_IDS,  # tests/reaper.py stops whatever is left by it
    "JUPYTER_CONFIG_PATH": os.environ["PLANAR3R_HUB_ETC"],  # deploy/jupyter_server_config.json
    "PYTHONUNBUFFERED": "1",
}})
LAB_SETTINGS = {LAB_SETTINGS!r}


def _home(spawner):
    """Each home as a student's first login finds it, JupyterLab's settings for a robot in it."""
    home = Path(spawner.home_dir)
    for plugin, settings in LAB_SETTINGS.items():
        path = home / ".jupyter" / "lab" / "user-settings" / f"{{plugin}}.jupyterlab-settings"
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.exists():
            path.write_text(json.dumps(settings))


_recipe_hook = c.Spawner.pre_spawn_hook


def _pre_spawn(spawner):
    _home(spawner)
    _recipe_hook(spawner)


c.Spawner.pre_spawn_hook = _pre_spawn
for service in c.JupyterHub.services:
    service.setdefault("environment", {{}})["PLANAR3R_RUN_IDS"] = RUN_IDS

# DummyAuthenticator (tests only): one password, these users only
c.DummyAuthenticator.password = json.loads((BASE / "passwords.json").read_text())["password"]
c.Authenticator.allow_all = False
c.Authenticator.allowed_users = set({allowed!r})

# the instructor of the recipe's role is ours; the harness's own service creates the users
for role in c.JupyterHub.load_roles:
    if role["name"] == "instructor":
        role["users"] = [{INSTRUCTOR!r}]
c.JupyterHub.load_roles.append({{
    "name": "planar3r-tests",
    "scopes": ["admin:users", "admin:servers", "tokens", "list:services", "read:services"],
    "services": ["planar3r-tests"]}})
c.JupyterHub.services.append({{"name": "planar3r-tests", "api_token": {service_token!r}}})
'''


def percentile(values: list[float], q: float) -> float:
    """The ``q``-th percentile (0-100) of ``values``, linearly interpolated."""
    ordered = sorted(values)
    if not ordered:
        return float("nan")
    rank = (len(ordered) - 1) * q / 100
    low = int(rank)
    high = min(low + 1, len(ordered) - 1)
    return ordered[low] + (ordered[high] - ordered[low]) * (rank - low)
