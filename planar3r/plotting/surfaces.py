"""A height field ``z = Z(x, y)`` in 3D axes, drawn as one quadrilateral mesh: :class:`HeightField`.

matplotlib's ``Poly3DCollection`` (what ``plot_surface`` makes) keeps a path per cell, makes
them all again at every move and every draw, sorts them by mean depth, and hands the renderer
one path after another. A live figure that moves its surface at every slider step pays for
that per cell. A height field needs none of it. Its cells are drawn as one ``QuadMesh`` (one
call of the renderer), in an order that is right for any view:

- **Why an order of the grid suffices.** Seen from a point ``E``, a line of sight leaves
  ``E`` and goes straight on. Its shadow on the ``(x, y)`` plane leaves ``E``'s shadow and only
  moves away from it, so along a line of sight ``|x - x_E|`` and ``|y - y_E|`` never decrease.
  If a cell hides part of another, the hidden one is farther from ``E`` in both ``x`` and
  ``y`` (or as far). So drawing the cells from far to near along each axis of the grid
  (rows, and columns within a row) draws every cell before those that can hide it: the
  painter's algorithm, exact for a height field, with no sorting.
- **The cells across ``E``.** When ``x_E`` falls inside the grid, the columns on either side
  of it are drawn each from far to near: a line of sight stays on its side, so the two parts
  never hide each other. The column that holds ``x_E`` comes after both, being nearest. The
  same goes for rows. So there are up to nine blocks: the four corner blocks first, then the
  four edge blocks, then the cell under ``E`` (:func:`drawing_order`).
- **A view from infinitely far** (an orthographic projection) has parallel lines of sight: far
  to near is then the direction of the view along each axis.

``E`` (or the view's direction) is read off the axes' projection matrix at every draw
(:func:`viewpoint`), so a view turned with the mouse is drawn right too.

>>> import numpy as np
>>> from matplotlib.figure import Figure
>>> ax = Figure().add_subplot(projection="3d")
>>> x = np.linspace(-1, 1, 5)
>>> field = HeightField(x, x, np.add.outer(x**2, x**2))
>>> ax.add_collection(field, autolim=False) is field
True
>>> field.get_array().shape  # one colour value per cell: its mean height
(4, 4)
"""

from __future__ import annotations

import itertools
from typing import Any, cast

import numpy as np
from matplotlib.collections import QuadMesh
from matplotlib.transforms import IdentityTransform
from mpl_toolkits.mplot3d import proj3d

#: One axis's run of cells to draw: ``(first, stop, step)`` as for ``range``, and whether the
#: run is the cell under the viewpoint (drawn after the runs on either side of it).
Run = tuple[int, int, int, bool]


def viewpoint(M: np.ndarray) -> tuple[str, np.ndarray]:
    """Where a 3D axes' projection ``M`` (4 x 4, data coordinates to the view's homogeneous
    ones, as ``Axes3D.M``) looks from: ``("point", E)`` with ``E`` the eye in data coordinates
    (a perspective view: the point whose image has ``x = y = w = 0``), or ``("direction", d)``
    with ``d`` the direction of the lines of sight, away from the viewer (an orthographic view:
    the view's depth grows along ``d``).

    >>> M = np.diag([1.0, 1.0, 1.0, 1.0])  # looking down z, from z = -inf
    >>> viewpoint(M)[0], viewpoint(M)[1].tolist()
    ('direction', [0.0, 0.0, 1.0])
    >>> M = np.array([[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 5]])
    >>> kind, E = viewpoint(M)  # a perspective: w = z + 5
    >>> kind, E.tolist()
    ('point', [0.0, 0.0, -5.0])
    """
    M = np.asarray(M, dtype=float)
    rows = M[[0, 1, 3]]
    w = M[3, :3]
    if np.abs(w).max() > 0:
        return "point", np.linalg.solve(rows[:, :3], -rows[:, 3])
    d = np.cross(M[0, :3], M[1, :3])
    return "direction", d if d @ M[2, :3] >= 0 else -d


def axis_runs(nodes: np.ndarray, eye: float) -> list[Run]:
    """The cells between consecutive ``nodes`` (increasing, n of them: n - 1 cells) in runs
    from far to near as seen from ``eye`` along this axis (``-inf``/``+inf``: from beyond the
    first/last node): the cells on each side of ``eye`` towards it, then the cell holding it.

    >>> axis_runs(np.arange(5.0), -np.inf)  # the eye before node 0: the last cell is farthest
    [(3, -1, -1, False)]
    >>> axis_runs(np.arange(5.0), 2.5)  # cells 0, 1 then 3, then cell 2 (under the eye)
    [(0, 2, 1, False), (3, 2, -1, False), (2, 3, 1, True)]
    """
    cells = len(nodes) - 1
    if not eye > nodes[0]:
        return [(cells - 1, -1, -1, False)]
    if not eye < nodes[-1]:
        return [(0, cells, 1, False)]
    k = int(np.searchsorted(nodes, eye, side="right")) - 1  # nodes[k] <= eye < nodes[k + 1]
    runs: list[Run] = []
    if k > 0:
        runs.append((0, k, 1, False))
    if k < cells - 1:
        runs.append((cells - 1, k, -1, False))
    runs.append((k, k + 1, 1, True))
    return runs


def drawing_order(x: np.ndarray, y: np.ndarray, kind: str, where: np.ndarray) -> list[
        tuple[Run, Run]]:
    """The blocks of a grid's cells (a run of rows, ``y``; a run of columns, ``x``), in the order
    to draw them seen from :func:`viewpoint`'s ``(kind, where)``: the blocks beside the viewpoint
    on both axes first, those under it on one axis next, the one under it on both last.

    >>> x = np.arange(4.0)
    >>> [(r[:3], c[:3]) for r, c in drawing_order(x, x, "direction", np.array([1.0, -1.0, 0]))]
    [((0, 3, 1), (2, -1, -1))]
    """
    if kind == "point":
        eye_x, eye_y = float(where[0]), float(where[1])
    else:  # lines of sight along where: far is where they go
        eye_x = -np.inf if where[0] >= 0 else np.inf
        eye_y = -np.inf if where[1] >= 0 else np.inf
    blocks = itertools.product(axis_runs(y, eye_y), axis_runs(x, eye_x))
    return sorted(blocks, key=lambda block: block[0][3] + block[1][3])


def run_slices(run: Run) -> tuple[slice, slice]:
    """The cells of a :func:`axis_runs` run and their nodes (one more), as slices of an axis,
    in the run's order.

    >>> np.arange(6)[run_slices((3, -1, -1, False))[1]].tolist()  # cells 3, 2, 1, 0: nodes 4..0
    [4, 3, 2, 1, 0]
    >>> [np.arange(6)[s].tolist() for s in run_slices((3, 1, -1, False))]
    [[3, 2], [4, 3, 2]]
    """
    first, stop, step, _ = run
    if step > 0:
        return slice(first, stop), slice(first, stop + 1)
    end = stop if stop >= 0 else None
    return slice(first, end, -1), slice(first + 1, end, -1)


class HeightField(QuadMesh):
    """The surface ``z = Z(x, y)`` over the grid ``x`` (columns) by ``y`` (rows) in 3D axes,
    each cell coloured by its mean height (``cmap``, ``norm``: a colour value per cell, as
    ``get_array()`` and ``set_array`` give and take, shape ``(ny - 1, nx - 1)``), drawn far to
    near (this module's docstring). Added with ``ax.add_collection(field, autolim=False)``;
    :meth:`set_heights` moves it.

    Parameters
    ----------
    x : array_like, shape (nx,)
        Increasing.
    y : array_like, shape (ny,)
        Increasing.
    Z : array_like, shape (ny, nx)
        ``Z[i, j]`` at ``(x[j], y[i])`` (matplotlib's layout).
    **style
        To ``QuadMesh`` (``cmap``, ``norm``, ``zorder``...); by default no edges and no
        antialiasing, as a live surface draws them.
    """

    def __init__(self, x, y, Z, **style: Any) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        if self.x.ndim != 1 or self.y.ndim != 1 or len(self.x) < 2 or len(self.y) < 2:
            raise ValueError(f"x and y must be 1-D with 2 nodes or more, got shapes "
                             f"{self.x.shape} and {self.y.shape}")
        if not (np.all(np.diff(self.x) > 0) and np.all(np.diff(self.y) > 0)):
            raise ValueError("x and y must be increasing")
        style = {"linewidths": 0, "edgecolors": "none", "antialiased": False} | dict(style)
        #: Whether the cells' edges are antialiased (QuadMesh keeps it apart from a
        #: collection's ``get_antialiased``).
        self.antialiased_cells = bool(style["antialiased"])
        super().__init__(np.zeros((len(self.y), len(self.x), 2)), **cast(Any, style))
        self.X, self.Y = np.meshgrid(self.x, self.y)
        self.Z = np.zeros_like(self.X)
        self.set_heights(Z)

    def set_heights(self, Z) -> None:
        """Move the surface to the heights ``Z`` (shape ``(ny, nx)``), each cell's colour value
        its mean height."""
        Z = np.asarray(Z, dtype=float)
        if Z.shape != self.X.shape:
            raise ValueError(f"Z must have shape {self.X.shape} (ny, nx), got {Z.shape}")
        self.Z = Z
        self.set_array((Z[:-1, :-1] + Z[:-1, 1:] + Z[1:, 1:] + Z[1:, :-1]) / 4)
        self.stale = True

    def nodes(self) -> np.ndarray:
        """The surface's nodes in data coordinates, shape ``(ny, nx, 3)``: ``(x, y, Z)``."""
        return np.stack([self.X, self.Y, self.Z], axis=-1)

    def projection(self) -> np.ndarray:
        """The projection of the 3D axes holding the surface (``Axes3D.M``, 4 x 4), as their
        last draw set it."""
        M = getattr(self.axes, "M", None)
        if M is None:
            raise ValueError("a HeightField is drawn in 3D axes (projection='3d'), once they "
                             "have been drawn")
        return np.asarray(M)

    def do_3d_projection(self) -> float:
        """Project the nodes with the axes' current view (mplot3d calls it before a draw, as
        for its own collections); returns the least depth, as mplot3d's artists do."""
        xs, ys, zs = proj3d.proj_transform(self.X.ravel(), self.Y.ravel(), self.Z.ravel(),
                                           self.projection())
        coordinates = cast(np.ndarray, self.get_coordinates())  # the mesh's own: in place
        coordinates[..., 0] = xs.reshape(self.X.shape)
        coordinates[..., 1] = ys.reshape(self.X.shape)
        return float(np.min(zs)) if len(zs) else np.nan

    def draw(self, renderer) -> None:
        """The cells in the blocks of :func:`drawing_order`, each block one ``draw_quad_mesh``
        of its rows and columns from far to near."""
        if not self.get_visible():
            return
        renderer.open_group(type(self).__name__, self.get_gid())
        self.update_scalarmappable()
        rows, columns = len(self.y) - 1, len(self.x) - 1
        faces = np.asarray(self.get_facecolor()).reshape(rows, columns, 4)
        edges = np.asarray(self.get_edgecolor()).reshape(-1, 4)
        coordinates = np.asarray(self.get_coordinates())
        gc = renderer.new_gc()
        gc.set_snap(self.get_snap())
        if self.get_clip_on():
            gc.set_clip_rectangle(self.get_clip_box())
            gc.set_clip_path(self.get_clip_path())
        gc.set_linewidth(float(np.ravel(self.get_linewidth())[0]))
        transform = self.get_transform().frozen()
        offsets, no_offset = np.zeros((1, 2)), IdentityTransform()
        for rows_run, columns_run in drawing_order(self.x, self.y,
                                                   *viewpoint(self.projection())):
            row_cells, row_nodes = run_slices(rows_run)
            column_cells, column_nodes = run_slices(columns_run)
            block = np.ascontiguousarray(coordinates[row_nodes, column_nodes])
            colours = np.ascontiguousarray(faces[row_cells, column_cells]).reshape(-1, 4)
            block_edges = edges if len(edges) <= 1 else np.ascontiguousarray(
                edges.reshape(rows, columns, 4)[row_cells, column_cells]).reshape(-1, 4)
            renderer.draw_quad_mesh(gc, transform, block.shape[1] - 1, block.shape[0] - 1,
                                    block, offsets, no_offset, colours,
                                    self.antialiased_cells, block_edges)
        gc.restore()
        renderer.close_group(type(self).__name__)
        self.stale = False
