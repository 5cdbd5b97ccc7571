"""The live figure's canvas: ipympl's canvas widget, with every override of its internals here.

An explorer's figure is drawn by ipympl's canvas widget (created directly, not through pyplot,
so any pyplot backend may be active). Two things of ipympl 0.10 are changed, and only here:

- the frames are encoded by :func:`png_bytes` (unfiltered zlib-1 PNGs, half the time of
  Pillow's encoder for a live frame): :class:`LiveCanvas` re-implements matplotlib's
  ``FigureCanvasWebAggCore.get_diff_image`` on the private state that method keeps
  (``_png_is_old``, ``_force_full``, ``_last_buff``);
- the canvas sends real PNGs from the start (``syncing_data_url = False``): until a browser view
  says "initialized", ipympl 0.10 sends raw RGBA pixels labelled as PNG and stores a base64
  string without its ``data:`` prefix, which a page showed as a broken image.

Those names are private to matplotlib and ipympl; :data:`IPYMPL_TESTED` is the range of ipympl
versions this was written for (pyproject.toml holds the same upper bound), and
``tests/ui/test_canvas.py`` fails on a version that changes them.
"""

from __future__ import annotations

import functools
import struct
import zlib

import numpy as np
from matplotlib.figure import Figure

from .environment import display_scale

#: The ipympl versions whose internals :class:`LiveCanvas` relies on: [0.9.4, 0.11).
IPYMPL_TESTED = ((0, 9, 4), (0, 11))

#: The private attributes of matplotlib's web canvas that :meth:`LiveCanvas.get_diff_image` uses.
PRIVATE_STATE = ("_png_is_old", "_force_full", "_last_buff")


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
def canvas_class() -> type:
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


def live_figure(width: float = 8.0, height: float = 4.0, dpi: float = 80) -> Figure:
    """A matplotlib Figure on an ipympl canvas widget (``fig.canvas``), without pyplot.

    Parameters
    ----------
    width, height : float
        Size in inches.
    dpi : float
        Resolution in dots per inch: pixel cost (draw and transfer) grows with ``dpi**2``.
        It is multiplied by :func:`planar3r.ui.environment.display_scale` (``make present`` draws
        everything larger), so the figure looks the same, only larger on the page.
    """
    from ipympl.backend_nbagg import FigureManager

    fig = Figure(figsize=(width, height), dpi=dpi * display_scale(), layout="constrained")
    canvas = canvas_class()(fig)
    # Real PNGs from the start (see the module's docstring): the view asks for a full picture
    # when it appears, and the explorer's own PNG covers static renderings (GitHub).
    canvas.syncing_data_url = False
    FigureManager(canvas, 0)
    canvas.header_visible = False
    canvas.footer_visible = False
    # The toolbar always shown (home, back, forward, pan, zoom, download: buttons that Tab
    # reaches and Enter operates), in a row: ipympl 0.10 lays it over the figure, where it would
    # hide titles and tick labels; the explorers' style sheet (planar3r.ui.a11y.STYLE) puts it
    # in the page's flow instead, below the figure.
    canvas.toolbar_visible = True
    canvas.toolbar_position = "top"
    canvas.resizable = False
    canvas.capture_scroll = False
    return fig
