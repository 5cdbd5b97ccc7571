"""The hub tests' fixtures: one real JupyterHub for the whole group (``tests/support/hub.py``: the
recipe of ``deploy/``, the local-process spawner, configurable-http-proxy from npm, loopback
only) with 10 students ``s01`` ... ``s10`` and an instructor, stopped at the end with everything
it started; one headless Chromium (Debian's, as the browser tests drive it).

What a test gets:

- ``hub`` (session): a :class:`support.hub.Hub`. ``hub.students``, ``hub.password`` (every
  user's), ``hub.instructor`` and ``hub.instructor_token`` (the recipe's instructor scopes only);
  ``hub.start_servers(names)`` / ``hub.stop_servers(names)`` through the REST API, all at once;
  ``hub.server_url(name, path)`` with ``hub.instructor_token`` reaches a user's server's API
  (contents, kernels, Voila) through the proxy; ``hub.pull_course(name)`` pulls the collection
  into ``~/planar3r`` as the recipe's nbgitpuller link does; ``hub.call(method, path, body)``
  any hub API call with the harness's own admin token.
- ``hub_page``: a fresh Chromium page (only 127.0.0.1 reachable, JavaScript and kernel errors
  collected: a ``support.browser.PageWatch``); ``hub.log_in(hub_page.page, name)`` logs a
  student in through the hub's login form.
"""

from __future__ import annotations

import pytest
from support.browser import PageWatch, chromium_or_skip, launch_chromium
from support.hub import Hub, proxy_or_skip

#: Students on the group's hub.
STUDENTS = 10


@pytest.fixture(scope="session")
def hub():
    proxy_or_skip()
    running = Hub.start(students=STUDENTS)
    try:
        yield running
    finally:
        left = running.stop()
        assert not left, f"the hub left processes running, stopped by pid: {left}"


@pytest.fixture(scope="session")
def hub_browser():
    path = chromium_or_skip()
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        chromium = launch_chromium(playwright, path)
        yield chromium
        chromium.close()


@pytest.fixture
def hub_page(hub_browser):
    watch = PageWatch(hub_browser)
    yield watch
    watch.close()


#: The group's modules in the order they run: the recipe's first -- its login storm starts every
#: student's server from none running -- then the course, which finds them running and so has
#: only the two it wants stopped to stop (its fixture sets every server's state it relies on,
#: whatever ran before), instead of starting eight servers the storm had just started.
ORDER = ("tests/hub/test_recipe_on_a_hub.py", "tests/hub/test_course_on_hub.py")


def pytest_collection_modifyitems(config, items):
    """The hub's tests in :data:`ORDER`, each module's own order kept (a stable sort; the
    root conftest then puts the browser tests first, keeping this order among the rest)."""
    def rank(item) -> int:
        path = item.nodeid.split("::")[0]
        return ORDER.index(path) if path in ORDER else -1

    hub = [k for k, item in enumerate(items) if rank(item) >= 0]
    for k, item in zip(hub, sorted((items[k] for k in hub), key=rank), strict=True):
        items[k] = item
