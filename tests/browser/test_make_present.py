"""The instructors' command, ``make present NB=NN``, serves that notebook as an app on 127.0.0.1:
the exercise and the interactive section, not the cells tagged ``hide-in-app``, and no code, also
from a preheated kernel; a token given to it is the one it asks for."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import urllib.parse
import urllib.request
from pathlib import Path

import nbformat
import pytest
from support import pace
from support.browser import NOTEBOOKS, ROOT, Server, free_port, isolated_env
from support.present import present_env, start_present

pytestmark = pytest.mark.slow


def test_make_present_serves_the_notebook_as_an_app_on_localhost(tmp_path):
    voila = ROOT / ".venv" / "bin" / "voila"
    if shutil.which("make") is None or not voila.exists():
        pytest.skip("needs make and the project's .venv (make venv)")
    port = free_port()
    log = tmp_path / "present.log"
    # -o: take the virtual environment as installed (the test runs inside it)
    argv = ["make", "-s", "-o", ".venv/bin/.installed", "present", "NB=02", f"PORT={port}",
            "POOL=1"]  # the page comes from the preheated kernel
    env = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "PLANAR3R_UNDER_TEST")}
    with open(log, "wb") as out:
        process = subprocess.Popen(argv, cwd=ROOT, env=env, stdout=out, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL, start_new_session=True)
    server = Server("make present", port, "", process, log)
    try:
        server.wait_ready("")
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/",
                                    timeout=pace.seconds(120)) as response:
            html = response.read().decode()
    finally:
        server.stop()
    assert "Using pre-heated kernel" in log.read_text(), log.read_text()
    assert re.search(rf"Voil\S* is running at:\s+http://127\.0\.0\.1:{port}/", log.read_text()), \
        log.read_text()

    nb = nbformat.read(NOTEBOOKS / "02_singularities.ipynb", as_version=4)
    for cell in nb.cells:
        hidden = "hide-in-app" in cell.metadata.get("tags", [])
        assert (f'id="cell-id={cell.id}"' in html) != hidden, \
            f"cell {cell.id} ({'hidden' if hidden else 'shown'} in app mode): {cell.source[:60]}"
    assert "SingularityExplorer()" not in html, "the app shows code"
    assert "application/vnd.jupyter.widget-view+json" in html, "no widget in the app"


@pytest.mark.parametrize("given", ["TOKEN=given-secret-1", "VOILA_ARGS=--token=given-secret-1"])
def test_make_present_asks_for_the_token_it_is_given(given, tmp_path):
    if shutil.which("make") is None or not (ROOT / ".venv" / "bin" / "voila").exists():
        pytest.skip("needs make and the project's .venv (make venv)")
    env = present_env(isolated_env(tmp_path))
    server = start_present("01", env, tmp_path, "IP=0.0.0.0", "POOL=0", given, port=free_port())
    try:
        assert server.token == "given-secret-1", server.log_text()
        assert all(url.endswith("?token=given-secret-1") for url, _ in server.urls)
        base = f"http://127.0.0.1:{server.port}/"
        with urllib.request.urlopen(f"{base}?token=given-secret-1",
                                    timeout=pace.seconds(120)) as response:
            assert "widget-view+json" in response.read().decode()
        # redirected to log in
        with urllib.request.urlopen(base, timeout=pace.seconds(120)) as response:
            assert urllib.parse.urlparse(response.url).path == "/login"
    finally:
        server.stop()


def test_present_says_ready_once_every_pool_kernel_ran_the_whole_notebook(tmp_path):
    """``present: ready`` says the notebook ran in each pool kernel: a request sent to each then
    is the first thing it does, with nothing of the notebook's run still coming before it (Voila
    sends a request of its own before the cells, which is not one of them)."""
    from jupyter_client import BlockingKernelClient

    if shutil.which("make") is None or not (ROOT / ".venv" / "bin" / "voila").exists():
        pytest.skip("needs make and the project's .venv (make venv)")
    env = present_env(isolated_env(tmp_path))
    server = start_present("03", env, tmp_path, "POOL=2", port=free_port())
    try:
        server.wait_ready("")
        files = sorted(Path(server.kernel_marker).rglob("kernel-*.json"))
        assert len(files) >= 2, server.log_text()
        for file in files:
            client = BlockingKernelClient(connection_file=str(file))
            client.load_connection_file()
            client.start_channels()
            try:
                msg_id = client.execute("", silent=False, store_history=False)
                others = []
                while True:
                    msg = client.get_iopub_msg(timeout=pace.seconds(120))
                    parent = msg["parent_header"].get("msg_id")
                    if parent == msg_id:
                        if msg["content"].get("execution_state") == "idle":
                            break
                    elif msg["msg_type"] != "iopub_welcome":
                        others.append(msg["msg_type"])
                assert not others, f"{file.name}: the notebook was still running at the ready " \
                                   f"line ({others})\n{server.log_text()}"
            finally:
                client.stop_channels()
    finally:
        server.stop()
