"""``planar3r practice``: a practice notebook for a seed, or one for each student of a roster
(resumed, late enrolees added), and ``planar3r practice grade``."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from ..exam.solution import build_solution, solution_markdown
from ..exam.variant import draw_variant
from ..practice import escaping
from ..practice.files import KEPT_DIR, keep_aside
from ..practice.notebook import notebook_text
from .common import Parser, fail, parse_seed, print_json, progress_bar


def add_practice_command(commands) -> None:
    """The ``practice`` subcommand's parser (see :mod:`planar3r.practice`)."""
    practice = commands.add_parser(
        "practice", help="write a practice notebook whose answers check themselves",
        description="Write a practice notebook: the statement of the variant that 'planar3r "
                    "variant --seed N' draws, its questions, and after each one an answer cell "
                    "and a check cell that says whether the answer is right (with a hint when "
                    "it is not). For a class, one notebook per student id of a roster, each "
                    "with its own exam.")
    source = practice.add_mutually_exclusive_group(required=True)
    source.add_argument("--seed", metavar="N",
                        help="seed of the variant, a non-negative integer: writes "
                             "DIR/practice-N.ipynb")
    source.add_argument("--roster", metavar="FILE.csv", type=Path,
                        help="student ids in the first column of a CSV file (a header row such "
                             "as 'id' or 'student' is skipped; a Canvas or Moodle export is "
                             "read as it is; a column hub_user names each id's hub user): "
                             "writes DIR/<id>.ipynb for each, DIR/key.csv with every id's seed "
                             "and answers, DIR/roster.csv, and DIR/secret.txt, the class's "
                             "secret the seeds are drawn from (same secret and id, same exam; "
                             "without it no one can tell an exam from the id). Keep key.csv and "
                             "secret.txt to yourself; hand out the notebooks. Run again, it "
                             "writes what is missing and leaves what is there")
    practice.add_argument("--out", metavar="DIR",
                          help="where to write the notebooks (created if missing)")
    practice.add_argument("--secret", metavar="FILE", type=Path,
                          help="with --roster: the class's secret from FILE (a secret.txt that "
                               "a roster wrote), so that the same ids get the same exams; "
                               "default: DIR's secret.txt if there is one, else a new secret")
    practice.add_argument("--key", action="store_true",
                          help="with --seed: print the answers as JSON (lengths in m, angles "
                               "in deg, H_max in m^2, T in s)")
    practice.add_argument("--markdown", action="store_true",
                          help="with --key: print the worked solution instead, as 'planar3r "
                               "solve' prints it")
    practice.add_argument("--id-column", metavar="NAME",
                          help="with --roster: the roster's column of the student ids (default: "
                               "its first column; for a Canvas export 'SIS Login ID', for a "
                               "Moodle export 'Email address')")
    practice.add_argument("--force", action="store_true",
                          help="replace the notebook that exists in DIR (with --roster: the "
                               "key.csv of another roster, and every notebook of this one), "
                               "each first kept in DIR/kept/, so that no answer is lost; DIR's "
                               "secret.txt is kept, so the same ids get the same exams. Not "
                               "needed to add late enrolees or to resume a roster's writing")
    practice.epilog = ("To grade the notebooks handed in: planar3r practice grade DIR [--out "
                       "FILE] (see planar3r practice grade --help).")


def _prepare_out(prog: str, folder: Path) -> None:
    """Create ``folder`` (refused, nothing changed, when it cannot be)."""
    if folder.exists() and not folder.is_dir():
        fail(prog, f"--out: {folder} is a file, not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        fail(prog, f"--out: cannot create the folder {folder}: {error.strerror or error}")
    if not os.access(folder, os.W_OK):
        fail(prog, f"--out: cannot write to {folder}: permission denied")


def _refuse_another_roster(prog: str, folder: Path, ids: list[str], force: bool) -> None:
    """A folder whose key holds ids that this roster lacks holds another class: refused unless
    forced (nothing changed). A roster with every id of the key, and more, adds late
    enrolees."""
    from .. import practice
    from ..practice.roster import read_key_rows

    try:
        rows = read_key_rows(folder)
    except (practice.RosterError, OSError, UnicodeDecodeError) as error:
        fail(prog, f"--out: {folder / practice.KEY_FILE} cannot be read ({error}); move it "
                    f"away")
    gone = [row[0] for row in rows if row[0] not in set(ids)]
    if gone and not force:
        more = f" (and {len(gone) - 1} more)" if len(gone) > 1 else ""
        fail(prog, f"--out: {folder} already holds a roster's key ({practice.KEY_FILE}) with "
                    f"{escaping.terminal_text(gone[0])!r}{more}, not in this roster; a roster "
                    f"with every id of the key adds the new ones; --force replaces the key "
                    f"(the old one, and every notebook that differs, kept in kept/; the secret "
                    f"is kept)")


def run_practice(prog: str, args: argparse.Namespace) -> int:
    """``planar3r practice``: a notebook for a seed (or its key), or one per id of a roster."""
    from .. import practice

    if args.out is not None:
        if not args.out.strip():
            fail(prog, "--out: DIR must be a directory path, got an empty string")
        args.out = Path(args.out)
    if args.secret is not None and args.roster is None:
        fail(prog, "--secret goes with --roster (a class's secret)")
    if args.id_column is not None and args.roster is None:
        fail(prog, "--id-column goes with --roster (the roster's column of the ids)")
    if args.markdown and not args.key:
        fail(prog, "--markdown goes with --key (the worked solution instead of the JSON key)")
    if args.roster is not None:
        return _write_class(prog, args)
    seed = parse_seed(prog, args.seed)
    if args.out is None and not args.key:
        fail(prog, "--seed N needs --out DIR (to write the notebook) or --key (to print the "
                    "answers)")
    data = draw_variant(seed)
    if args.out is not None:
        path = args.out / practice.notebook_name(seed)
        _prepare_out(prog, args.out)
        text = notebook_text(data, seed).encode("utf-8")
        if path.exists() and path.read_bytes() != text:
            if not args.force:
                fail(prog, f"--out: {path} exists, and the answers in it would be lost; "
                            f"--force replaces it (keeping it in {args.out / KEPT_DIR})")
            keep_aside(path)
        try:
            practice.write_notebook(path, data, seed)
        except OSError as error:
            fail(prog, f"--out: cannot write {path}: {error.strerror or error}")
        if not args.key:
            sys.stdout.write(f"wrote {path}\n")
    if args.key and args.markdown:
        sys.stdout.write(solution_markdown(build_solution(data)))
    elif args.key:
        print_json(practice.answer_key(data).as_json())
    return 0


def _write_class(prog: str, args: argparse.Namespace) -> int:
    """``planar3r practice --roster FILE --out DIR``: written, resumed, or late enrolees added."""
    from .. import practice

    if args.key:
        fail(prog, "--key goes with --seed; a roster's answers are written to DIR/key.csv")
    if args.out is None:
        fail(prog, "--roster needs --out DIR, the folder for the notebooks and key.csv")
    try:
        students = practice.read_class(args.roster, args.id_column)
    except practice.RosterError as error:
        fail(prog, f"--roster: {escaping.terminal_text(str(error))}")
    except OSError as error:
        fail(prog, f"--roster: cannot read {args.roster}: {error.strerror or error}")
    secret = None
    if args.secret is not None:
        try:
            secret = practice.read_secret(args.secret)
        except ValueError as error:
            fail(prog, f"--secret: {args.secret}: {error}")
        except OSError as error:
            fail(prog, f"--secret: cannot read {args.secret}: {error.strerror or error}")
    elif (args.out / practice.SECRET_FILE).exists():
        try:
            practice.read_secret(args.out / practice.SECRET_FILE)
        except (ValueError, OSError) as error:
            fail(prog, f"--out: {args.out / practice.SECRET_FILE} holds no secret "
                        f"({error}); move it away or give --secret FILE")
    if args.out.is_dir():
        _refuse_another_roster(prog, args.out, [s.id for s in students], args.force)
    _prepare_out(prog, args.out)
    try:
        done = practice.write_roster(
            students, args.out, secret, progress=progress_bar("writing notebooks",
                                                               len(students)),
            replace=args.force)
    except practice.RosterError as error:
        fail(prog, f"--out: {escaping.terminal_text(str(error))}")
    except OSError as error:
        fail(prog, f"--out: cannot write to {args.out}: {error.strerror or error}")
    there = f" ({len(done.left)} already there, left as they were)" if done.left else ""
    kept = (f"; {len(done.kept)} files that differed kept in {args.out / KEPT_DIR}"
            if done.kept else "")
    sys.stdout.write(f"wrote {len(done.written)} practice notebooks to {args.out}{there}, and "
                     f"the key {done.key} (with the class's secret beside it, "
                     f"{practice.SECRET_FILE}: keep both to yourself){kept}\n")
    return 0


def _grade_parser() -> Parser:
    parser = Parser(
        prog="planar3r practice grade",
        description="Grade the practice notebooks handed in for a roster: read DIR/key.csv and "
                    "every DIR/<id>.ipynb (never running them: each answer is read from its "
                    "answer cell when it is a value written with numbers, arithmetic and math "
                    "functions, else from what the check cell recorded), and write "
                    "grades.csv (id, one column per answer: right, wrong, missing or "
                    "unreadable, score, of, problem, saved, late, then the instructor's own "
                    "columns, kept from the grades.csv before, which is kept in DIR/kept/), a "
                    "summary beside it (grades.md), a bar chart of the share right per answer "
                    "(grades.png) and one feedback file per student (DIR/feedback/<id>.md: "
                    "their verdicts, hints and score; 'practice return' puts them into their "
                    "servers). Exit status 0 when every notebook was read, 1 when some could "
                    "not be, 2 for bad input.")
    parser.add_argument("folder", metavar="DIR",
                        help="the folder the roster was written to, with the notebooks handed "
                             "in copied back into it")
    parser.add_argument("--out", metavar="FILE",
                        help="where to write grades.csv (default: DIR/grades.csv); the summary "
                             "and chart go beside it, as FILE with .md and .png")
    parser.add_argument("--with-solution", action="store_true",
                        help="add the worked solution of each student's exam to their "
                             "feedback file (without it, the feedback gives verdicts and hints "
                             "only)")
    return parser


def run_grade(argv: Sequence[str]) -> int:
    """``planar3r practice grade DIR [--out FILE]``."""
    from ..practice import grading

    parser = _grade_parser()
    args = parser.parse_args(argv)
    prog = parser.prog
    if not args.folder.strip():
        fail(prog, "DIR must be a directory path, got an empty string")
    folder = Path(args.folder)
    if not folder.is_dir():
        fail(prog, f"DIR: {folder} is not a folder")
    if args.out is not None and not args.out.strip():
        fail(prog, "--out: FILE must be a file path, got an empty string")
    out = Path(args.out) if args.out is not None else folder / "grades.csv"
    if out.is_dir():
        fail(prog, f"--out: {out} is a folder, not a file")
    if not out.parent.is_dir():
        fail(prog, f"--out: the folder {out.parent} does not exist")
    from ..practice.feedback import FEEDBACK_DIR, write_feedback

    try:
        key = grading.read_key(folder)
        report = grading.grade_folder(folder, progress=progress_bar("grading", len(key)))
    except grading.GradingError as error:
        fail(prog, escaping.terminal_text(str(error)))
    try:
        written, markdown, chart = grading.write_grades(report, out)
    except OSError as error:
        fail(prog, f"--out: cannot write {out}: {error.strerror or error}")
    try:
        feedback = write_feedback(report, folder, {s: data for s, data, _ in key},
                                  args.with_solution)
    except OSError as error:
        fail(prog, f"cannot write {folder / FEEDBACK_DIR}: {error.strerror or error}")
    for line in grading.summary_lines(report):
        sys.stdout.write(escaping.terminal_text(line) + "\n")
    sys.stdout.write(f"\nwrote {written}, the summary {markdown} and its chart {chart}, and "
                     f"{len(feedback)} feedback files to {folder / FEEDBACK_DIR}\n")
    for student in report.unknown:
        shown = escaping.terminal_text(student)
        sys.stderr.write(f"{prog}: {shown}.ipynb: '{shown}' is not in the key, not graded\n")
    return 1 if report.unread else 0
