"""Grading a class: every handed-in ``<id>.ipynb`` of a roster's folder, read without running it
(:mod:`.reading`), checked against the key (:mod:`.checking`), into ``grades.csv`` and a summary
for the instructor (Markdown, with a bar chart of the share right per answer)."""

from __future__ import annotations

import csv
import io
import json
import statistics
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..core.formats import number, percentage
from ..exam import DataError, ExamData
from ..exam.variant import draw_variant
from .checking import verdicts as verdicts  # its name here before
from .checking import verdicts_against
from .csvsafe import csv_text, read_dicts
from .escaping import markdown_text
from .files import PRIVATE_MODE, keep_aside, write_atomically
from .key import NAMES, truth_from_key, truth_of
from .reading import MAX_NOTEBOOK_BYTES, NotebookError, read_notebook
from .roster import KEY_COLUMNS, KEY_FILE

#: The columns of ``grades.csv``: the id, one per answer, the score, of how many, the problem.
GRADE_COLUMNS = ("id", *NAMES, "score", "of", "problem")

#: Then, from ``collected.csv`` (``practice collect``): when the notebook was last saved (UTC,
#: ISO 8601) and whether that is after the due time (``yes``, ``no``, empty without one).
COLLECTION_COLUMNS = ("saved", "late")

#: Then the instructor's own columns, empty in a first ``grades.csv`` and kept as they are by
#: every grading after it: points for what no checker reads (the exam's explanation of H,
#: Exercise 1 question 4; the sketch of the profiles, Exercise 2 question 2; the uniqueness of
#: the motion, question 3) and ``override``, a total that replaces the computed one in the
#: export. Any column the instructor adds to ``grades.csv`` is kept too.
MANUAL_COLUMNS = ("H_expression", "profiles", "uniqueness", "override")

#: The instructor's column whose number, when there is one, is the student's total.
OVERRIDE = "override"

#: What an answer's column holds.
MARKS = ("right", "wrong", "missing", "unreadable")

#: The problem of a student whose notebook is not there.
NOT_HANDED_IN = "no notebook handed in"

#: The file ``practice collect`` writes beside the notebooks: one row per id.
COLLECTED_FILE = "collected.csv"


class GradingError(ValueError):
    """A folder that cannot be graded at all (no key, a broken key): says why."""


@dataclass
class Row:
    """One student's grades: a mark per answer (:data:`MARKS`), and what went wrong reading."""

    id: str
    marks: dict[str, str]
    problem: str = ""
    hints: dict[str, str] = field(default_factory=dict)
    reasons: dict[str, str] = field(default_factory=dict)
    saved: str = ""
    late: str = ""
    manual: dict[str, str] = field(default_factory=dict)

    @property
    def score(self) -> int:
        return sum(mark == "right" for mark in self.marks.values())

    @property
    def handed_in(self) -> bool:
        return self.problem != NOT_HANDED_IN

    def cells(self, manual: tuple[str, ...] = ()) -> list[str]:
        return [self.id, *(self.marks[n] for n in NAMES), str(self.score), str(len(NAMES)),
                self.problem, self.saved, self.late, *(self.manual.get(c, "") for c in manual)]


@dataclass
class Report:
    """A graded class: its rows in the key's order, the ids handed in but not in the key, and
    how many notebooks could not be read."""

    rows: list[Row]
    unknown: list[str]
    unread: int

    @property
    def handed_in(self) -> list[Row]:
        return [row for row in self.rows if row.handed_in]

    def right(self, name: str) -> int:
        return sum(row.marks[name] == "right" for row in self.rows)

    def common_hints(self, name: str, n: int = 3) -> list[tuple[str, int]]:
        return Counter(row.hints[name] for row in self.rows if name in row.hints).most_common(n)


def read_key(folder: Path) -> list[tuple[str, ExamData, dict | None]]:
    """The ids of a roster's ``key.csv``, each one's exam (from its ``exam`` column, or drawn
    again from its seed) and its answers (None when the row has not all of them).

    Raises
    ------
    GradingError
        If there is no ``key.csv`` or it is not a roster's key.
    """
    path = Path(folder) / KEY_FILE
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise GradingError(f"{path} not found: grade the folder a roster was written to "
                           f"(planar3r practice --roster FILE.csv --out DIR)") from None
    except (OSError, UnicodeDecodeError) as error:
        raise GradingError(f"cannot read {path}: {getattr(error, 'strerror', None) or error}") \
            from None
    try:
        header, rows = read_dicts(text)
    except csv.Error:
        header, rows = [], []
    if not {"id", "seed"} <= set(header):
        raise GradingError(f"{path} is not a roster's key (its columns are not "
                           f"{', '.join(KEY_COLUMNS)})")
    out = []
    for line, row in enumerate(rows, start=2):
        try:
            if row.get("exam"):
                data = ExamData.from_dict(json.loads(row["exam"]))
            else:
                seed = row["seed"]
                if not (seed or "").isascii() or not seed.isdigit():
                    raise ValueError("seed")
                data = draw_variant(int(seed))
        except (ValueError, TypeError, KeyError, DataError):
            raise GradingError(f"{path}, line {line}: not a key row (id, seed, answers)") \
                from None
        try:
            answers = {name: json.loads(row[name]) for name in NAMES}
        except (ValueError, TypeError, KeyError):
            answers = None
        out.append((row["id"], data, answers))
    return out


def grade_notebook(raw: bytes | None, student: str, data: ExamData,
                   key: dict | None = None) -> Row:
    """The grades of one handed-in notebook (its bytes; None: not handed in), against the
    answers of ``key`` (a row of ``key.csv``) or, without it, the answers computed for
    ``data``."""
    if raw is None:
        return Row(student, dict.fromkeys(NAMES, "missing"), NOT_HANDED_IN)
    notes: list[str] = []
    try:
        answers, owner = read_notebook(raw, notes)
    except NotebookError as error:
        return Row(student, dict.fromkeys(NAMES, "unreadable"), str(error))
    marks, hints, problems, reasons = {}, {}, list(notes), {}
    if owner is not None and owner != student:
        problems.append(f"the notebook says it is {owner!r}'s (graded as {student}'s)")
    given = {name: a.value for name, a in answers.items() if a.status == "value"}
    written = {name: a.text for name, a in answers.items() if a.status == "value" and a.text}
    if not given:
        checked = {}
    elif key is not None:
        try:
            truth = truth_from_key(data, key)
        except (ValueError, TypeError, KeyError, DataError):
            truth = truth_of(data)
        checked = {v.name: v for v in verdicts_against(truth, given, written)}
    else:
        checked = {v.name: v for v in verdicts_against(truth_of(data), given, written)}
    for name in NAMES:
        answer = answers[name]
        if answer.status == "value":
            verdict = checked[name]
            marks[name] = {"right": "right", "unanswered": "missing"}.get(verdict.status,
                                                                         "wrong")
            if marks[name] == "wrong":
                hints[name] = verdict.message
        else:
            marks[name] = answer.status
            if answer.status == "unreadable":
                problems.append(f"{name}: {answer.reason}")
                reasons[name] = answer.reason
    return Row(student, marks, "; ".join(problems), hints, reasons)


def grade_folder(folder: Path, progress: Callable[[int, int], None] | None = None) -> Report:
    """Grade every ``<id>.ipynb`` of a roster's folder against its ``key.csv``.

    Nothing handed in is run: see :mod:`.reading`. An id of the key without a notebook gets a
    row of ``missing``; a notebook of an id not in the key is reported (:attr:`Report.unknown`),
    not graded; a notebook that cannot be read gets a row of ``unreadable`` and its problem.

    Raises
    ------
    GradingError
        If the folder holds no roster's key.
    """
    folder = Path(folder)
    key = read_key(folder)
    ids = {student for student, _, _ in key}
    handed = {p.stem: p for p in folder.glob("*.ipynb") if p.is_file()}
    collected = read_collected(folder)
    unknown = sorted(s for s in handed if s not in ids)
    rows, unread = [], 0
    for k, (student, data, answers) in enumerate(key, start=1):
        path = handed.get(student)
        try:
            if path is not None and path.stat().st_size > MAX_NOTEBOOK_BYTES:
                raise NotebookError(f"larger than {MAX_NOTEBOOK_BYTES // 2**20} MB, not read")
            row = grade_notebook(None if path is None else path.read_bytes(), student, data,
                                 answers)
        except NotebookError as error:
            row = Row(student, dict.fromkeys(NAMES, "unreadable"), str(error))
        except OSError as error:  # reading the handed-in file
            what = path.name if path is not None else f"{student}'s notebook"
            row = Row(student, dict.fromkeys(NAMES, "unreadable"),
                      f"cannot read {what}: {error.strerror or error}")
        if path is not None and all(m == "unreadable" for m in row.marks.values()):
            unread += 1
        row.saved, row.late = collected.get(student, ("", ""))
        rows.append(row)
        if progress is not None:
            progress(k, len(key))
    return Report(rows, unknown, unread)


def read_collected(folder: Path) -> dict[str, tuple[str, str]]:
    """From ``collected.csv`` (:data:`COLLECTED_FILE`, if there is one): each id's time of
    last save and whether it is late, ``(saved, late)``."""
    path = Path(folder) / COLLECTED_FILE
    try:
        _, rows = read_dicts(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, csv.Error):
        return {}
    return {r["id"]: (r.get("saved", ""), r.get("late", "")) for r in rows if r.get("id")}


def read_manual(path: Path) -> tuple[tuple[str, ...], dict[str, dict[str, str]]]:
    """The instructor's columns of an earlier ``grades.csv`` (every column after
    :data:`GRADE_COLUMNS` and :data:`COLLECTION_COLUMNS`; :data:`MANUAL_COLUMNS` when there is
    no such file) and their cells by id."""
    try:
        header, rows = read_dicts(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, csv.Error):
        return MANUAL_COLUMNS, {}
    ours = set(GRADE_COLUMNS) | set(COLLECTION_COLUMNS)
    columns = tuple(dict.fromkeys(c for c in header if c and c not in ours))
    return columns, {r["id"]: {c: r.get(c, "") for c in columns} for r in rows if r.get("id")}


def grades_csv(report: Report, manual: tuple[str, ...] = MANUAL_COLUMNS) -> str:
    """``grades.csv``'s text: the header :data:`GRADE_COLUMNS`, :data:`COLLECTION_COLUMNS`
    and the instructor's columns ``manual``, one row per id of the key (safe to open in a
    spreadsheet: :mod:`.csvsafe`)."""
    return csv_text([*GRADE_COLUMNS, *COLLECTION_COLUMNS, *manual],
                    (row.cells(manual) for row in report.rows))


def _ids(rows: list[Row]) -> str:
    return ", ".join(markdown_text(row.id) for row in rows)


def summary_lines(report: Report) -> list[str]:
    """The summary for the instructor, as Markdown lines: how many notebooks were handed in,
    which were not and which are late; per answer, over the notebooks handed in, how many got
    it right, wrong, did not answer it or wrote it so that it cannot be read; the statistics of
    the scores of the notebooks handed in; the most common hints of the wrong answers; the
    notebooks that could not be read and why. Every name and text from a handed-in file is
    escaped (:func:`~planar3r.practice.escaping.markdown_text`)."""
    n = len(report.rows)
    handed = report.handed_in
    h = len(handed)
    lines = [f"Graded {h} of {n} notebooks of the key"
             + (f" ({report.unread} could not be read)" if report.unread else "") + ".", ""]
    missing = [row for row in report.rows if not row.handed_in]
    if missing:
        lines += [f"Not handed in ({len(missing)}): {_ids(missing)}.", ""]
    late = [row for row in report.rows if row.late == "yes"]
    if late:
        lines += [f"Late ({len(late)}, saved after the due time): "
                  + ", ".join(f"{markdown_text(row.id)} ({markdown_text(row.saved)})"
                              for row in late) + ".", ""]
    if report.unknown:
        lines += [f"Not in the key, not graded: "
                  f"{', '.join(markdown_text(u) for u in report.unknown)}.", ""]
    lines += [f"Over the {h} notebooks handed in:", "",
              "| answer | right | wrong | not answered | unreadable |", "|---|---|---|---|---|"]
    for name in NAMES:
        counts = Counter(row.marks[name] for row in handed)
        lines.append(f"| `{name}` | {counts['right']} of {h} | {counts['wrong']} | "
                     f"{counts['missing']} | {counts['unreadable']} |")
    wrong = [(name, report.common_hints(name)) for name in NAMES if report.common_hints(name)]
    if wrong:
        lines += ["", "Most common hints of the wrong answers:", ""]
        for name, hints in wrong:
            for hint, count in hints:
                lines.append(f"- `{name}` ({count}×): {hint}")  # the checker's own words
    if handed:
        scores = [row.score for row in handed]
        spread = f", standard deviation {number(statistics.pstdev(scores), 2)}" \
            if len(scores) > 1 else ""
        lines += ["", f"Scores of the {h} notebooks handed in, of {len(NAMES)}: mean "
                      f"{number(statistics.fmean(scores), 1)}, median "
                      f"{number(statistics.median(scores), 1)}, lowest {min(scores)}, highest "
                      f"{max(scores)}{spread}."]
    troubled = [row for row in handed if row.problem]
    if troubled:
        lines += ["", "Problems reading them:", ""]
        lines += [f"- {markdown_text(row.id)}: {markdown_text(row.problem)}" for row in troubled]
    return lines


def write_chart(report: Report, path: Path) -> Path:
    """A bar chart (PNG) of the share of the class right per answer, written atomically."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    n = max(len(report.handed_in), 1)
    shares = [report.right(name) / n for name in NAMES]  # fractions of those handed in
    figure = Figure(figsize=(7.5, 3.6), dpi=100)
    FigureCanvasAgg(figure)
    axes = figure.add_subplot()
    bars = axes.bar(NAMES, [100 * s for s in shares], color="#1f5f99", edgecolor="black",
                    linewidth=0.8)
    axes.bar_label(bars, labels=[percentage(s) for s in shares], fontsize=10)
    axes.set_ylim(0, 110)
    axes.set_ylabel("right (% of the notebooks handed in)", fontsize=11)
    axes.set_xlabel("answer", fontsize=11)
    axes.set_title(f"Share right per answer ({len(report.handed_in)} notebooks handed in, "
                   f"{len(report.rows)} students)", fontsize=12)
    axes.tick_params(labelsize=10)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", metadata={"Software": None})
    return write_atomically(path, buffer.getvalue())


def write_grades(report: Report, out: Path) -> tuple[Path, Path, Path]:
    """Write ``out`` (``grades.csv``), the summary beside it (same name, ``.md``) and its chart
    (``.png``), each atomically; return the three paths.

    An earlier ``out`` that differs is kept first (in ``kept/`` beside it), and its instructor's
    columns (:data:`MANUAL_COLUMNS`, and any other added after the grader's) are carried into
    the new one, id by id. ``grades.csv`` is the instructor's only (its mode 0600).
    """
    out = Path(out)
    markdown, chart = out.with_suffix(".md"), out.with_suffix(".png")
    manual, cells = read_manual(out)
    for row in report.rows:
        row.manual = cells.get(row.id, {})
    text = grades_csv(report, manual)
    if out.exists() and out.read_bytes() != text.encode("utf-8"):
        keep_aside(out)
    write_atomically(out, text, mode=PRIVATE_MODE)
    write_chart(report, chart)
    lines = ["# Grades", "", *summary_lines(report), "",
             f"![Share of the class right per answer]({chart.name})", ""]
    write_atomically(markdown, "\n".join(lines), mode=PRIVATE_MODE)
    return out, markdown, chart
