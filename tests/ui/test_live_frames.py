"""The frames a live figure sends to the browser are PNGs that rebuild exactly what Agg drew:
a full frame first, then diff frames whose zero pixels mean "unchanged" (ipympl's protocol)."""

from __future__ import annotations

import io

import numpy as np
from PIL import Image

from planar3r.ui.canvas import live_figure, png_bytes


def decode(png: bytes) -> np.ndarray:
    image = Image.open(io.BytesIO(png))
    assert image.mode == "RGBA"
    return np.asarray(image)


def test_png_bytes_round_trips_random_rgba_pixels():
    pixels = np.random.default_rng(0).integers(0, 256, size=(37, 53, 4), dtype=np.uint8)
    np.testing.assert_array_equal(decode(png_bytes(pixels)), pixels)


def test_canvas_frames_composited_as_the_browser_does_equal_the_rendered_figure():
    fig = live_figure(3, 2, dpi=50)
    ax = fig.add_subplot()
    (line,) = ax.plot([0, 1], [0, 1])
    canvas = fig.canvas
    frames = []
    canvas.send_binary = frames.append  # what ipympl would send over the comm, in order
    shown = None
    for k in range(3):
        line.set_ydata([0, 1 - 0.3 * k])
        canvas.draw()
        assert len(frames) == k + 1, "one frame per draw"
        frame = decode(frames[-1])
        if k == 0:
            shown = frame.copy()
        else:
            changed = frame.view(np.uint32)[..., 0] != 0
            assert 0 < changed.mean() < 0.5, "a diff frame carries only what changed"
            shown[changed] = frame[changed]
        np.testing.assert_array_equal(shown, np.asarray(canvas.get_renderer().buffer_rgba()))
