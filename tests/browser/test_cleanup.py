"""A run leaves nothing running, however it ends: a pytest that started Voila (with a page's
kernel), JupyterLab (with a notebook's kernel), ``make present`` (with its pool) and Chromium is
stopped with SIGTERM (as CI's timeout does) or SIGINT (Ctrl-C), and
afterwards no process of its run is left (``tests/reaper.py``: every process the run starts
carries its id in its environment, also the kernels, which run in sessions of their own)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pace
import pytest
import reaper

from .browser_support import ROOT

pytestmark = [pytest.mark.browser, pytest.mark.slow]

HELD_OPEN = ROOT / "tests" / "browser" / "held_open.py"
#: What a browser test run starts, by a piece of its command line.
KINDS = {"Voila": "voila", "JupyterLab": "jupyter-lab", "make present": "present.py",
         "a kernel": "ipykernel_launcher", "Chromium": "chrom"}


def kinds_in(processes: dict) -> dict[str, list[str]]:
    return {kind: [c for c in processes.values() if piece in c] for kind, piece in KINDS.items()}


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT],
                         ids=lambda s: s.name)
def test_a_run_stopped_by_a_signal_leaves_no_server_kernel_or_browser_running(
        sig, tmp_path, chromium_path):
    ready = tmp_path / "ready.json"
    env = dict(os.environ, PLANAR3R_HELD_OPEN=str(ready))
    log = tmp_path / "pytest.log"
    with open(log, "wb") as out:
        run = subprocess.Popen(
            [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-o", "addopts=",
             "-s", str(HELD_OPEN)], cwd=ROOT, env=env, stdout=out, stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL, start_new_session=True)
    held = None
    try:
        deadline = time.monotonic() + pace.seconds(300)
        while not ready.exists():
            assert run.poll() is None, f"the held-open run ended:\n{log.read_text()[-3000:]}"
            assert time.monotonic() < deadline, pace.describe() + \
                f": the held-open run not ready after {pace.seconds(300):.0f} s:\n" + \
                log.read_text()[-3000:]
            time.sleep(0.2)
        held = json.loads(ready.read_text())
        started = kinds_in({int(k): v for k, v in held["processes"].items()})
        none = [kind for kind, found in started.items() if not found]
        assert not none, f"the run started no {none} (so this test would not see them left " \
            f"running): {held['processes']}"

        os.kill(run.pid, sig)  # pytest itself, as CI's timeout or a person would
        try:
            code = run.wait(pace.seconds(120))
        except subprocess.TimeoutExpired:
            pytest.fail(f"pytest still running {pace.seconds(120):.0f} s after {sig.name} "
                        f"({pace.describe()}):\n{log.read_text()[-3000:]}")
        assert code != 0, "a stopped run reported success"
        left = reaper.processes(held["run"])
        assert not left, f"after {sig.name}, pytest exited {code} and left running:\n" + \
            "\n".join(f"  {pid} {command[:200]}" for pid, command in left.items())
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
            run.wait(10)
        if held:
            reaper.reap(held["run"])
