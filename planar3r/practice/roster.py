"""A class: a roster of student ids, a secret for the class, a seed per id drawn from both (the
same secret and id, the same exam, on any machine; without the secret nobody can tell a
student's exam from the id), one notebook each and the instructor's key."""

from __future__ import annotations

import csv
import functools
import hashlib
import hmac
import io
import json
import re
import secrets
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NamedTuple

from ..exam import ExamData
from ..exam.variant import draw_variant
from ._files import PRIVATE_MODE, STUDENT_MODE, keep_aside, write_atomically
from .csvsafe import csv_text, read_cell, read_dicts
from .key import NAMES, answer_key
from .notebook import notebook_text, write_notebook  # noqa: F401 (handed on)

#: Each roster draws an id's variant twice (to keep exams distinct, then to write it): once.
_draw = functools.lru_cache(maxsize=1024)(draw_variant)

#: The file beside ``key.csv`` that holds the class's secret (only the instructor's).
SECRET_FILE = "secret.txt"

#: The key of a class's roster, in its folder.
KEY_FILE = "key.csv"

#: A class secret: this many random bytes, written as hex digits.
SECRET_BYTES = 32

#: A first row whose first cell is one of these (case, spaces, '_' and '-' ignored) is a header.
HEADER_NAMES = frozenset({"id", "ids", "studentid", "student", "students", "login", "user",
                          "username", "userid", "email", "mail", "name", "matricola",
                          "matriculation", "matrikelnummer", "studentnumber", "number"})

#: A student id names the notebook file: letters, digits and ``. _ - @ +``, not starting with ``.``
#: (ASCII only, matched in full: no line break or other separator inside).
STUDENT_ID = re.compile(r"[A-Za-z0-9_@+\-][A-Za-z0-9._@+\-]{0,99}", re.ASCII)

#: The column names of ``key.csv``: the id, the seed, then every answer (lists as JSON), then
#: the exam's data (:meth:`ExamData.as_dict` as JSON: what ``practice grade`` checks against,
#: whatever version of the package drew it).
KEY_COLUMNS = ("id", "seed", *NAMES, "exam")

#: Seeds derived from ids are below this (twelve decimal digits).
SEED_MODULUS = 10**12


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
    if id_column is not None or lms is not None:
        header = rows[0][1] if rows else []
        wanted = id_column if id_column is not None else LMS_ID_COLUMNS[lms]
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


def read_saved_class(folder: Path) -> dict[str, Student]:
    """The students of a class's ``roster.csv`` (:data:`ROSTER_FILE`) by id; for a folder a
    roster was written to before there was one, each id of ``key.csv`` as its own hub user."""
    folder = Path(folder)
    path = folder / ROSTER_FILE
    if path.exists():
        _, rows = read_dicts(path.read_text(encoding="utf-8"))
        return {r["id"]: Student(r["id"], r.get("hub_user") or r["id"],
                                 {c: r.get(c, "") for c in ROSTER_COLUMNS[2:]}) for r in rows}
    key = folder / KEY_FILE
    if key.exists():
        _, rows = read_dicts(key.read_text(encoding="utf-8"))
        return {r["id"]: Student(r["id"], r["id"], {}) for r in rows}
    return {}


def new_secret() -> str:
    """A new class secret: :data:`SECRET_BYTES` random bytes from :mod:`secrets`, as hex."""
    return secrets.token_hex(SECRET_BYTES)


def check_secret(secret: str) -> str:
    """``secret`` stripped, if it is a class secret (at least 32 hex digits); else ValueError.

    >>> check_secret(" " + "ab" * 16 + "\\n") == "ab" * 16
    True
    """
    text = secret.strip() if isinstance(secret, str) else ""
    if not re.fullmatch(r"[0-9a-f]{32,256}", text):
        raise ValueError("secret must be 32 to 256 lowercase hex digits (as the secret.txt a "
                         "roster writes)")
    return text


def read_secret(path: Path) -> str:
    """The class secret in ``path`` (a roster's ``secret.txt``).

    Raises
    ------
    ValueError
        If the file holds no secret; OSError if it cannot be read.
    """
    try:
        return check_secret(Path(path).read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        raise ValueError("secret must be 32 to 256 lowercase hex digits (as the secret.txt a "
                         "roster writes)") from None


def student_seed(student_id: str, attempt: int = 0, *, secret: str) -> int:
    """The seed of a student's exam: HMAC-SHA256 of the id under the class's secret.

    ``seed = int(hmac_sha256(secret, "planar3r practice:" + id [+ "#attempt"])[:8 bytes]) mod
    10^12``: the same secret and id give the same seed on every machine, and without the secret
    the seed (and so the exam) cannot be worked out from the id. ``attempt > 0`` gives further
    seeds, for the rare id whose exam another id already has.

    Examples
    --------
    >>> secret = "0" * 64
    >>> student_seed("s001", secret=secret) == student_seed("s001", secret=secret)
    True
    >>> student_seed("s001", secret=secret) != student_seed("s001", secret="1" * 64)
    True
    >>> 0 <= student_seed("s001", secret=secret) < SEED_MODULUS
    True
    """
    text = f"planar3r practice:{student_id}" + (f"#{attempt}" if attempt else "")
    digest = hmac.new(check_secret(secret).encode("ascii"), text.encode("utf-8"),
                      hashlib.sha256).digest()
    return int.from_bytes(digest[:8], "big") % SEED_MODULUS


def roster_seeds(ids: Sequence[str], secret: str | None = None,
                 seed_of: Callable[[str, int], int] | None = None,
                 fixed: dict[str, int] | None = None) -> dict[str, int]:
    """The seed of each id's exam, no two exams the same.

    Each id gets ``seed_of(id, 0)`` (default: :func:`student_seed` under ``secret``); should two
    ids come to the same exam (the same seed, or the same drawn data), the one later in sorted
    order takes ``seed_of(id, 1)``, ``2``, ... until its exam is new. So an id's seed depends on
    the other ids only in that (astronomically rare) case, never on their order. The ids of
    ``fixed`` (a class's key, when late enrolees join it) keep their seeds: the others come
    after them.

    Examples
    --------
    >>> seeds = roster_seeds(["s002", "s001"], secret="0" * 64)
    >>> seeds["s001"] == student_seed("s001", secret="0" * 64), len(set(seeds.values()))
    (True, 2)
    """
    if seed_of is None:
        if secret is None:
            raise ValueError("secret is needed (the class's secret, see new_secret)")
        secret = check_secret(secret)

        def seed_of(student: str, attempt: int) -> int:
            return student_seed(student, attempt, secret=secret)

    taken: dict[ExamData, str] = {}
    used: set[int] = set()
    seeds: dict[str, int] = {}
    for student, seed in (fixed or {}).items():
        used.add(seed)
        taken[_draw(seed)] = student
        seeds[student] = seed
    for student in sorted(set(ids) - set(seeds)):
        attempt = 0
        while True:
            seed = seed_of(student, attempt)
            if seed not in used:
                data = _draw(seed)
                if data not in taken:
                    break
            attempt += 1
        used.add(seed)
        taken[data] = student
        seeds[student] = seed
    return {student: seeds[student] for student in ids}


def _csv_value(value: Any) -> str:
    if isinstance(value, float):
        return repr(value)
    return json.dumps(value)


def key_row(student: str, seed: int, data: ExamData | None = None) -> list[str]:
    """One row of ``key.csv`` (after its header :data:`KEY_COLUMNS`): id, seed, answers."""
    data = draw_variant(seed) if data is None else data
    key = answer_key(data).as_json()
    exam = {k: data.as_dict()[k] for k in ("lengths_m", "start", "goal", "vmax_deg_s",
                                           "amax_deg_s2")}
    return [student, str(seed), *(_csv_value(key[name]) for name in NAMES),
            json.dumps(exam, separators=(",", ":"))]


def key_rows(seeds: dict[str, int]) -> list[list[str]]:
    """The rows of ``key.csv`` (after its header :data:`KEY_COLUMNS`): id, seed, answers."""
    return [key_row(student, seed) for student, seed in seeds.items()]


class Written(NamedTuple):
    """What :func:`write_roster` did: the notebooks it wrote, those it left as they were, those
    it kept aside (in ``kept/``) before replacing them, and the key."""

    written: list[Path]
    left: list[Path]
    kept: list[Path]
    key: Path


def read_key_rows(folder: Path) -> list[list[str]]:
    """The rows of a class's ``key.csv`` after its header, cells as written (none if there is
    no key).

    Raises
    ------
    RosterError
        If ``key.csv`` is not a roster's key.
    """
    path = Path(folder) / KEY_FILE
    if not path.exists():
        return []
    text = path.read_text(encoding="utf-8")
    header, rows = read_dicts(text)
    if header[:2] != ["id", "seed"]:
        raise RosterError(f"{path} is not a roster's key (its columns are not "
                          f"{', '.join(KEY_COLUMNS)})")
    out = []
    for row in rows:
        if not row["seed"].isascii() or not row["seed"].isdigit():
            raise RosterError(f"{path}: the seed of {row['id']!r} is not a seed")
        out.append([row.get(c, "") for c in KEY_COLUMNS])
    return out


def _save_roster(folder: Path, students: Sequence[Student]) -> None:
    """``roster.csv``: the students already in it, each updated from ``students``, then the
    new ones (an id never leaves it)."""
    saved = read_saved_class(folder) if (Path(folder) / ROSTER_FILE).exists() else {}
    merged = dict(saved)
    for student in students:
        merged[student.id] = student
    text = csv_text(ROSTER_COLUMNS, [s.row() for s in merged.values()])
    path = Path(folder) / ROSTER_FILE
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        write_atomically(path, text, mode=PRIVATE_MODE)


def write_roster(students: Sequence[str | Student], folder: Path, secret: str | None = None,
                 progress: Callable[[int, int], None] | None = None,
                 replace: bool = False) -> Written:
    """Write ``folder/<id>.ipynb`` for each student, and the instructor's ``folder/key.csv``,
    ``folder/roster.csv`` and ``folder/secret.txt``; run again, add the students not there yet.

    Nothing already written is changed: a notebook that exists is left as it is (it may hold a
    student's answers), and the rows of ``key.csv`` are kept as they are, the new students'
    appended, with seeds that give them exams of their own. So a roster with late enrolees
    added, or the same roster after an interruption at any point, can be written again.

    Parameters
    ----------
    students : sequence of str or Student
        Student ids (as :func:`read_roster` gives them) or students (:func:`read_class`).
    folder : Path
        An existing folder.
    secret : str, optional
        The class's secret (:func:`new_secret`). Default: the one in ``folder/secret.txt`` if
        there is one (so a roster written again gives the same exams), else a new one.
    progress : callable, optional
        Called as ``progress(done, total)`` after each notebook.
    replace : bool
        Replace the key by this roster's (the old one kept in ``kept/``), and every notebook of
        its students by a new one, each that differs from it first kept in ``kept/``. The ids
        in the old key keep their seeds.

    Returns
    -------
    Written
        The notebooks written, left and kept aside, and ``key.csv``: a header
        :data:`KEY_COLUMNS`, then one row per id (numbers at full precision; lists of pairs as
        JSON; units as in :data:`ANSWERS`). Notebooks are readable by all (a student receives
        them: :data:`STUDENT_MODE`), ``key.csv``, ``roster.csv`` and ``secret.txt`` by their
        owner only. Every file is written atomically
        (:func:`~planar3r.practice._files.write_atomically`), the secret first, the key last.
        No notebook holds its seed or the secret.

    Raises
    ------
    OSError
        If a file cannot be written.
    ValueError
        If ``secret`` (or the one in ``folder/secret.txt``) is not a secret.
    RosterError
        If ``key.csv`` is not a roster's key.
    """
    folder = Path(folder)
    students = [s if isinstance(s, Student) else Student(s, s, {}) for s in students]
    ids = [s.id for s in students]
    secret_path = folder / SECRET_FILE
    if secret is None:
        secret = read_secret(secret_path) if secret_path.exists() else new_secret()
    secret = check_secret(secret)
    old_rows = read_key_rows(folder)
    old = {row[0]: row for row in old_rows}
    fixed = {row[0]: int(row[1]) for row in old_rows}
    seeds = roster_seeds(ids, secret, fixed=fixed)
    texts = {}
    for student in ids:
        path = folder / f"{student}.ipynb"
        if replace or not path.exists() or student not in old:
            texts[student] = notebook_text(_draw(seeds[student]), None, student)
        if not replace and student not in old and path.exists() \
                and path.read_bytes() != texts[student].encode("utf-8"):
            raise RosterError(f"{path} exists and is not the notebook of {student!r} in this "
                              f"class (another class's, or changed); --force keeps it in "
                              f"kept/ and writes this class's")
    if not secret_path.exists() or read_secret(secret_path) != secret:
        write_atomically(secret_path, secret + "\n", mode=PRIVATE_MODE)
    _save_roster(folder, students)
    written, left, kept = [], [], []
    rows = [] if replace else list(old_rows)
    for k, student in enumerate(ids, start=1):
        path = folder / f"{student}.ipynb"
        if student not in texts:  # in the key, and there: the student's, left as it is
            left.append(path)
        else:
            text = texts[student].encode("utf-8")
            if path.exists() and path.read_bytes() != text:
                kept.append(keep_aside(path))
            if not path.exists() or path.read_bytes() != text:
                write_atomically(path, text, mode=STUDENT_MODE)
                written.append(path)
            else:
                left.append(path)
        if replace or student not in old:
            rows.append(old[student] if student in old else
                        key_row(student, seeds[student], _draw(seeds[student])))
        if progress is not None:
            progress(k, len(ids))
    key = folder / KEY_FILE
    text = csv_text(KEY_COLUMNS, rows)
    if not key.exists() or key.read_text(encoding="utf-8") != text:
        if replace and key.exists():
            kept.append(keep_aside(key))
        write_atomically(key, text, mode=PRIVATE_MODE)
    return Written(written, left, kept, key)


def notebook_name(seed: int) -> str:
    """The file name of the practice notebook for a seed: ``practice-N.ipynb``."""
    return f"practice-{int(seed)}.ipynb"
