"""Each exam question reveals only what it should (issue 27): in every explorer of the collection,
driven in Python (no browser), each question revealed alone -- and with every earlier one --
shows its own answers and those of the questions it presupposes, says so on the screen, and
shows nothing of any other question's answers, in any text a page would show: the readout, the
text alternative ("The figure in words"), every title, legend label and visible text of the
figure, and every visible artist's label.

Truth: each question's answers are computed here from the answer objects of
:mod:`planar3r.exam.answers` for the explorer's slider values (read back from its sliders), not
read from what the explorer prints; and which question presupposes which is the exam's logic,
written here (04's profiles and uniqueness are those of question 1's fastest motion; 01's
secondary workspace is drawn over the primary one; 03's maximum is read from question 1's plot).
"""

from __future__ import annotations

import html
import math
import re

import numpy as np
import pytest
from matplotlib.text import Text
from support.questions import PRESUPPOSES, shown_with

from planar3r import exam, plan_rest_to_rest
from planar3r.core import formats
from planar3r.exam import answers
from planar3r.ui.collection import NOTEBOOKS


def lengths(v) -> tuple[float, float, float]:
    return v["l1"], v["l2"], v["l3"]


def workspace_answers(v) -> list[list[str]]:
    p = answers.primary_workspace(*lengths(v))
    s = answers.secondary_workspace(*lengths(v))
    return [[p.reason, answers.region_text(p.region), formats.interval(p.r1, p.R1)],
            [s.reason, *(piece.reason for piece in s.pieces), answers.region_text(s.region),
             *(formats.interval(a, b) for a, b in s.region.annuli)]]


def singularity_answers(v) -> list[list[str]]:
    q2, q3 = math.radians(v["q2"]), math.radians(v["q3"])
    derivation = answers.singularities(*lengths(v))
    best = answers.max_manipulability(*lengths(v))
    verdict = answers.configuration_verdict(*lengths(v), q2, q3)
    return [[verdict.reason, formats.manipulability(best.value), derivation.pairs],
            # (that H does not depend on q1 the exam's question says itself: the form is asked)
            [derivation.squares, derivation.with_numbers]]


def surface_answers(v) -> list[list[str]]:
    q2, q3 = math.radians(v["q2"]), math.radians(v["q3"])
    surface = answers.manipulability_surface(*lengths(v))
    best = answers.max_manipulability(*lengths(v))
    verdict = answers.configuration_verdict(*lengths(v), q2, q3)
    return [[surface.zeros, surface.size, verdict.reason],
            [formats.manipulability(best.value), *(formats.vector(c) for c in
                                                    best.configurations)]]


def trajectory_answers(v) -> list[list[str]]:
    V = np.radians([v["V1"], v["V2"], v["V3"]])
    A = np.radians([v["A1"], v["A2"], v["A3"]])
    goal = [v["x_B"], v["y_B"], math.radians(v["phi_B"])]
    choice = answers.choose(plan_rest_to_rest(exam.ARM, exam.R_A, goal, V, A))
    joints = choice.fastest.times.joints
    return [[choice.formula, choice.fastest.label],
            [*(j.reason for j in joints), *(f"joint {j.joint}: case {j.case}" for j in joints)],
            [answers.uniqueness(choice).reason]]


TRUTH = {"01": workspace_answers, "02": singularity_answers, "03": surface_answers,
         "04": trajectory_answers}


def plain(text: str) -> str:
    """A text as compared: tags removed, entities read, TeX's $ dropped, blanks collapsed,
    lower case (a clause of an answer starts a sentence with a capital)."""
    text = html.unescape(re.sub(r"<[^>]+>", " ", text)).replace("$", "")
    return re.sub(r"\s+", " ", text).strip().lower()


def needle(answer: str) -> str:
    return plain(answer).rstrip(".")


def visible_artists(artist):
    """The artist and every descendant drawn with it (a hidden parent hides its children)."""
    if not artist.get_visible():
        return
    yield artist
    for child in artist.get_children():
        yield from visible_artists(child)


def figure_texts(explorer) -> str:
    """Every text the figure shows: titles, legend labels, notes, tick labels, and the label
    of every visible artist (what a legend of it would say)."""
    parts = []
    for artist in visible_artists(explorer.fig):
        if isinstance(artist, Text):
            parts.append(artist.get_text())
        label = artist.get_label()  # (an axis's is its label, a Text: taken above)
        if isinstance(label, str) and label and not label.startswith("_"):
            parts.append(label)
    return " | ".join(parts)


def readout_and_words(explorer) -> str:
    return plain(explorer.readout.value) + " | " + plain(" ".join(explorer.describe()))


def everything(explorer) -> str:
    """Every text the page would show of the explorer but its buttons (which name the
    questions)."""
    return readout_and_words(explorer) + " | " + plain(figure_texts(explorer))


def reveal_only(explorer, shown: set[int]) -> None:
    """Turn question ``k``'s own toggle on exactly for ``k`` in ``shown``, the others off."""
    for k, button in enumerate(explorer.reveal_buttons):
        button.value = k in shown
    assert [explorer.reveal_buttons[k].value for k in range(len(explorer.questions))] == [
        k in shown for k in range(len(explorer.questions))]


def states(n: int) -> list[set[int]]:
    """Each question alone, and each with every earlier one."""
    found = []
    for k in range(n):
        for shown in ({k}, set(range(k + 1))):
            if shown not in found:
                found.append(shown)
    return found


@pytest.fixture(scope="module", params=[entry.number for entry in NOTEBOOKS])
def case(request):
    entry = next(e for e in NOTEBOOKS if e.number == request.param)
    explorer = entry.explorer_class()(show_answers=False)
    return request.param, explorer


def test_every_question_declares_what_it_presupposes_as_the_exam_does(case):
    number, explorer = case
    assert number in PRESUPPOSES, f"notebook {number} has no case here"
    assert tuple(q.presupposes for q in explorer.views) == PRESUPPOSES[number]
    assert explorer.questions == tuple(q.name for q in explorer.views)
    assert all(q.startswith("Question ") and " — " in q for q in explorer.questions)


def test_with_every_answer_hidden_no_question_is_answered(case):
    number, explorer = case
    reveal_only(explorer, set())
    truth = TRUTH[number](explorer.values())
    text = everything(explorer)
    for k, found in enumerate(truth):
        shown = [a for a in found if needle(a) in text]
        assert not shown, f"{number}, every answer hidden, gives question {k + 1} away: {shown}"
    # each question asks itself, naming its own toggle
    for name in explorer.questions:
        assert plain(f"Press “{name} — show its answers”") in plain(explorer.readout.value)


@pytest.mark.parametrize("which", range(3))
def test_a_question_revealed_shows_its_answers_and_what_it_builds_on_and_nothing_else(case,
                                                                                      which):
    number, explorer = case
    n = len(explorer.questions)
    todo = [s for s in states(n) if max(s) == which]
    if not todo:
        pytest.skip(f"{number} has {n} questions")
    truth = TRUTH[number](explorer.values())
    for revealed in todo:
        reveal_only(explorer, revealed)
        shown = shown_with(number, revealed)
        said, text = readout_and_words(explorer), everything(explorer)
        when = f"{number}, questions {sorted(k + 1 for k in revealed)} revealed"
        for k in range(n):
            if k in shown:  # its answers, in the readout and the text alternative
                missing = [a for a in truth[k] if needle(a) not in said]
                assert not missing, f"{when}: question {k + 1}'s answers missing: {missing}"
            else:  # nothing of it, anywhere
                leaked = [a for a in truth[k] if needle(a) in text]
                assert not leaked, f"{when}: question {k + 1}'s answers shown: {leaked}"
        for k in sorted(revealed):  # what it builds on, said so
            pulled = [j for j in PRESUPPOSES[number][k] if j not in revealed]
            if pulled:
                names = [explorer.questions[j].split(" — ")[0] for j in pulled]
                note = plain(f"shown with the answers of {' and '.join(names)}, which it "
                             "builds on")
                assert note in plain(explorer.readout.value), f"{when}: the readout says not"
                assert note in plain(" ".join(explorer.describe())), \
                    f"{when}: the text alternative says not"
        for k in range(n):  # a hidden question names its own toggle
            press = plain(f"Press “{explorer.questions[k]} — show its answers”")
            assert (press in plain(explorer.readout.value)) is (k not in shown), (when, k)


def test_the_answers_follow_a_slider_moved_while_one_question_is_revealed(case):
    number, explorer = case
    name = next(n for n in explorer.controls if n in ("l3", "q2", "V1"))
    control = explorer.controls[name]
    before = control.value
    last = len(explorer.questions) - 1
    try:
        reveal_only(explorer, {last})
        step = 2 * control.step if control.value + 2 * control.step <= control.max else \
            -2 * control.step
        explorer.set(**{name: round(control.value + step, 10)})
        truth = TRUTH[number](explorer.values())
        shown = shown_with(number, {last})
        said, text = readout_and_words(explorer), everything(explorer)
        for k in range(last + 1):
            if k in shown:
                assert all(needle(a) in said for a in truth[k]), (number, k)
            else:
                assert not any(needle(a) in text for a in truth[k]), (number, k)
    finally:
        explorer.set(**{name: before})

