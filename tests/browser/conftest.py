"""Session fixtures of the browser tests: one headless Chromium (Debian's, driven by Playwright
through an explicit ``executable_path``), one Voila and one JupyterLab server, each on a free
127.0.0.1 port with a random token and an isolated Jupyter environment, stopped at the end.

Without Chromium the tests skip, saying how to get it; with PLANAR3R_REQUIRE_BROWSER=1 (set by
``.ci/run``) they fail instead, so CI never silently skips them.
"""

from __future__ import annotations

import shutil

import pytest
from support.browser import (
    NOTEBOOKS,
    SCREENSHOTS,
    PageWatch,
    Server,
    chromium_or_skip,
    isolated_env,
    keep_picture_if_failed,
    launch_chromium,
    start_lab,
    start_voila,
)
from support.present import present_env, start_present


@pytest.fixture(scope="session")
def chromium_path() -> str:
    return chromium_or_skip()


@pytest.fixture(scope="session")
def browser(chromium_path):
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        chromium = launch_chromium(playwright, chromium_path)
        yield chromium
        chromium.close()


@pytest.fixture(scope="session")
def jupyter_dirs(tmp_path_factory):
    """A folder for the servers' logs, kernels' connection files and Jupyter's per-user dirs,
    with the environment that points Jupyter at it."""
    base = tmp_path_factory.mktemp("jupyter")
    return base, isolated_env(base)


@pytest.fixture(scope="session")
def voila(chromium_path, jupyter_dirs):
    """Voila serving notebooks/ (its voila.json, which leaves out the cells tagged
    ``hide-in-app``, applies), tracebacks shown so that a failing cell is seen on the page."""
    base, env = jupyter_dirs
    server = start_voila(NOTEBOOKS, env, base, "--show_tracebacks=True")
    yield server
    server.stop()


@pytest.fixture(scope="session")
def lab(chromium_path, jupyter_dirs):
    """JupyterLab serving a copy of notebooks/, in a workspace of its own (a notebook run there
    is saved by JupyterLab's autosave: into the copy, never into the repository)."""
    base, env = jupyter_dirs
    root = base / "lab-notebooks"
    shutil.copytree(NOTEBOOKS, root, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    server = start_lab(root, env, base)
    server.root = root  # where a test may put a notebook of its own
    yield server
    server.stop()


@pytest.fixture(scope="session")
def room_on_every_interface(chromium_path, jupyter_dirs):
    """``make present NB=01 IP=0.0.0.0 POOL=1`` (on a free port): the room's server, with the
    token it made. Shared by the tests that only look at it, each from a page or request of its
    own (test_present_room.py's token test, test_present_xsrf.py): one ``make present`` (its
    Voila, zygote and pool) started instead of two. A test takes the kernels it looks at from
    what the log says after it began, and waits for the pool to be warm before it opens a page,
    whatever a test before it did to the server."""
    from support.browser import free_port

    base, env = jupyter_dirs
    server = start_present("01", present_env(env), base, "IP=0.0.0.0", "POOL=1",
                           port=free_port())
    yield server
    server.stop()


@pytest.hookimpl(wrapper=True, tryfirst=True)
def pytest_runtest_makereport(item, call):
    """Marks the item with whether its test failed (:func:`page_watch` keeps a picture then); a
    failed test's report carries the end of the log of every server it used, so that a failure
    in CI says what the server and its kernels said (a kernel that died, a cell still running)."""
    report = yield
    if report.when == "call":
        item.browser_test_failed = report.failed
        if report.failed:
            for name, value in getattr(item, "funcargs", {}).items():
                if isinstance(value, Server):
                    report.sections.append((f"log of {value.name} ({name}), its end",
                                            value.log_tail(60)))
    return report


@pytest.fixture
def page_watch(browser, request):
    """A fresh browser context and page (offline but for 127.0.0.1), JavaScript and kernel
    errors collected; when the test fails, a picture of the whole page is kept."""
    watch = PageWatch(browser)
    yield watch
    keep_picture_if_failed(request, watch)
    watch.close()


@pytest.fixture(scope="session")
def screenshots():
    """Where the tests leave a picture of each notebook's interactive section."""
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    return SCREENSHOTS
