"""``planar3r practice hand-out | collect | return | export``: a class on a JupyterHub, through
its REST API (never its filesystem: the same commands with every spawner), and its grades for
the LMS.

The instructor's token is read from ``JUPYTERHUB_API_TOKEN`` (the hub's convention); ``--hub
URL`` is the hub's public address. Exit status 0 when every student was served, 1 when some
were not (each named on stderr), 2 for bad input.
"""

from __future__ import annotations

import os
import sys
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

from ..practice import escaping
from ..practice.handout import SERVER_PATH
from ..practice.hub import JOBS, Hub, HubError
from .common import Parser, fail, progress_bar

#: The environment variable that holds the instructor's token.
TOKEN_ENV = "JUPYTERHUB_API_TOKEN"


def _hub_parser(name: str, description: str) -> Parser:
    parser = Parser(prog=f"planar3r practice {name}", description=description)
    parser.add_argument("folder", metavar="CLASS_DIR",
                        help="the class's folder, as 'planar3r practice --roster FILE --out "
                             "CLASS_DIR' wrote it")
    parser.add_argument("--hub", metavar="URL", required=True,
                        help="the hub's public URL, as students open it (the instructor's "
                             f"token is read from {TOKEN_ENV})")
    parser.add_argument("--path", metavar="PATH", default=SERVER_PATH,
                        help=f"where each student's notebook is in their server (default: "
                             f"{SERVER_PATH}, in their home)")
    parser.add_argument("--jobs", metavar="N", type=int, default=JOBS,
                        help=f"how many students' servers to work on at once (default: {JOBS})")
    return parser


def _folder(prog: str, text: str) -> Path:
    from ..practice import KEY_FILE

    if not text.strip():
        fail(prog, "CLASS_DIR must be a directory path, got an empty string")
    folder = Path(text)
    if not folder.is_dir():
        fail(prog, f"CLASS_DIR: {folder} is not a folder")
    if not (folder / KEY_FILE).is_file():
        fail(prog, f"CLASS_DIR: {folder / KEY_FILE} not found: use the folder a roster was "
                    f"written to (planar3r practice --roster FILE.csv --out CLASS_DIR)")
    return folder


def _hub(prog: str, args) -> Hub:
    token = os.environ.get(TOKEN_ENV, "").strip()
    if not token:
        fail(prog, f"{TOKEN_ENV} is not set: it must hold the instructor's API token (the "
                    f"hub's admin page, or 'jupyterhub token NAME')")
    if args.jobs < 1 or args.jobs > 64:
        fail(prog, f"--jobs: N must be from 1 to 64, got {args.jobs}")
    path = args.path.strip().strip("/")
    if not path or ".." in path.split("/"):
        fail(prog, f"--path: PATH must be a file's path in the student's home, got "
                    f"{args.path!r}")
    args.path = path
    try:
        hub = Hub(args.hub, token)
        hub.check()
    except ValueError as error:
        fail(prog, str(error))
    except HubError as error:
        fail(prog, f"--hub: {escaping.terminal_text(str(error))}")
    return hub


def _report(prog: str, what: str, rows, ok: Sequence[str]) -> int:
    counts = Counter(row.status for row in rows)
    for row in rows:
        if row.status not in ok:
            detail = getattr(row, "detail", "") or getattr(row, "problem", "")
            sys.stderr.write(f"{prog}: {escaping.terminal_text(row.id)} (hub user "
                             f"{escaping.terminal_text(row.hub_user)}): {row.status}"
                             f"{': ' + escaping.terminal_text(detail) if detail else ''}\n")
    sys.stdout.write(f"{what}: " + ", ".join(f"{n} {status}" for status, n in counts.items())
                     + f" (of {len(rows)} students)\n")
    return 0 if all(row.status in ok for row in rows) else 1


def run_hand_out(argv: Sequence[str]) -> int:
    """``planar3r practice hand-out CLASS_DIR --hub URL``."""
    from ..practice.handout import HANDED_OUT_FILE, hand_out

    parser = _hub_parser("hand-out", "Put each roster student's notebook into their own server "
                         "on a JupyterHub, through the hub's REST API and the Jupyter Server "
                         "contents API (a stopped server is started through the hub, and "
                         "stopped again after). A notebook already there with answers in it is "
                         "never replaced. Run it again to resume, or after 'planar3r practice "
                         "--roster' added late enrolees: each gets theirs, nobody else's is "
                         "touched. What happened to each student: CLASS_DIR/handed-out.csv.")
    args = parser.parse_args(argv)
    prog = parser.prog
    folder = _folder(prog, args.folder)
    hub = _hub(prog, args)
    rows = hand_out(hub, folder, args.path, args.jobs, progress_bar("handing out",
                                                                      _count(folder)))
    code = _report(prog, "hand-out", rows, ("handed out", "there already"))
    sys.stdout.write(f"wrote {folder / HANDED_OUT_FILE}\n")
    return code


def run_collect(argv: Sequence[str]) -> int:
    """``planar3r practice collect CLASS_DIR --hub URL [--due ISO-TIME]``."""
    from ..practice.collect import collect, parse_time
    from ..practice.grading import COLLECTED_FILE

    parser = _hub_parser("collect", "Copy each student's notebook back from their server into "
                         "CLASS_DIR/<id>.ipynb, as data (never opened in a kernel), keeping "
                         "an earlier collected copy that differs in CLASS_DIR/kept/; "
                         "CLASS_DIR/collected.csv says when each was last saved and whether "
                         "that is after --due. A student without a server or a notebook is "
                         "reported missing. Then: planar3r practice grade CLASS_DIR.")
    parser.add_argument("--due", metavar="ISO-TIME",
                        help="the due time, e.g. 2027-01-11T12:00+01:00 (without a zone: this "
                             "machine's local time); a notebook saved after it is late")
    args = parser.parse_args(argv)
    prog = parser.prog
    due = None
    if args.due is not None:
        try:
            due = parse_time(args.due)
        except ValueError:
            fail(prog, f"--due: ISO-TIME must be a time such as 2027-01-11T12:00+01:00, got "
                        f"{escaping.terminal_text(args.due[:40])!r}")
    folder = _folder(prog, args.folder)
    hub = _hub(prog, args)
    rows = collect(hub, folder, args.path, due, args.jobs, progress_bar("collecting",
                                                                          _count(folder)))
    code = _report(prog, "collect", rows, ("collected",))
    late = [row.id for row in rows if row.late == "yes"]
    if late:
        sys.stdout.write(f"late ({len(late)}): "
                         + ", ".join(escaping.terminal_text(i) for i in late) + "\n")
    sys.stdout.write(f"wrote {folder / COLLECTED_FILE}\n")
    return code


def run_return(argv: Sequence[str]) -> int:
    """``planar3r practice return CLASS_DIR --hub URL``."""
    from ..practice.returning import feedback_path, return_feedback

    parser = _hub_parser("return", "Put each student's feedback file (CLASS_DIR/feedback/"
                         "<id>.md, written by 'planar3r practice grade') into their own "
                         "server, beside their notebook (PATH without .ipynb, then "
                         "-feedback.md).")
    args = parser.parse_args(argv)
    prog = parser.prog
    folder = _folder(prog, args.folder)
    hub = _hub(prog, args)
    rows = return_feedback(hub, folder, args.path, args.jobs,
                           progress_bar("returning", _count(folder)))
    code = _report(prog, "return", rows, ("returned",))
    sys.stdout.write(f"each into {feedback_path(args.path)} in the student's server\n")
    return code


def _count(folder: Path) -> int:
    from ..practice.roster import read_key_rows

    return len(read_key_rows(folder))


def run_export(argv: Sequence[str]) -> int:
    """``planar3r practice export CLASS_DIR --lms canvas|moodle``."""
    from .export import run

    return run(argv)


#: ``planar3r practice COMMAND``: the class's commands on a hub and for the LMS.
COURSE_COMMANDS = {"hand-out": run_hand_out, "collect": run_collect, "return": run_return,
                   "export": run_export}
