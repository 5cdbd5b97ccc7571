"""The room's gzip transform (``presenter.compression.CachedGzip``) on a real Tornado server over
loopback: a static file, large enough to be sent in several chunks, arrives compressed and
decompresses to exactly the file, the first time and again from the kept bytes (with a length
that holds); a conditional request, a HEAD, a client that does not accept gzip, an image and a
dynamic answer without an ETag get what Tornado's own transform gives them."""

from __future__ import annotations

import asyncio
import gzip
import http.client
import os
import sys
import threading
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

tornado_web = pytest.importorskip("tornado.web")

from presenter import compression  # noqa: E402
from support import pace  # noqa: E402
from support.browser import free_port  # noqa: E402


class Dynamic(tornado_web.RequestHandler):
    def get(self) -> None:  # streamed in two flushes, as Voila streams a page: no ETag
        self.set_header("Content-Type", "text/html")
        self.write("<p>" + "cell " * 4000)
        self.flush()
        self.write("done</p>")


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    folder = tmp_path_factory.mktemp("static")
    script = os.urandom(48_000).hex().encode() + b"\n" + b"var x = 1;\n" * 30_000  # ~430 kB
    (folder / "app.js").write_bytes(script)
    (folder / "pixel.png").write_bytes(b"\x89PNG" + os.urandom(4000))
    port = free_port()
    ready = threading.Event()
    state = {}

    def run() -> None:
        async def main() -> None:
            app = tornado_web.Application(
                [(r"/static/(.*)", tornado_web.StaticFileHandler, {"path": str(folder)}),
                 (r"/page", Dynamic)], transforms=[compression.CachedGzip])
            server = app.listen(port, "127.0.0.1")
            state["stop"] = asyncio.Event()
            state["loop"] = asyncio.get_running_loop()
            ready.set()
            await state["stop"].wait()
            server.stop()

        asyncio.run(main())

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    assert ready.wait(pace.seconds(30))
    yield port, script
    state["loop"].call_soon_threadsafe(state["stop"].set)
    thread.join(pace.seconds(30))


def fetch(port: int, path: str, method: str = "GET", **headers: str):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=pace.seconds(30))
    try:
        connection.request(method, path, headers={k.replace("_", "-"): v
                                                  for k, v in headers.items()})
        response = connection.getresponse()
        return response.status, dict(response.getheaders()), response.read()
    finally:
        connection.close()


def test_a_static_file_arrives_compressed_the_first_time_and_again_from_the_kept_bytes(server):
    port, script = server
    hits = compression.CACHE.hits
    bodies = []
    for _ in range(3):
        status, headers, body = fetch(port, "/static/app.js", Accept_Encoding="gzip")
        assert status == 200 and headers["Content-Encoding"] == "gzip"
        assert "Accept-Encoding" in headers["Vary"]
        assert gzip.decompress(body) == script
        assert len(body) < len(script) / 2
        if "Content-Length" in headers:
            assert int(headers["Content-Length"]) == len(body)
        bodies.append(body)
    assert bodies[1] == bodies[2]
    assert compression.CACHE.hits >= hits + 2, "the file was compressed again for every page"


def test_what_is_not_a_static_compressible_file_is_sent_as_tornado_sends_it(server):
    port, script = server
    status, headers, body = fetch(port, "/static/app.js")  # no gzip accepted
    assert status == 200 and "Content-Encoding" not in headers and body == script
    status, headers, body = fetch(port, "/static/app.js", "HEAD", Accept_Encoding="gzip")
    assert status == 200 and body == b""
    etag = fetch(port, "/static/app.js", Accept_Encoding="gzip")[1]["Etag"]
    status, headers, body = fetch(port, "/static/app.js", Accept_Encoding="gzip",
                                  If_None_Match=etag)
    assert status == 304 and body == b""
    status, headers, body = fetch(port, "/static/pixel.png", Accept_Encoding="gzip")
    assert status == 200 and "Content-Encoding" not in headers and body.startswith(b"\x89PNG")
    for _ in range(2):  # a streamed answer without an ETag: compressed each time, not kept
        size = compression.CACHE.size
        status, headers, body = fetch(port, "/page", Accept_Encoding="gzip")
        assert status == 200 and headers["Content-Encoding"] == "gzip"
        assert gzip.decompress(body) == ("<p>" + "cell " * 4000 + "done</p>").encode()
        assert compression.CACHE.size == size


def test_the_kept_bytes_are_bounded_the_least_recently_sent_dropped_first():
    cache = compression.CompressedCache(limit=10)
    cache.put("a", b"12345")
    cache.put("b", b"12345")
    assert cache.get("a") == b"12345"  # "a" sent again: "b" is now the oldest
    cache.put("c", b"123")
    assert cache.get("b") is None and cache.get("a") and cache.get("c") and cache.size == 8
    cache.put("huge", b"x" * 11)  # larger than the whole cache: not kept
    assert cache.get("huge") is None and cache.size == 8
