"""``tools/present.py``, what ``make present`` runs, before any server starts: its tokens, the
addresses it prints, and the settings it refuses (each with a message saying what is allowed).
The servers themselves are driven in ``tests/browser/test_present_room.py``."""

from __future__ import annotations

import doctest
import importlib.util
import ipaddress
import os
import shutil
import socket
import subprocess
import urllib.parse
from pathlib import Path

import pytest
from support import pace

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def present():
    spec = importlib.util.spec_from_file_location("present_tool", ROOT / "tools" / "present.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_present_tool_docstring_examples_hold(present):
    failures, tried = doctest.testmod(present)
    assert tried > 0 and failures == 0


@pytest.mark.parametrize("name", ["addresses", "compression", "launch", "supervise"])
def test_presenter_modules_docstring_examples_hold(present, name):
    import importlib

    module = importlib.import_module(f"presenter.{name}")  # tools/ is on sys.path: present.py
    failures, tried = doctest.testmod(module)
    assert tried > 0 and failures == 0


def test_made_tokens_are_typeable_and_different_every_time(present):
    tokens = {present.make_token() for _ in range(200)}
    assert len(tokens) == 200
    for token in tokens:
        assert len(token.replace("-", "")) == 12
        assert not set(token) & set("01ilo"), f"{token} has characters easily misread"


def local_ipv4_addresses() -> set[str] | None:
    """This machine's own IPv4 addresses but loopback, from the kernel's routing table
    (``/proc/net/fib_trie``, Linux), or None where it cannot be read."""
    try:
        lines = Path("/proc/net/fib_trie").read_text().splitlines()
    except OSError:
        return None
    found, last = set(), None
    for line in lines:
        if "|-- " in line:
            last = line.split("|-- ")[1].strip()
        elif "/32 host LOCAL" in line and last and not last.startswith("127."):
            found.add(last)
    return found


def test_room_addresses_printed_for_every_interface_are_all_of_this_machines_own(present):
    urls = present.app_urls("0.0.0.0", 8866, "abcd-efgh-jkmn")
    assert urls[-1] == ("http://127.0.0.1:8866/?token=abcd-efgh-jkmn", "this machine")
    room = {urllib.parse.urlparse(url).hostname for url, who in urls if who == "the room"}
    for host in room:
        assert not ipaddress.ip_address(host).is_loopback
        with socket.socket() as sock:
            sock.bind((host, 0))  # only an address of this machine can be bound
    local = local_ipv4_addresses()
    if local is not None:
        assert room <= local and bool(room) == bool(local), f"printed {room}, has {local}"


def test_a_token_in_voila_args_is_kept_and_passed_once(present):
    token, rest = present.token_option(["--theme=dark", "--token", "given-1", "--strip_sources"])
    assert token == "given-1" and rest == ["--theme=dark", "--strip_sources"]
    argv = present.voila_argv("01_workspaces.ipynb", "0.0.0.0", 9000, token, 3, 60, rest)
    assert [a for a in argv if "token" in a] == ["--token=given-1"]
    assert argv[-2:] == rest, "VOILA_ARGS come last, so that they override"


def make_present(*make_vars: str, timeout: float = 60.0) -> subprocess.CompletedProcess:
    if shutil.which("make") is None or not (ROOT / ".venv" / "bin" / "python").exists():
        pytest.skip("needs make and the project's .venv (make venv)")
    env = {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}
    return subprocess.run(["make", "-s", "-o", ".venv/bin/.installed", "present", *make_vars],
                          cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=pace.seconds(timeout))


@pytest.mark.parametrize("setting, message", [
    ("SCALE=9", "PLANAR3R_SCALE (SCALE) must be a number from 0.5 to 4, got '9'"),
    ("SCALE=big", "PLANAR3R_SCALE (SCALE) must be a number from 0.5 to 4, got 'big'"),
    ("POOL=-2", "--pool (POOL) must be 0 or more kernels, got -2"),
    ("NB=99", "no notebook notebooks/99_*.ipynb (NB=01..04)"),
])
def test_make_present_refuses_a_bad_setting_saying_what_is_allowed(setting, message):
    result = make_present(setting)
    assert result.returncode != 0
    assert message in result.stdout + result.stderr


def test_make_present_beyond_loopback_refuses_to_turn_xsrf_checks_off():
    result = make_present("IP=0.0.0.0",
                          "VOILA_ARGS=--Voila.tornado_settings=disable_check_xsrf=True")
    assert result.returncode != 0
    assert "XSRF checks stay on when the server listens beyond loopback (--ip 0.0.0.0)" \
        in result.stderr


def test_make_present_refuses_a_port_in_use_instead_of_moving_to_another():
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        result = make_present(f"PORT={port}")
    assert result.returncode != 0
    assert f"cannot listen on 127.0.0.1:{port}" in result.stderr
    assert f"PORT={port + 1}" in result.stderr


def test_a_pool_kernel_still_being_set_up_counts_as_running_its_notebook(present):
    """Found by the benchmark: a kernel that the pool had just created has no ``last_activity``
    yet, and reading it raises a TraitError (not an AttributeError). Raised while the pool
    counted its busy kernels, it failed the pool's next kernel, and the page handed that
    kernel got a 500 instead of the app (one page in twenty or so)."""
    from jupyter_server.services.kernels.kernelmanager import ServerKernelManager
    from traitlets import TraitError

    fresh = ServerKernelManager()
    with pytest.raises(TraitError):
        fresh.last_activity  # noqa: B018 -- the trait as a kernel being set up has it
    manager = present.room_kernel_manager()()
    manager._kernels["being-set-up"] = fresh  # jupyter_client's (tests/test_library_internals.py)
    assert manager._running_its_notebook("being-set-up")
    manager._ever_connected.add("being-set-up")  # a page's kernel is never waited for
    assert not manager._running_its_notebook("being-set-up")
    assert manager._runs_under_way() == 0  # connected: not waited for

    class Broken:
        @property
        def last_activity(self):
            raise RuntimeError("a kernel manager that changed")

    manager._kernels["broken"] = Broken()
    assert manager._runs_under_way() == 0, "looking failed: the pool's kernel starts anyway"
