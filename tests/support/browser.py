"""What the browser tests share: finding Chromium, starting Voila and JupyterLab on 127.0.0.1 in an
isolated Jupyter environment, and reading an explorer (sliders, live figure, readout) on a page.

The fixtures in ``conftest.py`` are thin wrappers around these functions, so the servers can also
be started by hand when a test needs debugging (from ``tests/``)::

    from pathlib import Path
    from support.browser import NOTEBOOKS, isolated_env, start_voila
    server = start_voila(NOTEBOOKS, isolated_env(Path("/tmp/x")), Path("/tmp/x"))
    print(server.url("voila/render/01_workspaces.ipynb")); ...; server.stop()
"""

from __future__ import annotations

import base64
import contextlib
import http.client
import io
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
import urllib.request
from dataclasses import dataclass
from pathlib import Path

from support import pace

ROOT = Path(__file__).resolve().parents[2]
#: What asking a starting server raises while it does not answer yet (a refused connection, a
#: time-out: OSErrors, urllib's URLError too), or answers half (a connection closed before its
#: status line: http.client.BadStatusLine, seen once in CI while a server started).
NOT_ANSWERING = (OSError, http.client.HTTPException)
NOTEBOOKS = ROOT / "notebooks"
#: Screenshots of every notebook's interactive section, kept for people to look at (git-ignored).
SCREENSHOTS = ROOT / "artifacts" / "screenshots"

#: Debian's Chromium, driven by Playwright; browser downloads (``playwright install``) are never
#: needed. The flags keep a headless browser quiet and offline in a container.
CHROMIUM_ARGS = [
    "--no-sandbox", "--disable-gpu", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
    "--disable-dev-shm-usage",
]
HOW_TO_GET_CHROMIUM = (
    "Chromium not found: sudo apt-get install chromium (Debian/Ubuntu; the package is "
    "chromium-browser on older Ubuntu; brew install --cask chromium on macOS), or point "
    "PLANAR3R_CHROMIUM at a Chrome or Chromium executable. The browser tests never download a "
    "browser (no `playwright install`)."
)

#: Deadlines, each a generous figure for the reference machine stretched by this machine's
#: factor (``tests/support/pace.py``: measured once, the exam's double loop against 74.2 ms),
#: so that a machine 5x slower, or busy with another job, waits 5x longer: a server's start, a
#: page's Playwright actions (PLANAR3R_PAGE_TIMEOUT_MS sets the reference figure), a change to
#: show.
SERVER_START_TIMEOUT = pace.seconds(120.0)
PAGE_TIMEOUT_MS = pace.ms(float(os.environ.get("PLANAR3R_PAGE_TIMEOUT_MS", 120_000)))
CHANGE_TIMEOUT_MS = pace.ms(30_000)
#: How long the kernel's connection and the figure stay unchanged before a page counts as
#: settled (:meth:`ExplorerView.wait_settled`), on the reference machine: the browser's side of a
#: frame's round trip (ipympl asks for a frame once it is told to draw) takes a few ms there.
QUIET_S = 0.25


def timing(what: str) -> str:
    """The end of a failure message that depends on time: the deadline's reason, with the
    measured pace."""
    return f"{what}; {pace.describe()}"


LAB_SETTINGS = {
    "@jupyterlab/notebook-extension/tracker": {"autoStartDefaultKernel": True},
    "@jupyterlab/apputils-extension/notification": {"fetchNews": "false",
                                                    "checkForUpdates": False},
}


def browser_required() -> bool:
    """CI (``.ci/run``) sets PLANAR3R_REQUIRE_BROWSER=1: a missing browser fails, never skips."""
    return os.environ.get("PLANAR3R_REQUIRE_BROWSER", "") not in ("", "0")


def chromium_executable() -> str | None:
    """The Chromium to drive: $PLANAR3R_CHROMIUM, Debian's /usr/bin/chromium, or one on PATH."""
    candidates = [os.environ.get("PLANAR3R_CHROMIUM"), "/usr/bin/chromium",
                  shutil.which("chromium"), shutil.which("chromium-browser")]
    for candidate in candidates:
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    return None


def chromium_or_skip() -> str:
    """The Chromium to drive, or a skip saying how to get it (a failure when required)."""
    import pytest

    def unavailable(reason: str) -> None:
        if browser_required():
            pytest.fail(f"{reason}\n(PLANAR3R_REQUIRE_BROWSER=1: the browser tests must run "
                        "here)", pytrace=False)
        pytest.skip(reason)

    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        unavailable("Playwright is not installed: .venv/bin/pip install -r requirements-dev.txt "
                    "(the Python package only; never `playwright install`)")
    path = chromium_executable()
    if path is None:
        unavailable(HOW_TO_GET_CHROMIUM)
    return path


def isolated_env(base: Path) -> dict[str, str]:
    """The environment for the servers: the project's venv, but Jupyter's per-user config, data,
    runtime and JupyterLab settings/workspaces in fresh folders under ``base``, so nothing the
    machine's user configured (themes, extensions settings, open tabs) changes what is tested."""
    env = dict(os.environ)
    # The root conftest sets a non-interactive backend and "under test" for nbval; a kernel
    # started by a server must see what a student's kernel sees.
    env.pop("MPLBACKEND", None)
    env.pop("PLANAR3R_UNDER_TEST", None)
    env.pop("JUPYTER_TOKEN", None)
    folders = {
        "JUPYTER_CONFIG_DIR": "config", "JUPYTER_DATA_DIR": "data",
        "JUPYTER_RUNTIME_DIR": "runtime", "IPYTHONDIR": "ipython",
        "JUPYTERLAB_SETTINGS_DIR": "lab-settings", "JUPYTERLAB_WORKSPACES_DIR": "lab-workspaces",
    }
    for variable, name in folders.items():
        path = base / name
        path.mkdir(parents=True, exist_ok=True)
        env[variable] = str(path)
    # JupyterLab as a student's first start would be, minus what blocks a robot: the kernel
    # starts without asking, and no news or update pop-ups cover the notebook.
    for plugin, settings in LAB_SETTINGS.items():
        path = base / "lab-settings" / f"{plugin}.jupyterlab-settings"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(settings))
    env["JUPYTER_PLATFORM_DIRS"] = "1"
    env["PYTHONUNBUFFERED"] = "1"
    return env


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@dataclass
class Server:
    """A Jupyter server process on 127.0.0.1, in its own process group, with a token."""

    name: str
    port: int
    token: str
    process: subprocess.Popen
    log: Path
    #: A path in the command line of every kernel this server starts (its connection files'
    #: folder): what is left of them when the server is gone is killed by :meth:`stop`.
    kernel_marker: str = ""
    #: Whether ``kernel_marker`` is a folder made for this server only, removed by :meth:`stop`.
    owns_kernel_folder: bool = False

    def url(self, path: str = "", query: str = "") -> str:
        """The address of ``path`` on this server, token included."""
        query = f"{query}&" if query else ""
        return f"http://127.0.0.1:{self.port}/{path.lstrip('/')}?{query}token={self.token}"

    def log_tail(self, lines: int = 40) -> str:
        try:
            return "\n".join(self.log.read_text(errors="replace").splitlines()[-lines:])
        except OSError:
            return "(no log)"

    def wait_ready(self, path: str, timeout: float = SERVER_START_TIMEOUT) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"{self.name} exited with {self.process.returncode}:\n"
                                   f"{self.log_tail()}")
            try:
                with urllib.request.urlopen(self.url(path), timeout=5) as response:
                    if response.status == 200:
                        return
            except NOT_ANSWERING:
                pass
            time.sleep(0.2)
        self.stop()
        raise RuntimeError(timing(f"{self.name} not ready after {timeout:.0f} s") +
                           f":\n{self.log_tail()}")

    def stop(self, timeout: float = 20.0) -> None:
        """SIGTERM to the server's process group (the server shuts its kernels down), then
        SIGKILL to whatever is left of the group."""
        if self.process.poll() is None:
            try:
                os.killpg(self.process.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                self.process.wait(timeout)
            except subprocess.TimeoutExpired:
                pass
        try:
            os.killpg(self.process.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        self.process.wait(5)
        if self.kernel_marker:
            kill_processes_mentioning(self.kernel_marker)
            if self.owns_kernel_folder:
                shutil.rmtree(self.kernel_marker, ignore_errors=True)


def short_kernel_folder(prefix: str = "p3r-") -> Path:
    """A new folder for a server's kernels' connection files and ipc sockets, with a path short
    enough that a socket's (``<folder>/voila_XXXXXXXX/kernel-<uuid>-ipc-<n>``, 65 characters
    more) fits the 107 bytes of a Unix socket address: in the temporary folder if its path is
    short, else in /tmp.

    Kernels on ipc sockets, as ``make present`` and the hub run them, and not on TCP ports: a
    port is picked free by the server, then bound by the kernel a moment later, and with many
    servers starting kernels side by side another process can take it in between (the kernel
    then dies, and Voila waits on it for ever)."""
    root = tempfile.gettempdir() if len(tempfile.gettempdir()) <= 20 else "/tmp"
    return Path(tempfile.mkdtemp(prefix=prefix, dir=root))


#: The options that put a server's kernels on ipc sockets (connection files in a short folder).
IPC_KERNELS = "--KernelManager.transport=ipc"


def kill_processes_mentioning(marker: str, grace: float = 5.0) -> None:
    """SIGTERM, then SIGKILL, the processes whose command line contains ``marker`` (Linux; kernels
    run in sessions of their own, so the server's process group does not hold them)."""
    proc = Path("/proc")
    if not proc.is_dir():
        return

    def matching() -> list[int]:
        pids = []
        for entry in proc.iterdir():
            if entry.name.isdigit() and int(entry.name) != os.getpid():
                try:
                    if marker in (entry / "cmdline").read_bytes().decode(errors="replace"):
                        pids.append(int(entry.name))
                except OSError:
                    pass
        return pids

    deadline = time.monotonic() + grace
    for sig in (signal.SIGTERM, signal.SIGKILL):
        for pid in matching():
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                pass
        while matching() and time.monotonic() < deadline:
            time.sleep(0.1)


def stopped_with_parent() -> None:
    """In a child, before it runs its program (``preexec_fn``): SIGTERM when the process that
    started it dies, even by SIGKILL (Linux's PR_SET_PDEATHSIG; elsewhere nothing)."""
    if sys.platform.startswith("linux"):
        import ctypes

        try:
            ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG = 1
        except (OSError, AttributeError):
            pass


def popen_server(argv: list[str], **kwargs) -> subprocess.Popen:
    """``subprocess.Popen`` for a server: in a session of its own (its process group is what
    :meth:`Server.stop` signals), stopped if the process that starts it dies. Its environment
    carries the run's id (``tests/support/reaper.py``), as do the kernels it starts."""
    return subprocess.Popen(argv, start_new_session=True, preexec_fn=stopped_with_parent,
                            **kwargs)


def start_server(name: str, argv: list[str], *, cwd: Path, env: dict[str, str], logdir: Path,
                 port: int, token: str, ready_path: str, kernel_marker: str = "",
                 owns_kernel_folder: bool = False) -> Server:
    """Start ``argv`` (a server listening on ``port``) and wait until ``ready_path`` answers."""
    log = logdir / f"{name}.log"
    with open(log, "wb") as out:
        process = popen_server(argv, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT,
                               stdin=subprocess.DEVNULL)
    server = Server(name, port, token, process, log, kernel_marker, owns_kernel_folder)
    try:
        server.wait_ready(ready_path)
    except BaseException:  # not ready, or interrupted while waiting: never left running
        server.stop()
        raise
    return server


def presenter_templates():
    """``tools/presenter/templates.py``: the page ``make present`` serves (Voila's lab template
    without its CDN links)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "presenter_templates", ROOT / "tools" / "presenter" / "templates.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def start_voila(root: Path, env: dict[str, str], logdir: Path, *options: str) -> Server:
    """Voila serving the folder ``root`` (its ``voila.json`` applies: it runs there), its page
    the one ``make present`` serves (:func:`presenter_templates`)."""
    port, token = free_port(), secrets.token_hex(16)
    # the kernels' connection files and sockets: all ours, all in one place
    kernels = short_kernel_folder("voila-")
    templates = presenter_templates()
    argv = [sys.executable, "-m", "voila", str(root), "--no-browser", f"--port={port}",
            "--Voila.ip=127.0.0.1", f"--token={token}", IPC_KERNELS,
            f"--Voila.connection_dir_root={kernels}", *templates.voila_options(), *options]
    return start_server("voila", argv, cwd=root, env=templates.page_env(env), logdir=logdir,
                        port=port, token=token, ready_path="", kernel_marker=str(kernels),
                        owns_kernel_folder=True)


def launch_chromium(playwright, executable: str | None = None):
    """Debian's Chromium (``executable``, else :func:`chromium_executable`), headless, with
    :data:`CHROMIUM_ARGS`, from a running ``sync_playwright()``."""
    return playwright.chromium.launch(executable_path=executable or chromium_executable(),
                                      headless=True, args=CHROMIUM_ARGS)


@contextlib.contextmanager
def collection_in_chromium(prefix: str, scale: float | None = None):
    """Voila serving the notebooks (an isolated Jupyter environment in a temporary folder whose
    name starts with ``prefix``; its kernels' ``PLANAR3R_SCALE`` set to ``scale`` if given) and
    a headless Chromium: ``(server, browser)``, both stopped on leaving. For scripts
    (benchmark, screenshots); the tests use the fixtures."""
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory(prefix=prefix) as folder:
        base = Path(folder)
        env = isolated_env(base)
        if scale is not None:
            env["PLANAR3R_SCALE"] = f"{scale:g}"
        server = start_voila(NOTEBOOKS, env, base)
        try:
            with sync_playwright() as playwright:
                browser = launch_chromium(playwright)
                try:
                    yield server, browser
                finally:
                    browser.close()
        finally:
            server.stop()


def start_lab(root: Path, env: dict[str, str], logdir: Path) -> Server:
    """JupyterLab serving ``root``, no browser, no update or news checks."""
    port, token = free_port(), secrets.token_hex(16)
    # its kernels' connection files and ipc sockets (and its own runtime files) in a short folder
    env = {**env, "JUPYTER_RUNTIME_DIR": str(short_kernel_folder("lab-"))}
    argv = [sys.executable, "-m", "jupyter", "lab", "--no-browser", f"--port={port}",
            "--ServerApp.port_retries=0", "--ServerApp.ip=127.0.0.1", IPC_KERNELS,
            f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root}",
            "--LabApp.news_url=None",
            "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        argv.append("--allow-root")
    return start_server("jupyterlab", argv, cwd=root, env=env, logdir=logdir, port=port,
                        token=token, ready_path="api/status",
                        kernel_marker=env["JUPYTER_RUNTIME_DIR"], owns_kernel_folder=True)


#: An iopub message of a Python error (a cell's, or a slider callback's), and output on stderr.
KERNEL_ERROR = re.compile(r'"msg_type"\s*:\s*"error"')
KERNEL_STDERR = re.compile(r'"name"\s*:\s*"stderr"\s*,\s*"text"\s*:\s*"((?:[^"\\]|\\.)*)"')
#: What JupyterLab's widget manager provokes on a fresh kernel, before ipywidgets is imported
#: ("No such comm target registered: jupyter.widget.control"): not the notebook's doing.
BENIGN_STDERR = ("No such comm",)


#: Run in every page before its own scripts: counts what the kernels' websockets deliver, and
#: whether a kernel is busy (its last status message), in ``window.__planar3r_kernels`` -- what
#: :meth:`ExplorerView.wait_settled` waits on. The page's own use of the sockets is unchanged.
KERNEL_TRAFFIC_SCRIPT = """(() => {
    const Native = window.WebSocket;
    if (!Native || window.__planar3r_kernels) return;
    const traffic = window.__planar3r_kernels = {messages: 0, last: performance.now(), busy: 0};
    const decoder = new TextDecoder();
    const status = /"execution_state"\\s*:\\s*"(busy|idle|starting)"/;
    class Watched extends Native {
        constructor(...args) {
            super(...args);
            if (!String(args[0]).includes('/api/kernels/')) return;
            let busy = false;
            this.addEventListener('message', event => {
                traffic.messages += 1;
                traffic.last = performance.now();
                const data = typeof event.data === 'string' ? event.data.slice(0, 4000)
                    : event.data instanceof ArrayBuffer
                        ? decoder.decode(new Uint8Array(event.data, 0,
                                                        Math.min(4000, event.data.byteLength)))
                        : '';
                const found = status.exec(data);
                if (found && found[1] !== 'starting' && (found[1] === 'busy') !== busy) {
                    busy = !busy;
                    traffic.busy += busy ? 1 : -1;
                }
            });
            this.addEventListener('close', () => {
                if (busy) { busy = false; traffic.busy -= 1; }
            });
        }
    }
    window.WebSocket = Watched;
})();"""


class PageWatch:
    """A page that may only talk to 127.0.0.1, with its uncaught JavaScript errors collected and
    its kernels' traffic counted (:data:`KERNEL_TRAFFIC_SCRIPT`).

    Every request the page makes is recorded (:attr:`requests`, before it is let through or
    blocked): :meth:`outside_requests` are those to anywhere but this machine.
    """

    def __init__(self, browser, width: int = 1280, height: int = 900):
        self.context = browser.new_context(viewport={"width": width, "height": height},
                                           device_scale_factor=1)
        self.context.add_init_script(KERNEL_TRAFFIC_SCRIPT)
        self.context.route(re.compile(r"^(?!https?://127\.0\.0\.1[:/]).*"),
                           lambda route: route.abort())
        #: The address of every request the page made, in order.
        self.requests: list[str] = []
        self.context.on("request", lambda request: self.requests.append(request.url))
        self.page = self.context.new_page()
        self.page.set_default_timeout(PAGE_TIMEOUT_MS)
        self.js_errors: list[str] = []
        self.page.on("pageerror", lambda error: self.js_errors.append(str(error)))
        #: What the kernels sent that a person may never see: errors and stderr output, also
        #: from slider callbacks (Voila drops those; JupyterLab puts them in its log console).
        self.kernel_errors: list[str] = []
        self.page.on("websocket", self._watch_kernel)

    def _watch_kernel(self, websocket) -> None:
        if "/api/kernels/" in websocket.url:
            websocket.on("framereceived", self._kernel_frame)

    def _kernel_frame(self, payload) -> None:
        text = payload.decode("utf-8", errors="replace") if isinstance(payload, bytes) \
            else payload
        if KERNEL_ERROR.search(text):
            self.kernel_errors.append(text[-4000:])
        for match in KERNEL_STDERR.finditer(text):
            if not match.group(1).startswith(BENIGN_STDERR):
                self.kernel_errors.append(f"stderr: {match.group(1)}")

    def outside_requests(self) -> list[str]:
        """The requests the page made to anywhere but this machine (a CDN, say)."""
        import urllib.parse

        def loopback(url: str) -> bool:
            parts = urllib.parse.urlsplit(url)
            return parts.scheme in ("data", "blob") or parts.hostname in ("127.0.0.1",
                                                                         "localhost", "::1")

        return [url for url in self.requests if not loopback(url)]

    def close(self) -> None:
        self.context.close()


def keep_picture_if_failed(request, watch: PageWatch) -> bool:
    """When the test of ``request`` failed (``browser_test_failed``, set by the conftest's
    report hook), keep a picture of ``watch``'s whole page in :data:`SCREENSHOTS`; whether it
    failed."""
    if not getattr(request.node, "browser_test_failed", False):
        return False
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    name = "".join(c if c.isalnum() or c in "-_" else "_" for c in request.node.name)
    try:
        watch.page.screenshot(path=SCREENSHOTS / f"FAILED-{name}.png", full_page=True)
    except Exception as error:  # the page may be gone: the failure itself matters more
        print(f"no screenshot of the failed page: {error}")
    return True


def assert_no_errors_on_page(watch: PageWatch, scope) -> None:
    """No uncaught JavaScript error, no Python traceback and no stderr output in ``scope``."""
    assert not watch.js_errors, f"JavaScript errors: {watch.js_errors}"
    assert not watch.kernel_errors, "the kernel sent an error or stderr output:\n" + \
        "\n".join(watch.kernel_errors)
    text = scope.inner_text()
    assert "Traceback" not in text, f"a Python traceback on the page:\n{text[-3000:]}"
    assert "There was an error when executing cell" not in text, \
        f"Voila reports a failed cell:\n{text[-3000:]}"
    for name in ("Error", "Exception"):
        assert not re.search(rf"^\w*{name}: ", text, re.MULTILINE), \
            f"a Python error on the page:\n{text[-3000:]}"
    stderr = scope.locator('[data-mime-type="application/vnd.jupyter.stderr"]')
    assert stderr.count() == 0, f"stderr output on the page: {stderr.all_inner_texts()}"


def png_pixels(png: bytes):
    """Decoded RGB pixels of a PNG (PIL, which matplotlib depends on)."""
    from PIL import Image

    return Image.open(io.BytesIO(png)).convert("RGB")


def difference_box(a: bytes, b: bytes):
    """The box (left, top, right, bottom, px) where two PNG pictures differ; None where they
    do not; their sizes where those differ."""
    from PIL import ImageChops

    pa, pb = png_pixels(a), png_pixels(b)
    if pa.size != pb.size:
        return f"sizes {pa.size} and {pb.size}"
    return ImageChops.difference(pa, pb).getbbox()


#: In the page, for the canvas's container: whether a frame was painted on the canvas (a fresh
#: canvas is transparent; every figure has an opaque background).
CANVAS_PAINTED = """el => {
    const canvas = el.querySelector('canvas');
    if (!canvas || !canvas.width || !canvas.height) return false;
    const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    for (let i = 3; i < data.length; i += 4 * 61) if (data[i]) return true;
    return false;
}"""


#: In the page, for a canvas: whether its pixels (red, green, blue: what :func:`png_pixels`
#: compares) differ from those it had when last asked (or it was not asked before, or its size
#: changed), the pixels now remembered for the next call. :meth:`ExplorerView.wait_settled`
#: looks every few tens of ms: nothing is encoded or sent back but the answer.
CANVAS_CHANGED = """canvas => {
    const now = canvas.width && canvas.height
        ? canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data : null;
    const before = canvas.__planar3r_pixels;
    canvas.__planar3r_pixels = now;
    if (!now || !before || before.length !== now.length
            || canvas.__planar3r_width !== canvas.width) {
        canvas.__planar3r_width = canvas.width;
        return true;
    }
    for (let i = 0; i < now.length; i += 4)
        if (now[i] !== before[i] || now[i + 1] !== before[i + 1] || now[i + 2] !== before[i + 2])
            return true;
    return false;
}"""


def images_differ(a: bytes, b: bytes) -> bool:
    """Whether two PNG screenshots show different pixels (not only different encodings)."""
    from PIL import ImageChops

    pa, pb = png_pixels(a), png_pixels(b)
    return pa.size != pb.size or ImageChops.difference(pa, pb).getbbox() is not None


#: In the page, for an explorer's box and its figure: what does not fit the window's width.
FITS = """(scope, canvas) => {
    // the window's width, less what any scrolling box around the explorer takes (Voila's page
    // scrolls in a box of its own, with its scroll bar)
    let right = document.documentElement.clientWidth;
    const problems = [];
    for (let el = scope.parentElement; el; el = el.parentElement) {
        const style = getComputedStyle(el), box = el.getBoundingClientRect();
        if (el === document.documentElement || /auto|scroll|hidden/.test(style.overflowX)) {
            if (el.scrollWidth > el.clientWidth + 1)
                problems.push(`${el.id || el.tagName} scrolls sideways (${el.scrollWidth} px `
                              + `in ${el.clientWidth})`);
            right = Math.min(right, (el === document.documentElement ? 0 : box.left)
                                    + el.clientLeft + el.clientWidth);
        }
    }
    const name = el => (el.className || el.tagName).toString().split(' ').slice(-1)[0];
    const parts = [...scope.querySelectorAll(
        '.widget-slider, .widget-dropdown, button, .widget-html, .jupyter-matplotlib')];
    for (const el of [canvas, ...parts]) {
        const box = el.getBoundingClientRect();
        if (box.width > 0 && box.right > right + 1)
            problems.push(`${name(el)} ends at ${Math.round(box.right)} px`);
    }
    for (const el of scope.querySelectorAll('.widget-box, .widget-html-content, img')) {
        if (el.scrollWidth > el.clientWidth + 1 && getComputedStyle(el).overflowX !== 'visible')
            problems.push(`${name(el)} scrolls or cuts sideways (${el.scrollWidth} px in `
                          + `${el.clientWidth})`);
    }
    return {window: right, problems};
}"""


#: The answers toggle's two descriptions (issue #12: exact button labels).
SHOW_ANSWERS, HIDE_ANSWERS = "Show answers", "Hide answers"
#: How a question's button ends, closed and open: "<question> — show the solution".
SHOW_SOLUTION, HIDE_SOLUTION = " — show the solution", " — hide the solution"


class ExplorerView:
    """One explorer (planar3r.ui.live.Explorer) as it is shown in a page: sliders labelled like
    ``"l3 [m]"`` (with preset buttons, in 01), the answers toggle, an ipympl canvas with the
    HTML readout beside it, and below them one toggle per question, each over the HTML panel of
    its worked solution.

    ``scope`` is a Playwright locator of the element that holds the explorer's output. Every
    part is found by its place in the widget's layout (``VBox([controls, answers toggle,
    HBox([canvas, readout]), VBox([VBox([question toggle, solution panel]), ...])])``), not by
    its text, so that a wrong label fails the test that reads it rather than every test.
    """

    def __init__(self, page, scope):
        self.page = page
        self.scope = scope
        self.canvas = scope.locator(".jupyter-matplotlib-canvas-div").first
        #: The HTML widget next to the figure (the solution panels are HTML widgets too).
        self.readout = scope.locator(".jupyter-matplotlib + .widget-html .widget-html-content")
        #: The toggle just above the row of the figure and its readout.
        self.answers_toggle = scope.locator(
            "xpath=.//button[contains(@class, 'widget-toggle-button')][following-sibling::*[1]"
            "[contains(@class, 'widget-hbox')][*[contains(@class, 'jupyter-matplotlib')]]]")
        #: The questions' toggles, each just above its solution panel, in order.
        self.solution_toggles = scope.locator(
            "xpath=.//button[contains(@class, 'widget-toggle-button')][following-sibling::*[1]"
            "[contains(@class, 'widget-html')]]")
        self.solution_panels = scope.locator(
            "button.widget-toggle-button + .widget-html .widget-html-content")

    def wait_shown(self) -> None:
        """Until the sliders, a drawn canvas (a frame painted on it, not only laid out: a
        canvas is transparent until its first frame) and a readout are there, and the page
        has settled (:meth:`wait_settled`)."""
        self.scope.locator(".widget-slider .noUi-handle").first.wait_for(state="visible")
        self.canvas.locator("canvas").first.wait_for(state="visible")
        self.page.wait_for_function(CANVAS_PAINTED, arg=self.canvas.element_handle())
        self.readout.wait_for(state="visible")
        self.page.wait_for_function("el => el.innerText.trim().length > 0",
                                    arg=self.readout.element_handle())
        self.wait_settled()

    def kernel_traffic(self) -> dict | None:
        """What the page's kernels delivered (:data:`KERNEL_TRAFFIC_SCRIPT`): ``messages``,
        ``quiet_s`` since the last one, ``busy`` kernels; None on a page without the count."""
        return self.page.evaluate("""() => {
            const t = window.__planar3r_kernels;
            return t ? {messages: t.messages, busy: t.busy,
                        quiet_s: (performance.now() - t.last) / 1000} : null; }""")

    def wait_settled(self, timeout_ms: int | None = None, quiet_s: float | None = None) -> float:
        """Until the change under way is drawn: no kernel busy, nothing received from the
        kernels and the figure's pixels unchanged for ``quiet_s`` (:data:`QUIET_S`, stretched
        to the machine). A frame's last message may come well after the readout's: a slider's
        callback sends the readout, then ipympl asks for the frame and the kernel draws it.
        Returns the seconds it took.

        Each look compares the canvas's pixels with those of the look before in the page
        (:data:`CANVAS_CHANGED`): a PNG of the figure encoded by the browser and decoded here
        on every look cost a large share of a core while a page settled."""
        timeout_ms = CHANGE_TIMEOUT_MS if timeout_ms is None else timeout_ms
        quiet_s = pace.seconds(QUIET_S) if quiet_s is None else quiet_s
        start = time.monotonic()
        canvas = self.canvas.locator("canvas").first
        canvas.evaluate(CANVAS_CHANGED)  # the pixels now, remembered in the page
        changed = start
        while True:
            traffic = self.kernel_traffic()
            now = time.monotonic()
            if (now - changed >= quiet_s
                    and (traffic is None or (traffic["busy"] <= 0
                                             and traffic["quiet_s"] >= quiet_s))):
                return now - start
            if now - start > timeout_ms / 1000:
                raise AssertionError(timing(
                    f"the page did not settle within {timeout_ms / 1000:.0f} s (the kernels' "
                    f"traffic {traffic}, the figure last changed {now - changed:.1f} s ago, "
                    f"quiet wanted for {quiet_s:.2f} s)"))
            time.sleep(0.05)
            if canvas.evaluate(CANVAS_CHANGED):
                changed = time.monotonic()

    def wait_for_picture(self, bitmap: bytes, what: str,
                         timeout_ms: int | None = None) -> float:
        """Until the figure's canvas (:meth:`canvas_bitmap`) shows exactly ``bitmap``; the
        seconds it took. A failure says where the pictures still differ."""
        timeout_ms = CHANGE_TIMEOUT_MS if timeout_ms is None else timeout_ms
        start = time.monotonic()
        while True:
            now = self.canvas_bitmap()
            if not images_differ(now, bitmap):
                return time.monotonic() - start
            if time.monotonic() - start > timeout_ms / 1000:
                raise AssertionError(timing(
                    f"{what}: after {timeout_ms / 1000:.0f} s the figure still differs from it "
                    f"in the box {difference_box(now, bitmap)} (left, top, right, bottom, px) "
                    f"of {png_pixels(bitmap).size}"))
            time.sleep(0.05)

    def assert_laid_out(self) -> None:
        """The readout neither covers the figure nor runs out of the explorer's box (where
        people would not see it)."""
        canvas = self.canvas.bounding_box()
        readout = self.readout.bounding_box()
        box = self.scope.bounding_box()
        apart = (readout["x"] >= canvas["x"] + canvas["width"] - 1
                 or readout["y"] >= canvas["y"] + canvas["height"] - 1)
        assert apart, f"the readout {readout} covers the figure {canvas}"
        inside = readout["x"] + readout["width"] <= box["x"] + box["width"] + 1
        assert inside, f"the readout {readout} runs out of the explorer's box {box}"

    def assert_fits(self) -> None:
        """Sliders, buttons, readout, figure and open solution panels fit the window's width:
        the page does not scroll sideways, no box of the explorer scrolls or cuts anything
        sideways, nothing ends beyond the window's right edge."""
        found = self.scope.evaluate(FITS, self.canvas.element_handle())
        assert not found["problems"], (f"in a {found['window']} px wide window: "
                                       + "; ".join(found["problems"]))

    def slider(self, description: str):
        """The slider whose label reads ``description`` exactly, e.g. ``"l3 [m]"``."""
        label = self.page.locator(".widget-label").filter(
            has_text=re.compile(rf"^{re.escape(description)}$"))
        return self.scope.locator(".widget-slider").filter(has=label)

    def slider_values(self) -> dict[str, float]:
        """Every slider's value as its readout shows it, by label (ipywidgets prints negative
        values with a Unicode minus, −)."""
        values = {}
        for slider in self.scope.locator(".widget-slider").all():
            label = slider.locator(".widget-label").inner_text().strip()
            text = slider.locator(".widget-readout").inner_text().strip()
            values[label] = float(text.replace("\u2212", "-"))
        return values

    def press(self, description: str, key: str = "ArrowRight", times: int = 1) -> None:
        """Focus a slider's handle and press ``key`` (a real keyboard event) ``times`` times."""
        handle = self.slider(description).locator(".noUi-handle")
        handle.focus()
        for _ in range(times):
            self.page.keyboard.press(key)

    def canvas_png(self) -> bytes:
        """A screenshot of the figure, as a person sees it."""
        return self.canvas.screenshot()

    def canvas_bitmap(self) -> bytes:
        """The figure's canvas as ipympl drew it, as PNG bytes (``toDataURL``): unlike a
        screenshot, not blended with its surroundings when the page's layout moves it by a
        fraction of a pixel."""
        url = self.canvas.locator("canvas").first.evaluate("c => c.toDataURL('image/png')")
        return base64.b64decode(url.split(",", 1)[1])

    def answers_label(self) -> str:
        """What the answers toggle reads now."""
        return self.answers_toggle.inner_text().strip()

    def answers_shown(self) -> bool:
        """Whether the toggle is on (it reads ``Hide answers``): from the button's own state,
        ipywidgets' ``mod-active`` class."""
        return "mod-active" in (self.answers_toggle.get_attribute("class") or "")

    def set_answers(self, shown: bool, timeout_ms: int = CHANGE_TIMEOUT_MS) -> None:
        """Click the answers toggle unless it is already as asked; until it reads ``Hide
        answers`` (shown) or ``Show answers`` (hidden) and the readout has changed, and the
        page settled (:meth:`wait_settled`)."""
        if self.answers_shown() == shown:
            return
        before = self.readout_text()
        self.answers_toggle.click()
        label = HIDE_ANSWERS if shown else SHOW_ANSWERS
        self.page.wait_for_function(
            "([button, readout, label, before]) => button.innerText.trim() === label"
            " && readout.innerText !== before",
            arg=[self.answers_toggle.element_handle(), self.readout.element_handle(), label,
                 before], timeout=timeout_ms)
        self.wait_settled(timeout_ms)  # the figure's frame follows the readout's message

    def readout_text(self) -> str:
        return self.readout.inner_text()

    def wait_for_change(self, before_png: bytes, before_text: str,
                        timeout_ms: int = CHANGE_TIMEOUT_MS) -> tuple[bytes, str, float]:
        """Until both the figure's pixels and the readout differ from before; returns the new
        picture, the new readout and the seconds it took."""
        start = time.monotonic()
        deadline = start + timeout_ms / 1000
        png, text = before_png, before_text
        while time.monotonic() < deadline:
            text = self.readout_text()
            if text != before_text:
                png = self.canvas_png()
                if images_differ(png, before_png):
                    # the readout and the picture may arrive in separate messages: settle
                    self.wait_settled(max(1, int(1000 * (deadline - time.monotonic()))))
                    return self.canvas_png(), self.readout_text(), time.monotonic() - start
            time.sleep(0.05)
        raise AssertionError(timing(
            f"after {timeout_ms / 1000:.0f} s: readout changed: {text != before_text}, "
            f"figure changed: {images_differ(png, before_png)}") + f"\nreadout now:\n{text}")


def numbers_in(text: str) -> list[float]:
    """The decimal numbers printed in ``text`` (minus signs of any kind)."""
    text = text.replace("\u2212", "-")
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?", text)]


def readout_row(text: str, label: str) -> str:
    """What the readout prints after ``label``: the row of its table whose first cell is
    ``label``, or else the first line that starts with it."""
    lines = [line.strip() for line in text.splitlines()]
    for line in lines:
        if "\t" in line and line.split("\t")[0].strip() == label:
            return line.split("\t", 1)[1].strip()
    for line in lines:
        if line.startswith(label):
            return line[len(label):].strip()
    raise AssertionError(f"no row {label!r} in the readout:\n{text}")


# -- JupyterLab -----------------------------------------------------------------------------------
KERNEL_IDLE = re.compile(r"^(?!No Kernel).*\|\s*Idle$")


def lab_notebook(page, server: Server, name: str):
    """Open notebook ``name`` (relative to the server's root) in a reset JupyterLab workspace;
    return the visible notebook panel once its kernel is started and idle."""
    page.goto(server.url(f"lab/tree/{name}", "reset"))
    panel = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden)")
    panel.wait_for()
    wait_kernel_idle(page)
    return panel


def wait_kernel_idle(page) -> None:
    """Until the status bar shows a started kernel that is idle (the toolbar's execution
    indicator reads "idle" even before a kernel exists)."""
    page.locator(".jp-StatusBar-TextItem").filter(has_text=KERNEL_IDLE).first.wait_for()
    page.locator(".jp-Notebook-ExecutionIndicator[data-status='idle']").first.wait_for()


def lab_run_all(page, panel) -> None:
    """Run → Run All Cells, through the menu as a person would; until every code cell ran."""
    page.locator(".lm-MenuBar-itemLabel").filter(has_text=re.compile(r"^Run$")).click()
    page.locator("li.lm-Menu-item[data-command='runmenu:run-all']").click()
    page.wait_for_function(
        """panel => {
            const prompts = [...panel.querySelectorAll('.jp-CodeCell .jp-InputPrompt')];
            return prompts.length > 0 && prompts.every(p => /\\[\\d+\\]/.test(p.textContent));
        }""", arg=panel.element_handle())
    wait_kernel_idle(page)
