"""What a notebook's cells call besides the package's mathematics: the first cell's set-up (the
same in JupyterLab, Voila, VS Code and Colab), tables with units in their header, and the arm's
animation.

>>> from planar3r.ui.cells import setup, table
>>> print(table(["joint", "T_i [s]"], [[1, 1.19029], [2, 1.5]], formats=[None, ".4f"]))
joint  T_i [s]
    1   1.1903
    2   1.5000
"""

from __future__ import annotations

import html
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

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


def cell(value, spec: str | None = None) -> str:
    """One table entry as text: ``spec`` formats a number (default ``'.4g'`` for floats), a
    bool is 'yes' or 'no', anything else its ``str``; a number that rounds to zero shows no
    minus sign.

    >>> [cell(-0.0001, ".2f"), cell(np.True_), cell(3), cell("q_B'"), cell(2.0 / 3)]
    ['0.00', 'yes', '3', "q_B'", '0.6667']
    """
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, str):
        return value
    if spec is None and isinstance(value, int):
        return str(value)
    try:
        number = float(value)
    except (TypeError, ValueError):
        return str(value)
    text = format(number, spec or ".4g")
    if text.startswith("-") and float(text) == 0:
        text = text[1:]
    return text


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
    """A :class:`Table` of ``rows`` under ``header``; ``formats`` gives one format spec per
    column (``None``: the default of :func:`cell`).

    Raises
    ------
    ValueError
        If a row or ``formats`` does not have one entry per column.

    Examples
    --------
    >>> t = table(["case", "Delta [deg]"], [["a", 90.0], ["c", 53.130102]], [None, ".2f"])
    >>> t.rows
    (('a', '90.00'), ('c', '53.13'))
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


def animation(arm, motion, frames: int = 31):
    """The arm moving along ``motion``, as an HTML player stored in the notebook (it plays on
    GitHub and without a kernel too); under a test, 10 frames instead of ``frames``."""
    from IPython.display import HTML

    from ..plotting import motion_animation

    anim = motion_animation(arm, motion, frames=10 if environment.UNDER_TEST else frames)
    # matplotlib's player: its frame slider gets a name, its picture a text alternative.
    page = anim.to_jshtml().replace(
        '<input id="_anim_slider', '<input aria-label="animation frame" id="_anim_slider')
    page = page.replace('<img id="_anim_img', '<img alt="the arm moving along the motion, '
                        'frame by frame" id="_anim_img')
    return HTML(page)
