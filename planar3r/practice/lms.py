"""A class's grades as a gradebook file its LMS imports as it is: Canvas's gradebook CSV, or
Moodle's grade import CSV, with the points of every answer, the total and the percentage.

Points: each answer of the checker is worth :data:`DEFAULT_POINTS` unless ``--points`` says
otherwise (``r1=2,T=3``); each of the instructor's columns of ``grades.csv`` that holds numbers
(the sketches and explanations no checker reads: :data:`~.grading.MANUAL_COLUMNS`) adds its
points, worth what ``--points`` gives it; ``override``, when set, is the total. A student who
handed nothing in has 0.

- **Canvas** (its gradebook export's layout, which its import reads): ``Student``, ``ID``, ``SIS
  User ID``, ``SIS Login ID``, ``Section``, then the assignment's column (the total, which
  Canvas imports: a new assignment of that name, or the existing one ``Name (id)``), then
  columns to read -- each answer's points as ``NAME: r1 Current Points``, the percentage as
  ``NAME Current Score`` -- named as Canvas names the totals it computes itself, and marked
  ``(read only)`` in the second row, ``Points Possible``, as Canvas marks those; that row gives
  the assignment's points.
- **Moodle** (its grade import's CSV): one row per student keyed by ``Username``, ``Email
  address`` or ``ID number`` (whichever the roster gave; the import's "Map from"/"Map to"), then
  the total (the grade item to map it to), each answer's points and the percentage (mapped or
  left as "Ignore").

Every cell is safe to open in a spreadsheet (:mod:`.csvsafe`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import NamedTuple

from .csvsafe import csv_text, read_dicts
from .grading import COLLECTION_COLUMNS, GRADE_COLUMNS, NOT_HANDED_IN, OVERRIDE
from .key import NAMES
from .roster import Student

#: The LMSs a gradebook is written for.
LMS = ("canvas", "moodle")

#: An answer's points unless ``--points`` says otherwise.
DEFAULT_POINTS = 1.0

#: The assignment's name unless ``--assignment`` says otherwise.
DEFAULT_ASSIGNMENT = "Practice exam"

#: Canvas's columns that name a student, in its order.
CANVAS_STUDENT_COLUMNS = ("Student", "ID", "SIS User ID", "SIS Login ID", "Section")

#: The first cell of Canvas's second row (it writes it with four spaces before).
CANVAS_POINTS_ROW = "    Points Possible"

#: What Canvas writes under a column it computes, in the points row.
CANVAS_READ_ONLY = "(read only)"

#: Moodle's columns that name a student (the grade export's names), in its order, with the
#: field of ``roster.csv`` each comes from.
MOODLE_STUDENT_COLUMNS = (("First name", "first_name"), ("Last name", "last_name"),
                          ("Username", "username"), ("ID number", "id_number"),
                          ("Email address", "email"))


class ExportError(ValueError):
    """Grades that cannot be exported as asked: says which column or option and why."""


def parse_points(text: str | None) -> dict[str, float]:
    """``--points NAME=P,...`` as ``{name: points}``.

    >>> parse_points("r1=2, T=0.5")
    {'r1': 2.0, 'T': 0.5}

    Raises
    ------
    ExportError
        If an item is not ``NAME=P`` with P a finite number >= 0.
    """
    out: dict[str, float] = {}
    for item in (text or "").split(","):
        if not item.strip():
            continue
        name, sep, value = item.partition("=")
        try:
            points = float(value)
        except ValueError:
            points = math.nan
        if not sep or not name.strip() or not (math.isfinite(points) and points >= 0):
            raise ExportError(f"--points: {item.strip()!r} must be NAME=P, P a number >= 0 "
                              f"(e.g. r1=2,H_expression=3)")
        out[name.strip()] = points
    return out


def _number(x: float) -> str:
    """A number of points as an LMS reads it: plain decimals, no exponent.

    >>> _number(6.0), _number(2.5), _number(1 / 3)
    ('6', '2.5', '0.3333')
    """
    text = f"{x:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


class Points(NamedTuple):
    """One student's points: per answer (and per instructor's column), the total, of how many,
    and the percentage."""

    items: dict[str, float]
    total: float
    possible: float

    @property
    def percentage(self) -> float:
        return 100.0 * self.total / self.possible if self.possible else 0.0


def read_grades(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    """The header (the instructor's columns after the grader's) and rows of a ``grades.csv``.

    Raises
    ------
    ExportError
        If it is not a ``grades.csv`` that ``practice grade`` wrote.
    """
    try:
        header, rows = read_dicts(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ExportError(f"{path} not found: run planar3r practice grade first") from None
    except (OSError, UnicodeDecodeError) as error:
        raise ExportError(f"cannot read {path}: {error}") from None
    if tuple(header[:len(GRADE_COLUMNS)]) != GRADE_COLUMNS:
        raise ExportError(f"{path} is not a grades.csv of planar3r practice grade (its columns "
                          f"are not {', '.join(GRADE_COLUMNS)}, ...)")
    ours = set(GRADE_COLUMNS) | set(COLLECTION_COLUMNS)
    return [c for c in header if c not in ours], rows


def _value(text: str, column: str, student: str) -> float | None:
    text = text.strip()
    if not text:
        return None
    try:
        value = float(text)
    except ValueError:
        return math.nan
    if not math.isfinite(value):
        raise ExportError(f"{student}: {column} holds {text!r}, not a number of points")
    return value


def student_points(row: Mapping[str, str], manual: Sequence[str],
                   points: Mapping[str, float]) -> Points:
    """The points of one row of ``grades.csv`` (see the module)."""
    student = row["id"]
    items = {name: (points.get(name, DEFAULT_POINTS) if row.get(name) == "right" else 0.0)
             for name in NAMES}
    possible = sum(points.get(name, DEFAULT_POINTS) for name in NAMES)
    for column in manual:
        if column == OVERRIDE:
            continue
        value = _value(row.get(column, ""), column, student)
        if column in points:
            possible += points[column]
            items[column] = 0.0 if value is None or math.isnan(value) else value
        elif value is not None and not math.isnan(value):
            raise ExportError(f"{student}: {column} holds points, but --points gives it "
                              f"none: add {column}=P (the points it is out of)")
    total = sum(items.values())
    override = _value(row.get(OVERRIDE, ""), OVERRIDE, student)
    if override is not None:
        if math.isnan(override):
            raise ExportError(f"{student}: {OVERRIDE} holds {row[OVERRIDE]!r}, not a number "
                              f"of points")
        total = override
    return Points(items, total, possible)


def _canvas_name(student: Student | None, sid: str) -> str:
    if student is None:
        return sid
    fields = student.fields
    if fields.get("name"):
        return fields["name"]
    if fields.get("last_name") or fields.get("first_name"):
        return ", ".join(p for p in (fields.get("last_name"), fields.get("first_name")) if p)
    return sid


def canvas_csv(rows: Sequence[Mapping[str, str]], manual: Sequence[str],
               people: Mapping[str, Student], points: Mapping[str, float],
               assignment: str) -> str:
    """The Canvas gradebook CSV of ``grades.csv``'s rows (see the module)."""
    table = [(row, student_points(row, manual, points)) for row in rows]
    items = list(table[0][1].items) if table else list(NAMES)
    header = [*CANVAS_STUDENT_COLUMNS, assignment,
              *(f"{assignment}: {name} Current Points" for name in items),
              f"{assignment} Current Score"]
    possible = table[0][1].possible if table else 0.0
    out = [[CANVAS_POINTS_ROW, "", "", "", "", _number(possible),
            *([CANVAS_READ_ONLY] * (len(items) + 1))]]
    for row, pts in table:
        sid = row["id"]
        student = people.get(sid)
        fields = student.fields if student else {}
        identified = any(fields.get(k) for k in ("canvas_id", "sis_user_id", "sis_login_id"))
        out.append([_canvas_name(student, sid), fields.get("canvas_id", ""),
                    fields.get("sis_user_id", ""),
                    fields.get("sis_login_id", "") if identified else sid,
                    fields.get("section", ""), _number(pts.total),
                    *(_number(pts.items[name]) for name in items),
                    _number(pts.percentage)])
    return csv_text(header, out)


def moodle_csv(rows: Sequence[Mapping[str, str]], manual: Sequence[str],
               people: Mapping[str, Student], points: Mapping[str, float],
               assignment: str) -> str:
    """The Moodle grade import CSV of ``grades.csv``'s rows (see the module)."""
    table = [(row, student_points(row, manual, points)) for row in rows]
    items = list(table[0][1].items) if table else list(NAMES)
    known = [(title, field) for title, field in MOODLE_STUDENT_COLUMNS
             if any(people.get(row["id"]) and people[row["id"]].fields.get(field)
                    for row, _ in table)]
    if not any(field in ("username", "id_number", "email") for _, field in known):
        known.append(("Username", "username"))  # the ids themselves: a plain roster's
    header = [*(title for title, _ in known), assignment,
              *(f"{assignment}: {name}" for name in items), f"{assignment} (%)"]
    out = []
    for row, pts in table:
        student = people.get(row["id"])
        fields = dict(student.fields) if student else {}
        if not any(fields.get(f) for f in ("username", "id_number", "email")):
            fields["username"] = row["id"]
        out.append([*(fields.get(field, "") for _, field in known), _number(pts.total),
                    *(_number(pts.items[name]) for name in items), _number(pts.percentage)])
    return csv_text(header, out)


def handed_in(row: Mapping[str, str]) -> bool:
    """Whether a row of ``grades.csv`` is of a notebook handed in."""
    return row.get("problem") != NOT_HANDED_IN
