"""``planar3r practice export CLASS_DIR --lms canvas|moodle``: the class's ``grades.csv`` as a
gradebook file its LMS imports as it is (:mod:`planar3r.practice.lms`)."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

from ..practice import escaping
from .common import Parser, fail


def _parser() -> Parser:
    from ..practice.lms import DEFAULT_ASSIGNMENT, DEFAULT_POINTS, LMS

    parser = Parser(
        prog="planar3r practice export",
        description="Write the class's grades (CLASS_DIR/grades.csv, with the instructor's own "
                    "columns) as a gradebook file the LMS imports as it is: Canvas's gradebook "
                    "CSV (Student, ID, SIS User ID, SIS Login ID, Section, the assignment's "
                    "column and its 'Points Possible' row) or Moodle's grade import CSV (keyed "
                    "by username, email address or ID number), with the points of every "
                    "answer, the total and the percentage. The students are named as the "
                    "roster named them (a Canvas or Moodle export read with --roster).")
    parser.add_argument("folder", metavar="CLASS_DIR",
                        help="the class's folder, graded by 'planar3r practice grade'")
    parser.add_argument("--lms", required=True, choices=LMS, help="the LMS to import it into")
    parser.add_argument("--points", metavar="NAME=P,...",
                        help=f"points of answers (default {DEFAULT_POINTS:g} each) and of the "
                             f"instructor's columns of grades.csv (needed for each that holds "
                             f"points), e.g. r1=2,H_expression=3")
    parser.add_argument("--assignment", metavar="NAME", default=DEFAULT_ASSIGNMENT,
                        help=f"the assignment's name in the LMS (default: {DEFAULT_ASSIGNMENT}; "
                             f"in Canvas 'Name (id)' for an existing assignment)")
    parser.add_argument("--grades", metavar="FILE",
                        help="the grades to export (default: CLASS_DIR/grades.csv)")
    parser.add_argument("--out", metavar="FILE",
                        help="where to write it (default: CLASS_DIR/canvas.csv or moodle.csv)")
    return parser


def run(argv: Sequence[str]) -> int:
    """Parse ``argv`` and write the gradebook file; the exit status."""
    from ..practice.files import PRIVATE_MODE, keep_aside, write_atomically
    from ..practice.lms import ExportError, canvas_csv, moodle_csv, parse_points, read_grades
    from ..practice.roster import read_saved_class

    parser = _parser()
    args = parser.parse_args(argv)
    prog = parser.prog
    if not args.folder.strip():
        fail(prog, "CLASS_DIR must be a directory path, got an empty string")
    folder = Path(args.folder)
    if not folder.is_dir():
        fail(prog, f"CLASS_DIR: {folder} is not a folder")
    name = args.assignment.strip()
    if not name or not name.isprintable():
        fail(prog, f"--assignment: NAME must be printable text, got "
                    f"{escaping.terminal_text(args.assignment[:40])!r}")
    out = Path(args.out) if args.out else folder / f"{args.lms}.csv"
    try:
        points = parse_points(args.points)
        manual, rows = read_grades(Path(args.grades) if args.grades else folder / "grades.csv")
        unknown = [p for p in points if p not in manual and p not in _answer_names()]
        if unknown:
            raise ExportError(f"--points: {unknown[0]!r} is neither an answer nor a column of "
                              f"grades.csv")
        people = read_saved_class(folder)
        write = canvas_csv if args.lms == "canvas" else moodle_csv
        text = write(rows, manual, people, points, name)
    except ExportError as error:
        fail(prog, escaping.terminal_text(str(error)))
    try:
        if out.exists() and out.read_text(encoding="utf-8") != text:
            keep_aside(out)
        write_atomically(out, text, mode=PRIVATE_MODE)
    except OSError as error:
        fail(prog, f"--out: cannot write {out}: {error.strerror or error}")
    sys.stdout.write(f"wrote {out}: {len(rows)} students, for {args.lms.capitalize()}'s "
                     f"gradebook import\n")
    return 0


def _answer_names() -> tuple[str, ...]:
    from ..practice.key import NAMES

    return NAMES
