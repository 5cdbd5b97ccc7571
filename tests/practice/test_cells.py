"""A check cell whose answer cell did not run says so (issue 27, point 4), in a real kernel
(nbclient): an answer cell with a syntax error (``R1 = 1.55 m``), one that stops with an error,
one never run; the check cell then says ``not checked`` instead of judging the value of an
earlier run, and records nothing for the grader to take. The digits a student writes
(``H_max = 0.80``) reach the checker through the same hooks."""

from __future__ import annotations

import copy

import nbformat
import pytest
from nbclient import NotebookClient
from support import pace

from planar3r.exam import EXAM
from planar3r.practice import practice_notebook
from planar3r.practice.cells import literal_texts, names_set_by
from planar3r.practice.checking import ANSWERS_MIME

#: The cells run, in order, after the practice notebook's own set-up cell: (source, what the
#: check cells among them must print, line by line: a prefix of each line).
STEPS = [
    ("check(my_exam, r1=r1, R1=R1)",  # never run
     ["… r1 not checked: its answer cell has not run yet",
      "… R1 not checked: its answer cell has not run yet"]),
    ("r1 = 0.25\nR1 = 1.75", None),
    ("check(my_exam, r1=r1, R1=R1)", ["✓ r1 is right", "✓ R1 is right"]),
    ("r1 = 0.75\nR1 = 1.55 m", None),  # a syntax error: r1 and R1 keep the values above
    ("check(my_exam, r1=r1, R1=R1)",
     ["… r1 not checked: its answer cell did not run through (it stopped with a SyntaxError "
      "on line 2)", "… R1 not checked: its answer cell did not run through (it stopped with a "
      "SyntaxError on line 2)"]),
    ("r1 = 0.75\nR1 = 1.75 / 0", None),  # an error when it runs
    ("check(my_exam, r1=r1, R1=R1)",
     ["… r1 not checked: its answer cell did not run through (it stopped with a "
      "ZeroDivisionError on line 2)", "… R1 not checked"]),
    ("r1 = 0.75\nR1 = 1.75", None),  # fixed
    ("check(my_exam, r1=r1, R1=R1)", ["✗ r1 is not right", "✓ R1 is right"]),
    ("check(my_exam, r1=0.25, R1=R1)", ["✓ r1 is right", "✓ R1 is right"]),  # written in the call
    ("H_max = 0.80", None),
    ("check(my_exam, H_max=H_max)", ["✓ H_max is right"]),
    ("H_max = 0.8", None),
    ("check(my_exam, H_max=H_max)", ["✗ H_max is not right: the digits you give are right, "
                                     "but too few"]),
    ("check(my_exam, H_max=0.80)", ["✓ H_max is right"]),
    ("T = 1.5", None),
    ("T = 1.5 s", None),  # the cell that sets T last failed, even after a good run
    ("check(my_exam, T=T)", ["… T not checked"]),
]


@pytest.fixture(scope="module")
def ran():
    nb = practice_notebook(EXAM, 0)
    setup = next(c for c in nb.cells if c.id == "setup")
    again = copy.deepcopy(setup)
    again.id = "setup-again"
    cells = [copy.deepcopy(setup), again]  # the set-up cell run twice: hooks registered once
    cells += [nbformat.v4.new_code_cell(source) for source, _ in STEPS]
    run = nbformat.v4.new_notebook(cells=cells, metadata=nb.metadata)
    NotebookClient(run, kernel_name="python3", timeout=int(pace.seconds(120)),
                   allow_errors=True).execute()
    return run.cells[2:]


def printed(cell) -> list[str]:
    return "".join(o.get("text", "") for o in cell.outputs
                   if o.output_type == "stream").splitlines()


def recorded(cell) -> dict:
    out = {}
    for o in cell.outputs:
        if o.output_type == "display_data" and ANSWERS_MIME in o.data:
            out.update(o.data[ANSWERS_MIME]["answers"])
    return out


def test_a_check_says_when_its_answer_cell_did_not_run_instead_of_judging_an_old_value(ran):
    for (source, expected), cell in zip(STEPS, ran, strict=True):
        if expected is None:
            continue
        lines = printed(cell)
        assert len(lines) == len(expected), (source, lines)
        for line, start in zip(lines, expected, strict=True):
            assert line.startswith(start), (source, line)
            assert "cm" not in line  # not "looks like cm": the stale 0.75 is not judged


def test_what_did_not_run_is_not_recorded_for_the_grader(ran):
    by_source = list(zip((s for s, _ in STEPS), ran, strict=True))
    never, syntax = by_source[0][1], by_source[4][1]
    assert recorded(never) == {} and recorded(syntax) == {}
    assert recorded(by_source[2][1]) == {"r1": 0.25, "R1": 1.75}
    assert recorded(by_source[-1][1]) == {}


def test_the_names_a_cell_sets_are_known_even_when_it_does_not_parse():
    assert names_set_by("r1 = 0.75\nR1 = 1.55 m") == {"r1", "R1"}
    assert names_set_by("q_max: tuple = (84.8 13.7)") == {"q_max"}
    assert names_set_by("T, q_goal = 1.5, (1, 2, 3)\nx = H_max") == {"T", "q_goal"}
    assert names_set_by("def f():\n    r1 = 2\nprint(R1 == 3)") == set()
    assert literal_texts("H_max = 0.80\nT = -1.50\nr1 = 1 / 4") == {"H_max": "0.80",
                                                                   "T": "-1.50"}
