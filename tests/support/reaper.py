"""Every process a test run starts is stopped when the run ends, however it ends.

A run is tagged: ``PLANAR3R_RUN_IDS`` in its environment holds the ids of the runs it belongs
to (``.ci/run``'s, then pytest's, separated by ``:``), and every server, kernel and browser it
starts inherits that environment -- also those that start a session of their own (Jupyter
kernels do), which a process group would miss. :func:`reap` stops every process tagged with a
run's id (SIGTERM, then SIGKILL), but never the caller or its ancestors.

``tests/conftest.py`` tags the pytest session, reaps it at exit and turns SIGTERM and SIGHUP into
a KeyboardInterrupt (so that the fixtures' finalizers run, as on Ctrl-C); ``.ci/run`` reaps its
own id from a trap, which also covers a pytest killed with SIGKILL. From a shell::

    python tests/support/reaper.py RUN_ID   # stop what is left of run RUN_ID, say what it stopped

Linux only (``/proc``); elsewhere nothing is found and nothing is stopped.
"""

from __future__ import annotations

import os
import secrets
import signal
import sys
import time
from pathlib import Path

ENV = "PLANAR3R_RUN_IDS"
PROC = Path("/proc")


def new_run() -> str:
    """Tag this process (and everything it starts from now on) with a new run id; the id."""
    run = secrets.token_hex(6)
    ids = [i for i in os.environ.get(ENV, "").split(":") if i]
    os.environ[ENV] = ":".join([*ids, run])
    return run


def _environ(pid: int) -> dict[str, str]:
    try:
        raw = (PROC / str(pid) / "environ").read_bytes()
    except OSError:
        return {}
    pairs = (item.split(b"=", 1) for item in raw.split(b"\0") if b"=" in item)
    return {k.decode(errors="replace"): v.decode(errors="replace") for k, v in pairs}


def _parent(pid: int) -> int:
    try:
        stat = (PROC / str(pid) / "stat").read_text()
    except OSError:
        return 0
    return int(stat.rsplit(")", 1)[1].split()[1])  # the name in (...) may hold spaces


def ancestors(pid: int | None = None) -> set[int]:
    """``pid`` (this process by default) and every process above it."""
    found, pid = set(), os.getpid() if pid is None else pid
    while pid > 0 and pid not in found:
        found.add(pid)
        pid = _parent(pid)
    return found


def command_line(pid: int) -> str:
    try:
        raw = (PROC / str(pid) / "cmdline").read_bytes()
    except OSError:
        return ""
    return raw.replace(b"\0", b" ").decode(errors="replace").strip()


def _alive(pid: int) -> bool:
    """Running, not a zombie waiting for its parent."""
    try:
        stat = (PROC / str(pid) / "stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def processes(run: str) -> dict[int, str]:
    """The live processes tagged with ``run`` (but this one and its ancestors): pid -> command."""
    if not PROC.is_dir():
        return {}
    spared = ancestors()
    found = {}
    for entry in PROC.iterdir():
        if not entry.name.isdigit() or int(entry.name) in spared:
            continue
        pid = int(entry.name)
        if run in _environ(pid).get(ENV, "").split(":") and _alive(pid):
            found[pid] = command_line(pid)
    return found


def reap(run: str, grace: float = 10.0) -> dict[int, str]:
    """SIGTERM every process of ``run``, SIGKILL those still there after ``grace`` s; returns
    what was found (pid -> command line)."""
    found = processes(run)
    for sig in (signal.SIGTERM, signal.SIGKILL):
        left = processes(run)
        for pid in left:
            try:
                os.kill(pid, sig)
            except (ProcessLookupError, PermissionError):
                pass
        deadline = time.monotonic() + grace
        while left and time.monotonic() < deadline:
            time.sleep(0.1)
            left = processes(run)
        if not left:
            break
    return found


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python tests/support/reaper.py RUN_ID", file=sys.stderr)
        return 2
    for pid, command in reap(argv[0]).items():
        print(f"stopped what run {argv[0]} left running: {pid} {command[:160]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
