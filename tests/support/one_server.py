"""A real ``jupyter server`` on a free loopback port, with a token, standing for every student's
server: student NAME's home is its folder ``NAME/`` (the contents API is the one a hub proxies
to each single-user server). Stopped by its process id, whatever ends the test."""

from __future__ import annotations

import contextlib
import os
import secrets
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path

from planar3r.practice.hub import Contents
from support import pace


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class OneServer:
    """The students' servers, as folders of one Jupyter server: ``seat(user)`` gives user's
    contents (as :meth:`planar3r.practice.hub.Hub.seat` does, without a hub to start it)."""

    def __init__(self, root: Path, url: str, token: str):
        self.root, self.url, self.token = root, url, token
        self.absent: set[str] = set()  # users with no server at all

    @contextlib.contextmanager
    def seat(self, user: str) -> Iterator[Contents]:
        from planar3r.practice.hub import HubError

        if user in self.absent:
            raise HubError(f"no hub user {user!r}")
        (self.root / user).mkdir(exist_ok=True)
        yield Contents(self.url, self.token, prefix=user)

    def home(self, user: str) -> Path:
        return self.root / user


@contextlib.contextmanager
def jupyter_server(root: Path) -> Iterator[OneServer]:
    """Start ``jupyter server`` serving ``root``; stop it (and its process group) after."""
    token = secrets.token_hex(16)
    port = free_port()
    log = open(root.parent / f"jupyter-server-{port}.log", "wb")  # noqa: SIM115
    process = subprocess.Popen(
        [sys.executable, "-m", "jupyter_server", "--no-browser", f"--port={port}",
         "--ip=127.0.0.1", f"--IdentityProvider.token={token}",
         f"--ServerApp.root_dir={root}", "--ServerApp.port_retries=0",
         *(["--allow-root"] if os.geteuid() == 0 else [])],
        stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
        env={**os.environ, "JUPYTER_RUNTIME_DIR": str(root.parent / "runtime")})
    url = f"http://127.0.0.1:{port}/"
    try:
        deadline = time.monotonic() + pace.seconds(60)
        while True:
            try:
                request = urllib.request.Request(url + "api/status",
                                                 headers={"Authorization": f"token {token}"})
                with urllib.request.urlopen(request, timeout=5) as response:
                    if response.status == 200:
                        break
            except OSError:
                pass
            if process.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"jupyter server did not start ({pace.describe()}): "
                                   + (root.parent / f"jupyter-server-{port}.log").read_text())
            time.sleep(0.2)
        yield OneServer(root, url, token)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=pace.seconds(20))
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
            process.wait()
        log.close()
