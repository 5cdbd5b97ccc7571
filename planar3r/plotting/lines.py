"""Long polylines drawn as matplotlib draws a line: :class:`SimplifiedLines`.

A ``LineCollection`` hands all its paths to the renderer in one call
(``draw_path_collection``), which strokes every vertex of every path. A ``Line2D`` is drawn by
``draw_path``, which first *simplifies* a long path (``rcParams["path.simplify"]``): vertices
that stay within ``rcParams["path.simplify_threshold"]`` of a pixel (1/9 by default) of the
line through their neighbours are left out, a change no one can see. The level curves of 03's
live figure are 30 long paths of about 1150 vertices each (150 to 1800), where the curves cross
the lines of the exam's grid, about a pixel apart (a median of 0.8 px at ``SCALE`` 1, 1.0 at
1.5): drawn path by path, simplified, they take about a quarter less of Agg's time (7.8 against
10.3 ms at ``SCALE`` 1.5, 6.7 against 9.3 at 1).

>>> import numpy as np
>>> from matplotlib.figure import Figure
>>> from matplotlib.backends.backend_agg import FigureCanvasAgg
>>> fig = Figure()
>>> ax = fig.add_subplot()
>>> t = np.linspace(0, 2 * np.pi, 400)
>>> lines = ax.add_collection(SimplifiedLines([np.c_[np.cos(t), np.sin(t)]], colors="k"))
>>> ax.set(xlim=(-1.2, 1.2), ylim=(-1.2, 1.2))
[(-1.2, 1.2), (-1.2, 1.2)]
>>> FigureCanvasAgg(fig).draw()
"""

from __future__ import annotations

from typing import Any, cast

import numpy as np
from matplotlib import artist
from matplotlib.collections import LineCollection


class SimplifiedLines(LineCollection):
    """A ``LineCollection`` whose paths are each drawn by the renderer's ``draw_path``, with
    matplotlib's path simplification, as a ``Line2D``'s are: its colours (or colour map),
    widths, antialiasing, cap and join styles, clipping and snapping as the collection's.
    What a path-by-path draw would not honour the same way -- dashes, offsets or per-path
    transforms, hatches, path effects, a sketch, links -- is drawn by ``LineCollection`` itself."""

    def _drawn_as_a_collection(self) -> bool:
        styles = cast("list[tuple[float, Any]]", self.get_linestyle())  # (offset, dashes)
        return (any(dashes is not None for _, dashes in styles)
                or bool(np.any(np.asarray(self.get_offsets()) != 0))
                or len(self.get_transforms()) > 0
                or self.get_hatch() is not None
                or bool(self.get_path_effects()) or self.get_sketch_params() is not None
                or any(url is not None for url in self.get_urls()))

    @artist.allow_rasterization
    def draw(self, renderer) -> None:
        if not self.get_visible():
            return
        if self._drawn_as_a_collection():
            super().draw(renderer)
            return
        renderer.open_group(self.__class__.__name__, self.get_gid())
        self.update_scalarmappable()
        colors = self.get_edgecolor()
        widths = np.atleast_1d(np.asarray(self.get_linewidth(), dtype=float))  # points
        smooth = np.atleast_1d(np.asarray(self.get_antialiased(), dtype=bool))
        transform = self.get_transform()
        gc = renderer.new_gc()
        if self.get_clip_on():  # as Artist clips a renderer's drawing
            if self.get_clip_box() is not None:
                gc.set_clip_rectangle(self.get_clip_box())
            gc.set_clip_path(self.get_clip_path())
        gc.set_snap(self.get_snap())
        if self.get_joinstyle():
            gc.set_joinstyle(self.get_joinstyle())
        if self.get_capstyle():
            gc.set_capstyle(self.get_capstyle())
        for k, path in enumerate(self.get_paths() if len(colors) else []):
            gc.set_foreground(colors[k % len(colors)], isRGBA=True)
            gc.set_linewidth(float(widths[k % len(widths)]))
            gc.set_antialiased(bool(smooth[k % len(smooth)]))
            renderer.draw_path(gc, path, transform)
        gc.restore()
        renderer.close_group(self.__class__.__name__)
        self.stale = False
