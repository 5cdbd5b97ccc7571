"""A live figure's frames: encoded here as PNGs of what changed, decoded in the page.

The kernel's side (:class:`planar3r.ui.canvas.LiveCanvas` calls it): a full frame is every
pixel (:func:`png_bytes`), a **diff frame** only the pixels that changed, the others
transparent, cut at the last changed column and row, its runs of unchanged pixels written as
ready-made deflate blocks instead of being compressed again (:func:`diff_png`); each frame's
cost is kept in :data:`FRAMES` (:class:`FrameCost`: what the change computed, drew, encoded
and sent, when), which the benchmark's profile asks a running kernel for (:func:`frames_json`).

The page's side (:data:`FRAME_SCRIPT`, which the explorer's page helper installs,
:func:`planar3r.ui.a11y.page_helper`): the frames this module encodes (:data:`FRAME_CHUNK`)
inflated by the script itself, at once and in order, and no PNG snapshot of the whole canvas
made for every frame received.

>>> import numpy as np
>>> pixels = np.zeros((2, 3, 4), np.uint8)
>>> png = png_bytes(pixels)
>>> png[1:4] == b"PNG" and FRAME_CHUNK in png
True
"""

from __future__ import annotations

import collections
import concurrent.futures
import functools
import json
import os
import struct
import types
import zlib
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

#: The deflate the frames are compressed with: zlib-ng's (the notebooks' extra) when installed,
#: the same streams made 2 to 3 times faster at level 1, else the standard library's zlib.
deflate: types.ModuleType
try:
    from zlib_ng import zlib_ng as deflate
except ImportError:  # the standard library's: the same frames, more slowly
    deflate = zlib

#: A run of unchanged pixels at least this long (bytes of the PNG's rows) is written as
#: ready-made deflate blocks of zeros (:func:`_zeros`); a shorter one is left to zlib.
ZERO_RUN = 32768
#: The largest block of zeros deflated once and kept (bytes); longer runs repeat it.
_ZERO_BLOCK = 1 << 20
#: Adler-32's modulus (RFC 1950).
_ADLER = 65521
#: A frame with at least this many bytes to compress is compressed in two halves at once, the
#: first on a thread of its own (the deflate lets go of the GIL while it works): on a machine
#: with a core to spare, a large frame's compression takes about half the time.
PARALLEL_BYTES = 1 << 18

_helper: concurrent.futures.ThreadPoolExecutor | None = None
_helper_pid = 0


def _helper_thread() -> concurrent.futures.ThreadPoolExecutor:
    """The thread that compresses a large frame's first half, made at the first one (anew in a
    forked child, which has none of its parent's threads)."""
    global _helper, _helper_pid
    if _helper is None or _helper_pid != os.getpid():
        _helper = concurrent.futures.ThreadPoolExecutor(1, thread_name_prefix="planar3r-frames")
        _helper_pid = os.getpid()
    return _helper


def _deflated(data, ranges: Sequence[tuple[int, int]], level: int = 1,
              strategy: int = deflate.Z_FIXED) -> list[bytes]:
    """Each byte range ``[begin, end)`` of ``data`` as raw deflate blocks ending in a full flush
    (a point from which a stream goes on without reference to what came before, so that the
    pieces can follow one another, or other such blocks, in one stream). With
    :data:`PARALLEL_BYTES` or more in all, the ranges are cut at the half of their bytes (a range
    across it in two, whose blocks follow one another) and the halves compressed at once.

    >>> data = bytes(range(200)) * 5
    >>> pieces = _deflated(data, [(0, 300), (500, 1000)])
    >>> inflated = zlib.decompressobj(-15).decompress(b"".join(pieces))
    >>> inflated == data[:300] + data[500:]
    True
    """
    def run(part: Sequence[tuple[int, int]]) -> list[bytes]:
        compressor = deflate.compressobj(level, deflate.DEFLATED, -15, 8, strategy)
        return [compressor.compress(data[begin:end]) + compressor.flush(deflate.Z_FULL_FLUSH)
                for begin, end in part]

    sizes = [end - begin for begin, end in ranges]
    if sum(sizes) < PARALLEL_BYTES:
        return run(ranges)
    ends = np.cumsum(sizes)
    half = int(ends[-1]) // 2
    k = int(np.searchsorted(ends, half, side="right"))  # the range that holds byte `half`
    before = int(ends[k]) - sizes[k]
    begin, end = ranges[k]
    cut = begin + (half - before)
    first = _helper_thread().submit(run, [*ranges[:k], (begin, cut)])
    second = run([(cut, end), *ranges[k + 1:]])
    pieces = first.result()
    return [*pieces[:-1], pieces[-1] + second[0], *second[1:]]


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

    Every row is stored unfiltered and compressed at ``level`` (:data:`deflate`; a large picture
    in two halves at once, :func:`_deflated`). Pillow (which
    ipympl uses) tries a filter per row, which costs three to four times the rest for a live
    frame and barely shrinks it: a figure is mostly flat colour.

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
    data = rows.reshape(-1).data
    pieces = _deflated(data, [(0, len(data))], level, deflate.Z_DEFAULT_STRATEGY)
    header = deflate.compress(b"", level)[:2]  # zlib's header for this level
    return _png(width, height, b"".join([header, *pieces, _LAST_BLOCK,
                                         struct.pack(">I", deflate.adler32(data))]))


@functools.lru_cache(maxsize=256)
def _zero_block(n: int) -> bytes:
    """``n`` zero bytes as raw deflate blocks ending in a full flush: a point from which the
    stream goes on without reference to what came before, so that blocks made apart can follow
    one another in one zlib stream."""
    compressor = zlib.compressobj(1, zlib.DEFLATED, -15, 8, zlib.Z_FIXED)
    return compressor.compress(bytes(n)) + compressor.flush(zlib.Z_FULL_FLUSH)


#: The last block of a deflate stream, empty (fixed Huffman codes: its end code alone).
_LAST_BLOCK = zlib.compressobj(1, zlib.DEFLATED, -15, 8, zlib.Z_FIXED).flush()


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
    compressed at level 1 (by zlib-ng when installed, else zlib: :data:`deflate`), each piece
    ending in a full flush (a large frame's in two halves at once, :func:`_deflated`); the
    Adler-32 checksum is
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
    base = top * line
    ranges = list(zip((begins - base).tolist(), (finishes - base).tolist(), strict=True))
    compressed = _deflated(data, ranges)
    pieces, position, a, b = [b"\x78\x01"], 0, 1, 0  # zlib header: deflate, fastest
    for (begin, end), deflated in zip(ranges, compressed, strict=True):
        zeros = begin + base - position
        pieces += _zeros(zeros)
        b = (b + zeros * a) % _ADLER
        pieces.append(deflated)
        adler = deflate.adler32(data[begin:end], (b << 16) | a)
        a, b = adler & 0xFFFF, adler >> 16
        position = end + base
    zeros = height * line - position
    pieces += _zeros(zeros)
    b = (b + zeros * a) % _ADLER
    pieces.append(_LAST_BLOCK)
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
#:   stead. Frames are drawn in the order they came, every one (two in one task too: each on
#:   a canvas of its own). Any other PNG, and any frame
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
  // The bit reader is inlined, with no inner function: a variable an inner function captures
  // lives in a context object for the whole function, not in a register (V8), and this loop
  // runs once per symbol of the frame.
  function inflate(data, out) {
    if ((data[0] & 15) !== 8 || ((data[0] << 8) | data[1]) % 31) throw new Error('zlib');
    // out starts zero-filled: a copy from past the last byte written non-zero (nz) copies
    // zeros, and is skipped (a diff frame is mostly runs of zeros)
    var pos = 2, buf = 0, cnt = 0, op = 0, n = data.length, nz = -1, last = 0, type = 0;
    var lit, dist, entries, mask, dentries, dmask, e, len, s, k, back, from, m;
    while (!last) {
      while (cnt < 3) { buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8; }
      last = buf & 1; type = (buf >>> 1) & 3; buf >>>= 3; cnt -= 3;
      if (type === 0) {  // stored: from the next byte boundary (bytes read ahead given back)
        pos -= cnt >> 3; buf = 0; cnt = 0;
        var length = data[pos] | (data[pos + 1] << 8);
        pos += 4;
        out.set(data.subarray(pos, pos + length), op);
        pos += length; op += length;
        if (length) nz = op - 1;
        continue;
      }
      if (type === 1) { lit = FIXED[0]; dist = FIXED[1]; }
      else if (type === 2) {
        while (cnt < 14) { buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8; }
        var hlit = (buf & 31) + 257, hdist = ((buf >>> 5) & 31) + 1;
        var hclen = ((buf >>> 10) & 15) + 4;
        buf >>>= 14; cnt -= 14;
        var codeLengths = new Uint8Array(19);
        for (var i = 0; i < hclen; i++) {
          while (cnt < 3) { buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8; }
          codeLengths[ORDER[i]] = buf & 7; buf >>>= 3; cnt -= 3;
        }
        var ct = table(codeLengths), total = hlit + hdist, lengths = new Uint8Array(total);
        k = 0;
        while (k < total) {
          // a code of at most 7 bits, then at most 7 extra bits
          while (cnt < 14) { buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8; }
          e = ct.entries[buf & ct.mask]; len = e >>> 16;
          if (!len) throw new Error('code');
          buf >>>= len; cnt -= len; s = e & 0xffff;
          if (s < 16) { lengths[k++] = s; continue; }
          var repeat, value = 0;
          if (s === 16) {
            if (!k) throw new Error('lengths');
            value = lengths[k - 1]; repeat = 3 + (buf & 3); buf >>>= 2; cnt -= 2;
          } else if (s === 17) { repeat = 3 + (buf & 7); buf >>>= 3; cnt -= 3; }
          else { repeat = 11 + (buf & 127); buf >>>= 7; cnt -= 7; }
          if (k + repeat > total) throw new Error('lengths');
          while (repeat--) lengths[k++] = value;
        }
        lit = table(lengths.subarray(0, hlit));
        dist = table(lengths.subarray(hlit));
      } else throw new Error('block');
      entries = lit.entries; mask = lit.mask; dentries = dist.entries; dmask = dist.mask;
      for (;;) {
        if (cnt < 15) {  // a code is at most 15 bits
          buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8;
          if (cnt < 15) { buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8; }
        }
        e = entries[buf & mask]; len = e >>> 16;
        if (!len) throw new Error('code');
        buf >>>= len; cnt -= len; s = e & 0xffff;
        if (s < 256) { if (s) nz = op; out[op++] = s; continue; }
        if (s === 256) break;
        s -= 257;
        if (s > 28) throw new Error('length');
        len = LBASE[s]; k = LEXTRA[s];
        if (k) {
          while (cnt < k) { buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8; }
          len += buf & ((1 << k) - 1); buf >>>= k; cnt -= k;
        }
        while (cnt < 15) { buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8; }
        e = dentries[buf & dmask]; m = e >>> 16;
        if (!m) throw new Error('code');
        buf >>>= m; cnt -= m; s = e & 0xffff;
        if (s > 29) throw new Error('distance');
        back = DBASE[s]; k = DEXTRA[s];
        if (k) {
          while (cnt < k) { buf |= (pos < n ? data[pos] : 0) << cnt; pos++; cnt += 8; }
          back += buf & ((1 << k) - 1); buf >>>= k; cnt -= k;
        }
        if (back > op || op + len > out.length) throw new Error('distance');
        from = op - back;
        if (from > nz) { op += len; continue; }  // zeros, there already
        if (back === 1) {
          out.fill(out[from], op, op + len);
        } else if (back >= len && len > 32) {
          out.copyWithin(op, from, from + len);
        } else {
          for (m = 0; m < len; m++) out[op + m] = out[from + m];
        }
        op += len;
        nz = op - 1;
      }
    }
    return op;
  }
  // The decoder's two buffers, kept from frame to frame (as large as the largest frame yet):
  // a new one of a few MB costs the page faults of every page of it, more than the copy. A
  // frame's pixels are put on its canvas as soon as it is decoded, so the next frame may
  // reuse them.
  var spares = {rows: new ArrayBuffer(0), pixels: new ArrayBuffer(0)};
  function spare(name, length) {
    if (spares[name].byteLength < length) spares[name] = new ArrayBuffer(length);
    return name === 'rows' ? new Uint8Array(spares[name], 0, length)
                           : new Uint8ClampedArray(spares[name], 0, length);
  }
  // a frame of planar3r.ui.canvas (8-bit RGBA, its chunk, unfiltered rows): its ImageData
  // (whose pixels the next frame decoded reuses); null if it is not one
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
    var line = 1 + 4 * width, rows = spare('rows', line * height);
    rows.fill(0);  // (the inflate counts on it)
    if (inflate(stream, rows) !== rows.length) return null;
    var pixels = spare('pixels', 4 * width * height);
    var bytes8 = new Uint8Array(pixels.buffer, 0, pixels.length);  // a plain copy from rows
    for (var y = 0; y < height; y++) {
      if (rows[y * line] !== 0) return null;  // a filtered row: not ours
      bytes8.set(rows.subarray(y * line + 1, (y + 1) * line), 4 * width * y);
    }
    return new ImageData(pixels, width, height);
  }
  counts.decode = decode;

  var source = Object.getOwnPropertyDescriptor(HTMLImageElement.prototype, 'src');
  // shown: the URL the image's src reads back; drawn: the canvas drawImage draws in its stead;
  // waiting: how many of its frames are decoded but not yet handed to its onload
  var shown = new WeakMap(), drawn = new WeakMap(), waiting = new WeakMap();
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
      // the last frame's canvas again, unless a frame on it is still to be drawn (two frames
      // in one task): then a canvas of its own, so that every frame is drawn as it came
      var pending = waiting.get(image) || 0;
      var canvas = (!pending && drawn.get(image)) || document.createElement('canvas');
      if (canvas.width !== frame.width || canvas.height !== frame.height) {
        canvas.width = frame.width; canvas.height = frame.height;
      }
      canvas.getContext('2d').putImageData(frame, 0, 0);
      drawn.set(image, canvas); shown.set(image, url);
      waiting.set(image, pending + 1);
      counts.decoded += 1;
      queueMicrotask(function () {  // as the load event would, once the message is handled
        waiting.set(image, waiting.get(image) - 1);
        var latest = drawn.get(image);
        drawn.set(image, canvas);  // this frame's picture, for the handler's drawImage
        try {
          if (typeof image.onload === 'function') image.onload(new Event('load'));
        } finally {
          if (drawn.get(image) === canvas) drawn.set(image, latest);
        }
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
