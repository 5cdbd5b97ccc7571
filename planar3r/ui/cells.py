"""What a notebook's cells call besides the package's mathematics: the first cell's set-up (the
same in JupyterLab, Voila, VS Code and Colab), tables with units in their header, and the arm's
animation.

A table's numbers are written by the formatters of :mod:`planar3r.core.formats`, one per quantity
(the unit in the column's header, so the formatter is called with ``unit=False``):

>>> from planar3r.core.formats import time
>>> from planar3r.ui.cells import setup, table
>>> print(table(["joint", "T_i [s]"], [[1, 1.19029], [2, 1.5]], formats=[None, time]))
joint  T_i [s]
    1   1.1903
    2      1.5
"""

from __future__ import annotations

import html
import inspect
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from ..core import formats as _formats
from . import environment


def setup() -> None:
    """Static figures inline at 100 dpi (the size the package's figures are drawn for: at most
    960 px wide, text of at least 10 pt), short numpy printing, and on Colab the widget
    manager that ipympl and ipywidgets need."""
    import matplotlib

    from ..plotting.basics import DPI

    matplotlib.rcParams.update({
        "figure.dpi": DPI,
        "savefig.dpi": DPI,
        "figure.max_open_warning": 0,
        "axes.titlesize": "medium",
    })
    np.set_printoptions(precision=4, suppress=True)
    if "google.colab" in sys.modules:  # pragma: no cover - only on Colab
        from google.colab import output

        output.enable_custom_widget_manager()
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover
        return
    shell = get_ipython()
    if shell is not None:
        shell.run_line_magic("matplotlib", "inline")
        # A figure shown as a cell's result is an <img> with a text alternative (JupyterLab
        # gives an image/png output none; the notebook format has no place for one).
        from matplotlib.figure import Figure

        shell.display_formatter.formatters["text/html"].for_type(Figure, figure_img)


def figure_img(fig) -> str:
    """A static figure as an HTML ``<img>`` (an embedded PNG at the figure's dpi) with its
    text alternative (:func:`planar3r.ui.a11y.figure_alt`: what its panels show)."""
    import base64
    from io import BytesIO

    from .a11y import figure_alt

    buffer = BytesIO()
    fig.savefig(buffer, format="png", bbox_inches="tight")
    data = base64.b64encode(buffer.getvalue()).decode("ascii")
    alt = html.escape(figure_alt(fig, "Figure"), quote=True)
    return f'<img src="data:image/png;base64,{data}" alt="{alt}">'


def cell(value, spec=None) -> str:
    """One table entry as text. ``spec`` is a formatter of :mod:`planar3r.core.formats`
    (``formats.time``, ``formats.angle``: called with ``unit=False``, the header holding the
    unit) or any function of the value, or a format spec string; without one, a number is
    written by :func:`planar3r.core.formats.number` (4 decimals, no trailing zeros, never -0).
    A bool is 'yes' or 'no', a string itself.

    >>> from planar3r.core import formats
    >>> [cell(-0.0001), cell(np.True_), cell(3), cell("q_B'"), cell(2.0 / 3), cell(1.5)]
    ['-0.0001', 'yes', '3', "q_B'", '0.6667', '1.5']
    >>> [cell(np.pi / 2, formats.angle), cell(1.19029, formats.time), cell(-1e-17, formats.angle)]
    ['90', '1.1903', '0']
    """
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, str):
        return value
    if callable(spec):
        return spec(value, unit=False) if _takes_unit(spec) else str(spec(value))
    if spec is None and isinstance(value, (int, np.integer)):
        return str(value)
    try:
        number = float(value)
    except (TypeError, ValueError):
        return str(value)
    if spec is None:
        return _formats.number(number)
    text = format(number, spec)
    if text.startswith("-") and float(text) == 0:
        text = text[1:]
    return text


def _takes_unit(formatter) -> bool:
    """Whether ``formatter`` has a ``unit`` keyword (the formatters of :mod:`planar3r.core.formats`
    do)."""
    try:
        return "unit" in inspect.signature(formatter).parameters
    except (TypeError, ValueError):  # pragma: no cover - builtins without a signature
        return False


@dataclass(frozen=True)
class Table:
    """A small table of text, shown as HTML in a notebook and as aligned columns in plain text.

    Attributes
    ----------
    header : tuple of str
        Column names, each with its unit in brackets where it has one (``'T_i [s]'``).
    rows : tuple of tuple of str
        The entries, already formatted.
    title : str
        A caption above the table ('' for none).
    """

    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    title: str = ""

    def __str__(self) -> str:
        everything = (self.header, *self.rows)
        widths = [max(len(r[k]) for r in everything) for k in range(len(self.header))]
        lines = [self.title] if self.title else []
        right = self._right()
        for row in (self.header, *self.rows):
            parts = [text.rjust(w) if right[k] else text.ljust(w)
                     for k, (text, w) in enumerate(zip(row, widths, strict=True))]
            lines.append("  ".join(parts).rstrip())
        return "\n".join(lines)

    __repr__ = __str__

    def _right(self) -> list[bool]:
        """Which columns are aligned right: those holding only numbers (and 'a/b' counts)."""
        def number(text: str) -> bool:
            try:
                [float(part) for part in text.split("/")]
            except ValueError:
                return False
            return True

        return [bool(self.rows) and all(number(r[k]) for r in self.rows)
                for k in range(len(self.header))]

    def _repr_html_(self) -> str:
        right = self._right()

        def row(cells, tag):
            return "<tr>" + "".join(
                f'<{tag} style="text-align:{"right" if right[k] else "left"}">'
                f"{html.escape(c)}</{tag}>" for k, c in enumerate(cells)) + "</tr>"

        caption = f"<caption>{html.escape(self.title)}</caption>" if self.title else ""
        body = "".join(row(r, "td") for r in self.rows)
        head = row(self.header, "th")
        return f"<table>{caption}<thead>{head}</thead><tbody>{body}</tbody></table>"


def table(header: Sequence[str], rows: Iterable[Sequence], formats: Sequence | None = None,
          title: str = "") -> Table:
    """A :class:`Table` of ``rows`` under ``header``; ``formats`` gives each column its
    formatter -- one of :mod:`planar3r.core.formats` for a quantity (given in the package's
    units: an angle in rad is shown in degrees), any function, or a format spec -- or ``None``
    for the default of :func:`cell`.

    Raises
    ------
    ValueError
        If a row or ``formats`` does not have one entry per column.

    Examples
    --------
    >>> from planar3r.core.formats import angle
    >>> t = table(["case", "Δ [deg]"], [["a", np.pi / 2], ["c", 0.927295218]], [None, angle])
    >>> t.rows
    (('a', '90'), ('c', '53.13'))
    """
    header = tuple(str(h) for h in header)
    formats = [None] * len(header) if formats is None else list(formats)
    if len(formats) != len(header):
        raise ValueError(f"formats must give one spec per column ({len(header)}), "
                         f"got {len(formats)}")
    out = []
    for r in rows:
        r = list(r)
        if len(r) != len(header):
            raise ValueError(f"every row must have {len(header)} entries, got {len(r)}: {r!r}")
        out.append(tuple(cell(v, f) for v, f in zip(r, formats, strict=True)))
    return Table(header, tuple(out), title)


#: The player's button icons, drawn with characters instead of a web font (matplotlib's player
#: asks a CDN for Font Awesome, which fails offline); each button keeps its own name.
_PLAYER_ICONS = {"fa-minus": "−", "fa-fast-backward": "⏮", "fa-step-backward": "◂|",
                 "fa-play fa-flip-horizontal": "◀", "fa-pause": "⏸", "fa-play": "▶",
                 "fa-step-forward": "|▸", "fa-fast-forward": "⏭", "fa-plus": "+"}


def animation(arm, motion, frames: int = 25):
    """The arm moving along ``motion``, as an HTML player stored in the notebook: it plays
    without a kernel wherever the notebook's JavaScript runs (JupyterLab, VS Code, a browser);
    where scripts do not run (GitHub's preview) the player is still and shows its first frame.
    Under a test, 10 frames instead of ``frames``. Nothing is asked of the internet."""
    import re

    from IPython.display import HTML

    from ..core.formats import time, vector
    from ..plotting import motion_animation

    anim = motion_animation(arm, motion, frames=10 if environment.UNDER_TEST else frames)
    page = anim.to_jshtml()
    page = re.sub(r'<link rel="stylesheet"\s+href="[^"]*font-awesome[^"]*">', "", page)
    for icon, text in _PLAYER_ICONS.items():
        page = page.replace(f'<i class="fa {icon}"></i>',
                            f'<span aria-hidden="true">{text}</span>')
    # its frame slider gets a name, its picture a text alternative and the first frame as src
    first = re.search(r'frames\[0\] = "(data:image/png;base64,[^"]*)"', page)
    alt = html.escape(
        f"the arm moving from {vector(motion.q_start)} to "
        f"{vector(motion.q_start + motion.delta)} in {time(motion.T)}, frame by frame "
        "(the player's slider and buttons step through the frames)", quote=True)
    src = f' src="{first.group(1)}"' if first else ""
    page = page.replace('<input id="_anim_slider',
                        '<input aria-label="animation frame" id="_anim_slider')
    page = page.replace('<img id="_anim_img', f'<img alt="{alt}"{src} id="_anim_img')
    return HTML(page)
