"""Rows 4: in a real browser, from a key press on a slider to the figure's new pixels.

Every notebook of :mod:`planar3r.ui.collection` is served as an app, as the browser tests serve it
(:mod:`tests/support/browser.py <support.browser>`: Voila on 127.0.0.1 in an
isolated Jupyter environment, Debian's Chromium headless through Playwright, offline but for
127.0.0.1). On each explorer, every slider (``--quick``: the first one of each kind) gets
:data:`PRESSES` real key presses, one increment at a time in both directions (two steps one way,
two steps back, ...; towards the farther end of the range first), with the answers hidden (as
the app opens) and again with them shown (after a click on ``Show answers``).

Each press is timed **in the page**, so that Playwright's round trips do not count: from the
``keydown`` event's time stamp to the first animation frame (``requestAnimationFrame``) in which
the ipympl canvas's pixels differ from those of the frame before (compared only in frames after
something was drawn on it, so that watching costs the page next to nothing). The next key is
pressed once the kernel reported itself idle and the canvas has been still for
:data:`SETTLE_MS`. Besides, each press records when the new frame's PNG reached ipympl (it turns
it into a blob URL: the comm's round trip, the kernel's callback included, ends there), when the
readout's HTML changed, how long ipympl's own ``canvas.toDataURL()`` took (ipympl 0.10 encodes
its whole canvas as a PNG on every frame it receives), and the kernel's CPU time (the CPU
column).

The servers get this process's environment: ``PLANAR3R_SCALE=1.5 python -m benchmarks --only
browser`` measures the figures as ``make present`` draws them by default (the rows say so).

Goals (issue #14): median <= 100 ms and 90th percentile <= 150 ms for every explorer; the row's
budget is the p90 one, and its note says whether the median goal holds.
"""

from __future__ import annotations

import importlib.util
import os
import re
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from planar3r.ui.collection import NOTEBOOKS

from .baseline import REFERENCE_MS
from .timing import Budget, Row

ROOT = Path(__file__).resolve().parents[1]

#: The goals of issue #14, in ms.
MEDIAN_GOAL, P90_GOAL = 100.0, 150.0
#: Key presses per slider, and untimed ones before each slider's (the first frames of a view).
PRESSES, QUICK_PRESSES, WARMUP = 20, 6, 2
#: A press is done when the kernel is idle and the canvas has not changed for this long (ms);
#: or, if no pixel changed, this long after the kernel became idle (the new frame is the same
#: picture: a goal marker moved by less than a pixel, say).
SETTLE_MS, UNCHANGED_MS = 120, 1000
#: A press that the kernel has not answered within this time is counted as lost (ms).
PRESS_TIMEOUT_MS = 15_000

#: Kinds of slider, by the name in their label (``"V1 [deg/s]"`` -> ``V1``).
KINDS = {
    "pose": re.compile(r"q\d"),
    "link lengths": re.compile(r"l\d"),
    "bounds": re.compile(r"[VA]\d"),
    "goal pose": re.compile(r"x_B|y_B|φ_B"),
}

#: Installed before the page's scripts: the key press's time, the frame's arrival, the kernel's
#: idle status, and ipympl's toDataURL time, in ``window.__planar3rKeyToPixels``.
INSTRUMENT = r"""
(() => {
  const st = window.__planar3rKeyToPixels = {
    key: null, pixels: null, frame: null, readout: null, idle: false, idleAt: 0, dataUrlMs: 0,
    lastChange: 0,
  };
  const Socket = window.WebSocket;
  const decoder = new TextDecoder();
  const idle = /"execution_state"\s*:\s*"idle"/;
  window.WebSocket = class extends Socket {
    constructor(...args) {
      super(...args);
      this.addEventListener('message', (event) => {
        if (st.key === null || st.idle) return;
        const data = event.data;
        const text = typeof data === 'string' ? data
          : (data instanceof ArrayBuffer && data.byteLength < 8192 ? decoder.decode(data) : '');
        if (idle.test(text)) { st.idle = true; st.idleAt = performance.now(); }
      });
    }
  };
  const createObjectURL = URL.createObjectURL;
  URL.createObjectURL = function (blob) {
    if (st.key !== null && st.frame === null && blob && blob.type === 'image/png') {
      st.frame = performance.now();
    }
    return createObjectURL.call(URL, blob);
  };
  const toDataURL = HTMLCanvasElement.prototype.toDataURL;
  HTMLCanvasElement.prototype.toDataURL = function (...args) {
    const start = performance.now();
    try { return toDataURL.apply(this, args); }
    finally { if (st.key !== null) st.dataUrlMs += performance.now() - start; }
  };
  window.addEventListener('keydown', (event) => {
    Object.assign(st, {key: event.timeStamp, pixels: null, frame: null, readout: null,
                       idle: false, dataUrlMs: 0});
  }, true);
})();
"""

#: Started on the explorer's canvas and readout: at every animation frame after something was
#: drawn on the canvas (ipympl draws each frame it receives with ``drawImage``), compares the
#: canvas's pixels with those of the last frame compared -- so that frames where nothing was
#: drawn cost nothing -- and notes the first that differ after a key press; notes the readout's
#: first change too.
WATCH = r"""
([canvas, readout]) => {
  const st = window.__planar3rKeyToPixels;
  const context = canvas.getContext('2d');
  let dirty = true, before = null;
  for (const name of ['drawImage', 'putImageData', 'clearRect', 'fillRect']) {
    const draw = context[name];
    context[name] = function (...args) { dirty = true; return draw.apply(this, args); };
  }
  const frame = () => {
    if (dirty) {
      dirty = false;
      const now = performance.now();
      const pixels = new Uint32Array(
        context.getImageData(0, 0, canvas.width, canvas.height).data.buffer);
      let changed = before !== null && pixels.length !== before.length;
      for (let i = 0; !changed && before !== null && i < pixels.length; i++) {
        changed = pixels[i] !== before[i];
      }
      if (changed) {
        st.lastChange = now;
        if (st.key !== null && st.pixels === null) st.pixels = now;
      }
      before = pixels;
    }
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
  new MutationObserver(() => {
    if (st.key !== null && st.readout === null) st.readout = performance.now();
  }).observe(readout, {childList: true, subtree: true, characterData: true});
}
"""

SETTLED = f"""() => {{
  const st = window.__planar3rKeyToPixels, now = performance.now();
  return st.idle && (st.pixels !== null ? now - st.lastChange > {SETTLE_MS}
                                        : now - st.idleAt > {UNCHANGED_MS});
}}"""


@dataclass(frozen=True)
class Press:
    """One key press, times in ms from the ``keydown`` event: new pixels on screen (None: the
    new frame showed the same picture), the frame's PNG received by ipympl, the readout changed
    (None: it did not); ipympl's toDataURL time and the kernel's CPU time for the press, ms."""

    slider: str
    key: str
    pixels: float | None
    frame: float | None
    readout: float | None
    data_url: float
    kernel_cpu: float


def _support():
    """The browser tests' set-up (``tests/support/browser.py``), imported as pytest
    imports it (``tests/`` on the path, package ``browser``)."""
    tests = str(ROOT / "tests")
    if tests not in sys.path:
        sys.path.insert(0, tests)
    from support import browser as browser_support

    return browser_support


def _kind(label: str) -> str:
    name = label.split(" [")[0]
    return next((kind for kind, pattern in KINDS.items() if pattern.fullmatch(name)), "other")


def cpu_ms(marker: str) -> float:
    """CPU time (ms) of every process whose command line holds ``marker`` (the kernels of one
    Voila: their connection files' folder), all threads, from ``/proc/<pid>/task/*/schedstat``
    (nanoseconds; Linux). 0 where that is not available."""
    total = 0
    for entry in Path("/proc").glob("[0-9]*"):
        try:
            if marker not in (entry / "cmdline").read_bytes().decode(errors="replace"):
                continue
            for task in (entry / "task").iterdir():
                total += int((task / "schedstat").read_text().split()[0])
        except (OSError, ValueError, IndexError):
            continue
    return total / 1e6


class KeyToPixels:
    """One explorer in a page, watched by :data:`INSTRUMENT` and :data:`WATCH`; ``marker`` finds
    its kernel's process (:func:`cpu_ms`)."""

    def __init__(self, page, scope, marker: str = ""):
        self.page, self.scope, self.marker = page, scope, marker
        self.canvas = scope.locator(".jupyter-matplotlib-canvas-div canvas").first
        self.readout = scope.locator(".jupyter-matplotlib + .widget-html .widget-html-content")

    def start(self) -> None:
        self.canvas.wait_for(state="visible")
        self.page.wait_for_function("c => c.width > 0", arg=self.canvas.element_handle())
        self.readout.wait_for(state="visible")
        self.page.evaluate(WATCH, [self.canvas.element_handle(), self.readout.element_handle()])

    def sliders(self) -> list[str]:
        return [s.strip() for s in self.scope.locator(".widget-slider .widget-label")
                .all_inner_texts()]

    def handle(self, label: str):
        text = self.page.locator(".widget-label").filter(
            has_text=re.compile(rf"^{re.escape(label)}$"))
        return self.scope.locator(".widget-slider").filter(has=text).locator(".noUi-handle")

    def keys(self, label: str, n: int) -> list[str]:
        """``n`` keys moving the slider one increment at a time, two one way and two back,
        starting towards the farther end of its range."""
        handle = self.handle(label)
        low, high, now = (float(handle.get_attribute(f"aria-value{a}"))
                          for a in ("min", "max", "now"))
        first, second = ("ArrowRight", "ArrowLeft") if high - now >= now - low else \
            ("ArrowLeft", "ArrowRight")
        return [first if (k // 2) % 2 == 0 else second for k in range(n)]

    def press(self, label: str, key: str) -> Press | None:
        """Press ``key`` on the focused slider ``label``; its times once settled (None if the
        kernel did not answer in time)."""
        cpu = cpu_ms(self.marker) if self.marker else 0.0
        self.page.keyboard.press(key)
        try:
            self.page.wait_for_function(SETTLED, polling=20, timeout=PRESS_TIMEOUT_MS)
        except Exception:  # noqa: BLE001 - Playwright's TimeoutError: a press lost
            return None
        cpu = (cpu_ms(self.marker) - cpu) if self.marker else 0.0
        st = self.page.evaluate("() => window.__planar3rKeyToPixels")

        def since(t):
            return None if t is None else t - st["key"]

        return Press(label, key, since(st["pixels"]), since(st["frame"]), since(st["readout"]),
                     st["dataUrlMs"], cpu)

    def drag(self, label: str, n: int, warmup: int = WARMUP) -> tuple[list[Press], int]:
        """``warmup`` untimed and ``n`` timed presses on slider ``label``; the presses and how
        many the kernel did not answer."""
        self.handle(label).focus()
        presses, lost = [], 0
        for k, key in enumerate(self.keys(label, warmup + n)):
            result = self.press(label, key)
            if k < warmup:
                continue
            if result is None:
                lost += 1
            else:
                presses.append(result)
        return presses, lost

    def show_answers(self) -> None:
        """Click ``Show answers``; until the toggle reads ``Hide answers`` and the figure has
        been redrawn."""
        buttons = self.scope.locator("button.widget-toggle-button")
        buttons.filter(has_text=re.compile(r"^Show answers$")).click()
        buttons.filter(has_text=re.compile(r"^Hide answers$")).wait_for()
        self.page.wait_for_timeout(1000)


def _median(values) -> float:
    values = [v for v in values if v is not None]
    return float(np.median(values)) if values else float("nan")


def _row(label: str, mode: str, presses: list[Press], lost: int, sliders: list[str]) -> Row:
    changed = [p for p in presses if p.pixels is not None]
    samples = [p.pixels for p in changed]
    median = _median(samples)
    by_slider = {s: _median([p.pixels for p in changed if p.slider == s]) for s in sliders}
    measured = [s for s in sliders if by_slider[s] == by_slider[s]]
    slowest = max(measured, key=lambda s: by_slider[s]) if measured else "—"
    received = [p for p in changed if p.frame is not None]
    scale = os.environ.get("PLANAR3R_SCALE", "").strip()
    # the goal, like the budgets, judged on the multiple of the run's baseline b
    b = float(os.environ.get("PLANAR3R_BASELINE_MS", REFERENCE_MS))
    goal = MEDIAN_GOAL / REFERENCE_MS
    parts = [f"median goal ≤ {goal:.3g} b ({MEDIAN_GOAL:g} ms at b = {REFERENCE_MS} ms): "
             + ("yes" if median / b <= goal else "**no**"),
             *([f"figures and readouts at PLANAR3R_SCALE={scale}"] if scale else []),
             f"±1 increment on {', '.join(sliders)}",
             f"frame received {_median([p.frame for p in received]):.0f} ms (the kernel's CPU "
             f"{_median([p.kernel_cpu for p in changed]):.0f} ms), then decoded and drawn "
             f"{_median([p.pixels - p.frame for p in received]):.0f} ms",
             f"ipympl's toDataURL {_median([p.data_url for p in changed]):.1f} ms",
             "CPU column: the kernel's, per press"]
    readout = _median([p.readout for p in changed])
    if readout == readout:  # not nan
        parts.append(f"readout changed {readout:.0f} ms")
    if measured:
        parts.append(f"slowest slider: {slowest} ({by_slider[slowest]:.0f} ms)")
    unchanged = {s: sum(p.pixels is None for p in presses if p.slider == s) for s in sliders}
    if any(unchanged.values()):
        parts.append("same picture after " + ", ".join(
            f"{n} of the presses on {s}" for s, n in unchanged.items() if n))
    if lost:
        parts.append(f"**{lost} presses unanswered within {PRESS_TIMEOUT_MS / 1000:g} s**")
    return Row(f"{label}: browser key → pixels, answers {mode}", samples, "ms",
               Budget(P90_GOAL, statistic="p90"), "; ".join(parts),
               cpu=[p.kernel_cpu for p in changed if p.kernel_cpu > 0])


def open_explorer(watch, server, entry) -> KeyToPixels:
    """Notebook ``entry`` as an app in the page of ``watch``, instrumented, its explorer
    watched."""
    page = watch.page
    page.add_init_script(INSTRUMENT)
    page.goto(server.url(f"voila/render/{entry.filename}"))
    scope = page.locator(".jp-OutputArea-output").filter(
        has=page.locator(".jupyter-matplotlib")).last
    # the kernels' command lines name their connection files in that folder (Voila's own names
    # the folder alone)
    view = KeyToPixels(page, scope, f"{server.kernel_marker}/" if server.kernel_marker else "")
    view.start()
    return view


def measure(browser, server, entry, presses: int, quick: bool,
            warmup: int = WARMUP) -> list[Row]:
    """The rows of one notebook: answers hidden (as the app opens), then shown; ``presses``
    timed presses per slider after ``warmup`` untimed ones."""
    label = f"{entry.number} `{entry.explorer.split(':')[1]}`"
    watch = _support().PageWatch(browser)
    try:
        view = open_explorer(watch, server, entry)
        sliders = view.sliders()
        if quick:
            first: dict[str, str] = {}
            for s in sliders:
                first.setdefault(_kind(s), s)
            sliders = list(first.values())
        out = []
        for mode in ("hidden", "shown"):
            if mode == "shown":
                view.show_answers()
            results, lost = [], 0
            for slider in sliders:
                done, missed = view.drag(slider, presses, warmup)
                results += done
                lost += missed
            out.append(_row(label, mode, results, lost, sliders))
        errors = watch.js_errors + watch.kernel_errors
        if errors:
            out.append(Row(f"{label}: browser errors", [], "ms", note=f"**{errors[:3]}**"))
        return out
    finally:
        watch.close()


def rows(quick: bool = False) -> list[Row]:
    """Two rows per explorer (answers hidden, shown); one unmeasured row saying why when there
    is no browser to drive."""
    support = _support()
    if importlib.util.find_spec("playwright") is None or support.chromium_executable() is None:
        return [Row("browser key → pixels", [], "ms", Budget(P90_GOAL, statistic="p90"),
                    note="not measured: " + support.HOW_TO_GET_CHROMIUM)]
    presses = QUICK_PRESSES if quick else PRESSES
    out = []
    with support.collection_in_chromium("planar3r-bench-browser-") as (server, browser):
        for entry in NOTEBOOKS:
            start = time.perf_counter()
            out += measure(browser, server, entry, presses, quick)
            print(f"browser: {entry.number} measured in {time.perf_counter() - start:.0f} s",
                  file=sys.stderr)
    return out
