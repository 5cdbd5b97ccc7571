"""The notebooks' interactive sections, one module per notebook, each an
:class:`planar3r.ui.live.Explorer`:

- :mod:`planar3r.ui.explorers.workspaces` (01): link-length sliders redraw both workspaces;
- :mod:`planar3r.ui.explorers.singularities` (02): joint sliders move the arm and its ellipse;
- :mod:`planar3r.ui.explorers.surface` (03): the H surface, contours and optimum, live;
- :mod:`planar3r.ui.explorers.trajectory` (04): bound sliders replan the minimum-time motion.

They live in the package, not in the notebooks, so that the benchmark and the tests call the
same callbacks the sliders do. :mod:`planar3r.ui.collection` says which notebook shows which.
"""

from __future__ import annotations

from ..collection import NOTEBOOKS

#: Each explorer class by name (from :mod:`planar3r.ui.collection`): ``from planar3r.ui.explorers
#: import TrajectoryExplorer`` works too, and imports only that explorer's module.
_BY_NAME = {entry.explorer.split(":")[1]: entry for entry in NOTEBOOKS}

__all__ = list(_BY_NAME)


def __getattr__(name: str):
    if name in _BY_NAME:
        return _BY_NAME[name].explorer_class()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
