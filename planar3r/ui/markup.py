"""The HTML of an explorer's readout and solution panels: a sentence escaped, a table of
numbers, a static figure as an image, a question asked while its answers are hidden and a
question's answers once shown.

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
    """A small two-column HTML table for an explorer's readout (empty without rows).

    >>> html_table([("H", "0.79 m²")])
    '<table><tr><td>H</td><td style="text-align:right"><b>0.79 m²</b></td></tr></table>'
    """
    cells = "".join(f'<tr><td>{k}</td><td style="text-align:right"><b>{v}</b></td></tr>'
                    for k, v in rows)
    return f"<table>{cells}</table>" if cells else ""


def figure_html(figure, width: str | None = None, alt: str | None = None) -> str:
    """A static matplotlib Figure as an ``<img>`` (an embedded PNG), for a solution panel, with
    ``alt`` as its text alternative (default :func:`planar3r.ui.a11y.figure_alt`).

    The picture follows ``SCALE`` as the live figures do (:func:`planar3r.ui.canvas.live_size`):
    drawn at the static figures' resolution (:data:`planar3r.plotting.basics.DPI`, their text at
    least 10 pt: 14 px) times the scale, its width kept within what the page leaves a figure
    (:data:`planar3r.ui.canvas.MAX_WIDTH_PX`; the figure laid out again in fewer inches), and
    shown at its own size in px (``width``, a CSS length, caps it further; never wider than the
    panel).
    """
    from io import BytesIO

    from ..plotting import save_png
    from ..plotting.basics import DPI
    from .canvas import MAX_WIDTH_PX
    from .environment import display_scale

    dpi = DPI * display_scale()
    inches_wide, inches_high = figure.get_size_inches()
    if inches_wide * dpi > MAX_WIDTH_PX:
        figure.set_size_inches(MAX_WIDTH_PX / dpi, inches_high)
    buffer = BytesIO()
    save_png(figure, buffer, dpi=dpi)  # the one writer of static figures
    data = base64.b64encode(buffer.getvalue()).decode("ascii")
    alt = html.escape(a11y.figure_alt(figure) if alt is None else alt, quote=True)
    cap = f"min({width}, 100%)" if width else "100%"
    return f'<img src="data:image/png;base64,{data}" alt="{alt}" style="max-width:{cap}">'


def question_html(prompt: str, toggle: str = SHOW_ANSWERS, name: str = "Question") -> str:
    """A question asked while its answers are hidden: ``name``, the ``prompt`` (a sentence, to
    be escaped) and the toggle that shows its answers.

    >>> html = question_html("is it unique?", "Question 3 — is it unique? — show its answers",
    ...                      "Question 3")
    >>> "<b>Question 3:</b> is it unique?" in html
    True
    >>> "Press “Question 3 — is it unique? — show its answers” to see its answers" in html
    True
    """
    whose = "the" if toggle == SHOW_ANSWERS else "its"
    return (f"<p style='margin:0.6em 0 0'><b>{text(name)}:</b> {text(prompt)}</p>"
            f"<p style='margin:0;color:#555'><i>Press “{text(toggle)}” to see {whose} "
            "answers.</i></p>")


def answers_html(heading: str, tables: str = "", sentences: Iterable[str] = (),
                 note: str = "") -> str:
    """A question's answers once shown: its name as a heading (with ``note``, e.g. what it is
    shown with), the HTML ``tables`` of its answer fields and its answer objects' sentences
    (escaped).

    >>> html = answers_html("Question 1", html_table([("T", "1.5 s")]), ["T = 1.5 s"],
    ...                     "shown with the answers of Question 0")
    >>> html.startswith("<p style='margin:0.6em 0 0'><b>Question 1</b> <i>(shown with")
    True
    >>> html.endswith("</table><p style='margin:0'>T = 1.5 s</p>")
    True
    """
    note = f" <i>({text(note)})</i>" if note else ""
    return (f"<p style='margin:0.6em 0 0'><b>{text(heading)}</b>{note}</p>" + tables
            + "".join(f"<p style='margin:0'>{text(s)}</p>" for s in sentences))


def solution_html(steps: Iterable[str], figure=None, width: str | None = None) -> str:
    """A worked solution: its steps (sentences, escaped) as a numbered list, and its picture."""
    items = "".join(f"<li>{text(step)}</li>" for step in steps)
    return f"<ol>{items}</ol>" + ("" if figure is None else figure_html(figure, width))
