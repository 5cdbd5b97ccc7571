"""``make present`` for a room (issue #12), driven as an instructor and a class would: the server
exposed with ``IP=0.0.0.0`` makes a token and refuses requests without it, ten pages opened at
once all get a live slider, figures and readouts are drawn ``SCALE`` times larger (within a
projector's window, the page asking nothing of the internet), and the
kernels of closed pages are shut down and those of abandoned ones culled, while those of open
pages and of the pool are kept.

Every server listens on a free port; clients only ever connect through 127.0.0.1, also to the
server that listens on every interface. Timings are printed (``pytest -s``) and asserted only
where the issue sets a limit (ten pages live within 45 s).
"""

from __future__ import annotations

import ipaddress
import math
import re
import socket
import time
import urllib.error
import urllib.parse
import urllib.request

import pytest
from support import pace
from support.browser import (
    ExplorerView,
    PageWatch,
    assert_no_errors_on_page,
    free_port,
)
from support.present import (
    KERNEL_SHUT_DOWN,
    KERNEL_USED,
    LIVE_SLIDER,
    LiveProbe,
    close_page,
    present_env,
    slider_scope,
    start_present,
    time_to_interactive,
    wait_all_live,
)

pytestmark = [pytest.mark.browser, pytest.mark.slow]

#: The issue's limit for ten pages opened at once on a 2-core machine, in seconds, on the
#: reference machine: stretched by this machine's factor (``tests/support/pace.py``).
TEN_PAGES_LIVE_WITHIN = 45.0


def cull_timeout() -> int:
    """The idle timeout the culling test sets, s: 4 s on the reference machine, stretched to
    this one. A kernel handed to a page is culled if the page has not connected to it within
    the timeout, and on a busy machine a page takes longer to load its scripts and connect:
    with 4 s at a factor of 3, a page could lose its kernel before it connected (a page
    without widgets). The culler then looks every that many seconds (``min(60, CULL)``,
    tools/presenter/launch.py)."""
    return max(4, math.ceil(pace.seconds(4.0)))


@pytest.fixture
def present(chromium_path, jupyter_dirs):
    """Start ``make present`` (see :func:`start_present`); every server is stopped at the end."""
    base, env = jupyter_dirs
    servers = []

    def start(nb: str, *make_vars: str):
        server = start_present(nb, present_env(env), base, *make_vars, port=free_port())
        servers.append(server)
        return server

    yield start
    for server in servers:
        server.stop()


def fetch(url: str, headers: dict[str, str] | None = None) -> tuple[int, str, str]:
    """Status, final address (redirects followed) and body of a GET."""
    request = urllib.request.Request(url, headers=headers or {})
    try:
        with urllib.request.urlopen(request, timeout=pace.seconds(120)) as response:
            return response.status, response.url, response.read().decode(errors="replace")
    except urllib.error.HTTPError as error:
        return error.code, url, error.read().decode(errors="replace")


def is_this_machines_address(address: str) -> bool:
    """Whether a socket can be bound to ``address``: only this machine's own addresses allow it."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        try:
            sock.bind((address, 0))
        except OSError:
            return False
    return True


def assert_refused(status: int, url: str, body: str) -> None:
    """A 403, or Voila's login page asking for the token, and no notebook content."""
    login = status == 200 and urllib.parse.urlparse(url).path.endswith("/login") \
        and re.search(r"<form[^>]+login", body)
    assert status == 403 or login, f"not refused: {status} {url}\n{body[:500]}"
    assert "jupyter-matplotlib" not in body and "widget-view+json" not in body, \
        "the refused request shows the notebook"


def test_make_present_on_every_interface_makes_a_token_prints_it_and_refuses_requests_without_it(
        room_on_every_interface, browser):
    server = room_on_every_interface  # make present NB=01 IP=0.0.0.0 POOL=1 (shared)
    log = server.log_text()
    assert server.token, f"no token in the printed addresses:\n{log}"
    assert re.fullmatch(r"[a-z0-9-]{12,}", server.token), server.token
    assert f"token: {server.token}" in log, "the token is not printed on its own"
    room = [url for url, who in server.urls if who == "the room"]
    assert room, f"no address for the room among {server.urls}"
    for url in [u for u, _ in server.urls]:
        parts = urllib.parse.urlparse(url)
        assert parts.port == server.port and parts.query == f"token={server.token}", url
    for url in room:
        host = urllib.parse.urlparse(url).hostname
        assert not ipaddress.ip_address(host).is_loopback and is_this_machines_address(host), \
            f"{host} is not an address of this machine"
    local = server.local_url()
    assert urllib.parse.urlparse(local).hostname == "127.0.0.1"
    base = f"http://127.0.0.1:{server.port}/"

    # without the token, with a wrong one, and the kernels' API: refused
    assert_refused(*fetch(base))
    assert_refused(*fetch(f"{base}?token=not-{server.token}"))
    server.wait_pool_warm()  # a kernel waiting in the pool, alive whatever ran before
    kernel = server.pool_waiting()[0]
    status, _, _ = fetch(f"{base}api/kernels/{kernel}")
    assert status == 403, f"the kernel API answers without the token: {status}"
    status, _, _ = fetch(f"{base}api/kernels/{kernel}",
                         {"Authorization": f"token {server.token}"})
    assert status == 200, "the kernel API refuses the right token"

    # the printed address works in a browser: a live slider, no error
    watch = PageWatch(browser)
    try:
        slider, key = LIVE_SLIDER["01"]
        probe = time_to_interactive(watch, local, slider, key)
        print(f"make present IP=0.0.0.0, printed URL: {probe.state()}")
        assert probe.live_s is not None, probe.state()
        assert_no_errors_on_page(watch, watch.page.locator("body"))
        # over a room's network the page comes compressed: a third of its size, or less
        sent, size = watch.page.evaluate("""() => {
            const all = [...performance.getEntriesByType('navigation'),
                         ...performance.getEntriesByType('resource')];
            return [all.reduce((a, r) => a + r.transferSize, 0),
                    all.reduce((a, r) => a + r.decodedBodySize, 0)]; }""")
        assert size > 1e6 and sent < size / 2.5, f"{sent} bytes sent for a page of {size}"
    finally:
        watch.close()


def test_ten_pages_opened_at_once_on_make_present_all_get_a_live_slider(present, browser):
    server = present("01")
    server.wait_ready()
    slider, key = LIVE_SLIDER["01"]

    # one page alone first: the time to interactive on a warm server, reported
    watch = PageWatch(browser)
    single = time_to_interactive(watch, server.local_url(), slider, key)
    print(f"\none page on a warm server: {single.state()}")
    close_page(watch, server)
    server.wait_pool_warm()  # the kernel that replaced its kernel ran the notebook

    # The ten pages share the machine with the rest of the suite (make test's other process):
    # the deadline is stretched by the pace measured as they are opened, if it is slower.
    limit, stretched = pace.seconds_now(TEN_PAGES_LIVE_WITHIN)
    watches = [PageWatch(browser) for _ in range(10)]
    try:
        probes = [LiveProbe(w, server.local_url(), slider, key) for w in watches]
        elapsed = wait_all_live(probes, timeout=1.5 * limit)
        report = "\n".join(f"  page {k + 1}: {p.state()}" for k, p in enumerate(probes))
        print(f"ten pages opened at once ({elapsed:.1f} s until the last was live or given up; "
              f"limit {limit:.0f} s, {stretched}):\n{report}")
        for watch in watches:
            assert_no_errors_on_page(watch, watch.page.locator("body"))
        late = [k + 1 for k, p in enumerate(probes) if p.live_s is None or p.live_s > limit]
        assert not late, (f"pages {late} not live within {limit:.0f} s (the issue's "
                          f"{TEN_PAGES_LIVE_WITHIN:.0f} s on the reference machine, stretched by "
                          f"{stretched}); one page alone: {single.state()}:\n{report}")
    finally:
        for watch in watches:
            close_page(watch)


def test_make_present_draws_larger_text_that_fits_a_projector_asks_nothing_of_the_internet(
        present, voila, browser):
    """SCALE=2: the readout's text twice the notebook's, the figure's twice as tall, every part
    within a 1280 x 800 window (no sideways scrolling); the page makes no request beyond this
    machine (Voila's template links Font Awesome on a CDN: make present's leaves it out); and
    make present prints no warning that is not about the app (issue #27)."""
    scale = 2.0
    server = present("02", f"SCALE={scale:g}", "POOL=1")
    server.wait_ready()
    slider, key = LIVE_SLIDER["02"]
    sizes = {}
    for name, url in [("notebook", voila.url("voila/render/02_singularities.ipynb")),
                      ("make present", server.local_url())]:
        watch = PageWatch(browser, width=1280, height=800)
        try:
            probe = time_to_interactive(watch, url, slider, key)
            assert probe.live_s is not None, f"{name}: {probe.state()}"
            scope = slider_scope(watch.page, slider)
            canvas = scope.locator(".jupyter-matplotlib-canvas-div canvas").first.bounding_box()
            readout = scope.locator(".jupyter-matplotlib + .widget-html .widget-html-content")
            font = readout.evaluate("el => parseFloat(getComputedStyle(el).fontSize)")
            sizes[name] = (canvas["width"], canvas["height"], font)
            ExplorerView(watch.page, scope).assert_fits()
            assert_no_errors_on_page(watch, watch.page.locator("body"))
            assert not watch.outside_requests(), \
                f"{name}: requests beyond this machine: {watch.outside_requests()}"
        finally:
            watch.close()
    (w1, h1, f1), (w2, h2, f2) = sizes["notebook"], sizes["make present"]
    print(f"figure {w1:.0f} x {h1:.0f} px, readout {f1:g} px in the notebook; "
          f"{w2:.0f} x {h2:.0f} px, {f2:g} px with SCALE={scale:g}")
    assert f2 == pytest.approx(scale * f1, rel=0.02)
    assert h2 >= scale * h1 - 2, "the figure's text is not drawn larger"
    log = server.log_text()
    for noise in ("is not trusted", "without encryption"):
        assert noise not in log, f"make present printed {noise!r}:\n{log}"


def test_make_present_frees_the_kernels_of_closed_and_abandoned_pages_but_not_open_ones(
        present, browser):
    """A closed tab's kernel is shut down at once; a page gone without closing (a laptop shut)
    has its kernel culled after CULL s; an open page's kernel and the pool's are kept."""
    cull = cull_timeout()
    server = present("01", "POOL=1", f"CULL={cull}")
    server.wait_ready()
    slider, key = LIVE_SLIDER["01"]
    culled = re.compile(r"Culling '\w+' kernel '\w+' \(([0-9a-f-]{36})\)")

    kept, closed, abandoned = PageWatch(browser), PageWatch(browser), PageWatch(browser)
    try:
        for watch in (kept, closed, abandoned):
            probe = time_to_interactive(watch, server.local_url(), slider, key)
            assert probe.live_s is not None, probe.state()
            server.wait_pool_warm()
        kept_id, closed_id, abandoned_id = KERNEL_USED.findall(server.log_text())[:3]

        close_page(closed, server)
        server.wait_for(re.compile(rf"Kernel shutdown: {closed_id}"), timeout=pace.seconds(30))
        abandoned.context.close()  # no unload: the server only sees the connection drop
        server.wait_for(re.compile(rf"Culling '\w+' kernel '\w+' \({abandoned_id}\)"),
                        timeout=pace.seconds(120))

        # two more rounds of the culler (stretched, as a busy server's rounds come late) leave
        # the open page's kernel and the pool's alone: watched throughout, not slept through
        pool = set(server.kernels_started()) - {kept_id, closed_id, abandoned_id}
        end = time.monotonic() + 2 * cull + pace.seconds(1)
        while True:
            log = server.log_text()
            gone = set(culled.findall(log)) | set(KERNEL_SHUT_DOWN.findall(log))
            if kept_id in gone or pool & gone or time.monotonic() > end:
                break
            time.sleep(0.25)
        assert kept_id not in gone, "the kernel of an open page was shut down"
        assert pool and not pool & gone, "a kernel waiting in the pool was shut down"

        still = LiveProbe(kept, None, slider, key)  # the open page is still live
        wait_all_live([still], timeout=pace.seconds(60))
        assert still.live_s is not None, f"the open page: {still.state()}"
        assert_no_errors_on_page(kept, kept.page.locator("body"))
    finally:
        kept.close()
