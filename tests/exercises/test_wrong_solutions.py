"""Every check says ✗ to a typical wrong solution, with a counterexample that really is one.

For each slip of support/wrong_solutions.py (a sign, a swapped link, degrees for radians, the
wrong case, an off-by-one grid, a missing abs, ...), the check's verdict is wrong, and its
counterexample is judged again by independent truth (support/exercise_truth.py: the exam's
formulas, finite differences, brute force): the function really is wrong there; the printed
``Try it:`` call reproduces it; the counterexample is minimal as planar3r/exercises/shrinking.py
defines it (no move to a simpler input is a counterexample, judged by the independent truth
again, and no drawn counterexample is simpler); and the line printed holds none of the
reference solutions' code, nor the package's.
"""

from __future__ import annotations

import inspect
import json
import math
from pathlib import Path

import numpy as np
import pytest
from support.exercise_truth import is_wrong
from support.wrong_solutions import WRONG

from planar3r.core import kinematics, trajectory, workspace
from planar3r.core.manipulability import index
from planar3r.exercises import EXERCISES
from planar3r.exercises.shrinking import complexity, moves

ROOT = Path(__file__).resolve().parents[2]
SOLUTIONS = ROOT / "notebooks" / "exercises" / "solutions"


def reference_code_lines() -> set[str]:
    """Every line of code of the reference solutions (the solutions notebooks' cells that
    define a function) and of the package functions the checks compare with, of 12 characters
    or more."""
    lines = set()
    for path in SOLUTIONS.glob("*.ipynb"):
        for cell in json.loads(path.read_text())["cells"]:
            source = "".join(cell["source"])
            if cell["cell_type"] == "code" and "def " in source:
                lines |= {line.strip() for line in source.splitlines()}
    for function in (workspace.primary_workspace, workspace.secondary_pieces,
                     kinematics.jacobian, index.manipulability, trajectory.min_time_profile,
                     trajectory.min_time_motion):
        lines |= {line.strip() for line in inspect.getsource(function).splitlines()}
    return {line for line in lines if len(line) >= 12 and not line.startswith(("#", '"""'))}


REFERENCE = reference_code_lines()


@pytest.fixture(scope="module")
def verdicts():
    return {slip: EXERCISES[name].verdict(func) for slip, (name, func) in WRONG.items()}


@pytest.mark.parametrize("slip", WRONG)
def test_each_check_says_wrong_with_a_counterexample_that_really_is_one(slip, verdicts):
    name, func = WRONG[slip]
    verdict = verdicts[slip]
    assert verdict.status == "wrong", verdict.line
    assert verdict.line.startswith(f"✗ {name} is not right on ")
    counterexample = verdict.counterexample
    assert counterexample.minimal
    args = EXERCISES[name].arguments(counterexample.case)
    assert is_wrong(name, args, func), f"{slip}: not a counterexample: {verdict.line}"


@pytest.mark.parametrize("slip", WRONG)
def test_the_try_it_call_reproduces_the_counterexample(slip, verdicts):
    name, func = WRONG[slip]
    verdict = verdicts[slip]
    call = verdict.line.split("Try it: ", 1)[1].strip()
    assert call.startswith(f"{name}(")
    args = eval("(" + call[len(name) + 1:-1] + ",)", {"np": np, "math": math})
    expected = EXERCISES[name].arguments(verdict.counterexample.case)
    def flat(values):
        return np.concatenate([np.ravel(np.asarray(v, dtype=float)) for v in values])

    assert np.array_equal(flat(args), flat(expected))       # the same floats, to the bit
    assert is_wrong(name, args, func)


@pytest.mark.parametrize("slip", WRONG)
def test_the_counterexample_is_minimal_by_independent_truth(slip, verdicts):
    name, func = WRONG[slip]
    exercise = EXERCISES[name]
    case = verdicts[slip].counterexample.case
    simpler = [m for m in moves(case, exercise.kinds)
               if is_wrong(name, exercise.arguments(m), func)]
    assert not simpler, f"{slip}: {simpler[0]} is a simpler counterexample than {case}"
    drawn = [c for c in exercise.cases if is_wrong(name, exercise.arguments(c), func)]
    assert drawn and complexity(case, exercise.kinds) <= min(
        complexity(c, exercise.kinds) for c in drawn)


@pytest.mark.parametrize("slip", WRONG)
def test_no_verdict_prints_reference_code(slip, verdicts):
    line = verdicts[slip].line
    assert "def " not in line
    leaked = [code for code in REFERENCE if code in line]
    assert not leaked, f"{slip}: the verdict shows reference code: {leaked}"


def test_the_slips_cover_every_exercise():
    assert {name for name, _ in WRONG.values()} == set(EXERCISES)
