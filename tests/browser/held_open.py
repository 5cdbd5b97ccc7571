"""Not collected by the suite (no ``test_`` prefix): run by ``test_cleanup.py`` in a pytest of its
own, which it then stops with a signal. The test starts what a browser test run starts -- Voila
with a page's kernel, JupyterLab (on a copy of a notebook) with its kernel, ``make present``
with its pool, the browser --, writes the run's id to $PLANAR3R_HELD_OPEN and waits to be
stopped."""

from __future__ import annotations

import json
import os
import shutil
import time
from pathlib import Path

from support import pace, reaper
from support.browser import NOTEBOOKS, ExplorerView, lab_notebook, start_lab
from support.present import present_env, start_present


def test_held_open_until_stopped(voila, browser, page_watch, jupyter_dirs, tmp_path):
    base, env = jupyter_dirs
    present = start_present("01", present_env(env), base, "POOL=1", port=_port())
    # JupyterLab on a copy: a notebook it opens may be saved (its kernelspec's name)
    folder = tmp_path / "notebooks"
    folder.mkdir()
    shutil.copy(NOTEBOOKS / "01_workspaces.ipynb", folder)
    lab = start_lab(folder, env, base)
    try:
        present.wait_ready()
        page = page_watch.page
        page.goto(voila.url("voila/render/01_workspaces.ipynb"))
        ExplorerView(page, page.locator(".jp-OutputArea-output").filter(
            has=page.locator(".jupyter-matplotlib")).last).wait_shown()
        lab_page = page_watch.context.new_page()
        lab_notebook(lab_page, lab, "01_workspaces.ipynb")
        run = os.environ[reaper.ENV].split(":")[-1]
        ready = Path(os.environ["PLANAR3R_HELD_OPEN"])
        ready.with_suffix(".tmp").write_text(json.dumps(
            {"run": run, "pid": os.getpid(), "processes": reaper.processes(run)}))
        ready.with_suffix(".tmp").replace(ready)
        deadline = time.monotonic() + pace.seconds(600)
        while time.monotonic() < deadline:  # until the test that started this stops it
            time.sleep(0.1)
    finally:
        lab.stop()
        present.stop()


def _port() -> int:
    from support.browser import free_port

    return free_port()
