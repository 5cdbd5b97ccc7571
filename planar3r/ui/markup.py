"""The HTML of an explorer's readout and solution panels: a sentence escaped, a table of
numbers, a static figure as an image, and the question asked while the answers are hidden.

Every name here is importable from :mod:`planar3r.ui.live` too, where it was first.

>>> text("H < 1 m²"), "Press “Show answers”" in question_html("where is H largest?")
('H &lt; 1 m²', True)
"""

from __future__ import annotations

import base64
import html
from collections.abc import Iterable

from . import a11y
from .reveal import SHOW_ANSWERS


def text(sentence: str) -> str:
    """A sentence of :mod:`planar3r.exam.answers` for HTML (``<``, ``>`` and ``&`` escaped).

    >>> text("Δ1 = 53.13° < V1²/A1")
    'Δ1 = 53.13° &lt; V1²/A1'
    """
    return html.escape(sentence, quote=False)


def html_table(rows: Iterable[tuple[str, str]]) -> str:
    """A small two-column HTML table for an explorer's readout.

    >>> html_table([("H", "0.79 m²")])
    '<table><tr><td>H</td><td style="text-align:right"><b>0.79 m²</b></td></tr></table>'
    """
    cells = "".join(f'<tr><td>{k}</td><td style="text-align:right"><b>{v}</b></td></tr>'
                    for k, v in rows)
    return f"<table>{cells}</table>"


def figure_html(figure, width: str = "100%", alt: str | None = None) -> str:
    """A static matplotlib Figure as an ``<img>`` (an embedded PNG), for a solution panel, with
    ``alt`` as its text alternative (default :func:`planar3r.ui.a11y.figure_alt`)."""
    from io import BytesIO

    from ..plotting import save_png

    buffer = BytesIO()
    save_png(figure, buffer, dpi=80)  # the one writer of static figures, smaller for a panel
    data = base64.b64encode(buffer.getvalue()).decode("ascii")
    alt = html.escape(a11y.figure_alt(figure) if alt is None else alt, quote=True)
    return f'<img src="data:image/png;base64,{data}" alt="{alt}" style="max-width:{width}">'


def question_html(text: str) -> str:
    """The question of the moment, for a readout whose answers are hidden."""
    return (f"<p style='margin-top:0.6em'><b>Question:</b> {text}</p>"
            f"<p style='color:#555'><i>Press “{SHOW_ANSWERS}” to see the answers.</i></p>")
