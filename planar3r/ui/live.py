"""Live figures and sliders for the notebooks' interactive sections, written once.

An :class:`Explorer` is a figure drawn by ipympl's canvas widget (:mod:`planar3r.ui.canvas`), a
row of sliders, an HTML readout, a "Show answers" toggle and, below, the worked solution
question by question. A subclass builds its artists once (:meth:`Explorer.build`) and, on every
slider change, moves them in place (:meth:`Explorer.update`), returning the readout's text. The
figure is never rebuilt, so nothing flickers and no new figure piles up.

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

**Drawing in layers.** A slider change redraws only what it can have changed:

- layer 0, the static picture: axes, ticks, labels, legends -- every artist not registered with
  :meth:`Explorer.animate`, drawn by a full draw of the figure;
- layers 1, 2, ...: the artists registered with ``animate(..., layer=k)``, drawn in that order
  over the layers below; e.g. an H map that only the link lengths change (layer 1) under an arm
  that every joint slider moves (layer 2). One layer is enough for most explorers.

After each full draw the picture below every layer is cached. :attr:`Explorer.layers` names, for
each slider, the lowest layer its change redraws: the cached picture below that layer is
restored, that layer and the ones above are drawn over it, and the result is blitted. A slider not
in :attr:`Explorer.layers` (or in layer 0) redraws the whole figure, and so does a change whose
:meth:`~Explorer.update` calls :meth:`~Explorer.request_full_redraw`;
:meth:`~Explorer.redraw_background` redraws a few static artists only (one panel whose axis
limits moved, say). While the figure is saved (:meth:`~Explorer.png`), which draws every artist,
nothing is cached.

The widget also carries a PNG of its figure, so a saved notebook shows a picture where widgets
are not rendered (GitHub).

**Sliders take only valid values**: lengths and bounds have positive minimums, angles are in
degrees (as a person reads them) and wrapped to (-180, 180]; an initial value outside a slider's
range widens the range, and a value that no slider may hold (zero, negative, not finite) is
refused with a ``ValueError`` naming it. A value set later outside a slider's range --
``explorer.set(l1=5)`` or ``explorer.controls["l1"].value = 5`` -- is refused too (a
:class:`SliderRangeError`, a ``ValueError``, naming the slider and its range), not clamped as
ipywidgets would; widen the slider first (``controls["l1"].max = 5``).
"""

from __future__ import annotations

import base64
import html
from collections.abc import Iterable, Mapping, Sequence

import ipywidgets as widgets
from matplotlib.artist import Artist
from traitlets import TraitError

from ..core import angles
from ..core._checks import positive_scalar
from . import a11y
from .canvas import live_figure
from .environment import app_mode, display_scale

#: The toggle's description while the answers are hidden, and while they are shown.
SHOW_ANSWERS, HIDE_ANSWERS = "Show answers", "Hide answers"

#: How a question's button reads, closed and open.
SHOW_SOLUTION, HIDE_SOLUTION = "{question} — show the solution", "{question} — hide the solution"

#: How a question's own answers toggle reads, while they are hidden and while shown.
SHOW_ITS, HIDE_ITS = "{question} — show its answers", "{question} — hide its answers"

_STYLE = {"description_width": "initial"}

#: The live figures' resolution (dots per inch) at ``SCALE=1``: their smallest text, matplotlib's
#: "small" (8.33 pt), is then 14 px high, the notebook's body text (JupyterLab's and Voila's
#: ``--jp-content-font-size1``), legible on a projector.
LIVE_DPI = 121
#: The smallest text of a live figure, px: the notebook's body text.
BODY_TEXT_PX = 14.0


def _range(name: str, value: float, low: float, high: float, step: float,
           unit: str) -> tuple[float, float, float]:
    """The slider's ``(low, high, step)``, widened to hold ``value``."""
    low, high, step = (positive_scalar(f"{name}'s {what}", v, unit)
                       for what, v in (("minimum", low), ("maximum", high), ("step", step)))
    return min(low, value), max(high, value), step


def spoken_name(name: str) -> str:
    """What a slider named ``name`` is, in words, for its accessible name (without the unit):
    ``l1`` is "link 1 length", ``V2`` "joint 2 velocity bound V2", ``A3`` "joint 3
    acceleration bound A3"; any other name is itself.

    >>> spoken_name("l1"), spoken_name("A3"), spoken_name("q2")
    ('link 1 length', 'joint 3 acceleration bound A3', 'q2')
    """
    import re

    found = re.fullmatch(r"([lVA])(\d)", name)
    if found is None:
        return name
    kind, joint = found.groups()
    if kind == "l":
        return f"link {joint} length"
    return f"joint {joint} {'velocity' if kind == 'V' else 'acceleration'} bound {name}"


def length_slider(name: str, value: float, low: float = 0.05, high: float = 2.0,
                  step: float = 0.05, label: str | None = None) -> widgets.FloatSlider:
    """A slider for a link length in m: positive minimum, widened to hold ``value``; its
    accessible name is ``label`` (default :func:`spoken_name`) and the unit.

    >>> length_slider("l1", 3.0).max, length_slider("l1", 0.01).min
    (3.0, 0.01)
    >>> length_slider("l1", 1.0).tooltip
    'link 1 length, m'
    """
    value = positive_scalar(name, value, "m")
    low, high, step = _range(name, value, low, high, step, "m")
    slider = widgets.FloatSlider(value=value, min=low, max=high, step=step,
                                 description=f"{name} [m]", readout_format=".2f",
                                 continuous_update=True, style=_STYLE)
    return a11y.name_control(slider, label or spoken_name(name), "m")


def wrap_degrees(value: float) -> float:
    """An angle in deg wrapped to (-180, 180], reduced exactly: see
    :func:`planar3r.core.angles.wrap_degrees`.

    >>> wrap_degrees(400), wrap_degrees(-180), wrap_degrees(180)
    (40.0, 180.0, 180.0)
    """
    return angles.wrap_degrees(value)


def angle_slider(name: str, value_deg: float, low: float = -180.0, high: float = 180.0,
                 step: float = 1.0, label: str | None = None) -> widgets.FloatSlider:
    """A slider for a joint angle, in degrees (the explorer converts to rad); the value is
    wrapped to (-180, 180]. Its accessible name is ``label`` (default ``name``) and the unit.

    >>> angle_slider("q1", 400).value, angle_slider("q2", 0).tooltip
    (40.0, 'q2, deg')
    """
    try:
        value = wrap_degrees(value_deg)
    except ValueError:
        raise ValueError(f"{name} must be a finite angle in deg, got {value_deg!r}") from None
    step = positive_scalar(f"{name}'s step", step, "deg")
    slider = widgets.FloatSlider(value=value, min=min(low, value), max=max(high, value),
                                 step=step, description=f"{name} [deg]", readout_format=".0f",
                                 continuous_update=True, style=_STYLE)
    return a11y.name_control(slider, label or spoken_name(name), "deg")


def bound_slider(name: str, value: float, unit: str, low: float = 10.0, high: float = 360.0,
                 step: float = 5.0, label: str | None = None) -> widgets.FloatSlider:
    """A slider for a velocity or acceleration bound in degree units: positive minimum, widened
    to hold ``value``; a bound that is not positive is refused.

    >>> bound_slider("V1", 720, "deg/s").max
    720.0
    """
    value = positive_scalar(name, value, unit)
    low, high, step = _range(name, value, low, high, step, unit)
    slider = widgets.FloatSlider(value=value, min=low, max=high, step=step,
                                 description=f"{name} [{unit}]", readout_format=".0f",
                                 continuous_update=True, style=_STYLE)
    return a11y.name_control(slider, label or spoken_name(name), unit)


def triple(name: str, values, unit: str) -> tuple[float, float, float]:
    """Three numbers (an explorer's initial lengths, bounds or angles), or a ``ValueError``
    naming ``name``.

    >>> triple("V_deg_s", (90, 120, 60), "deg/s")
    (90.0, 120.0, 60.0)
    """
    try:
        a, b, c = (float(v) for v in values)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be 3 numbers in {unit}, got {values!r}") from None
    return (a, b, c)


#: The keywords of the first releases, each with the one that replaced it and what it holds
#: (``V`` was in deg/s, where the core's ``V`` is in rad/s: the unit is now in the name).
RENAMED = {"answers": ("show_answers", "whether the answers are shown at first"),
           "V": ("V_deg_s", "the velocity bounds, deg/s"),
           "A": ("A_deg_s2", "the acceleration bounds, deg/s²"),
           "q": ("q_deg", "the joint angles, deg")}


class RenamedKeywordError(TypeError):
    """An explorer was given a keyword of the first releases (:data:`RENAMED`)."""


def refuse_renamed(owner: str, given: Mapping[str, object]) -> None:
    """Refuse keywords beyond ``owner``'s own: for a keyword of the first releases, a
    :class:`RenamedKeywordError` naming the one that replaced it; for any other, Python's usual
    ``TypeError``. Nothing happens when ``given`` is empty.

    >>> try:
    ...     refuse_renamed("TrajectoryExplorer", {"V": (90, 120, 60)})
    ... except RenamedKeywordError as error:
    ...     print(error)
    TrajectoryExplorer: V= is now V_deg_s= (the velocity bounds, deg/s)
    """
    for name in given:
        if name in RENAMED:
            new, what = RENAMED[name]
            raise RenamedKeywordError(f"{owner}: {name}= is now {new}= ({what})")
        raise TypeError(f"{owner}() got an unexpected keyword argument {name!r}")


class SliderRangeError(TraitError, ValueError):
    """A value set outside a slider's range: refused (ipywidgets itself would clamp it)."""


def _refuse_outside_range(name: str, control: widgets.ValueWidget) -> None:
    """Make a bounded slider refuse, with :class:`SliderRangeError` naming it and its range, a
    ``value`` set from Python outside ``[min, max]`` instead of silently clamping it (its range
    still moves the value along, as ipywidgets does, when ``min`` or ``max`` is set past it, and
    a value the page sends -- which its slider keeps in range -- is clamped as before)."""
    if isinstance(control, widgets.FloatLogSlider) or not all(
            hasattr(control, bound) for bound in ("min", "max")):
        return

    def refuse(owner, proposal):
        value = proposal["value"]
        if not owner.min <= value <= owner.max:  # NaN is refused too
            if "value" in getattr(owner, "_property_lock", {}):  # sent by the page: clamped,
                return min(max(value, owner.min), owner.max)    # as ipywidgets does
            raise SliderRangeError(
                f"{name} must be within its slider's range [{owner.min:g}, {owner.max:g}], got "
                f"{value!r} (set controls[{name!r}].min or .max first to widen it)")
        return value

    control._register_validator(refuse, ("value",))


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
    readout : ipywidgets.HTML
        The numbers printed beside the figure.
    answers_button : ipywidgets.ToggleButton
        ``Show answers`` / ``Hide answers``.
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
        self.fig = live_figure(width, height, dpi)
        self.readout = widgets.HTML(layout=widgets.Layout(min_width="16em"))
        scale = display_scale()  # make present: larger readouts, as the figure (live_figure)
        if scale != 1:
            self.readout.style.font_size = f"{scale:g}em"
            self.readout.layout.min_width = f"{16 * scale:g}em"
        shown = (not app_mode()) if show_answers is None else bool(show_answers)
        self.answers_button = widgets.ToggleButton(
            value=shown, description=HIDE_ANSWERS if shown else SHOW_ANSWERS,
            tooltip="show or hide the answers of every question at once", icon="",
            layout=widgets.Layout(width="auto"))
        self._solutions = [
            (widgets.ToggleButton(value=False, description=SHOW_SOLUTION.format(question=q),
                                  tooltip=f"show or hide the worked solution of {q}",
                                  layout=widgets.Layout(width="auto")), widgets.HTML())
            for q in self.questions]
        #: One toggle per question: its answers alone, in the readout, the figure and its text.
        self.reveal_buttons = [
            widgets.ToggleButton(value=shown, description=(HIDE_ITS if shown else SHOW_ITS)
                                 .format(question=q),
                                 tooltip=f"show or hide the answers of {q} only",
                                 layout=widgets.Layout(width="auto"))
            for q in self.questions]
        #: The figure's text alternative (:meth:`describe`), a polite live region in a page.
        self.figure_text = a11y.figure_text()
        self._syncing = False
        self._layers: dict[int, list[Artist]] = {}  # the animated artists, by layer
        self._answer_artists: list[tuple[Artist, int | None]] = []
        self._question_artists: list[tuple[Artist, int | None]] = []
        self._backgrounds: dict[int, object] = {}  # the picture below each layer
        self._full_redraw = False
        self._background_patch: list[Artist] = []
        self._holding = False
        self.build()
        self.fig.canvas.mpl_connect("draw_event", self._on_draw)
        self._show_answer_artists()
        self.readout.value = self.update(**self.values())
        self._describe()
        self.fig.canvas.draw()
        for name, control in controls.items():
            _refuse_outside_range(name, control)
            control.observe(lambda change, name=name: self._on_change(name), names="value")
        self.answers_button.observe(self._on_answers, names="value")
        for k, button in enumerate(self.reveal_buttons):
            button.observe(lambda change, k=k: self._on_reveal(k), names="value")
        for k, (button, _) in enumerate(self._solutions):
            button.observe(lambda change, k=k: self._on_solution(k), names="value")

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
        if layer < 1:
            raise ValueError(f"layer must be 1 or more (0 is the static picture), got {layer}")
        for artist in artists:
            artist.set_animated(True)
            self._layers.setdefault(layer, []).append(artist)

    def answer_artists(self, *artists: Artist, question: int | None = None) -> None:
        """Register artists that show answers: drawn only while question ``question``'s answers
        are shown (:meth:`revealed`); with ``question=None``, while any question's are."""
        self._answer_artists.extend((artist, question) for artist in artists)

    def question_artists(self, *artists: Artist, question: int | None = None) -> None:
        """Register artists that stand in for the answers while they are hidden (a question, a
        legend without the answers' entries): drawn only while question ``question``'s answers
        are hidden; with ``question=None``, while every question's are."""
        self._question_artists.extend((artist, question) for artist in artists)

    def request_full_redraw(self) -> None:
        """From :meth:`update`: this change redraws the whole figure, whatever the sliders'
        layers."""
        self._full_redraw = True

    def redraw_background(self, *artists: Artist) -> None:
        """From :meth:`update`: draw these static (layer 0) artists again, in this order, into the
        cached picture below the animated layers, which are then all redrawn: cheaper than a
        full redraw when a change alters one panel. They must cover what they change (e.g. a
        rectangle of the figure's colour blanking the panel, then its axes). Nothing is done
        when the change redraws the whole figure anyway."""
        self._background_patch.extend(artists)

    def axes_extents(self, axes: Iterable) -> dict | None:
        """Pixel boxes of ``axes`` with their tick labels and titles, to pass to
        :meth:`redraw_axes` after their limits change; ``None`` before the first draw (then
        nothing needs patching)."""
        if not self._backgrounds:
            return None
        renderer = self.fig.canvas.get_renderer()
        return {axis: _extent(axis, renderer) for axis in axes}

    def redraw_axes(self, changed: Iterable, before: dict | None) -> None:
        """From :meth:`update`: the limits of the axes ``changed`` moved (their extents
        ``before`` from :meth:`axes_extents`). Blank what they covered and will cover, and draw
        them again into the cached static picture -- with every other axes whose box a blank
        reaches -- instead of redrawing the whole figure (:meth:`redraw_background`)."""
        from matplotlib.patches import Rectangle
        from matplotlib.transforms import Bbox, IdentityTransform

        if before is None:
            return
        renderer = self.fig.canvas.get_renderer()
        boxes = {axis: _extent(axis, renderer) for axis in self.fig.axes
                 if axis.get_visible()}  # axes drawn without axis lines too (a legend's)
        todo = [axis for axis in changed if axis in boxes]
        # A blank reaches a few pixels beyond the boxes: the antialiased edge of a line on a
        # box's border (a spine of 1.3 px at 121 dpi) spills into the next pixel column.
        pad = 2.0
        areas = [Bbox.union([before.get(a, boxes[a]), boxes[a]]).padded(pad) for a in todo]
        grown = True
        while grown:  # the axes that a blank reaches are drawn again too
            grown = False
            for axis, box in boxes.items():
                if axis not in todo and any(box.overlaps(area) for area in areas):
                    todo.append(axis)
                    areas.append(Bbox.union([before.get(axis, box), box]).padded(pad))
                    grown = True
        color = self.fig.get_facecolor()
        for area in areas:
            blank = Rectangle((area.x0, area.y0), area.width, area.height,
                              transform=IdentityTransform(), facecolor=color, edgecolor="none")
            blank.set_figure(self.fig)
            self.redraw_background(blank)
        self.redraw_background(*todo)

    @property
    def answers_shown(self) -> bool:
        """Whether the answers are shown (the toggle is on)."""
        return bool(self.answers_button.value)

    def revealed(self, k: int | None = None) -> bool:
        """Whether the answers of question ``k`` (of :attr:`questions`) are shown: by its own
        toggle, or by ``Show answers``, which turns every question's on. ``k=None``: whether any
        question's are (with no questions, :attr:`answers_shown`)."""
        if not self.reveal_buttons:
            return self.answers_shown
        if k is None:
            return any(button.value for button in self.reveal_buttons)
        return bool(self.reveal_buttons[k].value)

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
        self._full_redraw = full
        self._background_patch = []
        text = self.update(**self.values())
        try:
            self._redraw(changed)
        finally:
            # After the frame (ipympl sends it as the figure is drawn): a page sees the new
            # picture no later than the new numbers.
            self.readout.value = text
            self._describe()
            self._refresh_solutions()

    def _redraw(self, changed: set[str]) -> None:
        """Draw what the ``changed`` sliders can have changed (:meth:`refresh`)."""
        numbers = sorted(self._layers)
        lowest = min((self.layers.get(name, 0) for name in changed),
                     default=numbers[-1] if numbers else 0)
        if self._background_patch and numbers:
            lowest = min(lowest, numbers[0])
        redrawn = [n for n in numbers if n >= lowest] or numbers[-1:]
        canvas = self.fig.canvas
        if (self._full_redraw or lowest < 1 or not redrawn
                or redrawn[0] not in self._backgrounds):
            canvas.draw()  # caches the backgrounds again (_on_draw)
            return
        canvas.restore_region(self._backgrounds[redrawn[0]])
        if self._background_patch:
            for artist in self._background_patch:
                self.fig.draw_artist(artist)
            self._backgrounds[redrawn[0]] = canvas.copy_from_bbox(self.fig.bbox)
        self._draw_layers(redrawn)
        canvas.blit(self.fig.bbox)

    def _draw_layers(self, numbers: list[int]) -> None:
        """Draw the layers ``numbers`` (ascending) over the canvas, caching the picture below
        each of them but the first (that one is cached already, or being restored)."""
        canvas = self.fig.canvas
        for k, number in enumerate(numbers):
            if k:
                self._backgrounds[number] = canvas.copy_from_bbox(self.fig.bbox)
            for artist in self._layers[number]:
                if not artist.get_visible():
                    continue
                # 3D collections and patches (mplot3d) are projected by their axes' draw,
                # which a blit skips: project them with the current view first.
                project = getattr(artist, "do_3d_projection", None)
                if project is not None:
                    project()
                self.fig.draw_artist(artist)

    def _on_change(self, name: str) -> None:
        if not self._holding:
            self.refresh(changed=[name])

    def _show_answer_artists(self) -> None:
        for artist, k in self._answer_artists:
            artist.set_visible(self.revealed(k))
        for artist, k in self._question_artists:
            artist.set_visible(not self.revealed(k))

    def _describe(self) -> None:
        self.figure_text.value = a11y.figure_text_html(self.figure_name, self.describe())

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
        self._show_answer_artists()
        self.refresh(full=True)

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
        self._show_answer_artists()
        self.refresh(full=True)

    def _on_solution(self, k: int) -> None:
        button, panel = self._solutions[k]
        question = self.questions[k]
        template = HIDE_SOLUTION if button.value else SHOW_SOLUTION
        button.description = template.format(question=question)
        panel.value = self.solution_html(k) if button.value else ""

    def _refresh_solutions(self) -> None:
        for k, (button, panel) in enumerate(self._solutions):
            if button.value:
                panel.value = self.solution_html(k)

    def _on_draw(self, event) -> None:
        """After a full draw (layer 0): cache the picture below each layer and draw it."""
        if self.fig.canvas.is_saving():
            return  # savefig (png()) draws animated artists itself; its picture is not cached
        numbers = sorted(self._layers)
        if numbers:
            self._backgrounds[numbers[0]] = self.fig.canvas.copy_from_bbox(self.fig.bbox)
            self._draw_layers(numbers)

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


def _extent(axis, renderer):
    """Pixel box of ``axis`` with everything it draws: its tight box, and its legends' boxes
    (an axes without axis lines holding a legend reports only its own patch)."""
    from matplotlib.legend import Legend
    from matplotlib.transforms import Bbox

    legends = [c.get_window_extent(renderer) for c in axis.get_children()
               if isinstance(c, Legend) and c.get_visible()]
    return Bbox.union([axis.get_tightbbox(renderer), *legends])


def text(sentence: str) -> str:
    """A sentence of :mod:`planar3r.exam.answers` for HTML (``<``, ``>`` and ``&`` escaped).

    >>> text("Δ1 = 53.13° < V1²/A1")
    'Δ1 = 53.13° &lt; V1²/A1'
    """
    return html.escape(sentence, quote=False)


def html_table(rows: Iterable[tuple[str, str]]) -> str:
    """A small two-column HTML table for an explorer's readout.

    >>> html_table([("H", "0.79 m²")])
    '<table><tr><td>H</td><td style="text-align:right"><b>0.79 m²</b></td></tr></table>'
    """
    cells = "".join(f'<tr><td>{k}</td><td style="text-align:right"><b>{v}</b></td></tr>'
                    for k, v in rows)
    return f"<table>{cells}</table>"


def figure_html(figure, width: str = "100%", alt: str | None = None) -> str:
    """A static matplotlib Figure as an ``<img>`` (an embedded PNG), for a solution panel, with
    ``alt`` as its text alternative (default :func:`planar3r.ui.a11y.figure_alt`)."""
    from io import BytesIO

    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(figure)
    buffer = BytesIO()
    figure.savefig(buffer, format="png", dpi=80)
    data = base64.b64encode(buffer.getvalue()).decode("ascii")
    alt = html.escape(a11y.figure_alt(figure) if alt is None else alt, quote=True)
    return f'<img src="data:image/png;base64,{data}" alt="{alt}" style="max-width:{width}">'


def question_html(text: str) -> str:
    """The question of the moment, for a readout whose answers are hidden."""
    return (f"<p style='margin-top:0.6em'><b>Question:</b> {text}</p>"
            f"<p style='color:#555'><i>Press “{SHOW_ANSWERS}” to see the answers.</i></p>")
