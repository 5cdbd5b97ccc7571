"""A run leaves nothing running, however it ends: a pytest that started Voila (with a page's
kernel), JupyterLab (with a notebook's kernel), ``make present`` (with its pool, forked from
its zygote) and Chromium is
stopped with SIGTERM (as CI's timeout does) or SIGINT (Ctrl-C), and
afterwards no process of its run is left (``tests/support/reaper.py``: every process the run starts
carries its id in its environment, also the kernels, which run in sessions of their own)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from support import pace, reaper
from support.browser import ROOT

pytestmark = [pytest.mark.browser, pytest.mark.slow]

HELD_OPEN = ROOT / "tests" / "browser" / "held_open.py"
#: What a browser test run starts, by a piece of its command line.
KINDS = {"Voila": "voila", "JupyterLab": "jupyter-lab", "make present": "present.py",
         "the room's zygote": "presenter/zygote.py", "a kernel": "ipykernel_launcher",
         "Chromium": "chrom"}


def kinds_in(processes: dict) -> dict[str, list[str]]:
    return {kind: [c for c in processes.values() if piece in c] for kind, piece in KINDS.items()}


class HeldOpen:
    """A pytest run of ``held_open.py``: it starts every kind of process and waits, held open,
    for a signal."""

    def __init__(self, folder) -> None:
        folder.mkdir()
        self.ready = folder / "ready.json"
        self.log = folder / "pytest.log"
        env = dict(os.environ, PLANAR3R_HELD_OPEN=str(self.ready))
        with open(self.log, "wb") as out:
            self.run = subprocess.Popen(
                [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-o",
                 "addopts=", "-s", str(HELD_OPEN)], cwd=ROOT, env=env, stdout=out,
                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, start_new_session=True)
        self.held = None

    def tail(self) -> str:
        return self.log.read_text()[-3000:]

    def wait_ready(self, deadline: float) -> None:
        """Until the run says what it started (every kind of process), by ``deadline``."""
        while not self.ready.exists():
            assert self.run.poll() is None, f"the held-open run ended:\n{self.tail()}"
            assert time.monotonic() < deadline, pace.describe() + \
                f": the held-open run not ready after {pace.seconds(300):.0f} s:\n{self.tail()}"
            time.sleep(0.2)
        self.held = json.loads(self.ready.read_text())
        started = kinds_in({int(k): v for k, v in self.held["processes"].items()})
        none = [kind for kind, found in started.items() if not found]
        assert not none, f"the run started no {none} (so this test would not see them left " \
            f"running): {self.held['processes']}"

    def stop(self) -> None:
        if self.run.poll() is None:
            os.killpg(self.run.pid, signal.SIGKILL)
            self.run.wait(10)
        if self.held:
            reaper.reap(self.held["run"])


def test_a_run_stopped_by_sigterm_or_sigint_leaves_no_server_kernel_or_browser_running(
        tmp_path, chromium_path):
    """Two runs held open side by side: one is sent SIGTERM (as CI's timeout does), the other
    SIGINT (Ctrl-C); each must end, failed, with nothing of its own left running."""
    runs = {sig: HeldOpen(tmp_path / sig.name) for sig in (signal.SIGTERM, signal.SIGINT)}
    try:
        deadline = time.monotonic() + pace.seconds(300)
        for run in runs.values():
            run.wait_ready(deadline)
        for sig, run in runs.items():
            os.kill(run.run.pid, sig)  # pytest itself, as CI's timeout or a person would
        for sig, run in runs.items():
            try:
                code = run.run.wait(pace.seconds(120))
            except subprocess.TimeoutExpired:
                pytest.fail(f"pytest still running {pace.seconds(120):.0f} s after {sig.name} "
                            f"({pace.describe()}):\n{run.tail()}")
            assert code != 0, f"a run stopped by {sig.name} reported success"
            left = reaper.processes(run.held["run"])
            assert not left, f"after {sig.name}, pytest exited {code} and left running:\n" + \
                "\n".join(f"  {pid} {command[:200]}" for pid, command in left.items())
    finally:
        for run in runs.values():
            run.stop()
