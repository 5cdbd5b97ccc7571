"""``make present`` on every interface keeps Jupyter Server's XSRF check on (issue #22): a POST
that carries the page's cookies but not the ``_xsrf`` value is refused, one that carries it is
let through; and Voila's shutdown beacon, which carries it, still shuts a closed tab's kernel
down (the identity provider of ``tools/presenter/identity.py`` gives the page its cookie)."""

from __future__ import annotations

import http.cookiejar
import re
import urllib.error
import urllib.parse
import urllib.request

import pytest
from support import pace
from support.browser import PageWatch
from support.present import (
    KERNEL_SHUT_DOWN,
    KERNEL_USED,
    LIVE_SLIDER,
    close_page,
    time_to_interactive,
)

pytestmark = [pytest.mark.browser, pytest.mark.slow]


def post(opener, url: str, fields: dict[str, str]) -> int:
    """The status of a form POST through ``opener`` (its cookies sent)."""
    data = urllib.parse.urlencode(fields).encode()
    try:
        with opener.open(urllib.request.Request(url, data=data, method="POST"),
                         timeout=120) as response:
            return response.status
    except urllib.error.HTTPError as error:
        return error.code


def kernel_status(base: str, token: str, kernel_id: str) -> int:
    request = urllib.request.Request(f"{base}api/kernels/{kernel_id}",
                                     headers={"Authorization": f"token {token}"})
    try:
        with urllib.request.urlopen(request, timeout=120) as response:
            return response.status
    except urllib.error.HTTPError as error:
        return error.code


def test_on_every_interface_a_post_without_the_xsrf_value_is_refused_the_beacon_is_not(
        room_on_every_interface, browser):
    server = room_on_every_interface  # make present NB=01 IP=0.0.0.0 POOL=1 (shared)
    server.wait_pool_warm()  # whatever a test before this one did to the server
    assert server.token, server.log_text()
    base = f"http://127.0.0.1:{server.port}/"

    # a browser's tab, opened from the printed address and closed: its kernel is shut down
    slider, key = LIVE_SLIDER["01"]
    used_before = len(KERNEL_USED.findall(server.log_text()))  # by pages of tests before
    watch = PageWatch(browser)
    try:
        probe = time_to_interactive(watch, server.local_url(), slider, key)
        assert probe.live_s is not None, probe.state()
        assert any(c["name"] == "_xsrf" for c in watch.context.cookies()), \
            "the page has no XSRF cookie for its beacon"
        closed_id = KERNEL_USED.findall(server.log_text())[used_before]
    finally:
        # with the server: the context stays until the beacon is seen (closed at once, the
        # context may take the beacon's request with it)
        close_page(watch, server)
    server.wait_for(re.compile(rf"Kernel shutdown: {closed_id}"), timeout=pace.seconds(60))
    server.wait_pool_warm()

    # a page loaded as a browser would (cookies kept), then POSTs to shut its kernel down
    jar = http.cookiejar.CookieJar()
    opener = urllib.request.build_opener(urllib.request.HTTPCookieProcessor(jar))
    with opener.open(server.local_url(), timeout=120) as response:
        html = response.read().decode()
    kernel_id = re.search(r'"kernelId": "([0-9a-f-]{36})"', html).group(1)
    cookies = {c.name: c.value for c in jar}
    assert "_xsrf" in cookies and len(cookies) >= 2, f"cookies: {sorted(cookies)}"
    shutdown = f"{base}voila/api/shutdown/{kernel_id}"

    assert post(opener, shutdown, {}) == 403, "a POST without the _xsrf value got through"
    assert post(opener, shutdown, {"_xsrf": "2|00000000|00000000|0"}) == 403, \
        "a POST with a wrong _xsrf value got through"
    assert kernel_status(base, server.token, kernel_id) == 200, "refused, yet shut down"
    assert kernel_id not in KERNEL_SHUT_DOWN.findall(server.log_text())

    assert post(opener, shutdown, {"_xsrf": cookies["_xsrf"]}) == 204
    server.wait_for(re.compile(rf"Kernel shutdown: {kernel_id}"), timeout=pace.seconds(60))
    assert kernel_status(base, server.token, kernel_id) == 404
