"""A class: a roster of student ids, a seed per id (the same id, the same exam, on any
machine), one notebook each and the instructor's key."""

from __future__ import annotations

import csv
import hashlib
import json
import re
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from ..exam import ExamData
from ..variant import draw_variant
from .key import NAMES, answer_key
from .notebook import write_notebook

#: A first row whose first cell is one of these (case, spaces, '_' and '-' ignored) is a header.
HEADER_NAMES = frozenset({"id", "ids", "studentid", "student", "students", "login", "user",
                          "username", "userid", "email", "mail", "name", "matricola",
                          "matriculation", "matrikelnummer", "studentnumber", "number"})

#: A student id names the notebook file: letters, digits and ``. _ - @ +``, not starting with ``.``.
STUDENT_ID = re.compile(r"^[A-Za-z0-9_@+\-][A-Za-z0-9._@+\-]{0,99}$")

#: The column names of ``key.csv``: the id, the seed, then every answer (lists as JSON).
KEY_COLUMNS = ("id", "seed", *NAMES)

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
    rows = list(csv.reader(text.splitlines()))
    while rows and not any(cell.strip() for cell in rows[-1]):
        rows.pop()
    ids: list[str] = []
    seen: dict[str, tuple[str, int]] = {}
    for line, row in enumerate(rows, start=1):
        first = row[0].strip() if row else ""
        if line == 1 and re.sub(r"[\s_\-]", "", first.lower()) in HEADER_NAMES:
            continue
        if not first:
            raise RosterError(f"{path}, line {line}: empty student id")
        if not STUDENT_ID.match(first):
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


def student_seed(student_id: str, attempt: int = 0) -> int:
    """The seed of a student's exam: SHA-256 of the id, the same on every machine.

    ``seed = int(sha256("planar3r practice:" + id [+ "#attempt"])[:8 bytes]) mod 10^12``;
    ``attempt > 0`` gives further seeds, for the rare id whose exam another id already has.

    Examples
    --------
    >>> student_seed("s001") == student_seed("s001") != student_seed("s002")
    True
    >>> 0 <= student_seed("s001") < SEED_MODULUS
    True
    """
    text = f"planar3r practice:{student_id}" + (f"#{attempt}" if attempt else "")
    digest = hashlib.sha256(text.encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "big") % SEED_MODULUS


def roster_seeds(ids: Sequence[str],
                 seed_of: Callable[[str, int], int] = student_seed) -> dict[str, int]:
    """The seed of each id's exam, no two exams the same.

    Each id gets ``seed_of(id, 0)``; should two ids come to the same exam (the same seed, or
    the same drawn data), the one later in sorted order takes ``seed_of(id, 1)``, ``2``, ...
    until its exam is new. So an id's seed depends on the other ids only in that (astronomically
    rare) case, never on their order.

    Examples
    --------
    >>> seeds = roster_seeds(["s002", "s001"])
    >>> seeds["s001"] == student_seed("s001"), len(set(seeds.values()))
    (True, 2)
    """
    taken: dict[ExamData, str] = {}
    used: set[int] = set()
    seeds: dict[str, int] = {}
    for student in sorted(ids):
        attempt = 0
        while True:
            seed = seed_of(student, attempt)
            if seed not in used:
                data = draw_variant(seed)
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


def key_rows(seeds: dict[str, int]) -> list[list[str]]:
    """The rows of ``key.csv`` (after its header :data:`KEY_COLUMNS`): id, seed, answers."""
    rows = []
    for student, seed in seeds.items():
        key = answer_key(draw_variant(seed)).as_json()
        rows.append([student, str(seed), *(_csv_value(key[name]) for name in NAMES)])
    return rows


def write_roster(ids: Sequence[str], folder: Path) -> tuple[list[Path], Path]:
    """Write ``folder/<id>.ipynb`` for each id and the instructor's ``folder/key.csv``.

    Parameters
    ----------
    ids : sequence of str
        Student ids (as :func:`read_roster` gives them).
    folder : Path
        An existing folder.

    Returns
    -------
    notebooks : list of Path
        In the order of ``ids``.
    key : Path
        ``key.csv``: a header :data:`KEY_COLUMNS`, then one row per id (numbers at full
        precision; lists of pairs as JSON; units as in :data:`ANSWERS`).

    Raises
    ------
    OSError
        If a file cannot be written.
    """
    folder = Path(folder)
    seeds = roster_seeds(ids)
    notebooks = [write_notebook(folder / f"{student}.ipynb", draw_variant(seed), seed, student)
                 for student, seed in seeds.items()]
    key = folder / "key.csv"
    with open(key, "w", encoding="utf-8", newline="") as out:
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(KEY_COLUMNS)
        writer.writerows(key_rows(seeds))
    return notebooks, key


def notebook_name(seed: int) -> str:
    """The file name of the practice notebook for a seed: ``practice-N.ipynb``."""
    return f"practice-{int(seed)}.ipynb"
