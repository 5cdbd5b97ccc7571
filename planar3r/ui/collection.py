"""The collection: its notebooks, in the exam's order, each with its explorer and README picture.

One registry, read by everything that goes over the notebooks -- the benchmark
(``benchmarks/sliders.py``), the browser tests, ``make present NB=..`` (through the file
name), the README's pictures (:mod:`planar3r.figures`) and :mod:`planar3r.ui.explorers` -- so that a
fifth notebook is registered here, once.

>>> [n.number for n in NOTEBOOKS]
['01', '02', '03', '04']
>>> notebook("03").explorer_class().__name__
'SurfaceExplorer'
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass


@dataclass(frozen=True)
class Notebook:
    """One notebook of the collection.

    Attributes
    ----------
    number : str
        ``'01'``, ``'02'``, ...: its place in the exam's order (``make present NB=01``).
    filename : str
        The file in ``notebooks/``.
    topic : str
        What it covers, in a few words.
    explorer : str
        Its interactive section, ``module:Class`` in :mod:`planar3r.ui.explorers`.
    picture : str
        Its picture in the README, a file in ``docs/``.
    """

    number: str
    filename: str
    topic: str
    explorer: str
    picture: str

    def explorer_class(self) -> type:
        """The explorer's class (imported on demand: it needs ipywidgets and ipympl)."""
        module, name = self.explorer.split(":")
        return getattr(importlib.import_module(f"{__package__}.explorers.{module}"), name)


#: The notebooks, in order.
NOTEBOOKS = (
    Notebook("01", "01_workspaces.ipynb", "workspaces", "workspaces:WorkspaceExplorer",
             "01_workspaces.png"),
    Notebook("02", "02_singularities.ipynb", "singularities and manipulability",
             "singularities:SingularityExplorer", "02_singularities.png"),
    Notebook("03", "03_manipulability_surface.ipynb", "the manipulability surface",
             "surface:SurfaceExplorer", "03_manipulability.png"),
    Notebook("04", "04_minimum_time_trajectory.ipynb", "the minimum-time trajectory",
             "trajectory:TrajectoryExplorer", "04_profiles.png"),
)


def notebook(number: str) -> Notebook:
    """The notebook numbered ``number`` (``'01'``...), or a ``ValueError`` listing them."""
    for entry in NOTEBOOKS:
        if entry.number == number:
            return entry
    raise ValueError(f"number must be one of {', '.join(n.number for n in NOTEBOOKS)}, "
                     f"got {number!r}")
