"""Live figures and sliders for the notebooks' interactive sections, written once.

An :class:`Explorer` is a figure drawn by ipympl's canvas widget, a row of sliders and an HTML
readout. A subclass builds its artists once (:meth:`Explorer.build`) and, on every slider
change, moves them in place (:meth:`Explorer.update`), returning the readout's text. The figure
is never rebuilt, so nothing flickers and no new figure piles up.

Two redraw paths keep a slider within its time budget:

- artists registered with :meth:`Explorer.animate` (an arm, an ellipse, a marker) are drawn over a
  cached background and blitted when only the sliders in ``fast_controls`` changed;
- any other change redraws the whole figure once (and caches the new background).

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
from collections.abc import Iterable

import ipywidgets as widgets
import numpy as np
from matplotlib.artist import Artist
from matplotlib.figure import Figure


def live_figure(width: float = 8.0, height: float = 4.0, dpi: float = 80) -> Figure:
    """A matplotlib Figure on an ipympl canvas widget (``fig.canvas``), without pyplot.

    Parameters
    ----------
    width, height : float
        Size in inches.
    dpi : float
        Resolution in dots per inch: pixel cost (draw and transfer) grows with ``dpi**2``.
    """
    from ipympl.backend_nbagg import FigureManager

    fig = Figure(figsize=(width, height), dpi=dpi, layout="constrained")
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
    ``super().__init__``, implement :meth:`build` and :meth:`update`, and may name in
    ``fast_controls`` the sliders whose changes only move animated artists.

    Attributes
    ----------
    fig : Figure
        The live figure.
    controls : dict of str to ipywidgets.ValueWidget
        The sliders, by the keyword :meth:`update` receives.
    readout : ipywidgets.HTML
        The numbers printed beside the figure.
    """

    fast_controls: frozenset[str] = frozenset()

    def __init__(self, controls: dict[str, widgets.ValueWidget], width: float = 8.0,
                 height: float = 4.0, dpi: float = 80) -> None:
        self.controls = controls
        self.fig = live_figure(width, height, dpi)
        self.readout = widgets.HTML(layout=widgets.Layout(min_width="16em"))
        self._animated: list[Artist] = []
        self._background = None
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

    # -- plumbing ----------------------------------------------------------------------------
    def animate(self, *artists: Artist) -> None:
        """Register artists that fast slider changes move: drawn over a cached background."""
        for artist in artists:
            artist.set_animated(True)
            self._animated.append(artist)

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
        """Recompute, update the artists and draw: blit if only fast sliders changed."""
        changed = set(self.controls) if changed is None else set(changed)
        self.readout.value = self.update(**self.values())
        canvas = self.fig.canvas
        if changed <= self.fast_controls and self._background is not None:
            canvas.restore_region(self._background)
            for artist in self._animated:
                self.fig.draw_artist(artist)
            canvas.blit(self.fig.bbox)
        else:
            canvas.draw()

    def _on_change(self, name: str) -> None:
        if not self._holding:
            self.refresh(changed=[name])

    def _on_draw(self, event) -> None:
        if self.fig.canvas.is_saving():
            return  # savefig (png()) draws animated artists itself; its picture is not cached
        self._background = self.fig.canvas.copy_from_bbox(self.fig.bbox)
        for artist in self._animated:
            self.fig.draw_artist(artist)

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
