"""Bounded work per notebook, whatever is in it (issue 30, point 1): the issue's reproducers (a
2.8 MB answer cell of 1.4 million items, 10 MB, 60 MB, four 1.3 million-item cells, a check
cell's record of 10 million pairs) each get their row and their problem, and the rest of the
notebook is read as usual; 64 MB notebooks built to be slow are graded, in a subprocess as the
grader runs, within 2 s each (stretched by the machine's pace factor) and 200 MB of peak
memory (the subprocess's own maximum resident size); and honest notebooks grade as before --
2000 right answers in five written forms, none turned down."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap
from decimal import ROUND_HALF_UP, Decimal

import nbformat
import pytest
from support import pace

from benchmarks.grading import notebook_bytes, slow_notebooks
from planar3r.exam.variant import draw_variant
from planar3r.practice import answer_key
from planar3r.practice.checking import ANSWERS_MIME, recorded_value
from planar3r.practice.grading import grade_notebook
from planar3r.practice.reading import MAX_NOTEBOOK_BYTES

NAMES = ("r1", "R1", "secondary", "singular", "H_max", "q_max", "T", "q_goal")

#: The issue's limits for one notebook built to be slow: its row within this many seconds (on
#: the reference machine) and this much peak memory.
SECONDS, MEGABYTES = 2.0, 200


def record(answers: dict) -> list:
    """A check cell's outputs recording ``answers``, as the check cell writes them."""
    return [nbformat.v4.new_output("display_data", data={ANSWERS_MIME: {"answers": answers},
                                                         "text/plain": ""})]


@pytest.fixture(scope="module")
def exam():
    data = draw_variant(7)
    return data, answer_key(data).as_json()


def grade(raw: bytes, exam):
    data, key = exam
    return grade_notebook(raw, "s1", data, key)


# --- the reproducers, in-process --------------------------------------------------------


@pytest.mark.parametrize("items", [1_400_000, 5_000_000, 30_000_000])
def test_a_huge_answer_cell_is_unreadable_before_it_is_parsed_and_the_rest_is_read(items, exam):
    # 2.8 MB, 10 MB and 60 MB of `singular = [0,0,...]`; beside it, a right r1 and a right T
    _, key = exam
    raw = notebook_bytes([
        (["answer"], f"r1 = {key['r1']!r}", None),
        (["answer"], "singular = [" + "0," * (items - 1) + "0]", None),
        (["answer"], f"T = {key['T']!r}", None),
    ])
    row = grade(raw, exam)
    assert row.marks["singular"] == "unreadable"
    assert "longer than the 32 KB the grader reads" in row.problem, row.problem
    assert row.marks["r1"] == row.marks["T"] == "right", row


def test_four_answer_cells_of_a_million_items_each_are_each_unreadable(exam):
    _, key = exam
    cells = [(["answer"], f"{name} = [" + "0," * 1_300_000 + "0]", None)
             for name in ("r1", "R1", "secondary", "singular")]
    row = grade(notebook_bytes(cells + [(["answer"], f"q_goal = {key['q_goal']!r}", None)]),
                exam)
    assert [row.marks[n] for n in ("r1", "R1", "secondary", "singular")] == ["unreadable"] * 4
    assert row.marks["q_goal"] == "right"


def test_a_check_cells_record_of_ten_million_pairs_is_not_read_and_the_sources_are(exam):
    _, key = exam
    pairs = "[" + "[0,0]," * 9_999_999 + "[0,0]]"  # 60 MB, as the issue has it
    outputs = '[{"output_type": "display_data", "metadata": {}, "data": {"' + ANSWERS_MIME + \
        '": {"answers": {"singular": ' + pairs + '}}}}]'
    raw = notebook_bytes([(["answer"], f"r1 = {key['r1']!r}\nsingular = f()", None),
                          (["check"], "check(my_exam, r1=r1, singular=singular)", [])])
    raw = raw.replace(b'"outputs": [], "source": "check', b'"outputs": ' + outputs.encode()
                      + b', "source": "check')
    assert len(raw) > 60_000_000
    row = grade(raw, exam)
    assert row.marks["r1"] == "right" and row.marks["singular"] == "unreadable"
    assert "calls f" in row.problem and "too large to read" in row.problem, row.problem


def test_a_notebooks_answer_cells_share_one_budget(exam):
    # five hundred answer cells of 30 KB each (under the limit for one cell, 15 MB together)
    _, key = exam
    filler = "# " + "x" * 30_000 + "\n"
    cells = [(["answer"], f"{filler}r1 = {key['r1']!r}", None)]
    cells += [(["answer"], f"{filler}R1 = 1", None) for _ in range(500)]
    row = grade(notebook_bytes(cells), exam)
    assert row.marks["r1"] == "right"
    assert row.marks["R1"] == "unreadable" and "longer than the 128 KB" in row.problem


# --- 64 MB notebooks built to be slow, graded in a subprocess -----------------------------------
# (benchmarks/grading.py's, which grades a class of 300 with ten of them)


GRADER = textwrap.dedent("""
    import json, resource, sys, time
    from pathlib import Path
    from planar3r.exam import ExamData
    from planar3r.practice.grading import grade_notebook

    folder = Path(sys.argv[1])
    data = ExamData.from_dict(json.loads((folder / "exam.json").read_text()))
    key = json.loads((folder / "key.json").read_text())
    grade_notebook(None, "warm-up", data, key)
    for path in sorted(folder.glob("*.ipynb")):
        start, cpu = time.perf_counter(), time.process_time()
        row = grade_notebook(path.read_bytes(), path.stem, data, key)  # as grade_folder reads
        print(json.dumps({"name": path.stem, "seconds": time.perf_counter() - start,
                          "cpu": time.process_time() - cpu, "problem": row.problem,
                          "marks": row.marks}), flush=True)
    # the peak resident size of this process since it began (VmHWM: getrusage's ru_maxrss
    # would count the parent's pages it was forked with)
    status = Path("/proc/self/status")
    peak = next((int(line.split()[1]) for line in status.read_text().splitlines()
                 if line.startswith("VmHWM:")), None) if status.exists() else None
    if peak is None:
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print(json.dumps({"peak_mb": peak / 1024}))
""")


@pytest.mark.slow
def test_a_64_mb_notebook_built_to_be_slow_is_a_row_with_its_problem_within_2_s_and_200_mb(
        exam, tmp_path):
    data, key = exam
    names = {}
    for k, (name, raw) in enumerate(slow_notebooks(key["r1"])):
        assert 60 * 2**20 < len(raw) <= MAX_NOTEBOOK_BYTES, (name, len(raw))
        (tmp_path / f"n{k}.ipynb").write_bytes(raw)
        names[f"n{k}"] = name
        del raw
    (tmp_path / "exam.json").write_text(json.dumps(data.as_dict()))
    (tmp_path / "key.json").write_text(json.dumps(key))
    result = subprocess.run([sys.executable, "-c", GRADER, str(tmp_path)], capture_output=True,
                            text=True, timeout=pace.seconds(300))
    assert result.returncode == 0, result.stderr
    *rows, peak = [json.loads(line) for line in result.stdout.splitlines()]
    assert len(rows) == len(names)
    deadline = pace.seconds(SECONDS)
    for row in rows:
        name = names[row["name"]]
        assert row["problem"], (name, row)  # a row, with its problem
        assert row["seconds"] <= deadline, (name, row["seconds"], row["cpu"], pace.describe())
        if name != "twenty million empty cells" and name != "a 60 MB number":
            assert row["marks"]["r1"] == "right", (name, row)  # the rest is read
    assert peak["peak_mb"] <= MEGABYTES, peak


# --- honest notebooks grade as before -----------------------------------------------------------


def two_digits(x: float) -> str:
    exact = Decimal(repr(x))
    return str(exact.quantize(Decimal(1).scaleb(exact.adjusted() - 1), rounding=ROUND_HALF_UP))


def written(key: dict, data, form: str) -> tuple[str, list | None]:
    """The answer cells' source (one cell) of a right notebook in one of five forms, and the
    check cell's outputs for the last form."""
    k = key
    if form == "as the key has them":
        lines = [f"{n} = {k[n]!r}" for n in NAMES]
    elif form == "to the precision asked":
        lines = [f"r1 = {round(k['r1'], 3)}", f"R1 = {round(k['R1'], 3)}",
                 f"secondary = {[(round(a, 3), round(b, 3)) for a, b in k['secondary']]}",
                 f"singular = {[tuple(round(v, 1) for v in p) for p in k['singular']]}",
                 f"H_max = {two_digits(k['H_max'])}",
                 f"q_max = {tuple(round(v, 1) for v in k['q_max'])}",
                 f"T = {round(k['T'], 3)}", f"q_goal = {tuple(round(v, 1) for v in k['q_goal'])}"]
    elif form == "arithmetic and math functions":
        l1, l2, l3 = data.lengths_m
        lines = [f"R1 = {l1!r} + {l2!r} + {l3!r}", f"r1 = max(0, {k['r1']!r} * 1)",
                 "secondary = [" + ", ".join(f"({a!r} / 2 + {a!r} / 2, {b!r} * 1)"
                                             for a, b in k["secondary"]) + "]",
                 "singular = [(0 * 1, 0), (180, 0), (0, math.degrees(math.pi)), (180, 180)]",
                 f"H_max = round({k['H_max']!r}, 4)",
                 f"q_max = (np.degrees({math.radians(k['q_max'][0])!r}), "
                 f"math.degrees({math.radians(k['q_max'][1])!r}))",
                 f"T = {k['T'] * 1000!r} / 1000",
                 f"q_goal = tuple(np.rad2deg(np.array({[math.radians(v) for v in k['q_goal']]})))"]
    elif form == "arrays, tuples and turns":
        lines = [f"r1 = np.float64({k['r1']!r})", f"R1 = float({k['R1']!r})",
                 f"secondary = np.array({k['secondary']!r})",
                 f"singular = np.array({[[v - 360 for v in p] for p in k['singular']]!r})",
                 f"H_max = {k['H_max']!r}", f"q_max = np.array({k['q_max']!r}) + 360",
                 f"T = {k['T']!r}", f"q_goal = tuple({[v + 720 for v in k['q_goal']]!r})"]
    else:  # computed by the student's own code, the values recorded by the check cell
        lines = [f"{n} = my_answer({n!r})" for n in NAMES]
        return "\n".join(lines), record({n: recorded_value(n, k[n]) for n in NAMES})
    return "\n".join(lines), None


FORMS = ("as the key has them", "to the precision asked", "arithmetic and math functions",
         "arrays, tuples and turns", "recorded by the check cell")


def test_2000_right_answers_in_five_written_forms_are_all_right():
    seeds = range(1000, 1050)  # 50 variants x 5 forms x 8 answers
    turned_down = []
    for seed in seeds:
        data = draw_variant(seed)
        key = answer_key(data).as_json()
        for form in FORMS:
            source, outputs = written(key, data, form)
            nb = nbformat.v4.new_notebook(cells=[
                nbformat.v4.new_code_cell(source, metadata={"tags": ["answer"]}),
                nbformat.v4.new_code_cell("check(my_exam)", metadata={"tags": ["check"]},
                                          outputs=outputs or [])])
            row = grade_notebook(nbformat.writes(nb).encode(), "s1", data, key)
            turned_down += [(seed, form, n, row.marks[n], row.problem) for n in NAMES
                            if row.marks[n] != "right"]
    assert not turned_down, turned_down[:5]
    assert len(seeds) * len(FORMS) * len(NAMES) == 2000
