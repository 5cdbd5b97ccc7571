"""Rows: a class graded without running anything (issue 30): ``grade_folder`` on a roster's folder
of 300 handed-in notebooks, ten of them 64 MB notebooks built to be slow; one such notebook alone;
and the peak memory of a process grading them.

The class is written as an instructor writes it (``planar3r practice --roster``), its honest
notebooks filled in with their key's answers; the slow ones (:func:`slow_notebooks`) are each
filled another way with what makes a reader slow -- a 60 MB answer cell, ten million source
lines, thousands of answer cells, a check cell's record of ten million pairs, an output nested
millions deep, twenty million empty cells. A row whose grades are not what they must be (every
honest answer right, every slow notebook a row with its problem) says so in its note.
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys
import tempfile
import textwrap
import time
from collections.abc import Iterator
from pathlib import Path

from .timing import Budget, Row

#: The class: this many students, the last ``SLOW`` of them handing in a slow notebook.
CLASS, SLOW = 300, 10

#: The answers' names (as ``planar3r.practice.NAMES``; written out, so that a renamed answer
#: shows here).
NAMES = ("r1", "R1", "secondary", "singular", "H_max", "q_max", "T", "q_goal")

_MIME = "application/vnd.planar3r.answers+json"


def notebook_bytes(cells: list[tuple[list[str], object, list | None]]) -> bytes:
    """A notebook's file from ``(tags, source, outputs)`` triples, written as bytes directly (a
    60 MB source through nbformat would take longer than grading it)."""
    parts = []
    for k, (tags, source, outputs) in enumerate(cells):
        parts.append(f'{{"cell_type": "code", "execution_count": null, "id": "c{k}", '
                     f'"metadata": {{"tags": {json.dumps(tags)}}}, '
                     f'"outputs": {json.dumps(outputs or [])}, '
                     f'"source": {json.dumps(source, ensure_ascii=False)}}}')
    return ('{"cells": [' + ", ".join(parts) + '], "metadata": {}, "nbformat": 4, '
            '"nbformat_minor": 5}').encode()


def slow_notebooks(r1: float, limit: int = 64 * 2**20 - 4096) -> Iterator[tuple[str, bytes]]:
    """Notebooks of about ``limit`` bytes (the grader's largest, 64 MB), each filled another
    way with what makes a reader slow, beside an answer cell with ``r1 = r1``: ``(what, its
    bytes)``, made one at a time."""
    right = (["answer"], f"r1 = {r1!r}", None)
    yield "one answer cell of 32 million items", notebook_bytes(
        [right, (["answer"], "singular = [" + "0," * ((limit - 400) // 2) + "0]", None)])
    yield "ten million source lines", notebook_bytes(
        [right, (["answer"], ["T = 1.5\n"] * ((limit - 400) // 13), None)])
    yield "2200 answer cells of 30 KB", notebook_bytes(
        [right] + [(["answer"], "# " + "x" * 30_000 + "\nR1 = 1", None)] * 2200)
    yield "a 60 MB cell that is not ASCII", notebook_bytes(
        [right, (["answer"], "T = '😀" + "é" * ((limit - 400) // 2 - 10) + "'", None)])
    yield "twenty million empty cells", b'{"cells": [' + b"{}, " * ((limit - 100) // 4) \
        + b'{}], "nbformat": 4}'
    yield "a 60 MB number", b'{"cells": [], "nbformat": 4' + b"0" * (limit - 100) + b"}"

    def with_check_outputs(outputs: bytes) -> bytes:  # the check cell's, the last cell's
        head, tail = notebook_bytes([right, (["check"], "check(my_exam, r1=r1)", [])]).rsplit(
            b'"outputs": []', 1)
        return head + b'"outputs": ' + outputs + tail

    pairs = b"[" + b"[0,0]," * ((limit - 1000) // 6) + b"[0,0]]"
    yield "a record of ten million pairs", with_check_outputs(
        b'[{"output_type": "display_data", "metadata": {}, "data": {"' + _MIME.encode()
        + b'": {"answers": {"singular": ' + pairs + b"}}}}]")
    yield "an output nested 32 million deep", with_check_outputs(
        b"[" * ((limit - 1000) // 2) + b"]" * ((limit - 1000) // 2))


def _filled(path: Path, answers: dict) -> None:
    """Each ``NAME = ...`` line of the notebook's answer cells set to its answer."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        if "answer" not in cell.get("metadata", {}).get("tags", []):
            continue
        lines = "".join(cell["source"]).split("\n")
        for k, line in enumerate(lines):
            name = line.split("=")[0].strip()
            if name in answers and line.split("=", 1)[1].strip().startswith("..."):
                lines[k] = f"{name} = {answers[name]!r}"
        cell["source"] = "\n".join(lines)
    path.write_text(json.dumps(nb), encoding="utf-8")


def build_class(folder: Path, size: int, slow: int) -> list[str]:
    """A roster's folder of ``size`` students, its notebooks handed in: the honest ones filled
    with their key's answers, the last ``slow`` replaced by slow notebooks. Returns the ids of
    the slow ones."""
    folder.mkdir(parents=True, exist_ok=True)
    roster = folder.parent / "class.csv"
    roster.write_text("id\n" + "".join(f"s{k:04d}\n" for k in range(size)), encoding="utf-8")
    subprocess.run([sys.executable, "-m", "planar3r", "practice", "--roster", str(roster),
                    "--out", str(folder)], check=True, capture_output=True)
    with open(folder / "key.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    kinds = slow_notebooks(0.0)
    slow_ids = []
    for k, row in enumerate(rows):
        answers = {n: json.loads(row[n]) for n in NAMES}
        path = folder / f"{row['id']}.ipynb"
        if k < len(rows) - slow:
            _filled(path, answers)
            continue
        try:
            _, raw = next(kinds)
        except StopIteration:
            kinds = slow_notebooks(0.0)
            _, raw = next(kinds)
        path.write_bytes(raw)
        slow_ids.append(row["id"])
    return slow_ids


_PEAK = textwrap.dedent("""
    import json, sys
    from pathlib import Path
    from planar3r.practice.grading import grade_folder
    report = grade_folder(Path(sys.argv[1]))
    status = Path("/proc/self/status").read_text().splitlines()
    print(next(int(line.split()[1]) for line in status if line.startswith("VmHWM:")) / 1024)
""")


def rows(quick: bool = False) -> list[Row]:
    """The grading rows: the whole class, one slow notebook, the peak memory."""
    from planar3r.practice.grading import grade_folder, grade_notebook, read_key

    size, slow = (60, 2) if quick else (CLASS, SLOW)
    name = f"grading: a class of {size}, {slow} of them 64 MB notebooks built to be slow"
    with tempfile.TemporaryDirectory(prefix="planar3r-grading-") as tmp:
        folder = Path(tmp) / "class"
        slow_ids = build_class(folder, size, slow)
        wall, cpu, note = [], [], "`grade_folder`: every notebook read, checked against key.csv"
        for _ in range(1 if quick else 3):
            start, start_cpu = time.perf_counter(), time.process_time()
            report = grade_folder(folder)
            wall.append(time.perf_counter() - start)
            cpu.append(time.process_time() - start_cpu)
        honest = [r for r in report.rows if r.id not in slow_ids]
        if any(mark != "right" for r in honest for mark in r.marks.values()) or any(
                not r.problem for r in report.rows if r.id in slow_ids):
            note = "**wrong grades**: an honest answer not right, or a slow notebook without " \
                   "its problem"
        out = [Row(name, wall, "s", Budget(10.0), note=note, cpu=cpu)]
        key = {student: (data, answers) for student, data, answers in read_key(folder)}
        one, one_cpu = [], []
        for student in slow_ids:
            data, answers = key[student]
            start, start_cpu = time.perf_counter(), time.process_time()
            grade_notebook((folder / f"{student}.ipynb").read_bytes(), student, data, answers)
            one.append(1e3 * (time.perf_counter() - start))
            one_cpu.append(1e3 * (time.process_time() - start_cpu))
        out.append(Row("grading: one 64 MB notebook built to be slow, read and checked", one,
                       "ms", Budget(2000.0, statistic="p90"), note="file read included",
                       cpu=one_cpu))
        if Path("/proc/self/status").exists():
            peak = subprocess.run([sys.executable, "-c", _PEAK, str(folder)], check=True,
                                  capture_output=True, text=True)
            out.append(Row(f"grading: peak memory of a process grading the class of {size}",
                           [float(peak.stdout.strip())], "MB", Budget(200.0),
                           note="VmHWM of a subprocess running `grade_folder`, interpreter and "
                                "imports included"))
    return out
