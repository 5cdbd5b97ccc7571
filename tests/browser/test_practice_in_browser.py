"""Practice mode as a student meets it, in a real browser: ``make practice SEED=N`` writes the
notebook and opens it in JupyterLab, where typing an answer and running its check cell prints ✓
(or ✗ with a hint); and a filled-in notebook shown as a Voila app prints its verdicts there too.
The answers typed are those of ``planar3r practice --key`` (tested against independent truth
in tests/practice/test_checking.py)."""

from __future__ import annotations

import copy
import json
import os
import secrets
import shutil
import subprocess
import sys

import nbformat
import pytest
from support import pace
from support.browser import (
    ROOT,
    Server,
    assert_no_errors_on_page,
    free_port,
    isolated_env,
    lab_notebook,
    start_voila,
    wait_kernel_idle,
)
from support.practice_truth import fill

pytestmark = pytest.mark.browser

SEED = 31
#: Where ``make practice`` writes, relative to the repository (git-ignored).
PRACTICE_DIR = "artifacts/practice-browser-test"


@pytest.fixture(scope="module")
def make_practice(chromium_path, tmp_path_factory):
    """``make practice SEED=31``, its JupyterLab on a free port with a token, no browser."""
    if shutil.which("make") is None or not (ROOT / ".venv" / "bin" / "jupyter").exists():
        pytest.skip("needs make and the project's .venv (make venv)")
    base = tmp_path_factory.mktemp("make-practice")
    env = isolated_env(base)
    shutil.rmtree(ROOT / PRACTICE_DIR, ignore_errors=True)
    port, token = free_port(), secrets.token_hex(16)
    lab_args = [f"--port={port}", "--no-browser", "--ServerApp.port_retries=0",
                "--ServerApp.ip=127.0.0.1", f"--IdentityProvider.token={token}",
                "--LabApp.news_url=None",
                "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        lab_args.append("--allow-root")
    # -o: take the virtual environment as installed (the test runs inside it)
    argv = ["make", "-s", "-o", ".venv/bin/.installed", "practice", f"SEED={SEED}",
            f"PRACTICE_DIR={PRACTICE_DIR}", f"LAB_ARGS={' '.join(lab_args)}"]
    log = base / "make-practice.log"
    with open(log, "wb") as out:
        process = subprocess.Popen(argv, cwd=ROOT, env=env, stdout=out, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL, start_new_session=True)
    server = Server("make practice", port, token, process, log, env["JUPYTER_RUNTIME_DIR"])
    try:
        server.wait_ready("api/status")
        yield server
    finally:
        server.stop()
        shutil.rmtree(ROOT / PRACTICE_DIR, ignore_errors=True)


def key(seed: int) -> dict:
    result = subprocess.run([sys.executable, "-m", "planar3r", "practice", "--seed", str(seed),
                             "--key"], capture_output=True, text=True,
                            timeout=pace.seconds(120), check=True)
    return json.loads(result.stdout)


def run_cell(page, cell, text: str | None = None) -> None:
    """Select ``cell``, replace its text by ``text`` (if given), run it with Shift+Enter."""
    cell.scroll_into_view_if_needed()
    editor = cell.locator(".cm-content")
    editor.click()
    if text is not None:
        page.keyboard.press("Control+A")
        page.keyboard.insert_text(text)
    page.keyboard.press("Shift+Enter")
    wait_kernel_idle(page)


def test_make_practice_opens_the_notebook_where_a_typed_answer_is_checked(make_practice,
                                                                          page_watch):
    path = ROOT / PRACTICE_DIR / f"practice-{SEED}.ipynb"
    assert path.exists(), make_practice.log_tail()
    nb = nbformat.read(path, as_version=4)
    index = {cell.id: k for k, cell in enumerate(nb.cells)}
    answers = key(SEED)

    page = page_watch.page
    panel = lab_notebook(page, make_practice, f"{PRACTICE_DIR}/practice-{SEED}.ipynb")
    cells = panel.locator(".jp-Notebook .jp-Cell")
    # JupyterLab attaches a long notebook's cells while the CPU is idle: wait for the last one
    cells.nth(len(nb.cells) - 1).wait_for(state="attached")
    assert cells.count() == len(nb.cells)
    run_cell(page, cells.nth(index["setup"]))
    # a right r1, a wrong R1 (10 % too long)
    run_cell(page, cells.nth(index["answer-1"]),
             f"r1 = {answers['r1']!r}\nR1 = {answers['R1'] * 1.1!r}")
    run_cell(page, cells.nth(index["check-1"]))
    outputs = cells.nth(index["check-1"]).locator(".jp-OutputArea-output")
    output = outputs.and_(page.locator('[data-mime-type="application/vnd.jupyter.stdout"]'))
    output.filter(has_text="✓ r1").wait_for()
    lines = output.inner_text().strip().splitlines()
    assert lines[0].startswith("✓ r1 is right")
    assert lines[1].startswith("✗ R1 is not right: how far from the base can the tip get?")
    # the answers the check cell recorded for grading are data: beside the lines, they show
    # nothing
    assert [t.strip() for t in outputs.all_inner_texts()] == [output.inner_text().strip(), ""]
    # the other questions, not answered yet
    run_cell(page, cells.nth(index["answer-5"]))
    run_cell(page, cells.nth(index["check-5"]))
    output = cells.nth(index["check-5"]).locator(".jp-OutputArea-output")
    output.filter(has_text="not answered yet").wait_for()
    assert output.inner_text().strip().splitlines() == ["… T not answered yet",
                                                        "… q_goal not answered yet"]
    assert_no_errors_on_page(page_watch, panel)


def test_a_filled_in_notebook_shows_its_verdicts_as_a_voila_app(chromium_path, page_watch,
                                                                tmp_path):
    folder = tmp_path / "app"
    folder.mkdir()
    subprocess.run([sys.executable, "-m", "planar3r", "practice", "--seed", str(SEED), "--out",
                    str(folder)], check=True, capture_output=True, timeout=pace.seconds(120))
    path = folder / f"practice-{SEED}.ipynb"
    nb = nbformat.read(path, as_version=4)
    filled = copy.deepcopy(nb)
    answers = key(SEED)
    fill(filled, {**answers, "T": answers["T"] * 1.1, "q_goal": ...})
    nbformat.write(filled, path)
    env = isolated_env(tmp_path / "jupyter")
    server = start_voila(folder, env, tmp_path, "--show_tracebacks=True")
    try:
        page = page_watch.page
        page.goto(server.url(f"voila/render/{path.name}"))
        body = page.locator("body")
        body.locator("pre", has_text="… q_goal not answered yet").wait_for()
        text = body.inner_text()
        for name in ("r1", "R1", "secondary", "singular", "H_max", "q_max"):
            assert f"✓ {name} is right" in text
        assert "✗ T is not right" in text and "… q_goal not answered yet" in text
        assert_no_errors_on_page(page_watch, body)
    finally:
        server.stop()
