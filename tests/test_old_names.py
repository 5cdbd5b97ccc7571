"""The old names are retired properly: every module path from before the layers, every keyword
of the explorers' first releases and the retired formatters still work until planar3r 0.2.0,
each with a ``DeprecationWarning`` that names the new name and that release
(:mod:`planar3r.core.deprecation`, :mod:`planar3r._moved`); and nothing of the project's own --
the package, its tests, tools, benchmarks and notebooks -- uses one.

The data below is the contract, written from the documented API: the README's and the
docstrings' names, the notebooks' first cells as they were before the layers (word for word),
not every name a module happened to hold. Imports run in fresh processes, so that no module is
imported already by another test.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

from planar3r.core import formats
from planar3r.core.deprecation import REMOVED_IN, Planar3RDeprecationWarning
from planar3r.ui.explorers import (
    SingularityExplorer,
    SurfaceExplorer,
    TrajectoryExplorer,
    WorkspaceExplorer,
)

ROOT = Path(__file__).resolve().parents[1]

#: Every old module path, with the module it is now (README, "Project layout").
NOW = {
    "planar3r._checks": "planar3r.core.validation",
    "planar3r.core._checks": "planar3r.core.validation",
    "planar3r.angles": "planar3r.core.angles",
    "planar3r.arm": "planar3r.core.arm",
    "planar3r.kinematics": "planar3r.core.kinematics",
    "planar3r.manipulability": "planar3r.core.manipulability",
    "planar3r.planning": "planar3r.core.planning",
    "planar3r.tolerances": "planar3r.core.tolerances",
    "planar3r.trajectory": "planar3r.core.trajectory",
    "planar3r.workspace": "planar3r.core.workspace",
    "planar3r.answers": "planar3r.exam.answers",
    "planar3r.solution": "planar3r.exam.solution",
    "planar3r.variant": "planar3r.exam.variant",
    "planar3r.a11y": "planar3r.ui.a11y",
    "planar3r.canvas": "planar3r.ui.canvas",
    "planar3r.collection": "planar3r.ui.collection",
    "planar3r.explorers": "planar3r.ui.explorers",
    "planar3r.explorers.singularities": "planar3r.ui.explorers.singularities",
    "planar3r.explorers.surface": "planar3r.ui.explorers.surface",
    "planar3r.explorers.trajectory": "planar3r.ui.explorers.trajectory",
    "planar3r.explorers.workspaces": "planar3r.ui.explorers.workspaces",
    "planar3r.live": "planar3r.ui.live",
    "planar3r.practice._files": "planar3r.practice.files",
}
#: The module that was split: where each of its documented names is now.
SPLIT = {"planar3r.notebook": {"planar3r.ui.cells": ("animation", "setup", "table"),
                               "planar3r.ui.environment": ("app_mode", "display_scale")}}

#: The notebooks' first cells before the layers (git show e887f48^:notebooks/*.ipynb), and the
#: README's names under the old paths: each still gives the object the package uses now.
DOCUMENTED = """
import planar3r
from planar3r import Planar3R, answers, exam, plotting
from planar3r.notebook import animation, setup, table
from planar3r.manipulability import (gradient_and_hessian_of_squared, grid_maximum,
                                     manipulability_grid)
from planar3r.manipulability import velocity_ellipse
from planar3r.workspace import orientations_reached
from planar3r.explorers.workspaces import WorkspaceExplorer
from planar3r.explorers.singularities import SingularityExplorer
from planar3r.explorers.surface import SurfaceExplorer
from planar3r.explorers.trajectory import TrajectoryExplorer
from planar3r.live import Explorer, SliderRangeError
from planar3r.answers import TIME_RTOL
from planar3r.collection import notebook
from planar3r.solution import build_solution, solution_markdown
"""


def run(script: str, *args: str) -> str:
    """Run ``script`` in a fresh Python (as an instructor's script runs); its stdout."""
    done = subprocess.run([sys.executable, "-c", script, *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


CHECK_MODULES = """
import importlib, json, sys, warnings

now, split = json.loads(sys.argv[1])
report = {}
for old in [*now, *split]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        exec(f"import {old}", {})  # line 1 of <string>
    module = sys.modules[old]
    report[old] = {
        "warnings": [(w.category.__name__, issubclass(w.category, DeprecationWarning),
                      str(w.message), w.filename, w.lineno) for w in caught
                     if w.message.args[0].startswith(f"the module {old} ")],
        "same": old in split or module is importlib.import_module(now[old]),
    }
    if old in split:
        report[old]["names"] = [f"{old}.{n} is not {part}.{n}" for part, names in split[old].items()
                                for n in names if getattr(module, n)
                                is not getattr(importlib.import_module(part), n)]
files = {}
for module in list(sys.modules.values()):
    if getattr(module, "__name__", "").startswith("planar3r") and getattr(module, "__file__", None):
        files.setdefault(module.__file__, set()).add(id(module))
report["loaded twice"] = sorted(f for f, ids in files.items() if len(ids) > 1)
print(json.dumps(report))
"""


def test_every_old_module_path_is_the_module_itself_and_warns_naming_the_new_one():
    report = json.loads(run(CHECK_MODULES, json.dumps([NOW, SPLIT])))
    assert report.pop("loaded twice") == []
    for old, found in report.items():
        new = " or ".join(SPLIT[old]) if old in SPLIT else NOW[old]
        assert found["same"], old
        assert found.get("names", []) == []
        assert found["warnings"] == [[
            "Planar3RDeprecationWarning", True,
            f"the module {old} is deprecated and goes in planar3r {REMOVED_IN}: use {new}",
            "<string>", 1]], old
    assert REMOVED_IN == "0.2.0"


def test_the_documented_names_under_the_old_paths_are_the_packages_own():
    out = run(DOCUMENTED + """
import sys, warnings
from planar3r.core import kinematics, manipulability, workspace
from planar3r.exam import answers as new_answers
from planar3r.exam import solution
from planar3r.ui import cells, collection, environment, explorers, live
from planar3r.core.tolerances import TIME_RTOL as time_rtol

assert answers is new_answers and exam is sys.modules["planar3r.exam"]
assert (animation, setup, table) == (cells.animation, cells.setup, cells.table)
assert velocity_ellipse is manipulability.velocity_ellipse
assert grid_maximum is manipulability.grid_maximum
assert orientations_reached is workspace.orientations_reached
assert (WorkspaceExplorer, SingularityExplorer, SurfaceExplorer, TrajectoryExplorer) == (
    explorers.WorkspaceExplorer, explorers.SingularityExplorer, explorers.SurfaceExplorer,
    explorers.TrajectoryExplorer)
assert Explorer is live.Explorer and SliderRangeError is live.SliderRangeError
assert TIME_RTOL is time_rtol and notebook is collection.notebook
assert build_solution is solution.build_solution
assert planar3r.explorers.WorkspaceExplorer is WorkspaceExplorer
assert notebook("01").explorer_class() is WorkspaceExplorer
print("ok")
""")
    assert out == "ok\n"


def test_reading_an_old_module_as_an_attribute_imports_it_and_warns():
    run("""
import sys, warnings
import planar3r

assert "planar3r.kinematics" not in sys.modules
assert "kinematics" in dir(planar3r)
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    fk = planar3r.kinematics.fk  # line 9
assert fk is sys.modules["planar3r.core.kinematics"].fk
assert [(w.filename, w.lineno) for w in caught] == [("<string>", 9)], caught
assert "use planar3r.core.kinematics" in str(caught[0].message)
try:
    planar3r.no_such_module
except AttributeError as error:
    assert "no_such_module" in str(error)
else:
    raise AssertionError("planar3r.no_such_module")
""")


def test_patching_an_old_name_patches_what_the_package_uses():
    run("""
import warnings
from unittest import mock

warnings.simplefilter("ignore", DeprecationWarning)
import planar3r.kinematics
import planar3r.live
import planar3r.notebook
import planar3r.ui.environment as environment
from planar3r.core import kinematics
from planar3r.ui import canvas, live

with mock.patch("planar3r.live.live_figure") as fake:
    assert live.live_figure is fake
assert live.live_figure is canvas.live_figure
with mock.patch("planar3r.kinematics.fk") as fake:
    assert kinematics.fk is fake and planar3r.kinematics.fk is fake
original = environment.display_scale
with mock.patch("planar3r.notebook.display_scale", return_value=2.0) as fake:
    assert environment.display_scale is fake and environment.display_scale() == 2.0
assert environment.display_scale is original
assert "display_scale" not in vars(planar3r.notebook)
""")


def test_pickles_that_name_the_old_modules_still_load():
    run("""
import pickle, warnings

from planar3r.core.workspace import Region
from planar3r.ui.cells import Table

with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    assert pickle.loads(b"cplanar3r.workspace\\nRegion\\n.") is Region
    assert pickle.loads(b"cplanar3r.notebook\\nTable\\n.") is Table
assert len(caught) == 2 and all(issubclass(w.category, DeprecationWarning) for w in caught)
""")


# -- retired functions -----------------------------------------------------------------------
def _old(module: str, name: str, new: str):
    """``module.name`` read, with the warning it must give; the object."""
    import importlib

    with pytest.warns(Planar3RDeprecationWarning) as caught:
        value = getattr(importlib.import_module(module), name)
    assert [str(w.message) for w in caught] == [
        f"the name {module}.{name} is deprecated and goes in planar3r {REMOVED_IN}: use {new}"]
    assert caught[0].filename == __file__
    return value


def test_the_retired_formatters_warn_and_agree_with_the_one_formatter():
    fmt = _old("planar3r.exam.answers", "fmt", "planar3r.core.formats.number")
    fmt_deg = _old("planar3r.exam.answers", "fmt_deg", "planar3r.core.formats.angle")
    assert fmt(0.75) == formats.number(0.75) == "0.75" and fmt(180, 0) == "180"
    for angle in (2 * __import__("math").atan(0.5), -1e-17, 3.0):  # the issue's -1e-17 too
        assert fmt_deg(angle) == formats.angle(angle)
    assert fmt_deg(-1e-17) == "0°" and fmt_deg(1.0, 0) == "57°"


def test_the_solution_modules_handed_on_names_warn():
    from planar3r.core import angles, manipulability

    assert _old("planar3r.exam.solution", "wrap", "planar3r.core.angles.wrap") is angles.wrap
    assert _old("planar3r.exam.solution", "fmt", "planar3r.core.formats.number") \
        is formats.number
    assert _old("planar3r.exam.solution", "ManipulabilityMaximum",
                "planar3r.core.manipulability.ManipulabilityMaximum") \
        is manipulability.ManipulabilityMaximum
    with pytest.raises(AttributeError, match="no_such_name"):
        __import__("planar3r.exam.solution").exam.solution.no_such_name  # noqa: B018


# -- the explorers' keywords of the first releases ---------------------------------------------
@pytest.mark.parametrize("make, old, new, check", [
    (lambda: WorkspaceExplorer(answers=True), "answers", "show_answers",
     lambda e: e.reveal.answers_shown is True),
    (lambda: SingularityExplorer(answers=False), "answers", "show_answers",
     lambda e: e.reveal.answers_shown is False),
    (lambda: TrajectoryExplorer(V=(90, 100, 60)), "V", "V_deg_s",
     lambda e: [e.controls[f"V{k}"].value for k in (1, 2, 3)] == [90, 100, 60]),
    (lambda: TrajectoryExplorer(A=(150, 170, 150)), "A", "A_deg_s2",
     lambda e: [e.controls[f"A{k}"].value for k in (1, 2, 3)] == [150, 170, 150]),
    (lambda: SingularityExplorer(q=(30, 90, 0)), "q", "q_deg",
     lambda e: [e.controls[f"q{k}"].value for k in (1, 2, 3)] == [30, 90, 0]),
    (lambda: SurfaceExplorer(q=(60, 45), answers=True), "q", "q_deg",
     lambda e: [e.controls[f"q{k}"].value for k in (2, 3)] == [60, 45] and e.reveal.answers_shown),
])
def test_a_keyword_of_the_first_releases_works_and_warns_naming_the_new_one(make, old, new,
                                                                             check):
    with pytest.warns(Planar3RDeprecationWarning) as caught:
        explorer = make()
    owner = type(explorer).__name__
    ours = [w for w in caught if issubclass(w.category, Planar3RDeprecationWarning)]
    said = [str(w.message) for w in ours if f"({old}=)" in str(w.message)]
    assert len(said) == 1 and said[0].startswith(
        f"the keyword {owner}({old}=) is deprecated and goes in planar3r {REMOVED_IN}: use "
        f"{owner}({new}=) (")
    assert {w.filename for w in ours} == {__file__}  # the caller's line, not the package's
    assert check(explorer)


def test_an_old_keyword_with_its_new_one_or_one_the_explorer_never_had_is_refused():
    from planar3r.ui.sliders import RenamedKeywordError

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(RenamedKeywordError, match=r"V= is the old name of V_deg_s="):
            TrajectoryExplorer(V=(90, 120, 60), V_deg_s=(90, 120, 60))
        with pytest.raises(TypeError, match=r"unexpected keyword argument 'q'"):
            TrajectoryExplorer(q=(0, 0, 0))
        with pytest.raises(TypeError, match=r"unexpected keyword argument 'colour'"):
            WorkspaceExplorer(colour="red")


# -- the project's own code uses none of them --------------------------------------------------
def _imported(path: Path, tree: ast.AST) -> list[str]:
    """Every module an import in ``path`` names (``from planar3r import answers``: also
    ``planar3r.answers``), relative imports made absolute."""
    parts = path.relative_to(ROOT).with_suffix("").parts
    package = ".".join(parts[:-1])  # of a module, or of an __init__.py: its folder
    names = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                base = f"{anchor}.{base}" if base else anchor
            names += [base, *(f"{base}.{alias.name}" for alias in node.names)]
    return names


def _old_uses(tree: ast.AST) -> list[str]:
    """The retired names a module reads (``answers.fmt``) and the old keywords it gives an
    explorer (``TrajectoryExplorer(V=...)``)."""
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and node.attr in ("fmt", "fmt_deg"):
            found.append(f"{ast.unparse(node)} (line {node.lineno})")
        elif isinstance(node, ast.ImportFrom) and any(a.name in ("fmt", "fmt_deg")
                                                      for a in node.names):
            found.append(f"from {node.module} import fmt (line {node.lineno})")
        elif isinstance(node, ast.Call) and ast.unparse(node.func).endswith("Explorer"):
            found += [f"{ast.unparse(node.func)}({k.arg}=) (line {node.lineno})"
                      for k in node.keywords if k.arg in ("answers", "V", "A", "q")]
    return found


def _sources() -> list[tuple[Path, ast.AST]]:
    sys.path.insert(0, str(ROOT / "tools"))
    import lint_rules

    here = Path(__file__).resolve()
    files = [p for folder in ("planar3r", "tests", "tools", "benchmarks")
             for p in (ROOT / folder).rglob("*.py")
             if p != here and p.name != "_moved.py" and "node_modules" not in p.parts]
    trees = [(p, ast.parse(p.read_text())) for p in files]
    return trees + [(p, ast.parse(lint_rules.notebook_source(p)))
                    for p in sorted((ROOT / "notebooks").rglob("*.ipynb"))
                    if ".ipynb_checkpoints" not in p.parts]


def test_the_projects_own_code_tests_tools_and_notebooks_use_no_old_name():
    old = {*NOW, *SPLIT}
    offenders = []
    for path, tree in _sources():
        where = path.relative_to(ROOT)
        offenders += [f"{where}: {name}" for name in _imported(path, tree)
                      if name in old or any(name.startswith(f"{o}.") for o in old)]
        offenders += [f"{where}: {use}" for use in _old_uses(tree)]
    assert offenders == []
