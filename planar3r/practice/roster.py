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
from typing import Any

from ..exam import ExamData
from ..exam.variant import draw_variant
from ._files import write_atomically
from .key import NAMES, answer_key
from .notebook import write_notebook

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


def read_roster(path: Path) -> list[str]:
    """The student ids of a roster: the first column of a CSV file, a header row allowed.

    A first row whose first cell is a column name (:data:`HEADER_NAMES`: ``id``, ``student``,
    ``login``, ``email``, ...) is skipped. Blank lines at the end are ignored.

    Raises
    ------
    RosterError
        If an id is empty (a blank line or an empty first cell), is not a file name
        (:data:`STUDENT_ID`), or appears twice (also when two differ only in case, as their
        notebooks would be one file on some systems); if there is no id at all.
    OSError
        If the file cannot be read.

    Examples
    --------
    >>> import tempfile, os
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     roster = Path(folder) / "class.csv"
    ...     _ = roster.write_text("student_id,name\\ns001,Ada\\ns002,Alan\\n")
    ...     read_roster(roster)
    ['s001', 's002']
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
            rows.append((reader.line_num, row))
    except csv.Error as error:
        raise RosterError(f"{path}, line {reader.line_num}: not CSV ({error})") from None
    while rows and not any(cell.strip() for cell in rows[-1][1]):
        rows.pop()
    ids: list[str] = []
    seen: dict[str, tuple[str, int]] = {}
    for index, (line, row) in enumerate(rows):
        first = row[0].strip(" \t") if row else ""
        if index == 0 and re.sub(r"[\s_\-]", "", first.lower()) in HEADER_NAMES:
            continue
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
        ids.append(first)
    if not ids:
        raise RosterError(f"{path} has no student ids (one per line, in the first column)")
    return ids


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
                 seed_of: Callable[[str, int], int] | None = None) -> dict[str, int]:
    """The seed of each id's exam, no two exams the same.

    Each id gets ``seed_of(id, 0)`` (default: :func:`student_seed` under ``secret``); should two
    ids come to the same exam (the same seed, or the same drawn data), the one later in sorted
    order takes ``seed_of(id, 1)``, ``2``, ... until its exam is new. So an id's seed depends on
    the other ids only in that (astronomically rare) case, never on their order.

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
    for student in sorted(ids):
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


def write_roster(ids: Sequence[str], folder: Path, secret: str | None = None,
                 progress: Callable[[int, int], None] | None = None) -> tuple[list[Path], Path]:
    """Write ``folder/<id>.ipynb`` for each id, and the instructor's ``folder/key.csv`` and
    ``folder/secret.txt``.

    Parameters
    ----------
    ids : sequence of str
        Student ids (as :func:`read_roster` gives them).
    folder : Path
        An existing folder.
    secret : str, optional
        The class's secret (:func:`new_secret`). Default: the one in ``folder/secret.txt`` if
        there is one (so a roster written again gives the same exams), else a new one.
    progress : callable, optional
        Called as ``progress(done, total)`` after each notebook.

    Returns
    -------
    notebooks : list of Path
        In the order of ``ids``. No notebook holds its seed or the secret.
    key : Path
        ``key.csv``: a header :data:`KEY_COLUMNS`, then one row per id (numbers at full
        precision; lists of pairs as JSON; units as in :data:`ANSWERS`). Beside it
        ``secret.txt`` (readable by its owner only). Every file is written atomically
        (:func:`~planar3r.practice._files.write_atomically`), the secret first, the key last.

    Raises
    ------
    OSError
        If a file cannot be written.
    ValueError
        If ``secret`` (or the one in ``folder/secret.txt``) is not a secret.
    """
    folder = Path(folder)
    secret_path = folder / SECRET_FILE
    if secret is None:
        secret = read_secret(secret_path) if secret_path.exists() else new_secret()
    secret = check_secret(secret)
    seeds = roster_seeds(ids, secret)
    write_atomically(secret_path, secret + "\n", mode=0o600)
    notebooks, rows = [], []
    for k, (student, seed) in enumerate(seeds.items(), start=1):
        data = _draw(seed)
        notebooks.append(write_notebook(folder / f"{student}.ipynb", data, None, student))
        rows.append(key_row(student, seed, data))
        if progress is not None:
            progress(k, len(seeds))
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(KEY_COLUMNS)
    writer.writerows(rows)
    key = write_atomically(folder / KEY_FILE, text.getvalue())
    return notebooks, key


def notebook_name(seed: int) -> str:
    """The file name of the practice notebook for a seed: ``practice-N.ipynb``."""
    return f"practice-{int(seed)}.ipynb"
