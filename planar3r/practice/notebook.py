"""The practice notebook: the statement of a variant, its questions, and an answer cell and a
check cell after each."""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from pathlib import Path

from ..core.formats import number
from ..exam import GRID_STEP, ExamData
from ..exam.variant import statement_markdown
from .files import STUDENT_MODE, write_atomically
from .key import (
    ANGLE_TOL_DEG,
    ANSWER_TAG,
    ANSWERS,
    CHECK_TAG,
    EXAM_VARIABLE,
    H_MAX_DIGITS,
    LENGTH_TOL_M,
    QUESTIONS,
    T_TOL_S,
)
from .values import count_words

#: What a practice notebook for one seed says about its worked solution: a call that runs as
#: written in the notebook's own kernel (no command on a PATH, no virtual environment to
#: activate).
SOLUTION_CALL = f"from planar3r.practice import worked_solution; worked_solution({EXAM_VARIABLE})"
SOLUTION_HINT = f"The worked solution of your exam: run `{SOLUTION_CALL}` in a new cell."


def _demoted(markdown: str) -> str:
    """Every heading one level deeper (the statement sits under the notebook's title)."""
    return re.sub(r"^(#+) ", r"#\1 ", markdown, flags=re.MULTILINE)


def _tuple(values: Iterable[float]) -> str:
    return "(" + ", ".join(repr(float(v) + 0.0) for v in values) + ")"


def setup_source(data: ExamData) -> str:
    """The set-up cell: the checker imported, and the exam's data as ``my_exam``.

    >>> from planar3r.exam import EXAM
    >>> print(setup_source(EXAM).splitlines()[4])
    my_exam = ExamData(
    """
    fields = [("lengths_m", data.lengths_m, "l1, l2, l3 in m"),
              ("start", data.start, "r_A: x, y in m, phi in deg"),
              ("goal", data.goal, "r_B: x, y in m, phi in deg"),
              ("vmax_deg_s", data.vmax_deg_s, "V1, V2, V3 in deg/s"),
              ("amax_deg_s2", data.amax_deg_s2, "A1, A2, A3 in deg/s^2")]
    width = max(len(f"    {f}={_tuple(v)},") for f, v, _ in fields)
    lines = ["# Run this cell first. The data of your exam: leave them as they are.",
             "from planar3r.exam import ExamData",
             "from planar3r.practice import check, watch_answer_cells",
             "",
             f"{EXAM_VARIABLE} = ExamData("]
    lines += [f"{f'    {f}={_tuple(v)},':<{width}}  # {what}" for f, v, what in fields]
    lines += [")", "watch_answer_cells()  # so that a check says when its answer cell did not run"]
    return "\n".join(lines)


def answer_source(names: Sequence[str]) -> str:
    """An answer cell: one line ``NAME = ...`` per answer, its unit and form in a comment.

    >>> print(answer_source(["T", "q_goal"]))
    T      = ...  # [s] the minimum time
    q_goal = ...  # [deg] a triple (q1, q2, q3): the goal configuration
    """
    width = max(len(n) for n in names)
    return "\n".join(f"{n:<{width}} = ...  # [{ANSWERS[n].unit}] {ANSWERS[n].comment}"
                     for n in names)


def check_source(names: Sequence[str]) -> str:
    """A check cell, one short line: ``check(my_exam, r1=r1, R1=R1)``."""
    return f"check({EXAM_VARIABLE}, " + ", ".join(f"{n}={n}" for n in names) + ")"


def _answers_table() -> str:
    rows = ["| name | what | unit | how to write it |", "|---|---|---|---|"]
    rows += [f"| `{n}` | {a.what} | {a.unit} | {a.form}{'; ' + a.note if a.note else ''} |"
             for n, a in ANSWERS.items()]
    return "\n".join(rows)


def _introduction(seed: int | None, student: str | None) -> str:
    who = f" for {student}" if student else ""
    variant = f", variant {seed}" if seed is not None else ""
    drawn = f", drawn from the seed {seed}" if seed is not None else ""
    lines = [
        f"# Practice exam{who} — planar 3R arm{variant}",
        "",
        "An exam of your own: the Robotics I exam on the planar 3R arm (January 11, 2012) with "
        f"new numbers{drawn}. Solve it, and let this notebook tell you, answer by answer, "
        "whether you are right.",
        "",
        "**How to use it**",
        "",
        "1. Run the set-up cell below (Shift+Enter): it holds the data of your exam.",
        "2. Solve a question — on paper, or with code in cells you add.",
        "3. In the answer cell under the question, replace each `...` by your answer, in the "
        "unit its comment names, then run it.",
        "4. Run the check cell below it. It prints one line per answer: `✓` right, `✗` not yet "
        "(with a hint), `…` not answered yet, or not checked because its answer cell did not "
        "run (fix that cell, run it, then check again). (A `NameError` there: run the set-up "
        "cell first.)",
        "",
        "Change an answer and check again as often as you like: the check says whether an answer "
        "is right, never what it is. Numbers are checked, not strings: lengths to "
        f"{number(LENGTH_TOL_M * 1000)} mm per metre of the arm's reach (l1 + l2 + l3), H* to "
        f"{count_words(H_MAX_DIGITS)} significant digits (rounded or cut), T to "
        f"{number(T_TOL_S * 1000)} ms, angles "
        f"to {number(ANGLE_TOL_DEG)} deg modulo a full turn (180 and −180 are the same), lists "
        "of pairs in any order; a configuration is a maximiser where H is as close to H* as "
        f"the best point of a grid of step {number(GRID_STEP)} rad can be for your arm.",
        "",
        "The questions that ask for a sketch or an explanation (Exercise 1, question 4; "
        "Exercise 2, questions 2 and 3) are not checked here.",
    ]
    if seed is not None:  # a student practising alone may see the worked solution
        lines += ["", f"Stuck, or done? {SOLUTION_HINT}"]
    else:
        lines[-1] += (" Each check cell also records your answers in its output, so that your "
                      "instructor can grade the notebook you hand in without running it.")
    return "\n".join(lines)


def practice_notebook(data: ExamData, seed: int | None, student: str | None = None):
    """The practice notebook for ``data`` (drawn from ``seed``), as an nbformat notebook.

    A class's notebook (``seed=None``, from :func:`~planar3r.practice.write_roster`) shows no
    seed and no command that prints its key: its seed comes from the class's secret.

    Cells: the title and how to use it; the set-up cell (tag ``setup``); the statement
    (:func:`planar3r.exam.variant.statement_markdown`); the table of the answers' names and units;
    then for each of :data:`QUESTIONS` a heading ``Question N — ...``, an answer cell (tag
    :data:`ANSWER_TAG`) and a check cell (tag :data:`CHECK_TAG`). Cell ids are fixed, so the
    same arguments give the same file.

    Parameters
    ----------
    data : ExamData
        The exam.
    seed : int or None
        The seed it was drawn from (shown in the title), None for a class's notebook.
    student : str, optional
        The student's id, shown in the title.

    Examples
    --------
    >>> from planar3r.exam.variant import draw_variant
    >>> nb = practice_notebook(draw_variant(7), 7)
    >>> [c.source for c in nb.cells if "answer" in c.metadata.get("tags", [])][0].split()[:3]
    ['r1', '=', '...']
    """
    import nbformat
    from nbformat import v4

    cells = [
        v4.new_markdown_cell(_introduction(seed, student), id="title"),
        v4.new_code_cell(setup_source(data), id="setup", metadata={"tags": ["setup"]}),
        v4.new_markdown_cell(_demoted(statement_markdown(data, seed)).strip(), id="statement"),
        v4.new_markdown_cell("## Your answers\n\nEach answer has a name; write it in the answer "
                             "cell of its question, in its unit:\n\n" + _answers_table(),
                             id="answers"),
    ]
    for k, question in enumerate(QUESTIONS, start=1):
        names = ", ".join(f"`{n}` [{ANSWERS[n].unit}]" for n in question.names)
        cells += [
            v4.new_markdown_cell(f"### Question {k} — {question.title}\n\n{question.text}\n\n"
                                 f"Answer: {names}.", id=f"question-{k}"),
            v4.new_code_cell(answer_source(question.names), id=f"answer-{k}",
                             metadata={"tags": [ANSWER_TAG]}),
            v4.new_code_cell(check_source(question.names), id=f"check-{k}",
                             metadata={"tags": [CHECK_TAG]}),
        ]
    practice: dict[str, object] = {} if seed is None else {"seed": int(seed)}
    if student is not None:
        practice["student"] = student
    nb = v4.new_notebook(cells=cells, metadata={
        "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
        "language_info": {"name": "python"},
        "planar3r": {"practice": practice},
    })
    nbformat.validate(nb)
    return nb


def notebook_text(data: ExamData, seed: int | None, student: str | None = None) -> str:
    """The file's text of :func:`practice_notebook` (the same arguments, the same text)."""
    import nbformat

    text = nbformat.writes(practice_notebook(data, seed, student))
    return text + "\n" if not text.endswith("\n") else text


def write_notebook(path: Path, data: ExamData, seed: int | None,
                   student: str | None = None) -> Path:
    """Write :func:`practice_notebook` to ``path`` (its folder must exist), atomically, readable
    by all (:data:`~planar3r.practice.files.STUDENT_MODE`: a student receives it); return
    ``path``.

    Raises
    ------
    OSError
        If the file cannot be written.
    """
    return write_atomically(Path(path), notebook_text(data, seed, student), mode=STUDENT_MODE)
