"""Live figures and sliders for the notebooks' interactive sections, written once.

An :class:`Explorer` is a figure drawn by ipympl's canvas widget, a row of sliders and an HTML
readout. A subclass builds its artists once (:meth:`Explorer.build`) and, on every slider
change, moves them in place (:meth:`Explorer.update`), returning the readout's text. The figure
is never rebuilt, so nothing flickers and no new figure piles up.

A slider change redraws only what it can have changed. The figure is drawn in numbered layers:

- layer 0, the static picture: axes, ticks, labels, legends -- every artist not registered with
  :meth:`Explorer.animate`, drawn by a full draw of the figure;
- layers 1, 2, ...: the artists registered with ``animate(..., layer=k)``, drawn in that order
  over the layers below; e.g. an H map that only the link lengths change (layer 1) under an arm
  that every joint slider moves (layer 2). One layer is enough for most explorers.

After each full draw the picture below every layer is cached. :attr:`Explorer.layers` names, for
each slider, the lowest layer its change redraws: the cached picture below that layer is
restored, that layer and the ones above are drawn over it, and the result is blitted. A slider not
in :attr:`Explorer.layers` (or in layer 0) redraws the whole figure, and so does a change whose
:meth:`~Explorer.update` calls :meth:`~Explorer.request_full_redraw` (axis limits that moved, for
instance); :meth:`~Explorer.redraw_background` redraws a few static artists only (one panel).
While the figure is saved (:meth:`~Explorer.png`), which draws every artist, nothing is cached.

Each frame reaches the browser as a PNG of the pixels that changed (ipympl's diff frames); the
canvas encodes it with :func:`png_bytes`, in half the time ipympl takes.

The figures work with any pyplot backend active (the notebooks keep ``inline`` for their static
figures) because the canvas is created directly, not through pyplot. The widget also carries a
PNG of its figure, so a saved notebook shows a picture where widgets are not rendered (GitHub).

Sliders take only valid values: lengths and bounds have positive minimums, angles are in degrees
(as a person reads them) and converted to radians by the explorer.
"""

from __future__ import annotations

import base64
import functools
import struct
import zlib
from collections.abc import Iterable, Mapping

import ipywidgets as widgets
import numpy as np
from matplotlib.artist import Artist
from matplotlib.figure import Figure

from .notebook import display_scale


def live_figure(width: float = 8.0, height: float = 4.0, dpi: float = 80) -> Figure:
    """A matplotlib Figure on an ipympl canvas widget (``fig.canvas``), without pyplot.

    Parameters
    ----------
    width, height : float
        Size in inches.
    dpi : float
        Resolution in dots per inch: pixel cost (draw and transfer) grows with ``dpi**2``.
        It is multiplied by :func:`planar3r.notebook.display_scale` (``make present`` draws
        everything larger), so the figure looks the same, only larger on the page.
    """
    from ipympl.backend_nbagg import FigureManager

    fig = Figure(figsize=(width, height), dpi=dpi * display_scale(), layout="constrained")
    canvas = _canvas_class()(fig)
    # ipympl 0.10, until a browser view says "initialized", sends raw RGBA pixels labelled as PNG
    # and stores a base64 string without its "data:" prefix. An explorer draws its figure before
    # any view exists and shows it inside a box, so a browser got a broken image and a blank
    # canvas (found by tests/browser). Send real PNGs from the start: the view asks for a full
    # picture when it appears, and the explorer's own PNG covers static renderings (GitHub).
    canvas.syncing_data_url = False
    FigureManager(canvas, 0)
    canvas.header_visible = False
    canvas.footer_visible = False
    canvas.toolbar_visible = False
    canvas.resizable = False
    canvas.capture_scroll = False
    return fig


def png_bytes(pixels: np.ndarray, level: int = 1) -> bytes:
    """RGBA pixels, shape (height, width, 4) of uint8, as a PNG file's bytes.

    Every row is stored unfiltered and compressed by zlib at ``level``. Pillow (which ipympl
    uses) tries a filter per row, which costs three to four times the rest for a live frame and
    barely shrinks it: a figure is mostly flat colour, and a diff frame mostly zeros.

    >>> import io
    >>> from PIL import Image
    >>> pixels = np.arange(24, dtype=np.uint8).reshape(2, 3, 4)
    >>> image = Image.open(io.BytesIO(png_bytes(pixels)))
    >>> image.mode, image.size, bool((np.asarray(image) == pixels).all())
    ('RGBA', (3, 2), True)
    """
    height, width, _ = pixels.shape
    rows = np.zeros((height, 1 + 4 * width), dtype=np.uint8)  # a 0 byte per row: no filter
    rows[:, 1:] = pixels.reshape(height, 4 * width)

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data)))

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)  # 8-bit RGBA
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(rows.tobytes(), level)) + chunk(b"IEND", b""))


@functools.cache
def _canvas_class() -> type:
    """ipympl's canvas widget, sending its frames encoded by :func:`png_bytes`."""
    from ipympl.backend_nbagg import Canvas

    class LiveCanvas(Canvas):
        def get_diff_image(self):
            # matplotlib's FigureCanvasWebAggCore.get_diff_image, but for the PNG encoder: a
            # full frame at first, after a resize or with transparency; else only what changed.
            if not self._png_is_old:
                return None
            pixels = np.asarray(self.get_renderer().buffer_rgba())
            buff = pixels.view(np.uint32).squeeze(2)
            if (self._force_full or buff.shape != self._last_buff.shape
                    or (pixels[:, :, 3] != 255).any()):
                self.set_image_mode("full")
                output = buff
            else:
                self.set_image_mode("diff")
                output = np.where(buff != self._last_buff, buff, 0)
            self._last_buff = buff.copy()
            self._force_full = False
            self._png_is_old = False
            return png_bytes(output.view(np.uint8).reshape(*output.shape, 4))

    return LiveCanvas


def length_slider(name: str, value: float, low: float = 0.05, high: float = 2.0,
                  step: float = 0.05) -> widgets.FloatSlider:
    """A slider for a link length in m; its minimum is positive, so no invalid length exists."""
    return widgets.FloatSlider(value=value, min=low, max=high, step=step,
                               description=f"{name} [m]", readout_format=".2f",
                               continuous_update=True, style={"description_width": "initial"})


def angle_slider(name: str, value_deg: float, low: float = -180.0, high: float = 180.0,
                 step: float = 1.0) -> widgets.FloatSlider:
    """A slider for a joint angle, in degrees (the explorer converts to rad)."""
    return widgets.FloatSlider(value=value_deg, min=low, max=high, step=step,
                               description=f"{name} [deg]", readout_format=".0f",
                               continuous_update=True, style={"description_width": "initial"})


def bound_slider(name: str, value: float, unit: str, low: float = 10.0, high: float = 360.0,
                 step: float = 5.0) -> widgets.FloatSlider:
    """A slider for a velocity or acceleration bound in degree units; its minimum is positive."""
    return widgets.FloatSlider(value=value, min=low, max=high, step=step,
                               description=f"{name} [{unit}]", readout_format=".0f",
                               continuous_update=True, style={"description_width": "initial"})


class Explorer:
    """Sliders, one live figure updated in place, and a readout of numbers.

    Subclasses set ``controls`` (a dict of slider name to widget) before calling
    ``super().__init__``, implement :meth:`build` and :meth:`update`, register in :meth:`build`
    the artists the sliders move (:meth:`animate`, one or more layers) and say in
    :attr:`layers` which layer each slider changes (see the module's docstring).

    Attributes
    ----------
    fig : Figure
        The live figure.
    controls : dict of str to ipywidgets.ValueWidget
        The sliders, by the keyword :meth:`update` receives.
    readout : ipywidgets.HTML
        The numbers printed beside the figure.
    layers : dict of str to int
        Class attribute: for a slider's name, the lowest layer of animated artists its change
        can alter; that layer and those above are redrawn over a cached picture of the ones
        below. A slider not listed (or listed with 0) redraws the whole figure.
        E.g. ``{"q1": 2, "l1": 1}``: ``q1`` moves only layer 2, ``l1`` layers 1 and 2.

    Examples
    --------
    An explorer whose slider moves a line over static axes (layer 1), blitted:

    >>> class Line(Explorer):
    ...     layers = {"slope": 1}
    ...     def __init__(self):
    ...         super().__init__({"slope": widgets.FloatSlider(value=1.0)}, 3, 2)
    ...     def build(self):
    ...         ax = self.fig.subplots()
    ...         (self.line,) = ax.plot([0, 1], [0, 1])
    ...         self.animate(self.line)
    ...     def update(self, slope):
    ...         self.line.set_ydata([0, slope])
    ...         return f"slope {slope:.1f}"
    >>> explorer = Line()
    >>> explorer.set(slope=0.5)
    >>> explorer.readout.value, sorted(explorer.fast_controls)
    ('slope 0.5', ['slope'])
    """

    layers: Mapping[str, int] = {}

    def __init_subclass__(cls, **kwargs) -> None:
        super().__init_subclass__(**kwargs)
        fast = cls.__dict__.get("fast_controls")
        if isinstance(fast, (set, frozenset)):
            # The older spelling (``fast_controls = frozenset({...})``, sliders that only move
            # animated artists), kept working: those sliders change layer 1.
            cls.layers = {**dict.fromkeys(fast, 1), **cls.layers}
            del cls.fast_controls

    def __init__(self, controls: dict[str, widgets.ValueWidget], width: float = 8.0,
                 height: float = 4.0, dpi: float = 80) -> None:
        self.controls = controls
        self.fig = live_figure(width, height, dpi)
        self.readout = widgets.HTML(layout=widgets.Layout(min_width="16em"))
        scale = display_scale()  # make present: larger readouts, as the figure (live_figure)
        if scale != 1:
            self.readout.style.font_size = f"{scale:g}em"
            self.readout.layout.min_width = f"{16 * scale:g}em"
        self._layers: dict[int, list[Artist]] = {}  # the animated artists, by layer
        self._backgrounds: dict[int, object] = {}  # the picture below each layer
        self._full_redraw = False
        self._background_patch: list[Artist] = []
        self._holding = False
        self.build()
        self.fig.canvas.mpl_connect("draw_event", self._on_draw)
        self.readout.value = self.update(**self.values())
        self.fig.canvas.draw()
        for name, control in controls.items():
            control.observe(lambda change, name=name: self._on_change(name), names="value")

    # -- what subclasses write -------------------------------------------------------------
    def build(self) -> None:
        """Create the axes and artists once (subclasses)."""
        raise NotImplementedError

    def update(self, **values) -> str:
        """Move the artists to the slider ``values``; return the readout as HTML (subclasses)."""
        raise NotImplementedError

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

    def request_full_redraw(self) -> None:
        """From :meth:`update`: this change redraws the whole figure, whatever the sliders'
        layers, e.g. because the axis limits (layer 0) had to change."""
        self._full_redraw = True

    def redraw_background(self, *artists: Artist) -> None:
        """From :meth:`update`: draw these static (layer 0) artists again, in this order, into the
        cached picture below the animated layers, which are then all redrawn: cheaper than a
        full redraw when a change alters one panel. They must cover what they change (e.g. a
        rectangle of the figure's colour blanking the panel, then its axes). Nothing is done
        when the change redraws the whole figure anyway."""
        self._background_patch.extend(artists)

    @property
    def fast_controls(self) -> frozenset[str]:
        """The sliders whose changes are blitted (those in a layer above 0), or none right after
        an :meth:`update` that asked for a full redraw (:meth:`request_full_redraw`).

        Read only. An explorer that sets it as a class attribute instead of :attr:`layers` (the
        older spelling) still works: its sliders change layer 1.
        """
        if self._full_redraw:
            return frozenset()
        return frozenset(name for name in self.controls if self.layers.get(name, 0) > 0)

    # -- plumbing ----------------------------------------------------------------------------
    def values(self) -> dict[str, float]:
        """The current slider values, by name."""
        return {name: control.value for name, control in self.controls.items()}

    def set(self, **values: float) -> None:
        """Set several sliders at once, with a single redraw."""
        self._holding = True
        try:
            for name, value in values.items():
                self.controls[name].value = value
        finally:
            self._holding = False
        self.refresh(changed=values.keys())

    def refresh(self, changed: Iterable[str] | None = None) -> None:
        """Recompute, update the artists and draw what the ``changed`` sliders (default: all)
        can have changed: the layers from the lowest of theirs up, or the whole figure."""
        changed = set(self.controls) if changed is None else set(changed)
        self._full_redraw = False
        self._background_patch = []
        self.readout.value = self.update(**self.values())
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
                # 3D collections and patches (mplot3d) are projected by their axes' draw,
                # which a blit skips: project them with the current view first.
                project = getattr(artist, "do_3d_projection", None)
                if project is not None:
                    project()
                self.fig.draw_artist(artist)

    def _on_change(self, name: str) -> None:
        if not self._holding:
            self.refresh(changed=[name])

    def _on_draw(self, event) -> None:
        """After a full draw (layer 0): cache the picture below each layer and draw it."""
        if self.fig.canvas.is_saving():
            return  # savefig (png()) draws animated artists itself; its picture is not cached
        numbers = sorted(self._layers)
        if numbers:
            self._backgrounds[numbers[0]] = self.fig.canvas.copy_from_bbox(self.fig.bbox)
            self._draw_layers(numbers)

    @property
    def widget(self) -> widgets.Widget:
        """Sliders above, the figure and the readout side by side, the readout below the figure
        where the page is too narrow for both (it never covers the figure nor is cut off)."""
        sliders = widgets.HBox(list(self.controls.values()),
                               layout=widgets.Layout(flex_flow="row wrap"))
        self.fig.canvas.layout.flex = "0 0 auto"  # the figure keeps its size
        body = widgets.HBox([self.fig.canvas, self.readout],
                            layout=widgets.Layout(flex_flow="row wrap"))
        return widgets.VBox([sliders, body])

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


def html_table(rows: Iterable[tuple[str, str]]) -> str:
    """A small two-column HTML table for an explorer's readout.

    >>> html_table([("H", "0.79 m²")])
    '<table><tr><td>H</td><td style="text-align:right"><b>0.79 m²</b></td></tr></table>'
    """
    cells = "".join(f'<tr><td>{k}</td><td style="text-align:right"><b>{v}</b></td></tr>'
                    for k, v in rows)
    return f"<table>{cells}</table>"


def degrees_to_radians(*values: float) -> np.ndarray:
    """Slider angles (deg) as an array in rad."""
    return np.radians(np.array(values, dtype=float))
