"""What an explorer shows for each exam question, declared once, and rendered from the answer
objects: the view model of :class:`planar3r.ui.live.Explorer`.

An explorer declares, per question (:class:`Question`), its name (the toggles' labels), its
prompt (asked while its answers are hidden), the answer-object fields it shows (rows of the
readout, formatted with :mod:`planar3r.core.formats`), the answer objects' sentences it prints,
what its artists show in words (the text alternative), its worked solution
(:class:`Solution`), and the earlier questions it presupposes. Its artists -- figure overlays,
legend entries, parts of titles -- are registered for it when the figure is built
(:meth:`planar3r.ui.reveal.Reveal.answer_artists`, :class:`Key`, :class:`Title`, and a scale
that would give an answer away, :meth:`planar3r.ui.live.Explorer.drawn_as`). The explorer
renders the readout (:func:`readout_html`), the text alternative (:func:`figure_words`) and the
solution panels from these declarations: no explorer formats by what is revealed, and none
writes an answer sentence of its own -- a sentence is a field of an answer object
(:mod:`planar3r.exam.answers`).

Revealing a question shows its answers and those of the questions it presupposes, said so on
the screen ("shown with the answers of Question 1, which it builds on"), and nothing of a later
question.

>>> q = Question("Question 2 — is it unique?", prompt="is the trajectory unique?",
...              presupposes=(0,))
>>> q.short, q.topic
('Question 2', 'is it unique?')
>>> with_answers_of(["Question 1"])
'shown with the answers of Question 1, which it builds on'
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from matplotlib.artist import Artist
from matplotlib.text import Text

from . import markup
from .reveal import SHOW_ANSWERS, SHOW_ITS, Reveal


def _nothing(explorer: Any) -> tuple:
    return ()


@dataclass(frozen=True)
class Table:
    """A table of several columns in a question's readout: its header and rows (formatted
    fields), ``marked`` the index of the row that is the answer among candidates, shown bold
    and starred (not by its weight alone)."""

    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    marked: int | None = None

    def html(self) -> str:
        bold = ' style="font-weight:bold"'
        pad = ' style="padding:0 0.8em 0 0"'  # the columns apart
        head = "".join(f"<th{pad}>{markup.text(h)}</th>" for h in self.header)
        body = "".join(
            f"<tr{bold if k == self.marked else ''}>"
            + "".join(f"<td{pad}>{markup.text(cell)}"
                      f"{' ★' if k == self.marked and not j else ''}</td>"
                      for j, cell in enumerate(row)) + "</tr>"
            for k, row in enumerate(self.rows))
        return f"<table><tr>{head}</tr>{body}</table>"


@dataclass(frozen=True)
class Solution:
    """A question's worked solution for the current parameters: its steps (the answer objects'
    sentences) and its picture (a static Figure, or ``None``), at most ``width`` wide (a CSS
    length; by default as :func:`planar3r.ui.markup.figure_html` draws it)."""

    steps: tuple[str, ...]
    figure: Any = None
    width: str | None = None

    def html(self) -> str:
        return markup.solution_html(self.steps, self.figure, self.width)


@dataclass(frozen=True)
class Question:
    """One exam question as an explorer shows it.

    Every callable takes the explorer and is called after its :meth:`update`, for the current
    parameters.

    Attributes
    ----------
    name : str
        ``"Question 1 — the primary workspace"``: its toggles read "<name> — show its answers"
        and "<name> — show the solution" (contracts).
    prompt : str or callable (explorer) -> str
        What the room is asked while its answers are hidden, written once.
    fields : callable (explorer) -> iterable of (str, str) or Table
        Its readout: rows of (what, formatted answer field), or tables.
    sentences : callable (explorer) -> iterable of str
        The answer objects' sentences it prints under its fields.
    words : callable (explorer) -> iterable of str
        What its artists show, in words, for the figure's text alternative.
    solution : callable (explorer) -> Solution, optional
        Its worked solution.
    presupposes : tuple of int
        The earlier questions (indices) it builds on: revealed with it.
    """

    name: str
    prompt: str | Callable[[Any], str]
    fields: Callable[[Any], Iterable[tuple[str, str] | Table]] = _nothing
    sentences: Callable[[Any], Iterable[str]] = _nothing
    words: Callable[[Any], Iterable[str]] = _nothing
    solution: Callable[[Any], Solution] | None = None
    presupposes: tuple[int, ...] = field(default=())

    @property
    def short(self) -> str:
        """``"Question 1"``: the name up to its dash."""
        return self.name.split(" — ")[0]

    @property
    def topic(self) -> str:
        """``"the primary workspace"``: the name after its dash."""
        return self.name.split(" — ", 1)[-1]

    def asked(self, explorer: Any) -> str:
        """The prompt for the current parameters."""
        return self.prompt(explorer) if callable(self.prompt) else self.prompt


def with_answers_of(names: Sequence[str]) -> str:
    """What a revealed question says of those it brings along.

    >>> with_answers_of(["Question 1", "Question 2"])
    'shown with the answers of Questions 1 and 2, which it builds on'
    """
    if len(names) == 1:
        which = names[0]
    else:
        numbers = [n.split(" ", 1)[-1] for n in names]
        which = f"Questions {', '.join(numbers[:-1])} and {numbers[-1]}"
    return f"shown with the answers of {which}, which it builds on"


def toggle_of(questions: Sequence[Question], k: int) -> str:
    """The toggle that shows question ``k``'s answers: its own, or ``Show answers`` when it is
    the only question."""
    if len(questions) == 1:
        return SHOW_ANSWERS
    return SHOW_ITS.format(question=questions[k].name)


def _note(questions: Sequence[Question], reveal: Reveal, k: int) -> str:
    pulled = reveal.pulled_in(k)
    return with_answers_of([questions[j].short for j in pulled]) if pulled else ""


def readout_html(questions: Sequence[Question], reveal: Reveal, explorer: Any,
                 givens: Iterable[tuple[str, str]] = ()) -> str:
    """The readout: the ``givens`` (data, always shown), then each question's answers if shown
    (:meth:`Reveal.shown`), its prompt and its toggle if not."""
    parts = [markup.html_table((markup.text(a), markup.text(b)) for a, b in givens)]
    for k, question in enumerate(questions):
        if not reveal.shown(k):
            parts.append(markup.question_html(question.asked(explorer),
                                              toggle_of(questions, k), question.short))
            continue
        tables: list[str] = []
        rows: list[tuple[str, str]] = []
        for item in question.fields(explorer):
            if isinstance(item, Table):
                tables += [markup.html_table(rows), item.html()]
                rows = []
            else:
                rows.append((markup.text(item[0]), markup.text(item[1])))
        tables.append(markup.html_table(rows))
        parts.append(markup.answers_html(question.name, "".join(tables),
                                         question.sentences(explorer),
                                         _note(questions, reveal, k)))
    return "".join(parts)


def figure_words(questions: Sequence[Question], reveal: Reveal, explorer: Any,
                 scene: Iterable[str] = ()) -> list[str]:
    """The text alternative's sentences: the ``scene`` (what is always drawn), then what each
    question's artists show if its answers are shown, what it asks if not."""
    lines = list(scene)
    for k, question in enumerate(questions):
        if reveal.shown(k):
            note = _note(questions, reveal, k)
            if note:
                lines.append(f"{question.short}: {note}.")
            lines.extend(question.words(explorer))
        else:
            lines.append(f"{question.short}, asked: {question.asked(explorer)} (answers "
                         "hidden)")
    return lines


def stand_in(question: Question) -> str:
    """What a question's stand-in on the figure says while its answers are hidden."""
    return f"{question.short}:\nanswers hidden"


class Key:
    """A legend that lists the artists it is given that are drawn: made anew by
    :meth:`render` (after the toggles showed or hid them), so that a hidden question's entries
    are not in it. ``make(handles)`` makes the legend; ``on_new(old, new)`` is told of each new
    one (an animated legend replaces the old one in its layer).

    The first legend is made with every handle, so that a layout computed then leaves room for
    all of them.
    """

    def __init__(self, make: Callable[[list[Artist]], Any], handles: Sequence[Artist],
                 on_new: Callable[[Any, Any], None] | None = None) -> None:
        self.make, self.handles, self.on_new = make, list(handles), on_new
        self.legend = make(self.handles)
        self._listed = list(self.handles)

    @property
    def labels(self) -> list[str]:
        """The labels the legend lists (none while it is hidden)."""
        if not self.legend.get_visible():
            return []
        return [t.get_text() for t in self.legend.get_texts()]

    def render(self) -> None:
        listed = [h for h in self.handles if h.get_visible()]
        if listed == self._listed:
            return
        self._listed = listed
        old = self.legend
        old.remove()
        self.legend = self.make(listed or self.handles[:1])
        self.legend.set_visible(bool(listed))
        if self.on_new is not None:
            self.on_new(old, self.legend)


class Title:
    """A text (a title) made of a ``base`` (a string, or a callable giving it for the current
    parameters) and parts, each of one question, shown while its answers are shown; ``hidden``
    in their place while none is."""

    def __init__(self, artist: Text, base: str | Callable[[], str],
                 parts: Mapping[int, Callable[[], str]], hidden: str = "") -> None:
        self.artist, self.base, self.parts, self.hidden = artist, base, dict(parts), hidden

    def render(self, reveal: Reveal) -> None:
        base = self.base() if callable(self.base) else self.base
        shown = [part() for k, part in self.parts.items() if reveal.shown(k)]
        text = base + ("".join(shown) if shown else self.hidden)
        if text != self.artist.get_text():
            self.artist.set_text(text)
