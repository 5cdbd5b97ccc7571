"""Each student's feedback: a Markdown file with their verdict on every answer, its hint, their
score (and the instructor's points, once given), and the worked solution only when asked.

It holds nothing a student may not see: no seed, no secret, no other student's grades, no
correct value in a hint (the checker's hints never hold one). What came from the student's own
file (the problems reading it) is escaped (:mod:`.escaping`).
"""

from __future__ import annotations

import re
from pathlib import Path

from ..exam import ExamData
from ..exam.solution import build_solution, solution_markdown
from .escaping import markdown_text
from .files import STUDENT_MODE, write_atomically
from .grading import MANUAL_COLUMNS, OVERRIDE, Report, Row
from .key import ANSWERS, NAMES

#: The folder, in a class's folder, of the feedback files: ``feedback/<id>.md``.
FEEDBACK_DIR = "feedback"

#: How a mark reads in a student's feedback.
VERDICT_WORDS = {"right": "✓ right", "wrong": "✗ not right", "missing": "… not answered",
                 "unreadable": "? could not be read"}


def _demoted(markdown: str, levels: int = 1) -> str:
    return re.sub(r"^(#+) ", lambda m: "#" * levels + m.group(1) + " ", markdown,
                  flags=re.MULTILINE)


def feedback_markdown(row: Row, data: ExamData | None = None,
                      with_solution: bool = False) -> str:
    """The feedback of one student (their row of the grades), as Markdown.

    Parameters
    ----------
    row : Row
        The student's grades (:func:`~planar3r.practice.grading.grade_folder`).
    data : ExamData, optional
        Their exam: needed for the worked solution.
    with_solution : bool
        Append the worked solution of their exam (as ``planar3r solve`` prints it).

    Examples
    --------
    >>> from planar3r.practice.grading import Row
    >>> row = Row("s001", {n: "right" for n in NAMES})
    >>> print(feedback_markdown(row).splitlines()[2])
    Your score: 8 of 8 answers right.
    """
    lines = [f"# Feedback on your practice exam ({markdown_text(row.id)})", ""]
    if not row.handed_in:
        lines += ["No notebook of yours was collected, so none of its answers could be "
                  "checked.", ""]
    lines += [f"Your score: {row.score} of {len(NAMES)} answers right.", ""]
    points = [(c, row.manual.get(c, "").strip()) for c in row.manual
              if c != OVERRIDE and row.manual.get(c, "").strip()]
    if points:
        lines += ["Points from your instructor, for what no checker reads: "
                  + ", ".join(f"{markdown_text(c)} {markdown_text(v)}" for c, v in points)
                  + ".", ""]
    if row.manual.get(OVERRIDE, "").strip():
        lines += [f"Your total, as your instructor set it: "
                  f"{markdown_text(row.manual[OVERRIDE].strip())}.", ""]
    if row.late == "yes":
        lines += [f"Your notebook was last saved {markdown_text(row.saved)}, after the due "
                  f"time.", ""]
    lines += ["| answer | what it is | verdict | hint |", "|---|---|---|---|"]
    for name in NAMES:
        mark = row.marks[name]
        # a hint is the checker's own words; why an answer is unreadable may quote the student
        hint = row.hints.get(name, "").replace("|", "\\|") if mark == "wrong" else \
            markdown_text(row.reasons.get(name, "")) if mark == "unreadable" else ""
        lines.append(f"| `{name}` | {ANSWERS[name].what} | {VERDICT_WORDS[mark]} | {hint} |")
    if row.problem and row.handed_in:
        lines += ["", f"Reading your notebook: {markdown_text(row.problem)}."]
    lines += ["", "The questions that ask for a sketch or an explanation are read by your "
                  "instructor, not by the checker"
              + (f" ({', '.join(c for c in MANUAL_COLUMNS if c != OVERRIDE)})." if not points
                 else ".")]
    if with_solution and data is not None:
        lines += ["", "## The worked solution of your exam", "",
                  _demoted(solution_markdown(build_solution(data)), 1).strip()]
    return "\n".join(lines) + "\n"


def write_feedback(report: Report, folder: Path, exams: dict[str, ExamData],
                   with_solution: bool = False) -> list[Path]:
    """Write ``folder/feedback/<id>.md`` (:func:`feedback_markdown`) for every student of the
    report, each atomically and readable by the student (0644); return the paths."""
    target = Path(folder) / FEEDBACK_DIR
    target.mkdir(exist_ok=True)
    written = []
    for row in report.rows:
        text = feedback_markdown(row, exams.get(row.id), with_solution)
        path = target / f"{row.id}.md"
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            write_atomically(path, text, mode=STUDENT_MODE)
        written.append(path)
    return written
