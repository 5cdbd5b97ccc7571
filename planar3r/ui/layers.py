"""A live figure drawn in layers, so that a change redraws only what it can have changed
(:class:`LayeredCanvas`, which an :class:`planar3r.ui.live.Explorer` holds):

- layer 0, the static picture: axes, ticks, labels, legends -- every artist not registered with
  :meth:`LayeredCanvas.animate`, drawn by a full draw of the figure;
- layers 1, 2, ...: the artists registered with ``animate(..., layer=k)``, drawn in that order
  over the layers below; e.g. an H map that only the link lengths change (layer 1) under an arm
  that every joint slider moves (layer 2). One layer is enough for most figures.

After each full draw the picture below every layer is cached. A change names the lowest layer it
can have altered (:meth:`~LayeredCanvas.redraw`): the cached picture below that layer is restored,
that layer and the ones above are drawn over it, and the result is blitted. Layer 0 redraws the
whole figure, and so does a change that calls :meth:`~LayeredCanvas.request_full_redraw`;
:meth:`~LayeredCanvas.redraw_background` redraws a few static artists only into the cached
picture (one panel whose axis limits moved, say), and :meth:`~LayeredCanvas.redraw_axes` works
out which: the axes whose limits moved, over blanks of what they covered and will cover, and
every other axes, legend or text of the figure that a blank reaches, 3D axes included
(:func:`extent`). Measuring an axes costs about as much as drawing it, so the extents are kept
from change to change and measured again only after a full draw, for the axes whose limits moved,
and for an artist a change draws again itself. While the figure is saved (``savefig``), which
draws every artist, nothing is cached.

The picture below a layer is cached only over the box the artists of that layer and the ones
above can draw into (:meth:`LayeredCanvas.reach`): an artist clipped to its axes (most of them)
draws within its clip box; an unclipped text or line is given room around where it is (a text
the figure's width, a line its axes too); anything else, the whole figure. Outside that box the
canvas keeps the picture below as it is. A change after which an animated artist would draw
outside its layer's box is drawn in full instead (and the boxes made again). In the collection's
explorers a layer's cache (4 to 6 MB for the whole figure at ``SCALE`` 1.5) covers 16 to 90 % of
the figure.

The canvas must keep a copy of its pixels (``copy_from_bbox``, ``restore_region``): Agg's does,
and so do ipympl's and every interactive backend's.

>>> from matplotlib.backends.backend_agg import FigureCanvasAgg
>>> from matplotlib.figure import Figure
>>> fig = Figure(figsize=(2, 1.5), dpi=50)
>>> canvas = FigureCanvasAgg(fig)
>>> drawing = LayeredCanvas(fig)
>>> (line,) = fig.subplots().plot([0, 1], [0, 1])
>>> drawing.animate(line)  # layer 1, over the static axes
>>> canvas.draw()  # a full draw caches the axes without the line, then draws the line
>>> drawing.begin()  # a change starts...
>>> line.set_ydata([1, 0])
>>> drawing.redraw(lowest=1)  # ...and ends: the cached axes, the line over them, blitted
True
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Protocol, runtime_checkable

import numpy as np
from matplotlib.artist import Artist
from matplotlib.backend_bases import RendererBase
from matplotlib.figure import Figure
from matplotlib.transforms import Bbox, BboxBase

#: How far a blank of :meth:`LayeredCanvas.redraw_axes` reaches beyond the boxes, px: the
#: antialiased edge of a line on a box's border (a spine of 1.3 px at 121 dpi) spills into the
#: next pixel column.
BLANK_PAD = 2.0
#: The room an unclipped text is given above and below where it is, px, within its layer's
#: cached box (:meth:`LayeredCanvas.reach`); across, it has the figure's width.
TEXT_ROOM = 4.0


@runtime_checkable
class PixelCanvas(Protocol):
    """What a :class:`LayeredCanvas` asks of its figure's canvas: a renderer to measure with,
    a copy of its pixels to keep and put back, a blit. Agg's canvas has it all, and so have
    ipympl's and every interactive backend's (a canvas that only draws, such as a PDF's, has
    not)."""

    def draw(self) -> None: ...

    def blit(self, bbox: BboxBase | None = None) -> None: ...

    def get_renderer(self) -> RendererBase: ...

    def copy_from_bbox(self, bbox: BboxBase) -> object: ...

    def restore_region(self, region: object) -> None: ...


class LayeredCanvas:
    """A figure's artists in layers, the picture below each layer cached after every full draw,
    and the redraw of a change from its lowest layer up (see the module's docstring).

    Parameters
    ----------
    fig : Figure
        The figure, on its canvas already (its draw events are listened to from now on).
    """

    def __init__(self, fig: Figure) -> None:
        self.fig = fig
        self._layers: dict[int, list[Artist]] = {}  # the animated artists, by layer
        self._backgrounds: dict[int, object] = {}  # the picture below each layer
        self._reach: dict[int, Bbox] = {}  # the box each cached picture covers (reach)
        self._full_redraw = False
        self._background_patch: list[Artist] = []
        # The extents of static artists as the cached picture shows them (measuring a figure's
        # axes costs about as much as drawing one): forgotten at every full draw, and for the
        # artists a change draws again itself (redraw_background); those of the axes this
        # change draws again (axes_patch), kept once it is drawn.
        self._extents: dict[Artist, Bbox] = {}
        self._measured: dict[Artist, Bbox] = {}
        self._vouched: list[Artist] = []  # from axes_patch, not yet in redraw_background
        self._checked_canvas: PixelCanvas | None = None  # fig.canvas, once it is checked
        fig.canvas.mpl_connect("draw_event", self._on_draw)

    # -- what a figure's owner calls once --------------------------------------------------
    def animate(self, *artists: Artist, layer: int = 1) -> None:
        """Register artists that change, in ``layer`` (>= 1): left out of a full draw of the
        figure and drawn, in the order registered, over the cached picture of the layers below
        whenever a change alters this layer or one below it."""
        if layer < 1:
            raise ValueError(f"layer must be 1 or more (0 is the static picture), got {layer}")
        for artist in artists:
            artist.set_animated(True)
            self._layers.setdefault(layer, []).append(artist)

    def replace(self, old: Artist, new: Artist) -> None:
        """Put ``new`` in ``old``'s place, in its layer (a legend made anew)."""
        for artists in self._layers.values():
            if old in artists:
                artists[artists.index(old)] = new
                new.set_animated(True)
        self._extents.pop(old, None)

    @property
    def numbers(self) -> list[int]:
        """The layers that hold artists, ascending."""
        return sorted(self._layers)

    # -- what a change calls -----------------------------------------------------------------
    def begin(self, full: bool = False) -> None:
        """A change starts: nothing is asked yet but, with ``full``, a full redraw."""
        self._full_redraw = full
        self._background_patch = []
        self._measured, self._vouched = {}, []

    def request_full_redraw(self) -> None:
        """This change redraws the whole figure, whatever the layers it alters."""
        self._full_redraw = True

    def redraw_background(self, *artists: Artist) -> None:
        """Draw these static (layer 0) artists again, in this order, into the cached picture
        below the animated layers, which are then all redrawn: cheaper than a full redraw when a
        change alters one panel. They must cover what they change (e.g. a rectangle of the
        figure's colour blanking the panel, then its axes). Nothing is done when the change
        redraws the whole figure anyway."""
        for artist in artists:
            if artist in self._vouched:  # measured by axes_patch
                self._vouched.remove(artist)
            else:  # changed, maybe: measured again when needed
                self._extents.pop(artist, None)
                self._measured.pop(artist, None)
        self._background_patch.extend(artists)

    def axes_extents(self, axes: Iterable) -> dict | None:
        """Pixel boxes of ``axes`` with all they draw (:func:`extent`) as the cached picture
        shows them, to pass to :meth:`redraw_axes` after their limits change; ``None`` before
        the first draw (then nothing needs patching)."""
        if not self._backgrounds:
            return None
        return {axis: self._extent(axis) for axis in axes}

    def axes_patch(self, changed: Iterable, before: dict | None) -> list[Artist]:
        """What :meth:`redraw_axes` draws again, in order: blanks of the figure's colour over
        what the axes ``changed`` covered (``before``, from :meth:`axes_extents`) and will
        cover, then those axes and every other axes, legend or text of the figure whose box a
        blank reaches, in the order a full draw draws them; nothing when ``before`` is
        ``None``."""
        from matplotlib.patches import Rectangle
        from matplotlib.transforms import IdentityTransform

        if before is None:
            return []
        fig = self.fig
        renderer = self._canvas.get_renderer()
        changed = list(changed)
        for axis in changed:  # as they will be drawn
            self._measured[axis] = extent(axis, renderer)
        drawn = [*fig.axes,  # axes drawn without axis lines too (a legend's)
                 *(a for a in (*fig.legends, *fig.texts) if not a.get_animated())]
        boxes = {artist: self._measured[artist] if artist in self._measured
                 else self._extent(artist) for artist in drawn if artist.get_visible()}
        todo = [axis for axis in changed if axis in boxes]
        areas = [Bbox.union([before.get(a, boxes[a]), boxes[a]]).padded(BLANK_PAD) for a in todo]
        grown = True
        while grown:  # the artists that a blank reaches are drawn again too
            grown = False
            for artist, box in boxes.items():
                if artist not in todo and any(box.overlaps(area) for area in areas):
                    todo.append(artist)
                    areas.append(Bbox.union([before.get(artist, box), box]).padded(BLANK_PAD))
                    grown = True
        blanks = []
        for area in areas:
            blank = Rectangle((area.x0, area.y0), area.width, area.height,
                              transform=IdentityTransform(), facecolor=fig.get_facecolor(),
                              edgecolor="none")
            blank.set_figure(fig)
            blanks.append(blank)
        children = fig.get_children()  # a full draw: by zorder, then in this order
        todo.sort(key=lambda artist: (artist.get_zorder(), children.index(artist)))
        self._vouched = [*blanks, *todo]
        return [*blanks, *todo]

    def redraw_axes(self, changed: Iterable, before: dict | None) -> None:
        """The limits of the axes ``changed`` moved (their extents ``before`` from
        :meth:`axes_extents`): blank what they covered and will cover, and draw them again into
        the cached static picture -- with every other axes, legend or text whose box a blank
        reaches (:meth:`axes_patch`) -- instead of redrawing the whole figure
        (:meth:`redraw_background`)."""
        self.redraw_background(*self.axes_patch(changed, before))

    def redraw(self, lowest: int | None = None) -> bool:
        """The change ends: draw from layer ``lowest`` up (default: the top layer), over the
        cached picture below it, and blit; or draw the whole figure -- when ``lowest`` is 0, a
        full redraw was requested, or nothing is cached yet. Whether it was blitted."""
        numbers = self.numbers
        if lowest is None:
            lowest = numbers[-1] if numbers else 0
        if self._background_patch and numbers:
            lowest = min(lowest, numbers[0])
        redrawn = [n for n in numbers if n >= lowest] or numbers[-1:]
        canvas = self._canvas
        if (self._full_redraw or lowest < 1 or not redrawn
                or redrawn[0] not in self._backgrounds or not self._within_reach(redrawn)):
            canvas.draw()  # caches the backgrounds again (_on_draw)
            return False
        canvas.restore_region(self._backgrounds[redrawn[0]])
        if self._background_patch:
            for artist in self._background_patch:
                self.fig.draw_artist(artist)
            self._backgrounds[redrawn[0]] = canvas.copy_from_bbox(self._reach[redrawn[0]])
            self._extents.update(self._measured)
        self._draw_layers(redrawn)
        canvas.blit(self.fig.bbox)
        return True

    # -- plumbing ----------------------------------------------------------------------------
    @property
    def _canvas(self) -> PixelCanvas:
        """The figure's canvas, which must keep a copy of its pixels (:class:`PixelCanvas`)."""
        canvas, checked = self.fig.canvas, self._checked_canvas
        if checked is None or canvas is not checked:  # (once per canvas: a slow isinstance)
            if not isinstance(canvas, PixelCanvas):
                raise TypeError(f"the figure's canvas ({type(canvas).__name__}) does not keep "
                                f"a copy of its pixels (copy_from_bbox, restore_region): draw "
                                f"the figure on Agg's, ipympl's or an interactive backend's")
            checked = self._checked_canvas = canvas
        return checked

    def _extent(self, artist: Artist) -> Bbox:
        """The extent of a static ``artist`` as the cached picture shows it."""
        if artist not in self._extents:
            self._extents[artist] = extent(artist, self._canvas.get_renderer())
        return self._extents[artist]

    def _draw_layers(self, numbers: list[int]) -> None:
        """Draw the layers ``numbers`` (ascending) over the canvas, caching the picture below
        each of them but the first (that one is cached already, or being restored)."""
        canvas = self._canvas
        for k, number in enumerate(numbers):
            if k:
                self._backgrounds[number] = canvas.copy_from_bbox(self._reach[number])
            for artist in self._layers[number]:
                if not artist.get_visible():
                    continue
                # 3D collections and patches (mplot3d) are projected by their axes' draw,
                # which a blit skips: project them with the current view first.
                project = getattr(artist, "do_3d_projection", None)
                if project is not None:
                    project()
                self.fig.draw_artist(artist)

    def _on_draw(self, event) -> None:
        """After a full draw (layer 0): cache the picture below each layer and draw it."""
        if self.fig.canvas.is_saving():
            return  # savefig draws animated artists itself; its picture is not cached
        self._extents = {}
        numbers = self.numbers
        if numbers:
            self._reach = self.reach()
            self._backgrounds[numbers[0]] = self._canvas.copy_from_bbox(self._reach[numbers[0]])
            self._draw_layers(numbers)

    def _room(self, artist: Artist, renderer) -> Bbox:
        """The pixel box kept for what ``artist`` draws (:meth:`reach`)."""
        from matplotlib.lines import Line2D
        from matplotlib.text import Text

        clip = _clip_box(artist)
        if clip is not None:
            return clip
        figure = Bbox(self.fig.bbox.get_points())
        box = _drawn_box(artist, renderer, figure)  # where it draws now
        if isinstance(artist, Text):  # its row, across the figure
            return Bbox([[figure.x0, box.y0 - TEXT_ROOM], [figure.x1, box.y1 + TEXT_ROOM]])
        if isinstance(artist, Line2D) and artist.axes is not None:  # its axes too
            return Bbox.union([box, artist.axes.bbox])
        return box

    def reach(self) -> dict[int, Bbox]:
        """For each layer, the pixel box its cached picture covers: all that the visible
        artists of that layer and of the layers above can draw into -- the clip box of an
        artist clipped to one; for an unclipped text, the figure's width and
        :data:`TEXT_ROOM` px above and below it; for an unclipped line, its axes and its
        markers; the whole figure for anything else -- padded by :data:`BLANK_PAD` px, in whole
        pixels, within the figure."""
        renderer = self._canvas.get_renderer()
        fig = Bbox(self.fig.bbox.get_points())
        out: dict[int, Bbox] = {}
        boxes: list[Bbox] = []
        for number in reversed(self.numbers):
            boxes += [self._room(a, renderer) for a in self._layers[number] if a.get_visible()]
            if not boxes:
                out[number] = Bbox.from_bounds(fig.x0, fig.y0, 0, 0)
                continue
            box = Bbox.union(boxes).padded(BLANK_PAD)
            out[number] = Bbox([[max(fig.x0, np.floor(box.x0)), max(fig.y0, np.floor(box.y0))],
                                [min(fig.x1, np.ceil(box.x1)), min(fig.y1, np.ceil(box.y1))]])
        return out

    def _within_reach(self, numbers: list[int]) -> bool:
        """Whether every visible artist of the layers ``numbers`` draws within its layer's
        cached box now (an unclipped one may have moved out of it). On every blit: in plain
        floats, each clip box read once (most artists share their axes')."""
        renderer = None
        fx0, fy0, fx1, fy1 = self.fig.bbox.get_points().ravel().tolist()
        clips: dict[int, list[float]] = {}
        for number in numbers:
            room = self._reach.get(number)
            if room is None:
                return False
            rx0, ry0, rx1, ry1 = room.get_points().ravel().tolist()
            for artist in self._layers[number]:
                if not artist.get_visible():
                    continue
                clip = artist.get_clip_box() if artist.get_clip_on() else None
                if clip is not None:
                    points = clips.get(id(clip))
                    if points is None:
                        points = clips[id(clip)] = clip.get_points().ravel().tolist()
                else:
                    box = _clip_box(artist)  # a clip path, or None
                    if box is None:
                        renderer = renderer or self._canvas.get_renderer()
                        box = _drawn_box(artist, renderer, Bbox([[fx0, fy0], [fx1, fy1]]))
                    points = box.get_points().ravel().tolist()
                # what it draws within the figure (beyond it, nothing is drawn)
                x0, y0 = max(points[0], fx0), max(points[1], fy0)
                x1, y1 = min(points[2], fx1), min(points[3], fy1)
                if x0 < x1 and y0 < y1 and (x0 < rx0 or y0 < ry0 or x1 > rx1 or y1 > ry1):
                    return False
        return True


def _clip_box(artist: Artist) -> Bbox | None:
    """The pixel box ``artist`` is clipped to (its clip box, or its clip path's extents), or
    None if it is not clipped."""
    if not artist.get_clip_on():
        return None
    box = artist.get_clip_box()
    if box is not None:
        return Bbox(box.get_points())
    path = artist.get_clip_path()  # a TransformedPath (or TransformedPatchPath)
    if path is not None and hasattr(path, "get_fully_transformed_path"):
        return path.get_fully_transformed_path().get_extents()
    return None


def _text_extent(text, renderer) -> Bbox:
    """What a text draws: its glyphs and the box patch around them, if any."""
    box = text.get_window_extent(renderer)
    patch = text.get_bbox_patch()
    if patch is not None and text.get_text():
        text.update_bbox_position_size(renderer)
        box = Bbox.union([box, patch.get_window_extent(renderer)])
    return box


def _drawn_box(artist: Artist, renderer, figure: Bbox) -> Bbox:
    """Where an unclipped ``artist`` draws now: a text's or a line's extent, else the whole
    figure."""
    from matplotlib.lines import Line2D
    from matplotlib.text import Text

    if isinstance(artist, Text):
        return _text_extent(artist, renderer)
    if isinstance(artist, Line2D):
        return artist.get_window_extent(renderer)
    return figure


def extent(artist: Artist, renderer) -> Bbox:
    """Pixel box of all that ``artist`` -- an axes, or a legend or text of the figure -- draws.

    For an axes: its tight box, its legends' boxes (an axes without axis lines holding a legend
    reports only its own patch) and its axis labels' whole boxes (the tight box of matplotlib
    3.9 keeps only their thickness, as a layout needs, and leaves a 3D axes' labels out); for a
    3D axes, also the panes its projection drew last (they fill the box its view of the cube
    reaches).

    >>> from matplotlib.backends.backend_agg import FigureCanvasAgg
    >>> from matplotlib.figure import Figure
    >>> fig = Figure(figsize=(2, 2), dpi=50)
    >>> ax = fig.add_subplot(projection="3d")
    >>> _ = ax.set_zlabel("H [m²]")
    >>> canvas = FigureCanvasAgg(fig)
    >>> canvas.draw()  # places the panes
    >>> renderer = canvas.get_renderer()
    >>> box, label = extent(ax, renderer), ax.zaxis.label.get_window_extent(renderer)
    >>> bool(box.x0 <= label.x0 and box.y0 <= label.y0 and label.x1 <= box.x1)
    True
    """
    from matplotlib.axes import Axes
    from matplotlib.legend import Legend
    from mpl_toolkits.mplot3d import Axes3D

    if not isinstance(artist, Axes):
        return artist.get_window_extent(renderer)
    boxes = [artist.get_tightbbox(renderer)]  # places the axis labels, too
    boxes += [c.get_window_extent(renderer) for c in artist.get_children()
              if isinstance(c, Legend) and c.get_visible()]
    three_d = isinstance(artist, Axes3D)
    axes = [artist.xaxis, artist.yaxis]
    if isinstance(artist, Axes3D):
        axes.append(artist.zaxis)
    for axis in axes:
        if axis.get_visible():  # (an axis switched off: a box too many, harmless)
            if axis.label.get_visible() and axis.label.get_text():
                boxes.append(axis.label.get_window_extent(renderer))
            pane = getattr(axis, "pane", None) if three_d else None
            if pane is not None and pane.get_visible():
                boxes.append(pane.get_window_extent(renderer))
    return Bbox.union([box for box in boxes if box is not None])
