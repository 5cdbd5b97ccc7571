"""Serve one notebook to a room as a Voila app: what ``make present`` runs (in ``notebooks/``,
so that ``notebooks/voila.json`` applies and the cells tagged ``hide-in-app`` are left out).

    python ../tools/present.py 01_workspaces.ipynb [--ip IP] [--port PORT] [--token TOKEN]
                               [--scale S] [--pool N] [--cull-idle SECONDS] [-- VOILA_ARGS...]

- **Token.** Bound to a loopback address (127.0.0.1, the default) only this machine can connect,
  and no token is asked for unless one is given. Bound to any other address (``--ip=0.0.0.0``:
  every interface) the server never runs without one: when none is given, a new one is made,
  short enough to type. A request without it gets Voila's login page. A token given with
  ``--token``, or in the extra Voila options (``--token=X``, ``--Voila.token=X``), is kept.
- **URLs.** Once Voila listens, the full address of the app, token included, is printed for each
  of the machine's IPv4 addresses (``ip -o addr``, else what the host name resolves to), for the
  projector or to type; then a line once the preheated kernels are ready.
- **Preheated kernels.** Voila's ``preheat_kernel`` pool: ``--pool`` kernels (10 unless told)
  run the notebook before anyone asks for it, so that a page opened then is live at once; each
  one a page takes is replaced a second later. A page closed or reloaded has its kernel shut
  down; a kernel idle for ``--cull-idle`` seconds with no page connected (a laptop shut, a
  browser gone) is culled; those of open pages, and the pool's, are kept (see
  :func:`room_kernel_manager` and :func:`voila_argv` for the two Voila issues this works around).
- **Compressed.** Responses are gzip-compressed (tornado's ``compress_response``, which
  Voila's own ``tornado_settings`` come too late to turn on): a page's 5.3 MB, nearly all of it
  Voila's and the widgets' JavaScript, travel as 1.7 MB, for thirty laptops on one Wi-Fi.
- **Scale.** ``PLANAR3R_SCALE`` is set for the kernels: :mod:`planar3r.live` draws the figures
  and readouts that much larger (:func:`planar3r.notebook.display_scale`).

The port is checked before Voila starts, and Voila is told not to move to another one: the
printed address is the one that works. Ctrl-C (or SIGTERM, or the terminal closing) stops Voila
and its kernels. Voila runs in a child process (``present.py --serve``), whose log is passed on.
"""

from __future__ import annotations

import argparse
import datetime
import ipaddress
import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # planar3r, also when it is not installed

from planar3r.notebook import SCALE_VARIABLE, parse_scale  # noqa: E402

#: Addresses that mean "every interface".
EVERY_INTERFACE = ("", "0.0.0.0", "::", "*")
#: Letters and digits that cannot be mistaken for one another when read off a projector.
TOKEN_ALPHABET = "abcdefghjkmnpqrstuvwxyz23456789"
#: What Voila logs once it listens, and for every kernel it starts.
LISTENING = re.compile(r"is running at:")
KERNEL_STARTED = re.compile(r"Kernel started: ([0-9a-f-]{36})")

DEFAULT_POOL = 10
DEFAULT_CULL_IDLE = 600  # s
CULL_INTERVAL = 60  # s


def make_token(groups: int = 3, size: int = 4) -> str:
    """A random token to type: ``groups`` groups of ``size`` characters of ``TOKEN_ALPHABET``
    joined by dashes, e.g. ``"k7pm-x3bq-ew9t"`` (3 x 4 characters: 59 bits).

    >>> token = make_token()
    >>> len(token), token.count("-"), set(token) <= set(TOKEN_ALPHABET + "-")
    (14, 2, True)
    """
    return "-".join("".join(secrets.choice(TOKEN_ALPHABET) for _ in range(size))
                    for _ in range(groups))


def is_loopback(ip: str) -> bool:
    """Whether ``ip`` only accepts connections from this machine.

    >>> is_loopback("127.0.0.1"), is_loopback("::1"), is_loopback("localhost")
    (True, True, True)
    >>> is_loopback("0.0.0.0"), is_loopback("192.168.1.20")
    (False, False)
    """
    if ip == "localhost":
        return True
    try:
        return ipaddress.ip_address(ip).is_loopback
    except ValueError:  # a host name: whatever it resolves to may be reachable
        return False


def token_option(voila_args: list[str]) -> tuple[str | None, list[str]]:
    """The token given in Voila's options (``--token=X``, ``--token X``, ``--Voila.token=X``), if
    any, and the options without it (the token is passed once, by :func:`voila_argv`). Voila's
    bare ``--token`` flag (make one up) is dropped: a token is made here when none is given.

    >>> token_option(["--token=s3cret", "--theme=dark"])
    ('s3cret', ['--theme=dark'])
    >>> token_option(["--Voila.token", "s3cret"])
    ('s3cret', [])
    >>> token_option(["--token"])
    (None, [])
    """
    token, rest, args = None, [], list(voila_args)
    while args:
        arg = args.pop(0)
        name, equals, value = arg.partition("=")
        if name in ("--token", "--Voila.token"):
            if equals:
                token = value
            elif name == "--Voila.token" or (args and not args[0].startswith("-")):
                token = args.pop(0) if args else None
            continue
        rest.append(arg)
    return (token or None), rest


def machine_addresses() -> list[str]:
    """This machine's IPv4 addresses other than loopback, as other machines may reach it: from
    ``ip -o -4 addr show up``, else from the kernel's table of local addresses
    (``/proc/net/fib_trie``; both Linux), else from what the host name resolves to and the
    address a datagram to a private network would leave from (no packet is sent)."""
    found: list[str] = []
    ip = shutil.which("ip")
    if ip:
        try:
            out = subprocess.run([ip, "-o", "-4", "addr", "show", "up"], capture_output=True,
                                 text=True, timeout=5).stdout
            found += re.findall(r"\binet (\d+\.\d+\.\d+\.\d+)/", out)
        except (OSError, subprocess.SubprocessError):
            pass
    if not found:
        try:
            trie = Path("/proc/net/fib_trie").read_text()
            found += re.findall(r"\|-- (\d+\.\d+\.\d+\.\d+)\n\s+/32 host LOCAL", trie)
        except OSError:
            pass
    if not [a for a in found if not a.startswith("127.")]:
        try:
            found += [info[4][0] for info in socket.getaddrinfo(socket.gethostname(), None,
                                                                socket.AF_INET)]
        except OSError:
            pass
        try:
            with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
                probe.connect(("10.255.255.255", 1))  # UDP: only picks the outgoing address
                found.append(probe.getsockname()[0])
        except OSError:
            pass
    return list(dict.fromkeys(a for a in found if not ipaddress.ip_address(a).is_loopback
                              and a != "0.0.0.0"))


def app_urls(ip: str, port: int, token: str | None) -> list[tuple[str, str]]:
    """The app's addresses, token included, with who can use each: for every interface, one per
    address of the machine, then the loopback one; else the one address it is bound to.

    >>> app_urls("127.0.0.1", 8866, None)
    [('http://127.0.0.1:8866/', 'this machine only')]
    >>> app_urls("::1", 9000, "abcd")
    [('http://[::1]:9000/?token=abcd', 'this machine only')]
    """
    query = f"?token={token}" if token else ""

    def url(host: str) -> str:
        host = f"[{host}]" if ":" in host else host
        return f"http://{host}:{port}/{query}"

    if ip in EVERY_INTERFACE:
        urls = [(url(address), "the room") for address in machine_addresses()]
        return urls + [(url("127.0.0.1"), "this machine")]
    return [(url(ip), "this machine only" if is_loopback(ip) else "the room")]


def check_port_free(ip: str, port: int) -> None:
    """Fail, saying what to do, if something listens on ``port`` already (Voila would move to
    another port, and the printed address would be wrong)."""
    family = socket.AF_INET6 if ":" in ip else socket.AF_INET
    host = ip if ip not in ("", "*") else "0.0.0.0"
    with socket.socket(family, socket.SOCK_STREAM) as sock:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as Tornado binds
        try:
            sock.bind((host, port))
        except OSError as error:
            raise SystemExit(f"present: cannot listen on {ip or '*'}:{port} ({error.strerror}); "
                             f"choose another port, e.g. make present PORT={port + 1}") from None


def room_kernel_manager() -> type:
    """Jupyter Server's kernel manager, which Voila turns into its pool of preheated kernels,
    with two changes, both about kernels that no page has connected to yet (the pool's, and
    those just handed to a page):

    - **A few notebook runs at a time in the pool.** A kernel for the pool starts only while
      fewer than ``runs_at_once`` of those kernels are still running their notebook (not yet
      idle and silent for a second; it waits a minute at most): half the machine's cores, one
      on two. Voila would start the whole pool at once: the first page of a cold start then
      waits for every notebook run instead of one, and a pool refilling while a class opens its
      pages takes every core. A kernel started for a page (the pool empty, or not filled yet)
      starts at once; kernels that a page is connected to are never waited for.
    - **Culling.** Such a kernel counts as idle from the first time the culler sees it outside
      the pool, not from its last message. Voila hands a preheated kernel to a page when it
      serves the page's HTML, and the page connects a second or two later, once its scripts
      have loaded: a kernel that had waited in the pool longer than the idle timeout could be
      culled in that gap, leaving the page without widgets. Kernels with a page connected are
      never culled (``cull_connected`` stays False), and Voila keeps the pool's out of reach.
    """
    import asyncio

    from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
    from traitlets import TraitError

    class RoomKernelManager(AsyncMappingKernelManager):
        runs_at_once = max(1, (os.cpu_count() or 2) // 2)

        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            self._ever_connected: set[str] = set()
            self._unclaimed_since: dict[str, float] = {}
            self._one_run_at_a_time: asyncio.Lock | None = None
            self._closing = False

        def _running_its_notebook(self, kernel_id: str) -> bool:
            kernel = self._kernels.get(kernel_id)
            if kernel is None or kernel_id in self._ever_connected:
                return False
            try:  # a kernel still being set up has no last activity yet (a TraitError, which
                last = kernel.last_activity  # getattr's default does not catch): it is busy
            except (AttributeError, TraitError):
                return True
            return (getattr(kernel, "execution_state", "") != "idle" or last is None
                    or (datetime.datetime.now(datetime.timezone.utc) - last).total_seconds() < 1)

        async def start_kernel(self, *args, **kwargs):
            if kwargs.get("env", {}).get("VOILA_PREHEAT") != "True":  # for a page: at once
                return await super().start_kernel(*args, **kwargs)
            if self._one_run_at_a_time is None:
                self._one_run_at_a_time = asyncio.Lock()
            async with self._one_run_at_a_time:  # pool kernels queue here, in order
                deadline = time.monotonic() + 60.0
                while (not self._closing and time.monotonic() < deadline
                       and self._runs_under_way() >= self.runs_at_once):
                    await asyncio.sleep(0.2)
                return await super().start_kernel(*args, **kwargs)

        def _runs_under_way(self) -> int:
            """How many kernels are running their notebook. Waiting is only a courtesy to the
            machine: should looking fail, the kernel starts (a failed start is a dead page)."""
            try:
                return sum(map(self._running_its_notebook, list(self._kernels)))
            except Exception as error:  # noqa: BLE001
                self.log.warning("present: not waiting for the pool's runs (%r)", error)
                return 0

        async def shutdown_all(self, *args, **kwargs):
            self._closing = True  # kernels Voila still starts to shut them down: at once
            return await super().shutdown_all(*args, **kwargs)

        def notify_connect(self, kernel_id):
            self._ever_connected.add(kernel_id)
            self._unclaimed_since.pop(kernel_id, None)
            return super().notify_connect(kernel_id)

        async def cull_kernel_if_idle(self, kernel_id):
            if kernel_id not in self._ever_connected:
                since = self._unclaimed_since.setdefault(kernel_id, time.monotonic())
                if time.monotonic() - since < self.cull_idle_timeout:
                    return None
            try:
                return await super().cull_kernel_if_idle(kernel_id)
            finally:
                if kernel_id not in self:
                    self._ever_connected.discard(kernel_id)
                    self._unclaimed_since.pop(kernel_id, None)

    return RoomKernelManager


def serve(voila_args: list[str]) -> int:
    """Run Voila in this process with :func:`room_kernel_manager` as its kernel manager (what
    ``present.py --serve`` does, in the child process that :func:`main` starts)."""
    from voila.app import Voila

    module = sys.modules[__name__]
    module.RoomKernelManager = room_kernel_manager()
    # A closed terminal: stop as on SIGTERM (Voila's handler shuts the kernels down), not dead
    # at once with the kernels left running.
    signal.signal(signal.SIGHUP, lambda signum, frame: signal.raise_signal(signal.SIGTERM))
    class RoomVoila(Voila):
        def init_settings(self):  # Voila.start builds its tornado Application from these
            return {**super().init_settings(), "compress_response": True}

    RoomVoila.launch_instance(argv=[
        f"--VoilaConfiguration.multi_kernel_manager_class={__name__}.RoomKernelManager",
        *voila_args])
    return 0


def voila_argv(notebook: str, ip: str, port: int, token: str | None, pool: int,
               cull_idle: int, voila_args: list[str]) -> list[str]:
    """Voila's command line: the notebook, where it listens, the token, the pool of preheated
    kernels and the culling of idle ones; ``voila_args`` last, so that they can override. Voila
    runs through ``present.py --serve`` (:func:`serve`), for its kernel manager.

    The options are those Voila 0.5 honours: ``--token`` (``Voila.token``, which Voila hands to
    its identity provider), ``--preheat_kernel`` and ``--pool_size``
    (``VoilaConfiguration``), and the culling options of its kernel manager, a subclass of
    Jupyter Server's ``MappingKernelManager`` that never culls a kernel waiting in the pool.
    """
    argv = [sys.executable, str(Path(__file__).resolve()), "--serve", notebook, "--no-browser",
            f"--port={port}", "--Voila.port_retries=0", f"--Voila.ip={ip}",
            # A page being closed or reloaded asks Voila to shut its kernel down (a beacon);
            # Voila 0.5 sets no XSRF cookie and so refuses the request (voila#1458), and the
            # kernel would stay until culled. Besides it, the check guards only requests that
            # no other site can make anyway (they name a kernel's secret id, or are a DELETE)
            # and the token's login form.
            "--Voila.tornado_settings=disable_check_xsrf=True"]
    if token:
        argv.append(f"--token={token}")
    if pool > 0:
        argv += ["--preheat_kernel=True", f"--pool_size={pool}"]
    if cull_idle > 0:
        argv += [f"--MappingKernelManager.cull_idle_timeout={cull_idle}",
                 f"--MappingKernelManager.cull_interval={min(CULL_INTERVAL, cull_idle)}",
                 "--MappingKernelManager.cull_connected=False"]
    return argv + voila_args


def local_url(ip: str, port: int) -> str:
    """Where this machine reaches the server: loopback when it listens on every interface.

    >>> local_url("0.0.0.0", 8866), local_url("::", 8866), local_url("10.0.0.2", 80)
    ('http://127.0.0.1:8866/', 'http://[::1]:8866/', 'http://10.0.0.2:80/')
    """
    host = {"": "127.0.0.1", "*": "127.0.0.1", "0.0.0.0": "127.0.0.1", "::": "::1"}.get(ip, ip)
    return f"http://[{host}]:{port}/" if ":" in host else f"http://{host}:{port}/"


def kernel_model(base_url: str, token: str | None, kernel_id: str) -> dict:
    """Jupyter Server's model of one kernel (``GET api/kernels/<id>``): its ``execution_state``,
    ``last_activity`` (ISO time of its last message) and ``connections``."""
    request = urllib.request.Request(f"{base_url}api/kernels/{kernel_id}")
    if token:
        request.add_header("Authorization", f"token {token}")
    with urllib.request.urlopen(request, timeout=10) as response:
        return json.loads(response.read())


def is_warm(model: dict, now: datetime.datetime, quiet: float = 2.0) -> bool:
    """Whether a kernel is done running its notebook: idle, and silent for ``quiet`` s (between
    two cells a kernel is idle for milliseconds only).

    >>> now = datetime.datetime(2030, 1, 1, 12, 0, 10, tzinfo=datetime.timezone.utc)
    >>> is_warm({"execution_state": "idle", "last_activity": "2030-01-01T12:00:05Z"}, now)
    True
    >>> is_warm({"execution_state": "busy", "last_activity": "2030-01-01T12:00:05Z"}, now)
    False
    """
    last = datetime.datetime.fromisoformat(model["last_activity"].replace("Z", "+00:00"))
    return model["execution_state"] == "idle" and (now - last).total_seconds() >= quiet


def wait_until_warm(base_url: str, token: str | None, kernel_ids: list[str],
                    timeout: float = 900.0, quiet: float = 2.0) -> bool:
    """Until every kernel of ``kernel_ids`` (preheated ones, which run the notebook as soon as
    they start) is done with it (:func:`is_warm`); False after ``timeout`` s."""
    deadline = time.monotonic() + timeout
    waiting = list(kernel_ids)
    while waiting and time.monotonic() < deadline:
        now = datetime.datetime.now(datetime.timezone.utc)
        still = []
        for kernel_id in waiting:
            try:
                model = kernel_model(base_url, token, kernel_id)
            except urllib.error.HTTPError as error:
                if error.code == 404:  # shut down meanwhile: nothing to wait for
                    continue
                raise
            except (urllib.error.URLError, OSError):  # the server is busy: ask again
                still.append(kernel_id)
                continue
            if not is_warm(model, now, quiet):
                still.append(kernel_id)
        waiting = still
        if waiting:
            time.sleep(0.5)
    return not waiting


def banner(notebook: str, urls: list[tuple[str, str]], token: str | None, scale: float,
           pool: int, cull_idle: int) -> str:
    """What is printed once Voila listens: the addresses in full, then the settings."""
    width = max(len(u) for u, _ in urls) + 4
    lines = ["=" * max(width + 18, 60), f"planar3r: {notebook} as an app. Open:"]
    lines += [f"    {u:<{width}}({who})" for u, who in urls]
    if token:
        lines.append(f"token: {token}   (a page asked for without it gets a login page)")
    else:
        lines.append("no token: bound to loopback, only this machine can connect")
    kernels = (f"{_kernels(pool)} preheated" if pool > 0 else "a kernel started per page")
    culled = f", idle ones culled after {cull_idle} s" if cull_idle > 0 else ""
    lines.append(f"figures and readouts x {scale:g}; {kernels}{culled}. Stop with Ctrl-C.")
    lines.append(lines[0])
    return "\n".join(lines)


def _kernels(n: int) -> str:
    return f"{n} kernel{'s' if n != 1 else ''}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="present", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("notebook", help="the notebook, relative to the current folder")
    parser.add_argument("--ip", default="127.0.0.1",
                        help="the address to listen on (0.0.0.0: every interface)")
    parser.add_argument("--port", type=int, default=8866)
    parser.add_argument("--token", default="", help="the token (made up when needed if empty)")
    parser.add_argument("--scale", default="1.5", help="figures and readouts this much larger")
    parser.add_argument("--pool", type=int, default=DEFAULT_POOL,
                        help="kernels kept preheated (0: none, a kernel started per page)")
    parser.add_argument("--cull-idle", type=int, default=DEFAULT_CULL_IDLE, metavar="SECONDS",
                        help="shut down kernels idle this long with no page (0: never)")
    parser.epilog = "Options after -- are Voila's (VOILA_ARGS)."
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--serve"]:
        return serve(argv[1:])
    split = argv.index("--") if "--" in argv else len(argv)
    args = parser.parse_args(argv[:split])
    args.voila_args = argv[split + 1:]

    try:
        scale = parse_scale(args.scale)
    except ValueError as error:
        parser.error(str(error))
    if args.pool < 0:
        parser.error(f"--pool (POOL) must be 0 or more kernels, got {args.pool}")
    if not Path(args.notebook).is_file():
        parser.error(f"no notebook {args.notebook} in {Path.cwd()}")
    given, voila_args = token_option(args.voila_args)
    token = args.token or given
    if not token and not is_loopback(args.ip):
        token = make_token()
    check_port_free(args.ip, args.port)

    env = {**os.environ, SCALE_VARIABLE: f"{scale:g}", "PYTHONUNBUFFERED": "1"}
    command = voila_argv(args.notebook, args.ip, args.port, token, args.pool, args.cull_idle,
                         voila_args)
    text = banner(args.notebook, app_urls(args.ip, args.port, token), token, scale, args.pool,
                  args.cull_idle)
    launched = time.monotonic()
    child = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL)
    # Ctrl-C reaches Voila from the terminal itself (same process group): a second SIGINT from
    # here could interrupt its shutdown of the kernels. SIGTERM and SIGHUP are passed on.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, lambda signum, frame: child.send_signal(signum))

    out, lock = sys.stdout, threading.Lock()

    def say(text: str) -> None:
        with lock:
            out.write(text)
            out.flush()

    def announce_when_warm(kernel_ids: list[str]) -> None:
        try:
            warm = wait_until_warm(local_url(args.ip, args.port), token, kernel_ids)
        except (OSError, ValueError) as error:  # the server's answers: not worth a traceback
            say(f"present: cannot tell whether the kernels are warm ({error})\n")
            return
        if warm:
            say(f"present: ready, {_kernels(len(kernel_ids))} warm (the notebook ran in each, "
                f"{time.monotonic() - launched:.0f} s after the start): a page opened now is "
                "live at once\n")

    listening = announced = False
    pool_ids: list[str] = []
    assert child.stdout is not None
    for raw in child.stdout:
        line = raw.decode(errors="replace")
        say(line)
        if listening and not announced:  # the line after "is running at:" is Voila's URL
            announced = True
            say(text + "\n")
        listening = listening or bool(LISTENING.search(line))
        started = KERNEL_STARTED.search(line)
        if started and len(pool_ids) < args.pool:  # the first ones started fill the pool
            pool_ids.append(started.group(1))
            if len(pool_ids) == args.pool:
                threading.Thread(target=announce_when_warm, args=(pool_ids,),
                                 daemon=True).start()
    return child.wait()


if __name__ == "__main__":
    sys.exit(main())
