"""WCAG 2.1 AA in a real browser (issue #19): every notebook as a Voila app, as ``make present``
serves it, checked with axe-core (the rules tagged wcag2a, wcag2aa, wcag21a, wcag21aa) with the
answers hidden and shown, walked with the keyboard alone, its sliders' names and values read as
a screen reader gets them, its figure's text alternative followed as a slider moves, and its
questions' answers revealed one at a time. Each notebook's outputs in JupyterLab are checked
with axe where they are drawn there (``test_apps_in_browser.py``, after Run All).

One page per notebook serves this module's tests (opening an app starts a kernel and runs the
notebook, the most costly step): each test starts from the app as it opens -- every answer
hidden, every solution closed -- and a page on which a test failed is opened anew for the next.
The tests that move sliders read the values back from the page before computing their truth.

Truth: the answers looked for (or for their absence) are computed by ``planar3r`` from the
slider values read back from the page (tests/browser/test_lecture_mode.py), never read from the
page's answers.
"""

from __future__ import annotations

import re

import pytest
from support.a11y import axe_violations, describe, tab_walk
from support.browser import (
    CHANGE_TIMEOUT_MS,
    PageWatch,
    assert_no_errors_on_page,
    keep_picture_if_failed,
)
from support.questions import shown_with

from planar3r.ui.collection import NOTEBOOKS as COLLECTION

from .test_lecture_mode import (
    NUMBERS,
    Answer,
    given_away,
    missing,
    numbers,
    open_app,
    pair,
    singularity_answers,
    surface_answers,
    workspace_answers,
)

pytestmark = pytest.mark.browser

#: Each slider's accessible name, as the issue spells two of them ("link 1 length, m", "q2,
#: deg"), by its visible label.
NAMES = {"l1 [m]": "link 1 length, m", "l2 [m]": "link 2 length, m",
         "l3 [m]": "link 3 length, m", "q1 [deg]": "q1, deg", "q2 [deg]": "q2, deg",
         "q3 [deg]": "q3, deg"}
UNIT = re.compile(r"\[(.+)\]$")


def questions_of(number: str) -> tuple[str, ...]:
    return next(n for n in COLLECTION if n.number == number).explorer_class().questions


def figure_text(explorer):
    return explorer.scope.locator(".p3r-figure-text")


def wait_named(explorer) -> None:
    """Until the page script has named the explorer's controls and its figure (it runs on the
    frame after the widgets are drawn): every slider has its name, the figure its role."""
    explorer.page.wait_for_function(
        "scope => [...scope.querySelectorAll('[role=slider]')]"
        ".every(s => s.getAttribute('aria-label') && s.getAttribute('aria-valuetext'))"
        " && scope.querySelector('[role=img][aria-label]') !== null",
        arg=explorer.scope.element_handle(), timeout=CHANGE_TIMEOUT_MS)


class App:
    """One notebook's app, opened once for the module (:func:`app`)."""

    def __init__(self, number: str, browser, voila) -> None:
        self.number, self._browser, self._voila = number, browser, voila
        self.watch = None
        self.open()

    def open(self) -> None:
        if self.watch is not None:
            self.watch.close()
        self.watch = PageWatch(self._browser)
        self.explorer = open_app(self._voila, self.watch.page, self.number)
        wait_named(self.explorer)

    @property
    def page(self):
        return self.watch.page

    def as_opened(self) -> None:
        """Back to the app as it opens: every question's answers hidden, every solution
        closed (the sliders stay where a test left them)."""
        explorer, page = self.explorer, self.page
        changed = False
        for _ in range(explorer.scope.locator("button").count()):
            shown = explorer.scope.locator("button").filter(has_text=" — hide its answers")
            if not shown.count():
                break
            button = shown.first
            handle = button.element_handle()
            button.click()
            page.wait_for_function("b => b.innerText.includes('show its answers')", arg=handle,
                                   timeout=CHANGE_TIMEOUT_MS)
            changed = True
        if explorer.answers_shown():
            explorer.set_answers(False)
        opened = [explorer.solution_toggles.nth(k).element_handle()
                  for k in range(explorer.solution_toggles.count())
                  if "hide the solution" in explorer.solution_toggles.nth(k).inner_text()]
        for toggle in opened:
            toggle.click()
        if opened:
            page.wait_for_function(
                "toggles => toggles.every(b => b.innerText.includes('show the solution'))",
                arg=opened, timeout=CHANGE_TIMEOUT_MS)
        if changed or opened:
            explorer.wait_settled()

    def close(self) -> None:
        self.watch.close()


@pytest.fixture(scope="module", params=NUMBERS)
def app(request, browser, voila):
    """Notebook ``number``'s app as ``make present`` serves it, one page for the module."""
    opened = App(request.param, browser, voila)
    yield opened
    opened.close()


@pytest.fixture
def as_opened(app, request):
    """The module's page of a notebook, as the app opens; kept as a picture if the test fails,
    and then opened anew for the next test."""
    app.as_opened()
    yield app
    if keep_picture_if_failed(request, app.watch):
        app.open()


def test_no_serious_axe_violation_with_the_answers_hidden_and_shown(as_opened):
    number, page, explorer = as_opened.number, as_opened.page, as_opened.explorer
    found = axe_violations(page)
    assert not found, f"{number}, answers hidden:\n{describe(found)}"
    explorer.set_answers(True)
    for k in range(explorer.solution_toggles.count()):  # every solution open: its pictures too
        explorer.solution_toggles.nth(k).click()
    page.wait_for_function(
        "([panels, n]) => panels.filter(p => p.querySelector('img')).length === n",
        arg=[explorer.solution_panels.element_handles(), explorer.solution_toggles.count()],
        timeout=CHANGE_TIMEOUT_MS)
    found = axe_violations(page)
    assert not found, f"{number}, answers and solutions shown:\n{describe(found)}"
    assert_no_errors_on_page(as_opened.watch, page.locator("body"))


#: For the notebooks with several questions: what each question's answers are (computed from
#: the slider values), each looked for in the explorer once that question is revealed (with
#: those it builds on, tests/support/questions.py), and for its absence while it is not shown.
def _primary(v):
    import planar3r

    arm = planar3r.Planar3R(v["l1 [m]"], v["l2 [m]"], v["l3 [m]"])
    radii = [r for a in arm.primary_workspace().annuli for r in a]
    return numbers("primary radius", [r for r in radii if r != v["l3 [m]"]], 2, [])


def _secondary(v):
    return [a for a in workspace_answers(v) if a.what.startswith("secondary")]


def _verdict(v):
    return [a for a in singularity_answers(v)]


def _sum_of_squares(v):
    from planar3r.exam import answers

    head = answers.SUM_OF_SQUARES.split(" = (")[0]  # "H² = det(J Jᵀ)": eq. (1) itself
    return [Answer("eq. (1), H² as a sum of squares", pattern=re.escape(head) + r" = \(l1")]


def _zeros(v):
    return [pair(0, 0), pair(0, 180), pair(180, 0), pair(180, 180)]


def _maximum(v):
    return surface_answers(v)


def _trajectory_T(v):
    return [Answer("the minimum time T", pattern=r"Minimum time T =|takes T =")]


def _profiles_cases(v):
    return [Answer("each joint's case", pattern=r"case [abcd]")]


def _unique(v):
    import numpy as np

    import planar3r
    from planar3r import exam
    from planar3r.exam import answers

    V = np.radians([v["V1 [deg/s]"], v["V2 [deg/s]"], v["V3 [deg/s]"]])
    A = np.radians([v["A1 [deg/s²]"], v["A2 [deg/s²]"], v["A3 [deg/s²]"]])
    goal = [v["x_B [m]"], v["y_B [m]"], np.radians(v["φ_B [deg]"])]
    choice = answers.choose(planar3r.plan_rest_to_rest(exam.ARM, exam.R_A, goal, V, A))
    verdict = answers.uniqueness(choice).reason.split(":")[0]  # "Not unique" or "Unique"
    return [Answer("the uniqueness verdict", pattern=rf"\b{re.escape(verdict)}:")]


PER_QUESTION = {"01": [_primary, _secondary], "02": [_verdict, _sum_of_squares],
                "03": [_zeros, _maximum], "04": [_trajectory_T, _profiles_cases, _unique]}
#: A slider moved first, where the exam's numbers coincide across questions (in 01,
#: l2 + l3 = 0.75 m, printed by question 1, is question 2's r2): l2 0.50 -> 0.45 m.
MOVE_FIRST = {"01": ("l2 [m]", "ArrowLeft")}


def test_each_question_s_answers_are_revealed_on_their_own_in_any_order(as_opened):
    number, page, explorer = as_opened.number, as_opened.page, as_opened.explorer
    questions = questions_of(number)
    reveal = explorer.scope.locator("button").filter(has_text=" — show its answers")
    assert number in PER_QUESTION, f"notebook {number} has no case in PER_QUESTION"
    truths = PER_QUESTION[number]
    assert len(truths) == len(questions)
    assert [t.strip() for t in reveal.all_inner_texts()] == \
        [f"{q} — show its answers" for q in questions]
    if number in MOVE_FIRST:
        before = explorer.readout_text()
        explorer.press(*MOVE_FIRST[number])
        page.wait_for_function("([r, b]) => r.innerText !== b",
                               arg=[explorer.readout.element_handle(), before],
                               timeout=CHANGE_TIMEOUT_MS)
        explorer.wait_settled()
    values = explorer.slider_values()
    for k in reversed(range(len(questions))):  # the last question first: any order
        button = explorer.scope.locator("button").filter(has_text=questions[k]).filter(
            has_text="its answers")
        before = explorer.readout_text()
        button.click()
        page.wait_for_function(
            "([b, r, before]) => b.innerText.includes('hide its answers')"
            " && r.innerText !== before",
            arg=[button.element_handle(), explorer.readout.element_handle(), before],
            timeout=CHANGE_TIMEOUT_MS)
        explorer.wait_settled()
        # what answers: the readout and the text alternative (the buttons name the questions)
        text = explorer.readout_text() + "\n" + figure_text(explorer).inner_text()
        shown = shown_with(number, {k})
        for j in sorted(shown):  # its own answers and those it builds on, said so
            absent = missing(truths[j](values), text)
            assert not absent, (f"question {k + 1} revealed alone, the explorer lacks question "
                                f"{j + 1}'s {absent}")
        pulled = [questions[j].split(" — ")[0] for j in sorted(shown - {k})]
        if pulled:
            note = f"shown with the answers of {' and '.join(pulled)}, which it builds on"
            assert note in explorer.readout_text(), f"question {k + 1}: the screen says not"
        for j in range(len(questions)):
            if j not in shown:
                found = given_away(truths[j](values), text)
                assert not found, (f"question {k + 1} revealed alone gives question {j + 1} "
                                   f"away: {found}")
        assert explorer.answers_label() == "Show answers"
        revealed = explorer.readout_text()
        button.click()  # hidden again
        page.wait_for_function(
            "([b, r, before]) => b.innerText.includes('show its answers')"
            " && r.innerText !== before",
            arg=[button.element_handle(), explorer.readout.element_handle(), revealed],
            timeout=CHANGE_TIMEOUT_MS)
        explorer.wait_settled()
    # "Show answers" still shows every question's
    explorer.set_answers(True)
    explorer.wait_settled()
    text = explorer.readout_text() + "\n" + figure_text(explorer).inner_text()
    for k, truth in enumerate(truths):
        assert not missing(truth(values), text), f"Show answers left question {k + 1} hidden"
    assert [t.strip() for t in reveal.all_inner_texts()] == [], \
        "with every answer shown, a question's toggle still offers to show them"
    assert_no_errors_on_page(as_opened.watch, page.locator("body"))


def test_sliders_say_what_they_are_with_their_unit_and_their_value_with_it(as_opened):
    page, explorer = as_opened.page, as_opened.explorer
    sliders = explorer.scope.locator(".widget-slider").all()
    assert sliders
    for slider in sliders:
        label = slider.locator(".widget-label").inner_text().strip()
        unit = UNIT.search(label).group(1)
        handle = slider.locator("[role=slider]")
        page.wait_for_function("h => h.getAttribute('aria-label')", arg=handle.element_handle())
        name = handle.get_attribute("aria-label")
        assert name.endswith(f", {unit}"), f"{label}: accessible name {name!r} lacks the unit"
        assert name == NAMES.get(label, name)
        shown = slider.locator(".widget-readout").inner_text().strip()
        assert handle.get_attribute("aria-valuetext") == f"{shown} {unit}"
    # a key moves the value, and the value announced follows, with the unit
    first = sliders[0]
    handle = first.locator("[role=slider]")
    before = handle.get_attribute("aria-valuetext")
    handle.focus()
    page.keyboard.press("ArrowLeft")
    page.wait_for_function("([h, b]) => h.getAttribute('aria-valuetext') !== b",
                           arg=[handle.element_handle(), before], timeout=CHANGE_TIMEOUT_MS)
    unit = UNIT.search(first.locator(".widget-label").inner_text()).group(1)
    assert handle.get_attribute("aria-valuetext").endswith(f" {unit}")
    # every button says what it does: a name of its own, no icon-only button without a title
    for button in explorer.scope.locator("button").all():
        name = (button.inner_text().strip() or button.get_attribute("title") or
                button.get_attribute("aria-label") or "")
        assert name, f"a button without a name: {button.evaluate('b => b.outerHTML')[:200]}"


def test_the_keyboard_alone_reaches_every_control_and_leaves_the_figure(as_opened):
    page, explorer = as_opened.page, as_opened.explorer
    scope = explorer.scope
    first = scope.locator("[role=slider]").first
    controls = (scope.locator("[role=slider]").count() + scope.locator("button").count()
                + scope.locator("select").count())
    walk = tab_walk(page, first, 3 * controls + 10)
    names = [s and (s["slider"] or s["name"]) for s in walk]
    sliders = [s.locator(".widget-label").inner_text().strip()
               for s in scope.locator(".widget-slider").all()]
    reached = [s["slider"] for s in walk if s and s["role"] == "slider"]
    assert reached[:len(sliders)] == sliders, f"sliders out of reading order: {reached}"
    buttons = [t.strip() for t in scope.locator("button").all_inner_texts() if t.strip()]
    for text in buttons:
        assert any(s and s["text"] == text for s in walk), \
            f"{text!r} is never reached with Tab; the focus went {names}"
    order = [next(k for k, s in enumerate(walk) if s and s["text"] == t) for t in buttons]
    assert order == sorted(order), f"buttons out of reading order: {buttons} at {order}"
    inside = [k for k, s in enumerate(walk) if s and s["canvas"]]
    assert inside, f"the figure is never focused: {names}"
    k = inside[0]
    assert not (walk[k + 1] or {}).get("canvas"), "Tab does not leave the figure (a trap)"
    # the figure's toolbar (a row below it, planar3r/ui/a11y.py): every button reached with Tab
    # right after the figure, each named
    tools = explorer.scope.locator(".jupyter-matplotlib-toolbar button")
    assert tools.count() >= 5, f"the figure's toolbar has {tools.count()} buttons"
    reached = [s for s in walk[k + 1:k + 1 + tools.count()] if s and s["toolbar"]]
    assert len(reached) == tools.count(), \
        f"the toolbar's {tools.count()} buttons are not all reached right after the figure: {names}"
    assert all(s["name"] for s in reached), f"a toolbar button without a name: {reached}"
    assert {"Reset original view", "Download plot"} <= {s["name"] for s in reached}, reached
    after = [s["text"] for s in walk[k + 1:] if s and s["text"]]
    assert any(t.endswith(" — show the solution") for t in after), \
        f"after the figure the questions' buttons are never reached: {after}"
    for s in walk:  # the focus is always visible (in what the explorer draws)
        if s is not None and s["explorer"]:
            assert s["outline"] >= 2 or s["boxShadow"], f"no visible focus on {s}"
    # Shift-Tab leaves the figure backwards
    back = tab_walk(page, scope.locator(".jupyter-matplotlib-canvas-div").first, 1,
                    key="Shift+Tab")
    assert back[0]["canvas"] and back[1] and not back[1]["canvas"], \
        f"Shift-Tab does not leave the figure: {back}"
    # Enter on a toolbar button operates it (the view reset: a draw, no error)
    home = explorer.scope.locator(".jupyter-matplotlib-toolbar button[title='Reset original view']")
    home.focus()
    page.keyboard.press("Enter")
    explorer.wait_settled()
    # Enter on a focused button operates it
    toggle = explorer.answers_toggle
    toggle.focus()
    page.keyboard.press("Enter")
    page.wait_for_function("b => b.innerText.trim() === 'Hide answers'",
                           arg=toggle.element_handle(), timeout=CHANGE_TIMEOUT_MS)
    assert_no_errors_on_page(as_opened.watch, page.locator("body"))


def test_the_figure_has_a_polite_text_alternative_that_follows_the_sliders(as_opened):
    page, explorer = as_opened.page, as_opened.explorer
    region = figure_text(explorer)
    page.wait_for_function("r => r.getAttribute('aria-live') === 'polite'",
                           arg=region.element_handle())
    assert region.get_attribute("role") == "status"
    figure = explorer.scope.locator(".jupyter-matplotlib-canvas-div").first
    assert figure.get_attribute("role") == "img"
    assert (figure.get_attribute("aria-label") or "").startswith("Figure:")
    assert figure.get_attribute("aria-describedby") == region.get_attribute("id")
    before = region.inner_text()
    assert "answers hidden" in before
    slider = explorer.scope.locator("[role=slider]").last
    slider.focus()
    page.keyboard.press("ArrowLeft")
    page.wait_for_function("([r, b]) => r.innerText !== b", arg=[region.element_handle(), before],
                           timeout=CHANGE_TIMEOUT_MS)
    explorer.set_answers(True)
    page.wait_for_function("r => !r.innerText.includes('answers hidden')",
                           arg=region.element_handle(), timeout=CHANGE_TIMEOUT_MS)


def test_no_serious_axe_violation_in_the_practice_notebook(chromium_path, page_watch, tmp_path):
    """A student's practice notebook (``planar3r practice --seed 31``), executed as a Voila app."""
    import subprocess
    import sys

    from support.browser import isolated_env, start_voila

    folder = tmp_path / "practice"
    folder.mkdir()
    subprocess.run([sys.executable, "-m", "planar3r", "practice", "--seed", "31", "--out",
                    str(folder)], check=True, capture_output=True, timeout=120)
    path = next(folder.glob("practice-*.ipynb"))
    server = start_voila(folder, isolated_env(tmp_path / "jupyter"), tmp_path)
    try:
        page = page_watch.page
        page.goto(server.url(f"voila/render/{path.name}"))
        page.locator("body").locator("pre", has_text="not answered yet").first.wait_for()
        found = axe_violations(page, ".jp-Cell")
        assert not found, f"the practice notebook:\n{describe(found)}"
    finally:
        server.stop()
