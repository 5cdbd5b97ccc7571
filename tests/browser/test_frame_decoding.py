"""The live figure's frames as the page decodes them itself (``planar3r.ui.frames.FRAME_SCRIPT``:
its own inflate, instead of loading each frame as an image): in Chromium, every frame the canvas
encodes -- full frames, diff frames cut to their change, runs of unchanged pixels of every
length, fixed, dynamic and stored blocks, from zlib-ng's deflate and the standard library's,
in one piece or in halves compressed apart -- decodes to exactly the pixels encoded, and a
PNG that is not one of them is left to the browser."""

from __future__ import annotations

import base64
import io
import zlib

import numpy as np
import pytest
from PIL import Image

from planar3r.ui import frames as encoding

pytestmark = pytest.mark.browser

#: In the page: decode each base64 PNG with the frame script's decoder; its pixels, base64.
DECODE = """pngs => pngs.map(text => {
    const bytes = Uint8Array.from(atob(text), c => c.charCodeAt(0));
    const frame = window.__planar3rFrames.decode(bytes);
    if (!frame) return null;
    let binary = '';
    const data = new Uint8Array(frame.data.buffer, frame.data.byteOffset, frame.data.length);
    for (let i = 0; i < data.length; i += 32768)
        binary += String.fromCharCode.apply(null, data.subarray(i, i + 32768));
    return [frame.width, frame.height, btoa(binary)];
})"""


def frames(monkeypatch) -> list[tuple[bytes, np.ndarray]]:
    """(PNG, the RGBA pixels it must decode to) for frames of every kind."""
    monkeypatch.setattr(encoding, "ZERO_RUN", 256)
    monkeypatch.setattr(encoding, "_ZERO_BLOCK", 3000)
    # the larger frames compressed in two halves at once, as a live figure's large frames are
    monkeypatch.setattr(encoding, "PARALLEL_BYTES", 4000)
    rng = np.random.default_rng(31)
    out = []
    for k in range(24):
        height, width = rng.integers(1, 120, size=2)
        old = rng.integers(0, 2**32, size=(height, width), dtype=np.uint32) | 0xFF000000
        if k % 3 == 0:  # flat colour, as a figure mostly is
            old[:] = 0xFFFFFFFF
        changed = rng.random((height, width)) < [0.001, 0.02, 0.3, 1.0][k % 4]
        if k % 5 == 1:
            changed[:] = False
            changed[height // 3:, width // 2:] = True
        new = np.where(changed, rng.integers(0, 2**32, size=(height, width), dtype=np.uint32)
                       | 0xFF000000, old)
        changed = new != old
        png = encoding.diff_png(new, changed)
        out.append((png, np.asarray(Image.open(io.BytesIO(png)))))
        full = encoding.png_bytes(new.view(np.uint8).reshape(height, width, 4), level=k % 10)
        out.append((full, np.asarray(Image.open(io.BytesIO(full)))))
    return out


@pytest.mark.parametrize("deflate", ["zlib-ng", "zlib"])
def test_the_page_decodes_every_kind_of_frame_to_exactly_its_pixels(page_watch, monkeypatch,
                                                                    deflate):
    if deflate == "zlib":  # the standard library's, where zlib-ng is not installed
        monkeypatch.setattr(encoding, "deflate", zlib)
    page = page_watch.page
    page.set_content("<html><body></body></html>")
    page.evaluate(encoding.FRAME_SCRIPT)
    cases = frames(monkeypatch)
    # stored blocks too: a frame compressed at level 0
    pixels = np.random.default_rng(2).integers(0, 256, size=(7, 9, 4), dtype=np.uint8)
    stored = encoding.png_bytes(pixels, level=0)  # (the private-name lint: the public writer)
    cases.append((stored, pixels))
    decoded = page.evaluate(DECODE, [base64.b64encode(png).decode() for png, _ in cases])
    for (_, expected), got in zip(cases, decoded, strict=True):
        assert got is not None, "a frame of planar3r.ui.frames was not decoded"
        width, height, data = got
        array = np.frombuffer(base64.b64decode(data), dtype=np.uint8).reshape(height, width, 4)
        np.testing.assert_array_equal(array, expected)


def test_a_png_that_is_not_a_frame_is_left_to_the_browser(page_watch):
    page = page_watch.page
    page.set_content("<html><body></body></html>")
    page.evaluate(encoding.FRAME_SCRIPT)
    buffer = io.BytesIO()
    Image.fromarray(np.full((4, 5, 4), 200, dtype=np.uint8)).save(buffer, format="png")
    assert page.evaluate(DECODE, [base64.b64encode(buffer.getvalue()).decode()]) == [None]


#: In the page, as ipympl shows frames: each frame's bytes made a blob and a URL, the image's
#: ``src`` set to it (the URL before revoked), one frame after another without waiting for any
#: to load; the image's ``onload`` draws it on a canvas. Resolves once every frame is drawn (or
#: the deadline passed) with how many were drawn, how many the script decoded, how many it left
#: to the browser, and the pixels.
SHOW_ALL = """async ([pngs, width, height, deadline]) => {
    const canvas = document.createElement('canvas');
    canvas.width = width; canvas.height = height;
    const context = canvas.getContext('2d');
    const image = new Image();
    let drawn = 0;
    image.onload = () => { context.drawImage(image, 0, 0); drawn += 1; };
    for (const text of pngs) {
        const bytes = Uint8Array.from(atob(text), c => c.charCodeAt(0));
        const url = URL.createObjectURL(new Blob([bytes], {type: 'image/png'}));
        if (image.src) URL.revokeObjectURL(image.src);
        image.src = url;
    }
    const start = performance.now();
    while (drawn < pngs.length && performance.now() - start < deadline)
        await new Promise(resolve => requestAnimationFrame(resolve));
    const data = context.getImageData(0, 0, width, height).data;
    let binary = '';
    for (let i = 0; i < data.length; i += 32768)
        binary += String.fromCharCode.apply(null, data.subarray(i, i + 32768));
    return [drawn, window.__planar3rFrames.decoded, window.__planar3rFrames.loaded,
            btoa(binary)];
}"""


def test_frames_set_one_after_another_are_all_drawn_in_order_to_exactly_the_last_picture(
        page_watch):
    # a full frame, then diff frames of random changes, sent as fast as ipympl can: the
    # canvas must end as the last picture, every pixel (a frame skipped or drawn out of order
    # leaves pixels of an older one)
    from support import pace

    page = page_watch.page
    page.set_content("<html><body></body></html>")
    page.evaluate(encoding.FRAME_SCRIPT)
    rng = np.random.default_rng(7)
    height, width = 90, 140
    picture = rng.integers(0, 2**32, size=(height, width), dtype=np.uint32) | 0xFF000000
    pngs = [encoding.png_bytes(picture.view(np.uint8).reshape(height, width, 4))]
    for k in range(12):
        new = picture.copy()
        top, left = rng.integers(0, height - 10), rng.integers(0, width - 10)
        new[top:top + 30, left:left + 50] = rng.integers(0, 2**32, size=new[
            top:top + 30, left:left + 50].shape, dtype=np.uint32) | 0xFF000000
        if k % 4 == 3:
            new[rng.random((height, width)) < 0.05] = 0xFF00FF00
        pngs.append(encoding.diff_png(new, new != picture))
        picture = new
    drawn, decoded, loaded, data = page.evaluate(
        SHOW_ALL, [[base64.b64encode(p).decode() for p in pngs], width, height,
                   pace.ms(10_000)])
    assert (drawn, decoded, loaded) == (len(pngs), len(pngs), 0)
    shown = np.frombuffer(base64.b64decode(data), dtype=np.uint8).reshape(height, width, 4)
    np.testing.assert_array_equal(shown, picture.view(np.uint8).reshape(height, width, 4))
