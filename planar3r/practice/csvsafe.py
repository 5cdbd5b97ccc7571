"""CSV files that are safe to open in a spreadsheet, and read back exactly.

A spreadsheet evaluates a cell that starts with ``=``, ``+``, ``-`` or ``@`` (or a tab or a
carriage return) as a formula: an id such as ``-2+3`` or ``=HYPERLINK(...)`` written as it is
into ``grades.csv`` would run in the instructor's spreadsheet (OWASP, "CSV injection"). Every CSV
the project writes goes through :func:`safe_cell`: such a cell is written with a ``'`` in front
(the spreadsheets' own mark for "this is text"), as is a cell that already starts with ``'``, so
that :func:`read_cell` gives back exactly what was written. A plain number (``-0.5``, ``1e-3``)
is not a formula and is written as it is.

>>> safe_cell("-2+3"), safe_cell("=1+1"), safe_cell("-0.5"), safe_cell("s001")
("'-2+3", "'=1+1", '-0.5', 's001')
>>> all(read_cell(safe_cell(v)) == v for v in ["-2+3", "'", "''x", "@A1", "-0.5", "", "x"])
True
"""

from __future__ import annotations

import csv
import io
import re
from collections.abc import Iterable, Sequence
from typing import Any

#: A cell starting with one of these is a formula to a spreadsheet (with the full-width forms
#: some spreadsheets also take), so it is written with a ``'`` in front.
FORMULA_STARTS = frozenset("=+-@\t\r\uff1d\uff0b\uff0d\uff20")

#: The mark written in front of such a cell (and of a cell that starts with the mark itself).
TEXT_MARK = "'"

_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


def safe_cell(value: Any) -> str:
    """``value`` as a CSV cell a spreadsheet shows as text, never evaluates: see the module.

    >>> safe_cell("@A1"), safe_cell("'quoted"), safe_cell(3)
    ("'@A1", "''quoted", '3')
    """
    text = "" if value is None else str(value)
    if not text:
        return text
    if text[0] == TEXT_MARK or (text[0] in FORMULA_STARTS and not _NUMBER.fullmatch(text)):
        return TEXT_MARK + text
    return text


def read_cell(text: str) -> str:
    """A cell as :func:`safe_cell` was given it: one leading ``'`` taken off where it marks a
    formula-like cell (or a ``'``).

    >>> read_cell("'-2+3"), read_cell("''quoted"), read_cell("'plain"), read_cell("-0.5")
    ('-2+3', "'quoted", "'plain", '-0.5')
    """
    if len(text) > 1 and text[0] == TEXT_MARK and (text[1] in FORMULA_STARTS
                                                   or text[1] == TEXT_MARK):
        return text[1:]
    return text


def csv_text(header: Sequence[Any] | None, rows: Iterable[Sequence[Any]]) -> str:
    """CSV text (``\\n`` line ends) of ``header`` and ``rows``, every cell through
    :func:`safe_cell`.

    >>> print(csv_text(["id", "score"], [["+1+1", 3]]), end="")
    id,score
    '+1+1,3
    """
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    if header is not None:
        writer.writerow([safe_cell(c) for c in header])
    writer.writerows([safe_cell(c) for c in row] for row in rows)
    return out.getvalue()


def read_rows(text: str) -> list[list[str]]:
    """The rows of CSV text, every cell through :func:`read_cell`.

    Raises
    ------
    csv.Error
        If it is not CSV.

    >>> read_rows("id,score\\n'+1+1,3\\n")
    [['id', 'score'], ['+1+1', '3']]
    """
    reader = csv.reader(io.StringIO(text, newline=""))
    return [[read_cell(c) for c in row] for row in reader]


def read_dicts(text: str) -> tuple[list[str], list[dict[str, str]]]:
    """The header and the rows (as dicts) of CSV text, every cell through :func:`read_cell`;
    a short row is filled with empty cells.

    >>> read_dicts("id,score\\n'-a,3\\n")
    (['id', 'score'], [{'id': '-a', 'score': '3'}])
    """
    rows = read_rows(text)
    if not rows:
        return [], []
    header = rows[0]
    out = []
    for row in rows[1:]:
        if not any(cell.strip() for cell in row):
            continue
        row = row + [""] * (len(header) - len(row))
        out.append(dict(zip(header, row, strict=False)))
    return header, out
