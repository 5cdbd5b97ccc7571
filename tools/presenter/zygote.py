"""The room's kernels forked from one process that has imported what every notebook's app
imports (a *zygote*), instead of each started as a new Python that imports it all again.

A kernel started by Jupyter is a new interpreter: ipykernel, IPython, numpy, matplotlib,
ipywidgets, ipympl and planar3r imported anew (about 2 s of a core, and 70 MB of memory of its
own, in each). Forked from a process that has already imported them, a kernel is made in
milliseconds and ready in a fraction of a second, and much of the memory those imports take
stays one copy shared by every kernel of the room (copy-on-write: a page is copied only when a
kernel writes it -- CPython writes an object's reference count whenever it is used, so about
half of it is copied in the end; ``gc.freeze`` keeps the garbage collector from writing to
every object it would otherwise visit). Each kernel's PSS
-- its own pages, plus its share of the shared ones -- is smaller than a new interpreter's
(``make bench``'s memory rows: about two thirds of it, the zygote's share included).

How (the Jupyter side, :mod:`presenter.forking`, uses Jupyter Client's public API only):

- :class:`presenter.forking.ForkingKernelManager`, the room's per-kernel manager (the pool's
  ``kernel_manager_class``), gives each kernel a :class:`presenter.forking.ZygoteProvisioner`:
  Jupyter's local provisioner, except that it asks the zygote (:meth:`Zygote.fork`) for the
  kernel when its command is IPython's kernel (``python -m ipykernel_launcher -f FILE``, the
  one kernel the notebooks use, :func:`forkable`); any other command, or a zygote that failed,
  is started as before, by ``Popen``;
- the kernel it gets back is a :class:`ForkedKernel`, which answers Jupyter as a ``Popen``
  would (``poll``, ``wait``, ``send_signal``, ``kill``) through a *pidfd* (Linux): the kernel
  is the zygote's child, not the server's;
- :func:`main` is the zygote: it imports :data:`PRELOAD`, draws one mathtext label (the parser
  and the fonts built once), freezes the heap, then forks a kernel for every request it reads
  (the command, the environment, the folder, one JSON line), answers with its pid, and reaps
  the kernels that exit. The kernel, in the child: its own process group, the
  request's environment and folder, a new random seed, then ``ipykernel``'s kernel
  application with the command's arguments; once its shell exists, and before it runs, the
  kernel does what the preloaded modules do when imported in a kernel and could not in the
  zygote, which had no shell (:func:`_join_the_shell`: the widgets' comm targets, above all).
  The zygote ends when the server does (``PR_SET_PDEATHSIG``) or when its request pipe
  closes.

Every kernel gets the environment Jupyter gives it (``os.environ`` replaced in the child), so
``app_mode()``, ``PLANAR3R_SCALE`` and the rest read what a started kernel would. What cannot
follow: the process's initial environment block (``/proc/PID/environ``) is the zygote's, which
it inherited from the server -- the same run identifiers (``PLANAR3R_RUN_IDS``), so the
clean-up finds them.
"""

from __future__ import annotations

import asyncio
import gc
import importlib
import json
import os
import select
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

#: What the zygote imports before it forks: what a notebook's app imports (its set-up cell
#: and explorer), and the kernel itself.
PRELOAD = ("ipykernel.kernelapp", "ipykernel.ipkernel", "numpy", "matplotlib",
           "matplotlib.pyplot", "ipywidgets", "ipympl.backend_nbagg", "planar3r.ui.cells",
           "planar3r.ui.explorers.workspaces", "planar3r.ui.explorers.singularities",
           "planar3r.ui.explorers.surface", "planar3r.ui.explorers.trajectory")

#: The kernel command the zygote can run: ``[python, "-m", "ipykernel_launcher", ...]``.
KERNEL_MODULE = "ipykernel_launcher"

#: How long the server waits for the zygote to answer a request, s (it forks at once; its
#: imports, the first time, take a few seconds).
ANSWER_TIMEOUT = 120.0

_PR_SET_PDEATHSIG = 1
#: Room on the zygote's command line for a kernel's (:func:`_show_command`), bytes.
COMMAND_ROOM = 1024
#: What ipykernel makes matplotlib's backend when the environment names none.
INLINE = "module://matplotlib_inline.backend_inline"
#: In the zygote: the backend matplotlib was imported with.
_imported_backend = ""


def forkable(cmd: list[str]) -> bool:
    """Whether ``cmd`` is IPython's kernel run by this Python, which the zygote can fork."""
    return (len(cmd) >= 3 and cmd[1:3] == ["-m", KERNEL_MODULE]
            and os.path.realpath(cmd[0]) == os.path.realpath(sys.executable))


class ForkedKernel:
    """A kernel the zygote forked, for Jupyter as a ``subprocess.Popen`` of it: its ``pid``,
    ``poll``, ``wait``, ``send_signal``, ``terminate`` and ``kill``, through a pidfd (the
    kernel is the zygote's child: it cannot be waited for here). Its exit status is not known
    here; an exited kernel's ``returncode`` is 0 (-9 after :meth:`kill`)."""

    stdin = stdout = stderr = None

    def __init__(self, pid: int) -> None:
        self.pid = pid
        self.returncode: int | None = None
        self._killed = False
        try:
            self._fd: int | None = os.pidfd_open(pid)
        except ProcessLookupError:  # already gone
            self._fd = None
            self.returncode = 0

    def poll(self) -> int | None:
        if self.returncode is None and self._fd is not None:
            ready, _, _ = select.select([self._fd], [], [], 0)
            if ready:
                self._exited()
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        if self.returncode is None and self._fd is not None:
            ready, _, _ = select.select([self._fd], [], [], timeout)
            if not ready:
                raise subprocess.TimeoutExpired(f"kernel {self.pid}", timeout or 0.0)
            self._exited()
        return self.returncode if self.returncode is not None else 0

    def _exited(self) -> None:
        self.returncode = -signal.SIGKILL if self._killed else 0
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def send_signal(self, signum: int) -> None:
        if self.poll() is None:
            if signum == signal.SIGKILL:
                self._killed = True
            os.kill(self.pid, signum)

    def terminate(self) -> None:
        self.send_signal(signal.SIGTERM)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)


_THE_ZYGOTE: Zygote | None = None


class Zygote:
    """The server's end of the zygote: started on the first request, restarted if it died;
    :meth:`fork` asks it for a kernel."""

    def __init__(self) -> None:
        self.process: subprocess.Popen | None = None
        self._requests = self._answers = -1
        self._lock = asyncio.Lock()
        self._asked = 0  # requests sent: each answer names the one it answers
        self._unread = b""

    @staticmethod
    def instance() -> Zygote:
        """The server's one zygote."""
        global _THE_ZYGOTE
        if _THE_ZYGOTE is None:
            _THE_ZYGOTE = Zygote()
        return _THE_ZYGOTE

    def start(self) -> None:
        """Start the zygote now (it imports for a few seconds), unless it runs: the server
        calls this before it imports Voila, so that both imports overlap."""
        if not self._alive():
            self._start()

    def _start(self) -> None:
        self._close_pipes()  # a zygote that died: its pipes with it
        request_r, request_w = os.pipe()
        answer_r, answer_w = os.pipe()
        self.process = subprocess.Popen(
            [sys.executable, __file__, str(request_r), str(answer_w), "." * COMMAND_ROOM],
            pass_fds=(request_r, answer_w), stdin=subprocess.DEVNULL,
            cwd=str(Path(__file__).resolve().parents[1]))
        os.close(request_r)
        os.close(answer_w)
        self._requests, self._answers, self._unread = request_w, answer_r, b""

    def stop(self, timeout: float = 10.0) -> None:
        """End the zygote (its request pipe closed: it returns), its kernels left to their
        managers; killed if it has not ended within ``timeout`` s."""
        if self.process is None:
            return
        self._close_pipes()
        try:
            self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self.process = None

    def _close_pipes(self) -> None:
        for fd in (self._requests, self._answers):
            if fd >= 0:
                os.close(fd)
        self._requests = self._answers = -1

    def _alive(self) -> bool:
        return self.process is not None and self.process.poll() is None

    async def fork(self, cmd: list[str], env: dict[str, str], cwd: str) -> ForkedKernel:
        """A kernel forked for ``cmd`` (see :func:`forkable`) with ``env`` in ``cwd``."""
        async with self._lock:
            self.start()
            self._asked += 1
            request = json.dumps({"id": self._asked, "argv": cmd, "env": env, "cwd": cwd})
            os.write(self._requests, request.encode() + b"\n")
            pid = await asyncio.get_running_loop().run_in_executor(None, self._answer,
                                                                   self._asked)
        return ForkedKernel(pid)

    def _answer(self, asked: int) -> int:
        """The pid the zygote answers request ``asked`` with. A late answer to a request given
        up on (its kernel then started by ``Popen``) is a kernel nobody manages: stopped."""
        deadline = time.monotonic() + ANSWER_TIMEOUT
        while True:
            while b"\n" not in self._unread:
                ready, _, _ = select.select([self._answers], [], [],
                                            max(0.0, deadline - time.monotonic()))
                chunk = os.read(self._answers, 4096) if ready else b""
                if not chunk:
                    raise RuntimeError("the zygote did not answer")
                self._unread += chunk
            line, self._unread = self._unread.split(b"\n", 1)
            answer = json.loads(line)
            if answer["id"] == asked:
                return int(answer["pid"])
            try:
                os.kill(int(answer["pid"]), signal.SIGKILL)
            except ProcessLookupError:
                pass


# -- the zygote ----------------------------------------------------------------------------

def _die_with_parent() -> None:
    """SIGTERM to this process when the server that started it ends (Linux)."""
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
    except (OSError, AttributeError):
        pass


def _preload() -> None:
    global _imported_backend
    # What ipykernel sets before the kernel's code runs, set before matplotlib reads it.
    os.environ.setdefault("MPLBACKEND", INLINE)
    _imported_backend = os.environ["MPLBACKEND"]
    for name in PRELOAD:
        importlib.import_module(name)
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(figsize=(1, 1))
    FigureCanvasAgg(figure)
    figure.text(0.5, 0.5, "$q_2$ [deg]")
    figure.canvas.draw()  # the fonts loaded and the mathtext parser built, once for all
    gc.collect()
    gc.freeze()  # every object so far is left alone by the collector: its pages stay shared


def _reap(signum: int, frame: Any) -> None:
    while True:
        try:
            pid, _ = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            return


def _show_command(argv: list[str]) -> None:
    """Make this process's command line (``/proc/PID/cmdline``, what ``ps`` and the clean-up
    read) ``argv``, written over the zygote's own (started with :data:`COMMAND_ROOM` bytes of
    room for it): a forked kernel is listed as the kernel it is, with its connection file."""
    fields = Path("/proc/self/stat").read_text().rsplit(")", 1)[1].split()
    start, end = int(fields[45]), int(fields[46])  # arg_start, arg_end: stat's 48th and 49th
    data = b"\0".join(arg.encode() for arg in argv) + b"\0"
    if len(data) <= end - start:
        with open("/proc/self/mem", "r+b", buffering=0) as memory:
            memory.seek(start)
            memory.write(data.ljust(end - start, b"\0"))


def _join_the_shell() -> None:
    """In a forked kernel, once its shell exists: what the preloaded modules do when they are
    imported in a kernel, which they could not do in the zygote (no shell yet, ``get_ipython()``
    was None there), so that a forked kernel is the one a started kernel would be.

    - ipywidgets registers its comm targets (``jupyter.widget`` and ``jupyter.widget.control``).
      Without them a page's widget manager, refused the control comm, asks for every widget's
      state one message at a time (for 04's app, about 300 answers instead of one);
    - ipympl shows the pyplot figures a cell made once it has run (``post_execute``);
    - pyplot joins the shell's display hook, as a started kernel's does at its first figure.
    """
    import ipywidgets
    from IPython import get_ipython

    shell = get_ipython()
    if shell is None:
        return
    ipywidgets.register_comm_target()
    if "ipympl.backend_nbagg" in sys.modules:
        from ipympl.backend_nbagg import flush_figures

        if flush_figures not in shell.events.callbacks["post_execute"]:
            shell.events.register("post_execute", flush_figures)
    if "matplotlib.pyplot" in sys.modules:
        from matplotlib import pyplot

        pyplot.install_repl_displayhook()


def _kernel(request: dict[str, Any], fds: tuple[int, int]) -> None:
    """In the forked child: become the kernel the request asks for; never returns."""
    code = 1
    try:
        for fd in fds:
            os.close(fd)
        os.setpgid(0, 0)  # its own process group, which Jupyter signals (the zygote too)
        _show_command(request["argv"])
        signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        env = request["env"]
        os.environ.clear()
        os.environ.update(env)
        os.chdir(request["cwd"])
        backend = env.get("MPLBACKEND") or INLINE  # as a new kernel's matplotlib would read
        if backend != _imported_backend:
            import matplotlib

            matplotlib.rcParams["backend"] = backend
        import random

        random.seed()  # (the heap stays frozen: collecting it would write to every page)
        from ipykernel import kernelapp

        # Its parent is the zygote: watched as a started kernel watches the server (it ends
        # when its parent does; ipykernel read $JPY_PARENT_PID when the zygote imported it).
        arguments = [*request["argv"][3:], f"--IPKernelApp.parent_handle={os.getppid()}"]
        sys.argv = [request["argv"][0], *arguments]
        app = kernelapp.IPKernelApp.instance()  # as kernelapp.launch_new_instance, with a
        app.initialize(arguments)               # step between: the shell exists, not yet run
        _join_the_shell()
        app.start()
        code = 0
    except SystemExit as exit_:
        code = exit_.code if isinstance(exit_.code, int) else 1
    except BaseException:  # noqa: BLE001 -- whatever it was, said on stderr, then gone
        import traceback

        traceback.print_exc()
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)


def main(argv: list[str]) -> int:
    """The zygote: ``zygote.py REQUEST_FD ANSWER_FD ROOM``."""
    requests, answers = int(argv[0]), int(argv[1])
    _die_with_parent()
    _preload()
    signal.signal(signal.SIGCHLD, _reap)
    with os.fdopen(requests, "rb", buffering=0) as incoming:
        buffer = b""
        while True:
            try:
                chunk = incoming.read(65536)
            except InterruptedError:
                continue
            if not chunk:  # the server is gone
                return 0
            buffer += chunk
            while b"\n" in buffer:
                line, buffer = buffer.split(b"\n", 1)
                request = json.loads(line)
                pid = os.fork()
                if pid == 0:
                    _kernel(request, (requests, answers))
                try:
                    os.setpgid(pid, pid)
                except OSError:
                    pass  # the child did it first, or has already exec..., gone: it says so itself
                answer = {"id": request["id"], "pid": pid}
                os.write(answers, (json.dumps(answer) + "\n").encode())


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
