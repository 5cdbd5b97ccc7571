"""The package's rules that ruff does not check, checked on the syntax tree (``make lint``):

    python tools/lint_rules.py [FILE ...]

**private-name** -- what a module shares is public; a leading underscore means "this module
only" (and, for a module, "this package only"). In ``planar3r/``, ``tests/``, ``tools/``,
``benchmarks/`` and the notebooks' code cells, it is an error to

- import a private name of a module of the package (``from planar3r.core.kinematics import
  _wrist``, relative imports alike);
- read a private attribute of a module of the package, or of a name imported from one
  (``kinematics._wrist``, ``planar3r.core._checks``, ``Explorer._solutions``);
- import a private module (``planar3r/practice/_helpers.py``) from outside the package that
  holds it (its package's modules and subpackages may: it is private to that package).

Tests get no exception: a test checks what the package offers, so a function worth testing on
its own is public (in its module, not necessarily in ``__all__``). Names of other libraries are
not the package's to decide (``canvas._handle_message`` of ipympl): a test that relies on one has
a canary saying which version it was written for (see ``tests/ui/test_canvas.py``).
(ruff's PLC2701, import-private-name, is a preview rule and sees imports only, not attribute
access, nor private modules.)

**inline-tolerance** -- every tolerance is named once, in ``planar3r/core/tolerances.py``, with
the question it decides. Anywhere else in ``planar3r/`` a number literal is a tolerance, and an
error, when it is

- a float of magnitude below ``1e-5`` (round-off scale: ``1e-9``, ``1e-12``) in a comparison or
  in a ``max``/``min``/``np.maximum``/``np.minimum``/``np.clip`` (a floor against zero);
- given as a tolerance: a keyword argument, parameter default or dict key named ``tol``, ``eps``
  or ending in ``tol`` (``rtol=``, ``atol=``, ``gtol``), whatever its size;
- a float within 1 % of 1 in a comparison (``fraction >= 0.999``: "at the maximum").

Other small numbers (a data range's ``1e-6``, a unit's ``1e-3``) are not tolerances.

A line of ``tools/lint_allowlist.txt`` (``path:line: rule``, as printed) is a known offender left
for the code's owners to fix: it is reported as allowed, and an entry that no longer matches is
an error, so the list only shrinks. Exit status 1 on any error.
"""

from __future__ import annotations

import argparse
import ast
import json
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "planar3r"
ALLOWLIST = ROOT / "tools" / "lint_allowlist.txt"
#: Where the private-name rule applies, and where the inline-tolerance rule applies.
PRIVATE_SCOPE = ("planar3r", "tests", "tools", "benchmarks", "notebooks")
TOLERANCE_SCOPE = ("planar3r",)
TOLERANCES_MODULE = "planar3r/core/tolerances.py"
#: Below this magnitude a float literal is of round-off scale.
SMALL = 1e-5
FLOORS = {"max", "min", "maximum", "minimum", "clip", "fmax", "fmin"}


@dataclass(frozen=True, order=True)
class Offence:
    path: str
    line: int
    rule: str
    detail: str

    def key(self) -> str:
        return f"{self.path}:{self.line}: {self.rule}"

    def __str__(self) -> str:
        return f"{self.key()}: {self.detail}"


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def module_name(path: Path) -> str:
    """``planar3r/core/kinematics.py`` -> ``planar3r.core.kinematics`` (a package: its name)."""
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def is_package_module(name: str) -> bool:
    """Whether ``name`` (``planar3r.core.kinematics``) is a module or package of planar3r."""
    if name != PACKAGE and not name.startswith(PACKAGE + "."):
        return False
    base = ROOT.joinpath(*name.split("."))
    return base.with_suffix(".py").is_file() or (base / "__init__.py").is_file()


def _inside(importer: str, package: str) -> bool:
    return importer == package or importer.startswith(package + ".")


def _private_module_owner(module: str) -> str | None:
    """For a module path with a private part (``planar3r.core._checks.x``), the package it is
    private to (``planar3r.core``); None if no part is private."""
    parts = module.split(".")
    for k, part in enumerate(parts):
        if _private(part):
            return ".".join(parts[:k])
    return None


def _absolute(node: ast.ImportFrom, importer: str, is_package: bool) -> str:
    if not node.level:
        return node.module or ""
    package = importer if is_package else importer.rpartition(".")[0]
    parts = package.split(".")
    base = ".".join(parts[:len(parts) - node.level + 1])
    return f"{base}.{node.module}" if node.module else base


def _dotted(node: ast.AST) -> str | None:
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        inner = _dotted(node.value)
        return None if inner is None else f"{inner}.{node.attr}"
    return None


def private_names(tree: ast.AST, path: str, importer: str, is_package: bool) -> Iterator[Offence]:
    """The private-name offences of one module (``importer`` is its dotted name)."""
    bound: dict[str, str] = {}  # a local name -> the dotted name of what it is, in the package

    def private_module(module: str, line: int) -> Iterator[Offence]:
        owner = _private_module_owner(module)
        if owner is not None and not _inside(importer, owner):
            yield Offence(path, line, "private-name",
                          f"{module} is private to {owner}: import it only from there")

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] != PACKAGE:
                    continue
                yield from private_module(alias.name, node.lineno)
                if alias.asname:
                    bound[alias.asname] = alias.name
                else:
                    bound[alias.name.split(".")[0]] = PACKAGE
        elif isinstance(node, ast.ImportFrom):
            module = _absolute(node, importer, is_package)
            if module.split(".")[0] != PACKAGE:
                continue
            yield from private_module(module, node.lineno)
            for alias in node.names:
                target = f"{module}.{alias.name}"
                if _private(alias.name):
                    if is_package_module(target):
                        yield from private_module(target, node.lineno)
                    else:
                        yield Offence(path, node.lineno, "private-name",
                                      f"{alias.name} is private to {module}")
                bound[alias.asname or alias.name] = target
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr):
            dotted = _dotted(node.value)
            if dotted is None:
                continue
            head, _, rest = dotted.partition(".")
            if head not in bound:
                continue
            owner = bound[head] + (f".{rest}" if rest else "")
            target = f"{owner}.{node.attr}"
            if is_package_module(target):
                yield from private_module(target, node.lineno)
            elif owner != importer:
                yield Offence(path, node.lineno, "private-name",
                              f"{node.attr} is private to {owner}")


def _small(node: ast.AST) -> bool:
    return (isinstance(node, ast.Constant) and isinstance(node.value, float)
            and 0 < abs(node.value) < SMALL)


def _near_one(node: ast.AST) -> bool:
    return (isinstance(node, ast.Constant) and isinstance(node.value, float)
            and node.value != 1 and abs(abs(node.value) - 1) <= 0.01)


def _number(node: ast.AST) -> bool:
    """A number literal other than 0 (a tolerance of 0 is none: exact)."""
    if isinstance(node, ast.UnaryOp):
        return _number(node.operand)
    return (isinstance(node, ast.Constant) and isinstance(node.value, (int, float))
            and not isinstance(node.value, bool) and node.value != 0)


def _tolerance_name(name: str | None) -> bool:
    return bool(name) and (name in ("tol", "eps", "epsilon") or name.endswith("tol"))


def _called(node: ast.Call) -> str:
    func = node.func
    return func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")


def inline_tolerances(tree: ast.AST, path: str) -> Iterator[Offence]:
    """The inline-tolerance offences of one module."""

    def offence(node: ast.AST, what: str) -> Offence:
        value = ast.unparse(node)
        return Offence(path, node.lineno, "inline-tolerance",
                       f"{value} {what}: name it in {TOLERANCES_MODULE}")

    seen: set[int] = set()

    def first(node: ast.AST, test, what: str) -> Iterator[Offence]:
        for inner in ast.walk(node):
            if test(inner) and id(inner) not in seen:
                seen.add(id(inner))
                yield offence(inner, what)

    for node in ast.walk(tree):
        if isinstance(node, ast.Compare):
            yield from first(node, _small, "in a comparison")
            yield from first(node, _near_one, "(a fraction within 1 % of 1) in a comparison")
        elif isinstance(node, ast.Call) and _called(node) in FLOORS:
            for arg in node.args:
                yield from first(arg, _small, f"as a floor of {_called(node)}()")
        if isinstance(node, ast.keyword) and _tolerance_name(node.arg):
            yield from first(node.value, _number, f"given as {node.arg}=")
        elif isinstance(node, ast.Dict):
            for key, value in zip(node.keys, node.values, strict=True):
                if isinstance(key, ast.Constant) and _tolerance_name(str(key.value)):
                    yield from first(value, _number, f"given as {key.value!r}")
        elif isinstance(node, ast.arguments):
            named = [*node.posonlyargs, *node.args]
            pairs = [*zip(named[len(named) - len(node.defaults):], node.defaults, strict=True),
                     *((a, d) for a, d in zip(node.kwonlyargs, node.kw_defaults, strict=True)
                       if d is not None)]
            for arg, default in pairs:
                if _tolerance_name(arg.arg):
                    yield from first(default, _number, f"as the default of {arg.arg}")


def notebook_source(path: Path) -> str:
    """A notebook's code cells as one module (magics and shell lines blanked, lines kept)."""
    cells = json.loads(path.read_text())["cells"]
    lines = []
    for cell in cells:
        if cell["cell_type"] == "code":
            source = "".join(cell["source"]).splitlines()
            lines += ["" if line.lstrip().startswith(("%", "!")) else line for line in source]
    return "\n".join(lines) + "\n"


def check_file(path: Path) -> list[Offence]:
    relative = path.relative_to(ROOT).as_posix()
    top = relative.split("/")[0]
    if path.suffix == ".ipynb":
        source, name, is_package = notebook_source(path), "__main__", False
    else:
        source, name, is_package = path.read_text(), module_name(path), path.name == "__init__.py"
    tree = ast.parse(source, filename=relative)
    found: list[Offence] = []
    if top in PRIVATE_SCOPE:
        found += private_names(tree, relative, name, is_package)
    if top in TOLERANCE_SCOPE and relative != TOLERANCES_MODULE:
        found += inline_tolerances(tree, relative)
    return sorted(set(found))


def project_files() -> list[Path]:
    files = []
    for top in PRIVATE_SCOPE:
        pattern = "*.ipynb" if top == "notebooks" else "*.py"
        files += [p for p in (ROOT / top).rglob(pattern)
                  if not any(part.startswith(".") or part in ("node_modules", "__pycache__")
                             for part in p.relative_to(ROOT).parts)]
    return sorted(files)


def read_allowlist(path: Path | None = None) -> set[str]:
    """The allowlist's entries (``path:line: rule``), comments and blank lines left out."""
    path = ALLOWLIST if path is None else path
    if not path.exists():
        return set()
    lines = (line.split("#")[0].strip() for line in path.read_text().splitlines())
    return {line for line in lines if line}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="*", type=Path, help="default: the whole project")
    args = parser.parse_args(argv)
    files = [p.resolve() for p in args.files] or project_files()
    offences = [o for p in files for o in check_file(p)]
    allowed = read_allowlist()
    errors = [str(o) for o in offences if o.key() not in allowed]
    if not args.files:  # the whole project: an entry nothing matches any more is stale
        stale = allowed - {o.key() for o in offences}
        errors += [f"{ALLOWLIST.relative_to(ROOT)}: {key}: fixed, take it off the list"
                   for key in sorted(stale)]
    print(*errors, sep="\n", end="\n" if errors else "")
    known = sum(o.key() in allowed for o in offences)
    print(f"lint_rules: {len(errors)} error(s), {known} allowed "
          f"({ALLOWLIST.relative_to(ROOT)}), {len(files)} files")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
