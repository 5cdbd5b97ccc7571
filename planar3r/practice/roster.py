"""A class: a roster of student ids, a secret for the class, a seed per id drawn from both (the
same secret and id, the same exam, on any machine; without the secret nobody can tell a
student's exam from the id), one notebook each and the instructor's key."""

from __future__ import annotations

import functools
import hashlib
import hmac
import json
import re
import secrets
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NamedTuple

from ..exam import ExamData
from ..exam.variant import draw_variant
from .csvsafe import csv_text, read_dicts
from .files import PRIVATE_MODE, STUDENT_MODE, keep_aside, write_atomically
from .key import NAMES, answer_key
from .notebook import notebook_text, write_notebook  # noqa: F401 (handed on)
from .students import (  # noqa: F401 (a roster's names, as before)
    FIELD_HEADERS,
    HEADER_NAMES,
    HUB_USER_HEADERS,
    LMS_ID_COLUMNS,
    ROSTER_COLUMNS,
    ROSTER_FILE,
    STUDENT_ID,
    RosterError,
    Student,
    lms_of,
    read_class,
    read_roster,
)

#: Each roster draws an id's variant twice (to keep exams distinct, then to write it): once.
_draw = functools.lru_cache(maxsize=1024)(draw_variant)

#: The file beside ``key.csv`` that holds the class's secret (only the instructor's).
SECRET_FILE = "secret.txt"

#: The key of a class's roster, in its folder.
KEY_FILE = "key.csv"

#: A class secret: this many random bytes, written as hex digits.
SECRET_BYTES = 32

#: The column names of ``key.csv``: the id, the seed, then every answer (lists as JSON), then
#: the exam's data (:meth:`ExamData.as_dict` as JSON: what ``practice grade`` checks against,
#: whatever version of the package drew it).
KEY_COLUMNS = ("id", "seed", *NAMES, "exam")

#: Seeds derived from ids are below this (twelve decimal digits).
SEED_MODULUS = 10**12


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
        (:func:`~planar3r.practice.files.write_atomically`), the secret first, the key last.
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
    key_text = csv_text(KEY_COLUMNS, rows)
    if not key.exists() or key.read_text(encoding="utf-8") != key_text:
        if replace and key.exists():
            kept.append(keep_aside(key))
        write_atomically(key, key_text, mode=PRIVATE_MODE)
    return Written(written, left, kept, key)


def notebook_name(seed: int) -> str:
    """The file name of the practice notebook for a seed: ``practice-N.ipynb``."""
    return f"practice-{int(seed)}.ipynb"
