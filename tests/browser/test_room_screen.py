"""The room's screen (issue #27): at ``SCALE`` 1.5 (``make present``'s) and 2 every app's
sliders, buttons, readout, figure and worked solutions fit a 1280 x 800 window without sideways
scrolling -- larger text, not a wider canvas -- with the answers hidden and shown (at 2, every
worked solution too: their pictures' width is checked at every scale in
tests/test_live_scale.py); the page asks nothing of the internet. (``SCALE=1``:
test_apps_in_browser.py.)

A Voila server per scale (its kernels' ``PLANAR3R_SCALE``), as ``make present`` runs them but
without its pool of kernels."""

from __future__ import annotations

import pytest
from support.browser import NOTEBOOKS as FOLDER
from support.browser import (
    ExplorerView,
    PageWatch,
    assert_no_errors_on_page,
    isolated_env,
    start_voila,
)

from planar3r.ui.collection import NOTEBOOKS

pytestmark = [pytest.mark.browser, pytest.mark.slow]

#: A projector's window, px.
WINDOW = {"width": 1280, "height": 800}


@pytest.fixture(scope="module", params=[1.5, 2.0], ids=["SCALE=1.5", "SCALE=2"])
def scaled_voila(request, chromium_path, tmp_path_factory):
    base = tmp_path_factory.mktemp(f"voila-scale-{request.param:g}")
    env = isolated_env(base)
    env["PLANAR3R_SCALE"] = f"{request.param:g}"
    server = start_voila(FOLDER, env, base)
    server.scale = request.param
    yield server
    server.stop()


@pytest.mark.parametrize("entry", NOTEBOOKS, ids=[e.number for e in NOTEBOOKS])
def test_the_app_fits_a_projectors_window_at_a_large_scale(entry, scaled_voila, browser):
    watch = PageWatch(browser, **WINDOW)
    try:
        page = watch.page
        page.goto(scaled_voila.url(f"voila/render/{entry.filename}"))
        scope = page.locator(".jp-OutputArea-output").filter(
            has=page.locator(".jupyter-matplotlib")).last
        view = ExplorerView(page, scope)
        view.wait_shown()
        view.assert_fits()  # as the app opens
        view.set_answers(True)
        if scaled_voila.scale == 2:  # the largest: every worked solution shown too
            for k in range(view.solution_toggles.count()):
                view.solution_toggles.nth(k).click()
            page.wait_for_function(
                "scope => [...scope.querySelectorAll('button')].filter(b => b.innerText"
                ".includes('the solution')).every(b => b.innerText.includes('hide the solution'))"
                " && [...scope.querySelectorAll('.widget-html img')].every(i => i.complete)",
                arg=scope.element_handle())
            view.wait_settled()
        view.assert_fits()  # every answer shown
        assert_no_errors_on_page(watch, scope)
        assert not watch.outside_requests(), watch.outside_requests()
    finally:
        watch.close()
