"""``HeightField``: a height field drawn as one mesh, far to near, against brute force.

Each cell is drawn in a colour of its own; at every pixel well inside a convex cell's picture,
the cell drawn on top must be the nearest of the cells whose picture covers that pixel, found by
testing every cell (depth interpolated over the two triangles of its picture) -- from views
that put the eye beyond the grid, above a row or column of it, right above it, and from
infinitely far (orthographic). Drawn in the reverse order, or without splitting the grid at
the eye, the same check finds hundreds of wrong pixels in some of these views."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import ListedColormap, Normalize
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import proj3d

from planar3r.plotting.surfaces import HeightField, axis_runs, drawing_order, viewpoint

#: Nodes per axis of the test surface, and how far inside a cell's picture (px) a pixel must be
#: to be judged (the rasteriser's choice at an edge is not the order's).
NODES = 11
MARGIN = 1.5


def bumps(x, y):
    """Two peaks and a pit: cells hide one another from most views."""
    X, Y = np.meshgrid(x, y)
    return (np.exp(-((X - 0.3) ** 2 + (Y - 0.2) ** 2) * 6) * 1.2
            + np.exp(-((X + 0.4) ** 2 + (Y + 0.3) ** 2) * 5) * 0.9
            - np.exp(-((X + 0.2) ** 2 + (Y - 0.5) ** 2) * 8) * 0.6)


def unique_colours(n: int) -> ListedColormap:
    """``n`` colours told apart exactly in 8-bit RGB: cell k is (k % 64, k // 64, 1) * 4 / 255."""
    k = np.arange(n)
    return ListedColormap(np.column_stack([(k % 64) * 4, (k // 64) * 4, np.full(n, 200)]) / 255)


def drawn_cells(elev, azim, proj):
    """The cell index each pixel shows (-1: none), and the truth by brute force (-1: not
    judged)."""
    x = y = np.linspace(-1, 1, NODES)
    Z = bumps(x, y)
    cells = (NODES - 1) ** 2
    fig = Figure(figsize=(3.2, 3.2), dpi=100)
    FigureCanvasAgg(fig)
    kind, _, focal = proj.partition(":")  # "persp:0.2": a wide angle, the eye close
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    ax.set_proj_type(kind, **({"focal_length": float(focal)} if focal else {}))
    ax.set_position((0, 0, 1, 1))
    ax.set_axis_off()
    ax.view_init(elev=elev, azim=azim)
    ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-0.7, 1.3))
    field = HeightField(x, y, Z, cmap=unique_colours(cells), norm=Normalize(-0.5, cells - 0.5))
    field.set_array(np.arange(cells, dtype=float).reshape(NODES - 1, NODES - 1))
    ax.add_collection(field, autolim=False)
    fig.canvas.draw()
    rgba = np.asarray(fig.canvas.buffer_rgba()).astype(int)
    height, width = rgba.shape[:2]
    shown = np.where(rgba[..., 2] == 200, rgba[..., 0] // 4 + 64 * (rgba[..., 1] // 4), -1)
    shown = shown[::-1]  # rows from the bottom, as display coordinates

    # brute force: every cell's picture as two triangles, depth interpolated over them
    xs, ys, zs = proj3d.proj_transform(field.X.ravel(), field.Y.ravel(), Z.ravel(), ax.M)
    screen = ax.transData.transform(np.column_stack([xs, ys])).reshape(NODES, NODES, 2)
    depth = zs.reshape(NODES, NODES)
    px, py = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    best = np.full((height, width), np.inf)
    winner = np.full((height, width), -1)
    inside_margin = np.zeros((height, width), bool)
    near_an_edge = np.zeros((height, width), bool)
    for i in range(NODES - 1):
        for j in range(NODES - 1):
            corners = [(i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j)]
            # a cell whose picture is not convex (folded, seen edge-on) is filled as its
            # outline, not as the two triangles: its pixels are not judged
            p = np.array([screen[c] for c in corners])
            e = np.roll(p, -1, axis=0) - p
            turns = e[:, 0] * np.roll(e, -1, axis=0)[:, 1] - e[:, 1] * np.roll(e, -1, axis=0)[:, 0]
            convex = bool(np.all(turns > 0) or np.all(turns < 0))
            for tri in ((0, 1, 2), (0, 2, 3)):
                (ax_, ay), (bx, by), (cx, cy) = (screen[corners[t]] for t in tri)
                area = (bx - ax_) * (cy - ay) - (cx - ax_) * (by - ay)
                if abs(area) < 1e-9:
                    continue
                w0 = ((bx - px) * (cy - py) - (cx - px) * (by - py)) / area
                w1 = ((cx - px) * (ay - py) - (ax_ - px) * (cy - py)) / area
                w2 = 1 - w0 - w1
                # distance (px) from each edge: barycentric weight x twice the area / edge
                edges = [np.hypot(cx - bx, cy - by), np.hypot(ax_ - cx, ay - cy),
                         np.hypot(bx - ax_, by - ay)]
                dist = np.min([w * abs(area) / e for w, e in zip((w0, w1, w2), edges,
                                                                 strict=True)], axis=0)
                covered = dist > 0
                d = sum(w * depth[corners[t]] for w, t in zip((w0, w1, w2), tri, strict=True))
                near_an_edge |= np.abs(dist) < MARGIN
                nearer = covered & (d < best)
                best[nearer] = d[nearer]
                winner[nearer] = i * (NODES - 1) + j
                inside_margin[nearer] = (dist[nearer] >= MARGIN) & convex
    judged = inside_margin & ~near_an_edge
    return shown, np.where(judged, winner, -1)


#: (elevation, azimuth in deg, projection): the explorers' view; eyes above a column or a row of
#: the grid, far and near ("persp:0.2": a focal length of 0.2, a wide angle; there an order
#: that does not split the grid at the eye gets pixels wrong); right above; from below; from
#: infinitely far.
VIEWS = [(30, -60, "persp"), (30, -60, "ortho"), (25, 0, "persp"), (25, 90, "persp"),
         (40, 0, "persp:0.2"), (55, 0, "persp:0.15"), (35, -90, "persp:0.25"),
         (60, 135, "persp"), (89, 10, "persp"), (15, -170, "ortho"), (-25, 40, "persp")]


@pytest.mark.parametrize(("elev", "azim", "proj"), VIEWS)
def test_every_pixel_shows_the_nearest_cell_over_it(elev, azim, proj):
    shown, truth = drawn_cells(elev, azim, proj)
    judged = truth >= 0
    assert judged.sum() > 2000, "too few pixels judged: the test sees nothing"
    wrong = judged & (shown != truth)
    assert not wrong.any(), (
        f"{wrong.sum()} of {judged.sum()} pixels show a cell that another, nearer one covers")


def test_a_perspectives_eye_and_an_orthographic_views_direction_come_from_the_projection():
    fig = Figure()
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d")
    ax.view_init(elev=30, azim=-60)
    fig.canvas.draw()
    kind, eye = viewpoint(ax.M)
    assert kind == "point"
    # the eye's image is at infinity: x = y = w = 0 in the view's homogeneous coordinates
    image = ax.M @ np.r_[eye, 1.0]
    assert np.allclose(image[[0, 1, 3]], 0, atol=1e-9 * np.abs(ax.M).max())
    # seen from azimuth -60 deg, elevation 30 deg: beyond +x, -y, above
    assert eye[0] > 0 > eye[1] and eye[2] > 0
    ax.set_proj_type("ortho")
    fig.canvas.draw()
    kind, direction = viewpoint(ax.M)
    assert kind == "direction"
    # towards -x, +y, down: away from the viewer; the depth grows along it
    assert direction[0] < 0 < direction[1] and direction[2] < 0
    assert ax.M[2, :3] @ direction > 0


def test_runs_cover_every_cell_once_and_blocks_end_under_the_eye():
    nodes = np.linspace(0, 1, 8)
    for eye in (-np.inf, -1.0, 0.0, 0.3, 0.5, 1.0, 2.0, np.inf):
        cells = [k for first, stop, step, _ in axis_runs(nodes, eye)
                 for k in range(first, stop, step)]
        assert sorted(cells) == list(range(7)), eye
    blocks = drawing_order(nodes, nodes, "point", np.array([0.3, 0.6, 5.0]))
    assert len(blocks) == 9 and blocks[-1][0][3] and blocks[-1][1][3]
    under = [rows[3] + columns[3] for rows, columns in blocks]
    assert under == sorted(under)


def test_bad_grids_are_refused():
    with pytest.raises(ValueError, match="increasing"):
        HeightField([0, 2, 1], [0, 1], np.zeros((2, 3)))
    with pytest.raises(ValueError, match="shape"):
        HeightField([0, 1, 2], [0, 1], np.zeros((3, 2)))
