"""The frames a live figure sends to the browser are PNGs that rebuild exactly what Agg drew:
a full frame first, then diff frames whose zero pixels mean "unchanged", drawn at the canvas's
top left corner (ipympl's protocol), cut to the last changed row and column."""

from __future__ import annotations

import asyncio
import base64
import io
import sys
import threading
import time
import zlib

import numpy as np
import pytest
from PIL import Image
from support import pace

from planar3r.ui import canvas as live
from planar3r.ui import frames as encoding
from planar3r.ui.canvas import live_figure
from planar3r.ui.frames import png_bytes
from planar3r.ui.layers import LayeredCanvas


def decode(png: bytes) -> np.ndarray:
    image = Image.open(io.BytesIO(png))
    assert image.mode == "RGBA"
    return np.asarray(image)


def test_png_bytes_round_trips_random_rgba_pixels():
    pixels = np.random.default_rng(0).integers(0, 256, size=(37, 53, 4), dtype=np.uint8)
    np.testing.assert_array_equal(decode(png_bytes(pixels)), pixels)


def test_a_large_frame_compressed_in_two_halves_at_once_decodes_to_its_pixels():
    # A frame of a figure at SCALE 1.5 (1200 x 900 px) whose change spans most of it, in runs
    # apart: more than PARALLEL_BYTES to compress, so its first half goes to a second thread
    # and a run is cut in two. The truth: Pillow's decoder, and zlib's check of the checksum.
    rng = np.random.default_rng(7)
    old = np.full((900, 1200), 0xFFFFFFFF, dtype=np.uint32)
    changed = np.zeros(old.shape, dtype=bool)
    changed[50:400, 100:1100] = rng.random((350, 1000)) < 0.3
    changed[600:880, 20:700] = True
    new = np.where(changed, rng.integers(0, 2**32, size=old.shape, dtype=np.uint32)
                   | 0xFF000000, old)
    changed = new != old
    rows = np.flatnonzero(changed.any(axis=1))
    assert 4 * changed[rows[0]:].size > 2 * encoding.PARALLEL_BYTES
    png = encoding.diff_png(new, changed)
    assert any(t.name.startswith("planar3r-frames") for t in threading.enumerate())
    frame = decode(png)
    height, width = frame.shape[:2]
    at = png.index(b"IDAT")
    stream = png[at + 4:at + 4 + int.from_bytes(png[at - 4:at], "big")]
    assert len(zlib.decompress(stream)) == height * (1 + 4 * width)  # its checksum checked
    expected = np.where(changed, new, 0)[:height, :width].view(np.uint8).reshape(height, width, 4)
    np.testing.assert_array_equal(frame, expected)
    full = new.view(np.uint8).reshape(900, 1200, 4)
    np.testing.assert_array_equal(decode(png_bytes(full)), full)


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
            height, width = frame.shape[:2]
            changed = frame.view(np.uint32)[..., 0] != 0
            assert 0 < changed.sum() < 0.5 * shown.shape[0] * shown.shape[1], \
                "a diff frame carries only what changed"
            region = shown[:height, :width]
            region[changed] = frame[changed]
        np.testing.assert_array_equal(shown, np.asarray(canvas.get_renderer().buffer_rgba()))


def composite(shown: np.ndarray, png: bytes) -> np.ndarray:
    """What a page shows after drawing the diff frame ``png`` over ``shown`` (RGBA uint32), as
    ipympl draws it: at the top left corner, transparent pixels leaving what was there."""
    frame = decode(png).view(np.uint32)[..., 0]
    out = shown.copy()
    height, width = frame.shape
    region = out[:height, :width]
    region[frame != 0] = frame[frame != 0]
    return out


def test_frames_are_compressed_by_zlib_ng_which_the_notebooks_extra_installs():
    assert encoding.deflate.__name__ == "zlib_ng.zlib_ng"


@pytest.mark.parametrize("deflate", ["zlib-ng", "zlib"])
@pytest.mark.parametrize("seed", range(12))
def test_a_diff_frame_rebuilds_any_change_exactly_and_is_cut_to_it(seed, deflate, monkeypatch):
    if deflate == "zlib":  # the standard library's, where zlib-ng is not installed
        monkeypatch.setattr(encoding, "deflate", zlib)
    # Runs of unchanged pixels of every length, also longer than the deflate blocks kept
    # (made small here so that a few kilobytes cross them), in rows and across rows.
    monkeypatch.setattr(encoding, "ZERO_RUN", [64, 512, 4096][seed % 3])
    monkeypatch.setattr(encoding, "_ZERO_BLOCK", 1000)
    rng = np.random.default_rng(seed)
    height, width = rng.integers(1, 90, size=2)
    old = rng.integers(0, 2**32, size=(height, width), dtype=np.uint32) | 0xFF000000
    changed = rng.random((height, width)) < [0.002, 0.05, 0.5, 1.0][seed % 4]
    if seed % 5 == 0:  # a single block of change, the rest untouched
        changed[:] = False
        changed[height // 2:, width // 3:] = True
    new = np.where(changed, rng.integers(0, 2**32, size=(height, width), dtype=np.uint32)
                   | 0xFF000000, old)
    changed = new != old
    png = encoding.diff_png(new, changed)
    np.testing.assert_array_equal(composite(old, png), new)
    image = decode(png)
    if changed.any():
        rows, columns = np.nonzero(changed)
        assert image.shape[:2] == (rows.max() + 1, columns.max() + 1), "not cut to the change"
    else:
        assert image.shape[:2] == (1, 1) and not image.any()


def test_an_unchanged_frame_is_one_transparent_pixel():
    pixels = np.full((30, 40), 0xFFFFFFFF, dtype=np.uint32)
    png = encoding.diff_png(pixels, np.zeros_like(pixels, dtype=bool))
    assert decode(png).shape == (1, 1, 4) and not decode(png).any()


def test_frame_costs_are_kept_for_each_frame_sent():
    fig = live_figure(3, 2, dpi=50)
    (line,) = fig.add_subplot().plot([0, 1], [0, 1])
    encoding.FRAMES.clear()
    for k in range(3):
        line.set_ydata([0, 1 - 0.3 * k])
        fig.canvas.draw()
    costs = list(encoding.FRAMES)
    assert [c.mode for c in costs] == ["full", "diff", "diff"]
    assert all(c.encode >= 0 and c.nbytes > 0 and c.sent >= c.start for c in costs)
    assert costs[0].size == fig.canvas.get_width_height()


def _page(canvas) -> tuple[list[bytes], list[dict]]:
    """The frames and events a page would get from ``canvas``, in order."""
    frames: list[bytes] = []
    events: list[dict] = []
    canvas.send_binary = frames.append
    canvas.send_json = events.append
    return frames, events


def test_a_pages_refresh_gets_the_picture_at_once_without_a_redraw():
    fig = live_figure(3, 2, dpi=50)
    (line,) = fig.add_subplot().plot([0, 1], [0, 1])
    canvas = fig.canvas
    frames, events = _page(canvas)
    canvas.draw()  # the notebook ran (a preheated kernel): the figure drawn, no page yet
    draws = []
    canvas.mpl_connect("draw_event", draws.append)
    frames.clear()
    for _ in range(2):  # a page opens: "refresh", and again after ipympl's resize handshake
        canvas.manager.handle_json({"type": "refresh"})
    assert not draws, "a refresh of a figure already drawn drew it again"
    assert "draw" not in [e["type"] for e in events], "a refresh asked the page for a draw"
    assert len(frames) == 2 and frames[0] == frames[1]
    picture = np.asarray(canvas.get_renderer().buffer_rgba())
    np.testing.assert_array_equal(decode(frames[-1]), picture)  # every pixel: a full frame
    # the next change is a diff frame over that picture, which rebuilds the new one
    line.set_ydata([1, 0])
    canvas.draw()
    shown = composite(decode(frames[-2]).view(np.uint32)[..., 0], frames[-1])
    np.testing.assert_array_equal(
        shown, np.asarray(canvas.get_renderer().buffer_rgba()).view(np.uint32)[..., 0])


def test_a_refresh_after_a_draw_was_asked_for_draws_as_matplotlib_does():
    fig = live_figure(3, 2, dpi=50)
    (line,) = fig.add_subplot().plot([0, 1], [0, 1])
    canvas = fig.canvas
    frames, events = _page(canvas)
    canvas.draw()
    line.set_ydata([1, 0])
    canvas.draw_idle()  # the change is not drawn yet: the page is asked to ask for a draw
    events.clear()
    canvas.manager.handle_json({"type": "refresh"})
    assert "draw" in [e["type"] for e in events]
    canvas.manager.handle_json({"type": "draw"})  # the page's answer: the figure drawn anew
    np.testing.assert_array_equal(decode(frames[-1]),
                                  np.asarray(canvas.get_renderer().buffer_rgba()))


@pytest.mark.parametrize("preheat", [None, "True"])
def test_a_notebook_gets_the_figure_as_a_png_beside_the_widget_and_an_app_the_widget_only(
        preheat, monkeypatch):
    from planar3r.ui.explorers.workspaces import WorkspaceExplorer

    monkeypatch.delenv("SERVER_SOFTWARE", raising=False)
    if preheat is None:
        monkeypatch.delenv("VOILA_PREHEAT", raising=False)
    else:
        monkeypatch.setenv("VOILA_PREHEAT", preheat)  # what Voila gives its kernels
    bundle = WorkspaceExplorer()._repr_mimebundle_()
    data = bundle[0] if isinstance(bundle, tuple) else bundle
    assert "application/vnd.jupyter.widget-view+json" in data
    if preheat is None:  # the notebook on GitHub shows the PNG: the figure as drawn
        png = decode(base64.b64decode(data["image/png"]))
        assert png.ndim == 3 and png.shape[2] == 4 and png.std() > 0
    else:
        assert "image/png" not in data


def test_a_refresh_after_the_figure_was_saved_at_another_dpi_draws_it_again():
    # a notebook's explorer: its static PNG (savefig at the static figures' dpi) leaves the
    # canvas a renderer of another size; the page's refresh must not get that one's pixels
    fig = live_figure(3, 2, dpi=50)
    fig.add_subplot().plot([0, 1], [0, 1])
    canvas = fig.canvas
    frames, events = _page(canvas)
    canvas.draw()
    drawn = np.asarray(canvas.get_renderer().buffer_rgba()).copy()
    fig.savefig(io.BytesIO(), format="png", dpi=30)
    events.clear()
    canvas.manager.handle_json({"type": "refresh"})
    assert "draw" in [e["type"] for e in events]
    canvas.manager.handle_json({"type": "draw"})
    np.testing.assert_array_equal(decode(frames[-1]), drawn)


def _resident_mb() -> float:
    for line in open("/proc/self/smaps_rollup"):
        if line.startswith("Rss:"):
            return int(line.split()[1]) / 1024
    raise OSError("no Rss")


@pytest.mark.skipif(not hasattr(__import__("os"), "sched_getaffinity"), reason="Linux's /proc")
def test_the_last_frames_copy_is_given_back_while_the_figure_rests_and_frames_stay_exact(
        monkeypatch):
    """In a kernel (an event loop running), a figure that sent no frame for RELEASE_AFTER_S
    gives its copy of the last frame back to the system -- the process's resident memory falls
    by that much -- and the frames after the rest still rebuild the picture exactly: a full
    draw, a blit of a layer, and a savefig at another size in between."""
    monkeypatch.setattr(live, "RELEASE_AFTER_S", 0.05)
    wait = pace.seconds(5.0)  # (measured before any memory is)

    async def rest(canvas) -> None:
        deadline = time.monotonic() + wait
        while canvas.frame_copy_bytes and time.monotonic() < deadline:
            await asyncio.sleep(0.01)

    async def scenario() -> None:
        fig = live_figure(9.8, 10, dpi=125)  # 1225 x 1250 px: a copy of 6 MB
        ax = fig.add_subplot()
        (line,) = ax.plot([0, 1], [0, 1])
        (moving,) = ax.plot([0, 1], [1, 0], animated=True)
        drawing = LayeredCanvas(fig)
        drawing.animate(moving)
        canvas = fig.canvas
        frames, _ = _page(canvas)
        canvas.draw()
        shown = decode(frames[-1]).view(np.uint32)[..., 0].copy()
        size = shown.nbytes
        assert canvas.frame_copy_bytes == size
        before = _resident_mb()
        await rest(canvas)
        assert canvas.frame_copy_bytes == 0, "the copy was kept while the figure rested"
        assert before - _resident_mb() >= 0.8 * size / 2**20, "the copy's memory was not freed"

        def check(what: str) -> None:
            np.testing.assert_array_equal(
                shown, np.asarray(canvas.get_renderer().buffer_rgba()).view(np.uint32)[..., 0],
                err_msg=what)

        line.set_ydata([0.2, 0.9])  # a full draw after the rest: a diff frame
        canvas.draw()
        assert (decode(frames[-1])[..., 3] == 0).any(), "the rest cost a full frame"
        shown = composite(shown, frames[-1])
        check("a full draw after a rest")
        await rest(canvas)
        drawing.begin()  # a blit after the rest
        moving.set_ydata([0.7, 0.1])
        assert drawing.redraw(lowest=1)
        shown = composite(shown, frames[-1])
        assert (decode(frames[-1])[..., 3] == 0).any(), "the rest cost a full frame"
        check("a blit after a rest")
        await rest(canvas)
        fig.savefig(io.BytesIO(), format="png", dpi=40)  # another renderer, for a while
        moving.set_ydata([0.5, 0.5])
        canvas.draw()
        shown = composite(shown, frames[-1])
        check("a draw after a rest and a savefig at another size")

    # on a thread of its own: an event loop of its own (another test may have left one marked
    # running on this thread, where asyncio.run refuses to start)
    failures: list[BaseException] = []

    def kernel() -> None:
        try:
            asyncio.run(scenario())
        except BaseException as error:  # noqa: BLE001 - raised again below, in the test
            failures.append(error)

    thread = threading.Thread(target=kernel)
    thread.start()
    thread.join()
    if failures:
        raise failures[0]


def test_without_an_event_loop_the_last_frames_copy_is_kept(monkeypatch):
    monkeypatch.setattr(live, "RELEASE_AFTER_S", 0.0)
    fig = live_figure(3, 2, dpi=50)
    fig.add_subplot().plot([0, 1], [0, 1])
    fig.canvas.draw()
    assert fig.canvas.frame_copy_bytes == 150 * 100 * 4


def test_a_live_figure_makes_its_kernels_threads_wait_less_for_the_interpreter():
    """A frame leaves the kernel on its IOPub thread: a live figure lowers the switch interval
    (the longest the explorer's thread keeps the interpreter's lock from it) from Python's
    default to SWITCH_INTERVAL_S, and keeps an interval already smaller."""
    default = sys.getswitchinterval()
    try:
        sys.setswitchinterval(0.005)  # Python's default
        live_figure()
        assert sys.getswitchinterval() == pytest.approx(live.SWITCH_INTERVAL_S, rel=1e-3)
        assert live.SWITCH_INTERVAL_S <= 0.001  # at least five times sooner than the default
        sys.setswitchinterval(live.SWITCH_INTERVAL_S / 4)
        live_figure()
        assert sys.getswitchinterval() == pytest.approx(live.SWITCH_INTERVAL_S / 4, rel=1e-3)
    finally:
        sys.setswitchinterval(default)
