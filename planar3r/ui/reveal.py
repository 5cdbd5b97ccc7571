"""What an explorer holds back and reveals: the answers toggle, one toggle per question, and one
worked-solution panel per question, their labels and their syncing (:class:`Reveal`).

**Answers held back.** The toggle :attr:`Reveal.answers_button` reads ``Show answers`` while the
answers are hidden and ``Hide answers`` while they are shown. **One question at a time**: each
question has its own toggle (:attr:`Reveal.reveal_buttons`, "<question> — show its answers",
"<question> — hide its answers"); ``Show answers`` turns every question's toggle on (off), and
the main toggle reads ``Hide answers`` exactly while every question's is on (the last question's
turned on turns it on, any question's turned off turns it off). :meth:`Reveal.revealed` says
whether a question's own toggle is on.

**What a question presupposes.** A question may build on earlier ones (``presupposes``: 04's
profiles are those of the fastest motion, its Question 1's answer): revealing it shows those
too, and says so. :meth:`Reveal.shown` says whether a question's answers are shown -- its toggle
is on, or that of a question that presupposes it -- and :meth:`Reveal.pulled_in` which ones a
revealed question brings along. The artists registered with :meth:`~Reveal.answer_artists` are
drawn only while their question's answers are shown, and those registered with
:meth:`~Reveal.question_artists` (a question on the figure) only while they are not.

**Worked solutions.** Each question has a button, "<question> — show the solution" ("<question>
— hide the solution" while open), that fills its panel with the solution for the current
parameters (``solution_html(k)``); :meth:`~Reveal.refresh_solutions` fills the open panels again
after a change.

The labels are contracts (the notebooks' texts and the browser tests name them):
:data:`SHOW_ANSWERS`, :data:`HIDE_ANSWERS`, :data:`SHOW_SOLUTION`, :data:`HIDE_SOLUTION`,
:data:`SHOW_ITS`, :data:`HIDE_ITS`.

>>> reveal = Reveal(("Question 1", "Question 2"), shown=False, presupposes=((), (0,)))
>>> reveal.answers_button.value = True
>>> [button.description for button in reveal.reveal_buttons]
['Question 1 — hide its answers', 'Question 2 — hide its answers']
>>> reveal.reveal_buttons[0].value = False
>>> reveal.answers_button.description, reveal.revealed(0), reveal.revealed(1)
('Show answers', False, True)
>>> reveal.shown(0), reveal.pulled_in(1)  # question 2 builds on question 1: shown with it
(True, (0,))
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import ipywidgets as widgets
from matplotlib.artist import Artist

#: The toggle's description while the answers are hidden, and while they are shown.
SHOW_ANSWERS, HIDE_ANSWERS = "Show answers", "Hide answers"

#: How a question's button reads, closed and open.
SHOW_SOLUTION, HIDE_SOLUTION = "{question} — show the solution", "{question} — hide the solution"

#: How a question's own answers toggle reads, while they are hidden and while shown.
SHOW_ITS, HIDE_ITS = "{question} — show its answers", "{question} — hide its answers"


def _no_solution(k: int) -> str:
    return ""


def _nothing() -> None:
    return None


def _closure(questions: tuple[str, ...],
             presupposes: Sequence[Sequence[int]]) -> tuple[tuple[int, ...], ...]:
    """For each question, every earlier question it builds on, directly or through another
    (ascending); a question may presuppose only earlier ones."""
    given = [tuple(p) for p in presupposes] or [() for _ in questions]
    if len(given) != len(questions):
        raise ValueError(f"presupposes must give one tuple per question ({len(questions)}), "
                         f"got {len(given)}")
    closed: list[tuple[int, ...]] = []
    for k, direct in enumerate(given):
        if any(not 0 <= j < k for j in direct):
            raise ValueError(f"question {k} may presuppose only earlier questions (0 to "
                             f"{k - 1}), got {direct}")
        closed.append(tuple(sorted({i for j in direct for i in (j, *closed[j])})))
    return tuple(closed)


class Reveal:
    """The answers toggle, a toggle and a worked-solution panel per question, and the artists
    each of them shows or hides (see the module's docstring).

    Parameters
    ----------
    questions : sequence of str
        The questions, in order (question ``k`` is ``questions[k]``).
    shown : bool
        Whether the answers are shown at first (every question's).
    presupposes : sequence of sequence of int, optional
        For each question, the earlier questions it builds on (indices into ``questions``):
        revealing it shows theirs too. By default none.
    solution_html : callable (int) -> str, optional
        The worked solution of question ``k`` for the current parameters, as HTML.
    on_change : callable () -> None, optional
        Called after a toggle changed what is revealed (the registered artists already shown or
        hidden): an explorer redraws its readout and figure. Called once for ``Show answers``,
        however many questions' toggles follow it.

    Attributes
    ----------
    answers_button : ipywidgets.ToggleButton
        ``Show answers`` / ``Hide answers``.
    reveal_buttons : list of ipywidgets.ToggleButton
        One per question: its answers alone.
    solutions : list of (ipywidgets.ToggleButton, ipywidgets.HTML)
        One per question: the button and the panel of its worked solution (empty while closed).
    """

    def __init__(self, questions: Sequence[str], shown: bool,
                 presupposes: Sequence[Sequence[int]] = (),
                 solution_html: Callable[[int], str] = _no_solution,
                 on_change: Callable[[], None] = _nothing) -> None:
        self.questions = tuple(questions)
        self.presupposes = _closure(self.questions, presupposes)
        self.solution_html = solution_html
        self.on_change = on_change
        shown = bool(shown)
        self.answers_button = widgets.ToggleButton(
            value=shown, description=HIDE_ANSWERS if shown else SHOW_ANSWERS,
            tooltip="show or hide the answers of every question at once", icon="",
            layout=widgets.Layout(width="auto"))
        self.solutions = [
            (widgets.ToggleButton(value=False, description=SHOW_SOLUTION.format(question=q),
                                  tooltip=f"show or hide the worked solution of {q}",
                                  layout=widgets.Layout(width="auto")), widgets.HTML())
            for q in self.questions]
        self.reveal_buttons = [
            widgets.ToggleButton(value=shown, description=(HIDE_ITS if shown else SHOW_ITS)
                                 .format(question=q),
                                 tooltip=f"show or hide the answers of {q} only",
                                 layout=widgets.Layout(width="auto"))
            for q in self.questions]
        self._answer_artists: list[tuple[Artist, int | None]] = []
        self._question_artists: list[tuple[Artist, int | None]] = []
        self._syncing = False
        self.answers_button.observe(self._on_answers, names="value")
        for k, button in enumerate(self.reveal_buttons):
            button.observe(lambda change, k=k: self._on_reveal(k), names="value")
        for k, (button, _) in enumerate(self.solutions):
            button.observe(lambda change, k=k: self._on_solution(k), names="value")

    # -- what is shown -----------------------------------------------------------------------
    @property
    def answers_shown(self) -> bool:
        """Whether the answers are shown (the toggle is on)."""
        return bool(self.answers_button.value)

    def revealed(self, k: int | None = None) -> bool:
        """Whether the answers of question ``k`` are shown: by its own toggle, or by ``Show
        answers``, which turns every question's on. ``k=None``: whether any question's are (with
        no questions, :attr:`answers_shown`)."""
        if not self.reveal_buttons:
            return self.answers_shown
        if k is None:
            return any(button.value for button in self.reveal_buttons)
        return bool(self.reveal_buttons[k].value)

    def shown(self, k: int | None = None) -> bool:
        """Whether the answers of question ``k`` are shown: it is revealed, or a revealed
        question presupposes it. ``k=None``: whether any question's are."""
        if k is None or not self.reveal_buttons:
            return self.revealed(k)
        return self.revealed(k) or any(k in self.presupposes[j] and self.revealed(j)
                                       for j in range(len(self.questions)))

    def pulled_in(self, k: int) -> tuple[int, ...]:
        """The questions that question ``k``, revealed, brings along with it: those it
        presupposes whose own toggles are off (empty when ``k`` is not revealed)."""
        if not self.revealed(k):
            return ()
        return tuple(j for j in self.presupposes[k] if not self.revealed(j))

    def answer_artists(self, *artists: Artist, question: int | None = None) -> None:
        """Register artists that show answers: drawn only while question ``question``'s answers
        are shown (:meth:`shown`); with ``question=None``, while any question's are."""
        self._answer_artists.extend((artist, question) for artist in artists)

    def question_artists(self, *artists: Artist, question: int | None = None) -> None:
        """Register artists that stand in for the answers while they are hidden (a question, a
        legend without the answers' entries): drawn only while question ``question``'s answers
        are hidden; with ``question=None``, while every question's are."""
        self._question_artists.extend((artist, question) for artist in artists)

    def show_artists(self, everything: bool = False) -> None:
        """Show and hide the registered artists as the toggles say (done after every toggle's
        change, before ``on_change``); with ``everything``, as if every question's answers were
        shown (an explorer lays its figure out so)."""
        for artist, k in self._answer_artists:
            artist.set_visible(everything or self.shown(k))
        for artist, k in self._question_artists:
            artist.set_visible(not (everything or self.shown(k)))

    def refresh_solutions(self) -> None:
        """Fill every open solution panel again, for the current parameters."""
        for k, (button, panel) in enumerate(self.solutions):
            if button.value:
                panel.value = self.solution_html(k)

    # -- the toggles, in step ----------------------------------------------------------------
    def _on_answers(self, change) -> None:
        self.answers_button.description = HIDE_ANSWERS if self.answers_shown else SHOW_ANSWERS
        if self._syncing:
            return
        self._syncing = True  # every question's toggle follows, with a single redraw
        try:
            for k, button in enumerate(self.reveal_buttons):
                button.value = self.answers_shown
                self._label_reveal(k)
        finally:
            self._syncing = False
        self.show_artists()
        self.on_change()

    def _label_reveal(self, k: int) -> None:
        template = HIDE_ITS if self.reveal_buttons[k].value else SHOW_ITS
        self.reveal_buttons[k].description = template.format(question=self.questions[k])

    def _on_reveal(self, k: int) -> None:
        self._label_reveal(k)
        if self._syncing:
            return
        self._syncing = True  # "Show answers" reads "Hide answers" when every question is shown
        try:
            self.answers_button.value = all(button.value for button in self.reveal_buttons)
        finally:
            self._syncing = False
        self.show_artists()
        self.on_change()

    def _on_solution(self, k: int) -> None:
        button, panel = self.solutions[k]
        template = HIDE_SOLUTION if button.value else SHOW_SOLUTION
        button.description = template.format(question=self.questions[k])
        panel.value = self.solution_html(k) if button.value else ""
