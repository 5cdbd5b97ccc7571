"""Serve one notebook to a room as a Voila app: what ``make present`` runs (in ``notebooks/``,
so that ``notebooks/voila.json`` applies and the cells tagged ``hide-in-app`` are left out).

    python ../tools/present.py 01_workspaces.ipynb [--ip IP] [--port PORT] [--token TOKEN]
                               [--scale S] [--pool N] [--cull-idle SECONDS] [-- VOILA_ARGS...]

- **Token.** Bound to a loopback address (127.0.0.1, the default) only this machine can connect,
  and no token is asked for unless one is given. Bound to any other address (``--ip=0.0.0.0``:
  every interface) the server never runs without one: when none is given, a new one is made,
  short enough to type. A request without it gets Voila's login page. A token given with
  ``--token``, or in the extra Voila options (``--token=X``, ``--Voila.token=X``), is kept.
- **URLs.** Once Voila answers, the full address of the app, token included, is printed for each
  of the machine's IPv4 addresses (``ip -o addr``, else what the host name resolves to), for the
  projector or to type; then a line once the preheated kernels are ready (``present: ready``).
- **Preheated kernels.** Voila's ``preheat_kernel`` pool: ``--pool`` kernels (10 unless told)
  run the notebook before anyone asks for it, so that a page opened then is live at once; each
  one a page takes is replaced a second later. A page closed or reloaded has its kernel shut
  down (Voila's beacon, XSRF checks on); a kernel idle for ``--cull-idle`` seconds with no page
  connected (a laptop shut, a browser gone) is culled; those of open pages, and the pool's, are
  kept (see :mod:`presenter.pool` and :mod:`presenter.identity`).
- **Compressed.** Responses are gzip-compressed (:mod:`presenter.voila_internals`): a page's
  5.3 MB, nearly all of it Voila's and the widgets' JavaScript, travel as 1.7 MB, for thirty
  laptops on one Wi-Fi.
- **Scale.** ``PLANAR3R_SCALE`` is set for the kernels: :mod:`planar3r.ui.live` draws the figures
  and readouts that much larger (:func:`planar3r.ui.environment.display_scale`), the figures no
  wider than a 1280 px window.
- **Quiet and offline.** The kernels talk to the server over ipc sockets in a short temporary
  folder (``--Voila.connection_dir_root`` in ``VOILA_ARGS`` sets another, of at most 42
  characters), not TCP; the page is Voila's lab template without its links to a CDN
  (:mod:`presenter.templates`); the log drops only Jupyter Server's "Notebook ... is not
  trusted" warnings (:class:`presenter.voila_internals.NotTrustedFilter`).

The port is checked before Voila starts, and Voila is told not to move to another one: the
printed address is the one that works. Ctrl-C (or SIGTERM, or the terminal closing) stops Voila
and its kernels. Voila runs in a child process (``present.py --serve``), whose log is passed on.

The work is done by the package :mod:`presenter` beside this script, one module per job
(addresses and token, the kernel pool, the identity provider, Voila's launch, supervision);
its names used by the tests are available here too.

>>> voila_argv("01_workspaces.ipynb", "127.0.0.1", 8866, None, 0, 0, [])[2:4]
['--serve', '01_workspaces.ipynb']
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # planar3r, also when it is not installed
sys.path.insert(0, str(Path(__file__).resolve().parent))  # presenter

from presenter.addresses import (  # noqa: E402, F401 -- names used by the tests
    EVERY_INTERFACE,
    TOKEN_ALPHABET,
    app_urls,
    check_port_free,
    is_loopback,
    local_url,
    machine_addresses,
    make_token,
    token_option,
)
from presenter.launch import CULL_INTERVAL, cells_to_run, serve, voila_argv  # noqa: E402, F401
from presenter.supervise import (  # noqa: E402, F401
    banner,
    is_warm,
    kernel_model,
    run,
    wait_until_warm,
)
from presenter.templates import page_env  # noqa: E402

from planar3r.ui.environment import SCALE_VARIABLE, parse_scale  # noqa: E402

DEFAULT_POOL = 10
DEFAULT_CULL_IDLE = 600  # s
#: How much larger the figures and readouts are drawn unless told (the Makefile's SCALE too).
DEFAULT_SCALE = "1.5"
#: The longest folder for the kernels' connection files: their ipc sockets
#: (``<folder>/voila_XXXXXXXX/kernel-<uuid>-ipc-<n>``, 65 characters more) must fit the 107
#: bytes of a Unix socket's path.
CONNECTION_DIR_MAX = 42
CONNECTION_DIR_OPTION = "--Voila.connection_dir_root"


def connection_dir(voila_args: list[str]) -> tuple[str | None, list[str]]:
    """The kernels' connection files' folder given in Voila's options
    (``--Voila.connection_dir_root=DIR``, the last one given), and the options without it.

    >>> connection_dir(["--Voila.connection_dir_root=/tmp/k", "--theme=dark"])
    ('/tmp/k', ['--theme=dark'])
    """
    given, rest = None, []
    for arg in voila_args:
        if arg.startswith(CONNECTION_DIR_OPTION + "="):
            given = arg.split("=", 1)[1]
        else:
            rest.append(arg)
    return given, rest


def short_temporary_folder() -> str:
    """A new folder for the kernels' connection files and sockets, with a short path: in the
    temporary folder if its path is short, else in /tmp."""
    root = tempfile.gettempdir()
    if len(root) > CONNECTION_DIR_MAX - len("/present-XXXXXXXX"):
        root = "/tmp"
    return tempfile.mkdtemp(prefix="present-", dir=root)


def room_kernel_manager() -> type:
    """The room's kernel manager class (:class:`presenter.pool.RoomKernelManager`), imported
    only when asked for (it needs Jupyter Server)."""
    from presenter.pool import RoomKernelManager

    return RoomKernelManager


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="present", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("notebook", help="the notebook, relative to the current folder")
    parser.add_argument("--ip", default="127.0.0.1",
                        help="the address to listen on (0.0.0.0: every interface)")
    parser.add_argument("--port", type=int, default=8866)
    parser.add_argument("--token", default="", help="the token (made up when needed if empty)")
    parser.add_argument("--scale", default=DEFAULT_SCALE,
                        help="figures and readouts this much larger")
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
    if not is_loopback(args.ip) and any("disable_check_xsrf" in a for a in args.voila_args):
        parser.error(f"XSRF checks stay on when the server listens beyond loopback (--ip "
                     f"{args.ip}): leave disable_check_xsrf out of VOILA_ARGS")
    given, voila_args = token_option(args.voila_args)
    token = args.token or given
    if not token and not is_loopback(args.ip):
        token = make_token()
    folder, voila_args = connection_dir(voila_args)
    if folder is not None and len(os.path.abspath(folder)) > CONNECTION_DIR_MAX:
        parser.error(f"{CONNECTION_DIR_OPTION} must be a folder of at most {CONNECTION_DIR_MAX} "
                     f"characters (the kernels' sockets are made in it), got {folder!r}")
    check_port_free(args.ip, args.port)

    env = page_env({**os.environ, SCALE_VARIABLE: f"{scale:g}", "PYTHONUNBUFFERED": "1"})
    made = folder is None
    folder = short_temporary_folder() if made else os.path.abspath(folder)
    command = voila_argv(args.notebook, args.ip, args.port, token, args.pool, args.cull_idle,
                         voila_args, launched_at=time.time(), connection_dir=folder,
                         cells_to_run=cells_to_run(Path(args.notebook).resolve()))
    text = banner(args.notebook, app_urls(args.ip, args.port, token), token, scale, args.pool,
                  args.cull_idle)
    try:
        return run(command, env, local_url(args.ip, args.port), token, text)
    finally:
        if made:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
