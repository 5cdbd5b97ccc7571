"""Grading a class: every handed-in ``<id>.ipynb`` of a roster's folder, read without running it
(:mod:`.reading`), checked against the key (:mod:`.checking`), into ``grades.csv`` and a summary
for the instructor (Markdown, with a bar chart of the share right per answer)."""

from __future__ import annotations

import csv
import io
import json
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..core.formats import number, percentage
from ..exam import DataError, ExamData
from ..exam.variant import draw_variant
from ._files import write_atomically
from .checking import verdicts as verdicts  # its name here before
from .checking import verdicts_against
from .key import NAMES, truth_from_key, truth_of
from .reading import MAX_NOTEBOOK_BYTES, NotebookError, read_notebook
from .roster import KEY_COLUMNS, KEY_FILE

#: The columns of ``grades.csv``: the id, one per answer, the score, of how many, the problem.
GRADE_COLUMNS = ("id", *NAMES, "score", "of", "problem")

#: What an answer's column holds.
MARKS = ("right", "wrong", "missing", "unreadable")


class GradingError(ValueError):
    """A folder that cannot be graded at all (no key, a broken key): says why."""


@dataclass
class Row:
    """One student's grades: a mark per answer (:data:`MARKS`), and what went wrong reading."""

    id: str
    marks: dict[str, str]
    problem: str = ""
    hints: dict[str, str] = field(default_factory=dict)

    @property
    def score(self) -> int:
        return sum(mark == "right" for mark in self.marks.values())

    def cells(self) -> list[str]:
        return [self.id, *(self.marks[n] for n in NAMES), str(self.score), str(len(NAMES)),
                self.problem]


@dataclass
class Report:
    """A graded class: its rows in the key's order, the ids handed in but not in the key, and
    how many notebooks could not be read."""

    rows: list[Row]
    unknown: list[str]
    unread: int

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
    reader = csv.DictReader(io.StringIO(text, newline=""))
    if reader.fieldnames is None or not {"id", "seed"} <= set(reader.fieldnames):
        raise GradingError(f"{path} is not a roster's key (its columns are not "
                           f"{', '.join(KEY_COLUMNS)})")
    out = []
    for line, row in enumerate(reader, start=2):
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
        return Row(student, dict.fromkeys(NAMES, "missing"), "no notebook handed in")
    notes: list[str] = []
    try:
        answers, owner = read_notebook(raw, notes)
    except NotebookError as error:
        return Row(student, dict.fromkeys(NAMES, "unreadable"), str(error))
    marks, hints, problems = {}, {}, list(notes)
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
    return Row(student, marks, "; ".join(problems), hints)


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
        except OSError as error:
            row = Row(student, dict.fromkeys(NAMES, "unreadable"),
                      f"cannot read {path.name}: {error.strerror or error}")
        if path is not None and all(m == "unreadable" for m in row.marks.values()):
            unread += 1
        rows.append(row)
        if progress is not None:
            progress(k, len(key))
    return Report(rows, unknown, unread)


def grades_csv(report: Report) -> str:
    """``grades.csv``'s text: the header :data:`GRADE_COLUMNS`, one row per id of the key."""
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(GRADE_COLUMNS)
    writer.writerows(row.cells() for row in report.rows)
    return text.getvalue()


def summary_lines(report: Report) -> list[str]:
    """The summary for the instructor, as Markdown lines: per answer how many of the class got
    it right, and the most common hints of the wrong ones."""
    n = len(report.rows)
    handed = sum(row.problem != "no notebook handed in" for row in report.rows)
    lines = [f"Graded {handed} of {n} notebooks of the key"
             + (f" ({report.unread} could not be read)" if report.unread else "") + ".", ""]
    if report.unknown:
        lines += [f"Not in the key, not graded: {', '.join(report.unknown)}.", ""]
    lines += ["| answer | right | wrong | missing | unreadable |", "|---|---|---|---|---|"]
    for name in NAMES:
        counts = Counter(row.marks[name] for row in report.rows)
        lines.append(f"| `{name}` | {counts['right']} of {n} | {counts['wrong']} | "
                     f"{counts['missing']} | {counts['unreadable']} |")
    wrong = [(name, report.common_hints(name)) for name in NAMES if report.common_hints(name)]
    if wrong:
        lines += ["", "Most common hints of the wrong answers:", ""]
        for name, hints in wrong:
            for hint, count in hints:
                lines.append(f"- `{name}` ({count}×): {hint}")
    if n:
        mean = sum(row.score for row in report.rows) / n
        lines += ["", f"Mean score {number(mean, 1)} of {len(NAMES)}."]
    return lines


def write_chart(report: Report, path: Path) -> Path:
    """A bar chart (PNG) of the share of the class right per answer, written atomically."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    n = max(len(report.rows), 1)
    shares = [report.right(name) / n for name in NAMES]  # fractions of the class
    figure = Figure(figsize=(7.5, 3.6), dpi=100)
    FigureCanvasAgg(figure)
    axes = figure.add_subplot()
    bars = axes.bar(NAMES, [100 * s for s in shares], color="#1f5f99", edgecolor="black",
                    linewidth=0.8)
    axes.bar_label(bars, labels=[percentage(s) for s in shares], fontsize=10)
    axes.set_ylim(0, 110)
    axes.set_ylabel("right (% of the class)", fontsize=11)
    axes.set_xlabel("answer", fontsize=11)
    axes.set_title(f"Share of the class right per answer ({len(report.rows)} students)",
                   fontsize=12)
    axes.tick_params(labelsize=10)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", metadata={"Software": None})
    return write_atomically(path, buffer.getvalue())


def write_grades(report: Report, out: Path) -> tuple[Path, Path, Path]:
    """Write ``out`` (``grades.csv``), the summary beside it (same name, ``.md``) and its chart
    (``.png``), each atomically; return the three paths."""
    out = Path(out)
    markdown, chart = out.with_suffix(".md"), out.with_suffix(".png")
    write_atomically(out, grades_csv(report))
    write_chart(report, chart)
    text = ["# Grades", "", *summary_lines(report), "",
            f"![Share of the class right per answer]({chart.name})", ""]
    write_atomically(markdown, "\n".join(text))
    return out, markdown, chart
