"""Collecting a class's notebooks from a JupyterHub: each student's notebook copied back from
their server as ``<id>.ipynb`` in the class's folder -- bytes through the contents API
(:mod:`.hub`), never opened in a kernel -- with when it was last saved and whether that is after
the due time, in ``collected.csv``.

An earlier collected copy that differs is kept in ``kept/`` first. A student without a hub user,
whose server does not start, or whose server holds no notebook at the path is reported missing
(an earlier copy of theirs stays where it is, and says so).
"""

from __future__ import annotations

import datetime
from pathlib import Path
from typing import Any, NamedTuple

from .csvsafe import csv_text
from .files import PRIVATE_MODE, keep_aside, write_atomically
from .grading import COLLECTED_FILE
from .handout import SERVER_PATH
from .hub import JOBS, Contents, HubError, for_each_seat
from .reading import MAX_NOTEBOOK_BYTES
from .roster import read_key_rows, read_saved_class

#: The columns of ``collected.csv``: the id, its hub user, ``collected`` or ``missing``, when the
#: notebook was last saved (UTC, ISO 8601, as the server says), ``yes`` if that is after the due
#: time (``no`` if not, empty without one), and what went wrong.
COLLECTED_COLUMNS = ("id", "hub_user", "status", "saved", "late", "problem")


class Collected(NamedTuple):
    """One student's collection."""

    id: str
    hub_user: str
    status: str
    saved: str = ""
    late: str = ""
    problem: str = ""


def parse_time(text: str) -> datetime.datetime:
    """An ISO 8601 time (``2027-01-11T12:00``, ``...Z``, ``...+01:00``) as an aware datetime; a
    time without a zone is this machine's local time.

    >>> parse_time("2027-01-11T12:00:00Z").isoformat()
    '2027-01-11T12:00:00+00:00'

    Raises
    ------
    ValueError
        If it is not such a time.
    """
    moment = datetime.datetime.fromisoformat(text.strip().replace("Z", "+00:00"))
    return moment if moment.tzinfo is not None else moment.astimezone()


def _utc(text: str) -> str:
    return parse_time(text).astimezone(datetime.timezone.utc).isoformat()


def _collect_one(student: str, path: str, contents: Contents) -> tuple[bytes | None, str, str]:
    model = contents.get(path)
    if model is None:
        return None, "", f"no notebook at {path} in their server"
    if model.get("type") == "directory":
        return None, "", f"{path} is a folder in their server"
    size = model.get("size")
    if isinstance(size, int) and size > MAX_NOTEBOOK_BYTES:
        return None, "", f"{path} is larger than {MAX_NOTEBOOK_BYTES // 2**20} MB, not collected"
    found = contents.read_bytes(path)
    if found is None:
        return None, "", f"no notebook at {path} in their server"
    raw, model = found
    return raw, str(model.get("last_modified") or ""), ""


def collect(servers: Any, folder: Path, path: str = SERVER_PATH,
            due: datetime.datetime | None = None, jobs: int = JOBS,
            progress=None) -> list[Collected]:
    """Copy each student's notebook at ``path`` in their server to ``folder/<id>.ipynb``.

    Parameters
    ----------
    servers
        The students' servers: a :class:`~planar3r.practice.hub.Hub` (anything with
        ``seat(user)``; a stopped server is started for the copy and stopped again).
    folder : Path
        The class's folder (with ``key.csv``; ``roster.csv`` names the hub users).
    path : str
        Where the notebook is in each server.
    due : datetime, optional
        The due time: a notebook last saved after it is late.

    Returns
    -------
    list of Collected
        One per student of the key, in its order; also written to ``folder/collected.csv``.
    """
    folder = Path(folder)
    rows = read_key_rows(folder)
    people = read_saved_class(folder)
    users = [(row[0], people[row[0]].hub_user if row[0] in people else row[0]) for row in rows]

    def job(student: str, contents: Contents) -> tuple[bytes | None, str, str]:
        return _collect_one(student, path, contents)

    results = for_each_seat(servers, users, job, jobs, progress)
    out = []
    for (student, user), result in zip(users, results, strict=True):
        raw, saved, problem = (None, "", str(result)) if isinstance(result, HubError) else result
        target = folder / f"{student}.ipynb"
        if raw is None:
            if target.exists():
                problem += f"; the copy in {target.name} from before is kept"
            out.append(Collected(student, user, "missing", problem=problem))
            continue
        if target.exists() and target.read_bytes() != raw:
            keep_aside(target)
        if not target.exists() or target.read_bytes() != raw:
            write_atomically(target, raw, mode=PRIVATE_MODE)
        try:
            saved = _utc(saved) if saved else ""
        except ValueError:
            saved = ""
        late = "" if due is None or not saved else \
            ("yes" if parse_time(saved) > due else "no")
        out.append(Collected(student, user, "collected", saved, late, ""))
    write_atomically(folder / COLLECTED_FILE, csv_text(COLLECTED_COLUMNS, out),
                     mode=PRIVATE_MODE)
    return out
