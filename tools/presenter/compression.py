"""The room's responses gzip-compressed, each static file compressed once and kept
(:class:`CachedGzip`, the transform :class:`presenter.voila_internals.RoomVoila` builds its
Tornado application with).

A page of an app is about 5.3 MB, nearly all of it Voila's and the widgets' JavaScript, in about
a hundred files: over a classroom's Wi-Fi it travels as 1.7 MB compressed. Tornado's own gzip
transform compresses every response anew, so every page opened cost the server about 0.15 s
of a core (5 MB at gzip's level 6), the same files each time, on the machine that also runs the
room's kernels. Here a response that carries an ``ETag`` (a static file's: a hash of its
content) is compressed once, at the first request for it, and its compressed bytes are sent
again to every page that asks for the same content (at most :data:`CACHE_BYTES` kept, the
least recently sent dropped first). Anything else -- the app's page itself, which Voila streams
as the notebook runs, an API's answer -- is compressed as it is sent, as Tornado's transform
does: the same types (``text/*``, JavaScript, JSON, SVG...), the same threshold.

>>> from tornado.httputil import HTTPHeaders, HTTPServerRequest, RequestStartLine
>>> request = HTTPServerRequest(start_line=RequestStartLine("GET", "/x.js", "HTTP/1.1"),
...     headers=HTTPHeaders({"Host": "room", "Accept-Encoding": "gzip"}))
>>> def send(body):  # a static file's response, as Tornado passes it to its transforms
...     headers = HTTPHeaders({"Content-Type": "application/javascript", "Etag": '"a1"'})
...     return CachedGzip(request).transform_first_chunk(200, headers, body, True)
>>> body = b"var x = 1;" * 200
>>> status, headers, first = send(body)
>>> headers["Content-Encoding"], gzip.decompress(first) == body
('gzip', True)
>>> send(body)[2] is first  # the same content again: the bytes kept
True
"""

from __future__ import annotations

import collections
import gzip
import io

from tornado import httputil
from tornado.web import GZipContentEncoding, OutputTransform

#: The most compressed bytes kept, over all the files (a page's are about 1.7 MB).
CACHE_BYTES = 64 << 20
#: Compressed as Tornado compresses them (gzip's level 6: a third of the size, or less).
LEVEL = GZipContentEncoding.GZIP_LEVEL
#: A response written in one piece shorter than this is sent as it is (Tornado's threshold).
MIN_LENGTH = GZipContentEncoding.MIN_LENGTH


def compressible(content_type: str) -> bool:
    """Whether a response of ``content_type`` (its media type) is worth compressing: text,
    JavaScript, JSON, XML, SVG -- Tornado's list.

    >>> compressible("application/javascript"), compressible("image/png")
    (True, False)
    """
    return content_type.startswith("text/") or content_type in GZipContentEncoding.CONTENT_TYPES


class CompressedCache:
    """Compressed bodies by content key, the least recently sent dropped first once they hold
    more than ``limit`` bytes."""

    def __init__(self, limit: int = CACHE_BYTES) -> None:
        self.limit = limit
        self.bodies: collections.OrderedDict[str, bytes] = collections.OrderedDict()
        self.size = 0
        self.hits = 0

    def get(self, key: str) -> bytes | None:
        body = self.bodies.get(key)
        if body is not None:
            self.bodies.move_to_end(key)
            self.hits += 1
        return body

    def put(self, key: str, body: bytes) -> None:
        if len(body) > self.limit or key in self.bodies:
            return
        self.bodies[key] = body
        self.size += len(body)
        while self.size > self.limit:
            _, old = self.bodies.popitem(last=False)
            self.size -= len(old)


#: The server's compressed static files (one per process: Tornado serves on one thread).
CACHE = CompressedCache()


class CachedGzip(OutputTransform):
    """Tornado's gzip transform (``GZipContentEncoding``), each response with an ``ETag``
    compressed once and its compressed bytes kept in :data:`CACHE` (see the module's
    docstring)."""

    def __init__(self, request: httputil.HTTPServerRequest) -> None:
        self.accepted = "gzip" in request.headers.get("Accept-Encoding", "")
        self.compressing = False
        self.replaying = False
        self.key: str | None = None
        self.pieces: list[bytes] = []
        self.buffer = io.BytesIO()
        self.file: gzip.GzipFile | None = None

    def transform_first_chunk(self, status_code: int, headers: httputil.HTTPHeaders,
                              chunk: bytes, finishing: bool
                              ) -> tuple[int, httputil.HTTPHeaders, bytes]:
        headers["Vary"] = (headers["Vary"] + ", Accept-Encoding" if "Vary" in headers
                           else "Accept-Encoding")
        content_type = str(headers.get("Content-Type", "")).split(";")[0]
        self.compressing = (self.accepted and compressible(content_type)
                            and (not finishing or len(chunk) >= MIN_LENGTH)
                            and "Content-Encoding" not in headers)
        if not self.compressing:
            return status_code, headers, chunk
        headers["Content-Encoding"] = "gzip"
        etag = headers.get("Etag")
        if status_code == 200 and etag:
            self.key = f"{content_type} {etag}"
            kept = CACHE.get(self.key)
            if kept is not None:  # the whole body at once, the rest of the file's chunks dropped
                self.replaying = True
                headers["Content-Length"] = str(len(kept))
                return status_code, headers, kept
        self.file = gzip.GzipFile(mode="w", fileobj=self.buffer, compresslevel=LEVEL, mtime=0)
        chunk = self.transform_chunk(chunk, finishing)
        if "Content-Length" in headers:  # the file's length no longer holds
            if finishing:
                headers["Content-Length"] = str(len(chunk))
            else:
                del headers["Content-Length"]  # chunked
        return status_code, headers, chunk

    def transform_chunk(self, chunk: bytes, finishing: bool) -> bytes:
        if not self.compressing:
            return chunk
        if self.replaying:
            return b""
        assert self.file is not None
        self.file.write(chunk)
        if finishing:
            self.file.close()
        else:
            self.file.flush()
        out = self.buffer.getvalue()
        self.buffer.seek(0)
        self.buffer.truncate(0)
        if self.key is not None:
            self.pieces.append(out)
            if finishing:
                CACHE.put(self.key, b"".join(self.pieces))
        return out
