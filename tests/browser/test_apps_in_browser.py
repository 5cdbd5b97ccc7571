"""Every notebook of the collection (:data:`planar3r.ui.collection.NOTEBOOKS`), driven in a real
browser: as a Voila app (what ``make present`` serves) and in JupyterLab after Run → Run All
Cells, where axe-core also checks every output the collection draws (WCAG 2.1 AA).

Each test waits for the explorer's widgets, shows the answers (a Voila app opens with them
hidden: a click on ``Show answers``; JupyterLab shows them from the start), moves a slider with
real key presses, and checks that the live figure's pixels changed and that the readout -- the
HTML beside the figure -- prints what ``planar3r`` computes for the slider values now shown (read
back from the page), with no JavaScript error and no Python traceback. A screenshot of each
interactive section is kept in ``artifacts/screenshots/``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import nbformat
import numpy as np
import pytest
from support.a11y import axe_violations, describe
from support.arms import exam_H
from support.browser import (
    CHANGE_TIMEOUT_MS,
    HIDE_ANSWERS,
    NOTEBOOKS,
    ExplorerView,
    assert_no_errors_on_page,
    images_differ,
    lab_notebook,
    lab_run_all,
    numbers_in,
    readout_row,
)

import planar3r
from planar3r import exam
from planar3r.ui.collection import NOTEBOOKS as COLLECTION

pytestmark = pytest.mark.browser

#: The cell tag that leaves a cell out of the app (notebooks/voila.json).
APP_HIDDEN_TAG = "hide-in-app"

#: A readout check: the row's label, the numbers it must print first, and their decimals.
Expected = list[tuple[str, list[float], int]]


@dataclass(frozen=True)
class Case:
    """How one notebook's explorer is exercised: which slider, which key, how often, and the
    numbers the readout must then print (a function of every slider's value, by label)."""

    number: str
    slider: str
    key: str
    presses: int
    step: float
    expected: Callable[[dict[str, float]], Expected]

    @property
    def notebook(self) -> str:
        """The notebook's file, from the collection."""
        return next(n.filename for n in COLLECTION if n.number == self.number)

    @property
    def name(self) -> str:
        return self.notebook.removesuffix(".ipynb")


def lengths(v: dict[str, float]) -> tuple[float, float, float]:
    return v["l1 [m]"], v["l2 [m]"], v["l3 [m]"]


def workspaces_expected(v: dict[str, float]) -> Expected:
    l1, l2, l3 = lengths(v)
    arm = planar3r.Planar3R(l1, l2, l3)
    (r1, R1), = arm.primary_workspace().annuli
    secondary = [r for piece in arm.secondary_workspace().annuli for r in piece]
    # the exam's closed form, for lengths where the secondary workspace is one annulus
    assert secondary == pytest.approx([l1 - l2 + l3, l1 + l2 - l3])
    return [("l1, l2, l3", [l1, l2, l3], 2), ("primary [r1, R1]", [r1, R1], 3),
            ("secondary", secondary, 3)]


def singularities_expected(v: dict[str, float]) -> Expected:
    arm = planar3r.Planar3R(*lengths(v))
    q = np.radians([v["q1 [deg]"], v["q2 [deg]"], v["q3 [deg]"]])
    tip = arm.fk(q)
    return [("tip (x, y)", [tip[0], tip[1]], 3),
            ("H = √det(J Jᵀ)", [float(exam_H(*arm.lengths, q[1], q[2]))], 4)]


def surface_expected(v: dict[str, float]) -> Expected:
    l1, l2, l3 = lengths(v)
    q2, q3 = np.radians([v["q2 [deg]"], v["q3 [deg]"]])
    best = planar3r.Planar3R(l1, l2, l3).max_manipulability()
    return [("H = √det(J Jᵀ)", [float(exam_H(l1, l2, l3, q2, q3))], 4),
            ("H* (refined)", [best.value], 4)]  # as the sheet prints H* (formats.manipulability)


def trajectory_expected(v: dict[str, float]) -> Expected:
    V = np.radians([v["V1 [deg/s]"], v["V2 [deg/s]"], v["V3 [deg/s]"]])
    A = np.radians([v["A1 [deg/s²]"], v["A2 [deg/s²]"], v["A3 [deg/s²]"]])
    goal = [v["x_B [m]"], v["y_B [m]"], np.radians(v["φ_B [deg]"])]
    plan = planar3r.plan_rest_to_rest(exam.ARM, exam.R_A, goal, V, A)
    return [("Minimum time T =", [plan.T], 4)]


#: How each notebook of the collection is exercised, by its number.
CASES = {
    # a longer last link shrinks the secondary annulus: radii l1 - l2 + l3 and l1 + l2 - l3
    "01": Case("01", "l3 [m]", "ArrowRight", 1, 0.05, workspaces_expected),
    # the elbow moves off 90 deg: tip and H (blitted pose path)
    "02": Case("02", "q2 [deg]", "ArrowRight", 1, 1.0, singularities_expected),
    # a length change recomputes the surface, the level curves and the refined H*
    "03": Case("03", "l3 [m]", "ArrowRight", 1, 0.05, surface_expected),
    # a slower joint 1 (90 -> 30 deg/s) makes the other elbow the fastest: T = 1.75 s
    "04": Case("04", "V1 [deg/s]", "ArrowLeft", 12, -5.0, trajectory_expected),
}


def case_of(number: str) -> Case:
    """The case of notebook ``number``: every notebook of the collection must have one."""
    assert number in CASES, f"notebook {number} of planar3r.ui.collection has no browser case " \
                            "(add one to CASES)"
    return CASES[number]


NUMBERS = [n.number for n in COLLECTION]


def explorer_of(page, scope, slider: str) -> ExplorerView:
    """The explorer (an output holding an ipympl figure) that has the slider ``slider``."""
    label = page.locator(".widget-slider .widget-label").filter(has_text=slider)
    output = scope.locator(".jp-OutputArea-output").filter(
        has=page.locator(".jupyter-matplotlib")).filter(has=label)
    return ExplorerView(page, output.last)


def assert_readout(text: str, expected: Expected) -> None:
    for label, values, decimals in expected:
        printed = numbers_in(readout_row(text, label))[:len(values)]
        assert printed == pytest.approx(values, abs=0.51 * 10.0**-decimals), \
            f"{label}: printed {printed}, planar3r gives {values}\nreadout:\n{text}"


def readout_matches(text: str, expected: Expected) -> bool:
    try:
        assert_readout(text, expected)
    except AssertionError:
        return False
    return True


def move_slider_and_check(case: Case, explorer: ExplorerView) -> tuple[bytes, float]:
    """Show the answers; press the case's key on its slider; check the slider, the readout and
    the picture. Returns the new picture and the seconds from the last key press to changed
    pixels (a rough figure, Playwright's round trips included: ``benchmarks/browser.py``
    measures it in the page)."""
    explorer.wait_shown()
    explorer.set_answers(True)
    explorer.assert_laid_out()
    before = explorer.slider_values()
    before_png, before_text = explorer.canvas_png(), explorer.readout_text()
    assert readout_matches(before_text, case.expected(before)), \
        f"initial readout disagrees with planar3r:\n{before_text}"

    explorer.press(case.slider, case.key, case.presses)
    pressed = time.monotonic()
    target = before[case.slider] + case.presses * case.step
    deadline = pressed + CHANGE_TIMEOUT_MS / 1000
    while True:
        after = explorer.slider_values()
        text = explorer.readout_text()
        done = after[case.slider] == pytest.approx(target) and readout_matches(
            text, case.expected(after))
        png = explorer.canvas_png() if done else before_png
        if done and images_differ(png, before_png):
            break
        if time.monotonic() > deadline:
            assert after[case.slider] == pytest.approx(target), \
                f"{case.slider} reads {after[case.slider]} after {case.presses} × {case.key}"
            assert_readout(text, case.expected(after))
            raise AssertionError("the readout changed but the figure's pixels did not")
        time.sleep(0.05)
    elapsed = time.monotonic() - pressed
    others = {k: v for k, v in after.items() if k != case.slider}
    assert others == {k: v for k, v in before.items() if k != case.slider}, \
        "a slider other than the one pressed moved"
    return png, elapsed


def app_hidden_cells(case: Case) -> tuple[list[str], list[str]]:
    """Ids of the notebook's cells that the app leaves out, and of those it shows."""
    nb = nbformat.read(NOTEBOOKS / case.notebook, as_version=4)
    hidden = [c.id for c in nb.cells if APP_HIDDEN_TAG in c.metadata.get("tags", [])]
    shown = [c.id for c in nb.cells if APP_HIDDEN_TAG not in c.metadata.get("tags", [])]
    return hidden, shown


@pytest.mark.parametrize("number", NUMBERS)
def test_notebook_works_as_a_voila_app(number, voila, page_watch, screenshots):
    case = case_of(number)
    page = page_watch.page
    page.set_viewport_size({"width": 1280, "height": 800})  # a projector's window
    page.goto(voila.url(f"voila/render/{case.notebook}"))
    explorer = explorer_of(page, page.locator("body"), case.slider)
    png, elapsed = move_slider_and_check(case, explorer)
    explorer.assert_fits()  # SCALE=1 (test_room_screen.py: 1.5 and 2)

    # app mode: no code, the worked solution left out through its cell tags
    body = page.locator("body")
    assert page.locator(".jp-InputArea-editor, .jp-InputPrompt").count() == 0, "code is shown"
    assert "from planar3r" not in body.inner_text(), "code is shown"
    hidden, shown = app_hidden_cells(case)
    assert hidden, f"no cell of {case.notebook} is tagged {APP_HIDDEN_TAG!r}: the app would " \
                   "show the whole worked solution"
    for cell_id in hidden:
        assert page.locator(f'[id="cell-id={cell_id}"]').count() == 0, \
            f"cell {cell_id}, tagged {APP_HIDDEN_TAG!r}, is in the app"
    for cell_id in shown:
        assert page.locator(f'[id="cell-id={cell_id}"]').count() == 1, \
            f"cell {cell_id} is missing from the app"

    explorer.scope.screenshot(path=screenshots / f"{case.name}-voila.png")
    print(f"{case.name}: key press -> new pixels in {elapsed:.2f} s")
    assert_no_errors_on_page(page_watch, body)


@pytest.mark.parametrize("number", NUMBERS)
def test_notebook_runs_and_responds_in_jupyterlab(number, lab, page_watch, screenshots):
    """After Run All, every output the collection draws passes axe (WCAG 2.1 AA, issue #19;
    JupyterLab's own chrome is not ours and is left out), and the explorer responds."""
    case = case_of(number)
    page = page_watch.page
    page.set_viewport_size({"width": 1280, "height": 1400})  # room for the whole explorer
    panel = lab_notebook(page, lab, case.notebook)
    lab_run_all(page, panel)
    panel.locator(".jupyter-matplotlib").first.wait_for()
    panel.locator(".p3r-figure-text[aria-live=polite]").first.wait_for()
    found = axe_violations(page, ".jp-OutputArea-output")
    assert not found, f"{number} in JupyterLab, after Run All:\n{describe(found)}"
    explorer = explorer_of(page, panel, case.slider)
    explorer.scope.scroll_into_view_if_needed()
    explorer.wait_shown()
    # not an app: the answers are shown from the start
    assert explorer.answers_label() == HIDE_ANSWERS and explorer.answers_shown()
    png, elapsed = move_slider_and_check(case, explorer)
    explorer.scope.screenshot(path=screenshots / f"{case.name}-jupyterlab.png")
    print(f"{case.name} in JupyterLab: key press -> new pixels in {elapsed:.2f} s")
    assert_no_errors_on_page(page_watch, panel)
