"""A seat costs little (issue #31): a kernel imports only what its notebook uses. ``import
planar3r`` brings numpy and nothing heavy (no matplotlib, SciPy or SymPy); a notebook's app --
its set-up and explorer cells, as Voila runs them -- imports neither SciPy nor SymPy (no app
uses them: a notebook imports SymPy in the worked solution's cell that begins to use it, which
an app leaves out). Each in a fresh interpreter (subprocess), as a
kernel starts."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from planar3r.ui.collection import NOTEBOOKS

ROOT = Path(__file__).resolve().parents[2]
HEAVY = ("scipy", "sympy", "matplotlib", "pandas", "ipywidgets")
#: What the apps may not import unless their own cells say so.
NOT_IN_AN_APP = ("scipy", "sympy")


def imported_after(code: str, cwd: Path = ROOT, env: dict | None = None) -> set[str]:
    """The top-level packages in ``sys.modules`` after running ``code`` in a fresh Python."""
    probe = code + "\nimport json, sys\nprint(json.dumps(sorted({m.split('.')[0] " \
                   "for m in sys.modules})))"
    result = subprocess.run([sys.executable, "-c", probe], cwd=cwd, capture_output=True,
                            text=True, timeout=300, env=env)
    assert result.returncode == 0, result.stderr
    return set(json.loads(result.stdout.strip().splitlines()[-1]))


def test_import_planar3r_imports_nothing_heavy():
    found = imported_after("import planar3r") & set(HEAVY)
    assert not found, f"import planar3r imports {sorted(found)}"


@pytest.mark.slow
@pytest.mark.parametrize("entry", NOTEBOOKS, ids=[e.number for e in NOTEBOOKS])
def test_a_notebooks_app_imports_neither_scipy_nor_sympy(entry):
    import os

    nb = nbformat.read(ROOT / "notebooks" / entry.filename, as_version=4)
    cells = [c.source for c in nb.cells if c.cell_type == "code" and c.source.strip()
             and "hide-in-app" not in c.metadata.get("tags", [])]
    code = "\n".join(["import io, contextlib", "with contextlib.redirect_stdout(io.StringIO()):",
                      *(f"    exec(compile({source!r}, 'cell', 'exec'))" for source in cells)])
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env["VOILA_PREHEAT"] = "True"  # as Voila's kernels run it
    found = imported_after(code, ROOT / "notebooks", env) & set(NOT_IN_AN_APP)
    assert not found, f"notebook {entry.number}'s app imports {sorted(found)}"
