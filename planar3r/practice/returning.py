"""Returning the feedback: each student's ``feedback/<id>.md`` (written by ``practice grade``)
into their own server, beside their notebook (``<notebook>-feedback.md``), through the contents
API (:mod:`.hub`). Only their own file reaches a student."""

from __future__ import annotations

import posixpath
from pathlib import Path
from typing import Any, NamedTuple

from .feedback import FEEDBACK_DIR
from .handout import SERVER_PATH
from .hub import JOBS, Contents, HubError, for_each_seat
from .roster import read_key_rows, read_saved_class


class Returned(NamedTuple):
    """One student's return: ``returned``, ``no feedback`` (none written for them yet) or
    ``failed``, and where it went or what went wrong."""

    id: str
    hub_user: str
    status: str
    detail: str = ""


def feedback_path(path: str) -> str:
    """Where the feedback goes in a student's server, for their notebook at ``path``.

    >>> feedback_path("course/planar3r-practice.ipynb")
    'course/planar3r-practice-feedback.md'
    """
    stem, _ = posixpath.splitext(path.strip("/"))
    return stem + "-feedback.md"


def return_feedback(servers: Any, folder: Path, path: str = SERVER_PATH, jobs: int = JOBS,
                    progress=None) -> list[Returned]:
    """Put each student's feedback file into their server, beside their notebook at ``path``
    (:func:`feedback_path`); one :class:`Returned` per student of the key, in its order."""
    folder = Path(folder)
    rows = read_key_rows(folder)
    people = read_saved_class(folder)
    users = [(row[0], people[row[0]].hub_user if row[0] in people else row[0]) for row in rows]
    files = {student: folder / FEEDBACK_DIR / f"{student}.md" for student, _ in users}
    target = feedback_path(path)
    with_feedback = [(s, u) for s, u in users if files[s].is_file()]

    def job(student: str, contents: Contents) -> str:
        contents.write_bytes(target, files[student].read_bytes())
        return target

    results = dict(zip(with_feedback, for_each_seat(servers, with_feedback, job, jobs,
                                                    progress), strict=True))
    out = []
    for student, user in users:
        result = results.get((student, user))
        if result is None:  # not among the jobs: no feedback to return
            out.append(Returned(student, user, "no feedback",
                                f"no {FEEDBACK_DIR}/{student}.md: run practice grade first"))
        elif isinstance(result, HubError):
            out.append(Returned(student, user, "failed", str(result)))
        else:
            out.append(Returned(student, user, "returned", result))
    return out
