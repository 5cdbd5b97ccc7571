"""Handing out a class's notebooks on a JupyterHub: each student's own notebook into their own
server, through the contents API (:mod:`.hub`), never replacing one with answers in it.

Run again, it resumes: a student whose server holds their notebook already is left alone, and
late enrolees (added to the class's folder by ``planar3r practice --roster``) get theirs. What
happened to each student is written to ``handed-out.csv`` in the class's folder.
"""

from __future__ import annotations

import datetime
from pathlib import Path
from typing import Any, NamedTuple

from .csvsafe import csv_text
from .files import PRIVATE_MODE, write_atomically
from .grading import read_key
from .hub import JOBS, Contents, HubError, for_each_seat
from .notebook import notebook_text
from .reading import NotebookError, read_notebook
from .roster import read_key_rows, read_saved_class

#: Where a student's notebook goes in their server, by default (a path in their home).
SERVER_PATH = "planar3r-practice.ipynb"

#: The log of a hand-out, in the class's folder.
HANDED_OUT_FILE = "handed-out.csv"

#: Its columns.
HANDED_OUT_COLUMNS = ("id", "hub_user", "path", "status", "when", "detail")

#: What a student's row says: their notebook was put there now; it was there already; a
#: notebook was there that is not theirs to replace (answers in it, or another file); it could
#: not be handed out (no such hub user, a server that does not start).
STATUSES = ("handed out", "there already", "left as it was", "failed")


class Handed(NamedTuple):
    """One student's hand-out."""

    id: str
    hub_user: str
    status: str
    detail: str = ""


def has_answers(raw: bytes) -> bool:
    """Whether a notebook holds any answer (or cannot be read as a blank practice notebook)."""
    try:
        answers, _ = read_notebook(raw)
    except NotebookError:
        return True
    return any(a.status != "missing" for a in answers.values())


def _hand_out_one(student: str, text: bytes, path: str, contents: Contents) -> tuple[str, str]:
    model = contents.get(path)
    if model is not None:
        if model.get("type") == "directory":
            return "left as it was", f"{path} is a folder"
        if not isinstance(model.get("size"), int) or model["size"] > 2 * len(text) + 2**20:
            return "left as it was", "another file is there"
        found = contents.read_bytes(path)
        raw = found[0] if found else b""
        if raw == text:
            return "there already", ""
        try:
            _, owner = read_notebook(raw)
        except NotebookError:
            owner = None
        if owner != student or has_answers(raw):
            return "left as it was", ("a notebook with answers in it is there" if
                                      owner == student else "another file is there")
    contents.write_bytes(path, text)
    return "handed out", ""


def hand_out(servers: Any, folder: Path, path: str = SERVER_PATH, jobs: int = JOBS,
             progress=None) -> list[Handed]:
    """Put each student's notebook of the class in ``folder`` into their server at ``path``.

    The notebook is the one ``planar3r practice --roster`` wrote for them (written again from
    their seed in ``key.csv``, so the same bytes); the hub user is the one ``roster.csv`` names
    (the id itself by default). A notebook already at ``path`` is replaced only when it is that
    student's practice notebook with no answer in it.

    Parameters
    ----------
    servers
        The students' servers: a :class:`~planar3r.practice.hub.Hub` (anything with
        ``seat(user)``).
    folder : Path
        The class's folder (with ``key.csv``).
    path : str
        Where the notebook goes in each server (folders made as needed).

    Returns
    -------
    list of Handed
        One per student of the key, in its order; also written to ``folder/handed-out.csv``.
    """
    from ..exam.variant import draw_variant

    folder = Path(folder)
    rows = read_key_rows(folder)
    read_key(folder)  # a broken key is a GradingError before any server is touched
    people = read_saved_class(folder)
    users = [(row[0], people[row[0]].hub_user if row[0] in people else row[0]) for row in rows]
    seeds = {row[0]: int(row[1]) for row in rows}

    def job(student: str, contents: Contents) -> tuple[str, str]:
        text = notebook_text(draw_variant(seeds[student]), None, student).encode("utf-8")
        return _hand_out_one(student, text, path, contents)

    results = for_each_seat(servers, users, job, jobs, progress)
    out = []
    for (student, user), result in zip(users, results, strict=True):
        if isinstance(result, HubError):
            out.append(Handed(student, user, "failed", str(result)))
        else:
            out.append(Handed(student, user, *result))
    now = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    write_atomically(folder / HANDED_OUT_FILE, csv_text(
        HANDED_OUT_COLUMNS, [[h.id, h.hub_user, path, h.status, now, h.detail] for h in out]),
        mode=PRIVATE_MODE)
    return out
