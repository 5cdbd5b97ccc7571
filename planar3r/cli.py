"""The command line: ``planar3r solve``, ``planar3r variant`` and ``planar3r practice``.

``planar3r solve`` solves the exam for any numbers (the exam's own by default) and prints the
solution sheet as Markdown, or as JSON with ``--json``; ``planar3r variant --seed N`` draws a new
variant with a good exam in it and prints its statement (and, with ``--solution``, its solution);
``planar3r practice`` writes practice notebooks with answers that check themselves, for one seed
or a class's roster, and prints their key. ``--figures DIR`` adds the solution's figures as PNG
files. All the computing is done by :mod:`planar3r.exam.solution`, :mod:`planar3r.exam.variant` and
:mod:`planar3r.practice`; this module parses and prints.

Bad input (a non-number, a length or bound out of its range, a pose out of reach, a bad roster)
ends the command with a one-line message on stderr and exit status 2.

Examples
--------
In a shell (``python -m planar3r`` is the same command)::

    planar3r solve                                    # the exam's solution, Markdown
    planar3r solve --lengths 1 0.8 0.5 --goal 1.2 0.3 30 --json
    planar3r solve --figures figs/                    # also figs/*.png
    planar3r variant --seed 7 --solution              # a new exam and its solution
    planar3r variant --seed 7 --json > variant7.json
    planar3r practice --seed 7 --out practice/       # practice/practice-7.ipynb, checked answers
    planar3r practice --roster class.csv --out class/ # class/<id>.ipynb, key.csv, secret.txt
    planar3r practice grade class/                    # class/grades.csv, .md and .png
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import urllib.parse
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

from . import __version__, exam
from .core import formats
from .exam import DataError, ExamData
from .exam.solution import Solution, build_solution, solution_markdown
from .exam.variant import draw_variant, statement_markdown

#: Exit status for bad input (as argparse uses for usage errors).
EXIT_BAD_INPUT = 2

#: Negative numbers in any float notation (``-1``, ``-.5``, ``-1e-3``, ``-inf``) are values, not
#: options: argparse's own pattern misses exponents and infinities.
_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$",
                              re.IGNORECASE)


def _exam_defaults() -> ExamData:
    """The exam's data in the statement's units (from :mod:`planar3r.exam`)."""
    return ExamData(exam.LENGTHS, exam.START, exam.GOAL, exam.V_DEG_S, exam.A_DEG_S2)


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line on stderr and exit status 2."""

    def parse_known_args(self, args=None, namespace=None):
        """argparse's, with every negative number (:data:`_NEGATIVE_NUMBER`) a value, not an
        option: such a word is handed to argparse with a space in front (so that it does not
        start with ``-``) and given back as typed in the values parsed."""
        words = sys.argv[1:] if args is None else list(args)
        words = [f" {w}" if isinstance(w, str) and _NEGATIVE_NUMBER.match(w) else w
                 for w in words]
        parsed, rest = super().parse_known_args(words, namespace)
        for name, value in vars(parsed).items():
            setattr(parsed, name, _as_typed(value))
        return parsed, [_as_typed(w) for w in rest]

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _as_typed(value: Any) -> Any:
    """A word (or the words of a list) that :meth:`_Parser.parse_known_args` shielded, as typed.

    >>> _as_typed([" -1e-3", "2", " -x"]), _as_typed(" -inf"), _as_typed(3)
    (['-1e-3', '2', ' -x'], '-inf', 3)
    """
    if isinstance(value, list):
        return [_as_typed(v) for v in value]
    if isinstance(value, str) and value[:1] == " " and _NEGATIVE_NUMBER.match(value[1:]):
        return value[1:]
    return value


def _typed(values: Sequence[float]) -> str:
    """Default values as they are typed on the command line, e.g. ``'1 0.5 0.25'``."""
    return formats.listed(values, formats.number, sep=" ")


def _add_data_options(parser: argparse.ArgumentParser, defaults: ExamData) -> None:
    group = parser.add_argument_group("exam data (defaults: the exam of January 11, 2012)")
    group.add_argument(
        "--lengths", nargs=3, metavar=("L1", "L2", "L3"),
        default=[str(v) for v in defaults.lengths_m],
        help=f"link lengths l1, l2, l3 in m, positive (default: "
             f"{_typed(defaults.lengths_m)})")
    group.add_argument(
        "--start", nargs=3, metavar=("X", "Y", "PHI"),
        default=[str(v) for v in defaults.start],
        help=f"start pose r_A: position x, y in m and orientation phi in deg from the x0 axis "
             f"(default: {_typed(defaults.start)})")
    group.add_argument(
        "--goal", nargs=3, metavar=("X", "Y", "PHI"),
        default=[str(v) for v in defaults.goal],
        help=f"goal pose r_B: x, y in m, phi in deg (default: {_typed(defaults.goal)})")
    group.add_argument(
        "--vmax", nargs=3, metavar=("V1", "V2", "V3"),
        default=[str(v) for v in defaults.vmax_deg_s],
        help=f"joint velocity bounds V1, V2, V3 in deg/s, positive (default: "
             f"{_typed(defaults.vmax_deg_s)})")
    group.add_argument(
        "--amax", nargs=3, metavar=("A1", "A2", "A3"),
        default=[str(v) for v in defaults.amax_deg_s2],
        help=f"joint acceleration bounds A1, A2, A3 in deg/s^2, positive (default: "
             f"{_typed(defaults.amax_deg_s2)})")


def _add_output_options(parser: argparse.ArgumentParser, what: str) -> None:
    group = parser.add_argument_group("output")
    group.add_argument("--json", action="store_true",
                       help=f"print {what} as JSON (units in the key names, angles in deg, full "
                            f"precision) instead of Markdown")
    group.add_argument("--figures", metavar="DIR",
                       help="also write the solution's figures to DIR (created if missing) as "
                            "PNG files: workspaces.png, manipulability.png, profiles.png")


def build_parser() -> argparse.ArgumentParser:
    """The ``planar3r`` argument parser with its subcommands ``solve``, ``variant`` and
    ``practice``."""
    parser = _Parser(
        prog="planar3r",
        description="Solve any variant of the planar 3R exam (Robotics I, January 11, 2012), "
                    "or draw a new one. Lengths in m, angles in deg, times in s.")
    parser.add_argument("--version", action="version", version=f"planar3r {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True,
                                     parser_class=_Parser)
    solve = commands.add_parser(
        "solve", help="print the full solution of the exam for the given numbers",
        description="Print the full solution of the exam for the given numbers, in the exam's "
                    "order: workspaces, singular configurations, maximum manipulability, "
                    "inverse kinematics, candidate minimum-time motions, T, uniqueness.")
    _add_data_options(solve, _exam_defaults())
    _add_output_options(solve, "the solution")
    variant = commands.add_parser(
        "variant", help="draw a new variant of the exam from a seed",
        description="Draw new numbers (lengths, poses, bounds) that make a good exam -- both "
                    "poses reachable, two goal solutions, distinct candidate times, several "
                    "cases among the joints -- and print the statement. Same seed, same variant.")
    variant.add_argument("--seed", required=True, metavar="N",
                         help="seed of the draw, a non-negative integer")
    variant.add_argument("--solution", action="store_true",
                         help="print the solution after the statement (as 'planar3r solve' would)")
    _add_output_options(variant, '{"seed", "data", "solution"}')
    _add_practice_command(commands)
    return parser


def _fail(prog: str, message: str) -> NoReturn:
    sys.stderr.write(f"{prog}: error: {message}\n")
    raise SystemExit(EXIT_BAD_INPUT)


#: A seed is written with at most this many digits (far beyond any seed a person types).
MAX_SEED_DIGITS = 40


def _shown(text: str, limit: int = 24) -> str:
    """``text`` for a message: as typed when short and plain, else quoted with escapes and cut
    (a 5000-digit value is not echoed in full)."""
    plain = text.isascii() and text.isprintable() and text.strip() == text and text
    if plain and len(text) <= limit:
        return text
    cut = text[:limit]
    return ascii(cut) + (f"... ({len(text)} characters)" if len(text) > limit else "")


def _seed(prog: str, text: str) -> int:
    """``--seed N``: plain ASCII digits only (no sign, space, '_' or other scripts' digits)."""
    if not (text.isascii() and text.isdigit()) or len(text) > MAX_SEED_DIGITS:
        more = (f" of at most {MAX_SEED_DIGITS} digits" if text.isascii() and text.isdigit()
                else " written with the digits 0-9 only")
        _fail(prog, f"--seed: N must be a non-negative integer{more}, got {_shown(text)}")
    return int(text)


def write_figures(data: ExamData, directory: Path) -> list[Path]:
    """Write the solution's figures for ``data`` to ``directory`` as PNG files.

    The figures are drawn by :mod:`planar3r.plotting` (workspaces, the manipulability surface
    and level curves with its maxima, the chosen motion's velocity and acceleration profiles) as
    pyplot-free :class:`~matplotlib.figure.Figure` objects, written by
    :func:`planar3r.plotting.save_png` (the Agg canvas, at :data:`planar3r.plotting.DPI`).

    Parameters
    ----------
    data : ExamData
        A variant whose poses are reachable.
    directory : Path
        Where to write; created (with its parents) if missing.

    Returns
    -------
    list of Path
        The files written: ``workspaces.png``, ``manipulability.png``, ``profiles.png``.
    """
    from . import plotting

    directory.mkdir(parents=True, exist_ok=True)
    arm = data.arm
    best = data.plan().best
    if best is None:
        raise ValueError("write_figures needs a variant whose poses are reachable")
    figures = {
        "workspaces.png": lambda: plotting.plot_workspaces(arm),
        "manipulability.png": lambda: plotting.plot_manipulability(arm),
        "profiles.png": lambda: plotting.plot_profiles(best, data.V, data.A),
    }
    written = []
    for name, draw in figures.items():
        path = directory / name
        plotting.save_png(draw(), path)
        written.append(path)
    return written


def _figures_markdown(paths: list[Path]) -> str:
    lines = ["", "## Figures", ""]
    # The path percent-encoded: a space (or a parenthesis) would end a Markdown link.
    lines += [f"![{p.stem}]({urllib.parse.quote(p.as_posix(), safe='/:')})" for p in paths]
    return "\n".join(lines) + "\n"


def _solve(prog: str, data: ExamData, figures: str | None) -> tuple[Solution, list[Path]]:
    """The solution of ``data`` (and its figures): bad data end the command, exit status 2."""
    try:
        solution = build_solution(data)
    except DataError as error:
        _fail(prog, f"--{error.option}: {error.detail}")
    paths: list[Path] = []
    if figures is not None:
        if not figures.strip():
            _fail(prog, "--figures: DIR must be a directory path, got an empty string")
        try:
            paths = write_figures(data, Path(figures))
        except OSError as error:
            _fail(prog, f"--figures: cannot write PNG files to {figures}: {error.strerror}")
    return solution, paths


def _print_json(value: object) -> None:
    sys.stdout.write(json.dumps(value, indent=2, allow_nan=False) + "\n")


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with ``argv`` (default: ``sys.argv[1:]``); return the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program name, e.g. ``["solve", "--json"]``.

    Returns
    -------
    int
        0 on success. Bad input raises ``SystemExit(2)`` after a one-line message on stderr.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:2] == ["practice", "grade"]:
        return _run_grade(argv[2:])
    parser = build_parser()
    args = parser.parse_args(argv)
    prog = f"{parser.prog} {args.command}"
    if args.command == "practice":
        return _run_practice(prog, args)
    if args.command == "solve":
        try:
            data = ExamData(args.lengths, args.start, args.goal, args.vmax, args.amax)
        except DataError as error:
            _fail(prog, f"--{error.option}: {error.detail}")
        solution, paths = _solve(prog, data, args.figures)
        if args.json:
            _print_json(solution.as_dict())
        else:
            sys.stdout.write(solution_markdown(solution))
            if paths:
                sys.stdout.write(_figures_markdown(paths))
        return 0
    seed = _seed(prog, args.seed)
    data = draw_variant(seed)
    solution, paths = _solve(prog, data, args.figures)
    if args.json:
        _print_json({"seed": seed, "data": data.as_dict(), "solution": solution.as_dict()})
        return 0
    sys.stdout.write(statement_markdown(data, seed))
    if args.solution:
        sys.stdout.write("\n" + solution_markdown(solution))
    if paths:
        sys.stdout.write(_figures_markdown(paths))
    return 0


# --- planar3r practice ----------------------------------------------------------------------


def _add_practice_command(commands) -> None:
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
                             "as 'id' or 'student' is skipped): writes DIR/<id>.ipynb for each, "
                             "DIR/key.csv with every id's seed and answers, and DIR/secret.txt, "
                             "the class's secret the seeds are drawn from (same secret and id, "
                             "same exam; without it no one can tell an exam from the id). Keep "
                             "key.csv and secret.txt to yourself; hand out the notebooks")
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
    practice.add_argument("--force", action="store_true",
                          help="replace notebooks, and a roster's key.csv, that exist in DIR "
                               "(the answers written in them are lost; DIR's secret.txt is "
                               "kept, so the same ids get the same exams)")
    practice.epilog = ("To grade the notebooks handed in: planar3r practice grade DIR [--out "
                       "FILE] (see planar3r practice grade --help).")


def _prepare_out(prog: str, folder: Path, targets: list[Path], force: bool,
                 key: Path | None = None) -> None:
    """Create ``folder``; refuse to overwrite ``targets`` (a student's answers) or a roster's
    ``key`` unless forced -- refused, nothing is changed."""
    if key is not None and key.exists() and not force:
        _fail(prog, f"--out: {folder} already holds a roster's key ({key.name}); writing "
                    f"another would replace it and its class's answers; --force replaces it "
                    f"(the secret beside it is kept)")
    if folder.exists() and not folder.is_dir():
        _fail(prog, f"--out: {folder} is a file, not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        _fail(prog, f"--out: cannot create the folder {folder}: {error.strerror or error}")
    if not os.access(folder, os.W_OK):
        _fail(prog, f"--out: cannot write to {folder}: permission denied")
    existing = [path for path in targets if path.exists()]
    if existing and not force:
        more = f" (and {len(existing) - 1} more)" if len(existing) > 1 else ""
        _fail(prog, f"--out: {existing[0]}{more} exists, and the answers in it would be lost; "
                    f"--force replaces it")


def _run_practice(prog: str, args: argparse.Namespace) -> int:
    """``planar3r practice``: a notebook for a seed (or its key), or one per id of a roster."""
    from . import practice

    if args.out is not None:
        if not args.out.strip():
            _fail(prog, "--out: DIR must be a directory path, got an empty string")
        args.out = Path(args.out)
    if args.secret is not None and args.roster is None:
        _fail(prog, "--secret goes with --roster (a class's secret)")
    if args.markdown and not args.key:
        _fail(prog, "--markdown goes with --key (the worked solution instead of the JSON key)")
    if args.roster is not None:
        if args.key:
            _fail(prog, "--key goes with --seed; a roster's answers are written to DIR/key.csv")
        if args.out is None:
            _fail(prog, "--roster needs --out DIR, the folder for the notebooks and key.csv")
        try:
            ids = practice.read_roster(args.roster)
        except practice.RosterError as error:
            _fail(prog, f"--roster: {error}")
        except OSError as error:
            _fail(prog, f"--roster: cannot read {args.roster}: {error.strerror or error}")
        secret = None
        if args.secret is not None:
            try:
                secret = practice.read_secret(args.secret)
            except ValueError as error:
                _fail(prog, f"--secret: {args.secret}: {error}")
            except OSError as error:
                _fail(prog, f"--secret: cannot read {args.secret}: {error.strerror or error}")
        elif (args.out / practice.SECRET_FILE).exists():
            try:
                practice.read_secret(args.out / practice.SECRET_FILE)
            except (ValueError, OSError) as error:
                _fail(prog, f"--out: {args.out / practice.SECRET_FILE} holds no secret "
                            f"({error}); move it away or give --secret FILE")
        _prepare_out(prog, args.out, [args.out / f"{i}.ipynb" for i in ids], args.force,
                     key=args.out / practice.KEY_FILE)
        try:
            notebooks, key = practice.write_roster(
                ids, args.out, secret, progress=_progress_bar("writing notebooks", len(ids)))
        except OSError as error:
            _fail(prog, f"--out: cannot write to {args.out}: {error.strerror or error}")
        sys.stdout.write(f"wrote {len(notebooks)} practice notebooks to {args.out}, and the "
                         f"key {key} (with the class's secret beside it, "
                         f"{practice.SECRET_FILE}: keep both to yourself)\n")
        return 0
    seed = _seed(prog, args.seed)
    if args.out is None and not args.key:
        _fail(prog, "--seed N needs --out DIR (to write the notebook) or --key (to print the "
                    "answers)")
    data = draw_variant(seed)
    if args.out is not None:
        path = args.out / practice.notebook_name(seed)
        _prepare_out(prog, args.out, [path], args.force)
        try:
            practice.write_notebook(path, data, seed)
        except OSError as error:
            _fail(prog, f"--out: cannot write {path}: {error.strerror or error}")
        if not args.key:
            sys.stdout.write(f"wrote {path}\n")
    if args.key and args.markdown:
        sys.stdout.write(solution_markdown(build_solution(data)))
    elif args.key:
        _print_json(practice.answer_key(data).as_json())
    return 0


# --- planar3r practice grade ----------------------------------------------------------------

#: A progress bar is drawn for at least this many notebooks, when stderr is a terminal.
PROGRESS_MIN = 20


def progress_bar(what: str, total: int, stream=None, force: bool = False):
    """A progress callback ``(done, total)`` drawing ``what [#####.....] done/total`` on
    ``stream`` (stderr), or None for a small job or when ``stream`` is not a terminal (unless
    ``force``)."""
    stream = sys.stderr if stream is None else stream
    if not force and (total < PROGRESS_MIN or not getattr(stream, "isatty", lambda: False)()):
        return None
    width = 30

    def draw(done: int, total: int) -> None:
        filled = width * done // max(total, 1)
        stream.write(f"\r{what} [{'#' * filled}{'.' * (width - filled)}] {done}/{total}")
        if done >= total:
            stream.write("\n")
        stream.flush()

    return draw


_progress_bar = progress_bar


def _grade_parser() -> _Parser:
    parser = _Parser(
        prog="planar3r practice grade",
        description="Grade the practice notebooks handed in for a roster: read DIR/key.csv and "
                    "every DIR/<id>.ipynb (never running them: each answer is read from its "
                    "answer cell when it is a value written with numbers, arithmetic and math "
                    "functions, else from what the check cell recorded), and write "
                    "grades.csv (id, one column per answer: right, wrong, missing or "
                    "unreadable, score, of, problem), a summary beside it (grades.md) and a "
                    "bar chart of the share right per answer (grades.png). Exit status 0 when "
                    "every notebook was read, 1 when some could not be, 2 for bad input.")
    parser.add_argument("folder", metavar="DIR",
                        help="the folder the roster was written to, with the notebooks handed "
                             "in copied back into it")
    parser.add_argument("--out", metavar="FILE",
                        help="where to write grades.csv (default: DIR/grades.csv); the summary "
                             "and chart go beside it, as FILE with .md and .png")
    return parser


def _run_grade(argv: Sequence[str]) -> int:
    """``planar3r practice grade DIR [--out FILE]``."""
    from .practice import grading

    parser = _grade_parser()
    args = parser.parse_args(argv)
    prog = parser.prog
    if not args.folder.strip():
        _fail(prog, "DIR must be a directory path, got an empty string")
    folder = Path(args.folder)
    if not folder.is_dir():
        _fail(prog, f"DIR: {folder} is not a folder")
    if args.out is not None and not args.out.strip():
        _fail(prog, "--out: FILE must be a file path, got an empty string")
    out = Path(args.out) if args.out is not None else folder / "grades.csv"
    if out.is_dir():
        _fail(prog, f"--out: {out} is a folder, not a file")
    if not out.parent.is_dir():
        _fail(prog, f"--out: the folder {out.parent} does not exist")
    try:
        total = len(grading.read_key(folder))
        report = grading.grade_folder(folder, progress=_progress_bar("grading", total))
    except grading.GradingError as error:
        _fail(prog, str(error))
    try:
        written, markdown, chart = grading.write_grades(report, out)
    except OSError as error:
        _fail(prog, f"--out: cannot write {out}: {error.strerror or error}")
    for line in grading.summary_lines(report):
        sys.stdout.write(line + "\n")
    sys.stdout.write(f"\nwrote {written}, the summary {markdown} and its chart {chart}\n")
    for student in report.unknown:
        sys.stderr.write(f"{prog}: {student}.ipynb: {student!r} is not in the key, not graded\n")
    return 1 if report.unread else 0
