"""The live figure's canvas: ipympl's canvas widget, with every override of its internals here.

An explorer's figure is drawn by ipympl's canvas widget (created directly, not through pyplot,
so any pyplot backend may be active). Five things of ipympl 0.10 are changed, and only here:

- **The frames.** :class:`LiveCanvas` re-implements matplotlib's
  ``FigureCanvasWebAggCore.get_diff_image`` on the private state that method keeps
  (``_png_is_old``, ``_force_full``, ``_last_buff``): a full frame (the first, after a resize or
  a page's "refresh", or one with transparency) is every pixel, any other a diff frame of the
  pixels that changed (ipympl's protocol: the page draws a diff frame over the picture it
  holds, at its top left corner), both encoded by :mod:`planar3r.ui.frames` (which also holds
  the page's side of it, and the frames' costs). A step that moves an arm sends a few
  kilobytes, encoded in a millisecond, where the whole canvas took 7 to 20 ms.
- **A page's "refresh" without a redraw.** A page that shows the figure (opened, or shown
  again) says "refresh", which matplotlib answers with a draw request that the page sends back,
  then a draw of the whole figure. When the pixels are the figure as last drawn or blitted, and
  no draw was asked for since, they are sent at once as a full frame, and the full frame last
  encoded is sent again while it is still the picture: a page opened on a kernel that ran its
  notebook before (``make present``'s pool) is not kept behind two redraws and encodings of its
  figure before its first key press is answered. A change to the figure made without a draw
  shows at the next draw, as it does on the page already open.
- **The last frame's copy, given back while the figure rests.** A diff frame needs the
  pixels the page shows; matplotlib keeps them (``_last_buff``) as a second copy of the whole
  canvas (4 to 6 MB at ``SCALE`` 1.5) for as long as the kernel lives. Here that copy is held in
  memory of its own (an anonymous mapping, :func:`frame_copy`) and unmapped once no frame was
  sent for :data:`RELEASE_AFTER_S` (a timer on the kernel's event loop): a kernel whose student
  is not moving a slider holds one picture, not two. While nothing asked for the renderer since
  the last frame, its pixels are still that frame, so the copy is taken again from them the
  next time anything asks for the renderer to draw (2 to 3 ms at ``SCALE`` 1.5, once per pause).
- **Real PNGs from the start** (``syncing_data_url = False``): until a browser view says
  "initialized", ipympl 0.10 sends raw RGBA pixels labelled as PNG and stores a base64 string
  without its ``data:`` prefix, which a page showed as a broken image.
- **The toolbar, built without a warning** (:func:`toolbar_class`): ipympl's ``Toolbar`` is a
  traitlets widget and a matplotlib toolbar at once, and traitlets' ``__init__`` passes on to
  the toolbar's, which needs the canvas: a ``DeprecationWarning`` from traitlets on every
  figure. Its subclass here ends traitlets' chain of ``__init__`` calls before the toolbar's,
  which ipympl's ``Toolbar.__init__`` then calls itself, with the canvas.

**The kernel's threads given the interpreter sooner** (:func:`hand_over_sooner`). A frame
leaves the kernel on its IOPub thread, and a key press reaches it through its shell channel
thread (ipykernel 7): each hop waits for the thread running the explorer to let go of the
interpreter's lock, which by default it does only every 5 ms (``sys.getswitchinterval()``).
Measured in a kernel kept busy after each message: a display message reached a client 13 ms
after it was sent with the default, 2 to 3 ms with :data:`SWITCH_INTERVAL_S` (in the
benchmark's key presses, one at a time, the kernel mostly rests once a frame is sent: there it
was at most a millisecond a press, the input and transfer columns side by side). A live figure
makes its kernel's interval that, at most, for as long as the kernel lives: while another
thread waits, the one that holds the lock lets go of it ten times as often (a thread switch
each time); while none waits, nothing changes.

A figure's size is checked before anything is drawn (:func:`check_figure_size`): positive
inches and dots per inch, and at most :data:`MAX_PIXELS` pixels, refused before any memory is
taken.

Those names are private to matplotlib and ipympl; :data:`IPYMPL_TESTED` is the range of ipympl
versions this was written for (pyproject.toml holds the same upper bound), and
``tests/ui/test_canvas.py`` fails on a version that changes them.
"""

from __future__ import annotations

import asyncio
import functools
import mmap
import struct
import sys
import time

import numpy as np
from matplotlib.figure import Figure

from .environment import display_scale
from .frames import FRAMES, FrameCost, diff_png, png_bytes

#: The ipympl versions whose internals :class:`LiveCanvas` relies on: [0.9.4, 0.11).
IPYMPL_TESTED = ((0, 9, 4), (0, 11))

#: The private attributes of matplotlib's web canvas that :meth:`LiveCanvas.get_diff_image` uses.
PRIVATE_STATE = ("_png_is_old", "_force_full", "_last_buff")

#: How long a live figure rests, s -- no frame sent -- before the copy of its last frame is given
#: back to the system (:class:`LiveCanvas`): longer than the pause between two steps of a drag or
#: of a held key, short against a lecture's pause.
RELEASE_AFTER_S = 1.0


def frame_copy(pixels: np.ndarray) -> np.ndarray:
    """A copy of ``pixels`` in an anonymous memory mapping of its own, given back to the system
    as soon as the copy is dropped (a block of this size that ``malloc`` frees stays in its heap,
    counted in the process's memory). Asked for as huge pages where the system allows them
    (``MADV_HUGEPAGE``, before the copy touches them): 6 MB copied in 2 to 3 ms here, against
    7 ms in pages of 4 kB and 4.5 ms faulted in at once (``MAP_POPULATE``).

    >>> frame = frame_copy(np.arange(6, dtype=np.uint32).reshape(2, 3))
    >>> frame.tolist(), frame.flags.writeable
    ([[0, 1, 2], [3, 4, 5]], True)
    """
    if pixels.nbytes == 0:
        return pixels.copy()
    block = mmap.mmap(-1, pixels.nbytes, flags=mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS)
    try:
        block.madvise(mmap.MADV_HUGEPAGE)
    except (AttributeError, OSError):  # not Linux, or no transparent huge pages
        pass
    copy = np.frombuffer(block, dtype=pixels.dtype).reshape(pixels.shape)
    copy[...] = pixels
    return copy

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
            # Whoever asks for the renderer may draw over the pixels: the last frame's copy,
            # given back while the figure rested, is taken again from them first.
            if self._frame_released:
                self._last_buff = frame_copy(self._frame_pixels())
                self._frame_released = False
            self._untouched = False
            # FigureCanvasAgg.get_renderer, with the renderer that keeps its texts' pictures
            width, height = self.get_width_height(physical=True)
            key = width, height, self.figure.dpi
            if self._lastKey != key:
                self.renderer = renderer_class()(width, height, self.figure.dpi)
                self._lastKey = key
                self._current = False  # a new renderer holds no picture (after a savefig, say)
            return self.renderer

        #: Set by an explorer as a change starts: (its ``time.time()``, perf counter, compute ms).
        change: tuple[float, float, float] | None = None
        _encoded: tuple[float, float, tuple[int, int], int, str] | None = None
        #: Whether the renderer's pixels are the figure as last drawn or blitted, with no draw
        #: asked for since (``draw_idle``): a page's "refresh" is then sent them as they are.
        _current = False
        _refreshing = False
        #: The last full frame sent, while it is still the picture (else None).
        _full_png: bytes | None = None
        #: Whether nothing asked for the renderer since the last frame was sent: its pixels are
        #: still that frame's.
        _untouched = False
        #: Whether the last frame's copy (``_last_buff``) was given back while the figure
        #: rested, to be taken again from the untouched pixels (:func:`frame_copy`).
        _frame_released = False
        #: The event loop's timer that gives the copy back (:data:`RELEASE_AFTER_S`).
        _release: asyncio.TimerHandle | None = None

        @property
        def frame_copy_bytes(self) -> int:
            """Bytes of the last frame's copy this canvas holds: the whole canvas's, or 0 while
            the figure rests (given back after :data:`RELEASE_AFTER_S`)."""
            return int(self._last_buff.nbytes)

        def _frame_pixels(self) -> np.ndarray:
            """The renderer's pixels, RGBA packed in uint32, shape (height, width)."""
            return np.asarray(self.renderer.buffer_rgba()).view(np.uint32).squeeze(2)

        def _release_later(self) -> None:
            """Give the last frame's copy back once no frame was sent for
            :data:`RELEASE_AFTER_S` (only where an event loop runs: a kernel's)."""
            try:
                loop = asyncio.get_running_loop()
            except RuntimeError:  # no event loop (a script, a test): the copy is kept
                return
            if self._release is not None:
                self._release.cancel()
            self._release = loop.call_later(RELEASE_AFTER_S, self._release_frame)

        def _release_frame(self) -> None:
            self._release = None
            if self._untouched and not self._frame_released and self._last_buff.size:
                self._last_buff = np.empty((0, 0), dtype=np.uint32)  # its mapping unmapped
                self._frame_released = True

        def draw(self):
            self._current = False
            super().draw()
            self._current = True

        def blit(self, bbox=None):
            super().blit(bbox)
            self._current = True

        def draw_idle(self):
            # A page that opens (or is shown again) says "refresh"; matplotlib answers it with a
            # draw request, which the page sends back, and a draw of the whole figure. When the
            # pixels are the figure as it is, they are sent at once instead, as a full frame:
            # a page opened on a preheated kernel is not kept behind two redraws of its figure.
            if self._refreshing and self._current:
                self._png_is_old = True
                self.manager.refresh_all()
                return
            self._current = False
            super().draw_idle()

        def handle_refresh(self, event):
            self._refreshing = True
            try:
                super().handle_refresh(event)
            finally:
                self._refreshing = False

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
                if (self._full_png is None or buff.shape != self._last_buff.shape
                        or not np.array_equal(buff, self._last_buff)):
                    self._full_png = png_bytes(pixels)
                    if buff.shape == self._last_buff.shape:
                        np.copyto(self._last_buff, buff)
                    else:
                        self._last_buff = frame_copy(buff)
                png = self._full_png  # else the same picture again: the same frame
                size = buff.shape[::-1]
            else:
                self.set_image_mode("diff")
                png = diff_png(buff, changed)
                np.copyto(self._last_buff, buff, where=changed)
                self._full_png = None
                size = struct.unpack(">II", png[16:24])
            self._force_full = False
            self._png_is_old = False
            self._untouched = True
            self._release_later()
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


#: The longest a thread holds the interpreter's lock while another waits for it, in a kernel
#: with a live figure, s (Python's default: 0.005).
SWITCH_INTERVAL_S = 0.0005


def hand_over_sooner() -> None:
    """Make this process's switch interval (``sys.setswitchinterval``) at most
    :data:`SWITCH_INTERVAL_S`: the kernel's IOPub and shell channel threads, which carry a live
    figure's frames and key presses, wait at most that long for the lock (see the module's
    docstring). A smaller interval already set is kept.

    >>> hand_over_sooner()
    >>> sys.getswitchinterval() <= SWITCH_INTERVAL_S
    True
    """
    if sys.getswitchinterval() > SWITCH_INTERVAL_S:
        sys.setswitchinterval(SWITCH_INTERVAL_S)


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
    hand_over_sooner()  # its frames and key presses cross the kernel's threads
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
