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
    planar3r practice hand-out class/ --hub URL       # each notebook into its student's server
    planar3r practice collect class/ --hub URL        # ... and back, as data
    planar3r practice return class/ --hub URL         # the feedback files into their servers
    planar3r practice export class/ --lms canvas      # class/canvas.csv, for the gradebook

The practice commands are in :mod:`planar3r.cli.practice` (notebooks, grading) and
:mod:`planar3r.cli.course` (a class on a JupyterHub, and its LMS).
"""

from __future__ import annotations

import argparse
import sys
import urllib.parse
from collections.abc import Sequence
from pathlib import Path

from .. import __version__, exam
from ..core import formats
from ..exam import DataError, ExamData
from ..exam.solution import Solution, build_solution, solution_markdown
from ..exam.variant import draw_variant, statement_markdown
from .common import (  # noqa: F401 (the command line's names, as before)
    EXIT_BAD_INPUT,
    MAX_SEED_DIGITS,
    PROGRESS_MIN,
    Parser,
    as_typed,
    fail,
    parse_seed,
    print_json,
    progress_bar,
    shown_text,
)
from .course import COURSE_COMMANDS
from .practice import add_practice_command, run_grade, run_practice

#: ``planar3r practice COMMAND ...``: each command's own parser and run.
PRACTICE_COMMANDS = {"grade": run_grade, **COURSE_COMMANDS}


def _exam_defaults() -> ExamData:
    """The exam's data in the statement's units (from :mod:`planar3r.exam`)."""
    return ExamData(exam.LENGTHS, exam.START, exam.GOAL, exam.V_DEG_S, exam.A_DEG_S2)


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
    parser = Parser(
        prog="planar3r",
        description="Solve any variant of the planar 3R exam (Robotics I, January 11, 2012), "
                    "or draw a new one. Lengths in m, angles in deg, times in s.")
    parser.add_argument("--version", action="version", version=f"planar3r {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True,
                                     parser_class=Parser)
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
    add_practice_command(commands)
    return parser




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
    from .. import plotting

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
        fail(prog, f"--{error.option}: {error.detail}")
    paths: list[Path] = []
    if figures is not None:
        if not figures.strip():
            fail(prog, "--figures: DIR must be a directory path, got an empty string")
        try:
            paths = write_figures(data, Path(figures))
        except OSError as error:
            fail(prog, f"--figures: cannot write PNG files to {figures}: {error.strerror}")
    return solution, paths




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
    if argv[:1] == ["practice"] and argv[1:2] and argv[1] in PRACTICE_COMMANDS:
        return PRACTICE_COMMANDS[argv[1]](argv[2:])
    parser = build_parser()
    args = parser.parse_args(argv)
    prog = f"{parser.prog} {args.command}"
    if args.command == "practice":
        return run_practice(prog, args)
    if args.command == "solve":
        try:
            data = ExamData(args.lengths, args.start, args.goal, args.vmax, args.amax)
        except DataError as error:
            fail(prog, f"--{error.option}: {error.detail}")
        solution, paths = _solve(prog, data, args.figures)
        if args.json:
            print_json(solution.as_dict())
        else:
            sys.stdout.write(solution_markdown(solution))
            if paths:
                sys.stdout.write(_figures_markdown(paths))
        return 0
    seed = parse_seed(prog, args.seed)
    data = draw_variant(seed)
    solution, paths = _solve(prog, data, args.figures)
    if args.json:
        print_json({"seed": seed, "data": data.as_dict(), "solution": solution.as_dict()})
        return 0
    sys.stdout.write(statement_markdown(data, seed))
    if args.solution:
        sys.stdout.write("\n" + solution_markdown(solution))
    if paths:
        sys.stdout.write(_figures_markdown(paths))
    return 0


