"""The instructors' command, ``make present NB=NN``, serves that notebook as an app on 127.0.0.1:
the exercise and the interactive section, not the cells tagged ``hide-in-app``, and no code."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import urllib.request

import nbformat
import pytest

from .browser_support import NOTEBOOKS, ROOT, Server, free_port

pytestmark = pytest.mark.slow


def test_make_present_serves_the_notebook_as_an_app_on_localhost(tmp_path):
    voila = ROOT / ".venv" / "bin" / "voila"
    if shutil.which("make") is None or not voila.exists():
        pytest.skip("needs make and the project's .venv (make venv)")
    port = free_port()
    log = tmp_path / "present.log"
    # -o: take the virtual environment as installed (the test runs inside it)
    argv = ["make", "-s", "-o", ".venv/bin/.installed", "present", "NB=02", f"PORT={port}"]
    env = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "PLANAR3R_UNDER_TEST")}
    with open(log, "wb") as out:
        process = subprocess.Popen(argv, cwd=ROOT, env=env, stdout=out, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL, start_new_session=True)
    server = Server("make present", port, "", process, log)
    try:
        server.wait_ready("")
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=120) as response:
            html = response.read().decode()
    finally:
        server.stop()
    assert re.search(rf"Voil\S* is running at:\s+http://127\.0\.0\.1:{port}/", log.read_text()), \
        log.read_text()

    nb = nbformat.read(NOTEBOOKS / "02_singularities.ipynb", as_version=4)
    for cell in nb.cells:
        hidden = "hide-in-app" in cell.metadata.get("tags", [])
        assert (f'id="cell-id={cell.id}"' in html) != hidden, \
            f"cell {cell.id} ({'hidden' if hidden else 'shown'} in app mode): {cell.source[:60]}"
    assert "SingularityExplorer()" not in html, "the app shows code"
    assert "application/vnd.jupyter.widget-view+json" in html, "no widget in the app"
