"""``make present`` as the room sees it: started as an instructor would (on a free port), its
printed addresses read back, and pages timed from the address typed to a live slider.

Shared by the browser tests (``test_present_room.py``) and the benchmark's time-to-interactive
rows (``benchmarks/present.py``), so that both measure the same thing with the same browser
set-up (:mod:`support.browser`): Debian's Chromium driven by Playwright, offline but for
127.0.0.1.

A page is **live** when a key press on a slider changes both the figure's pixels and the
readout. Its **time to interactive** runs from the moment its address is asked for to that
change, the key being pressed as soon as the slider, a drawn figure and a readout are shown.
"""

from __future__ import annotations

import functools
import importlib.util
import re
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

from support import pace
from support.browser import (
    ROOT,
    SERVER_START_TIMEOUT,
    Server,
    popen_server,
    short_kernel_folder,
    timing,
)

#: For each notebook, a slider whose key press changes the figure and the readout, and the key.
LIVE_SLIDER = {
    "01": ("l3 [m]", "ArrowRight"),
    "02": ("q2 [deg]", "ArrowRight"),
    "03": ("l3 [m]", "ArrowRight"),
    "04": ("V1 [deg/s]", "ArrowLeft"),
}

#: What present.py prints: an address and who may use it; its "ready" line; Voila's kernels.
URL_LINE = re.compile(r"^\s+(http://\S+)\s+\((the room|this machine(?: only)?)\)\s*$", re.M)
READY_LINE = re.compile(r"^present: ready, (\d+) kernels? warm", re.M)
KERNEL_STARTED = re.compile(r"Kernel started: ([0-9a-f-]{36})")
KERNEL_USED = re.compile(r"Using pre-heated kernel: ([0-9a-f-]{36})")
KERNEL_SHUT_DOWN = re.compile(r"Kernel shutdown: ([0-9a-f-]{36})")


@functools.cache
def present_tool():
    """``tools/present.py`` as a module (it is a script, not part of the package)."""
    spec = importlib.util.spec_from_file_location("present_tool", ROOT / "tools" / "present.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@dataclass
class Present(Server):
    """A running ``make present``: the addresses it printed, by who may use them."""

    urls: list[tuple[str, str]] = field(default_factory=list)

    def log_text(self) -> str:
        return self.log.read_text(errors="replace")

    def local_url(self) -> str:
        """The printed address for this machine (token included, if any)."""
        for url, who in self.urls:
            if who.startswith("this machine"):
                return url
        raise AssertionError(f"no address for this machine among {self.urls}")

    def wait_for(self, pattern: re.Pattern, timeout: float = SERVER_START_TIMEOUT,
                 count: int = 1) -> re.Match:
        """Until the log holds ``count`` matches of ``pattern``; the last one."""
        deadline = time.monotonic() + timeout
        while True:
            matches = list(pattern.finditer(self.log_text()))
            if len(matches) >= count:
                return matches[count - 1]
            if self.process.poll() is not None:
                raise RuntimeError(f"make present exited with {self.process.returncode}:\n"
                                   f"{self.log_tail()}")
            if time.monotonic() > deadline:
                raise RuntimeError(timing(f"no {pattern.pattern!r} after {timeout:.0f} s")
                                   + f":\n{self.log_tail()}")
            time.sleep(0.1)

    def wait_ready(self, path: str = "", timeout: float = SERVER_START_TIMEOUT) -> None:
        """Until present.py says every preheated kernel ran the notebook."""
        self.wait_for(READY_LINE, timeout)

    def kernels_started(self) -> list[str]:
        return KERNEL_STARTED.findall(self.log_text())

    def pool_waiting(self) -> list[str]:
        """The kernels waiting in the pool: started, not used by a page, not shut down."""
        log = self.log_text()
        return [k for k in KERNEL_STARTED.findall(log)
                if k not in KERNEL_USED.findall(log) + KERNEL_SHUT_DOWN.findall(log)]

    def wait_pool_warm(self, timeout: float = SERVER_START_TIMEOUT) -> None:
        """Until the pool is full again (as many kernels waiting as the "ready" line said: Voila
        starts a replacement about a second after a page took one) and every kernel waiting
        has run the notebook, e.g. the one that replaced a kernel a page took."""
        deadline = time.monotonic() + timeout
        pool = int(self.wait_for(READY_LINE, timeout).group(1))
        while len(self.pool_waiting()) < pool:
            if time.monotonic() > deadline:
                raise RuntimeError(timing(
                    f"the pool holds {len(self.pool_waiting())} kernels, not {pool}, after "
                    f"{timeout:.0f} s") + f":\n{self.log_tail()}")
            time.sleep(0.1)
        waiting = self.pool_waiting()
        base = f"http://127.0.0.1:{self.port}/"
        left = max(1.0, deadline - time.monotonic())
        if not present_tool().wait_until_warm(base, self.token or None, waiting, left):
            raise RuntimeError(timing(f"the pool's kernels {waiting} not warm after "
                                      f"{timeout:.0f} s"))


def start_present(nb: str, env: dict[str, str], logdir: Path, *make_vars: str,
                  port: int, wait_urls: bool = True) -> Present:
    """``make present NB=nb PORT=port *make_vars`` from the repository's root, in its own process
    group, its kernels' connection files in a folder of their own (so that :meth:`Server.stop`
    finds what is left of them; with a short path, as their ipc sockets are made there);
    returns once it printed its addresses (unless ``wait_urls`` is False)."""
    kernels = short_kernel_folder()
    log = logdir / f"present-{nb}-{port}.log"
    extra = [v for v in make_vars if v.startswith("VOILA_ARGS=")]
    voila_args = " ".join([f"--Voila.connection_dir_root={kernels}",
                           *(v.removeprefix("VOILA_ARGS=") for v in extra)])
    argv = ["make", "-s", "-o", ".venv/bin/.installed", "present", f"NB={nb}", f"PORT={port}",
            *(v for v in make_vars if v not in extra), f"VOILA_ARGS={voila_args}"]
    with open(log, "wb") as out:
        process = popen_server(argv, cwd=ROOT, env=env, stdout=out, stderr=subprocess.STDOUT,
                               stdin=subprocess.DEVNULL)
    server = Present("make present", port, "", process, log, kernel_marker=str(kernels),
                     owns_kernel_folder=True)
    if wait_urls:
        try:
            server.wait_for(re.compile(r"^=+\n(?:.*\n)*?=+$", re.M))  # the whole banner
        except BaseException:
            server.stop()
            raise
        server.urls = URL_LINE.findall(server.log_text())
        token = re.search(r"[?&]token=([^&\s]+)", server.urls[0][0]) if server.urls else None
        server.token = token.group(1) if token else ""
    return server


def present_env(env: dict[str, str]) -> dict[str, str]:
    """The servers' isolated environment, with ``make``'s own variables that would leak into
    ``make present`` from a calling ``make test`` (MAKEFLAGS and friends) removed."""
    return {k: v for k, v in env.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}


def slider_scope(page, slider: str):
    """The output of the explorer (an ipympl figure with sliders) that has the slider ``slider``."""
    label = page.locator(".widget-slider .widget-label").filter(
        has_text=re.compile(rf"^{re.escape(slider)}$"))
    return page.locator(".jp-OutputArea-output").filter(
        has=page.locator(".jupyter-matplotlib")).filter(has=label).last


#: In every document of the page (an init script, before the page's own): times, in the page's
#: own clock (``performance.now()``), of what a person sees. ``watch(slider)`` starts looking at
#: the explorer that has that slider, at every animation frame: ``shownAt``, the first frame in
#: which its slider's handle was laid out, its figure drawn and its readout printed; after a key
#: press (``key``, the ``keydown`` event's time stamp), ``pixelsAt``, the first frame whose canvas
#: pixels differ from those of the frame before the key (compared only in frames after something
#: was drawn on the canvas, so that looking costs the page next to nothing), and ``readoutAt``,
#: the first in which the readout's text differs from the one at the key. ``missing`` says what
#: the explorer still lacks. ``timeOrigin`` turns these into the clock of the machine.
LIVE_SCRIPT = r"""
(() => {
  if (window.__planar3rLive) return;
  const st = window.__planar3rLive = {timeOrigin: performance.timeOrigin};
  const reset = () => Object.assign(st, {shownAt: null, key: null, pixelsAt: null,
                                         readoutAt: null, missing: 'not looked at yet'});
  reset();
  // a canvas something was drawn on since it was last compared
  const dirty = new WeakSet();
  const proto = CanvasRenderingContext2D.prototype;
  for (const name of ['drawImage', 'putImageData', 'clearRect', 'fillRect']) {
    const draw = proto[name];
    proto[name] = function (...args) { dirty.add(this.canvas); return draw.apply(this, args); };
  }
  let slider = null, handle = null, canvas = null, readout = null, before = null;
  let textAtKey = null;
  const find = () => {
    const outputs = [...document.querySelectorAll('.jp-OutputArea-output')].filter(out =>
      out.querySelector('.jupyter-matplotlib') && [...out.querySelectorAll(
        '.widget-slider .widget-label')].some(l => l.textContent.trim() === slider));
    const out = outputs[outputs.length - 1];
    if (!out) { st.missing = 'no explorer output with that slider'; return false; }
    const label = [...out.querySelectorAll('.widget-slider .widget-label')].find(
      l => l.textContent.trim() === slider);
    handle = label.closest('.widget-slider').querySelector('.noUi-handle');
    canvas = out.querySelector('.jupyter-matplotlib-canvas-div canvas');
    // the readout is the HTML widget beside the figure (the solution panels are HTML too)
    readout = out.querySelector('.jupyter-matplotlib + .widget-html .widget-html-content');
    st.missing = [
      !(handle && handle.getBoundingClientRect().width > 0) && 'slider handle not laid out',
      !(canvas && canvas.width > 0) && 'no drawn canvas',
      !(readout && readout.textContent.trim()) && 'empty readout'].filter(Boolean).join(', ');
    return !st.missing;
  };
  const pixels = () => new Uint32Array(canvas.getContext('2d').getImageData(
    0, 0, canvas.width, canvas.height).data.buffer);
  const differ = (a, b) => {
    if (a.length !== b.length) return true;
    for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return true;
    return false;
  };
  const frame = (now) => {
    if (st.shownAt === null) {
      // shown: the slider takes the keyboard's focus, as a person's click or Tab gives it
      if (find()) { st.shownAt = now; before = pixels(); dirty.delete(canvas); handle.focus(); }
    } else if (dirty.has(canvas)) {
      dirty.delete(canvas);
      const seen = pixels();
      if (st.key !== null && st.pixelsAt === null && differ(seen, before)) st.pixelsAt = now;
      if (st.key === null) before = seen;  // the picture the key press is to change
    }
    if (st.key !== null && st.readoutAt === null && readout.textContent !== textAtKey) {
      st.readoutAt = now;
    }
    requestAnimationFrame(frame);
  };
  st.focused = () => handle !== null && document.activeElement === handle;
  st.focus = () => handle.focus();
  st.watch = (name) => {
    const running = slider !== null;
    reset(); slider = name;
    if (!running) requestAnimationFrame(frame);
  };
  window.addEventListener('keydown', (event) => {
    if (st.shownAt !== null && st.key === null) {
      st.key = event.timeStamp; textAtKey = readout.textContent;
    }
  }, true);
})();
"""


class LiveProbe:
    """One page, from its address to a live slider, watched without blocking (so that many pages
    load at once while one script looks at each in turn): :meth:`step` until :attr:`live_s`.

    The page is sent to ``url`` by script, which returns at once: probes made one after the
    other ask for their pages within milliseconds, as a class clicking a link together does.
    Without ``url`` the page stays where it is (to check that a page shown is still live).

    What the page shows is timed in the page (:data:`LIVE_SCRIPT`, at its animation frames), so
    that how often this script looks does not count. Times are seconds from :attr:`start` (when
    the address was asked for, or the probe made): :attr:`shown_s` when the slider, a drawn
    figure and a readout were there (the slider then has the focus, and the key is pressed as
    soon as this script sees it: at most a few tens of ms later when it watches one page), and
    :attr:`live_s` when, after the key, the figure's pixels and the readout had both changed.
    """

    def __init__(self, watch, url: str | None, slider: str, key: str):
        self.watch, self.page, self.slider, self.key = watch, watch.page, slider, key
        self.shown_s: float | None = None
        self.live_s: float | None = None
        #: What the page lacked when last looked at, while the slider was not shown.
        self.missing = "not looked at yet"
        self._pressed = False
        self._watching = False
        watch.context.add_init_script(LIVE_SCRIPT)  # once per document: it checks
        self.start = time.monotonic()
        self._epoch = time.time()  # the same instant on the page's clock (its timeOrigin)
        if url is not None:  # else: the page already shown, e.g. to check it is still live
            # the document left behind is marked, so that only the new one is watched
            self.page.evaluate(
                "url => { window.__planar3rLeft = true; window.location.href = url; }", url)
        else:
            self.page.evaluate(LIVE_SCRIPT)
            self._watch()

    def _watch(self) -> bool:
        from playwright.sync_api import Error

        try:
            self._watching = self.page.evaluate(
                "s => { const st = window.__planar3rLive;"
                " if (!st || window.__planar3rLeft) return false; st.watch(s); return true; }",
                self.slider)
        except Error:  # still navigating: no document to look at yet
            self._watching = False
        return self._watching

    def _state(self) -> dict | None:
        from playwright.sync_api import Error

        try:
            return self.page.evaluate(
                "() => { const st = window.__planar3rLive; return st && {shownAt: st.shownAt,"
                " key: st.key, pixelsAt: st.pixelsAt, readoutAt: st.readoutAt,"
                " missing: st.missing, timeOrigin: st.timeOrigin, focused: st.focused()}; }")
        except Error:  # still navigating: no document to look at yet
            return None

    def _seconds(self, state: dict, at: float) -> float:
        """A time of the page's clock, in seconds from :attr:`start`."""
        return (state["timeOrigin"] + at) / 1000.0 - self._epoch

    def step(self) -> bool:
        """Look once (a fraction of a second at most); press the key once the slider is shown.
        True once the page is live."""
        if self.live_s is not None:
            return True
        if not self._watching and not self._watch():
            self.missing = "no document yet"
            return False
        state = self._state()
        if state is None:
            self.missing = "no document yet"
            return False
        self.missing = state["missing"]
        if state["shownAt"] is None:
            return False
        self.shown_s = self._seconds(state, state["shownAt"])
        if not self._pressed:
            self._pressed = True
            if not state["focused"]:  # the page took the focus away since it was shown
                self.page.evaluate("() => window.__planar3rLive.focus()")
            self.page.keyboard.press(self.key)
            return False
        if state["pixelsAt"] is not None and state["readoutAt"] is not None:
            self.live_s = self._seconds(state, max(state["pixelsAt"], state["readoutAt"]))
        return self.live_s is not None

    def wait_shown(self, timeout: float) -> None:
        """Wait in the page (at its animation frames) until the slider is shown, at most
        ``timeout`` s; at once if it is, or the probe does not watch the page yet."""
        from playwright.sync_api import Error

        if not self._watching or self._pressed or timeout <= 0:
            time.sleep(0.02)
            return
        try:
            self.page.wait_for_function(
                "() => window.__planar3rLive && window.__planar3rLive.shownAt !== null",
                polling="raf", timeout=1000 * timeout)
        except Error:  # the deadline, or the document went: step() says which
            pass

    def state(self) -> str:
        if self.live_s is not None:
            return f"live after {self.live_s:.1f} s (shown after {self.shown_s:.1f} s)"
        if self.shown_s is not None:
            return f"shown after {self.shown_s:.1f} s, no change since the key press"
        errors = len(self.watch.js_errors) + len(self.watch.kernel_errors)
        return (f"slider never shown ({self.missing}"
                + (f"; {errors} JavaScript or kernel errors" if errors else "") + ")")


def wait_all_live(probes: list[LiveProbe], timeout: float) -> float:
    """Step every probe in turn until all are live or ``timeout`` s have passed since the first
    started; returns the seconds elapsed."""
    start = min(p.start for p in probes)
    while time.monotonic() - start < timeout:
        if all([p.step() for p in probes]):
            break
        if len(probes) == 1:  # one page: wait in it, so that the key follows its slider at once
            probes[0].wait_shown(timeout - (time.monotonic() - start))
        else:
            time.sleep(0.1)
    return time.monotonic() - start


def time_to_interactive(watch, url: str, slider: str, key: str,
                        timeout: float | None = None) -> LiveProbe:
    """One page, alone: the probe once it is live (or ``timeout`` s passed: 120 s on the
    reference machine, stretched to this one)."""
    probe = LiveProbe(watch, url, slider, key)
    wait_all_live([probe], pace.seconds(120.0) if timeout is None else timeout)
    return probe


#: What Voila's page sends as it unloads (``navigator.sendBeacon``, which Playwright does not
#: report): shut my kernel down; and how the server logs it (or a kernel shut down).
SHUTDOWN_SEEN = re.compile(r"/voila/api/shutdown/[0-9a-f-]{36}|Kernel shutdown: [0-9a-f-]{36}")


def close_page(watch, server: Server | None = None, grace: float = 5.0) -> bool:
    """Close a page as a person closes a tab: its unload handlers run (Voila's asks the server
    to shut the page's kernel down), then its browser context goes -- with ``server``, once the
    server has logged the request or a kernel shut down (at most ``grace`` s on the reference
    machine, stretched), so that the request is not lost with the context. Whether it was
    seen."""
    before = len(SHUTDOWN_SEEN.findall(server.log.read_text(errors="replace"))) if server \
        else 0
    seen = False
    try:
        watch.page.close(run_before_unload=True)
        deadline = time.monotonic() + pace.seconds(grace)
        while server is not None and time.monotonic() < deadline:
            if len(SHUTDOWN_SEEN.findall(server.log.read_text(errors="replace"))) > before:
                seen = True
                break
            time.sleep(0.05)
    finally:
        watch.close()
    return seen
