"""Rows 2: what a slider step costs in each notebook's explorer, from the new value to the frame.

For every explorer in :mod:`planar3r.ui.explorers` and every kind of slider it has (pose, link
lengths, bounds, ...), the benchmark sets ``explorer.controls[name].value`` -- exactly what the
browser does when the slider moves -- and times the call with ``time.perf_counter``. That call
runs the whole callback: the explorer's recomputation, the readout, and the canvas draw, i.e.

- the Agg render (the whole figure, or, for sliders in a layer of animated artists -- see
  :mod:`planar3r.ui.live` --, the cached picture below that layer and the layers from it up,
  blitted), and
- ipympl's ``manager.refresh_all()``: ``canvas.get_diff_image()`` compares the new frame with the
  last one and encodes the difference as a PNG, and ``canvas.send_binary()`` ships it over the
  widget's comm. The benchmark counts these calls (one per step) and reports their time apart.

Before timing, each canvas gets the message a browser sends once it shows the figure
(``initialized``). Until then ipympl 0.10 would also re-encode every frame as a second, full PNG
for the widget's saved snapshot (``_data_url``); :func:`planar3r.ui.canvas.live_figure` turns
that off from the start, so headless and in a browser a step costs the same. The PNG encoder is
:func:`planar3r.ui.frames.png_bytes`. Not included: the comm's trip to the browser and the browser
decoding and painting the PNG. Each row's note also splits a step as the canvas recorded it
(:data:`planar3r.ui.frames.FRAMES`: compute, draw, encode, send) and gives a frame's size.

Every explorer is measured at ``SCALE`` 1 (a notebook's) and 1.5 (``make present``'s default).

Each control is dragged as a student drags it, in steps of one and of three increments in both
directions (:data:`DRAG`: +1, +3, -1, -3, -1, -3, +1, +3, +1, +3, -1, -3 increments), each
control of a kind in turn; a row reports the median, the 90th percentile (which the budgets are
on) and the worst step of all of them, and says how the steps drew: blitted, with some axes
drawn again (their limits moved), or the whole figure.
"""

from __future__ import annotations

import os
import re
import time
from dataclasses import dataclass

import ipywidgets as widgets
import numpy as np

from planar3r.ui import frames as encoding
from planar3r.ui.collection import NOTEBOOKS
from planar3r.ui.environment import SCALE_VARIABLE

from .timing import Budget, Row

#: Budgets in ms, on the 90th percentile of the steps, by kind of slider (issue #31): every
#: slider and choice 50 ms, except notebook 03's link lengths 100 ms.
POSE_BUDGET, OTHER_BUDGET = 50.0, 50.0
EXCEPTIONS = {("03", "link lengths"): 100.0}
POSE_KINDS = ("pose", "goal pose")
#: The display scales measured: a notebook's, and ``make present``'s default.
SCALES = (1.0, 1.5)

#: Kinds of slider, by the controls' names.
KINDS = {
    "pose": re.compile(r"q\d"),
    "link lengths": re.compile(r"l\d"),
    "bounds": re.compile(r"[VA]\d"),
    "goal pose": re.compile(r"x_B|y_B|phi_B"),
    "candidate shown": re.compile(r"show"),
}

#: A drag, as moves of one and of three increments in both directions (summing to zero).
DRAG = (1, 3, -1, -3, -1, -3, 1, 3, 1, 3, -1, -3)


@dataclass
class _Transfer:
    """Time spent in ipympl's PNG encode (``get_diff_image``) and send (``send_binary``)."""

    calls: int = 0
    ms: float = 0.0
    cpu_ms: float = 0.0
    draws: int = 0  # full Agg renders of the figure (canvas.draw)
    blits: int = 0  # blitted frames (canvas.blit)
    patches: int = 0  # blits that drew some axes again (LayeredCanvas.redraw_background)


def _instrument(canvas) -> _Transfer:
    """Wrap the canvas's PNG encode and send (instance attributes: ``manager.refresh_all`` looks
    them up on the canvas) so that their calls and time are counted."""
    transfer = _Transfer()
    for name in ("get_diff_image", "send_binary"):
        method = getattr(canvas, name)

        def timed(*args, _method=method, _name=name, **kwargs):
            start, start_cpu = time.perf_counter(), time.process_time()
            try:
                return _method(*args, **kwargs)
            finally:
                transfer.ms += 1e3 * (time.perf_counter() - start)
                transfer.cpu_ms += 1e3 * (time.process_time() - start_cpu)
                transfer.calls += _name == "get_diff_image"

        setattr(canvas, name, timed)
    for name in ("draw", "blit"):
        method = getattr(canvas, name)

        def counted(*args, _method=method, _name=name, **kwargs):
            setattr(transfer, f"{_name}s", getattr(transfer, f"{_name}s") + 1)
            return _method(*args, **kwargs)

        setattr(canvas, name, counted)
    return transfer


def connect_as_browser(figure_canvas) -> None:
    """Send the canvas the message a browser sends once it shows the figure."""
    # ipympl's private handler (its canary: tests/test_library_internals.py)
    figure_canvas._handle_message(figure_canvas, {"type": "initialized"}, [])


def _values(control: widgets.ValueWidget) -> list:
    """The values a drag of ``control`` visits (:data:`DRAG`), each different from the one
    before; a move past an end of the range goes the other way."""
    if isinstance(control, widgets.Dropdown):
        options = [value for _, value in control.options] if isinstance(
            control.options[0], tuple) else list(control.options)
        return options[1:] + options[:1]
    step = control.step
    values, value = [], control.value
    for k in DRAG:
        target = value + k * step
        if not control.min <= target <= control.max:
            target = value - k * step
        target = round(min(max(target, control.min), control.max), 12)
        if target != value:
            values.append(target)
            value = target
    return values or [control.value]


def measure(explorer, names: list[str], rounds: int,
            warmup: int = 3) -> tuple[list[float], list[float], tuple[float, float], str, str]:
    """Drag each of ``names`` through :func:`_values` ``rounds`` times, in turn, timing every
    step; return the wall and CPU times (ms), the median PNG encode + send time per step (wall
    and CPU, ms), how the steps drew, and the control with the slowest step."""
    transfer = _instrument(explorer.fig.canvas)
    drawing = explorer.drawing
    patch = drawing.redraw_background

    def counted_patch(*artists):
        transfer.patches += 1
        return patch(*artists)

    drawing.redraw_background = counted_patch
    encoding.FRAMES.clear()
    plan = [(name, value) for _ in range(rounds) for name in names
            for value in _values(explorer.controls[name])]
    samples, cpu, png_ms, png_cpu = [], [], [], []
    frames = draws = blits = patched = 0
    worst, worst_name = -1.0, ""
    for i, (name, value) in enumerate(plan[-warmup:] + plan):
        control = explorer.controls[name]
        if control.value == value:
            continue
        transfer.calls, transfer.ms, transfer.cpu_ms = 0, 0.0, 0.0
        transfer.draws, transfer.blits, transfer.patches = 0, 0, 0
        start, start_cpu = time.perf_counter(), time.process_time()
        control.value = value
        elapsed = 1e3 * (time.perf_counter() - start)
        elapsed_cpu = 1e3 * (time.process_time() - start_cpu)
        if i >= warmup:
            samples.append(elapsed)
            cpu.append(elapsed_cpu)
            png_ms.append(transfer.ms)
            png_cpu.append(transfer.cpu_ms)
            frames += transfer.calls
            draws += transfer.draws
            blits += transfer.blits
            patched += transfer.blits and transfer.patches > 0
            if elapsed > worst:
                worst, worst_name = elapsed, name
    del drawing.redraw_background
    png = (float(np.median(png_ms)), float(np.median(png_cpu)))
    steps = max(len(samples), 1)
    parts = [f"{100 * (blits - patched) / steps:.0f}% blits"]
    if patched:
        parts.append(f"{100 * patched / steps:.0f}% with axes drawn again")
    if draws:
        parts.append(f"{100 * draws / steps:.0f}% full draws")
    kept = list(encoding.FRAMES)[-len(samples):] if samples else []
    split = ""
    if kept:
        medians = {part: float(np.median([getattr(f, part) for f in kept]))
                   for part in ("compute", "draw", "encode", "send")}
        largest = max(medians, key=medians.get)
        split = "; a step: " + " · ".join(
            (f"**{k} {v:.1f}**" if k == largest else f"{k} {v:.1f}") for k, v in
            medians.items()) + (f" ms, a frame of {np.median([f.nbytes for f in kept]) / 1e3:.1f}"
                                " kB (medians)")
    return (samples, cpu, png, f"{', '.join(parts)}; {frames / steps:g} frame/step{split}",
            worst_name)


def rows(quick: bool = False, scales: tuple[float, ...] = SCALES) -> list[Row]:
    """One row per explorer, kind of slider and display scale (the explorers made with
    ``PLANAR3R_SCALE`` set as ``make present`` sets it)."""
    out = []
    saved = os.environ.get(SCALE_VARIABLE)
    try:
        for scale in scales:
            os.environ[SCALE_VARIABLE] = f"{scale:g}"
            out += _rows_at(scale, quick)
    finally:
        if saved is None:
            os.environ.pop(SCALE_VARIABLE, None)
        else:
            os.environ[SCALE_VARIABLE] = saved
    return out


def _rows_at(scale: float, quick: bool) -> list[Row]:
    rounds, warmup = (1, 1) if quick else (2, 3)
    out = []
    for entry in NOTEBOOKS:
        label = f"{entry.number} `{entry.explorer.split(':')[1]}`, SCALE {scale:g}"
        try:
            explorer_class = entry.explorer_class()
        except (ImportError, AttributeError) as error:
            out.append(Row(f"{label}: sliders", [], "ms", note=f"not measured: {error}"))
            continue
        start, start_cpu = time.perf_counter(), time.process_time()
        explorer = explorer_class()
        built = 1e3 * (time.perf_counter() - start)
        built_cpu = 1e3 * (time.process_time() - start_cpu)
        connect_as_browser(explorer.fig.canvas)
        explorer.refresh()  # one full frame in the connected state before the steps
        for kind, pattern in KINDS.items():
            names = [n for n in explorer.controls if pattern.fullmatch(n)]
            if not names:
                continue
            samples, cpu, png, how, slowest = measure(explorer, names, rounds, warmup)
            limit = EXCEPTIONS.get((entry.number, kind),
                                   POSE_BUDGET if kind in POSE_KINDS else OTHER_BUDGET)
            budget = Budget(limit, statistic="p90")
            note = (f"{how}; of which PNG encode + send {png[0]:.1f} ms "
                    f"(CPU {png[1]:.1f} ms); slowest step: {slowest}")
            out.append(Row(f"{label}: {kind} ({', '.join(names)})", samples, "ms", budget, note,
                           cpu=cpu))
        out.append(Row(f"{label}: construction and first draw", [built], "ms",
                       note="once per notebook run", cpu=[built_cpu]))
    return out
