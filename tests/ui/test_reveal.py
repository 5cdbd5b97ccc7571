"""planar3r.ui.reveal.Reveal alone (no figure, no explorer): the answers toggle and each
question's toggle keep each other in step, with their labels, the registered artists follow
them, and the solution panels open, close and follow the parameters."""

from __future__ import annotations

import pytest
from matplotlib.lines import Line2D

from planar3r.ui import reveal as module
from planar3r.ui.reveal import Reveal

QUESTIONS = ("Question 1", "Question 2", "Question 3")


@pytest.fixture
def changes():
    return []


@pytest.fixture
def reveal(changes):
    return Reveal(QUESTIONS, shown=False, solution_html=lambda k: f"<ol>solution {k}</ol>",
                  on_change=lambda: changes.append(1))


def labels(reveal) -> list[str]:
    return [button.description for button in reveal.reveal_buttons]


def test_the_labels_are_the_contract():
    assert (module.SHOW_ANSWERS, module.HIDE_ANSWERS) == ("Show answers", "Hide answers")
    assert module.SHOW_SOLUTION.format(question="Q") == "Q — show the solution"
    assert module.HIDE_SOLUTION.format(question="Q") == "Q — hide the solution"
    assert module.SHOW_ITS.format(question="Q") == "Q — show its answers"
    assert module.HIDE_ITS.format(question="Q") == "Q — hide its answers"


@pytest.mark.parametrize("shown", [False, True])
def test_every_toggle_starts_as_shown_says(shown):
    reveal = Reveal(QUESTIONS, shown=shown)
    assert reveal.answers_shown is shown
    assert reveal.answers_button.description == ("Hide answers" if shown else "Show answers")
    assert [reveal.revealed(k) for k in range(3)] == [shown] * 3
    word = "hide" if shown else "show"
    assert labels(reveal) == [f"{q} — {word} its answers" for q in QUESTIONS]
    assert [b.description for b, _ in reveal.solutions] == [
        f"{q} — show the solution" for q in QUESTIONS]


def test_show_answers_turns_every_question_on_and_hide_answers_every_one_off(reveal, changes):
    reveal.answers_button.value = True
    assert reveal.answers_button.description == "Hide answers"
    assert all(button.value for button in reveal.reveal_buttons)
    assert labels(reveal) == [f"{q} — hide its answers" for q in QUESTIONS]
    assert changes == [1]  # one redraw, however many toggles followed
    reveal.answers_button.value = False
    assert not any(button.value for button in reveal.reveal_buttons)
    assert labels(reveal) == [f"{q} — show its answers" for q in QUESTIONS]
    assert reveal.answers_button.description == "Show answers"
    assert changes == [1, 1]


def test_the_last_question_shown_makes_the_main_toggle_read_hide_answers(reveal, changes):
    for k in range(3):
        assert reveal.answers_button.description == "Show answers"
        reveal.reveal_buttons[k].value = True
        assert labels(reveal)[k] == f"{QUESTIONS[k]} — hide its answers"
        assert [reveal.revealed(j) for j in range(3)] == [j <= k for j in range(3)]
    assert reveal.answers_shown and reveal.answers_button.description == "Hide answers"
    assert changes == [1, 1, 1]  # one per question's toggle, none more for the main one
    reveal.reveal_buttons[1].value = False  # one hidden again: not every answer is shown
    assert not reveal.answers_shown and reveal.answers_button.description == "Show answers"
    assert [button.value for button in reveal.reveal_buttons] == [True, False, True]
    assert changes == [1, 1, 1, 1]


def test_revealed_of_no_question_is_any_and_without_questions_the_main_toggle(reveal):
    assert reveal.revealed() is False
    reveal.reveal_buttons[2].value = True
    assert reveal.revealed() is True
    alone = Reveal((), shown=False)
    assert alone.revealed() is False and alone.revealed(0) is False
    alone.answers_button.value = True
    assert alone.revealed() is True and alone.answers_button.description == "Hide answers"


def test_the_registered_artists_follow_the_toggles(reveal):
    answer_of_1, any_answer, question_of_1, every_question = (Line2D([], []) for _ in range(4))
    reveal.answer_artists(answer_of_1, question=1)
    reveal.answer_artists(any_answer)
    reveal.question_artists(question_of_1, question=1)
    reveal.question_artists(every_question)
    reveal.show_artists()

    def visible():
        return [a.get_visible() for a in (answer_of_1, any_answer, question_of_1,
                                          every_question)]

    assert visible() == [False, False, True, True]
    reveal.reveal_buttons[0].value = True
    assert visible() == [False, True, True, False]
    reveal.reveal_buttons[1].value = True
    assert visible() == [True, True, False, False]
    reveal.answers_button.value = True  # every question's
    assert visible() == [True, True, False, False]
    reveal.answers_button.value = False  # none
    assert visible() == [False, False, True, True]


def test_a_solution_opens_closes_and_follows_the_parameters(reveal, changes):
    button, panel = reveal.solutions[1]
    button.value = True
    assert button.description == "Question 2 — hide the solution"
    assert panel.value == "<ol>solution 1</ol>"
    reveal.solution_html = lambda k: f"<ol>new solution {k}</ol>"  # the parameters changed
    reveal.refresh_solutions()
    assert panel.value == "<ol>new solution 1</ol>"
    assert [p.value for _, p in reveal.solutions] == ["", "<ol>new solution 1</ol>", ""]
    button.value = False
    assert button.description == "Question 2 — show the solution" and panel.value == ""
    assert changes == []  # a solution panel redraws no figure


def test_a_question_shows_those_it_presupposes_and_their_artists_but_not_the_reverse():
    reveal = Reveal(QUESTIONS, shown=False, presupposes=((), (0,), (1,)))
    of = [Line2D([], []) for _ in QUESTIONS]
    asked = [Line2D([], []) for _ in QUESTIONS]
    for k in range(3):
        reveal.answer_artists(of[k], question=k)
        reveal.question_artists(asked[k], question=k)
    reveal.show_artists()
    reveal.reveal_buttons[2].value = True  # builds on 1, which builds on 0: all three shown
    assert [reveal.revealed(k) for k in range(3)] == [False, False, True]
    assert [reveal.shown(k) for k in range(3)] == [True, True, True]
    assert reveal.pulled_in(2) == (0, 1) and reveal.pulled_in(0) == ()
    assert [a.get_visible() for a in of] == [True, True, True]
    assert [a.get_visible() for a in asked] == [False, False, False]
    assert labels(reveal) == ["Question 1 — show its answers", "Question 2 — show its answers",
                              "Question 3 — hide its answers"]  # the toggles say their own
    reveal.reveal_buttons[2].value = False
    reveal.reveal_buttons[0].value = True  # an earlier question shows nothing later
    assert [reveal.shown(k) for k in range(3)] == [True, False, False]
    assert [a.get_visible() for a in of] == [True, False, False]
    reveal.reveal_buttons[1].value = True
    assert reveal.pulled_in(1) == ()  # question 1 is revealed by its own toggle


@pytest.mark.parametrize("presupposes", [((0,), (), ()), ((), (2,), ()), ((), ())])
def test_a_question_may_presuppose_earlier_questions_only(presupposes):
    with pytest.raises(ValueError, match="presuppose"):
        Reveal(QUESTIONS, shown=False, presupposes=presupposes)


def test_show_artists_can_show_everything_for_a_layout_without_touching_the_toggles(reveal):
    answer, question = Line2D([], []), Line2D([], [])
    reveal.answer_artists(answer, question=1)
    reveal.question_artists(question, question=1)
    reveal.show_artists(everything=True)
    assert answer.get_visible() and not question.get_visible()
    assert not reveal.revealed()
    reveal.show_artists()
    assert not answer.get_visible() and question.get_visible()
