"""Live figures and sliders for the notebooks' interactive sections, written once.

An :class:`Explorer` is a figure drawn by ipympl's canvas widget (:mod:`planar3r.ui.canvas`), a
row of sliders, an HTML readout, a "Show answers" toggle and, below, the worked solution
question by question. A subclass builds its artists once (:meth:`Explorer.build`) and, on every
slider change, moves them in place (:meth:`Explorer.update`), returning the readout's text. The
figure is never rebuilt, so nothing flickers and no new figure piles up.

The explorer is the layout and the update protocol; it holds the parts that do one job each:

- :mod:`planar3r.ui.reveal` -- :attr:`Explorer.reveal`, what is held back and revealed: the
  answers toggle, one toggle per question, the solution panels;
- :mod:`planar3r.ui.layers` -- :attr:`Explorer.drawing`, the figure drawn in layers: a change
  redraws only what it can have changed, blitted over cached pictures;
- :mod:`planar3r.ui.sliders` -- the sliders, which take only valid values, and the checks of the
  keywords;
- :mod:`planar3r.ui.markup` -- the HTML of readouts and solution panels.

Their public names are importable from here too, where they were first (``from
planar3r.ui.live import SHOW_ANSWERS, length_slider, html_table``).

**Answers held back.** :attr:`Explorer.answers_shown` (the toggle, ``Show answers`` / ``Hide
answers``) starts off in app mode (:func:`planar3r.ui.environment.app_mode`: a presenter asks the
room first) and on elsewhere, or as ``show_answers=`` says. While off, :meth:`~Explorer.update`
formats only the data, the current parameters and the question -- the answers come from the same
answer objects (:mod:`planar3r.exam.answers`) either way, so hiding is a matter of what is
formatted -- the artists registered with :meth:`~Explorer.answer_artists` are not drawn, and those
registered with :meth:`~Explorer.question_artists` (a question on the figure) are drawn instead. A
slider moved with answers off keeps them off. **One question at a time**: each of
:attr:`Explorer.questions` has its own toggle (:attr:`Explorer.reveal_buttons`, "<question> — show
its answers"); a subclass formats and draws question ``k``'s answers while
:meth:`~Explorer.revealed` ``(k)``, and ``Show answers`` turns every question's toggle on (off).
Under the figure, :attr:`Explorer.figure_text` says what it shows (:meth:`~Explorer.describe`,
holding back what the readout holds back), a polite live region in a page
(:mod:`planar3r.ui.a11y`). Below the figure each of :attr:`Explorer.questions` has a button,
"<question> — show the solution", that reveals :meth:`~Explorer.solution_html` for the current
parameters.

**Drawing in layers** (:mod:`planar3r.ui.layers`): layer 0 is the static picture, layers 1, 2,
... the artists registered with ``animate(..., layer=k)``. :attr:`Explorer.layers` names, for
each slider, the lowest layer its change redraws: the cached picture below that layer is
restored, that layer and the ones above are drawn over it, and the result is blitted. A slider not
in :attr:`Explorer.layers` (or in layer 0) redraws the whole figure, and so does a change whose
:meth:`~Explorer.update` calls :meth:`~Explorer.request_full_redraw`;
:meth:`~Explorer.redraw_background` redraws a few static artists only, and
:meth:`~Explorer.redraw_axes` the axes whose limits moved (one panel, say). While the figure is
saved (:meth:`~Explorer.png`), which draws every artist, nothing is cached.

The widget also carries a PNG of its figure, so a saved notebook shows a picture where widgets
are not rendered (GitHub).

**Sliders take only valid values** (:mod:`planar3r.ui.sliders`): a value set outside a slider's
range -- ``explorer.set(l1=5)`` or ``explorer.controls["l1"].value = 5`` -- is refused (a
:class:`SliderRangeError`, a ``ValueError``, naming the slider and its range), not clamped as
ipywidgets would; widen the slider first (``controls["l1"].max = 5``).
"""

from __future__ import annotations

import base64
import html
import time
from collections.abc import Iterable, Mapping, Sequence

import ipywidgets as widgets
from matplotlib.artist import Artist

# Handed on: names that live.py imported before it was split (``planar3r.live.live_figure``,
# which tests patch), not its own.
from ..core._checks import positive_scalar as positive_scalar
from . import a11y
from .canvas import live_figure, release_memory, width_fraction
from .environment import app_mode, display_scale
from .layers import LayeredCanvas
from .markup import figure_html, html_table, question_html, text
from .reveal import (
    HIDE_ANSWERS,
    HIDE_ITS,
    HIDE_SOLUTION,
    SHOW_ANSWERS,
    SHOW_ITS,
    SHOW_SOLUTION,
    Reveal,
)
from .sliders import (
    RENAMED,
    RenamedKeywordError,
    SliderRangeError,
    angle_slider,
    bound_slider,
    length_slider,
    length_sliders,
    refuse_outside_range,
    refuse_renamed,
    spoken_name,
    triple,
    wrap_degrees,
)

__all__ = [
    "BODY_TEXT_PX", "Explorer", "HIDE_ANSWERS", "HIDE_ITS", "HIDE_SOLUTION", "LIVE_DPI",
    "NARROW", "RENAMED", "RenamedKeywordError", "SHOW_ANSWERS", "SHOW_ITS", "SHOW_SOLUTION",
    "SliderRangeError", "angle_slider", "bound_slider", "figure_html", "html_table",
    "length_slider", "length_sliders", "narrow_page", "question_html", "refuse_renamed",
    "spoken_name", "text",
    "triple",
    "wrap_degrees",
]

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


class Explorer:
    """Sliders, one live figure updated in place, a readout, and answers held back on demand.

    Subclasses set ``controls`` (a dict of slider name to widget) before calling
    ``super().__init__``, implement :meth:`build`, :meth:`update` and (for the step-by-step
    solution) :attr:`questions` and :meth:`solution_html`, register in :meth:`build` the
    artists the sliders move (:meth:`animate`, one or more layers) and those that show answers
    (:meth:`answer_artists`), and say in :attr:`layers` which layer each slider changes (see the
    module's docstring).

    Parameters
    ----------
    controls : dict of str to ipywidgets.ValueWidget
        The sliders, by the keyword :meth:`update` receives.
    width, height, dpi : float
        The live figure's size (in, in, dots per inch).
    show_answers : bool, optional
        Whether the answers are shown at first; by default not in app mode (Voila), and so
        elsewhere. (The first releases called it ``answers``: that keyword now raises a
        :class:`RenamedKeywordError`, see :func:`refuse_renamed`.)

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
        The figure drawn in layers, to which :meth:`animate`, :meth:`request_full_redraw`,
        :meth:`redraw_background`, :meth:`axes_extents` and :meth:`redraw_axes` hand on.
    layers : dict of str to int
        Class attribute: for a slider's name, the lowest layer of animated artists its change
        can alter; that layer and those above are redrawn over a cached picture of the ones
        below. A slider not listed (or listed with 0) redraws the whole figure.
        E.g. ``{"q1": 2, "l1": 1}``: ``q1`` moves only layer 2, ``l1`` layers 1 and 2.
    questions : tuple of str
        Class attribute: the exam's questions this explorer's solution answers, in order.

    Examples
    --------
    An explorer whose slider moves a line over static axes (layer 1), blitted:

    >>> class Line(Explorer):
    ...     layers = {"slope": 1}
    ...     def __init__(self, show_answers=None):
    ...         super().__init__({"slope": widgets.FloatSlider(value=1.0)}, 3, 2,
    ...                          show_answers=show_answers)
    ...     def build(self):
    ...         ax = self.fig.subplots()
    ...         (self.line,) = ax.plot([0, 1], [0, 1])
    ...         self.animate(self.line)
    ...     def update(self, slope):
    ...         self.line.set_ydata([0, slope])
    ...         return f"slope {slope:.1f}" + (", rising" if self.answers_shown else "")
    >>> explorer = Line(show_answers=False)
    >>> explorer.set(slope=0.5)
    >>> explorer.readout.value, explorer.answers_button.description
    ('slope 0.5', 'Show answers')
    >>> explorer.answers_button.value = True
    >>> explorer.readout.value, explorer.answers_button.description
    ('slope 0.5, rising', 'Hide answers')
    """

    layers: Mapping[str, int] = {}
    questions: Sequence[str] = ()
    #: What the figure is, its accessible name (the text alternative says what it shows).
    figure_name: str = "figure (described in words below it)"

    def __init__(self, controls: dict[str, widgets.ValueWidget], width: float = 8.0,
                 height: float = 4.0, dpi: float = LIVE_DPI,
                 show_answers: bool | None = None, **renamed) -> None:
        refuse_renamed(type(self).__name__, renamed)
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
                             solution_html=lambda k: self.solution_html(k),
                             on_change=lambda: self.refresh(full=True))
        self.answers_button = self.reveal.answers_button
        #: One toggle per question: its answers alone, in the readout, the figure and its text.
        self.reveal_buttons = self.reveal.reveal_buttons
        self._solutions = self.reveal.solutions  # (button, panel) per question
        #: The figure's text alternative (:meth:`describe`), a polite live region in a page.
        self.figure_text = a11y.figure_text()
        self._holding = False
        self.build()
        self.reveal.show_artists()
        self.readout.value = self.update(**self.values())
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

    def update(self, **values) -> str:
        """Move the artists to the slider ``values``; return the readout as HTML, with the
        answers only if :attr:`answers_shown` (subclasses)."""
        raise NotImplementedError

    def describe(self) -> list[str]:
        """The figure in words, for the parameters of the last :meth:`update` and from the same
        answer objects as the readout, holding back what it holds back: the sentences of the
        text alternative (subclasses; by default, the readout's text)."""
        import re

        return [html.unescape(re.sub(r"<[^>]+>", " ", self.readout.value)).strip()]

    def solution_html(self, k: int) -> str:
        """The worked solution of question ``k`` (of :attr:`questions`) for the current
        parameters, as HTML: the key steps with the numbers, the formula, a picture
        (subclasses)."""
        return ""

    # -- what subclasses call ----------------------------------------------------------------
    def animate(self, *artists: Artist, layer: int = 1) -> None:
        """Register artists that sliders move, in ``layer`` (>= 1): left out of a full draw of
        the figure and drawn, in the order registered, over the cached picture of the layers
        below whenever a slider changes this layer or one below it (:attr:`layers`)."""
        self.drawing.animate(*artists, layer=layer)

    def answer_artists(self, *artists: Artist, question: int | None = None) -> None:
        """Register artists that show answers: drawn only while question ``question``'s answers
        are shown (:meth:`revealed`); with ``question=None``, while any question's are."""
        self.reveal.answer_artists(*artists, question=question)

    def question_artists(self, *artists: Artist, question: int | None = None) -> None:
        """Register artists that stand in for the answers while they are hidden (a question, a
        legend without the answers' entries): drawn only while question ``question``'s answers
        are hidden; with ``question=None``, while every question's are."""
        self.reveal.question_artists(*artists, question=question)

    def request_full_redraw(self) -> None:
        """From :meth:`update`: this change redraws the whole figure, whatever the sliders'
        layers."""
        self.drawing.request_full_redraw()

    def redraw_background(self, *artists: Artist) -> None:
        """From :meth:`update`: draw these static (layer 0) artists again, in this order, into the
        cached picture below the animated layers, which are then all redrawn: cheaper than a
        full redraw when a change alters one panel. They must cover what they change (e.g. a
        rectangle of the figure's colour blanking the panel, then its axes). Nothing is done
        when the change redraws the whole figure anyway."""
        self.drawing.redraw_background(*artists)

    def axes_extents(self, axes: Iterable) -> dict | None:
        """Pixel boxes of ``axes`` with their tick labels and titles (3D axes too), to pass to
        :meth:`redraw_axes` after their limits change; ``None`` before the first draw (then
        nothing needs patching)."""
        return self.drawing.axes_extents(axes)

    def redraw_axes(self, changed: Iterable, before: dict | None) -> None:
        """From :meth:`update`: the limits of the axes ``changed`` moved (their extents
        ``before`` from :meth:`axes_extents`). Blank what they covered and will cover, and draw
        them again into the cached static picture -- with every other axes, legend or text of
        the figure whose box a blank reaches -- instead of redrawing the whole figure
        (:meth:`redraw_background`)."""
        self.redraw_background(*self.drawing.axes_patch(changed, before))

    @property
    def answers_shown(self) -> bool:
        """Whether the answers are shown (the toggle is on)."""
        return self.reveal.answers_shown

    def revealed(self, k: int | None = None) -> bool:
        """Whether the answers of question ``k`` (of :attr:`questions`) are shown: by its own
        toggle, or by ``Show answers``, which turns every question's on. ``k=None``: whether any
        question's are (with no questions, :attr:`answers_shown`)."""
        return self.reveal.revealed(k)

    # -- plumbing ----------------------------------------------------------------------------
    def values(self) -> dict[str, float]:
        """The current slider values, by name."""
        return {name: control.value for name, control in self.controls.items()}

    def set(self, **values: float) -> None:
        """Set several sliders at once, with a single redraw.

        Raises
        ------
        ValueError
            If a value is outside its slider's range (a slider would silently clamp it).
        """
        for name, value in values.items():
            control = self.controls[name]
            low, high = getattr(control, "min", None), getattr(control, "max", None)
            if low is not None and not low <= value <= high:
                raise ValueError(f"{name} must be within its slider's range [{low:g}, {high:g}], "
                                 f"got {value!r}")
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
        canvas = self.fig.canvas
        began, counter = time.time(), time.perf_counter()
        self.drawing.begin(full)
        text = self.update(**self.values())
        # what the frame cost, kept by the canvas as it sends it (planar3r.ui.canvas.FRAMES)
        canvas.change = (began, time.perf_counter(), 1e3 * (time.perf_counter() - counter))
        try:
            self.drawing.redraw(min((self.layers.get(name, 0) for name in changed),
                                    default=None))
        finally:
            # After the frame (ipympl sends it as the figure is drawn): a page sees the new
            # picture no later than the new numbers.
            canvas.change = None
            self.readout.value = text
            self._describe()
            self.reveal.refresh_solutions()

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
        self.fig.canvas.layout.flex = "0 0 auto"  # the figure keeps its size
        body = widgets.HBox([self.fig.canvas, self.readout],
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
        bundle = self.widget._repr_mimebundle_(**kwargs)
        data = bundle[0] if isinstance(bundle, tuple) else bundle
        data["image/png"] = base64.b64encode(self.png()).decode("ascii")
        return bundle
