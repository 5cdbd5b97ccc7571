"""The room's kernels forked from its zygote (``tools/presenter/zygote.py``, ``forking.py``):
real kernels, started by the kernel manager ``make present`` uses, checked from outside --
their process (``/proc``), their parent, what they run -- against what a kernel started anew
does: the environment and folder it is given, interrupts, restarts, shut-downs that leave no
process, seeds of their own, and a zygote that ends with its server."""

from __future__ import annotations

import asyncio
import concurrent.futures
import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from support import pace

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

pytest.importorskip("jupyter_server")

from presenter import forking, zygote  # noqa: E402

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="pidfds and /proc: Linux")


@pytest.fixture(scope="module", autouse=True)
def _one_zygote():
    """The tests' kernels share the zygote of this process, which the module stops."""
    yield
    zygote.Zygote.instance().stop()
    assert zygote.Zygote.instance().process is None


def run(coroutine):
    """``coroutine`` run to its end in a thread of its own (this test process may be running an
    event loop already: a browser test's before it, in the same worker)."""
    with concurrent.futures.ThreadPoolExecutor(1) as thread:
        return thread.submit(asyncio.run, coroutine).result()


async def started(tmp_path, **env: str):
    manager = forking.ForkingKernelManager(kernel_name="python3")
    await manager.start_kernel(cwd=str(tmp_path), env={**os.environ, **env})
    client = manager.client()
    client.start_channels()
    await client.wait_for_ready(timeout=pace.seconds(60))
    return manager, client


async def output_of(client, code: str) -> str:
    lines: list[str] = []

    def keep(message):
        if message["msg_type"] == "stream":
            lines.append(message["content"]["text"])

    reply = await client.execute_interactive(code, timeout=pace.seconds(60), output_hook=keep)
    assert reply["content"]["status"] == "ok", reply["content"]
    return "".join(lines).strip()


def gone(pid: int, deadline: float, zombie_too: bool = False) -> bool:
    """Whether ``pid`` has left the process table (exited and reaped) by ``deadline``; with
    ``zombie_too``, exited is enough (an orphan's reaping is up to the machine's init)."""
    while Path(f"/proc/{pid}").exists():
        if zombie_too and _state(pid) in ("Z", "X", ""):
            return True
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    return True


def _state(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError, IndexError):
        return ""


def command_line(pid: int) -> list[str]:
    return [part.decode() for part in Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
            if part]


def parent_of(pid: int) -> int:
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])


def test_a_forked_kernel_runs_with_its_environment_and_folder_and_is_listed_as_a_kernel(
        tmp_path):
    async def check():
        manager, client = await started(tmp_path, PLANAR3R_PROBE="from the server")
        try:
            pid = manager.provisioner.pid
            probe = await output_of(client, textwrap.dedent("""
                import os, sys
                print(os.environ["PLANAR3R_PROBE"]); print(os.getcwd())
                print("matplotlib" in sys.modules, "planar3r.ui.cells" in sys.modules)
                print(os.getpid(), os.getpgid(0))
            """))
            return pid, probe.splitlines(), command_line(pid), parent_of(pid)
        finally:
            client.stop_channels()
            await manager.shutdown_kernel(now=True)

    pid, probe, command, parent = run(check())
    assert probe[0] == "from the server" and probe[1] == str(tmp_path)
    # forked: what the zygote imported is there before the kernel imports anything
    assert probe[2] == "True True"
    assert probe[3] == f"{pid} {pid}"  # its own process group, which an interrupt goes to
    # listed as the kernel it is, with its connection file (ps, the clean-up)
    assert command[1:3] == ["-m", "ipykernel_launcher"] and command[3] == "-f"
    assert command[4].endswith(".json")
    zygote_pid = zygote.Zygote.instance().process.pid
    assert parent == zygote_pid != os.getpid()


def test_a_forked_kernel_is_interrupted_restarted_and_shut_down_leaving_nothing(tmp_path):
    async def check():
        manager, client = await started(tmp_path)
        first = manager.provisioner.pid
        try:
            client.execute("import time; time.sleep(600)")
            await asyncio.sleep(0.5)
            await manager.interrupt_kernel()
            deadline = time.monotonic() + pace.seconds(30)
            while True:  # the sleep's reply: interrupted
                reply = await client.get_shell_msg(timeout=max(0.1, deadline - time.monotonic()))
                if reply["msg_type"] == "execute_reply":
                    break
            interrupted = reply["content"].get("ename")
            await manager.restart_kernel(now=True)
            await client.wait_for_ready(timeout=pace.seconds(60))
            second = manager.provisioner.pid
            alive = await output_of(client, "print(6 * 7)")
        finally:
            client.stop_channels()
            await manager.shutdown_kernel(now=True)
        return first, second, interrupted, alive, await manager.is_alive()

    first, second, interrupted, alive, still_alive = run(check())
    assert interrupted == "KeyboardInterrupt"
    assert second != first and alive == "42" and not still_alive
    deadline = time.monotonic() + pace.seconds(30)
    assert gone(first, deadline) and gone(second, deadline)  # exited and reaped: no zombie


def test_two_forked_kernels_draw_different_random_numbers(tmp_path):
    async def draw():
        values = []
        for _ in range(2):
            manager, client = await started(tmp_path)
            try:
                values.append(await output_of(client, "import random; print(random.random())"))
            finally:
                client.stop_channels()
                await manager.shutdown_kernel(now=True)
        return values

    first, second = run(draw())
    assert first != second


def test_only_this_pythons_ipython_kernel_is_forked():
    python = sys.executable
    assert zygote.forkable([python, "-m", "ipykernel_launcher", "-f", "k.json"])
    assert not zygote.forkable([python, "-m", "other_kernel", "-f", "k.json"])
    assert not zygote.forkable(["/usr/bin/env", "-m", "ipykernel_launcher", "-f", "k.json"])
    assert not zygote.forkable([python])


def test_the_zygote_ends_with_the_server_that_started_it(tmp_path):
    # A server that starts its zygote, says its pid, and is then killed outright (no clean-up
    # of its own): the zygote must not outlive it.
    script = textwrap.dedent(f"""
        import sys, time
        sys.path.insert(0, {str(ROOT / "tools")!r})
        from presenter.zygote import Zygote
        z = Zygote.instance(); z.start()
        print(z.process.pid, flush=True)
        time.sleep(600)
    """)
    server = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    try:
        pid = int(server.stdout.readline())
        assert Path(f"/proc/{pid}").exists()
    finally:
        server.kill()
        server.wait()
    assert gone(pid, time.monotonic() + pace.seconds(30), zombie_too=True), \
        "the zygote outlived its server"


#: What a kernel's shell is hooked to once the notebooks' libraries are imported and a pyplot
#: figure made: its comm targets and the functions it calls around every cell.
HOOKS = textwrap.dedent("""
    import importlib, json
    for name in {preload!r}:
        importlib.import_module(name)
    import matplotlib.pyplot as plt
    plt.close(plt.figure())
    shell = get_ipython()
    name = lambda f: f"{{f.__module__}}.{{f.__qualname__}}"
    print(json.dumps({{"targets": sorted(shell.kernel.comm_manager.targets),
                      **{{event: sorted(map(name, callbacks))
                         for event, callbacks in shell.events.callbacks.items()}}}}))
""").format(preload=zygote.PRELOAD)


async def _widget_states(client) -> dict:
    """Ask a kernel, as a page's widget manager does first, for every widget's state at once:
    the ``jupyter.widget.control`` comm, ``request_states``; its answer's content data."""
    import uuid

    comm_id = uuid.uuid4().hex
    for msg_type, content in (
            ("comm_open", {"comm_id": comm_id, "target_name": "jupyter.widget.control",
                           "data": {}}),
            ("comm_msg", {"comm_id": comm_id, "data": {"method": "request_states"}})):
        message = client.session.msg(msg_type, content, metadata={"version": "1.0.0"})
        client.shell_channel.send(message)
    deadline = time.monotonic() + pace.seconds(30)
    while time.monotonic() < deadline:
        message = await client.get_iopub_msg(timeout=pace.seconds(30))
        if message["msg_type"] in ("comm_msg", "comm_close") \
                and message["content"].get("comm_id") == comm_id:
            return {"msg_type": message["msg_type"], **message["content"].get("data", {})}
    raise AssertionError("no answer on the widgets' control comm")


def test_a_forked_kernel_is_hooked_to_its_shell_as_a_kernel_started_anew(tmp_path):
    # ipywidgets, ipympl and pyplot hook into the shell when they are imported in a kernel; the
    # zygote imported them before there was one. The truth: a kernel started anew (Jupyter's
    # own provisioner), the same code run in both.
    from jupyter_client.manager import AsyncKernelManager

    async def hooks(manager) -> tuple[dict, dict]:
        await manager.start_kernel(cwd=str(tmp_path), env=dict(os.environ))
        client = manager.client()
        client.start_channels()
        try:
            await client.wait_for_ready(timeout=pace.seconds(60))
            import json

            seen = json.loads(await output_of(client, HOOKS))
            code = "import ipywidgets; slider = ipywidgets.IntSlider(value=7)"
            await output_of(client, code)
            return seen, await _widget_states(client)
        finally:
            client.stop_channels()
            await manager.shutdown_kernel(now=True)

    forked, forked_states = run(hooks(forking.ForkingKernelManager(kernel_name="python3")))
    started_anew, anew_states = run(hooks(AsyncKernelManager(kernel_name="python3")))
    assert "jupyter.widget.control" in started_anew["targets"]  # the truth is as expected
    assert forked == started_anew
    # the page's first question answered at once, every widget's state in one message
    for states in (forked_states, anew_states):
        assert states["msg_type"] == "comm_msg" and states["method"] == "update_states"
        values = [s["state"].get("value") for s in states["states"].values()
                  if s["model_name"] == "IntSliderModel"]
        assert values == [7]
