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
it into a blob URL), how long ipympl's own ``canvas.toDataURL()`` took (ipympl 0.10 snapshots
its canvas on every frame it receives, unless the explorer's page script answers it:
:data:`planar3r.ui.frames.FRAME_SCRIPT`), when the decoded frame was drawn (the image's
``onload``), when the readout's HTML changed, and the kernel's CPU time (the CPU column).

**Where a frame's time goes.** After each slider's presses the benchmark asks the page's kernel
(a second client on its connection file, a silent request) for the cost of the frames it sent
(:data:`planar3r.ui.frames.FRAMES`: when the change began and the frame left, its compute, draw,
encode and send), and matches them with the presses by time (both ends read the same clock:
``time.time()`` there, ``performance.timeOrigin + performance.now()`` here). A press is then
split into **input** (key to the kernel's callback: the widget's message through the server),
**compute** (the explorer's update), **draw** (Agg), **encode** (the diff PNG), **send**,
**transfer** (the frame from the kernel to ipympl in the page), **snapshot** (ipympl's
``toDataURL``), **decode** (the PNG decoded) and **paint** (drawn on the canvas, up to the
animation frame that shows it); the rows' notes give the medians, and a profile row per
notebook their sum and the largest part.

Every notebook is measured at ``SCALE`` 1 and at 1.5 (``make present``'s default; ``--scales``),
in a Voila server of each (the kernels' ``PLANAR3R_SCALE``).

Budgets (issue #31), for every slider at reference speed: median <= 50 ms and 90th percentile
<= 80 ms (:class:`benchmarks.timing.EveryGroup`); the rows' median and p90 are over every press.
"""

from __future__ import annotations

import ast
import importlib.util
import json
import re
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from planar3r.ui.collection import NOTEBOOKS

from .timing import EveryGroup, Row

ROOT = Path(__file__).resolve().parents[1]

#: The budgets of issue #31 for every slider, in ms on the reference machine.
MEDIAN_GOAL, P90_GOAL = 50.0, 80.0
#: The display scales measured (``make present``'s default, 1.5, and a notebook's).
SCALES = (1.0, 1.5)
#: The parts of a press, in order (see the module's docstring).
PARTS = ("input", "compute", "draw", "encode", "send", "transfer", "snapshot", "decode",
         "paint")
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
    key: null, keyEpoch: null, pixels: null, frame: null, decoded: null, drawn: null,
    readout: null, idle: false, idleAt: 0, dataUrlMs: 0, lastChange: 0,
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
  // ipympl draws a frame from its image's onload handler: note when it starts (the PNG
  // decoded) and ends (drawn on the canvases), for the first frame after a key press
  const onload = Object.getOwnPropertyDescriptor(HTMLElement.prototype, 'onload');
  Object.defineProperty(HTMLImageElement.prototype, 'onload', {
    configurable: true,
    get() { return onload.get.call(this); },
    set(handler) {
      onload.set.call(this, typeof handler !== 'function' ? handler : function (...args) {
        const first = st.key !== null && st.frame !== null && st.decoded === null;
        if (first) st.decoded = performance.now();
        try { return handler.apply(this, args); }
        finally { if (first) st.drawn = performance.now(); }
      });
    },
  });
  const toDataURL = HTMLCanvasElement.prototype.toDataURL;
  HTMLCanvasElement.prototype.toDataURL = function (...args) {
    const start = performance.now();
    try { return toDataURL.apply(this, args); }
    finally { if (st.key !== null) st.dataUrlMs += performance.now() - start; }
  };
  window.addEventListener('keydown', (event) => {
    Object.assign(st, {key: event.timeStamp, keyEpoch: performance.timeOrigin + event.timeStamp,
                       pixels: null, frame: null, decoded: null, drawn: null, readout: null,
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
    new frame showed the same picture), the frame's PNG received by ipympl, its decoded image's
    ``onload`` begun and ended (the frame drawn), the readout changed (None: it did not);
    ipympl's toDataURL time and the kernel's CPU time for the press, ms; the key's time
    (``time.time()``, s); and the parts of the press (:data:`PARTS`, ms) once matched with the
    kernel's record of its frame (:func:`split`)."""

    slider: str
    key: str
    pixels: float | None
    frame: float | None
    decoded: float | None
    drawn: float | None
    readout: float | None
    data_url: float
    kernel_cpu: float
    key_epoch: float = 0.0
    parts: dict[str, float] | None = None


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


#: Asked of a kernel, silently: the frames its live figures sent since a time.
_FRAMES_EXPRESSION = "__import__('planar3r.ui.frames', fromlist=['frames_json']).frames_json({})"


def kernel_frames(folder: Path, since: float, timeout: float = 10.0) -> list[dict]:
    """The frames (:class:`planar3r.ui.frames.FrameCost` as dicts) that the kernels whose
    connection files are under ``folder`` sent after ``since`` (``time.time()``, s), asked of
    each by a client of its own with a silent request (nothing in the page's outputs)."""
    import zmq
    from jupyter_client import BlockingKernelClient

    found: list[dict] = []
    # a context of this call's own, destroyed at its end: the connection files of kernels shut
    # down meanwhile stay behind, and sockets left to the shared context would pile up there
    # (zmq's limit of 1023 per context, reached over a whole benchmark run)
    context = zmq.Context()
    for connection in sorted(folder.glob("**/kernel-*.json")):
        client = BlockingKernelClient(connection_file=str(connection), context=context)
        try:
            client.load_connection_file()
            # the shell channel alone: no heartbeat thread, nothing on IOPub to read
            client.start_channels(iopub=False, stdin=False, hb=False, control=False)
            msg_id = client.execute("", silent=True, store_history=False,
                                    user_expressions={"f": _FRAMES_EXPRESSION.format(since)})
            deadline = time.monotonic() + timeout
            while time.monotonic() < deadline:
                reply = client.get_shell_msg(timeout=max(0.1, deadline - time.monotonic()))
                if reply["parent_header"].get("msg_id") == msg_id:
                    value = reply["content"].get("user_expressions", {}).get("f", {})
                    text = value.get("data", {}).get("text/plain")
                    if text:
                        found += json.loads(ast.literal_eval(text))
                    break
        except Exception:  # noqa: BLE001 -- a kernel shut down meanwhile: nothing to ask
            pass
        finally:
            client.stop_channels()
    context.destroy(linger=0)
    return sorted(found, key=lambda f: f["start"])


def split(press: Press, frames: list[dict]) -> Press:
    """``press`` with its parts (:data:`PARTS`, ms), from the first frame whose change began
    after its key (a few ms of clock reading allowed) and before its pixels; as it was if no
    frame matches or the page missed a time."""
    if press.pixels is None or press.frame is None or press.decoded is None:
        return press
    key = press.key_epoch
    frame = next((f for f in frames if key - 0.002 <= f["start"] <= key + press.pixels / 1e3),
                 None)
    if frame is None:
        return press
    arrived = key + press.frame / 1e3
    parts = {"input": 1e3 * (frame["start"] - key), "compute": frame["compute"],
             "draw": frame["draw"], "encode": frame["encode"], "send": frame["send"],
             "transfer": 1e3 * (arrived - frame["sent"]), "snapshot": press.data_url,
             "decode": press.decoded - press.frame - press.data_url,
             "paint": press.pixels - press.decoded}
    return replace(press, parts=parts)


class KeyToPixels:
    """One explorer in a page, watched by :data:`INSTRUMENT` and :data:`WATCH`; ``marker`` finds
    its kernel's process (:func:`cpu_ms`), ``kernels`` the kernels' connection files
    (:func:`kernel_frames`)."""

    def __init__(self, page, scope, marker: str = "", kernels: Path | None = None):
        self.page, self.scope, self.marker, self.kernels = page, scope, marker, kernels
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

        return Press(label, key, since(st["pixels"]), since(st["frame"]), since(st["decoded"]),
                     since(st["drawn"]), since(st["readout"]), st["dataUrlMs"], cpu,
                     st["keyEpoch"] / 1e3)

    def drag(self, label: str, n: int, warmup: int = WARMUP) -> tuple[list[Press], int]:
        """``warmup`` untimed and ``n`` timed presses on slider ``label``, each split into its
        parts (:func:`split`) with the kernel's record of its frame; the presses and how many
        the kernel did not answer."""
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
        if self.kernels is not None and presses:
            frames = kernel_frames(self.kernels, presses[0].key_epoch - 1.0)
            presses = [split(p, frames) for p in presses]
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


def profile(presses: list[Press]) -> dict[str, float]:
    """The median of each part (:data:`PARTS`, ms) over the presses split into parts."""
    split_ = [p.parts for p in presses if p.parts]
    return {part: _median([parts[part] for parts in split_]) for part in PARTS} if split_ \
        else {}


def describe_profile(parts: dict[str, float]) -> str:
    """``'input 4 · compute 1 · ... ms (medians)'``, the largest part in bold."""
    if not parts:
        return "no press matched with its frame's record in the kernel"
    largest = max(parts, key=lambda part: parts[part])
    return " · ".join((f"**{part} {value:.1f}**" if part == largest else f"{part} {value:.1f}")
                      for part, value in parts.items()) + " ms (medians)"


def _row(label: str, mode: str, presses: list[Press], lost: int, sliders: list[str],
         scale: float) -> Row:
    changed = [p for p in presses if p.pixels is not None]
    samples = [p.pixels for p in changed]
    by_slider = {s: [p.pixels for p in changed if p.slider == s] for s in sliders}
    medians = {s: _median(v) for s, v in by_slider.items()}
    measured = [s for s in sliders if medians[s] == medians[s]]
    slowest = max(measured, key=lambda s: float(np.percentile(by_slider[s], 90))) \
        if measured else "—"
    received = [p for p in changed if p.frame is not None]
    parts = [f"SCALE={scale:g}", f"±1 increment on {', '.join(sliders)}",
             f"where a press goes: {describe_profile(profile(changed))}",
             f"frame received {_median([p.frame for p in received]):.0f} ms (the kernel's CPU "
             f"{_median([p.kernel_cpu for p in changed]):.0f} ms), then decoded and drawn "
             f"{_median([p.pixels - p.frame for p in received]):.0f} ms",
             "CPU column: the kernel's, per press"]
    readout = _median([p.readout for p in changed])
    if readout == readout:  # not nan
        parts.append(f"readout changed {readout:.0f} ms")
    if measured:
        worst = by_slider[slowest]
        parts.append(f"slowest slider: {slowest} (median {np.median(worst):.0f} ms, p90 "
                     f"{np.percentile(worst, 90):.0f} ms)")
        # the budget is on every slider's median too: the one nearest it, when not the same
        highest = max(measured, key=lambda s: medians[s])
        if highest != slowest:
            parts.append(f"highest median: {highest} ({medians[highest]:.0f} ms)")
    unchanged = {s: sum(p.pixels is None for p in presses if p.slider == s) for s in sliders}
    if any(unchanged.values()):
        parts.append("same picture after " + ", ".join(
            f"{n} of the presses on {s}" for s, n in unchanged.items() if n))
    if lost:
        parts.append(f"**{lost} presses unanswered within {PRESS_TIMEOUT_MS / 1000:g} s**")
    return Row(f"{label}: browser key → pixels, SCALE {scale:g}, answers {mode}", samples, "ms",
               EveryGroup(MEDIAN_GOAL, P90_GOAL), "; ".join(parts),
               cpu=[p.kernel_cpu for p in changed if p.kernel_cpu > 0],
               groups={s: v for s, v in by_slider.items() if v})


def _profile_row(label: str, presses: list[Press], scale: float) -> Row:
    """Where a press's time goes in one notebook's app (answers hidden and shown): the parts'
    medians, their sum as the row's samples (each press's)."""
    split_ = [p for p in presses if p.parts]
    return Row(f"{label}: where a press's time goes, SCALE {scale:g}",
               [sum(p.parts.values()) for p in split_], "ms",
               note=f"{describe_profile(profile(split_))}; their sum per press in the time "
                    "columns (the key → pixels time, split); input = key to the kernel's "
                    "callback, transfer = the frame from the kernel to ipympl, snapshot = "
                    "ipympl's toDataURL, decode = the PNG decoded, paint = drawn and shown")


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
    view = KeyToPixels(page, scope, f"{server.kernel_marker}/" if server.kernel_marker else "",
                       Path(server.kernel_marker) if server.kernel_marker else None)
    view.start()
    return view


def measure(browser, server, entry, presses: int, quick: bool,
            warmup: int = WARMUP, scale: float = 1.0) -> list[Row]:
    """The rows of one notebook: answers hidden (as the app opens), then shown, and where the
    presses' time went; ``presses`` timed presses per slider after ``warmup`` untimed ones.
    ``scale`` is the server's ``PLANAR3R_SCALE`` (for the rows' names)."""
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
        out, everything = [], []
        for mode in ("hidden", "shown"):
            if mode == "shown":
                view.show_answers()
            results, lost = [], 0
            for slider in sliders:
                done, missed = view.drag(slider, presses, warmup)
                results += done
                lost += missed
            out.append(_row(label, mode, results, lost, sliders, scale))
            everything += results
        out.append(_profile_row(label, everything, scale))
        errors = watch.js_errors + watch.kernel_errors
        if errors:
            out.append(Row(f"{label}: browser errors", [], "ms", note=f"**{errors[:3]}**"))
        return out
    finally:
        watch.close()


def rows(quick: bool = False, scales: tuple[float, ...] = SCALES) -> list[Row]:
    """Three rows per explorer and scale (answers hidden, shown, the profile); one unmeasured
    row saying why when there is no browser to drive."""
    support = _support()
    if importlib.util.find_spec("playwright") is None or support.chromium_executable() is None:
        return [Row("browser key → pixels", [], "ms", EveryGroup(MEDIAN_GOAL, P90_GOAL),
                    note="not measured: " + support.HOW_TO_GET_CHROMIUM)]
    presses = QUICK_PRESSES if quick else PRESSES
    out = []
    for scale in scales:
        with support.collection_in_chromium("planar3r-bench-browser-", scale=scale) as (
                server, browser):
            for entry in NOTEBOOKS:
                start = time.perf_counter()
                out += measure(browser, server, entry, presses, quick, scale=scale)
                print(f"browser: {entry.number} at SCALE {scale:g} measured in "
                      f"{time.perf_counter() - start:.0f} s", file=sys.stderr)
    return out
