"""The kernel manager of the room's pool of preheated kernels, which Voila's
``--VoilaConfiguration.multi_kernel_manager_class`` takes (Voila makes its pool of it, with
``preheat_kernel`` and ``pool_size``). It uses Jupyter Server's public kernel-manager API only:
it overrides the documented methods ``start_kernel``, ``shutdown_all``, ``notify_connect``,
``cull_kernel_if_idle`` and ``start_watching_activity`` / ``stop_watching_activity`` (where it
also listens to each kernel's IOPub channel, ``connect_iopub``, with the kernel's own session),
and reads kernels through ``list_kernel_ids``, ``get_kernel`` and ``kernel_model``; its
settings are traitlets configuration (``--RoomKernelManager.ready_pool``, ``cells_to_run``).
"""

from __future__ import annotations

import asyncio
import datetime
import os
import sys
import time

from jupyter_client.session import Session
from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
from traitlets import Float, Int, TraitError, default

from .supervise import is_warm, plural_kernels

#: What Voila's own first request to a kernel sets (``os.environ["VOILA_KERNEL_ID"] = ...``,
#: voila/notebook_renderer.py, before the notebook's cells): an execute request that is not a
#: cell, left out of the count of cells run.
VOILA_PREAMBLE = "VOILA_KERNEL_ID"

#: How long the ready line waits for the pool's kernels to run their notebook, in s.
READY_TIMEOUT = 900.0


def _say(line: str) -> None:
    """One line on stdout, in one write (the presenter passes the log on by whole lines)."""
    sys.stdout.write(line + "\n")
    sys.stdout.flush()


class RoomKernelManager(AsyncMappingKernelManager):
    """Jupyter Server's kernel manager, which Voila turns into its pool of preheated kernels,
    with three changes, about kernels that no page has connected to yet (the pool's, and those
    just handed to a page):

    - **A few notebook runs at a time in the pool.** A kernel for the pool starts only while
      fewer than ``runs_at_once`` of those kernels are still running their notebook (it waits
      a minute at most): every core while the pool fills for the first time (nobody is in the
      room yet), half of them after (one on two), when a pool refilling while a class opens
      its pages would take every core; and after, only once no page has connected for
      :data:`PAGES_FIRST_S` seconds (pages arriving have the machine first). Voila would
      start the whole pool at once: the first
      page of a cold start would then wait for every notebook run instead of one. A kernel
      started for a page (the pool empty, or not filled yet) starts at once; kernels that a
      page is connected to are never waited for.
    - **When a notebook has run.** With ``cells_to_run`` (the number of code cells Voila runs,
      which ``present.py`` counts), a kernel has run its notebook once it reported itself idle
      after that many execute requests (its IOPub status messages, counted as they come; Voila's
      own first request, which sets ``VOILA_KERNEL_ID``, is not a cell and is not counted):
      exact, at once. Without it, once it is idle and has been silent for a second.
    - **Culling.** Such a kernel counts as idle from the first time the culler sees it outside
      the pool, not from its last message. Voila hands a preheated kernel to a page when it
      serves the page's HTML, and the page connects a second or two later, once its scripts
      have loaded: a kernel that had waited in the pool longer than the idle timeout could be
      culled in that gap, leaving the page without widgets. Kernels with a page connected are
      never culled (``cull_connected`` stays False), and Voila keeps the pool's out of reach.
    - **Ready.** Once the first ``ready_pool`` kernels started for the pool have run their
      notebook, ``present: ready, N kernels warm ...`` is printed on stdout (what instructors
      wait for, and the tests).
    """

    cores = os.cpu_count() or 2

    @default("kernel_manager_class")
    def _forking(self) -> str:
        """Each kernel forked from the room's zygote (:mod:`presenter.forking`)."""
        return "presenter.forking.ForkingKernelManager"

    ready_pool = Int(0, help="Print 'present: ready' once this many pool kernels are warm "
                             "(0: never).").tag(config=True)
    cells_to_run = Int(0, help="How many code cells Voila runs in a kernel for the notebook "
                               "(0: unknown; a kernel counts as done once idle and silent "
                               "for a second).").tag(config=True)
    launched_at = Float(0.0, help="When the presenter started (time.time()), for the ready "
                                  "line; 0: when this manager was made.").tag(config=True)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._ever_connected: set[str] = set()
        self._unclaimed_since: dict[str, float] = {}
        self._one_run_at_a_time: asyncio.Lock | None = None
        self._closing = False
        self._pool_started: list[str] = []
        self._announcer: asyncio.Task | None = None
        self._launched = self.launched_at or time.time()
        self._ready = False
        self._cells_run: dict[str, int] = {}  # execute requests each kernel finished
        self._counters: dict[str, object] = {}  # their IOPub streams
        self._last_connect = -float("inf")  # when a page last connected (time.monotonic())

    @property
    def runs_at_once(self) -> int:
        """Notebook runs at once in the pool: every core until it is ready, half after."""
        return self.cores if not self._ready else max(1, self.cores // 2)

    def ran_its_notebook(self, kernel_id: str) -> bool | None:
        """Whether the kernel has run every cell of the notebook (``cells_to_run``); None when
        that is not known (no count, or not watched)."""
        if not self.cells_to_run or kernel_id not in self._cells_run:
            return None
        return self._cells_run[kernel_id] >= self.cells_to_run

    def start_watching_activity(self, kernel_id):
        super().start_watching_activity(kernel_id)
        if not self.cells_to_run:
            return
        kernel = self.get_kernel(kernel_id)
        session = Session(config=kernel.session.config, key=kernel.session.key)
        stream = kernel.connect_iopub()
        self._cells_run[kernel_id] = 0
        preambles: set[str] = set()  # Voila's own requests, not cells of the notebook

        def count(parts) -> None:
            try:
                _, parts = session.feed_identities(parts)
                msg = session.deserialize(parts)
            except Exception:  # noqa: BLE001 -- not a message of this session: not counted
                return
            kind, parent = msg["header"]["msg_type"], msg["parent_header"]
            if kind == "execute_input" and VOILA_PREAMBLE in msg["content"].get("code", ""):
                preambles.add(parent.get("msg_id"))
            elif (kind == "status" and parent.get("msg_type") == "execute_request"
                    and msg["content"].get("execution_state") == "idle"
                    and parent.get("msg_id") not in preambles):
                self._cells_run[kernel_id] = self._cells_run.get(kernel_id, 0) + 1

        stream.on_recv(count)
        self._counters[kernel_id] = stream

    def stop_watching_activity(self, kernel_id):
        stream = self._counters.pop(kernel_id, None)
        if stream is not None and not stream.socket.closed:
            stream.close()
        self._cells_run.pop(kernel_id, None)
        return super().stop_watching_activity(kernel_id)

    #: With the cells counted, how long an idle kernel must have been silent to count as done
    #: all the same (a cell that failed stops the run short of the count), s.
    STALLED_S = 10.0

    def _running_its_notebook(self, kernel_id: str) -> bool:
        if kernel_id in self._ever_connected or kernel_id not in self:
            return False
        ran = self.ran_its_notebook(kernel_id)
        if ran:
            return False
        kernel = self.get_kernel(kernel_id)
        try:  # a kernel still being set up has no last activity yet (a TraitError, which
            last = kernel.last_activity  # getattr's default does not catch): it is busy
        except (AttributeError, TraitError):
            return True
        quiet = self.STALLED_S if ran is not None else 1.0
        return (getattr(kernel, "execution_state", "") != "idle" or last is None
                or (datetime.datetime.now(datetime.timezone.utc) - last).total_seconds() < quiet)

    async def start_kernel(self, *args, **kwargs):
        if kwargs.get("env", {}).get("VOILA_PREHEAT") != "True":  # for a page: at once
            return await super().start_kernel(*args, **kwargs)
        if self._one_run_at_a_time is None:
            self._one_run_at_a_time = asyncio.Lock()
        async with self._one_run_at_a_time:  # pool kernels queue here, in order
            deadline = time.monotonic() + 60.0
            while (not self._closing and time.monotonic() < deadline
                   and (self._runs_under_way() >= self.runs_at_once
                        or self._pages_arriving())):
                await asyncio.sleep(0.05)
            kernel_id = await super().start_kernel(*args, **kwargs)
        self._started_for_the_pool(kernel_id)
        return kernel_id

    #: After the pool is ready, how long since the last page connected a kernel for the pool
    #: waits, s: while a class opens its pages, they have the machine first.
    PAGES_FIRST_S = 5.0

    def _pages_arriving(self) -> bool:
        """Whether pages are arriving: the pool ready, and a page connected in the last
        :data:`PAGES_FIRST_S` s."""
        return self._ready and time.monotonic() - self._last_connect < self.PAGES_FIRST_S

    def _runs_under_way(self) -> int:
        """How many kernels are running their notebook. Waiting is only a courtesy to the
        machine: should looking fail, the kernel starts (a failed start is a dead page)."""
        try:
            return sum(map(self._running_its_notebook, self.list_kernel_ids()))
        except Exception as error:  # noqa: BLE001
            self.log.warning("present: not waiting for the pool's runs (%r)", error)
            return 0

    def _started_for_the_pool(self, kernel_id: str) -> None:
        if len(self._pool_started) >= self.ready_pool:
            return
        self._pool_started.append(kernel_id)
        if len(self._pool_started) == self.ready_pool:
            self._announcer = asyncio.ensure_future(self._announce_when_warm())

    async def _announce_when_warm(self) -> None:
        """Print the ready line once every kernel the pool started first is warm
        (:func:`presenter.supervise.is_warm` on its :meth:`kernel_model`), or say why not."""
        waiting, deadline = list(self._pool_started), time.monotonic() + READY_TIMEOUT
        try:
            while waiting and not self._closing and time.monotonic() < deadline:
                now = datetime.datetime.now(datetime.timezone.utc)
                waiting = [k for k in waiting  # one shut down meanwhile: not waited for
                           if k in self and not self._warm(k, now)]
                if waiting:
                    await asyncio.sleep(0.05)
        except Exception as error:  # noqa: BLE001 -- the server's state: not worth a traceback
            _say(f"present: cannot tell whether the kernels are warm ({error!r})")
            return
        self._ready = True
        if not waiting:
            n = len(self._pool_started)
            _say(f"present: ready, {plural_kernels(n)} warm (the notebook ran in each, "
                 f"{time.time() - self._launched:.0f} s after the start): a page opened now is "
                 "live at once")

    def _warm(self, kernel_id: str, now: datetime.datetime) -> bool:
        """Whether a pool kernel is done with its notebook: every cell run (exact), else idle
        and silent for 2 s (:func:`presenter.supervise.is_warm`; with the cells counted, for
        :data:`STALLED_S`: a run stopped short by a failing cell)."""
        ran = self.ran_its_notebook(kernel_id)
        if ran:
            return True
        quiet = self.STALLED_S if ran is not None else 2.0
        return is_warm(self.kernel_model(kernel_id), now, quiet=quiet)

    async def shutdown_all(self, *args, **kwargs):
        self._closing = True  # kernels Voila still starts to shut them down: at once
        return await super().shutdown_all(*args, **kwargs)

    def notify_connect(self, kernel_id):
        self._last_connect = time.monotonic()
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
