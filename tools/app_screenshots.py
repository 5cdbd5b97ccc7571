"""The README's pictures of an app before and after "Show answers":
python tools/app_screenshots.py [NN]   (make screenshots; NN = 04 by default)

Serves the notebooks as the browser tests do (Voila on 127.0.0.1, an isolated Jupyter
environment, Debian's Chromium through Playwright), opens notebook NN as an app, and saves its
explorer as docs/app_NN_question.png (as the app opens: answers held back) and
docs/app_NN_answers.png (after a click on "Show answers").
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from support import browser as support  # noqa: E402

from planar3r.ui.collection import notebook  # noqa: E402


def main(argv: list[str]) -> None:
    entry = notebook(argv[0] if argv else "04")
    chromium = support.chromium_executable()
    if chromium is None:
        raise SystemExit(support.HOW_TO_GET_CHROMIUM)
    with support.collection_in_chromium("planar3r-screenshots-") as (server, browser):
        watch = support.PageWatch(browser, width=1500, height=1100)
        page = watch.page
        page.goto(server.url(f"voila/render/{entry.filename}"))
        scope = page.locator(".jp-OutputArea-output").filter(
            has=page.locator(".jupyter-matplotlib")).last
        view = support.ExplorerView(page, scope)
        view.wait_shown()
        view.wait_settled()  # the first full frame, and the text beside it
        out = ROOT / "docs"
        scope.screenshot(path=str(out / f"app_{entry.number}_question.png"))
        view.set_answers(True)
        view.wait_settled()
        scope.screenshot(path=str(out / f"app_{entry.number}_answers.png"))
        support.assert_no_errors_on_page(watch, scope)
        watch.close()
    print(f"wrote docs/app_{entry.number}_question.png and docs/app_{entry.number}_answers.png")


if __name__ == "__main__":
    main(sys.argv[1:])
