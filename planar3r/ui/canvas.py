"""The live figure's canvas: ipympl's canvas widget, with every override of its internals here.

An explorer's figure is drawn by ipympl's canvas widget (created directly, not through pyplot,
so any pyplot backend may be active). Three things of ipympl 0.10 are changed, and only here:

- **The frames.** :class:`LiveCanvas` re-implements matplotlib's
  ``FigureCanvasWebAggCore.get_diff_image`` on the private state that method keeps
  (``_png_is_old``, ``_force_full``, ``_last_buff``). A full frame (the first, after a resize or
  a page's "refresh", or one with transparency) is every pixel (:func:`png_bytes`); any other
  is a **diff frame** (:func:`diff_png`): only the pixels that changed, the others transparent
  (ipympl's protocol: the page draws a diff frame over the picture it holds, at its top left
  corner), cut at the last changed column and row, its runs of unchanged pixels written as
  ready-made deflate blocks instead of being compressed again. A step that moves an arm sends
  a few kilobytes, encoded in a millisecond, where the whole canvas took 7 to 20 ms; the page
  has that much less to decode and draw.
- **Real PNGs from the start** (``syncing_data_url = False``): until a browser view says
  "initialized", ipympl 0.10 sends raw RGBA pixels labelled as PNG and stores a base64 string
  without its ``data:`` prefix, which a page showed as a broken image.
- **No snapshot per frame in the page** (:data:`FRAME_SCRIPT`, which the explorer's page helper
  installs, :func:`planar3r.ui.a11y.page_helper`): ipympl 0.10's page encodes its whole canvas
  as a PNG data URL (``toDataURL``) on every frame it receives, for a widget state it never
  sends (its ``sync`` drops it) -- 5 to 30 ms of the page's main thread per frame, before the
  frame is even decoded. The script answers that one call with an empty URL.

Each frame's cost is kept in :data:`FRAMES` (what the change computed, drew, encoded and sent,
when), which the benchmark's profile reads from a running kernel (:func:`frames_json`).

Those names are private to matplotlib and ipympl; :data:`IPYMPL_TESTED` is the range of ipympl
versions this was written for (pyproject.toml holds the same upper bound), and
``tests/test_canvas.py`` fails on a version that changes them.
"""

from __future__ import annotations

import collections
import functools
import json
import struct
import time
import zlib
from dataclasses import asdict, dataclass

import numpy as np
from matplotlib.figure import Figure

from .environment import display_scale

#: The ipympl versions whose internals :class:`LiveCanvas` relies on: [0.9.4, 0.11).
IPYMPL_TESTED = ((0, 9, 4), (0, 11))

#: The private attributes of matplotlib's web canvas that :meth:`LiveCanvas.get_diff_image` uses.
PRIVATE_STATE = ("_png_is_old", "_force_full", "_last_buff")

#: A run of unchanged pixels at least this long (bytes of the PNG's rows) is written as
#: ready-made deflate blocks of zeros (:func:`_zeros`); a shorter one is left to zlib.
ZERO_RUN = 32768
#: The largest block of zeros deflated once and kept (bytes); longer runs repeat it.
_ZERO_BLOCK = 1 << 20
#: Adler-32's modulus (RFC 1950).
_ADLER = 65521


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I",
                                                                    zlib.crc32(kind + data))


def _png(width: int, height: int, stream: bytes) -> bytes:
    """An 8-bit RGBA PNG of ``width`` x ``height`` pixels whose zlib ``stream`` holds its rows."""
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(b"IDAT", stream)
            + _chunk(b"IEND", b""))


def png_bytes(pixels: np.ndarray, level: int = 1) -> bytes:
    """RGBA pixels, shape (height, width, 4) of uint8, as a PNG file's bytes.

    Every row is stored unfiltered and compressed by zlib at ``level``. Pillow (which ipympl
    uses) tries a filter per row, which costs three to four times the rest for a live frame and
    barely shrinks it: a figure is mostly flat colour.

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
    return _png(width, height, zlib.compress(rows.tobytes(), level))


@functools.lru_cache(maxsize=256)
def _zero_block(n: int) -> bytes:
    """``n`` zero bytes as raw deflate blocks ending in a full flush: a point from which the
    stream goes on without reference to what came before, so that blocks made apart can follow
    one another in one zlib stream."""
    compressor = zlib.compressobj(1, zlib.DEFLATED, -15)
    return compressor.compress(bytes(n)) + compressor.flush(zlib.Z_FULL_FLUSH)


def _zeros(n: int) -> list[bytes]:
    """``n`` zero bytes as deflate blocks (:func:`_zero_block`), from a few kept ones."""
    whole, rest = divmod(n, _ZERO_BLOCK)
    return [_zero_block(_ZERO_BLOCK)] * whole + ([_zero_block(rest)] if rest else [])


def diff_png(pixels: np.ndarray, changed: np.ndarray) -> bytes:
    """The diff frame of ipympl's protocol: the pixels of ``pixels`` (shape (height, width), RGBA
    packed in uint32) where ``changed`` (bool, same shape) is True, every other pixel 0
    (transparent: unchanged), as a PNG cut at the last changed column and the last changed row
    (the page draws it at the canvas's top left corner). Nothing changed: one transparent pixel.

    The zlib stream is made of pieces: the runs of unchanged pixels of at least
    :data:`ZERO_RUN` bytes as deflate blocks of zeros kept from frame to frame, the rest
    compressed by zlib (level 1), each piece ending in a full flush; the Adler-32 checksum is
    carried over the zeros in closed form (a zero byte leaves its sum A as it is and adds A to
    its sum B).

    >>> import io
    >>> from PIL import Image
    >>> pixels = np.full((40, 60), 0xFF00FF00, dtype=np.uint32)  # opaque green
    >>> changed = np.zeros((40, 60), dtype=bool)
    >>> changed[30, 10:20] = True
    >>> image = Image.open(io.BytesIO(diff_png(pixels, changed)))
    >>> image.size, np.asarray(image)[30, 10].tolist(), np.asarray(image)[29, 10].tolist()
    ((20, 31), [0, 255, 0, 255], [0, 0, 0, 0])
    """
    rows = np.flatnonzero(changed.any(axis=1))
    if not len(rows):
        return png_bytes(np.zeros((1, 1, 4), dtype=np.uint8))
    top, height = int(rows[0]), int(rows[-1]) + 1
    columns = np.flatnonzero(changed[top:height].any(axis=0))
    left, width = int(columns[0]), int(columns[-1]) + 1
    line = 1 + 4 * width  # bytes per row: the filter byte (0: none), then RGBA
    mask = changed[top:height, left:width]
    # the rows top..height-1 as the PNG holds them, unchanged pixels 0
    block = np.zeros((height - top, line), dtype=np.uint8)
    block[:, 1 + 4 * left:] = np.where(mask, pixels[top:height, left:width], 0).view(
        np.uint8).reshape(height - top, -1)
    data = memoryview(block.reshape(-1))
    # the runs of changed pixels, as byte ranges of the image (each row padded with False on
    # both ends, so that the edges alternate: a run's start, its end)
    padded = np.zeros((height - top, width - left + 2), dtype=bool)
    padded[:, 1:-1] = mask
    edges = np.flatnonzero(padded.reshape(-1)[1:] != padded.reshape(-1)[:-1])
    row, column = np.divmod(edges + 1, width - left + 2)
    offsets = (row + top) * line + 1 + 4 * (column - 1 + left)
    starts, ends = offsets[0::2], offsets[1::2]
    # runs closer than ZERO_RUN bytes are compressed together
    split = np.flatnonzero(starts[1:] - ends[:-1] >= ZERO_RUN) + 1
    begins, finishes = starts[np.r_[0, split]], ends[np.r_[split, len(starts)] - 1]
    compressor = zlib.compressobj(1, zlib.DEFLATED, -15)
    pieces, position, a, b = [b"\x78\x01"], 0, 1, 0  # zlib header: deflate, fastest
    base = top * line
    for begin, end in zip(begins.tolist(), finishes.tolist(), strict=True):
        zeros = begin - position
        pieces += _zeros(zeros)
        b = (b + zeros * a) % _ADLER
        piece = data[begin - base:end - base]
        pieces.append(compressor.compress(piece) + compressor.flush(zlib.Z_FULL_FLUSH))
        adler = zlib.adler32(piece, (b << 16) | a)
        a, b = adler & 0xFFFF, adler >> 16
        position = end
    zeros = height * line - position
    pieces += _zeros(zeros)
    b = (b + zeros * a) % _ADLER
    pieces.append(compressor.flush())  # the last block, empty
    pieces.append(struct.pack(">I", (b << 16) | a))
    return _png(width, height, b"".join(pieces))


@dataclass(frozen=True)
class FrameCost:
    """What one frame of a live figure cost, from the change that made it to the comm.

    Times are ``time.time()`` (s) for ``start`` (the change began: a slider's callback) and
    ``sent`` (the frame handed to the widget's comm), ms for the parts: ``compute`` (the
    explorer's :meth:`~planar3r.ui.live.Explorer.update`), ``draw`` (Agg), ``encode``
    (:meth:`LiveCanvas.get_diff_image`) and ``send`` (ipympl's ``send_binary``). ``size`` is the
    PNG's (width, height) in px, ``nbytes`` its length, ``mode`` ``"full"`` or ``"diff"``."""

    start: float
    compute: float
    draw: float
    encode: float
    send: float
    sent: float
    size: tuple[int, int]
    nbytes: int
    mode: str


#: The cost of the last frames of every live figure of this process, newest last.
FRAMES: collections.deque[FrameCost] = collections.deque(maxlen=1024)


def frames_json(since: float = 0.0) -> str:
    """:data:`FRAMES` sent after ``since`` (``time.time()``, s) as JSON: what the benchmark asks a
    running kernel for."""
    return json.dumps([asdict(f) for f in FRAMES if f.sent > since])


@functools.cache
def canvas_class() -> type:
    """ipympl's canvas widget, sending diff frames cut to what changed (:func:`diff_png`) and
    keeping their costs (:data:`FRAMES`)."""
    from ipympl.backend_nbagg import Canvas

    class LiveCanvas(Canvas):
        #: Set by an explorer as a change starts: (its ``time.time()``, perf counter, compute ms).
        change: tuple[float, float, float] | None = None
        _encoded: tuple[float, float, tuple[int, int], int, str] | None = None

        def get_diff_image(self):
            # matplotlib's FigureCanvasWebAggCore.get_diff_image, for the frames of diff_png: a
            # full frame at first, after a resize or with transparency; else what changed.
            if not self._png_is_old:
                return None
            began = time.perf_counter()
            pixels = np.asarray(self.get_renderer().buffer_rgba())
            buff = pixels.view(np.uint32).squeeze(2)
            full = self._force_full or buff.shape != self._last_buff.shape
            if not full:
                changed = buff != self._last_buff
                # a diff frame draws over the old picture: every changed pixel must be opaque
                full = bool((pixels[..., 3][changed] != 255).any())
            if full:
                self.set_image_mode("full")
                png = png_bytes(pixels)
                self._last_buff = buff.copy()
                size = buff.shape[::-1]
            else:
                self.set_image_mode("diff")
                png = diff_png(buff, changed)
                np.copyto(self._last_buff, buff, where=changed)
                size = struct.unpack(">II", png[16:24])
            self._force_full = False
            self._png_is_old = False
            self._encoded = (began, time.perf_counter(), tuple(size), len(png),
                             "full" if full else "diff")
            return png

        def send_binary(self, data):
            began = time.perf_counter()
            try:
                return super().send_binary(data)
            finally:
                self._keep_cost(began)

        def _keep_cost(self, send_began: float) -> None:
            now = time.perf_counter()
            if self._encoded is None:
                return
            encode_began, encoded, size, nbytes, mode = self._encoded
            self._encoded = None
            if self.change is not None:
                start, counter, compute = self.change
                draw = 1e3 * (encode_began - counter)
            else:  # a frame a page asked for, not a change
                start, compute, draw = time.time() - (now - encode_began), 0.0, 0.0
            FRAMES.append(FrameCost(start, compute, draw, 1e3 * (encoded - encode_began),
                                    1e3 * (now - send_began), time.time(), size, nbytes, mode))

    return LiveCanvas


#: Run once in a page by the explorer's page helper (:func:`planar3r.ui.a11y.page_helper`):
#: answers the ``toDataURL()`` that ipympl 0.10's ``handle_binary`` makes of its offscreen canvas
#: for every frame it receives (``this.set("_data_url", this.offscreen_canvas.toDataURL())``,
#: a model attribute its ``sync`` never sends) with an empty data URL. That call comes right
#: after the frame's blob URL is made (``URL.createObjectURL`` of an ``image/png`` blob), in the
#: same task, on a canvas outside the document; any other call is the browser's own.
FRAME_SCRIPT = r"""
(function () {
  if (window.__planar3rFrames) return;
  window.__planar3rFrames = true;
  var frameArrived = false;
  var createObjectURL = URL.createObjectURL;
  URL.createObjectURL = function (blob) {
    if (blob && blob.type === 'image/png') {
      frameArrived = true;
      Promise.resolve().then(function () { frameArrived = false; });
    }
    return createObjectURL.apply(this, arguments);
  };
  var toDataURL = HTMLCanvasElement.prototype.toDataURL;
  HTMLCanvasElement.prototype.toDataURL = function () {
    if (frameArrived && arguments.length === 0 && !this.isConnected) {
      frameArrived = false;
      return 'data:,';
    }
    return toDataURL.apply(this, arguments);
  };
})();
"""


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
