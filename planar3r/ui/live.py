"""Live figures and sliders for the notebooks' interactive sections, written once.

An :class:`Explorer` is a figure drawn by ipympl's canvas widget (:mod:`planar3r.ui.canvas`), a
row of sliders, an HTML readout, a "Show answers" toggle and, below, the worked solution
question by question. A subclass builds its artists once (:meth:`Explorer.build`) and, on every
slider change, moves them in place (:meth:`Explorer.update`). The figure is never rebuilt, so
nothing flickers and no new figure piles up.

The explorer is the layout and the update protocol; it holds the parts that do one job each,
which its subclasses use directly:

- :mod:`planar3r.ui.views` -- :attr:`Explorer.views`, what each exam question shows: its
  prompt, the answer-object fields and sentences of its readout, its artists in words, its
  worked solution, the questions it presupposes. The explorer renders the readout, the text
  alternative and the solution panels from them;
- :mod:`planar3r.ui.reveal` -- :attr:`Explorer.reveal`, what is held back and revealed: the
  answers toggle, one toggle per question, the solution panels, the artists each shows;
- :mod:`planar3r.ui.layers` -- :attr:`Explorer.drawing`, the figure drawn in layers: a change
  redraws only what it can have changed, blitted over cached pictures;
- :mod:`planar3r.ui.sliders` -- the sliders, which take only valid values, and the checks of the
  keywords;
- :mod:`planar3r.ui.markup` -- the HTML of readouts and solution panels.

**Answers held back.** The toggle (``Show answers`` / ``Hide answers``) starts off in app mode
(:func:`planar3r.ui.environment.app_mode`: a presenter asks the room first) and on elsewhere, or
as ``show_answers=`` says. **One question at a time**: each of :attr:`Explorer.questions` has its
own toggle (:attr:`Explorer.reveal_buttons`, "<question> — show its answers"), and ``Show
answers`` turns every question's on (off). While a question's answers are hidden the readout
asks its prompt and names its toggle, the artists registered for it
(:meth:`planar3r.ui.reveal.Reveal.answer_artists`) are not drawn -- nor listed in a legend
(:class:`planar3r.ui.views.Key`) nor named in a title (:class:`planar3r.ui.views.Title`) --
and those that stand in for it (:meth:`~planar3r.ui.reveal.Reveal.question_artists`) are.
Revealing a question shows the answers of the earlier questions it presupposes too, and says
so. The answers come from the same answer objects (:mod:`planar3r.exam.answers`) either way, so
hiding is a matter of what is formatted. A slider moved with answers off keeps them off. Under
the figure, :attr:`Explorer.figure_text` says what it shows (:meth:`~Explorer.describe`,
holding back what the readout holds back), a polite live region in a page
(:mod:`planar3r.ui.a11y`). Below the figure each question has a button, "<question> — show the
solution", that reveals its worked solution for the current parameters.

**Drawing in layers** (:mod:`planar3r.ui.layers`): layer 0 is the static picture, layers 1, 2,
... the artists registered with ``explorer.drawing.animate(..., layer=k)``.
:attr:`Explorer.layers` names, for each slider, the lowest layer its change redraws: the cached
picture below that layer is restored, that layer and the ones above are drawn over it, and the
result is blitted. A slider not in :attr:`Explorer.layers` (or in layer 0) redraws the whole
figure, and so does a change whose :meth:`~Explorer.update` asks for it
(``explorer.drawing.request_full_redraw()``). The layout is computed once, at the first draw,
with every answer shown (the most any state draws), and then kept: a reveal moves nothing.

The widget also carries a PNG of its figure, so a saved notebook shows a picture where widgets
are not rendered (GitHub).

**Sliders take only valid values** (:mod:`planar3r.ui.sliders`): a value set outside a slider's
range -- ``explorer.set(l1=5)`` or ``explorer.controls["l1"].value = 5`` -- is refused (a
:class:`SliderRangeError`, a ``ValueError``, naming the slider and its range), not clamped as
ipywidgets would; widen the slider first (``controls["l1"].max = 5``).

The names that were importable from here before the explorer was split (``SHOW_ANSWERS``,
``length_slider``, ``html_table``, ...) still are, with a ``DeprecationWarning`` naming their
module.
"""

from __future__ import annotations

import base64
import html
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import ipywidgets as widgets

from ..core import validation
from ..core.deprecation import module_getattr
from . import a11y, markup, reveal, sliders
from .canvas import check_figure_size, live_figure, release_memory, width_fraction
from .environment import app_mode, display_scale
from .layers import LayeredCanvas
from .reveal import Reveal
from .sliders import (
    SliderRangeError,
    accepts_renamed,
    check_in_range,
    refuse_outside_range,
    refuse_renamed,
)
from .views import Key, Question, Title, figure_words, readout_html

__all__ = ["BODY_TEXT_PX", "Explorer", "LIVE_DPI", "NARROW", "SliderRangeError", "narrow_page"]

#: The live figures' resolution (dots per inch) at ``SCALE=1``: their smallest text, matplotlib's
#: "small" (8.33 pt), is then 14 px high, the notebook's body text (JupyterLab's and Voila's
#: ``--jp-content-font-size1``), legible on a projector.
LIVE_DPI = 121
#: The smallest text of a live figure, px: the notebook's body text.
BODY_TEXT_PX = 14.0
#: Below this fraction of its designed width (:func:`planar3r.ui.canvas.width_fraction`: at a
#: ``SCALE`` that would make it wider than the page) an explorer lays its figure out for a
#: narrow page (:attr:`Explorer.narrow`): panels on more rows, titles on two lines, legends in
#: fewer columns -- the text as large as ``SCALE`` says, the canvas no wider than the page.
NARROW = 0.9


def narrow_page(width: float, dpi: float = LIVE_DPI) -> bool:
    """Whether a live figure designed ``width`` inches wide at ``dpi`` (``SCALE=1``) is laid out
    for a narrow page at this ``SCALE`` (:data:`NARROW`).

    >>> narrow_page(10.0)  # in a notebook (SCALE=1): as designed
    False
    """
    return width_fraction(width, dpi) < NARROW

#: The names this module handed on before it was split, by the module that holds them now:
#: still importable from here, with a DeprecationWarning naming their module, until planar3r
#: :data:`planar3r.core.deprecation.REMOVED_IN`.
MOVED = {
    reveal: ("HIDE_ANSWERS", "HIDE_ITS", "HIDE_SOLUTION", "SHOW_ANSWERS", "SHOW_ITS",
             "SHOW_SOLUTION"),
    sliders: ("RENAMED", "RenamedKeywordError", "angle_slider", "bound_slider", "length_slider",
              "length_sliders", "spoken_name", "triple", "wrap_degrees"),
    markup: ("figure_html", "html_table", "question_html", "text"),
    validation: ("positive_scalar",),
}

__getattr__ = module_getattr(__name__, {
    name: (f"{module.__name__}.{name}", getattr(module, name))
    for module, names in MOVED.items() for name in names})


class _Everything:
    """A stand-in for :class:`Reveal` that shows every question's answers (the layout pass)."""

    @staticmethod
    def shown(k: int | None = None) -> bool:
        return True


class Explorer:
    """Sliders, one live figure updated in place, a readout, and answers held back on demand.

    Subclasses set ``controls`` (a dict of slider name to widget) before calling
    ``super().__init__``, implement :meth:`build` and :meth:`update`, declare per question what
    it shows (:attr:`views`) and in :meth:`build` the artists it draws
    (``self.reveal.answer_artists(..., question=k)``, :meth:`key`, :meth:`title`), register the
    artists the sliders move (``self.drawing.animate``, one or more layers), and say in
    :attr:`layers` which layer each slider changes (see the module's docstring).

    Parameters
    ----------
    controls : dict of str to ipywidgets.ValueWidget
        The sliders, by the keyword :meth:`update` receives.
    width, height, dpi : float
        The live figure's size (in, in, dots per inch): positive, and at most
        :data:`planar3r.ui.canvas.MAX_PIXELS` pixels drawn.
    show_answers : bool, optional
        Whether the answers are shown at first; by default not in app mode (Voila), and so
        elsewhere. (The first releases called it ``answers``: that keyword works until
        planar3r 0.2.0, with a ``DeprecationWarning``, see :func:`accepts_renamed`.)

    Attributes
    ----------
    fig : Figure
        The live figure.
    narrow : bool
        Whether the figure is laid out for a narrow page (at a ``SCALE`` that would make it
        wider than the page: :func:`narrow_page`); subclasses lay it out in :meth:`build`.
    readout : ipywidgets.HTML
        The numbers printed beside the figure.
    answers_button : ipywidgets.ToggleButton
        ``Show answers`` / ``Hide answers``.
    reveal_buttons : list of ipywidgets.ToggleButton
        One per question of :attr:`questions`: its answers alone.
    reveal : planar3r.ui.reveal.Reveal
        What is held back and revealed: the toggles and the solution panels, in step.
    drawing : planar3r.ui.layers.LayeredCanvas
        The figure drawn in layers.
    layers : dict of str to int
        Class attribute: for a slider's name, the lowest layer of animated artists its change
        can alter; that layer and those above are redrawn over a cached picture of the ones
        below. A slider not listed (or listed with 0) redraws the whole figure.
        E.g. ``{"q1": 2, "l1": 1}``: ``q1`` moves only layer 2, ``l1`` layers 1 and 2.
    views : tuple of planar3r.ui.views.Question
        Class attribute: the exam's questions this explorer treats, in order, each with what it
        shows.
    questions : tuple of str
        Class attribute: their names (from :attr:`views`).

    Examples
    --------
    An explorer whose slider moves a line over static axes (layer 1), blitted, and whose one
    question says whether it rises:

    >>> from planar3r.ui.views import Question
    >>> class Line(Explorer):
    ...     layers = {"slope": 1}
    ...     views = (Question("Question 1 — its slope", prompt="does it rise?",
    ...                       fields=lambda self: [("rises", str(self.slope > 0))]),)
    ...     def __init__(self, show_answers=None):
    ...         super().__init__({"slope": widgets.FloatSlider(value=1.0)}, 3, 2,
    ...                          show_answers=show_answers)
    ...     def build(self):
    ...         ax = self.fig.subplots()
    ...         (self.line,) = ax.plot([0, 1], [0, 1])
    ...         self.drawing.animate(self.line)
    ...     def update(self, slope):
    ...         self.line.set_ydata([0, slope])
    ...         self.slope = slope
    ...     def givens(self):
    ...         return [("slope", f"{self.slope:.1f}")]
    >>> explorer = Line(show_answers=False)
    >>> explorer.set(slope=0.5)
    >>> "does it rise?" in explorer.readout.value, "True" in explorer.readout.value
    (True, False)
    >>> explorer.answers_button.value = True
    >>> "True" in explorer.readout.value, explorer.answers_button.description
    (True, 'Hide answers')
    """

    layers: Mapping[str, int] = {}
    views: Sequence[Question] = ()
    questions: Sequence[str] = ()
    #: What the figure is, its accessible name (the text alternative says what it shows).
    figure_name: str = "figure (described in words below it)"

    def __init_subclass__(cls, **kwargs) -> None:
        """Each explorer's ``__init__`` takes the first releases' keywords too, with a warning
        (:func:`planar3r.ui.sliders.accepts_renamed`), and its :attr:`questions` are the names
        of its :attr:`views`."""
        super().__init_subclass__(**kwargs)
        if "__init__" in vars(cls):
            cls.__init__ = accepts_renamed(vars(cls)["__init__"])  # type: ignore[method-assign]
        if "views" in cls.__dict__:
            cls.questions = tuple(question.name for question in cls.views)

    @accepts_renamed
    def __init__(self, controls: dict[str, widgets.ValueWidget], width: float = 8.0,
                 height: float = 4.0, dpi: float = LIVE_DPI,
                 show_answers: bool | None = None, **renamed) -> None:
        refuse_renamed(type(self).__name__, renamed)
        width, height, dpi = check_figure_size(width, height, dpi)
        self.controls = controls
        #: Whether the figure is laid out for a narrow page (:func:`narrow_page`): ``build``
        #: reads it.
        self.narrow = narrow_page(width, dpi)
        self.fig = live_figure(width, height, dpi)
        #: The figure drawn in layers (:class:`planar3r.ui.layers.LayeredCanvas`).
        self.drawing = LayeredCanvas(self.fig)
        self.readout = widgets.HTML(layout=widgets.Layout(min_width="16em"))
        scale = display_scale()  # make present: larger readouts, as the figure (live_figure)
        if scale != 1:
            self.readout.style.font_size = f"{scale:g}em"
            self.readout.layout.min_width = f"{16 * scale:g}em"
        shown = (not app_mode()) if show_answers is None else bool(show_answers)
        #: What is held back and revealed (:class:`planar3r.ui.reveal.Reveal`): a toggle's
        #: change redraws the whole figure.
        self.reveal = Reveal(self.questions, shown,
                             presupposes=[q.presupposes for q in self.views],
                             solution_html=self.solution_html,
                             on_change=lambda: self.refresh(full=True))
        self.answers_button = self.reveal.answers_button
        #: One toggle per question: its answers alone, in the readout, the figure and its text.
        self.reveal_buttons = self.reveal.reveal_buttons
        self._solutions = self.reveal.solutions  # (button, panel) per question
        #: The figure's text alternative (:meth:`describe`), a polite live region in a page.
        self.figure_text = a11y.figure_text()
        self._holding = False
        self._keys: list[Key] = []
        self._titles: list[Title] = []
        self.build()
        text = self.update(**self.values())
        # The layout, once, with every answer shown: no state draws more (a legend's entries, a
        # title's parts), so none moves anything. Then kept.
        self.reveal.show_artists(everything=True)
        self._render_figure(_Everything())
        self.fig.draw_without_rendering()
        self.fig.set_layout_engine("none")
        self.reveal.show_artists()
        self._render_figure(self.reveal)
        self.readout.value = self._readout(text)
        self._describe()
        self.fig.canvas.draw()
        for name, control in controls.items():
            refuse_outside_range(name, control)
            control.observe(lambda change, name=name: self._on_change(name), names="value")
        release_memory()  # what building the figure left behind

    # -- what subclasses write -------------------------------------------------------------
    def build(self) -> None:
        """Create the axes and artists once (subclasses)."""
        raise NotImplementedError

    def update(self, *args: Any, **values: Any) -> str | None:
        """Move the artists to the slider ``values`` and compute the answer objects the views
        format (subclasses). An explorer without :attr:`views` returns its readout's HTML."""
        raise NotImplementedError

    def givens(self) -> Iterable[tuple[str, str]]:
        """The readout's data rows, always shown: the parameters (subclasses)."""
        return ()

    def scene(self) -> Iterable[str]:
        """What the figure always shows, in words: the first sentences of the text
        alternative (subclasses)."""
        return ()

    def describe(self) -> list[str]:
        """The figure in words, for the parameters of the last :meth:`update` and from the same
        answer objects as the readout, holding back what it holds back: the sentences of the
        text alternative (:func:`planar3r.ui.views.figure_words`; without :attr:`views`, the
        readout's text)."""
        if self.views:
            return figure_words(self.views, self.reveal, self, self.scene())
        import re

        return [html.unescape(re.sub(r"<[^>]+>", " ", self.readout.value)).strip()]

    def solution_html(self, k: int) -> str:
        """The worked solution of question ``k`` (of :attr:`questions`) for the current
        parameters, as HTML: the key steps with the numbers, the formula, a picture."""
        solution = self.views[k].solution if k < len(self.views) else None
        return solution(self).html() if solution is not None else ""

    # -- what subclasses declare in build ----------------------------------------------------
    def key(self, make, handles: Sequence, layer: int | None = None) -> Key:
        """A legend over ``handles`` that lists those drawn (:class:`planar3r.ui.views.Key`):
        ``make(handles)`` makes it; with ``layer``, it is animated in that layer."""
        def on_new(old, new):
            if layer is not None:
                self.drawing.replace(old, new)

        key = Key(make, handles, on_new)
        if layer is not None:
            self.drawing.animate(key.legend, layer=layer)
        self._keys.append(key)
        return key

    def title(self, artist, base: str | Callable[[], str],
              parts: Mapping[int, Callable[[], str]] | None = None, hidden: str = "") -> Title:
        """A text made of ``base`` and a part per question, shown with its answers
        (:class:`planar3r.ui.views.Title`)."""
        title = Title(artist, base, parts or {}, hidden)
        self._titles.append(title)
        return title

    def drawn_as(self, question: int, answered, asked):
        """Something the figure draws one way while question ``question``'s answers are shown
        (``answered()``) and another while they are hidden (``asked()``): a scale that would
        otherwise give an answer away. Returns a callable giving the current one."""
        return lambda: answered() if self.reveal.shown(question) else asked()

    # -- plumbing ----------------------------------------------------------------------------
    def values(self) -> dict[str, float]:
        """The current slider values, by name."""
        return {name: control.value for name, control in self.controls.items()}

    def set(self, **values: float) -> None:
        """Set several sliders at once, with a single redraw.

        Raises
        ------
        planar3r.ui.sliders.SliderRangeError
            If a value is outside its slider's range (a slider would silently clamp it); then
            no slider is set.
        """
        for name, value in values.items():
            check_in_range(name, self.controls[name], value)
        self._holding = True
        try:
            for name, value in values.items():
                self.controls[name].value = value
        finally:
            self._holding = False
        self.refresh(changed=values.keys())

    def refresh(self, changed: Iterable[str] | None = None, full: bool = False) -> None:
        """Recompute, update the artists and draw what the ``changed`` sliders (default: all)
        can have changed: the layers from the lowest of theirs up, or the whole figure (always
        with ``full``)."""
        changed = set(self.controls) if changed is None else set(changed)
        canvas: Any = self.fig.canvas  # ipympl's (planar3r.ui.canvas.LiveCanvas)
        began, counter = time.time(), time.perf_counter()
        self.drawing.begin(full)
        text = self.update(**self.values())
        if self._render_figure(self.reveal):
            self.drawing.request_full_redraw()
        # what the frame cost, kept by the canvas as it sends it (planar3r.ui.frames.FRAMES)
        canvas.change = (began, time.perf_counter(), 1e3 * (time.perf_counter() - counter))
        try:
            self.drawing.redraw(min((self.layers.get(name, 0) for name in changed),
                                    default=None))
        finally:
            # After the frame (ipympl sends it as the figure is drawn): a page sees the new
            # picture no later than the new numbers.
            canvas.change = None
            self.readout.value = self._readout(text)
            self._describe()
            self.reveal.refresh_solutions()

    def _render_figure(self, reveal) -> bool:
        """The titles and legends as ``reveal`` says; whether a legend was made anew."""
        for title in self._titles:
            title.render(reveal)
        remade = False
        for key in self._keys:
            before = key.legend
            key.render()
            remade |= key.legend is not before
        return remade

    def _readout(self, text: str | None) -> str:
        if not self.views:
            return text or ""
        return readout_html(self.views, self.reveal, self, self.givens())

    def _on_change(self, name: str) -> None:
        if not self._holding:
            self.refresh(changed=[name])

    def _describe(self) -> None:
        self.figure_text.value = a11y.figure_text_html(self.figure_name, self.describe())

    # -- the widget --------------------------------------------------------------------------
    def controls_box(self) -> widgets.Widget:
        """The sliders (subclasses may arrange them in rows)."""
        return widgets.HBox(list(self.controls.values()),
                            layout=widgets.Layout(flex_flow="row wrap"))

    def solutions_box(self) -> widgets.Widget:
        """One button per question, each revealing the worked solution below it."""
        return widgets.VBox([widgets.VBox([button, panel]) for button, panel in self._solutions])

    @property
    def widget(self) -> widgets.Widget:
        """Sliders above, the answers toggle, the figure and the readout side by side (the
        readout below the figure where the page is too narrow: it never covers the figure nor
        is cut off), and the step-by-step solution below."""
        canvas: Any = self.fig.canvas  # ipympl's canvas: a widget
        canvas.layout.flex = "0 0 auto"  # the figure keeps its size
        body = widgets.HBox([canvas, self.readout],
                            layout=widgets.Layout(flex_flow="row wrap"))
        parts = [self.controls_box()]
        if len(self.reveal_buttons) > 1:  # one question: "Show answers" is its toggle
            parts.append(widgets.HBox(self.reveal_buttons,
                                      layout=widgets.Layout(flex_flow="row wrap")))
        box = widgets.VBox([*parts, self.answers_button, body, self.figure_text,
                            self.solutions_box(), a11y.page_helper()])
        box.add_class(a11y.EXPLORER)
        return box

    def png(self) -> bytes:
        """The figure as it is now, as PNG bytes."""
        from io import BytesIO

        buffer = BytesIO()
        self.fig.savefig(buffer, format="png")
        return buffer.getvalue()

    def _repr_mimebundle_(self, **kwargs):
        # The widget, and a PNG of the figure for where widgets are not shown (a notebook on
        # GitHub); an app (Voila) shows the widget only and leaves the PNG out of its page:
        # there it is not drawn (a whole figure's render per app kernel, for nothing).
        bundle = self.widget._repr_mimebundle_(**kwargs)
        data = bundle[0] if isinstance(bundle, tuple) else bundle
        if not app_mode():
            data["image/png"] = base64.b64encode(self.png()).decode("ascii")
        return bundle

