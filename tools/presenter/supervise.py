"""The server watched from outside, on public interfaces only: Voila runs in a child process
whose log is passed on as it comes, the banner with the addresses is printed once the server
answers HTTP, signals are passed on; kernels are asked about over Jupyter Server's REST API
(``GET api/kernels/<id>``), the same model the kernel manager gives in the server
(:meth:`~jupyter_server.services.kernels.kernelmanager.MappingKernelManager.kernel_model`)."""

from __future__ import annotations

import codecs
import datetime
import http.client
import json
import os
import signal
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Callable, Mapping


def plural_kernels(n: int) -> str:
    """``"1 kernel"``, ``"10 kernels"``.

    >>> plural_kernels(1), plural_kernels(10)
    ('1 kernel', '10 kernels')
    """
    return f"{n} kernel{'s' if n != 1 else ''}"


def banner(notebook: str, urls: list[tuple[str, str]], token: str | None, scale: float,
           pool: int, cull_idle: int) -> str:
    """What is printed once Voila answers: the addresses in full, then the settings."""
    width = max(len(u) for u, _ in urls) + 4
    lines = ["=" * max(width + 18, 60), f"planar3r: {notebook} as an app. Open:"]
    lines += [f"    {u:<{width}}({who})" for u, who in urls]
    if token:
        lines.append(f"token: {token}   (a page asked for without it gets a login page)")
    else:
        lines.append("no token: bound to loopback, only this machine can connect")
    kernels = (f"{plural_kernels(pool)} preheated" if pool > 0 else "a kernel started per page")
    culled = f", idle ones culled after {cull_idle} s" if cull_idle > 0 else ""
    lines.append(f"figures and readouts x {scale:g}; {kernels}{culled}. Stop with Ctrl-C.")
    lines.append(lines[0])
    return "\n".join(lines)


def _get(url: str, token: str | None, timeout: float = 10) -> bytes:
    request = urllib.request.Request(url)
    if token:
        request.add_header("Authorization", f"token {token}")
    with urllib.request.urlopen(request, timeout=timeout) as response:
        return response.read()


def answers(base_url: str) -> bool:
    """Whether the server at ``base_url`` answers HTTP: it listens and its event loop runs.
    It is asked for its login page, redirects not followed (a redirect to the app would take
    a kernel of the pool); that request logs nothing unless Voila's log level is debug."""
    url = urllib.parse.urlsplit(base_url)
    try:
        connection = http.client.HTTPConnection(url.hostname, url.port, timeout=5)
        try:
            connection.request("GET", f"{url.path.rstrip('/')}/login")
            connection.getresponse().read()
        finally:
            connection.close()
    except (OSError, http.client.HTTPException):
        return False
    return True


def kernel_model(base_url: str, token: str | None, kernel_id: str) -> dict:
    """Jupyter Server's model of one kernel (``GET api/kernels/<id>``): its ``execution_state``,
    ``last_activity`` (ISO time of its last message) and ``connections``."""
    return json.loads(_get(f"{base_url}api/kernels/{kernel_id}", token))


def is_warm(model: Mapping, now: datetime.datetime, quiet: float = 2.0) -> bool:
    """Whether a kernel is done running its notebook: idle, and silent for ``quiet`` s (between
    two cells a kernel is idle for milliseconds only). ``model`` is Jupyter Server's model of
    the kernel (:func:`kernel_model`).

    >>> now = datetime.datetime(2030, 1, 1, 12, 0, 10, tzinfo=datetime.timezone.utc)
    >>> is_warm({"execution_state": "idle", "last_activity": "2030-01-01T12:00:05Z"}, now)
    True
    >>> is_warm({"execution_state": "busy", "last_activity": "2030-01-01T12:00:05Z"}, now)
    False
    """
    last = datetime.datetime.fromisoformat(model["last_activity"].replace("Z", "+00:00"))
    return model["execution_state"] == "idle" and (now - last).total_seconds() >= quiet


def wait_until_warm(base_url: str, token: str | None, kernel_ids: list[str],
                    timeout: float = 900.0, quiet: float = 2.0) -> bool:
    """Until every kernel of ``kernel_ids`` (preheated ones, which run the notebook as soon as
    they start) is done with it (:func:`is_warm`), asked over the REST API; False after
    ``timeout`` s."""
    deadline = time.monotonic() + timeout
    waiting = list(kernel_ids)
    while waiting and time.monotonic() < deadline:
        now = datetime.datetime.now(datetime.timezone.utc)
        still = []
        for kernel_id in waiting:
            try:
                model = kernel_model(base_url, token, kernel_id)
            except urllib.error.HTTPError as error:
                if error.code == 404:  # shut down meanwhile: nothing to wait for
                    continue
                raise
            except (urllib.error.URLError, OSError):  # the server is busy: ask again
                still.append(kernel_id)
                continue
            if not is_warm(model, now, quiet):
                still.append(kernel_id)
        waiting = still
        if waiting:
            time.sleep(0.5)
    return not waiting


def forward_lines(source, say: Callable[[str], None], size: int = 65536) -> None:
    """Pass on what ``source`` (a binary pipe) gives, a run of whole lines at a time, as it comes
    (one write of the child, e.g. Voila's two-line "is running at:" record, stays together, and
    nothing printed meanwhile lands inside a line); the unfinished last line at the end."""
    decoder = codecs.getincrementaldecoder("utf-8")(errors="replace")
    pending = ""
    fd = source.fileno()
    while True:
        chunk = os.read(fd, size)
        pending += decoder.decode(chunk, final=not chunk)
        if not chunk:
            break
        cut = pending.rfind("\n") + 1
        if cut:
            say(pending[:cut])
            pending = pending[cut:]
    if pending:
        say(pending)


def run(command: list[str], env: Mapping[str, str], base_url: str, token: str | None,
        text: str) -> int:
    """Run ``command`` (Voila, :func:`presenter.launch.voila_argv`) in a child process until it
    ends, passing its log on to stdout and printing ``text`` (the banner) once the server at
    ``base_url`` answers; its exit status.

    Ctrl-C reaches the child from the terminal itself (same process group): a second SIGINT
    from here could interrupt its shutdown of the kernels, so it is ignored here. SIGTERM and
    SIGHUP are passed on."""
    child = subprocess.Popen(command, env=dict(env), stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, lambda signum, frame: child.send_signal(signum))

    out, lock = sys.stdout, threading.Lock()

    def say(chunk: str) -> None:
        with lock:
            out.write(chunk)
            out.flush()

    def announce_when_answering() -> None:
        while child.poll() is None:
            if answers(base_url):
                say(text + "\n")
                return
            time.sleep(0.2)

    threading.Thread(target=announce_when_answering, daemon=True).start()
    assert child.stdout is not None
    forward_lines(child.stdout, say)
    return child.wait()
