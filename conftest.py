"""Root pytest configuration: notebooks executed by nbval know they run under a test, and the
suite is grouped for pytest-xdist (``make test``)."""

import os

import pytest

os.environ["PLANAR3R_UNDER_TEST"] = "1"
os.environ.setdefault("MPLBACKEND", "Agg")


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config, items):
    """How ``make test`` spreads the suite over processes (``-n N --dist loadgroup``): every
    browser test in one process, one after another and first (they share one browser and its
    servers, time what a page does, and take longest), beside it every other module's tests
    -- a notebook's cells, a module's doctests -- in one process each. Without ``-n`` nothing
    changes but the order: the browser tests first (after pytest ordered them by their
    fixtures). The hub tests (``tests/hub/``) share one JupyterHub: all of them in one
    process of their own, beside the browser tests' (their Chromium pages included)."""
    hub = [item for item in items if item.nodeid.startswith("tests/hub/")]
    browser = [item for item in items if item.get_closest_marker("browser")
               and not item.nodeid.startswith("tests/hub/")]
    grouped = {id(item) for item in hub + browser}
    rest = [item for item in items if id(item) not in grouped]
    for item in hub:
        item.add_marker(pytest.mark.xdist_group("hub"))
    for item in browser:
        item.add_marker(pytest.mark.xdist_group("browser"))
    for item in rest:
        item.add_marker(pytest.mark.xdist_group(item.nodeid.split("::")[0]))
    items[:] = hub + browser + rest
