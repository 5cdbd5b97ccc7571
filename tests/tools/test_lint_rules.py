"""``tools/lint_rules.py`` (``make lint``): no private name crosses a module, no inline
tolerance outside ``planar3r/core/tolerances.py``; each rule on code that breaks it and code that
keeps it, and the project itself clean but for the allowlist, which only shrinks."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import lint_rules  # noqa: E402


def private(source: str, module: str = "planar3r.exam.answers.workspaces",
            is_package: bool = False) -> list[str]:
    """The private-name offences of ``source`` as if it were ``module``: 'line: detail'."""
    tree = ast.parse(source)
    return [f"{o.line}: {o.detail}"
            for o in lint_rules.private_names(tree, "x.py", module, is_package)]


@pytest.mark.parametrize("source", [
    "from planar3r.core.kinematics import _wrist\n",
    "from ...core.kinematics import _wrist\n",
    "from ...core import kinematics\nkinematics._wrist(1)\n",
    "import planar3r.core.kinematics as k\nk._wrist(1)\n",
    "import planar3r\nplanar3r.core.kinematics._wrist(1)\n",
    "from planar3r.ui.live import Explorer\nExplorer._solutions\n",
    "from planar3r.practice._files import write_atomically\n",
    "from planar3r.practice import _files\n",
    "import planar3r.practice._files\n",
    "import planar3r\nplanar3r.practice._files.write_atomically\n",
])
def test_a_private_name_from_another_module_is_an_error(source):
    assert len(private(source)) == 1, private(source)


@pytest.mark.parametrize("source, module, is_package", [
    ("from ._files import write_atomically\n", "planar3r.practice.roster", False),
    ("from . import _moved\n_moved.install()\n", "planar3r", True),
    ("from .. import _moved\n", "planar3r.core.x", False),  # a subpackage's module
    ("from planar3r.core import kinematics\nkinematics.wrist_point(1)\n", "tests.x", False),
    ("import numpy as np\nnp._NoValue\nself._x\nfig.canvas._handle_message\n", "tests.x", False),
    ("from planar3r.ui.live import Explorer\nExplorer.__init__\n", "tests.x", False),
])
def test_what_a_module_or_its_package_keeps_to_itself_is_no_error(source, module, is_package):
    assert private(source, module, is_package) == []


def test_tests_get_no_exception():
    """A test checks what the package offers: a private function is not tested on its own."""
    assert private("from planar3r.ui.live import _x\n", "tests.ui.test_live") == [
        "1: _x is private to planar3r.ui.live"]


def test_a_notebooks_code_cells_are_checked(tmp_path):
    notebook = ROOT / "notebooks" / "01_workspaces.ipynb"
    source = lint_rules.notebook_source(notebook)
    assert "import" in source and not any(line.lstrip().startswith("%")
                                          for line in source.splitlines())
    ast.parse(source)


def test_the_allowlist_only_shrinks(tmp_path, monkeypatch):
    module = tmp_path / "planar3r" / "m.py"
    module.parent.mkdir()
    module.write_text("ok = abs(a - b) < 1e-9\n")
    allowlist = tmp_path / "allow.txt"
    monkeypatch.setattr(lint_rules, "ROOT", tmp_path)
    monkeypatch.setattr(lint_rules, "ALLOWLIST", allowlist)
    monkeypatch.setattr(lint_rules, "PRIVATE_SCOPE", ("planar3r",))
    assert lint_rules.main([]) == 1
    allowlist.write_text("# known\nplanar3r/m.py:1: inline-tolerance  # its owner fixes it\n")
    assert lint_rules.main([]) == 0
    module.write_text("ok = abs(a - b) < RTOL\n")
    assert lint_rules.main([]) == 1, "a stale entry is an error: take it off the list"


def test_the_project_keeps_the_rules():
    done = subprocess.run([sys.executable, str(ROOT / "tools" / "lint_rules.py")], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "0 error(s)" in done.stdout
