"""Root pytest configuration: notebooks executed by nbval know they run under a test, and the
suite is grouped for pytest-xdist (``make test``)."""

import os

import pytest

os.environ["PLANAR3R_UNDER_TEST"] = "1"
os.environ.setdefault("MPLBACKEND", "Agg")


def pytest_itemcollected(item):
    """Every item this run collects, before ``-k``/``-m`` deselect any: what
    tests/notebooks/test_collected.py reads when this run collected the configured testpaths
    (``make test``), instead of collecting the whole suite again in a pytest of its own."""
    item.config.__dict__.setdefault("planar3r_collected", []).append(item.nodeid)


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config, items):
    """How ``make test`` spreads the suite over processes (``-n N --dist loadgroup``): every
    browser test in one process, one after another and first (they share one browser and its
    servers, time what a page does, and take longest), beside it every other module's tests
    -- a notebook's cells, a module's doctests -- in one process each (the real hub's tests,
    tests/hub/, all in one: they share one hub). Without ``-n`` nothing
    changes but the order: the browser tests first (after pytest ordered them by their
    fixtures)."""
    def group(item) -> str:
        path = item.nodeid.split("::")[0]
        if path.startswith("tests/hub/"):
            return "hub"  # the real hub's tests share one hub (a session fixture) and browser
        return "browser" if item.get_closest_marker("browser") else path

    browser = [item for item in items if group(item) == "browser"]
    rest = [item for item in items if group(item) != "browser"]
    for item in items:
        item.add_marker(pytest.mark.xdist_group(group(item)))
    items[:] = browser + rest
