"""A small client of JupyterHub's REST API and of the Jupyter Server contents API behind it
(the standard library's :mod:`urllib` only), so that a class's commands work with every spawner:
local processes, systemd, Kubernetes -- nothing here touches a home folder.

- :class:`Hub`: ``GET /hub/api/users/NAME`` (is the server running?), ``POST`` and ``DELETE
  /hub/api/users/NAME/server`` (start it, stop it), with the instructor's token
  (``Authorization: token ...``, the hub's convention; ``JUPYTERHUB_API_TOKEN``). The token
  needs the scopes ``read:users``, ``servers`` and ``access:servers`` for the class's users.
- :class:`Contents`: a student's server's ``/api/contents/PATH`` (``GET``, ``PUT``), reached
  through the hub's proxy at the server's URL, with the same token.
- :meth:`Hub.seat`: a student's server for a while -- started through the hub if it is stopped,
  and stopped again after.

A file is moved as bytes (``type=file``, ``format=base64``): a notebook fetched is data, never
opened in a kernel; one put is written as it is.
"""

from __future__ import annotations

import base64
import contextlib
import json
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Callable, Iterator
from typing import Any, Literal, TypeVar, overload

#: How long a server may take to start, s (the hub's own ``start_timeout`` may be shorter).
START_TIMEOUT_S = 180.0

#: How long one request may take, s.
REQUEST_TIMEOUT_S = 60.0

#: A server's answer while its route or its process is not up yet: asked again until ready.
_NOT_YET = frozenset({424, 502, 503})


class HubError(Exception):
    """A request to the hub or a server that failed: says which, and what it answered."""

    def __init__(self, message: str, status: int | None = None):
        super().__init__(message)
        self.status = status


def _request(url: str, token: str, method: str = "GET", body: Any = None,
             timeout: float = REQUEST_TIMEOUT_S) -> tuple[int, Any]:
    """``(status, JSON body or None)`` of one request; HTTP errors are returned, not raised."""
    data = None if body is None else json.dumps(body).encode("utf-8")
    request = urllib.request.Request(url, data=data, method=method, headers={
        "Authorization": f"token {token}", "Accept": "application/json",
        **({"Content-Type": "application/json"} if data is not None else {})})
    try:
        with urllib.request.urlopen(request, timeout=timeout) as response:  # noqa: S310
            status, raw = response.status, response.read()
    except urllib.error.HTTPError as error:
        status, raw = error.code, error.read()
    except (urllib.error.URLError, OSError) as error:
        reason = getattr(error, "reason", error)
        raise HubError(f"{method} {_shown_url(url)}: cannot connect ({reason})") from None
    try:
        return status, json.loads(raw) if raw else None
    except ValueError:
        return status, None


def _shown_url(url: str) -> str:
    """``url`` without its query (never a token in a message)."""
    parts = urllib.parse.urlsplit(url)
    return urllib.parse.urlunsplit((parts.scheme, parts.netloc, parts.path, "", ""))


def _message(body: Any) -> str:
    if isinstance(body, dict) and isinstance(body.get("message"), str):
        return body["message"][:200]
    return ""


class Contents:
    """The contents API of one Jupyter server (``BASE/api/contents/``), with a token.

    Parameters
    ----------
    base_url : str
        The server's URL, e.g. ``http://127.0.0.1:8000/user/s001/``.
    token : str
        A token the server accepts (the hub's, for a server behind it).
    prefix : str
        A folder of the server that paths are in (default: its root, the student's home).
    """

    def __init__(self, base_url: str, token: str, retry_s: float = 30.0, prefix: str = ""):
        self.base_url = base_url.rstrip("/") + "/"
        self.token = token
        self.retry_s = retry_s
        self.prefix = prefix.strip("/")

    def _url(self, path: str, **query: str) -> str:
        path = "/".join(p for p in (self.prefix, path.strip("/")) if p)
        quoted = urllib.parse.quote(path, safe="/")
        url = urllib.parse.urljoin(self.base_url, f"api/contents/{quoted}")
        return url + ("?" + urllib.parse.urlencode(query) if query else "")

    def _call(self, method: str, url: str, body: Any = None) -> tuple[int, Any]:
        """One request, asked again while the server's route is not up yet (a server just
        started: the proxy's 502/503, the hub's 424), for up to :attr:`retry_s`."""
        deadline = time.monotonic() + self.retry_s
        while True:
            status, answer = _request(url, self.token, method, body)
            if status not in _NOT_YET or time.monotonic() > deadline:
                return status, answer
            time.sleep(0.5)

    def get(self, path: str, content: bool = False) -> dict | None:
        """The model of ``path`` (its ``type``, ``size``, ``last_modified``, ...; with
        ``content``, its bytes in ``content`` as base64), or None if there is none."""
        query = {"content": "1" if content else "0"}
        if content:
            query.update(type="file", format="base64")
        status, answer = self._call("GET", self._url(path, **query))
        if status == 404:
            return None
        if status != 200 or not isinstance(answer, dict):
            raise HubError(f"GET {path}: the server answered {status} {_message(answer)}",
                           status)
        return answer

    def read_bytes(self, path: str) -> tuple[bytes, dict] | None:
        """The bytes of the file ``path`` and its model (without the content), or None."""
        model = self.get(path, content=True)
        if model is None:
            return None
        if model.get("type") == "directory":
            raise HubError(f"{path} is a folder, not a file")
        raw = model.pop("content", None)
        if model.get("format") == "base64" and isinstance(raw, str):
            return base64.b64decode(raw), model
        if isinstance(raw, str):  # a server that gave text anyway
            return raw.encode("utf-8"), model
        raise HubError(f"GET {path}: no content in the server's answer")

    def mkdirs(self, path: str) -> None:
        """Make the folders of ``path`` (a file's path: all but its last part) that are missing."""
        parts = [p for p in path.strip("/").split("/")[:-1] if p]
        if self.prefix:
            parts = [*self.prefix.split("/"), *parts]
            path = "/".join(parts) + "/x"
            return Contents(self.base_url, self.token, self.retry_s).mkdirs(path)
        for k in range(1, len(parts) + 1):
            folder = "/".join(parts[:k])
            model = self.get(folder)
            if model is None:
                status, answer = self._call("PUT", self._url(folder), {"type": "directory"})
                if status not in (200, 201):
                    raise HubError(f"PUT {folder}/: the server answered {status} "
                                   f"{_message(answer)}", status)
            elif model.get("type") != "directory":
                raise HubError(f"{folder} is a file, not a folder")

    def write_bytes(self, path: str, raw: bytes) -> dict:
        """Write ``raw`` to the file ``path`` (its folders made first), as it is; the model."""
        self.mkdirs(path)
        body = {"type": "file", "format": "base64",
                "content": base64.b64encode(raw).decode("ascii")}
        status, answer = self._call("PUT", self._url(path), body)
        if status not in (200, 201) or not isinstance(answer, dict):
            raise HubError(f"PUT {path}: the server answered {status} {_message(answer)}",
                           status)
        return answer


class Hub:
    """JupyterHub's REST API, as the instructor (see the module).

    Parameters
    ----------
    url : str
        The hub's public URL, as students open it (``https://hub.example.edu/``, with its base
        URL if it has one); ``.../hub/`` or ``.../hub/api`` is taken as the same.
    token : str
        The instructor's API token.
    """

    def __init__(self, url: str, token: str, start_timeout: float = START_TIMEOUT_S):
        parts = urllib.parse.urlsplit(url.strip())
        if parts.scheme not in ("http", "https") or not parts.netloc:
            raise ValueError(f"--hub must be the hub's URL, http:// or https://, got "
                             f"{url[:80]!r}")
        path = parts.path.rstrip("/")
        for tail in ("/hub/api", "/hub"):
            if path.endswith(tail):
                path = path[: -len(tail)]
        self.url = urllib.parse.urlunsplit((parts.scheme, parts.netloc, path + "/", "", ""))
        self.token = token
        self.start_timeout = start_timeout

    def _api(self, method: str, path: str, body: Any = None) -> tuple[int, Any]:
        return _request(urllib.parse.urljoin(self.url, "hub/api/" + path), self.token, method,
                        body)

    def _user_path(self, name: str) -> str:
        return "users/" + urllib.parse.quote(name, safe="")

    def check(self) -> None:
        """Raise :class:`HubError` unless the hub answers and takes the token."""
        status, answer = self._api("GET", "user")
        if status == 403 or status == 401:
            raise HubError(f"the hub at {self.url} refuses the token ({status}): "
                           f"JUPYTERHUB_API_TOKEN must be an instructor's token", status)
        if status != 200:
            raise HubError(f"the hub at {self.url} answered {status} {_message(answer)} "
                           f"(is --hub the hub's URL?)", status)

    def user(self, name: str) -> dict | None:
        """The hub's model of user ``name`` (with its servers), None if there is no such
        user."""
        status, answer = self._api("GET", self._user_path(name))
        if status == 404:
            return None
        if status != 200 or not isinstance(answer, dict):
            raise HubError(f"user {name}: the hub answered {status} {_message(answer)}", status)
        return answer

    @staticmethod
    def _server(model: dict) -> dict | None:
        servers = model.get("servers") or {}
        return servers.get("") if isinstance(servers, dict) else None

    def server_url(self, name: str) -> str | None:
        """The URL of ``name``'s running server (through the proxy), None if it is not ready."""
        model = self.user(name)
        server = self._server(model) if model else None
        if not server or not server.get("ready"):
            return None
        return urllib.parse.urljoin(self.url, server.get("url") or f"user/{name}/")

    def start(self, name: str) -> str:
        """Start ``name``'s server through the hub and wait until it is ready; its URL."""
        status, answer = self._api("POST", self._user_path(name) + "/server")
        if status not in (201, 202, 400):  # 400: already running, or starting
            raise HubError(f"cannot start {name}'s server: the hub answered {status} "
                           f"{_message(answer)}", status)
        started = time.monotonic()
        deadline = started + self.start_timeout
        while True:
            model = self.user(name)
            if model is None:
                raise HubError(f"no hub user {name!r}")
            server = self._server(model)
            if server and server.get("ready"):
                return urllib.parse.urljoin(self.url, server.get("url") or f"user/{name}/")
            if not server and not model.get("pending") and time.monotonic() > started + 10:
                raise HubError(f"{name}'s server did not start (the hub has no server for "
                               f"them and none is pending: see the hub's log)")
            if time.monotonic() > deadline:
                raise HubError(f"{name}'s server was not ready within "
                               f"{self.start_timeout:.0f} s")
            time.sleep(0.5)

    def stop(self, name: str) -> None:
        """Stop ``name``'s server through the hub, and wait until it is stopped."""
        status, answer = self._api("DELETE", self._user_path(name) + "/server")
        if status not in (202, 204, 400):
            raise HubError(f"cannot stop {name}'s server: the hub answered {status} "
                           f"{_message(answer)}", status)
        deadline = time.monotonic() + self.start_timeout
        while time.monotonic() < deadline:
            model = self.user(name)
            if model is None or (not self._server(model) and not model.get("pending")):
                return
            time.sleep(0.5)
        raise HubError(f"{name}'s server did not stop within {self.start_timeout:.0f} s")

    @overload
    def _wait(self, name: str, ready: Literal[True]) -> str: ...

    @overload
    def _wait(self, name: str, ready: Literal[False]) -> None: ...

    def _wait(self, name: str, ready: bool) -> str | None:
        """Wait until ``name``'s server is ready (``ready``: its URL) or stopped (None)."""
        deadline = time.monotonic() + self.start_timeout
        while True:
            model = self.user(name)
            if model is None:
                raise HubError(f"no hub user {name!r}")
            server = self._server(model)
            if ready and server and server.get("ready"):
                return urllib.parse.urljoin(self.url, server.get("url") or f"user/{name}/")
            if not ready and not server and not model.get("pending"):
                return None
            if time.monotonic() > deadline:
                raise HubError(f"{name}'s server did not {'start' if ready else 'stop'} within "
                               f"{self.start_timeout:.0f} s")
            time.sleep(0.5)

    @contextlib.contextmanager
    def seat(self, name: str) -> Iterator[Contents]:
        """``name``'s server's contents for the ``with`` block: started through the hub if it
        is stopped (and stopped again after), used as it is if it runs or is starting (the
        student's: left running).

        A name the hub does not know is tried in lower case (JupyterHub's authenticators
        normalise user names so), so that a roster's ids ``S-003`` reach user ``s-003``.

        Raises
        ------
        HubError
            If there is no such hub user, or their server cannot be started.
        """
        model = self.user(name)
        if model is None and name.lower() != name:  # the hub's own names are lowercase
            name = name.lower()
            model = self.user(name)
        if model is None:
            raise HubError(f"no hub user {name!r}")
        server = self._server(model)
        pending = model.get("pending") or (server or {}).get("pending")
        started = False
        if server and server.get("ready") and not pending:
            url = urllib.parse.urljoin(self.url, server.get("url") or f"user/{name}/")
        elif pending == "spawn":
            url = self._wait(name, ready=True)
        else:
            if pending == "stop":
                self._wait(name, ready=False)
            url = self.start(name)
            started = True
        try:
            yield Contents(url, self.token)
        finally:
            if started:
                self.stop(name)


#: How many students' servers are worked on at once (a server's start takes seconds).
JOBS = 4

#: What one job of :func:`for_each_seat` gives for its student.
Result = TypeVar("Result")


def for_each_seat(servers: Any, users: list[tuple[str, str]],
                  job: Callable[[str, Contents], Result], jobs: int = JOBS,
                  progress=None) -> list[Result | HubError]:
    """``job(student, contents)`` for each ``(student, hub user)``, in the user's seat
    (``servers.seat(user)``: :meth:`Hub.seat`), ``jobs`` at a time; the results in the order of
    ``users``. A :class:`HubError` (no such user, a server that does not start, a request that
    fails) is its student's result, not the end of the run.
    """
    from concurrent.futures import ThreadPoolExecutor

    def one(item: tuple[str, str]) -> Result | HubError:
        student, user = item
        try:
            with servers.seat(user) as contents:
                return job(student, contents)
        except HubError as error:
            return error

    results: list[Result | HubError] = []
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        for k, result in enumerate(pool.map(one, users), start=1):
            results.append(result)
            if progress is not None:
                progress(k, len(users))
    return results
