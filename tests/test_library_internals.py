"""Where a test or a benchmark reads a private attribute of a library -- matplotlib, ipympl,
Jupyter -- a canary here says which attribute, what the reader assumes of it and the versions it
was written for, and fails loudly (naming them) when the library changes it, rather than leaving
the test that reads it to fail obscurely or, worse, pass on something else. A private read in
``tests/`` or ``benchmarks/`` without a canary fails too (the package's own code keeps its
overrides of library internals in ``planar3r/ui/canvas.py`` and ``tools/presenter/``, with
canaries of their own: ``tests/ui/test_canvas.py``, ``tests/presenting/test_internals.py``).
"""

from __future__ import annotations

import ast
import inspect
import re
from importlib.metadata import version
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: Each private attribute of a library that tests or benchmarks read: its library, the versions
#: the readers were written for and checked on, and who reads it for what.
CANARIES = {
    "_handle_message": ("ipympl", "0.9.4 to 0.10.0",
                        "benchmarks/sliders.py: the canvas's handler of its front end's "
                        "messages, (self, object, content, buffers); 'initialized' stops the "
                        "data-URL syncing"),
    "_kernels": ("jupyter_client", "8.6 to 8.10.0",
                 "tests/presenting/test_tool.py: a kernel manager's kernels, a dict by "
                 "kernel id, which every lookup reads"),
}


def _written_for(name: str) -> str:
    library, versions, reader = CANARIES[name]
    return (f"{library} {version(library)} changed {name}: {reader} was written for {library} "
            f"{versions}; revisit it, then update tests/test_library_internals.py")


def test_ipympls_canvas_still_handles_its_front_ends_messages_in__handle_message():
    from ipympl.backend_nbagg import Canvas

    handler = getattr(Canvas, "_handle_message", None)
    assert callable(handler), _written_for("_handle_message")
    assert list(inspect.signature(handler).parameters) == [
        "self", "object", "content", "buffers"], _written_for("_handle_message")
    source = inspect.getsource(handler)
    assert "'initialized'" in source and "syncing_data_url = False" in source, \
        _written_for("_handle_message")


def test_a_kernel_manager_still_keeps_its_kernels_in__kernels():
    from jupyter_client.multikernelmanager import MultiKernelManager
    from jupyter_server.services.kernels.kernelmanager import MappingKernelManager

    manager = MultiKernelManager()
    assert isinstance(getattr(manager, "_kernels", None), dict), _written_for("_kernels")
    assert "self._kernels" in inspect.getsource(MultiKernelManager.get_kernel), \
        _written_for("_kernels")
    assert issubclass(MappingKernelManager, MultiKernelManager), _written_for("_kernels")


def _defined_by_the_project() -> set[str]:
    """The private attributes the project's own code sets or defines (``self._x = ...``,
    ``def _x``): reading one of those in a test is the project's business, not a library's."""
    names: set[str] = set()
    for folder in ("planar3r", "tools", "tests", "benchmarks"):
        for path in (ROOT / folder).rglob("*.py"):
            if "node_modules" in path.parts:
                continue
            for node in ast.walk(ast.parse(path.read_text())):
                if isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store):
                    names.add(node.attr)
                elif isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
                    names.add(node.name)
                elif isinstance(node, ast.Assign | ast.AnnAssign):
                    targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                    names |= {t.id for t in targets if isinstance(t, ast.Name)}
    return names


def test_every_private_attribute_of_a_library_a_test_reads_has_a_canary():
    own = _defined_by_the_project()
    dunder = re.compile(r"^__.*__$")
    found = {}
    for folder in ("tests", "benchmarks"):
        for path in (ROOT / folder).rglob("*.py"):
            if "node_modules" in path.parts or path == Path(__file__):
                continue
            for node in ast.walk(ast.parse(path.read_text())):
                name = None
                if isinstance(node, ast.Attribute) and not (
                        isinstance(node.value, ast.Name) and node.value.id in ("self", "cls")):
                    name = node.attr
                elif (isinstance(node, ast.Call) and getattr(node.func, "id", "") == "getattr"
                      and len(node.args) > 1 and isinstance(node.args[1], ast.Constant)):
                    name = str(node.args[1].value)  # getattr(x, "_faces", None)
                if (name and name.startswith("_") and not dunder.match(name)
                        and name not in own):
                    found.setdefault(name, f"{path.relative_to(ROOT)}:{node.lineno}")
    missing = {name: where for name, where in found.items() if name not in CANARIES}
    assert missing == {}, "give each a canary in tests/test_library_internals.py"
    assert set(CANARIES) <= set(found), "a canary nobody needs any more: take it off"


@pytest.mark.parametrize("name", sorted(CANARIES))
def test_each_canary_names_an_installed_library_and_the_versions_checked(name):
    library, versions, reader = CANARIES[name]
    assert version(library) and re.fullmatch(r"[\d.]+ to [\d.]+", versions)
    assert (ROOT / reader.split(":")[0]).exists()
