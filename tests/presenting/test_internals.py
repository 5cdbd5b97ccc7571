"""The presenter (``tools/presenter``) on Voila's and Jupyter Server's public interfaces, but for
one use of Voila's internals, isolated in ``presenter.voila_internals``: this test fails on a
version that changes what it relies on, so that it is revisited rather than silently wrong; and
checks that what the rest relies on is public configuration and API, still there."""

from __future__ import annotations

import ast
import inspect
import re
import sys
from importlib.metadata import version
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"
sys.path.insert(0, str(TOOLS))

pytest.importorskip("voila")

from presenter import voila_internals  # noqa: E402


def _version(text: str) -> tuple[int, ...]:
    return tuple(int(part) for part in text.split(".")[:3] if part.isdigit())


@pytest.mark.parametrize("package, tested", [("voila", voila_internals.VOILA_TESTED),
                                             ("jupyter_server",
                                              voila_internals.JUPYTER_SERVER_TESTED)])
def test_the_installed_version_is_one_the_presenter_was_written_for(package, tested):
    low, high = tested
    assert low <= _version(version(package)) < high, (
        f"{package} {version(package)}: tools/presenter was written for {low} <= version < "
        f"{high}; check presenter.voila_internals (and the public options of presenter.launch) "
        "against it, then widen the range (and the bound in pyproject.toml)")


@pytest.mark.parametrize("package, tested", [("voila", voila_internals.VOILA_TESTED),
                                             ("jupyter_server",
                                              voila_internals.JUPYTER_SERVER_TESTED)])
def test_pyproject_bounds_the_presenters_dependencies_as_tested(package, tested):
    low, high = (".".join(map(str, v)) for v in tested)
    present = re.search(r"^present = \[(.*)\]$", (ROOT / "pyproject.toml").read_text(), re.M)
    assert present and f'"{package}>={low},<{high}"' in present.group(1)


def test_voila_still_builds_its_application_from_init_settings_and_tornado_settings_too_late():
    """RoomVoila adds its transforms to what init_settings returns, because Voila.start builds
    tornado's Application from it (whose constructor takes ``transforms``) and applies
    tornado_settings after, where Tornado no longer reads them."""
    import tornado.web
    from voila.app import Voila

    start = inspect.getsource(Voila.start)
    assert re.search(r"settings = self\.init_settings\(\)", start)
    assert re.search(r"tornado\.web\.Application\(\*\*settings\)", start)
    assert start.index("Application(**settings)") < start.index("self.tornado_settings")
    assert "transforms" in inspect.signature(tornado.web.Application.__init__).parameters
    assert "self.transforms = transforms" in inspect.getsource(tornado.web.Application.__init__)


def test_room_voila_settings_turn_the_rooms_compression_on():
    from presenter.compression import CachedGzip
    from voila.app import Voila

    assert issubclass(voila_internals.RoomVoila, Voila)
    original = Voila.init_settings
    try:
        Voila.init_settings = lambda self: {"base_url": "/"}
        made = voila_internals.RoomVoila.init_settings(object.__new__(voila_internals.RoomVoila))
    finally:
        Voila.init_settings = original
    assert made == {"base_url": "/", "transforms": [CachedGzip]}


def _private_uses(path: Path) -> set[str]:
    """Attribute names starting with one underscore read or written on anything but ``self``'s
    own attributes defined in the same file (the presenter's own private state)."""
    tree = ast.parse(path.read_text())
    own = {node.attr for node in ast.walk(tree) if isinstance(node, ast.Attribute)
           and isinstance(node.value, ast.Name) and node.value.id == "self"
           and isinstance(node.ctx, ast.Store)}
    own |= {node.name for node in ast.walk(tree)
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))}
    return {node.attr for node in ast.walk(tree) if isinstance(node, ast.Attribute)
            and node.attr.startswith("_") and not node.attr.startswith("__")
            and node.attr not in own | DOCUMENTED}


#: Names with a leading underscore that are documented, public API: ``os._exit`` (a forked
#: process's way out, without the parent's clean-up handlers).
DOCUMENTED = {"_exit"}


@pytest.mark.parametrize("module", sorted(p.name for p in (TOOLS / "presenter").glob("*.py")))
def test_no_module_but_voila_internals_touches_a_private_name(module):
    """The kernel manager, the identity provider, the launch and the supervision use public
    names only (``_kernels`` of Jupyter's kernel manager, for one, is not read)."""
    assert _private_uses(TOOLS / "presenter" / module) == set(), module


def test_nothing_is_injected_into_main_and_xsrf_checks_are_not_turned_off():
    for path in [TOOLS / "present.py", *(TOOLS / "presenter").glob("*.py")]:
        text = path.read_text()
        assert "__main__\"]" not in text and "sys.modules[__name__]" not in text, path.name
        if path.parent.name == "presenter":  # present.py names it only to refuse it
            assert "disable_check_xsrf" not in text and "xsrf_cookies" not in text, path.name


#: A stand-in for Voila that logs nothing: it answers HTTP, then exits after its first request.
SILENT_SERVER = """
import http.server, sys
class Handler(http.server.BaseHTTPRequestHandler):
    def do_GET(self):
        self.send_response(302); self.send_header("Location", "/"); self.end_headers()
    def log_message(self, *args):
        pass
server = http.server.HTTPServer(("127.0.0.1", int(sys.argv[1])), Handler)
server.handle_request()
sys.stdout.write("child: one request, first line\\nchild: second line\\n")
"""


def test_the_banner_is_printed_once_the_server_answers_whatever_it_logs(capsys):
    """The supervisor reads no log line: a server that prints nothing gets its banner once it
    answers HTTP (a redirect, not followed), and what it prints after is passed on whole."""
    import signal
    import socket

    from presenter import supervise

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    saved = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM,
                                                     signal.SIGHUP)}
    try:
        status = supervise.run([sys.executable, "-c", SILENT_SERVER, str(port)], {},
                               f"http://127.0.0.1:{port}/", None, "=== BANNER ===")
    finally:
        for sig, handler in saved.items():
            signal.signal(sig, handler)
    out = capsys.readouterr().out
    assert status == 0
    assert "=== BANNER ===\n" in out
    assert "child: one request, first line\nchild: second line\n" in out


def test_the_public_hooks_the_presenter_configures_are_there():
    """What presenter.launch names in Voila's configuration, and the kernel manager's methods
    that presenter.pool overrides or calls, exist as public, configurable names."""
    from jupyter_server.auth.identity import IdentityProvider
    from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
    from presenter.identity import RoomIdentityProvider
    from presenter.pool import RoomKernelManager
    from voila.app import Voila
    from voila.configuration import VoilaConfiguration

    assert Voila.class_traits(config=True).keys() >= {"identity_provider_class", "token", "ip",
                                                      "port_retries", "tornado_settings"}
    assert VoilaConfiguration.class_traits(config=True).keys() >= {
        "multi_kernel_manager_class", "preheat_kernel", "default_pool_size"}
    assert AsyncMappingKernelManager.class_traits(config=True).keys() >= {
        "cull_idle_timeout", "cull_interval", "cull_connected"}
    for name in ("start_kernel", "shutdown_all", "notify_connect", "cull_kernel_if_idle",
                 "list_kernel_ids", "get_kernel", "kernel_model", "__contains__"):
        assert callable(getattr(AsyncMappingKernelManager, name)), name
    assert issubclass(RoomKernelManager, AsyncMappingKernelManager)
    assert issubclass(RoomIdentityProvider, IdentityProvider)
    assert "get_user" in vars(IdentityProvider)


def test_the_presenters_template_leaves_out_exactly_the_cdn_links_of_voilas_lab_template():
    """presenter/templates: Voila's lab template without its Font Awesome CDN links (Voila's own
    bundle serves the icons); fails when Voila's template changes them."""
    import voila
    from presenter import templates

    lab = Path(sys.prefix) / "share" / "jupyter" / "voila" / "templates" / "lab"
    source = (lab / "index.html.j2").read_text()
    assert "{%- block notebook_css -%}" in source
    for link in templates.CDN_LINKS:
        assert link in source, f"Voila {voila.__version__}'s lab template no longer has {link}"
    assert re.findall(r'href="https?://', source) == ['href="https://'] * len(templates.CDN_LINKS)
    ours = (templates.DATA / "voila" / "templates" / templates.TEMPLATE / "index.html.j2")
    assert all(link in ours.read_text() for link in templates.CDN_LINKS)
    assert "Font Awesome Free 5" in "".join(
        p.read_text(errors="replace") for p in
        (Path(sys.prefix) / "share" / "jupyter" / "voila" / "templates" / "base" /
         "static").glob("*.js")), "Voila's bundle no longer brings Font Awesome"


def test_the_log_drops_only_the_not_trusted_warning():
    """Jupyter Server's contents manager logs it with that format; every other record passes."""
    import logging

    from jupyter_server.services.contents import manager

    assert voila_internals.NotTrustedFilter.MESSAGE in inspect.getsource(manager)
    keep = voila_internals.NotTrustedFilter().filter
    record = logging.makeLogRecord
    assert not keep(record({"msg": "Notebook %s is not trusted", "args": ("a.ipynb",)}))
    for msg in ("Kernel died unexpectedly", "Notebook %s is not valid", "Error %s"):
        assert keep(record({"msg": msg, "args": ("x",), "levelno": logging.ERROR}))


def test_a_connection_folder_too_long_for_the_kernels_sockets_is_refused(tmp_path, capsys):
    sys.path.insert(0, str(TOOLS))
    import importlib.util

    spec = importlib.util.spec_from_file_location("present_tool", TOOLS / "present.py")
    present = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(present)
    notebook = tmp_path / "nb.ipynb"
    notebook.write_text("{}")
    long = "/tmp/" + "x" * 60
    with pytest.raises(SystemExit):
        present.main([str(notebook), "--", f"--Voila.connection_dir_root={long}"])
    assert "at most 42 characters" in capsys.readouterr().err
    # the socket of a kernel in a folder of the longest allowed path fits 107 bytes
    socket = ("/" + "d" * (present.CONNECTION_DIR_MAX - 1) + "/voila_abcdefgh/kernel-"
              + "0" * 36 + "-ipc-5")
    assert len(socket) <= 107
