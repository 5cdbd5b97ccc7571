"""The README's pictures of an app before and after "Show answers", as ``make present`` shows
them: ``python tools/app_screenshots.py [NN]`` (``make screenshots``; NN = 04 by default).

Runs ``make present NB=NN`` with its defaults (its ``SCALE``; a pool of one kernel) on a free
127.0.0.1 port, in an isolated Jupyter environment, opens the app in Debian's Chromium
(Playwright) in a :data:`WINDOW` window, a projector's, and saves its explorer as
``docs/app_NN_question.png`` (as the app opens: answers held back) and
``docs/app_NN_answers.png`` (after a click on "Show answers").

It also writes what each picture was made from into :data:`MANIFEST`
(``docs/app_screenshots.json``): the scale and window, the notebook's cell that makes the
explorer, and what the explorer shows in each state -- its readout, the figure in words, the
controls and buttons, the figure's size (:func:`made_from`, computed from the package as it
is) -- with each picture's size and SHA-256.
``tests/tools/test_app_screenshots.py`` computes the same from the current code and fails,
naming what changed, when a picture is stale: cheap (no browser) and robust (no pixels
compared, so a new font renderer does not make it fail, a changed readout does).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

#: A projector's window, as the README's pictures are taken (width, height in px).
WINDOW = (1280, 800)
#: What each picture was made from (see the module's docstring).
MANIFEST = ROOT / "docs" / "app_screenshots.json"
#: The two states pictured: as the app opens, and after "Show answers".
STATES = {"question": False, "answers": True}


def picture_path(number: str, state: str) -> Path:
    return ROOT / "docs" / f"app_{number}_{state}.png"


def explorer_cell(number: str) -> str:
    """The source of the notebook's cell that makes its explorer (shown in the app)."""
    import nbformat

    from planar3r.ui.collection import notebook

    entry = notebook(number)
    name = entry.explorer.split(":")[1]
    nb = nbformat.read(ROOT / "notebooks" / entry.filename, as_version=4)
    cells = [c.source for c in nb.cells if c.cell_type == "code" and f"{name}(" in c.source
             and "hide-in-app" not in c.metadata.get("tags", [])]
    if len(cells) != 1:
        raise ValueError(f"notebook {number}: {len(cells)} cells shown in the app make {name}")
    return cells[0]


def made_from(number: str, scale: str) -> dict:
    """What notebook ``number``'s explorer shows as an app at ``SCALE=scale``, in each state of
    :data:`STATES`, computed from the package (the explorer made as the notebook's cell makes
    it, shown as Voila shows it: answers held back): readout and figure in words (their HTML),
    controls (description and value), buttons, figure size (px)."""
    from planar3r.ui.collection import notebook
    from planar3r.ui.environment import SCALE_VARIABLE

    cell = explorer_cell(number)
    call = cell.strip().splitlines()[-1]
    name = notebook(number).explorer.split(":")[1]
    if not re.fullmatch(rf"{name}\(\)", call):
        raise ValueError(f"notebook {number}'s explorer cell ends with {call!r}, not {name}(): "
                         "made_from would not make the explorer the app shows")
    saved = os.environ.get(SCALE_VARIABLE)
    os.environ[SCALE_VARIABLE] = scale
    try:
        states = {}
        for state, shown in STATES.items():
            explorer = notebook(number).explorer_class()(show_answers=False)
            if shown:
                explorer.answers_button.value = True
            states[state] = {
                "readout": explorer.readout.value,
                "figure_text": explorer.figure_text.value,
                "controls": [[getattr(c, "description", ""), c.value]
                             for c in explorer.controls.values()],
                "buttons": [explorer.answers_button.description,
                            *(b.description for b in explorer.reveal_buttons),
                            *(b.description for b, _ in explorer.reveal.solutions)],
                "figure_px": list(explorer.fig.canvas.get_width_height()),
            }
    finally:
        if saved is None:
            os.environ.pop(SCALE_VARIABLE, None)
        else:
            os.environ[SCALE_VARIABLE] = saved
    return {"scale": scale, "window": list(WINDOW), "cell": cell, "states": states}


def picture_record(path: Path) -> dict:
    """A picture's size (px) and SHA-256, as the manifest keeps them."""
    from PIL import Image

    with Image.open(path) as image:
        size = list(image.size)
    return {"file": path.name, "size": size,
            "sha256": hashlib.sha256(path.read_bytes()).hexdigest()}


def main(argv: list[str]) -> None:
    from playwright.sync_api import sync_playwright
    from support import browser as support
    from support import present

    from planar3r.ui.collection import notebook

    entry = notebook(argv[0] if argv else "04")
    if support.chromium_executable() is None:
        raise SystemExit(support.HOW_TO_GET_CHROMIUM)
    with tempfile.TemporaryDirectory(prefix="planar3r-screenshots-") as folder, \
            sync_playwright() as playwright:
        base = Path(folder)
        env = present.present_env(support.isolated_env(base / "jupyter"))
        server = present.start_present(entry.number, env, base, "POOL=1",
                                       port=support.free_port())
        browser = support.launch_chromium(playwright)
        try:
            scale = re.search(r"figures and readouts x (\S+);", server.log_text()).group(1)
            server.wait_ready()
            watch = support.PageWatch(browser, width=WINDOW[0], height=WINDOW[1])
            page = watch.page
            page.goto(server.local_url())
            scope = page.locator(".jp-OutputArea-output").filter(
                has=page.locator(".jupyter-matplotlib")).last
            view = support.ExplorerView(page, scope)
            view.wait_shown()
            view.wait_settled()  # the first full frame, and the text beside it
            for state, shown in STATES.items():
                view.set_answers(shown)
                view.wait_settled()
                view.assert_fits()
                # a window as tall as the explorer for the picture (Chromium paints only what
                # is in view; Voila's page scrolls in a box of its own), as wide: the same
                # layout, all of the explorer in view
                box = scope.bounding_box()
                height = int(box["y"] + box["height"]) + 40
                page.set_viewport_size({"width": WINDOW[0], "height": max(WINDOW[1], height)})
                view.wait_settled()
                scope.screenshot(path=str(picture_path(entry.number, state)))
                page.set_viewport_size({"width": WINDOW[0], "height": WINDOW[1]})
            support.assert_no_errors_on_page(watch, scope)
            watch.close()
        finally:
            browser.close()
            server.stop()
    record = made_from(entry.number, scale)
    record["pictures"] = {state: picture_record(picture_path(entry.number, state))
                          for state in STATES}
    manifest = json.loads(MANIFEST.read_text()) if MANIFEST.exists() else {}
    manifest[entry.number] = record
    MANIFEST.write_text(json.dumps(manifest, indent=1, ensure_ascii=False, sort_keys=True)
                        + "\n")
    print(f"wrote docs/app_{entry.number}_question.png, docs/app_{entry.number}_answers.png "
          f"(SCALE={scale}, a {WINDOW[0]}x{WINDOW[1]} window) and {MANIFEST.relative_to(ROOT)}")


if __name__ == "__main__":
    main(sys.argv[1:])
