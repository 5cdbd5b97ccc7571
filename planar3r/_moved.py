"""The modules' names from before the package was laid out in layers, kept working until
planar3r 0.2.0 (:data:`planar3r.core.deprecation.REMOVED_IN`), each with a warning.

Instructors' scripts and old pickles may name the modules where they were (``planar3r.live``,
``planar3r.kinematics``, ``planar3r.explorers.surface``...); the package's own code, its tests,
tools and notebooks name them where they are now (:mod:`planar3r.ui.live`,
:mod:`planar3r.core.kinematics`, :mod:`planar3r.ui.explorers.surface`...). :func:`install`,
called by ``planar3r/__init__.py``, puts first on :data:`sys.meta_path` a finder that answers
for the old names only, with the module itself -- the same object, so
``unittest.mock.patch("planar3r.live.X")`` patches what the package uses -- and
:func:`old_attribute` gives ``planar3r.live`` read as an attribute (``from planar3r import
answers``). The first import of an old name in a process warns
(:class:`~planar3r.core.deprecation.Planar3RDeprecationWarning`, a ``DeprecationWarning``) with
its new name and the release that removes it.

``planar3r.notebook`` was split in two, :mod:`planar3r.ui.cells` (setup, tables, the animation)
and :mod:`planar3r.ui.environment` (app mode, display scale): its old name is a module that reads,
sets and deletes each of its names in the module that holds it now.

>>> import warnings
>>> with warnings.catch_warnings(record=True) as caught:
...     warnings.simplefilter("always")
...     import planar3r.live, planar3r.ui.live
>>> planar3r.live is planar3r.ui.live
True
>>> print(caught[0].message)
the module planar3r.live is deprecated and goes in planar3r 0.2.0: use planar3r.ui.live
>>> new_name("planar3r.explorers.surface"), new_name("planar3r.plotting")
('planar3r.ui.explorers.surface', None)
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import importlib.util
import sys
import types

from .core.deprecation import warn_renamed

#: Each module or package that moved, by its old name: its new name (a package's modules follow
#: it: ``planar3r.explorers.surface`` is ``planar3r.ui.explorers.surface``).
MOVED = {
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
    "planar3r.live": "planar3r.ui.live",
    "planar3r.practice._files": "planar3r.practice.files",
}

#: Each module that was split, by its old name: the modules that hold its names now, the first
#: that has a name holding it.
SPLIT = {
    "planar3r.notebook": ("planar3r.ui.cells", "planar3r.ui.environment"),
}


def new_name(old: str) -> str | None:
    """The name now of the module called ``old`` before (None: it did not move, or was split)."""
    for before, now in MOVED.items():
        if old == before or old.startswith(before + "."):
            return now + old[len(before):]
    return None


def old_attribute(package: str, name: str) -> types.ModuleType:
    """``package.name`` read as an attribute, for an old module name: the module, imported.

    Raises
    ------
    AttributeError
        If ``package.name`` is not an old module name.
    """
    old = f"{package}.{name}"
    if old in MOVED or old in SPLIT:
        return importlib.import_module(old)
    raise AttributeError(f"module {package!r} has no attribute {name!r}")


def old_names(package: str) -> list[str]:
    """The old module names directly in ``package``, as its attributes: ``['_checks', ...]``."""
    prefix = package + "."
    return sorted(old[len(prefix):] for old in (*MOVED, *SPLIT)
                  if old.startswith(prefix) and "." not in old[len(prefix):])


def _dunder(name: str) -> bool:
    return name.startswith("__") and name.endswith("__")


class SplitModule(types.ModuleType):
    """A split module under its old name: each name the modules now holding its names have is
    read, set and deleted there, so that patching ``planar3r.notebook.display_scale`` patches
    :func:`planar3r.ui.environment.display_scale`."""

    #: Each name, by the module that holds it (set once, when the old name is imported).
    _holders: dict[str, types.ModuleType] = {}

    def __init__(self, name: str, parts: tuple[str, ...]) -> None:
        super().__init__(name, f"{name}, split into {' and '.join(parts)} (planar3r._moved).")
        modules = [importlib.import_module(part) for part in parts]
        vars(self)["_holders"] = {attribute: module for module in reversed(modules)
                                  for attribute in vars(module) if not _dunder(attribute)}

    def __getattr__(self, name: str):
        holder = self._holders.get(name)
        if holder is None:
            raise AttributeError(f"module {self.__name__!r} has no attribute {name!r}")
        return getattr(holder, name)

    def __setattr__(self, name: str, value) -> None:
        holder = self._holders.get(name)
        if holder is None:
            super().__setattr__(name, value)
        else:
            setattr(holder, name, value)

    def __delattr__(self, name: str) -> None:
        holder = self._holders.get(name)
        if holder is None:
            super().__delattr__(name)
        else:
            delattr(holder, name)

    def __dir__(self) -> list[str]:
        return sorted({*super().__dir__(), *self._holders})


class OldNameFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds the old names, and loads each as the module that is called so now.

    The module the import machinery makes for the old name is a placeholder: :meth:`exec_module`
    puts the real module (or, for a split one, a :class:`SplitModule`) in its place in
    :data:`sys.modules`, and the machinery returns what it finds there -- the real module keeps
    its own ``__name__`` and ``__spec__``.
    """

    def find_spec(self, fullname: str, path=None,
                  target=None) -> importlib.machinery.ModuleSpec | None:
        if fullname in SPLIT or new_name(fullname) is not None:
            return importlib.util.spec_from_loader(fullname, self)
        return None

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> None:
        return None  # the default module: a placeholder

    def exec_module(self, module: types.ModuleType) -> None:
        old = module.__name__
        new = " or ".join(SPLIT[old]) if old in SPLIT else new_name(old)
        warn_renamed(old, str(new), what="module", skip=_HERE)
        if old in SPLIT:
            split = SplitModule(old, SPLIT[old])
            for attribute in ("__spec__", "__loader__", "__package__"):
                setattr(split, attribute, getattr(module, attribute))
            sys.modules[old] = split
        else:
            sys.modules[old] = importlib.import_module(str(new))


#: The files between an old name's user and the finder: ``from planar3r import live`` goes
#: through the package's ``__getattr__`` and :func:`old_attribute`.
_HERE = (f"{__package__}/_moved.py", f"{__package__}/__init__.py")


def install() -> None:
    """Put the finder of the old names first on :data:`sys.meta_path` (once): before the path
    finder, which would otherwise load ``planar3r.explorers.surface`` a second time, from
    ``planar3r/ui/explorers/surface.py``, once its package is found."""
    if not any(isinstance(finder, OldNameFinder) for finder in sys.meta_path):
        sys.meta_path.insert(0, OldNameFinder())
