"""Lecture mode (issue #12), in a real browser: every notebook of the collection as a Voila app,
as ``make present`` serves it to a room.

- The app opens with the answers held back: the page shows none of the exam's answers, and the
  explorer none of those ``planar3r`` computes for its sliders' values; the toggle reads exactly
  ``Show answers``. A click on it shows them (the toggle then reads ``Hide answers``, the
  figure's pixels change); a second click hides them again, and a slider moved meanwhile keeps
  them hidden -- those of the new parameters included, which a last click then shows.
- Each question's button, ``"<question> — show the solution"``, reveals its worked solution: a
  panel with the steps, the exam's numbers among them, and a picture.

Where the answers come from: the page is searched for the exam's own printed numbers (the seed's
worked solution), and the explorer's output for what ``planar3r`` computes at the slider values
read back from the page -- never for anything read from the page's answers. A number "gives an
answer away" when the page prints it with a decimal point, as a number of its own (not part of a
longer number or of a name like ``q2``) and within half a unit of the answer's last decimal:
``1.5`` and ``1.5000`` are the exam's ``T = 1.5 s``, ``1.55`` and ``V2 = 120`` are not.

One page per notebook serves both its tests (:class:`LectureApp`): the solutions' test first,
the page then put back as it opened; the answers' test, which moves a slider, last.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import pytest
from support.arms import exam_H
from support.browser import (
    CHANGE_TIMEOUT_MS,
    HIDE_ANSWERS,
    HIDE_SOLUTION,
    SHOW_ANSWERS,
    SHOW_SOLUTION,
    ExplorerView,
    PageWatch,
    assert_no_errors_on_page,
    images_differ,
    keep_picture_if_failed,
    timing,
)

import planar3r
from planar3r import exam
from planar3r.ui.collection import NOTEBOOKS as COLLECTION

pytestmark = pytest.mark.browser

#: A number as printed: not preceded by a letter, digit or point (``q2``, ``T1``, ``1.5`` in
#: ``11.5``), not followed by a digit or point; with a decimal point.
NUMBER = re.compile(r"(?<![\w.])[-−]?\d+\.\d+(?![\d.])")


@dataclass(frozen=True)
class Answer:
    """What answers a question: a number printed to at least ``decimals`` decimals (any
    rounding of it), or a phrase matching ``pattern``."""

    what: str
    value: float | None = None
    decimals: int = 3
    pattern: str | None = None

    def found_in(self, text: str) -> list[str]:
        """The pieces of ``text`` that give this answer away (empty: none)."""
        if self.pattern is not None:
            return [m.group(0) for m in re.finditer(self.pattern, text)]
        found = []
        for token in NUMBER.findall(text):
            x = float(token.replace("−", "-"))
            if abs(x - self.value) < 0.51 * 10.0**-self.decimals:
                found.append(token)
        return found


def context(text: str, piece: str, width: int = 80) -> str:
    k = text.find(piece)
    return text[max(0, k - width):k + len(piece) + width].replace("\n", " ")


def lengths(v: dict[str, float]) -> tuple[float, float, float]:
    return v["l1 [m]"], v["l2 [m]"], v["l3 [m]"]


def data_of(v: dict[str, float]) -> list[float]:
    """The sliders' values: an answer equal to one of them cannot be hidden (r1 = l3 in the
    exam), so it is not looked for."""
    return list(v.values())


def numbers(what: str, values, decimals: int, data: list[float]) -> list[Answer]:
    tolerance = 0.51 * 10.0**-decimals
    return [Answer(f"{what} {value:.{decimals}f}", float(value), decimals) for value in values
            if not any(abs(value - d) < tolerance for d in data)]


def workspace_answers(v: dict[str, float]) -> list[Answer]:
    """Both workspaces' radii (m): r1, R1, and those of every piece of the secondary one."""
    arm = planar3r.Planar3R(*lengths(v))
    radii = [r for annulus in arm.primary_workspace().annuli for r in annulus]
    secondary = [r for annulus in arm.secondary_workspace().annuli for r in annulus]
    return (numbers("primary workspace radius", radii, 2, data_of(v))
            + numbers("secondary workspace radius", secondary, 2, data_of(v)))


#: A verdict on the configuration: "singular: ..." or "regular: ..." (the question itself asks
#: "is this configuration singular?", and the notebook says "the readout says singular, ...").
VERDICT = Answer("the singular / regular verdict", pattern=r"\b(?:singular|regular)\b\s*:")
H_STAR_NAME = Answer("H* (ASCII, as the readout names it)", pattern=r"H\*")


def singularity_answers(v: dict[str, float]) -> list[Answer]:
    best = planar3r.Planar3R(*lengths(v)).max_manipulability()
    return [VERDICT, H_STAR_NAME, *numbers("H* [m²]", [best.value], 3, data_of(v))]


def surface_answers(v: dict[str, float]) -> list[Answer]:
    best = planar3r.Planar3R(*lengths(v)).max_manipulability()
    q2, q3 = np.degrees(best.configurations[0])
    return (numbers("H* [m²]", [best.value], 3, data_of(v))
            + numbers("a maximiser [deg]", [q2, q3, -q2, -q3], 1, data_of(v)))


def trajectory_answers(v: dict[str, float]) -> list[Answer]:
    """Every candidate's time T and its joints' times T_i (s), but a zero (a joint that does
    not move)."""
    V = np.radians([v["V1 [deg/s]"], v["V2 [deg/s]"], v["V3 [deg/s]"]])
    A = np.radians([v["A1 [deg/s²]"], v["A2 [deg/s²]"], v["A3 [deg/s²]"]])
    goal = [v["x_B [m]"], v["y_B [m]"], np.radians(v["φ_B [deg]"])]
    plan = planar3r.plan_rest_to_rest(exam.ARM, exam.R_A, goal, V, A)
    times = [t for m in plan.candidates for t in (m.T, *m.joint_times) if t > 0]
    return numbers("a motion time [s]", sorted(set(np.round(times, 9))), 3, data_of(v))


@dataclass(frozen=True)
class Lecture:
    """How one notebook is taught: the exam's answers as the seed's solution prints them
    (looked for in the whole page), the answers of the explorer's parameters (looked for in its
    output), the slider moved with the answers hidden, and what its solutions must show."""

    number: str
    exam_answers: list[Answer]
    answers: Callable[[dict[str, float]], list[Answer]]
    slider: str
    key: str
    moved_to: float
    solutions: list[list[Answer]] = field(default_factory=list)


T_EXAM = Answer("T = 1.5 s", 1.5, 3)
T1_EXAM = Answer("T1'' = 1.1903 s", 1.1903, 2)
T3_EXAM = Answer("T3'' = 0.8645 s", 0.8645, 3)
H_STAR_EXAM = Answer("H* = 0.7955 m²", 0.7955, 3)


def pair(q2: int, q3: int) -> Answer:
    """A singular pair (q2, q3) in deg, as the exam lists them (0 or ±180)."""
    return Answer(f"(q2, q3) = ({q2}°, {q3}°)", pattern=rf"\(\s*[±-]?{q2}°,\s*[±-]?{q3}°\s*\)")


LECTURES = {
    # l3: 0.25 -> 0.20 m: radii 0.30, 1.70 and 0.70, 1.30 m
    "01": Lecture("01", [Answer("r2 = 0.75 m", 0.75, 2), Answer("R2 = 1.25 m", 1.25, 2),
                         Answer("R1 = 1.75 m", 1.75, 2)],
                  workspace_answers, "l3 [m]", "ArrowLeft", 0.20,
                  solutions=[[Answer("r1 = 0.25 m", 0.25, 2), Answer("R1 = 1.75 m", 1.75, 2)],
                             [Answer("r2 = 0.75 m", 0.75, 2), Answer("R2 = 1.25 m", 1.25, 2)]]),
    # q2: 90 -> -180 deg (Home): links 2 and 3 folded back onto link 1, a singularity
    "02": Lecture("02", [VERDICT, H_STAR_NAME, H_STAR_EXAM], singularity_answers, "q2 [deg]",
                  "Home", -180.0,
                  solutions=[[pair(0, 0), pair(0, 180), pair(180, 0), pair(180, 180)],
                             [Answer("H at (90°, 0°)", float(exam_H(*exam.LENGTHS,
                                                                     np.pi / 2, 0.0)), 4)]]),
    # l3: 0.25 -> 0.30 m: a new H* and new maximisers
    "03": Lecture("03", [H_STAR_EXAM], surface_answers, "l3 [m]", "ArrowRight", 0.30,
                  solutions=[[pair(0, 0), pair(0, 180), pair(180, 0), pair(180, 180)],
                             [H_STAR_EXAM]]),
    # A2: 160 -> 165 deg/s²: joint 2 coasts (case a), T = 1.477 s
    "04": Lecture("04", [T1_EXAM, T3_EXAM, T_EXAM], trajectory_answers, "A2 [deg/s²]",
                  "ArrowRight", 165.0,
                  solutions=[[T_EXAM, Answer("T' = 1.75 s", 1.75, 3)],
                             [T1_EXAM, Answer("T2'' = 1.5 s", 1.5, 3), T3_EXAM],
                             [Answer("not unique (the exam's verdict)",
                                     pattern=r"(?i)\bnot unique\b")]]),
}

NUMBERS = [n.number for n in COLLECTION]


def lecture_of(number: str) -> Lecture:
    assert number in LECTURES, f"notebook {number} of planar3r.ui.collection has no lecture case " \
                               "(add one to LECTURES)"
    return LECTURES[number]


def open_app(voila, page, number: str) -> ExplorerView:
    """Notebook ``number`` as an app; its explorer once shown."""
    filename = next(n.filename for n in COLLECTION if n.number == number)
    page.goto(voila.url(f"voila/render/{filename}"))
    output = page.locator(".jp-OutputArea-output").filter(
        has=page.locator(".jupyter-matplotlib")).filter(has=page.locator(".widget-slider"))
    explorer = ExplorerView(page, output.last)
    explorer.wait_shown()
    return explorer


def given_away(answers: list[Answer], text: str) -> list[str]:
    return [f"{a.what}: printed as {pieces[0]!r} in '…{context(text, pieces[0])}…'"
            for a in answers if (pieces := a.found_in(text))]


def missing(answers: list[Answer], text: str) -> list[str]:
    return [a.what for a in answers if not a.found_in(text)]


def assert_hidden(lecture: Lecture, page, explorer: ExplorerView, when: str) -> None:
    """Neither the exam's answers in the page nor the current parameters' in the explorer."""
    page_text = page.locator("body").inner_text()
    shown = given_away(lecture.exam_answers, page_text)
    assert not shown, f"{when}, with the answers hidden, the page gives away " + "; ".join(shown)
    values = explorer.slider_values()
    shown = given_away(lecture.answers(values), explorer.scope.inner_text())
    assert not shown, (f"{when}, with the answers hidden, the explorer (sliders at {values}) "
                       "gives away " + "; ".join(shown))


def assert_shown(lecture: Lecture, explorer: ExplorerView, answers: list[Answer],
                 when: str) -> None:
    text = explorer.scope.inner_text()
    absent = missing(answers, text)
    assert not absent, f"{when}, with the answers shown, the explorer lacks {absent}:\n{text}"


def wait_for_slider(explorer: ExplorerView, label: str, target: float, before_png: bytes,
                    timeout_ms: int = CHANGE_TIMEOUT_MS) -> None:
    """Until slider ``label`` reads ``target`` and the figure's pixels changed; then until the
    page settled (the readout and the frame may come in separate messages)."""
    deadline = time.monotonic() + timeout_ms / 1000
    while True:
        value = explorer.slider_values()[label]
        if value == pytest.approx(target) and images_differ(explorer.canvas_png(), before_png):
            explorer.wait_settled(max(1, int(1000 * (deadline - time.monotonic()))))
            return
        assert time.monotonic() < deadline, timing(
            f"{label} reads {value}, not {target}, or the figure did not change, after "
            f"{timeout_ms / 1000:.0f} s")
        time.sleep(0.05)


class LectureApp:
    """One notebook's app, opened as the room sees it and shared by this module's two tests of
    that notebook (opening an app starts a kernel and runs the notebook, the most costly step).

    The solutions test runs on it first: it only opens and closes the questions' solutions, and
    :meth:`restore` then closes every one it left open, hides the answers and puts back the
    window's size, so that the page is again as it opened (sliders at the exam's values). The
    answers test moves a slider: a page is never given out again after it. A page on which a
    test failed, or that could not be restored, is opened anew for the next test."""

    def __init__(self, number: str, browser, voila) -> None:
        self.number, self._browser, self._voila = number, browser, voila
        self.watch, self.explorer, self.fresh = None, None, False

    def open(self) -> None:
        self.close()
        self.watch = PageWatch(self._browser)
        self.explorer = open_app(self._voila, self.watch.page, self.number)
        self.fresh = True

    def take_fresh(self, keep: bool = False) -> ExplorerView:
        """The app as it opens; ``keep``: the test leaves its sliders alone (the page may serve
        the next test once restored)."""
        if not self.fresh:
            self.open()
        self.fresh = False
        self.kept = keep
        return self.explorer

    def restore(self) -> None:
        """Every solution closed, the answers hidden, the default window: as it opened."""
        explorer, page = self.explorer, self.watch.page
        page.set_viewport_size({"width": 1280, "height": 900})  # PageWatch's default
        opened = [explorer.solution_toggles.nth(k).element_handle()
                  for k in range(explorer.solution_toggles.count())
                  if HIDE_SOLUTION in explorer.solution_toggles.nth(k).inner_text()]
        for toggle in opened:
            toggle.click()
        page.wait_for_function(
            "([toggles, panels]) => toggles.every(b => !b.innerText.includes('hide the "
            "solution')) && panels.every(p => p.innerText.trim() === '')",
            arg=[[explorer.solution_toggles.nth(k).element_handle()
                  for k in range(explorer.solution_toggles.count())],
                 [explorer.solution_panels.nth(k).element_handle()
                  for k in range(explorer.solution_panels.count())]],
            timeout=CHANGE_TIMEOUT_MS)
        explorer.set_answers(False)
        explorer.wait_settled()
        self.fresh = True

    def close(self) -> None:
        if self.watch is not None:
            self.watch.close()
        self.watch = None


@pytest.fixture(scope="module", params=NUMBERS)
def lecture_app(request, browser, voila):
    """Notebook ``number``'s app as ``make present`` serves it, one page for its two tests
    (:class:`LectureApp`); a picture of it kept when a test fails."""
    app = LectureApp(request.param, browser, voila)
    app.open()
    yield app
    app.close()


@pytest.fixture(autouse=True)
def _picture_and_restore(request):
    """After each test: a picture of the page if it failed (and the page not given out again);
    else, after a test that kept the sliders, the page restored for the next test."""
    yield
    app = request.node.funcargs.get("lecture_app")
    if app is None or app.watch is None:
        return
    if keep_picture_if_failed(request, app.watch):
        app.fresh = False
    elif getattr(app, "kept", False):
        try:
            app.restore()
        except Exception as error:  # a page that cannot be restored is opened anew
            print(f"the page of {app.number} not restored ({error}): opened anew")
            app.fresh = False


def test_each_question_reveals_its_worked_solution(lecture_app, screenshots):
    number, page_watch = lecture_app.number, lecture_app.watch
    lecture = lecture_of(number)
    questions = next(n for n in COLLECTION if n.number == number).explorer_class().questions
    page = page_watch.page
    page.set_viewport_size({"width": 1280, "height": 3200})  # every panel on the screenshot
    explorer = lecture_app.take_fresh(keep=True)  # only toggles: the page is closed after
    toggles, panels = explorer.solution_toggles, explorer.solution_panels
    assert [t.strip() for t in toggles.all_inner_texts()] == \
        [f"{q}{SHOW_SOLUTION}" for q in questions]
    assert len(lecture.solutions) == len(questions), "a question without expected steps"
    assert all(not text.strip() for text in panels.all_inner_texts()), \
        "a solution is shown before its button was pressed"
    for k, (question, expected) in enumerate(zip(questions, lecture.solutions, strict=True)):
        toggles.nth(k).click()
        panel = panels.nth(k)
        page.wait_for_function(
            "([button, panel, label]) => button.innerText.trim() === label"
            " && panel.querySelector('li') && panel.querySelector('img')"
            " && panel.querySelector('img').complete",
            arg=[toggles.nth(k).element_handle(), panel.element_handle(),
                 f"{question}{HIDE_SOLUTION}"], timeout=CHANGE_TIMEOUT_MS)
        steps = [s.strip() for s in panel.locator("li").all_inner_texts()]
        assert steps and all(steps), f"{question}: empty steps {steps}"
        image = panel.locator("img")
        assert image.count() == 1
        assert (image.get_attribute("src") or "").startswith("data:image/png;base64,")
        width, height = image.evaluate("img => [img.naturalWidth, img.naturalHeight]")
        assert width > 100 and height > 100, f"{question}: the picture is {width} x {height}"
        assert image.is_visible()
        absent = missing(expected, panel.inner_text())
        assert not absent, f"{question}: the solution lacks {absent}:\n{panel.inner_text()}"
    explorer.scope.screenshot(path=screenshots / f"{number}-lecture-solutions.png")

    toggles.nth(0).click()  # closed again
    page.wait_for_function(
        "([button, label]) => button.innerText.trim() === label",
        arg=[toggles.nth(0).element_handle(), f"{questions[0]}{SHOW_SOLUTION}"])
    page.wait_for_function("panel => panel.innerText.trim() === ''",
                           arg=panels.nth(0).element_handle())
    assert explorer.answers_label() == SHOW_ANSWERS, "a solution button showed the answers"
    assert_no_errors_on_page(page_watch, page.locator("body"))


def test_the_app_holds_the_answers_back_until_the_toggle_is_pressed(lecture_app, screenshots):
    number, page_watch = lecture_app.number, lecture_app.watch
    lecture = lecture_of(number)
    page = page_watch.page
    explorer = lecture_app.take_fresh()  # the sliders are moved: the page is not reused after
    assert explorer.answers_label() == SHOW_ANSWERS and not explorer.answers_shown(), \
        f"an app opens with the answers hidden, the toggle reading {SHOW_ANSWERS!r}; it reads " \
        f"{explorer.answers_label()!r}"
    assert "Question" in explorer.readout_text(), "the hidden readout states no question"
    assert_hidden(lecture, page, explorer, "as the app opens")
    exam_values = explorer.slider_values()
    hidden_png, hidden_bitmap = explorer.canvas_png(), explorer.canvas_bitmap()

    explorer.set_answers(True)
    assert explorer.answers_label() == HIDE_ANSWERS and explorer.answers_shown()
    assert_shown(lecture, explorer, lecture.exam_answers, "after one click")
    assert_shown(lecture, explorer, lecture.answers(exam_values), "after one click")
    assert images_differ(explorer.canvas_png(), hidden_png), \
        "the figure looks the same with the answers shown"
    explorer.scope.screenshot(path=screenshots / f"{number}-lecture-answers-shown.png")

    explorer.set_answers(False)
    assert explorer.answers_label() == SHOW_ANSWERS and not explorer.answers_shown()
    assert_hidden(lecture, page, explorer, "after a second click")
    # the frame may come well after the readout on a busy machine: until it is that picture
    explorer.wait_for_picture(
        hidden_bitmap, "hidden again, the figure is not the picture it showed before the answers")

    before = explorer.canvas_png()
    explorer.press(lecture.slider, lecture.key)
    wait_for_slider(explorer, lecture.slider, lecture.moved_to, before)
    assert explorer.answers_label() == SHOW_ANSWERS, "a slider move showed the answers"
    assert_hidden(lecture, page, explorer, f"after {lecture.key} on {lecture.slider}")
    moved = explorer.slider_values()
    explorer.scope.screenshot(path=screenshots / f"{number}-lecture-answers-hidden.png")

    # the answers just checked as hidden are those of the new parameters: a click shows them
    explorer.set_answers(True)
    assert explorer.slider_values() == moved
    assert_shown(lecture, explorer, lecture.answers(moved), "after the slider move and a click")
    assert_no_errors_on_page(page_watch, page.locator("body"))
