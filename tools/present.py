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
  and readouts that much larger (:func:`planar3r.ui.environment.display_scale`).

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
import sys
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
from presenter.launch import CULL_INTERVAL, serve, voila_argv  # noqa: E402, F401
from presenter.supervise import (  # noqa: E402, F401
    banner,
    is_warm,
    kernel_model,
    run,
    wait_until_warm,
)

from planar3r.ui.environment import SCALE_VARIABLE, parse_scale  # noqa: E402

DEFAULT_POOL = 10
DEFAULT_CULL_IDLE = 600  # s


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
    if not is_loopback(args.ip) and any("disable_check_xsrf" in a for a in args.voila_args):
        parser.error(f"XSRF checks stay on when the server listens beyond loopback (--ip "
                     f"{args.ip}): leave disable_check_xsrf out of VOILA_ARGS")
    given, voila_args = token_option(args.voila_args)
    token = args.token or given
    if not token and not is_loopback(args.ip):
        token = make_token()
    check_port_free(args.ip, args.port)

    env = {**os.environ, SCALE_VARIABLE: f"{scale:g}", "PYTHONUNBUFFERED": "1"}
    command = voila_argv(args.notebook, args.ip, args.port, token, args.pool, args.cull_idle,
                         voila_args, launched_at=time.time())
    text = banner(args.notebook, app_urls(args.ip, args.port, token), token, scale, args.pool,
                  args.cull_idle)
    return run(command, env, local_url(args.ip, args.port), token, text)


if __name__ == "__main__":
    sys.exit(main())
