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


#: The session fixtures of tests/browser/conftest.py that the browser tests share (one Chromium,
#: one Voila, one JupyterLab): a browser test that uses one of them runs in the browser group.
#: One that uses none (it starts its own servers and browser, in a process of its own: the
#: clean-up test's held-open runs, the present benchmark) is a group of its own beside it.
SHARED_BROWSER_FIXTURES = frozenset({"browser", "voila", "lab", "page_watch", "jupyter_dirs"})

#: The groups that take longest beside the browser group, longest first, as measured on a clean
#: clone (2 cores, both busy throughout; seconds of a whole ``make test``, 2026-12-24). They are
#: handed out first, so that the run ends on short groups on both processes instead of one
#: process finishing a long group while the other has nothing left; every other group follows
#: in collection order.
LONG_GROUPS = (
    "hub",                                     # ~215 s: a real JupyterHub, ten servers
    "tests/ui/test_live_scale.py",             # ~155 s
    "tests/benchmarking/test_run.py",          # ~110 s: the quick benchmark and the present one
    "tests/ui/explorers/test_trajectory.py",   # ~85 s
    "tests/browser/test_cleanup.py",           # ~80 s: two held-open runs stopped by signals
    "tests/practice/test_cli.py",              # ~60 s
    "tests/practice/test_notebook.py",         # ~60 s
    "tests/ui/test_live_a11y.py",              # ~50 s
    "notebooks/04_minimum_time_trajectory.ipynb",  # ~45 s of nbval
    "tests/ui/explorers/test_surface.py",      # ~45 s
    "tests/ui/explorers/test_answers.py",      # ~45 s
    "tests/browser/test_make_present.py",      # ~45 s
)


def xdist_group_of(item) -> str:
    """The process group of a test under ``make test`` (see below)."""
    path = item.nodeid.split("::")[0]
    if path.startswith("tests/hub/"):
        return "hub"  # the real hub's tests share one hub (a session fixture) and browser
    if item.get_closest_marker("browser") and SHARED_BROWSER_FIXTURES & set(
            getattr(item, "fixturenames", ())):
        return "browser"
    return path


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config, items):
    """How ``make test`` spreads the suite over processes (``-n N --dist loadgroup``): the
    browser tests that share the session's browser and servers in one process, one after
    another and first (they time what a page does, and take longest), beside it every other
    module's tests -- a notebook's cells, a module's doctests, a browser test that starts its
    own browser and servers -- in one process each (the real hub's tests, tests/hub/, all in
    one: they share one hub), the longest groups (:data:`LONG_GROUPS`) handed out first.
    Without ``-n`` nothing changes but the order: the browser tests first (after pytest
    ordered them by their fixtures), then the long groups."""
    groups = {id(item): xdist_group_of(item) for item in items}
    rank = {name: k for k, name in enumerate(("browser", *LONG_GROUPS))}
    for item in items:
        item.add_marker(pytest.mark.xdist_group(groups[id(item)]))
    # a stable sort: each group's own order kept (the browser tests' fixture order, the hub's)
    items.sort(key=lambda item: rank.get(groups[id(item)], len(rank)))
