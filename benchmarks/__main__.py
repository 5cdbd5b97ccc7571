"""``python -m benchmarks [--quick]``: the benchmark table in Markdown (``make bench``).

It measures, and asserts nothing about time: a row over its budget is reported, not failed.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

from . import baseline, browser, grading, grid, hub, machine, memory, notebooks, present, sliders
from .timing import Row, markdown_table


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__)
    parser.add_argument("--quick", action="store_true",
                        help="fewer repeats, no 2000 x 2000 grid, no nbval run, no browser, "
                             "no hub and no grading (a smoke test; with --only present: notebook "
                             "01 only; with --only hub: 10 students only; with --only grading: a "
                             "class of 60)")
    parser.add_argument("--only",
                        choices=["grid", "sliders", "memory", "notebooks", "present", "browser",
                                 "hub", "grading"],
                        action="append",
                        help="measure only these groups of rows (repeatable)")
    parser.add_argument("--nbval-repeats", type=int, default=1, metavar="N",
                        help="how many times to re-execute the notebooks (default 1)")
    parser.add_argument("--scales", default="1,1.5", metavar="S,S",
                        help="the display scales of the slider and browser rows (default 1,1.5: "
                             "a notebook's and make present's)")
    args = parser.parse_args(argv)
    scales = tuple(float(s) for s in args.scales.split(","))
    groups = args.only or ["grid", "sliders"] + ([] if args.quick else [
        "memory", "notebooks", "present", "browser", "hub", "grading"])

    command = "python -m benchmarks" + "".join(f" {a}" for a in (argv or sys.argv[1:]))
    # the machine first: every timing row is also given as a multiple of this baseline, and the
    # budgets are judged on that multiple
    base = baseline.measure(repeats=5 if args.quick else 9, together=True)
    # the browser set-up's deadlines (tests/support/pace.py) stretched by the same measurement
    os.environ.setdefault("PLANAR3R_PACE", f"{base.busy_factor:.3f}")
    os.environ["PLANAR3R_BASELINE_MS"] = f"{base.ms:.3f}"  # for the rows' notes' goals
    header = ["## planar3r benchmark", "", f"`{command}`", "", *machine.describe(),
              f"- machine factor: **{base.factor:.2f}** (the baseline b, {base.describe()}; "
              "every budget below is judged on a row's multiple of b)", ""]
    print("\n".join(header), flush=True)
    start = time.perf_counter()
    rows = [Row("machine: baseline b, the exam's double loop in Python, 315 × 315",
                list(base.alone), "ms", note=f"measured first; factor b / {baseline.REFERENCE_MS} "
                f"ms = {base.factor:.2f}; one loop on each of {base.cores} cores at once: "
                f"{base.together_ms:.1f} ms", cpu=list(base.cpu))]
    if "grid" in groups:
        rows += grid.rows(quick=args.quick)
    if "sliders" in groups:
        rows += sliders.rows(quick=args.quick, scales=scales)
    if "memory" in groups:
        rows += memory.rows(quick=args.quick)
    if "notebooks" in groups:
        rows += notebooks.rows(repeats=args.nbval_repeats)
    if "present" in groups:
        rows += present.rows(quick=args.quick)
    if "browser" in groups:
        rows += browser.rows(quick=args.quick, scales=scales)
    if "hub" in groups:
        rows += hub.rows(quick=args.quick)
    if "grading" in groups:
        rows += grading.rows(quick=args.quick)
    # the machine again, last: this machine's speed changes from hour to hour, and a baseline
    # measured in a slow minute would make every row look fast. The rows are judged on the
    # faster of the two (the smaller b): a budget is not met by a slow baseline.
    again = baseline.measure(repeats=5 if args.quick else 9)
    judged_ms = min(base.ms, again.ms)
    rows.insert(1, Row("machine: baseline b again, measured last", list(again.alone), "ms",
                       note=f"b as judged: the smaller of the two, {judged_ms:.1f} ms"
                       + (f"; the machine's speed changed by {again.ms / base.ms:.2f}x "
                          "during the run" if not 0.8 <= again.ms / base.ms <= 1.25 else ""),
                       cpu=list(again.cpu)))
    print(markdown_table(rows, judged_ms))
    about = {
        "sliders": "slider rows: the callback a slider change triggers, recomputation, Agg "
                   "render and ipympl's PNG encode + send included (see benchmarks/sliders.py)",
        "present": "time-to-interactive rows: a page in Chromium, from its address to a "
                   "slider's first changed frame (see benchmarks/present.py)",
        "browser": "browser rows: a key press to the first changed pixels, timed in the page "
                   "(see benchmarks/browser.py)",
        "hub": "hub rows: this repository's deploy/ recipe on one JupyterHub on this machine, "
               "the local-process spawner, memory as PSS (see benchmarks/hub.py)",
        "grading": "grading rows: a roster's class graded by `grade_folder`, honest notebooks "
                   "beside 64 MB ones built to be slow (see benchmarks/grading.py)",
    }
    print(f"\nload average at the end: {machine.load_average()}; "
          f"benchmark wall time {time.perf_counter() - start:.0f} s. Every time column is "
          "over a row's n samples, taken in this run; b is the baseline, measured first "
          f"({base.ms:.1f} ms) and last ({again.ms:.1f} ms), the smaller of the two "
          f"({judged_ms:.1f} ms) taken, a budget is set on the reference machine (b = "
          f"{baseline.REFERENCE_MS} ms) and judged on the row's multiple of b"
          + "".join(f"; {text}" for group, text in about.items() if group in groups) + ".")
    return 0


if __name__ == "__main__":
    sys.exit(main())
