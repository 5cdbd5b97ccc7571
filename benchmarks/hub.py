"""Rows 6: a course on one hub on this machine (``--only hub``): how long a student waits for a
server when a whole class logs in at once, and the memory a student's seat takes.

The hub is the hub tests' (``tests/support/hub.py``): this repository's recipe
(``deploy/jupyterhub_config.py`` and ``deploy/jupyter_server_config.json``) with the
local-process spawner, configurable-http-proxy from npm (``npm ci --prefix tests/hub/proxy``),
everything on 127.0.0.1, stopped at the end.

- **Time to a ready server**, for 10, 20 and 40 students asking at once (one request per student
  from a thread of its own, as a login storm's browsers do): from a student's request to the
  hub's model saying ready and the server answering through the proxy. The 40 students' servers
  are started with nothing else running; then stopped before the next size.
- **Memory per seat**, as PSS (proportional set size: shared pages divided among the processes
  sharing them, so that seats add up), read from ``/proc/PID/smaps_rollup``: the single-user
  server (JupyterLab's server with Voila's extension), a notebook's kernel after the planar3r
  code (every code cell of notebook 04 run, as a student running it in JupyterLab does), and a
  Voila app's kernel (notebook 04 rendered under ``/user/NAME/voila/render/``, cells tagged
  ``hide-in-app`` left out). A seat is the three together, measured once they rested
  (:data:`benchmarks.memory.RESTED_S`), on several students while ten servers run.
- **The hub and the proxy**: their PSS with the most students' servers running.

The sizing table in the README is worked out from these rows.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

from .memory import RESTED_S, settle
from .timing import Row

ROOT = Path(__file__).resolve().parents[1]
#: How many students ask for their servers at once, row by row.
CLASS_SIZES = (10, 20, 40)
#: The notebook whose kernels are measured (the largest figure and the most widgets).
NOTEBOOK = "04_minimum_time_trajectory.ipynb"
#: The sizing rows: machines of these sizes (GiB), of which this much is the system's (MiB).
MACHINES_GIB = (8, 16, 32, 64)
SYSTEM_MIB = 1024
#: Notebooks in the collection: the memory limit leaves room for every one open at once, and
#: a quarter more (a kernel grows with what its student runs: only 04's is measured).
COLLECTION = 4
HEADROOM = 1.25


def _support():
    """The hub harness (``tests/support/hub.py``), or the reason it cannot run."""
    sys.path.insert(0, str(ROOT / "tests"))
    from support import hub

    if not hub.PROXY.exists():
        return None, hub.HOW_TO_GET_PROXY
    return hub, ""


def pss_mb(pid: int) -> float:
    """A process's proportional set size in MiB (2^20 bytes: JupyterHub's and KubeSpawner's
    ``1G`` is 2^30 bytes), from ``/proc/PID/smaps_rollup``."""
    text = Path(f"/proc/{pid}/smaps_rollup").read_text()
    return int(re.search(r"^Pss:\s+(\d+) kB", text, re.MULTILINE).group(1)) / 1024


def _parent(pid: int) -> int:
    stat = Path(f"/proc/{pid}/stat").read_text()
    return int(stat.rsplit(")", 1)[1].split()[1])


def _environ(pid: int) -> dict[str, str]:
    raw = Path(f"/proc/{pid}/environ").read_bytes()
    pairs = (item.split(b"=", 1) for item in raw.split(b"\0") if b"=" in item)
    return {k.decode(): v.decode(errors="replace") for k, v in pairs}


def processes(hub) -> dict[str, list[int]]:
    """The hub's processes by kind: ``hub``, ``proxy``, ``culler``, ``server``, ``kernel``."""
    kinds: dict[str, list[int]] = {k: [] for k in ("hub", "proxy", "culler", "server", "kernel")}
    for pid, command in hub.server_pids().items():
        if "configurable-http-proxy" in command:
            kinds["proxy"].append(pid)
        elif "jupyterhub_idle_culler" in command:
            kinds["culler"].append(pid)
        elif "jupyterhub-singleuser" in command:
            kinds["server"].append(pid)
        elif "ipykernel" in command:
            kinds["kernel"].append(pid)
        elif "-m jupyterhub" in command:
            kinds["hub"].append(pid)
    return kinds


def server_pid(hub, name: str) -> int:
    for pid in processes(hub)["server"]:
        if _environ(pid).get("JUPYTERHUB_USER") == name:
            return pid
    raise LookupError(f"no server process of {name}")


def kernels_of(hub, server: int) -> dict[str, int]:
    """The kernels a server started: kernel id -> pid (from the connection file's name)."""
    found = {}
    for pid in processes(hub)["kernel"]:
        if _parent(pid) == server:
            command = Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace")
            match = re.search(r"kernel-([0-9a-f-]{36})\.json", command)
            if match:
                found[match.group(1)] = pid
    return found


def run_notebook_in_kernel(hub, name: str, notebook: Path, timeout: float) -> str:
    """Start a kernel in ``name``'s server (its kernels API) and run every code cell of
    ``notebook`` in it over the kernel's own sockets; the kernel's id (left running)."""
    import nbformat
    from support.hub import request

    answer = request("POST", hub.server_url(name, "api/kernels"), hub.instructor_token,
                     {"name": "python3"})
    kernel = answer.json()["id"]
    client = hub.kernel_client(name, kernel, timeout)
    try:
        folder = hub.home(name) / "planar3r" / "notebooks"
        client.execute_interactive(f"import os; os.chdir({str(folder)!r})", timeout=timeout)
        for cell in nbformat.read(notebook, as_version=4).cells:
            if cell.cell_type == "code":
                reply = client.execute_interactive(cell.source, timeout=timeout,
                                                   output_hook=lambda message: None)
                if reply["content"]["status"] != "ok":
                    raise RuntimeError(f"{notebook.name}: a cell failed in {name}'s kernel: "
                                       f"{reply['content'].get('ename')}")
    finally:
        client.stop_channels()
    return kernel


def _storm_rows(hub, sizes) -> tuple[list[Row], dict[str, float]]:
    rows, most = [], {}
    for size in sizes:
        names = hub.students[:size]
        took = hub.start_servers(names)
        samples = [took[name] for name in names]
        rows.append(Row(f"hub, {size} students at once: time to a ready server", samples, "s",
                        note="from a student's request to the server ready and answering "
                             "through the proxy; all asked for at once, nothing else running; "
                             f"the last of {size} after {max(samples):.0f} s"))
        if size == max(sizes):
            kinds = processes(hub)
            most = {"hub": sum(pss_mb(p) for p in kinds["hub"]),
                    "proxy": sum(pss_mb(p) for p in kinds["proxy"]),
                    "servers": len(kinds["server"])}
        hub.stop_servers(names)
        print(f"hub benchmark: {size} at once, the last ready after {max(samples):.0f} s",
              file=sys.stderr, flush=True)
    return rows, most


def _seat_rows(hub, seats: int) -> list[Row]:
    from support import pace
    from support.hub import request

    running = hub.students[:10]
    hub.start_servers(running)
    measured = running[:seats]
    servers, notebook_kernels, app_kernels = [], [], []
    for name in measured:
        hub.pull_course(name)
    for name in measured:
        server = server_pid(hub, name)
        kernel = run_notebook_in_kernel(hub, name, ROOT / "notebooks" / NOTEBOOK,
                                        timeout=pace.seconds(300))
        before = set(kernels_of(hub, server))
        page = request("GET", hub.server_url(name, f"voila/render/planar3r/notebooks/{NOTEBOOK}"),
                       hub.instructor_token, timeout=pace.seconds(300))
        if page.status != 200:
            raise RuntimeError(f"the Voila app of {NOTEBOOK}: HTTP {page.status}")
        app = [pid for kid, pid in kernels_of(hub, server).items() if kid not in before]
        if not app:
            raise RuntimeError("the Voila app's kernel is gone before it could be measured")
        settle([server, kernels_of(hub, server)[kernel], app[0]], still_s=RESTED_S)  # at rest
        servers.append(pss_mb(server))
        notebook_kernels.append(pss_mb(kernels_of(hub, server)[kernel]))
        app_kernels.append(pss_mb(app[0]))
    seat = [s + k + a for s, k, a in zip(servers, notebook_kernels, app_kernels, strict=True)]
    hub.stop_servers(running)
    where = f"PSS; {len(measured)} students' seats while {len(running)} servers run"
    return [
        Row("hub: memory, a single-user server", servers, "MiB",
            note=f"{where}; JupyterLab's server with Voila's extension, no kernel counted"),
        Row(f"hub: memory, a notebook's kernel after the planar3r code ({NOTEBOOK[:2]})",
            notebook_kernels, "MiB", note=f"{where}; every code cell of {NOTEBOOK} run"),
        Row(f"hub: memory, a Voila app's kernel ({NOTEBOOK[:2]})", app_kernels, "MiB",
            note=f"{where}; rendered under /user/NAME/voila/render/, hide-in-app cells left out"),
        Row("hub: memory, a seat (server + notebook kernel + app kernel)", seat, "MiB",
            note=f"{where}; what one student takes with a notebook and an app open"),
    ]


def _round_up(value: float, step: int) -> int:
    return int(-(-value // step) * step)


def sizing_rows(seat: Row, server: Row, kernel: Row, app: Row, hub_mib: float,
                proxy_mib: float) -> list[Row]:
    """The README's sizing table, from the memory rows: zero-to-jupyterhub's guarantee and
    limit per student, and how many students one machine holds."""
    guarantee = _round_up(seat.worst, 64)
    limit = _round_up(HEADROOM * (server.worst + COLLECTION * kernel.worst + app.worst), 256)
    rows = [
        Row("hub sizing: memory guarantee per student (z2jh singleuser.memory.guarantee)",
            [guarantee], "MiB", note="a seat (the largest measured), rounded up to 64 MiB"),
        Row("hub sizing: memory limit per student (z2jh singleuser.memory.limit)", [limit],
            "MiB", note=f"a server, {COLLECTION} notebook kernels (every notebook of the "
                        f"collection open, each as {NOTEBOOK[:2]}'s) and an app's kernel, "
                        f"{HEADROOM:g} times that (what a student runs varies), rounded up to "
                        "256 MiB"),
    ]
    for gib in MACHINES_GIB:
        free = gib * 1024 - SYSTEM_MIB - hub_mib - proxy_mib
        students = int(free // seat.median)
        rows.append(Row(f"hub sizing: students on one machine of {gib} GiB", [students],
                        "students", note=f"{students}: ({gib} GiB − {SYSTEM_MIB} MiB for the "
                        "system − the "
                        "hub − the proxy) / a seat (median); every student with a notebook and "
                        "an app open at once"))
    return rows


def rows(quick: bool = False) -> list[Row]:
    """The login storms for :data:`CLASS_SIZES` (10 only when ``quick``), the seats' memory,
    the hub's and the proxy's."""
    support, missing = _support()
    sizes = CLASS_SIZES[:1] if quick else CLASS_SIZES
    if missing:
        return [Row("hub: time to a ready server", [], "s", note=f"not measured: {missing}")]
    hub = support.Hub.start(students=max(sizes), prefix="p3b-")
    try:
        seats = _seat_rows(hub, seats=2 if quick else 3)
        print("hub benchmark: seats measured", file=sys.stderr, flush=True)
        out, most = _storm_rows(hub, sizes)
        out += seats
        out += [Row("hub: memory, the hub (JupyterHub)", [most["hub"]], "MiB",
                    note=f"PSS with {most['servers']} servers running"),
                Row("hub: memory, the proxy (configurable-http-proxy)", [most["proxy"]], "MiB",
                    note=f"PSS with {most['servers']} servers running")]
        server, kernel, app, seat = seats
        out += sizing_rows(seat, server, kernel, app, most["hub"], most["proxy"])
    finally:
        left = hub.stop()
        if left:
            print(f"hub benchmark: stopped by pid what the hub left: {json.dumps(left)}",
                  file=sys.stderr)
    return out
