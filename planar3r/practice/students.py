"""Who is in a class: the student ids of a roster -- a CSV file of ids, or a gradebook exported
from Canvas or Moodle, read as it is -- each with the hub user whose server gets their notebook
and what the LMS calls them (for the export)."""

from __future__ import annotations

import csv
import io
import re
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

from .csvsafe import read_cell

#: A first row whose first cell is one of these (case, spaces, '_' and '-' ignored) is a header.
HEADER_NAMES = frozenset({"id", "ids", "studentid", "student", "students", "login", "user",
                          "username", "userid", "email", "mail", "name", "matricola",
                          "matriculation", "matrikelnummer", "studentnumber", "number"})

#: A student id names the notebook file: letters, digits and ``. _ - @ +``, not starting with ``.``
#: (ASCII only, matched in full: no line break or other separator inside).
STUDENT_ID = re.compile(r"[A-Za-z0-9_@+\-][A-Za-z0-9._@+\-]{0,99}", re.ASCII)

class RosterError(ValueError):
    """A roster that cannot make a class's practice exams: says which line and why."""


#: The file, beside ``key.csv``, that keeps the class's roster: each id, the hub user it is, and
#: what the LMS calls the student (for ``practice export``). The instructor's only.
ROSTER_FILE = "roster.csv"

#: The columns of ``roster.csv``: the id, its hub user, then what names the student in an LMS.
ROSTER_COLUMNS = ("id", "hub_user", "name", "first_name", "last_name", "email", "username",
                  "id_number", "canvas_id", "sis_user_id", "sis_login_id", "section")

#: The roster's column that names each id's hub user, if there is one (case, spaces, ``_`` and
#: ``-`` ignored): else the hub user is the id itself.
HUB_USER_HEADERS = frozenset({"hubuser", "jupyterhubuser", "hubusername"})

#: The columns of an LMS's export, and which field of :data:`ROSTER_COLUMNS` each one fills
#: (case and spaces ignored): Canvas's gradebook export, Moodle's grade export, a plain list.
FIELD_HEADERS = {
    "student": "name", "name": "name", "studentname": "name", "fullname": "name",
    "firstname": "first_name", "lastname": "last_name", "surname": "last_name",
    "emailaddress": "email", "email": "email", "mail": "email",
    "username": "username", "login": "username", "user": "username",
    "idnumber": "id_number",
    "id": "canvas_id",
    "sisuserid": "sis_user_id", "sisloginid": "sis_login_id", "section": "section",
}

#: The column a roster's id is read from by default when it is an LMS's export: Canvas's SIS
#: Login ID, Moodle's email address.
LMS_ID_COLUMNS = {"canvas": "SIS Login ID", "moodle": "Email address"}


class Student(NamedTuple):
    """One student of a roster: the id (names the notebook), the hub user whose server gets it,
    and what the LMS calls them (:data:`ROSTER_COLUMNS` after the first two; empty when the
    roster does not say)."""

    id: str
    hub_user: str
    fields: dict[str, str]

    def row(self) -> list[str]:
        """The student's row of ``roster.csv``."""
        return [self.id, self.hub_user, *(self.fields.get(c, "") for c in ROSTER_COLUMNS[2:])]


def _key(header: str) -> str:
    return re.sub(r"[\s_\-]", "", header.strip().lower())


def lms_of(header: Sequence[str]) -> str | None:
    """Which LMS's export a roster's header row is: ``'canvas'``, ``'moodle'`` or None.

    >>> lms_of(["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "Quiz (12)"])
    'canvas'
    >>> lms_of(["First name", "Last name", "ID number", "Email address"]), lms_of(["id"])
    ('moodle', None)
    """
    keys = {_key(h) for h in header}
    if {"student", "sisloginid", "section"} <= keys:
        return "canvas"
    if "emailaddress" in keys and keys & {"firstname", "idnumber", "lastname", "surname"}:
        return "moodle"
    return None


def _skipped_lms_row(lms: str | None, row: list[str]) -> bool:
    """A row of an LMS's export that is not a student: Canvas's "Points Possible" row, its
    rows with an empty first cell ("Manual Posting", "Muted") and its test student."""
    if lms != "canvas":
        return False
    first = row[0].strip() if row else ""
    return first in ("", "Points Possible") or first == "Student, Test"


def read_class(path: Path, id_column: str | None = None) -> list[Student]:
    """The students of a roster: a CSV file of ids, or an LMS's export.

    A plain roster has the ids in its first column; a first row whose first cell is a column
    name (:data:`HEADER_NAMES`: ``id``, ``student``, ``login``, ``email``, ...) is its header.
    A Canvas gradebook export (Student, ID, SIS User ID, SIS Login ID, Section, ...) or a
    Moodle grade export (First name, Last name, ID number, ..., Email address) is recognised
    by its header (:func:`lms_of`); its ids are in :data:`LMS_ID_COLUMNS` (Canvas's "SIS Login
    ID", Moodle's "Email address"), and Canvas's "Points Possible" and posting rows and its
    test student are skipped. ``id_column`` names the column of the ids instead (the first
    row is then the header). A column ``hub_user`` names each id's hub user (default: the id).
    Blank lines are ignored; cells are read back as :mod:`.csvsafe` writes them.

    Raises
    ------
    RosterError
        If an id is empty, is not a file name (:data:`STUDENT_ID`), or appears twice (also
        when two differ only in case, as their notebooks would be one file on some systems);
        if there is no id at all; if ``id_column`` is not a column of it.
    OSError
        If the file cannot be read.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     roster = Path(folder) / "canvas.csv"
    ...     _ = roster.write_text("Student,ID,SIS User ID,SIS Login ID,Section\\n"
    ...                           "    Points Possible,,,,\\n"
    ...                           '"Lovelace, Ada",101,S1,ada,Robotics I\\n')
    ...     [(s.id, s.hub_user, s.fields["name"]) for s in read_class(roster)]
    [('ada', 'ada', 'Lovelace, Ada')]
    """
    try:
        text = Path(path).read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise RosterError(f"{path} is not UTF-8 text") from None
    # csv reads quoted cells whole (a line break inside one stays in the cell, and then in the
    # id, which is refused), and only \r and \n end a row (not U+2028 or other separators).
    reader = csv.reader(io.StringIO(text, newline=""))
    try:
        rows = []
        for row in reader:
            rows.append((reader.line_num, [read_cell(c) for c in row]))
    except csv.Error as error:
        raise RosterError(f"{path}, line {reader.line_num}: not CSV ({error})") from None
    rows = [(line, row) for line, row in rows if any(cell.strip() for cell in row)] \
        if id_column is not None or (rows and lms_of(rows[0][1])) else rows
    while rows and not any(cell.strip() for cell in rows[-1][1]):
        rows.pop()
    header: list[str] | None = None
    lms = lms_of(rows[0][1]) if rows else None
    column = 0
    wanted = id_column if id_column is not None else \
        LMS_ID_COLUMNS[lms] if lms is not None else None
    if wanted is not None:
        header = rows[0][1] if rows else []
        matches = [k for k, h in enumerate(header) if _key(h) == _key(wanted)]
        if not matches:
            raise RosterError(f"{path} has no column {wanted!r} (--id-column; its columns: "
                              f"{', '.join(repr(h) for h in header[:12])})")
        column = matches[0]
    elif rows and re.sub(r"[\s_\-]", "", (rows[0][1][0] if rows[0][1] else "").strip(
            " \t").lower()) in HEADER_NAMES:
        header = rows[0][1]
    fields_of: dict[int, str] = {}
    user_column = None
    if header is not None:
        for k, h in enumerate(header):
            if _key(h) in HUB_USER_HEADERS and user_column is None:
                user_column = k
            field = FIELD_HEADERS.get(_key(h))
            if field == "canvas_id" and lms != "canvas":
                continue
            if field is not None and field not in fields_of.values():
                fields_of[k] = field
    students: list[Student] = []
    seen: dict[str, tuple[str, int]] = {}
    for index, (line, row) in enumerate(rows):
        if header is not None and index == 0:
            continue
        if _skipped_lms_row(lms, row):
            continue
        first = row[column].strip(" \t") if len(row) > column else ""
        if not first:
            raise RosterError(f"{path}, line {line}: empty student id")
        if not STUDENT_ID.fullmatch(first):
            raise RosterError(f"{path}, line {line}: student id {first!r} must be letters, "
                              f"digits and . _ - @ + (not starting with '.'), at most 100 of "
                              f"them: it names the student's notebook file")
        folded = first.casefold()
        if folded in seen:
            other, other_line = seen[folded]
            same = "appears twice" if other == first else f"and {other!r} differ only in case"
            raise RosterError(f"{path}, lines {other_line} and {line}: student id {first!r} "
                              f"{same}")
        seen[folded] = (first, line)
        user = row[user_column].strip() if user_column is not None and len(row) > user_column \
            else ""
        fields = {field: row[k].strip() for k, field in fields_of.items() if len(row) > k}
        students.append(Student(first, user or first, fields))
    if not students:
        raise RosterError(f"{path} has no student ids (one per line, in the first column)")
    return students


def read_roster(path: Path, id_column: str | None = None) -> list[str]:
    """The student ids of a roster (:func:`read_class`): the first column of a CSV file, a
    header row allowed, or an LMS's export.

    Examples
    --------
    >>> import tempfile, os
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     roster = Path(folder) / "class.csv"
    ...     _ = roster.write_text("student_id,name\\ns001,Ada\\ns002,Alan\\n")
    ...     read_roster(roster)
    ['s001', 's002']
    """
    return [student.id for student in read_class(path, id_column)]
