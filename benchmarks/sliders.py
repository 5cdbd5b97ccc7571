"""Rows 2: what a slider step costs in each notebook's explorer, from the new value to the frame.

For every explorer in :mod:`planar3r.explorers` and every kind of slider it has (pose, link
lengths, bounds, ...), the benchmark sets ``explorer.controls[name].value`` -- exactly what the
browser does when the slider moves -- and times the call with ``time.perf_counter``. That call
runs the whole callback: the explorer's recomputation, the readout, and the canvas draw, i.e.

- the Agg render (the whole figure, or, for sliders in a layer of animated artists -- see
  :mod:`planar3r.live` --, the cached picture below that layer and the layers from it up,
  blitted), and
- ipympl's ``manager.refresh_all()``: ``canvas.get_diff_image()`` compares the new frame with the
  last one and encodes the difference as a PNG, and ``canvas.send_binary()`` ships it over the
  widget's comm. The benchmark counts these calls (one per step) and reports their time apart.

Before timing, each canvas gets the message a browser sends once it shows the figure
(``initialized``). Until then ipympl 0.10 would also re-encode every frame as a second, full PNG
for the widget's saved snapshot (``_data_url``); :func:`planar3r.live.live_figure` turns that off
from the start, so headless and in a browser a step costs the same. The PNG encoder is
:func:`planar3r.live.png_bytes`. Not included: the comm's trip to the browser and the browser
decoding and painting the PNG.

A step alternates values around the initial one, as a drag does (one slider step at a time, out
and back), cycling through the sliders of the kind.
"""

from __future__ import annotations

import importlib
import re
import time
from dataclasses import dataclass

import ipywidgets as widgets
import numpy as np

from .timing import Budget, Row

#: (notebook, module in planar3r.explorers, class, {kind: budget in ms}); kinds without a budget
#: in the issue are measured and reported all the same.
EXPLORERS = [
    ("01", "workspaces", "WorkspaceExplorer", {"link lengths": 100.0}),
    ("02", "singularities", "SingularityExplorer", {"pose": 50.0}),
    ("03", "surface", "SurfaceExplorer", {"pose": 50.0, "link lengths": 250.0}),
    ("04", "trajectory", "TrajectoryExplorer", {"bounds": 150.0}),
]

#: Kinds of slider, by the controls' names.
KINDS = {
    "pose": re.compile(r"q\d"),
    "link lengths": re.compile(r"l\d"),
    "bounds": re.compile(r"[VA]\d"),
    "goal pose": re.compile(r"x_B|y_B|phi_B"),
    "candidate shown": re.compile(r"show"),
}

#: Slider steps away from the initial value, in the order a drag goes out and back.
DRAG = (1, 2, 3, 2, 1, 0, -1, -2, -3, -2, -1, 0)


@dataclass
class _Transfer:
    """Time spent in ipympl's PNG encode (``get_diff_image``) and send (``send_binary``)."""

    calls: int = 0
    ms: float = 0.0
    cpu_ms: float = 0.0
    draws: int = 0  # full Agg renders of the figure (canvas.draw)
    blits: int = 0  # blitted frames (canvas.blit)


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


def connect_as_browser(canvas) -> None:
    """Send the canvas the message a browser sends once it shows the figure."""
    canvas._handle_message(canvas, {"type": "initialized"}, [])


def _values(control: widgets.ValueWidget) -> list:
    """The values a drag of ``control`` visits, each different from the one before."""
    if isinstance(control, widgets.Dropdown):
        options = [value for _, value in control.options] if isinstance(
            control.options[0], tuple) else list(control.options)
        return options[1:] + options[:1]
    start, step = control.value, control.step
    values, previous = [], start
    for k in DRAG:
        value = start + k * step
        if not control.min <= value <= control.max:
            value = start - k * step  # at an end of the range: drag the other way
        value = min(max(value, control.min), control.max)
        if value != previous:
            values.append(value)
            previous = value
    return values or [start]


def measure(explorer, names: list[str], steps: int,
            warmup: int = 3) -> tuple[list[float], list[float], tuple[float, float], str]:
    """Time ``steps`` slider changes cycling over ``names``; return the wall and CPU times (ms),
    the median PNG encode + send time per step (wall and CPU, ms) and how the steps drew."""
    transfer = _instrument(explorer.fig.canvas)
    plans = {name: _values(explorer.controls[name]) for name in names}
    samples, cpu, png_ms, png_cpu, frames, draws, blits = [], [], [], [], 0, 0, 0
    for i in range(warmup + steps):
        name = names[i % len(names)]
        values = plans[name]
        value = values[(i // len(names)) % len(values)]
        control = explorer.controls[name]
        if control.value == value:
            value = values[(i // len(names) + 1) % len(values)]
        transfer.calls, transfer.ms, transfer.cpu_ms, transfer.draws, transfer.blits = 0, 0, 0, 0, 0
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
    png = (float(np.median(png_ms)), float(np.median(png_cpu)))
    steps = max(steps, 1)
    if draws == 0:
        how = "blit"
    elif blits == 0:
        how = "full draw"
    else:
        how = f"blit, {100 * draws / steps:.0f}% of the steps a full draw"
    return samples, cpu, png, f"{how}; {frames / steps:g} frame/step"


def rows(quick: bool = False) -> list[Row]:
    """One row per explorer and kind of slider."""
    steps, warmup = (3, 1) if quick else (30, 3)
    out = []
    for notebook, module, cls, budgets in EXPLORERS:
        label = f"{notebook} `{cls}`"
        try:
            explorer_class = getattr(importlib.import_module(f"planar3r.explorers.{module}"), cls)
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
            samples, cpu, png, how = measure(explorer, names, steps, warmup)
            budget = Budget(budgets[kind]) if kind in budgets else None
            note = (f"{how}; of which PNG encode + send {png[0]:.1f} ms "
                    f"(CPU {png[1]:.1f} ms)")
            out.append(Row(f"{label}: {kind} ({', '.join(names)})", samples, "ms", budget, note,
                           cpu=cpu))
        out.append(Row(f"{label}: construction and first draw", [built], "ms",
                       note="once per notebook run", cpu=[built_cpu]))
    return out
