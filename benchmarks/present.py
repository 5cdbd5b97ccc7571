"""Rows 4: time to interactive of ``make present``, from an address typed to a live slider.

The same set-up as the browser tests (``tests/support/present.py``): ``make present
NB=..`` on a free 127.0.0.1 port, in an isolated Jupyter environment, with its defaults (a pool
of preheated kernels, figures at SCALE 1.5), and Debian's Chromium driven by Playwright, a fresh
browser context (empty cache) per page. A page's time runs from asking for its address to the
first frame that a key press on a slider changed (pixels and readout), the key being pressed as
soon as the slider, a drawn figure and a readout are shown.

- **cold start to ready**: from launching ``make present`` (its pool of 10 kernels) to its
  ``present: ready`` line: Voila's start, every pool kernel started and its notebook run.
- **warm**: a page asked for then, as the room opens them: the server's pool has run the
  notebook (``present: ready``) and, between samples, the kernel that replaced the one a page
  took has too; each page is then closed as a tab is, which shuts its kernel down.
- **beyond the pool** (``POOL=0``): a kernel started for the page and the notebook run then, as
  without preheating (or for a page asked for while the pool refills).

The browser runs on the same machine as the server here (in a room it does not), and this
machine's other work counts in; the load average is in the table's header.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from .timing import Budget, Row

ROOT = Path(__file__).resolve().parents[1]

#: Issue #31: a cold ``make present`` says ``present: ready`` (a pool of 10) within 10 s, and a
#: page opened then is live within 2 s.
READY_BUDGET_S, WARM_BUDGET_S = 10.0, 2.0
NOTEBOOKS = ("01", "02", "03", "04")


def _support():
    """The browser tests' helpers (``tests/browser``), or the reason they cannot run."""
    sys.path.insert(0, str(ROOT / "tests"))
    from support import browser as browser_support
    from support import present as present_support

    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return None, None, "Playwright is not installed (requirements-dev.txt)"
    if browser_support.chromium_executable() is None:
        return None, None, "no Chromium (sudo apt-get install chromium)"
    return browser_support, present_support, ""


def _one_notebook(nb: str, browser, bs, ps, base: Path, warm_samples: int,
                  pool: int | None = None) -> list[Row]:
    slider, key = ps.LIVE_SLIDER[nb]
    env = ps.present_env(bs.isolated_env(base / f"jupyter-{nb}"))
    label = f"time to interactive, `make present NB={nb}`"
    rows = []
    # a pool smaller than make present's default (--quick): fewer kernels to preheat, the same
    # page once one is warm
    make_vars = () if pool is None else (f"POOL={pool}",)
    smaller = "" if pool is None else f" (a pool of {pool}, --quick)"

    launched = time.monotonic()
    server = ps.start_present(nb, env, base, *make_vars, port=bs.free_port())
    try:
        server.wait_ready(timeout=600)
        ready = time.monotonic() - launched
        rows.append(Row(f"{label}: cold start to `present: ready`", [ready], "s",
                        Budget(READY_BUDGET_S),
                        note=f"from launching `make present`{smaller} to its ready line: "
                             "Voila's start, every pool kernel started and its notebook run"))
        server.wait_pool_warm(timeout=600)
        samples, shown, failed = [], [], ""
        for _ in range(warm_samples):
            watch = bs.PageWatch(browser)
            page = ps.time_to_interactive(watch, server.local_url(), slider, key)
            if page.live_s is None:
                failed = page.state()
            else:
                samples.append(page.live_s)
                shown.append(page.shown_s)
            ps.close_page(watch, server)  # as a tab closed: its kernel is shut down
            server.wait_pool_warm(timeout=600)
        note = (f"a fresh page{smaller}; slider shown after "
                f"{sorted(shown)[len(shown) // 2]:.2f} s (median), then a key press"
                if shown else "")
        if failed:
            note += f"; a page was **not live**: {failed}"
        rows.append(Row(f"{label}: warm server", samples, "s", Budget(WARM_BUDGET_S), note))
    finally:
        server.stop()
    return rows


def _beyond_the_pool(nb: str, browser, bs, ps, base: Path, samples_n: int) -> Row:
    slider, key = ps.LIVE_SLIDER[nb]
    env = ps.present_env(bs.isolated_env(base / f"jupyter-{nb}-nopool"))
    server = ps.start_present(nb, env, base, "POOL=0", port=bs.free_port())
    samples = []
    try:
        for _ in range(samples_n):
            watch = bs.PageWatch(browser)
            page = ps.time_to_interactive(watch, server.local_url(), slider, key)
            if page.live_s is not None:
                samples.append(page.live_s)
            ps.close_page(watch, server)  # until the server shut the page's kernel down
    finally:
        server.stop()
    return Row(f"time to interactive, `make present NB={nb} POOL=0`: a kernel per page", samples,
               "s", note="no preheating: the kernel starts and runs the notebook for the page")


def rows(quick: bool = False) -> list[Row]:
    """Cold and warm rows for every notebook (01 only, with a pool of 2 kernels, when
    ``quick``), and one without a pool."""
    notebooks = NOTEBOOKS[:1] if quick else NOTEBOOKS
    bs, ps, missing = _support()
    if missing:
        return [Row("time to interactive, `make present`", [], "s", Budget(WARM_BUDGET_S),
                    note=f"not measured: {missing}")]
    from playwright.sync_api import sync_playwright

    out = []
    with tempfile.TemporaryDirectory(prefix="planar3r-present-bench-") as tmp, \
            sync_playwright() as playwright:
        browser = bs.launch_chromium(playwright)
        try:
            for nb in notebooks:
                out += _one_notebook(nb, browser, bs, ps, Path(tmp), 2 if quick else 5,
                                     pool=2 if quick else None)
            out.append(_beyond_the_pool("01", browser, bs, ps, Path(tmp), 1 if quick else 3))
        finally:
            browser.close()
    return out
