"""Voila's launch: its command line (:func:`voila_argv`), and the child process that runs it
(:func:`serve`, what ``present.py --serve`` does) with the room's kernel manager
(:mod:`presenter.pool`) and identity provider (:mod:`presenter.identity`), both named by their
import path in Voila's public configuration."""

from __future__ import annotations

import signal
import sys
from pathlib import Path

from .templates import voila_options

#: Every how many seconds the culler looks, at most.
CULL_INTERVAL = 60  # s
#: How long Voila's executor waits, after a cell's reply, for the rest of its output, s.
#: nbclient's 4 s is not enough on a busy machine while the pool fills (kernels running their
#: notebook on every core): the output that comes later is dropped, and the page Voila then
#: serves from that kernel has no explorer. Waiting only costs time when the output is late.
IOPUB_TIMEOUT = 60  # s
#: The classes Voila is configured with, by import path (this folder is on ``sys.path``).
KERNEL_MANAGER = "presenter.pool.RoomKernelManager"
IDENTITY_PROVIDER = "presenter.identity.RoomIdentityProvider"
#: The command line script that runs :func:`serve` with ``--serve``.
SCRIPT = Path(__file__).resolve().parents[1] / "present.py"


def voila_argv(notebook: str, ip: str, port: int, token: str | None, pool: int,
               cull_idle: int, voila_args: list[str], launched_at: float | None = None,
               connection_dir: str | None = None, cells_to_run: int = 0) -> list[str]:
    """Voila's command line: the notebook, where it listens, the token, the pool of preheated
    kernels and the culling of idle ones, the page's template (:mod:`presenter.templates`), the
    kernels on ipc sockets in ``connection_dir`` (a short path: a socket's fits 107 bytes) if
    given; ``voila_args`` last, so that they can override. Voila runs through ``present.py
    --serve`` (:func:`serve`).

    Kernels talk to the server over local (ipc) sockets, which only this machine's processes
    with the folder's permissions reach, rather than over TCP on loopback, which any local user
    reaches, and about which every kernel warns.

    The options are Voila 0.5's and Jupyter Server's public configuration: ``--token``
    (``Voila.token``, which Voila hands to its identity provider), ``--preheat_kernel`` and
    ``--pool_size`` (``VoilaConfiguration``), the kernel manager class
    (``VoilaConfiguration.multi_kernel_manager_class``, which Voila makes its pool of) and its
    culling options (``MappingKernelManager``), the identity provider class
    (``Voila.identity_provider_class``), how long its executor waits for a cell's output
    (``VoilaExecutor.iopub_timeout``, :data:`IOPUB_TIMEOUT`). XSRF checks stay on (see
    :mod:`presenter.identity`).

    >>> argv = voila_argv("01.ipynb", "0.0.0.0", 9000, "abcd", 3, 60, ["--theme=dark"],
    ...                   connection_dir="/tmp/present-x")
    >>> [a for a in argv if "token" in a or "pool_" in a or "transport" in a], argv[-1]
    (['--KernelManager.transport=ipc', '--token=abcd', '--pool_size=3'], '--theme=dark')
    >>> any("xsrf" in a for a in argv), "--VoilaExecutor.iopub_timeout=60" in argv
    (False, True)
    """
    argv = [sys.executable, str(SCRIPT), "--serve", notebook, "--no-browser",
            f"--port={port}", "--Voila.port_retries=0", f"--Voila.ip={ip}",
            f"--VoilaConfiguration.multi_kernel_manager_class={KERNEL_MANAGER}",
            f"--Voila.identity_provider_class={IDENTITY_PROVIDER}",
            f"--VoilaExecutor.iopub_timeout={IOPUB_TIMEOUT}", *voila_options()]
    if connection_dir is not None:
        argv += ["--KernelManager.transport=ipc", f"--Voila.connection_dir_root={connection_dir}"]
    if launched_at is not None:
        argv.append(f"--RoomKernelManager.launched_at={launched_at!r}")
    if token:
        argv.append(f"--token={token}")
    if pool > 0:
        argv += ["--preheat_kernel=True", f"--pool_size={pool}",
                 f"--RoomKernelManager.ready_pool={pool}"]
    if cells_to_run > 0:
        argv.append(f"--RoomKernelManager.cells_to_run={cells_to_run}")
    if cull_idle > 0:
        argv += [f"--MappingKernelManager.cull_idle_timeout={cull_idle}",
                 f"--MappingKernelManager.cull_interval={min(CULL_INTERVAL, cull_idle)}",
                 "--MappingKernelManager.cull_connected=False"]
    return argv + voila_args


def cells_to_run(notebook: Path) -> int:
    """How many code cells Voila runs of ``notebook``: those with code, but for the cells that
    the ``voila.json`` beside it removes by tag (``TagRemovePreprocessor.remove_cell_tags``).

    >>> cells_to_run(Path(__file__).resolve().parents[2] / "notebooks" / "01_workspaces.ipynb")
    2
    """
    import json

    import nbformat

    config = notebook.parent / "voila.json"
    removed = set()
    if config.exists():
        removed = set(json.loads(config.read_text()).get("TagRemovePreprocessor", {})
                      .get("remove_cell_tags", []))
    cells = nbformat.read(notebook, as_version=4).cells
    return sum(1 for c in cells if c.cell_type == "code" and c.source.strip()
               and not removed & set(c.metadata.get("tags", [])))


def serve(voila_args: list[str]) -> int:
    """Run Voila in this process with ``voila_args`` (:func:`voila_argv` after ``--serve``)."""
    import logging

    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # presenter, by import path
    from .zygote import Zygote

    Zygote.instance().start()  # its imports beside Voila's (the pool's kernels are forked)
    from .voila_internals import NotTrustedFilter, RoomVoila

    # the application's log (traitlets names it after the class), which the contents manager
    # logs through: without the "not trusted" warnings
    logging.getLogger(RoomVoila.__name__).addFilter(NotTrustedFilter())
    # A closed terminal: stop as on SIGTERM (Voila's handler shuts the kernels down), not dead
    # at once with the kernels left running.
    signal.signal(signal.SIGHUP, lambda signum, frame: signal.raise_signal(signal.SIGTERM))
    RoomVoila.launch_instance(argv=voila_args)
    return 0
