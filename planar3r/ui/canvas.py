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
- **In the page** (:data:`FRAME_SCRIPT`, which the explorer's page helper installs,
  :func:`planar3r.ui.a11y.page_helper`): no snapshot per frame -- ipympl 0.10's page encodes
  its whole canvas as a PNG data URL (``toDataURL``) on every frame it receives, for a widget
  state it never sends (its ``sync`` drops it), 5 to 30 ms of the page's main thread per frame;
  the script answers that one call with an empty URL -- and the frames decoded by the page's
  own inflate, in order, instead of each loaded from a blob URL as an image.

Each frame's cost is kept in :data:`FRAMES` (what the change computed, drew, encoded and sent,
when), which the benchmark's profile reads from a running kernel (:func:`frames_json`).
- **The toolbar, built without a warning** (:func:`toolbar_class`): ipympl's ``Toolbar`` is a
  traitlets widget and a matplotlib toolbar at once, and traitlets' ``__init__`` passes on to
  the toolbar's, which needs the canvas: a ``DeprecationWarning`` from traitlets on every
  figure. Its subclass here ends traitlets' chain of ``__init__`` calls before the toolbar's,
  which ipympl's ``Toolbar.__init__`` then calls itself, with the canvas.

A figure's size is checked before anything is drawn (:func:`check_figure_size`): positive
inches and dots per inch, and at most :data:`MAX_PIXELS` pixels, refused before any memory is
taken.

Those names are private to matplotlib and ipympl; :data:`IPYMPL_TESTED` is the range of ipympl
versions this was written for (pyproject.toml holds the same upper bound), and
``tests/ui/test_canvas.py`` fails on a version that changes them.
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

#: The most pixels a live figure may have (at its display scale): 4 times a 4K screen's. A frame
#: is 4 bytes a pixel, kept twice (the picture and the last frame sent) besides the cached
#: layers: a larger figure would take gigabytes before showing anything.
MAX_PIXELS = 4 * 3840 * 2160


def check_figure_size(width: float, height: float, dpi: float) -> tuple[float, float, float]:
    """``(width, height, dpi)`` of a live figure as floats, or a ``ValueError`` naming the one
    that is not a positive finite number, or saying that the figure would have more than
    :data:`MAX_PIXELS` pixels (at :func:`planar3r.ui.environment.display_scale`).

    >>> check_figure_size(8, 4, 121)
    (8.0, 4.0, 121.0)
    >>> try:
    ...     check_figure_size(8, 4, 1e5)
    ... except ValueError as error:
    ...     print(str(error).split(":")[0])
    dpi = 100000 makes a figure of 8 x 4 in 320,000,000,000 pixels
    """
    checked = []
    for name, value, unit in (("width", width, "in"), ("height", height, "in"),
                              ("dpi", dpi, "dots per inch")):
        try:
            x = float(value)
        except (TypeError, ValueError):
            x = float("nan")
        if not (np.isfinite(x) and x > 0):
            raise ValueError(f"{name} must be a positive finite number of {unit}, got {value!r}")
        checked.append(x)
    width, height, dpi = checked
    scaled = dpi * display_scale()
    pixels = width * scaled * height * scaled
    if pixels > MAX_PIXELS:
        which = "dpi" if dpi > 1000 else "width" if width >= height else "height"
        given = {"dpi": dpi, "width": width, "height": height}[which]
        raise ValueError(f"{which} = {given:g} makes a figure of {width:g} x {height:g} in "
                         f"{pixels:,.0f} pixels: at most {MAX_PIXELS:,} (width x height x dpi² "
                         "<= MAX_PIXELS)")
    return width, height, dpi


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


#: A private, ancillary PNG chunk that marks the frames this module encodes (every row
#: unfiltered): :data:`FRAME_SCRIPT` decodes those itself; a PNG reader skips it.
FRAME_CHUNK = b"plFr"


def _png(width: int, height: int, stream: bytes) -> bytes:
    """An 8-bit RGBA PNG of ``width`` x ``height`` pixels whose zlib ``stream`` holds its rows
    (unfiltered), marked as this module's (:data:`FRAME_CHUNK`)."""
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(FRAME_CHUNK, b"")
            + _chunk(b"IDAT", stream) + _chunk(b"IEND", b""))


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
    compressor = zlib.compressobj(1, zlib.DEFLATED, -15, 8, zlib.Z_FIXED)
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
    data = block.reshape(-1).data  # a memoryview of its bytes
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
    compressor = zlib.compressobj(1, zlib.DEFLATED, -15, 8, zlib.Z_FIXED)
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


#: How many bytes of rendered texts a live figure's renderer keeps (:func:`renderer_class`).
TEXT_CACHE_BYTES = 2 << 20


def release_memory() -> None:
    """Give the memory a figure's construction left behind back to the system: Python's cyclic
    garbage collected, then the C library's free memory returned (glibc's ``malloc_trim``;
    elsewhere nothing). A kernel keeps only what its explorer uses: a few MB less per seat."""
    import ctypes
    import gc
    import sys

    gc.collect()
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL("libc.so.6").malloc_trim(0)
        except (OSError, AttributeError):  # not glibc (musl): nothing to trim
            pass


@functools.cache
def renderer_class() -> type:
    """Matplotlib's Agg renderer, keeping the pictures of the texts it drew.

    Agg draws a text glyph by glyph, rasterising each with FreeType every time: most of what a
    live frame costs (a title of 30 characters, 2 to 6 ms at ``SCALE=1.5``, against well under
    a millisecond for a line). This renderer draws a text once into a small transparent picture
    of its own, keeps the picture (up to :data:`TEXT_CACHE_BYTES`, least recently used first
    out), and composites it over the figure -- every later draw of the same text (the same
    characters, font, colour, angle and sub-pixel position) is one image blend. (A clipped text,
    and TeX, are drawn as Agg draws them.) Everything goes
    through the renderer's public methods (``draw_text`` of a plain Agg renderer, ``draw_image``),
    and every draw of a text, the first too, is the composite: the same pixels every time.

    >>> from matplotlib.figure import Figure
    >>> from matplotlib.backends.backend_agg import FigureCanvasAgg
    >>> fig = Figure(figsize=(2, 1), dpi=50)
    >>> _ = fig.text(0.1, 0.5, "H = 0.79")
    >>> renderer = renderer_class()(100, 50, 50)
    >>> fig.draw(renderer)
    >>> len(renderer.texts)
    1
    """
    import math
    from collections import OrderedDict

    from matplotlib.backends.backend_agg import RendererAgg

    class TextPictureRenderer(RendererAgg):
        def __init__(self, width: float, height: float, dpi: float) -> None:
            super().__init__(width, height, dpi)
            #: The pictures of the texts drawn: key -> (RGBA array, bottom row first; left, top
            #: from the anchor's pixel, y downwards) or None.
            self.texts: OrderedDict = OrderedDict()
            self._bytes = 0

        def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
            clipped = gc.get_clip_rectangle() is not None or gc.get_clip_path()[0] is not None
            if (ismath == "TeX" or clipped  # a clipped text's edge: as Agg clips a text
                    or not (math.isfinite(x) and math.isfinite(y))):
                return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)
            ix, iy = math.floor(x), math.floor(y)  # y downwards, as Agg's draw_text takes it
            fx, fy = round(64 * (x - ix)) / 64, round(64 * (y - iy)) / 64
            features = (getattr(mtext, "get_fontfeatures", lambda: None)(),
                        getattr(mtext, "get_language", lambda: None)())
            key = (s, ismath, angle, fx, fy, features, tuple(gc.get_rgb()), gc.get_alpha(),
                   gc.get_antialiased(), prop.get_family()[0] if prop.get_family() else None,
                   prop.get_style(), prop.get_variant(), prop.get_weight(), prop.get_stretch(),
                   prop.get_size_in_points(), prop.get_file(), prop.get_math_fontfamily())
            if key in self.texts:
                self.texts.move_to_end(key)
                picture = self.texts[key]
            else:
                picture = self._picture(gc, fx, fy, s, prop, angle, ismath, mtext)
                if picture is False:  # did not fit its own picture: drawn as Agg draws it
                    return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath,
                                             mtext=mtext)
                self._keep(key, picture)
            if picture is None:
                return None
            pixels, left, top = picture
            image_gc = self.new_gc()
            image_gc.copy_properties(gc)  # the clip box and path
            image_gc.set_alpha(1.0)  # the text's alpha is in its picture
            self.draw_image(image_gc, ix + left, self.height - (iy + top) - pixels.shape[0],
                            pixels)
            image_gc.restore()
            return None

        def _picture(self, gc, fx, fy, s, prop, angle, ismath, mtext):
            """The text drawn alone by Agg on a transparent picture, cut to its pixels: (RGBA,
            left, top) from the text's anchor's whole pixel; None if it draws nothing, False
            if it ran out of its picture."""
            width, height, descent = self.get_text_width_height_descent(s, prop, ismath)
            margin = math.ceil(prop.get_size_in_points() * self.dpi / 72) + 2
            if angle == 0:
                size = (math.ceil(width) + 2 * margin, math.ceil(height) + 2 * margin)
                anchor = (margin, margin + math.ceil(height - descent))
            else:  # any way round its anchor
                reach = math.ceil(math.hypot(width, height)) + margin
                size, anchor = (2 * reach, 2 * reach), (reach, reach)
            picture = RendererAgg(size[0], size[1], self.dpi)
            text_gc = picture.new_gc()
            text_gc.copy_properties(gc)
            text_gc.set_clip_rectangle(None)
            text_gc.set_clip_path(None)
            RendererAgg.draw_text(picture, text_gc, anchor[0] + fx, anchor[1] + fy, s, prop,
                                  angle, ismath=ismath, mtext=mtext)
            text_gc.restore()
            alpha = np.asarray(picture.buffer_rgba())[..., 3]
            rows, columns = np.flatnonzero(alpha.any(axis=1)), np.flatnonzero(alpha.any(axis=0))
            if not len(rows):
                return None
            if (rows[0] == 0 or columns[0] == 0 or rows[-1] == size[1] - 1
                    or columns[-1] == size[0] - 1):
                return False
            # bottom row first, as draw_image takes a picture
            pixels = np.ascontiguousarray(np.asarray(picture.buffer_rgba())[
                rows[-1]:(rows[0] - 1 if rows[0] else None):-1, columns[0]:columns[-1] + 1])
            return pixels, int(columns[0]) - anchor[0], int(rows[0]) - anchor[1]

        def _keep(self, key, picture) -> None:
            self.texts[key] = picture
            self._bytes += 0 if picture is None else picture[0].nbytes
            while self._bytes > TEXT_CACHE_BYTES and len(self.texts) > 1:
                _, old = self.texts.popitem(last=False)
                self._bytes -= 0 if old is None else old[0].nbytes

    return TextPictureRenderer


@functools.cache
def canvas_class() -> type:
    """ipympl's canvas widget, sending diff frames cut to what changed (:func:`diff_png`) and
    keeping their costs (:data:`FRAMES`)."""
    from ipympl.backend_nbagg import Canvas

    class LiveCanvas(Canvas):
        def get_renderer(self):
            # FigureCanvasAgg.get_renderer, with the renderer that keeps its texts' pictures
            width, height = self.get_width_height(physical=True)
            key = width, height, self.figure.dpi
            if self._lastKey != key:
                self.renderer = renderer_class()(width, height, self.figure.dpi)
                self._lastKey = key
            return self.renderer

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


@functools.cache
def toolbar_class() -> type:
    """ipympl's toolbar widget, built without traitlets' ``DeprecationWarning`` (see the
    module's docstring)."""
    from ipympl.backend_nbagg import Toolbar
    from matplotlib.backends.backend_webagg_core import NavigationToolbar2WebAgg

    class EndOfTraits:
        """Ends traitlets' chain of ``__init__`` calls: the toolbar's comes after, called by
        ``Toolbar.__init__`` with the canvas."""

        def __init__(self, *args, **kwargs) -> None:
            pass

    return type("LiveToolbar", (Toolbar, EndOfTraits, NavigationToolbar2WebAgg),
                {"__module__": __name__, "__doc__": "ipympl's Toolbar, quiet."})


@functools.cache
def manager_class() -> type:
    """ipympl's figure manager, with the toolbar of :func:`toolbar_class`."""
    from ipympl.backend_nbagg import FigureManager
    from matplotlib.backends.backend_webagg_core import FigureManagerWebAgg

    class LiveManager(FigureManager):
        def __init__(self, canvas, num) -> None:
            # ipympl's FigureManager.__init__, with the quiet toolbar
            FigureManagerWebAgg.__init__(self, canvas, num)
            self.web_sockets = [self.canvas]
            self.toolbar = toolbar_class()(self.canvas)

    return LiveManager


#: Run once in a page by the explorer's page helper (:func:`planar3r.ui.a11y.page_helper`):
#:
#: - answers the ``toDataURL()`` that ipympl 0.10's ``handle_binary`` makes of its offscreen
#:   canvas for every frame it receives (``this.set("_data_url", ...)``, a model attribute its
#:   ``sync`` never sends) with an empty data URL. That call comes right after the frame's blob
#:   URL is made (``URL.createObjectURL`` of an ``image/png`` blob), in the same task, on a
#:   canvas outside the document; any other call is the browser's own.
#: - decodes the frames this module encodes (:data:`FRAME_CHUNK`) itself, at once, as they
#:   arrive: Chromium loads an image from a blob URL in a later task, 10 to 40 ms after its
#:   ``src`` is set (more on a busy machine), before it even decodes it. ipympl makes a blob of
#:   the frame's bytes (the script keeps those bytes: ``Blob`` is subclassed), sets its image's
#:   ``src`` to the blob's URL and draws the image from the image's ``onload``; for a frame of
#:   this module the script inflates it (a small inflate of its own: the frames' zlib streams,
#:   unfiltered rows) onto a canvas, keeps the URL (``src`` reads it back), calls that handler
#:   right after the message (a microtask), and ``drawImage`` draws the canvas in the image's
#:   stead. Frames are drawn in the order they came, every one. Any other PNG, and any frame
#:   it cannot decode, is loaded as the browser would (``window.__planar3rFrames`` counts both;
#:   its ``decode`` is the decoder, for the tests).
FRAME_SCRIPT = r"""
(function () {
  if (window.__planar3rFrames) return;
  var counts = window.__planar3rFrames = {decoded: 0, loaded: 0, decode: null};
  // window.URL: in an inline event handler (where the page helper runs this) a bare URL is
  // document.URL, the page's address
  var urls = window.URL, frameArrived = false, frames = new Map(), bytesOf = new WeakMap();
  var NativeBlob = window.Blob;
  function Blob(parts, options) {  // a Blob, its bytes kept when it is one PNG's
    var blob = new NativeBlob(parts, options);
    if (options && options.type === 'image/png' && parts && parts.length === 1
        && parts[0] instanceof Uint8Array) bytesOf.set(blob, parts[0]);
    return blob;
  }
  Blob.prototype = NativeBlob.prototype;
  window.Blob = Blob;
  var createObjectURL = urls.createObjectURL, revokeObjectURL = urls.revokeObjectURL;
  urls.createObjectURL = function (blob) {
    var url = createObjectURL.apply(urls, arguments);
    if (blob && blob.type === 'image/png') {
      frameArrived = true;
      Promise.resolve().then(function () { frameArrived = false; });
      if (bytesOf.has(blob)) frames.set(url, bytesOf.get(blob));
    }
    return url;
  };
  urls.revokeObjectURL = function (url) {
    frames.delete(url);
    return revokeObjectURL.apply(urls, arguments);
  };
  var toDataURL = HTMLCanvasElement.prototype.toDataURL;
  HTMLCanvasElement.prototype.toDataURL = function () {
    if (frameArrived && arguments.length === 0 && !this.isConnected) {
      frameArrived = false;
      return 'data:,';
    }
    return toDataURL.apply(this, arguments);
  };

  // -- inflate (RFC 1950/1951): the zlib stream of a frame into out (its size known) ------
  var LBASE = [3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67,
               83, 99, 115, 131, 163, 195, 227, 258];
  var LEXTRA = [0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5,
                5, 5, 0];
  var DBASE = [1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769,
               1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577];
  var DEXTRA = [0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11,
                11, 12, 12, 13, 13];
  var ORDER = [16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15];
  // a lookup table of canonical Huffman codes: entry (length << 16) | symbol, indexed by the
  // next `bits` bits of the stream (codes come first bit first: indexed bit-reversed)
  function table(lengths) {
    var max = 0, i, len;
    for (i = 0; i < lengths.length; i++) if (lengths[i] > max) max = lengths[i];
    var count = new Int32Array(16), next = new Int32Array(16), code = 0;
    for (i = 0; i < lengths.length; i++) count[lengths[i]]++;
    count[0] = 0;
    for (len = 1; len <= 15; len++) { code = (code + count[len - 1]) << 1; next[len] = code; }
    var size = 1 << max, entries = new Int32Array(size);
    for (i = 0; i < lengths.length; i++) {
      len = lengths[i];
      if (!len) continue;
      var c = next[len]++, r = 0;
      for (var k = 0; k < len; k++) { r = (r << 1) | (c & 1); c >>= 1; }
      for (var j = r; j < size; j += 1 << len) entries[j] = (len << 16) | i;
    }
    return {entries: entries, bits: max, mask: size - 1};
  }
  var fixedLengths = new Uint8Array(288), fixedDistances = new Uint8Array(30);
  for (var f = 0; f < 288; f++) fixedLengths[f] = f < 144 ? 8 : f < 256 ? 9 : f < 280 ? 7 : 8;
  fixedDistances.fill(5);
  var FIXED = [table(fixedLengths), table(fixedDistances)];
  function inflate(data, out) {
    if ((data[0] & 15) !== 8 || ((data[0] << 8) | data[1]) % 31) throw new Error('zlib');
    // out starts zero-filled: a copy from past the last byte written non-zero (nz) copies
    // zeros, and is skipped (a diff frame is mostly runs of zeros)
    var pos = 2, buf = 0, cnt = 0, op = 0, last = 0, n = data.length, nz = -1;
    function need(k) {
      while (cnt < k) { buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8; }
    }
    function take(k) { need(k); var v = buf & ((1 << k) - 1); buf >>>= k; cnt -= k; return v; }
    function symbol(t) {
      need(t.bits);
      var e = t.entries[buf & t.mask], len = e >>> 16;
      if (!len) throw new Error('code');
      buf >>>= len; cnt -= len;
      return e & 0xffff;
    }
    while (!last) {
      last = take(1);
      var type = take(2);
      if (type === 0) {  // stored: from the next byte boundary (bytes read ahead given back)
        pos -= cnt >> 3; buf = 0; cnt = 0;
        var length = data[pos] | (data[pos + 1] << 8);
        pos += 4;
        out.set(data.subarray(pos, pos + length), op);
        pos += length; op += length;
        if (length) nz = op - 1;
        continue;
      }
      var lit, dist;
      if (type === 1) { lit = FIXED[0]; dist = FIXED[1]; }
      else if (type === 2) {
        var hlit = take(5) + 257, hdist = take(5) + 1, hclen = take(4) + 4;
        var codeLengths = new Uint8Array(19);
        for (var i = 0; i < hclen; i++) codeLengths[ORDER[i]] = take(3);
        var ct = table(codeLengths), lengths = new Uint8Array(hlit + hdist), k = 0;
        while (k < hlit + hdist) {
          var sym = symbol(ct);
          if (sym < 16) lengths[k++] = sym;
          else {
            var repeat, value = 0;
            if (sym === 16) { value = lengths[k - 1]; repeat = 3 + take(2); }
            else if (sym === 17) repeat = 3 + take(3);
            else repeat = 11 + take(7);
            while (repeat--) lengths[k++] = value;
          }
        }
        lit = table(lengths.subarray(0, hlit));
        dist = table(lengths.subarray(hlit));
      } else throw new Error('block');
      for (;;) {
        var s = symbol(lit);
        if (s < 256) { if (s) nz = op; out[op++] = s; continue; }
        if (s === 256) break;
        s -= 257;
        var len = LBASE[s] + take(LEXTRA[s]);
        var d = symbol(dist), back = DBASE[d] + take(DEXTRA[d]);
        if (back > op || op + len > out.length) throw new Error('distance');
        var from = op - back;
        if (from > nz) { op += len; continue; }  // zeros, there already
        if (back === 1) {
          out.fill(out[from], op, op + len);
        } else if (back >= len && len > 32) {
          out.copyWithin(op, from, from + len);
        } else {
          for (var m = 0; m < len; m++) out[op + m] = out[from + m];
        }
        op += len;
        nz = op - 1;
      }
    }
    return op;
  }
  // a frame of planar3r.ui.canvas (8-bit RGBA, its chunk, unfiltered rows): its ImageData;
  // null if it is not one
  function decode(bytes) {
    var view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    var pos = 8, width = 0, height = 0, ours = false, idat = [], total = 0;
    while (pos + 12 <= bytes.length) {
      var length = view.getUint32(pos);
      var type = String.fromCharCode(bytes[pos + 4], bytes[pos + 5], bytes[pos + 6],
                                     bytes[pos + 7]);
      if (type === 'IHDR') {
        width = view.getUint32(pos + 8); height = view.getUint32(pos + 12);
        if (bytes[pos + 16] !== 8 || bytes[pos + 17] !== 6 || bytes[pos + 20] !== 0)
          return null;
      } else if (type === 'plFr') {
        ours = true;
      } else if (type === 'IDAT') {
        idat.push(bytes.subarray(pos + 8, pos + 8 + length)); total += length;
      } else if (type === 'IEND') {
        break;
      }
      pos += 12 + length;
    }
    if (!ours || !width || !height) return null;
    var stream = idat.length === 1 ? idat[0] : new Uint8Array(total);
    if (idat.length !== 1) {
      for (var i = 0, at = 0; i < idat.length; at += idat[i].length, i++) stream.set(idat[i], at);
    }
    var line = 1 + 4 * width, rows = new Uint8Array(line * height);
    if (inflate(stream, rows) !== rows.length) return null;
    var pixels = new Uint8ClampedArray(4 * width * height);
    var bytes8 = new Uint8Array(pixels.buffer);  // the same type as rows: a plain copy
    for (var y = 0; y < height; y++) {
      if (rows[y * line] !== 0) return null;  // a filtered row: not ours
      bytes8.set(rows.subarray(y * line + 1, (y + 1) * line), 4 * width * y);
    }
    return new ImageData(pixels, width, height);
  }
  counts.decode = decode;

  var source = Object.getOwnPropertyDescriptor(HTMLImageElement.prototype, 'src');
  var shown = new WeakMap(), drawn = new WeakMap();
  Object.defineProperty(HTMLImageElement.prototype, 'src', {
    configurable: true,
    get: function () { return shown.has(this) ? shown.get(this) : source.get.call(this); },
    set: function (url) {
      var bytes = frames.get(url), image = this, frame = null;
      if (bytes) { try { frame = decode(bytes); } catch (error) { frame = null; } }
      if (!frame) {  // as the browser loads it
        if (bytes) counts.loaded += 1;
        shown.delete(image); drawn.delete(image);
        return source.set.call(image, url);
      }
      var canvas = drawn.get(image) || document.createElement('canvas');
      if (canvas.width !== frame.width || canvas.height !== frame.height) {
        canvas.width = frame.width; canvas.height = frame.height;
      }
      canvas.getContext('2d').putImageData(frame, 0, 0);
      drawn.set(image, canvas); shown.set(image, url);
      counts.decoded += 1;
      queueMicrotask(function () {  // as the load event would, once the message is handled
        if (drawn.get(image) === canvas && typeof image.onload === 'function')
          image.onload(new Event('load'));
      });
    },
  });
  var drawImage = CanvasRenderingContext2D.prototype.drawImage;
  CanvasRenderingContext2D.prototype.drawImage = function (image) {
    var canvas = drawn.get(image);
    if (canvas === undefined) return drawImage.apply(this, arguments);
    var args = Array.prototype.slice.call(arguments);
    args[0] = canvas;
    return drawImage.apply(this, args);
  };
})();
"""


#: The widest a live figure is drawn, in px: what a 1280 px window leaves an app's figure (Voila's
#: page and the explorer's box take 48 px), whatever ``SCALE`` says.
MAX_WIDTH_PX = 1232


def live_size(width: float, height: float, dpi: float) -> tuple[float, float, float]:
    """A live figure's size (in, in) and resolution (dpi) for a figure designed ``width`` x
    ``height`` inches at ``dpi``, as :func:`planar3r.ui.environment.display_scale` enlarges it.

    The resolution is multiplied by the scale, so that every text, line and marker is that much
    larger; the width is kept within :data:`MAX_WIDTH_PX` (larger text, not a wider canvas than
    the page: the figure then holds fewer inches, and its layout gives the larger text its
    room), the height as designed.

    >>> live_size(10.0, 4.4, 121)  # in a notebook: as designed, 1210 px wide
    (10.0, 4.4, 121.0)
    """
    scale = display_scale()
    return min(width, MAX_WIDTH_PX / (dpi * scale)), height, dpi * scale


def width_fraction(width: float, dpi: float) -> float:
    """The fraction of a live figure's designed width (``width`` in at ``dpi``, for ``SCALE=1``)
    that the page leaves it at this scale (:func:`live_size`): 1 where it fits as designed.

    >>> width_fraction(10.0, 121)  # SCALE=1: 1210 px, within MAX_WIDTH_PX
    1.0
    """
    return min(1.0, MAX_WIDTH_PX / (width * dpi * display_scale()))


def live_figure(width: float = 8.0, height: float = 4.0, dpi: float = 80) -> Figure:
    """A matplotlib Figure on an ipympl canvas widget (``fig.canvas``), without pyplot.

    Parameters
    ----------
    width, height : float
        Size in inches, as designed for ``SCALE=1``.
    dpi : float
        Resolution in dots per inch: pixel cost (draw and transfer) grows with ``dpi**2``.
        It is multiplied by :func:`planar3r.ui.environment.display_scale` (``make present`` draws
        everything larger) and the width kept within :data:`MAX_WIDTH_PX` (:func:`live_size`).
    """
    width, height, dpi = live_size(*check_figure_size(width, height, dpi))
    fig = Figure(figsize=(width, height), dpi=dpi, layout="constrained")
    canvas = canvas_class()(fig)
    # Real PNGs from the start (see the module's docstring): the view asks for a full picture
    # when it appears, and the explorer's own PNG covers static renderings (GitHub).
    canvas.syncing_data_url = False
    manager_class()(canvas, 0)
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
