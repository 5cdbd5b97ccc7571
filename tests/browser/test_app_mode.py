"""``planar3r.ui.environment.app_mode()`` asked by a real kernel in each place a notebook runs: True
in every kernel Voila starts (for a page, preheated in a pool, or through Jupyter Server's Voila
extension as on Binder), False in JupyterLab's kernels and in a plain kernel as nbval starts.

A one-cell notebook prints what the kernel sees: ``app_mode()`` and the two environment
variables its docstring says Voila sets, so that a Voila that stops setting them is noticed.
"""

from __future__ import annotations

import re
import shutil
import time
import urllib.request
import uuid
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient
from support import pace
from support.browser import isolated_env, lab_notebook, lab_run_all, start_voila
from support.present import KERNEL_STARTED, present_tool

pytestmark = pytest.mark.slow

PROBE = re.compile(r"app_mode=(True|False) VOILA_PREHEAT=(\w*) SERVER_SOFTWARE=(\S*)")
SOURCE = """import os
from planar3r.ui.environment import app_mode
print(f"app_mode={app_mode()} VOILA_PREHEAT={os.environ.get('VOILA_PREHEAT', '')} "
      f"SERVER_SOFTWARE={os.environ.get('SERVER_SOFTWARE', '')}")"""


@pytest.fixture(scope="module")
def probe_folder(tmp_path_factory) -> tuple[Path, dict[str, str]]:
    """A folder holding ``where.ipynb`` (the probe), and an isolated Jupyter environment."""
    folder = tmp_path_factory.mktemp("app-mode")
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nb.cells = [nbformat.v4.new_code_cell(SOURCE)]
    nbformat.write(nb, folder / "where.ipynb")
    base = tmp_path_factory.mktemp("app-mode-jupyter")
    return folder, isolated_env(base)


def seen_by(html: str) -> tuple[str, str, str]:
    found = PROBE.search(html)
    assert found, f"the probe's output is not on the page:\n{html[-2000:]}"
    return found.groups()


def page_html(url: str) -> str:
    with urllib.request.urlopen(url, timeout=pace.seconds(180)) as response:
        return response.read().decode(errors="replace")


def test_app_mode_is_true_in_a_kernel_voila_starts_for_a_page(probe_folder, tmp_path):
    folder, env = probe_folder
    server = start_voila(folder, env, tmp_path)
    try:
        app_mode, preheat, software = seen_by(page_html(server.url("voila/render/where.ipynb")))
    finally:
        server.stop()
    assert (app_mode, preheat) == ("True", "False")
    assert software.startswith("voila/")


def test_app_mode_is_true_in_a_preheated_voila_kernel(probe_folder, tmp_path):
    folder, env = probe_folder
    server = start_voila(folder, env, tmp_path, "--preheat_kernel=True", "--pool_size=1")
    try:
        deadline = time.monotonic() + pace.seconds(120)
        while not KERNEL_STARTED.search(server.log.read_text()) and time.monotonic() < deadline:
            time.sleep(0.2)
        pooled = KERNEL_STARTED.findall(server.log.read_text())
        assert present_tool().wait_until_warm(server.url().split("?")[0], server.token, pooled,
                                              timeout=pace.seconds(120)), \
            pace.describe() + ": the pool's kernel never ran"
        app_mode, preheat, software = seen_by(page_html(server.url("voila/render/where.ipynb")))
        log = server.log.read_text(errors="replace")
    finally:
        server.stop()
    assert "Using pre-heated kernel" in log, "the page was not served by a preheated kernel"
    # a preheated kernel runs the notebook before any request: no request's variables
    assert (app_mode, preheat, software) == ("True", "True", "")


@pytest.mark.browser
def test_app_mode_is_true_under_jupyter_servers_voila_extension_and_false_in_jupyterlab(
        probe_folder, lab, browser, page_watch):
    # the browser tests' JupyterLab (a session's, on a copy of notebooks/), the probe put in
    # its folder under a name of its own: one JupyterLab fewer to start
    folder, _ = probe_folder
    name = f"where-{uuid.uuid4().hex[:8]}.ipynb"
    shutil.copy(folder / "where.ipynb", lab.root / name)
    try:
        # Binder's ?urlpath=voila/render/..., and JupyterLab's "Render with Voila" button
        app_mode, preheat, software = seen_by(page_html(lab.url(f"voila/render/{name}")))
        assert (app_mode, preheat) == ("True", "False") and software.startswith("voila/")

        page = page_watch.page
        panel = lab_notebook(page, lab, name)
        lab_run_all(page, panel)
        output = panel.locator(".jp-OutputArea-output").first
        output.wait_for()
        assert seen_by(output.inner_text()) == ("False", "", "")
    finally:
        (lab.root / name).unlink(missing_ok=True)


def test_app_mode_is_false_in_a_plain_kernel_as_nbval_starts(probe_folder):
    folder, env = probe_folder
    nb = nbformat.read(folder / "where.ipynb", as_version=4)
    NotebookClient(nb, timeout=int(pace.seconds(120)), kernel_name="python3",
                   resources={"metadata": {"path": str(folder)}}).execute(env=env)
    text = "".join(out.get("text", "") for out in nb.cells[0].outputs)
    assert seen_by(text) == ("False", "", "")
