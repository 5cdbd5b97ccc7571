"""Rows 6: what a seat costs in memory -- a kernel's PSS (proportional set size: its private
pages, and its share of the pages it shares with other processes), from ``/proc/<pid>/smaps_rollup``
(Linux).

- **A notebook's kernel** (JupyterLab's, SCALE 1): a fresh IPython kernel (jupyter_client,
  ``python3``, ipc sockets in a short temporary folder), its PSS when started, after the
  notebook's set-up cell (its first code cell) and after its explorer's cell (the one shown in
  the app), answers shown as in JupyterLab, each once the kernel rested (:data:`RESTED_S`: a
  live figure at rest gives back its copy of the last frame). Targets (issue #31): 60 MB.
- **The floor**: a fresh kernel after importing the libraries a live figure needs
  (:data:`LIBRARIES`: numpy, matplotlib's figure and Agg, ipywidgets, ipympl), before any of
  planar3r: what no notebook of the collection can go below with these libraries.
- **The libraries without a kernel**: a new Python process (this interpreter, ``-c``) that
  imported :data:`LIBRARIES` and nothing else, no kernel, no IPython shell, no sockets
  (:func:`plain_python`): what any process that draws the collection's figures costs on this
  Python, compared with the notebook kernel's target.
- **A Voila app's kernel**: ``make present NB=..`` (its defaults: SCALE 1.5, a pool of 10), once
  the pool's kernels ran the notebook (``present: ready``) and are idle (no CPU used for
  :data:`RESTED_S`: :func:`settle`), before a page took one: the mean PSS
  of its kernels plus a kernel's share of the zygote they are forked from (its PSS over the
  pool's size: what one more app costs the machine). Target: 70 MB.

PSS depends on what else runs (a page shared by ten kernels counts a tenth in each): the rows are
this machine's, with the load average in the header. Memory is not a time: the budgets are judged
on the MB as measured, not on a multiple of the baseline.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat

from planar3r.ui.canvas import RELEASE_AFTER_S
from planar3r.ui.collection import NOTEBOOKS

from .timing import Budget, Row

ROOT = Path(__file__).resolve().parents[1]

#: Issue #31's targets, MB of PSS.
NOTEBOOK_TARGET_MB, APP_TARGET_MB = 60.0, 70.0

#: How long a kernel is left idle (no CPU used) before its memory is measured, s: longer than a
#: live figure waits before it gives back its copy of the last frame
#: (:data:`planar3r.ui.canvas.RELEASE_AFTER_S`), so that every row is a kernel at rest.
RESTED_S = RELEASE_AFTER_S + 1.0


def pss_mb(pid: int, field: str = "Pss") -> float:
    """The PSS of process ``pid``, MB (``/proc/<pid>/smaps_rollup``); ``field="Pss_Anon"``: the
    part of it in anonymous pages (the process's own heap and stacks, and its copies of the
    pages of files it maps and changed, such as a library's relocated data), which no other
    process shares unless forked from it."""
    for line in Path(f"/proc/{pid}/smaps_rollup").read_text().splitlines():
        if line.startswith(f"{field}:"):
            return int(line.split()[1]) / 1024
    raise OSError(f"no {field} in /proc/{pid}/smaps_rollup")


def pss_and_own_mb(pid: int) -> tuple[float, float]:
    """Process ``pid``'s PSS and the anonymous part of it (:func:`pss_mb`), MB."""
    return pss_mb(pid), pss_mb(pid, "Pss_Anon")


def _kernel_env() -> dict[str, str]:
    """This process's environment as a kernel of JupyterLab's gets it: without the benchmark's
    and the tests' own settings (the display scale, the Agg backend, the test marker)."""
    return {k: v for k, v in os.environ.items()
            if k not in ("MPLBACKEND", "PLANAR3R_SCALE", "PLANAR3R_UNDER_TEST")}


def _cells(entry) -> tuple[str, str]:
    """A notebook's set-up cell and the app's cell that makes its explorer."""
    nb = nbformat.read(ROOT / "notebooks" / entry.filename, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code" and c.source.strip()]
    name = entry.explorer.split(":")[1]
    explorer = next(c.source for c in code if f"{name}(" in c.source
                    and "hide-in-app" not in c.metadata.get("tags", []))
    return code[0].source, explorer


#: What any notebook with a live figure imports before a line of planar3r runs: the floor under
#: a notebook's kernel (the libraries' code and data, as a kernel started anew loads them).
LIBRARIES = ("import numpy, matplotlib.figure, matplotlib.backends.backend_agg, ipywidgets, "
             "ipympl.backend_nbagg")


#: Prints the PSS of the process that runs it and the anonymous part of it, kB
#: (Linux's ``/proc/self/smaps_rollup``).
_PRINT_PSS = ("from pathlib import Path; print(*(line.split()[1] for line in "
              "Path('/proc/self/smaps_rollup').read_text().splitlines() "
              "if line.split(':')[0] in ('Pss', 'Pss_Anon')))")


def plain_python(source: str) -> tuple[float, float]:
    """The PSS (MB) of a new Python process, this interpreter's, once it ran ``source``, and the
    part of it in anonymous pages (:func:`pss_mb`): no kernel, nothing else imported
    (``python -c``; the environment a kernel gets).

    >>> bare, numpy = plain_python("pass"), plain_python("import numpy")
    >>> 5 < bare[0] < numpy[0] and 0 < numpy[1] < numpy[0]
    True
    """
    result = subprocess.run([sys.executable, "-c", f"{source}\n{_PRINT_PSS}"], env=_kernel_env(),
                            capture_output=True, text=True, check=True, timeout=300)
    pss, anonymous = (int(kb) / 1024 for kb in result.stdout.split()[-2:])
    return pss, anonymous


def notebook_kernel(entry, folder: Path,
                    cells: tuple[str, ...] | None = None) -> list[tuple[float, float]]:
    """PSS (MB) of a fresh kernel and the anonymous part of it (:func:`pss_mb`): started, after
    the set-up cell, after the explorer's (or after each of ``cells``)."""
    from jupyter_client import KernelManager

    env = _kernel_env()
    name = f"kernel-{entry.number}{'-cells' if cells else ''}.json"
    manager = KernelManager(kernel_name="python3", transport="ipc",
                            connection_file=str(folder / name))
    manager.start_kernel(env=env, cwd=str(ROOT / "notebooks"))
    client = manager.client()
    try:
        client.start_channels()
        client.wait_for_ready(timeout=300)
        pid = manager.provisioner.pid
        sizes = [pss_and_own_mb(pid)]
        for source in cells or _cells(entry):
            reply = client.execute_interactive(source, timeout=600, output_hook=lambda m: None)
            if reply["content"]["status"] != "ok":
                raise RuntimeError(f"notebook {entry.number}: a cell failed: {reply['content']}")
            settle([pid], still_s=RESTED_S)
            sizes.append(pss_and_own_mb(pid))
        return sizes
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)


def app_kernel(entry, base: Path) -> tuple[float, float, float, int, float]:
    """``make present NB=..``'s pool once it ran the notebook: a kernel's PSS (MB) with its
    share of the zygote's, the kernels' mean PSS alone, the zygote's, how many kernels, and the
    time to ``present: ready`` (s)."""
    sys.path.insert(0, str(ROOT / "tests"))
    from support import browser as bs
    from support import present as ps

    env = ps.present_env(bs.isolated_env(base / f"jupyter-{entry.number}"))
    started = time.monotonic()
    server = ps.start_present(entry.number, env, base, port=bs.free_port())
    try:
        server.wait_ready(timeout=600)
        ready = time.monotonic() - started
        pids = [int(p.name) for p in Path("/proc").glob("[0-9]*")
                if _mentions(p, server.kernel_marker) and _is_kernel(p)]
        if not pids:
            raise RuntimeError(f"no kernel found for make present NB={entry.number}")
        settle(pids, still_s=RESTED_S)
        kernels = [pss_mb(pid) for pid in pids]
        parents = {_parent(pid) for pid in pids}
        zygotes = [pid for pid in parents if _mentions(Path(f"/proc/{pid}"), "zygote.py")]
        zygote = sum(pss_mb(pid) for pid in zygotes)
        mean = sum(kernels) / len(kernels)
        return mean + zygote / len(kernels), mean, zygote, len(kernels), ready
    finally:
        server.stop()


def cpu_ticks(pid: int) -> int:
    """The CPU time process ``pid`` has used so far (user and system), in clock ticks."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])


def settle(pids: list[int], still_s: float = 2.0, timeout: float = 120.0) -> None:
    """Wait until the processes ``pids`` used no CPU for ``still_s`` seconds (or ``timeout``
    passed). ``present: ready`` is printed once the pool's kernels ran the notebook, while they
    may still be finishing its last messages (and copying the zygote's pages as they run):
    their memory is measured once they are idle."""
    deadline = time.monotonic() + timeout
    last, since = None, time.monotonic()
    while time.monotonic() < deadline:
        ticks = sum(cpu_ticks(pid) for pid in pids)
        if ticks != last:
            last, since = ticks, time.monotonic()
        elif time.monotonic() - since >= still_s:
            return
        time.sleep(0.1)


def _parent(pid: int) -> int:
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])


def _mentions(proc: Path, marker: str) -> bool:
    try:
        return marker in (proc / "cmdline").read_bytes().decode(errors="replace")
    except OSError:
        return False


def _is_kernel(proc: Path) -> bool:
    try:
        return b"ipykernel" in (proc / "cmdline").read_bytes()
    except OSError:
        return False


def rows(quick: bool = False) -> list[Row]:
    """Per notebook: the notebook kernel's PSS after its set-up and its explorer, and the app's
    kernel's (``--quick``: notebook 01 only)."""
    if not Path("/proc/self/smaps_rollup").exists():
        return [Row("memory per seat", [], "MB", note="not measured: needs Linux's /proc")]
    out = []
    entries = NOTEBOOKS[:1] if quick else NOTEBOOKS
    with tempfile.TemporaryDirectory(prefix="p3r-mem-", dir="/tmp") as folder:
        base = Path(folder)
        started, floor = notebook_kernel(entries[0], base, (LIBRARIES,))
        verdict = "above" if floor[1] > NOTEBOOK_TARGET_MB else "within"
        out.append(Row("memory: a kernel after importing the libraries alone", [floor[0]], "MB",
                       note=f"PSS; the floor under every notebook's kernel: `{LIBRARIES}` "
                            f"in a kernel started anew ({started[0]:.0f} MB before); "
                            f"{floor[1]:.0f} MB of it the kernel's own pages (anonymous: "
                            "shared only with a process forked from it), alone "
                            f"{verdict} a notebook kernel's target of "
                            f"{NOTEBOOK_TARGET_MB:.0f} MB however many kernels share the "
                            "files' pages"))
        bare, alone = plain_python("pass"), plain_python(LIBRARIES)
        out.append(Row("memory: the libraries alone in Python, no kernel", [alone[0]], "MB",
                       note=f"PSS of `python -c` running the same imports and nothing else "
                            f"(the interpreter alone {bare[0]:.0f} MB); {alone[1]:.0f} MB of it "
                            "the process's own pages (anonymous)"))
        for entry in entries:
            label = f"{entry.number} `{entry.explorer.split(':')[1]}`"
            started, setup, explorer = notebook_kernel(entry, base)
            out.append(Row(f"memory, {label}: a notebook's kernel after its set-up", [setup[0]],
                           "MB", note=f"PSS; the kernel alone {started[0]:.0f} MB; "
                                      f"{setup[1]:.0f} MB of it its own pages (anonymous)"))
            out.append(Row(f"memory, {label}: a notebook's kernel after its explorer",
                           [explorer[0]], "MB", Budget(NOTEBOOK_TARGET_MB),
                           note="PSS, SCALE 1, answers shown (JupyterLab)"))
            pss, mean, zygote, n, ready = app_kernel(entry, base)
            out.append(Row(f"memory, {label}: a Voila app's kernel (`make present`)", [pss],
                           "MB", Budget(APP_TARGET_MB),
                           note=f"PSS of a pool kernel once it ran the notebook, {mean:.0f} MB "
                                f"(the mean of {n}), plus its share of the zygote's "
                                f"{zygote:.0f} MB (SCALE 1.5; ready after {ready:.1f} s)"))
            print(f"memory: {entry.number} measured", file=sys.stderr)
    return out
