"""The instructors' command line, run as a user runs it: ``python -m planar3r`` (and the
installed ``planar3r`` script) in a subprocess.

Truth comes from elsewhere: the exam's printed numbers, and, for other data, the exam's formulas
written out again here (direct kinematics, eq. (1), eqs. (2)-(4)), brute-force sampling of the
workspaces' definitions and of H.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from support import pace
from support.arms import reach_by_sampling
from support.cli_truth import (
    H,
    every_orientation_by_sampling,
    fk,
    ik_count,
    in_annuli,
    min_time,
    wrap_deg,
)

SCRIPT = Path(sys.executable).with_name("planar3r")
_RUNS: dict[tuple[str, ...], subprocess.CompletedProcess] = {}


def _execute(args: tuple[str, ...]) -> subprocess.CompletedProcess:
    command = [str(SCRIPT), *args[1:]] if args[0] == "script" else [
        sys.executable, "-m", "planar3r", *args[1:]]
    return subprocess.run(command, capture_output=True, text=True, timeout=pace.seconds(120))


def run(*args: str, script: bool = False) -> subprocess.CompletedProcess:
    """``python -m planar3r ARGS`` (or the console script), cached: each command runs once."""
    key = ("script" if script else "module", *args)
    if key not in _RUNS:
        _RUNS[key] = _execute(key)
    return _RUNS[key]


def prefetch(commands) -> None:
    """Run several commands at once (they are independent), filling the cache of :func:`run`."""
    keys = [("module", *c) for c in commands if ("module", *c) not in _RUNS]
    with ThreadPoolExecutor(max_workers=4) as pool:
        for key, result in zip(keys, pool.map(_execute, keys), strict=True):
            _RUNS[key] = result


def run_json(*args: str) -> dict:
    result = run(*args)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def data_args(data: dict) -> list[str]:
    """The ``solve`` options for a ``data`` dictionary, numbers written so they round-trip."""
    args = []
    for option, key in (("--lengths", "lengths_m"), ("--start", "start"), ("--goal", "goal"),
                        ("--vmax", "vmax_deg_s"), ("--amax", "amax_deg_s2")):
        args += [option, *(repr(float(v)) for v in data[key])]
    return args


EXAM_JOINT_TIMES = [[0.0, 1.5, 1.75], [1.1903, 1.5, 0.8645]]  # printed by the exam (4 decimals)


@pytest.fixture(scope="module")
def exam_solution() -> dict:
    prefetch([("solve", "--json"), ("solve",)])
    return run_json("solve", "--json")


def test_console_script_is_installed_and_help_explains_every_option_with_its_unit():
    assert SCRIPT.exists(), "pip install -e . creates the console script"
    top = run("--help", script=True)
    assert top.returncode == 0 and "solve" in top.stdout and "variant" in top.stdout
    text = " ".join(run("solve", "--help", script=True).stdout.split())
    for option, unit in (("--lengths L1 L2 L3", "in m"), ("--start X Y PHI", "in deg"),
                         ("--goal X Y PHI", "phi in deg"), ("--vmax V1 V2 V3", "in deg/s"),
                         ("--amax A1 A2 A3", "in deg/s^2"), ("--json", "JSON"),
                         ("--figures DIR", "PNG")):
        assert option in text and unit in text, (option, unit)
    for default in ("1 0.5 0.25", "1.75 0 0", "1.25 0.5 0", "90 120 60", "150 160 240"):
        assert default in text
    variant = " ".join(run("variant", "--help").stdout.split())
    assert "--seed N" in variant and "--solution" in variant and "--json" in variant


def test_solve_defaults_give_the_exams_workspaces_and_singularities(exam_solution):
    sol = exam_solution
    # The exam: r1 = 0.25, R1 = 1.75; r2 = l1 - l2 + l3 = 0.75, R2 = l1 + l2 - l3 = 1.25;
    # the sub-arm's annulus ra = 0.5, Ra = 1.5 (all in m).
    for key, radii in (("primary_workspace_m", [[0.25, 1.75]]),
                       ("secondary_workspace_m", [[0.75, 1.25]]),
                       ("auxiliary_workspace_m", [[0.5, 1.5]])):
        assert np.array(sol[key]) == pytest.approx(np.array(radii), abs=1e-12), key
    assert sol["primary_workspace_shape"] == sol["secondary_workspace_shape"] == "annulus"
    singular = {tuple(wrap_deg(q).round(9) % 360) for q in sol["singular_configurations_deg"]}
    assert singular == {(0.0, 0.0), (0.0, 180.0), (180.0, 0.0), (180.0, 180.0)}


def test_solve_defaults_give_the_refined_maximum_manipulability_near_the_exams(exam_solution):
    best = exam_solution["max_manipulability"]
    assert best["H"] >= 0.79 and best["H"] == pytest.approx(0.7955, abs=1e-4)
    (a2, a3), (b2, b3) = best["q2_q3_deg"]
    # The exam: (q2*, q3*) = (1.48, 0.24) rad, about (84.8, 13.7) deg, on a 0.02 rad grid.
    assert (a2, a3) == pytest.approx((84.8, 13.7), abs=1.2)
    assert (b2, b3) == pytest.approx((-a2, -a3), abs=1e-9)
    assert H((1, 0.5, 0.25), *np.radians([a2, a3])) == pytest.approx(best["H"], abs=1e-12)


def test_solve_defaults_give_the_exams_motions_and_minimum_time(exam_solution):
    sol = exam_solution
    assert np.array(sol["ik_start_deg"]) == pytest.approx(np.array([[0, 0, 0]]), abs=1e-9)
    goal_solutions = np.array([[0, 90, -90], [53.13, -90, 36.87]])
    assert np.array(sol["ik_goal_deg"]) == pytest.approx(goal_solutions, abs=5e-3)
    first, second = sol["candidates"]
    assert first["q_goal_deg"] == pytest.approx([0, 90, -90], abs=1e-9)
    assert (first["joint_times_s"], first["cases"], first["T_s"]) == (
        pytest.approx(EXAM_JOINT_TIMES[0], abs=5e-5), ["d", "b", "a"], pytest.approx(1.75))
    assert (second["joint_times_s"], second["cases"], second["T_s"]) == (
        pytest.approx(EXAM_JOINT_TIMES[1], abs=5e-5), ["c", "b", "a"], pytest.approx(1.5))
    assert sol["T_s"] == pytest.approx(1.5) and sol["best_candidate"] == 1
    # q_B'' = (2 arctan 0.5, -pi/2, -(2 arctan 0.5 - pi/2)) rad = (53.13, -90, 36.87) deg
    q_b = np.degrees([2 * math.atan(0.5), -math.pi / 2, -(2 * math.atan(0.5) - math.pi / 2)])
    assert sol["q_goal_deg"] == pytest.approx(q_b, abs=1e-9)
    assert sol["unique"] is False and "joints 1 and 3" in sol["uniqueness"]


def test_solve_markdown_prints_the_exams_numbers_in_the_exams_order(exam_solution):
    result = run("solve", script=True)  # the installed console script
    assert result.returncode == 0 and result.stderr == ""
    text = result.stdout
    assert text == run("solve").stdout  # python -m planar3r prints the same
    for expected in ("0.25 ≤ ρ ≤ 1.75 m", "0.75 ≤ ρ ≤ 1.25 m",
                     "(0°, 0°), (0°, 180°), (180°, 0°), (180°, 180°)",
                     "H* = 0.7955 m²", "q_A = (0°, 0°, 0°)", "q_B' = (0°, 90°, -90°)",
                     "q_B'' = (53.13°, -90°, 36.87°)", "T' = max{0, 1.5, 1.75} = 1.75 s",
                     "T'' = max{1.1903, 1.5, 0.8645} = 1.5 s", "T = min{T', T''} = 1.5 s",
                     "q(T) = (53.13°, -90°, 36.87°)", "Not unique",
                     "d: Δ = 0: no motion, the joint stays still; T = 0"):
        assert expected in text, expected
    headings = ["Primary workspace", "Secondary workspace", "Singular configurations",
                "Maximum manipulability", "Inverse kinematics", "Candidate motions",
                "Minimum time", "Uniqueness"]
    positions = [text.index(f"### {h}") for h in headings]
    assert positions == sorted(positions)


# --- other data, checked against independent computations -----------------------------------

OTHER_DATA = {
    # l3 >= |l1 - l2|: the secondary workspace is a disk and an annulus; start stretched.
    "disk-and-annulus": ((1.0, 0.8, 0.5), (2.3, 0.0, 0.0), (1.2, 0.3, 30.0),
                         (100.0, 80.0, 120.0), (200.0, 100.0, 300.0)),
    # the last link too long: no secondary workspace; both poses with two solutions (4 motions).
    "empty-secondary": ((0.5, 0.25, 1.0), fk((0.5, 0.25, 1.0), (10, 60, -30)),
                        fk((0.5, 0.25, 1.0), (-120, -45, 100)), (60.0, 60.0, 60.0),
                        (100.0, 100.0, 100.0)),
    # l1 = l2: a disk, no hole in the primary workspace.
    "equal-lengths": ((0.7, 0.7, 0.7), fk((0.7, 0.7, 0.7), (0, 90, 0)),
                      fk((0.7, 0.7, 0.7), (45, -120, 30)), (45.0, 90.0, 180.0),
                      (90.0, 90.0, 90.0)),
    # the exam's arm and poses, slow joints and strong motors: every moving joint in case a.
    "exam-arm-slow-joints": ((1.0, 0.5, 0.25), (1.75, 0.0, 0.0), (1.25, 0.5, 0.0),
                             (20.0, 25.0, 30.0), (1000.0, 1000.0, 1000.0)),
}


def _other_args(name: str) -> tuple[str, ...]:
    lengths, start, goal, V, A = OTHER_DATA[name]
    data = {"lengths_m": lengths, "start": start, "goal": goal, "vmax_deg_s": V,
            "amax_deg_s2": A}
    return ("solve", "--json", *data_args(data))


@pytest.fixture(scope="module")
def other_solutions() -> dict[str, dict]:
    prefetch([_other_args(name) for name in OTHER_DATA])
    return {name: run_json(*_other_args(name)) for name in OTHER_DATA}


@pytest.mark.parametrize("name", OTHER_DATA)
def test_solve_workspaces_match_their_definitions_by_sampling(other_solutions, name):
    sol, lengths = other_solutions[name], OTHER_DATA[name][0]
    (r1, R1), = sol["primary_workspace_m"]
    lo, hi = reach_by_sampling(lengths)
    assert (r1, R1) == pytest.approx((lo, hi), abs=5e-3)
    rho = np.linspace(0, sum(lengths), 4001)
    truth = every_orientation_by_sampling(lengths, rho)
    answer = in_annuli(sol["secondary_workspace_m"], rho)
    edges = [e for piece in sol["secondary_workspace_m"] for e in piece]
    far = np.all(np.abs(rho[:, None] - np.array(edges + [-1.0])[None, :]) > 5e-3, axis=1)
    assert np.array_equal(truth[far], answer[far])
    expected_shape = {"disk-and-annulus": "disk + annulus", "empty-secondary": "empty",
                      "equal-lengths": "disk", "exam-arm-slow-joints": "annulus"}[name]
    assert sol["secondary_workspace_shape"] == expected_shape


@pytest.mark.parametrize("name", OTHER_DATA)
def test_solve_manipulability_and_singularities_match_a_brute_force_search(other_solutions, name):
    sol, lengths = other_solutions[name], OTHER_DATA[name][0]
    q = np.linspace(-np.pi, np.pi, 1601)
    brute = H(lengths, q[:, None], q[None, :])
    best = sol["max_manipulability"]
    assert best["H"] >= brute.max() - 1e-12
    assert best["H"] == pytest.approx(brute.max(), abs=1e-4)
    for q2, q3 in best["q2_q3_deg"]:
        assert H(lengths, *np.radians([q2, q3])) == pytest.approx(best["H"], abs=1e-12)
    for q2, q3 in sol["singular_configurations_deg"]:
        assert H(lengths, *np.radians([q2, q3])) < 1e-12


@pytest.mark.parametrize("name", OTHER_DATA)
def test_solve_motions_match_the_closed_form_minimum_times(other_solutions, name):
    sol = other_solutions[name]
    lengths, start, goal, V, A = OTHER_DATA[name]
    for pose, key in ((start, "ik_start_deg"), (goal, "ik_goal_deg")):
        assert len(sol[key]) == ik_count(lengths, pose)
        for q in sol[key]:
            x, y, phi = fk(lengths, q)
            assert (x, y) == pytest.approx(pose[:2], abs=1e-9)
            assert abs(wrap_deg(phi - pose[2])) < 1e-9
    candidates = sol["candidates"]
    assert len(candidates) == len(sol["ik_start_deg"]) * len(sol["ik_goal_deg"])
    for c in candidates:
        delta = wrap_deg(np.subtract(c["q_goal_deg"], c["q_start_deg"]))
        by_hand = [min_time(d, v, a) for d, v, a in zip(delta, V, A, strict=True)]
        assert c["joint_times_s"] == pytest.approx([t for t, _ in by_hand], abs=1e-9)
        assert c["cases"] == [case for _, case in by_hand]
        assert c["T_s"] == pytest.approx(max(t for t, _ in by_hand), abs=1e-12)
    times = [c["T_s"] for c in candidates]
    assert sol["T_s"] == min(times) and times[sol["best_candidate"]] == min(times)
    best = candidates[sol["best_candidate"]]
    assert sol["q_goal_deg"] == best["q_goal_deg"] and sol["q_start_deg"] == best["q_start_deg"]
    slack = any(t < sol["T_s"] - 1e-9 for t in best["joint_times_s"])
    ties = sum(abs(t - sol["T_s"]) < 1e-9 for t in times) > 1
    assert sol["unique"] is not (slack or ties)
    if name == "exam-arm-slow-joints":
        assert [c["cases"] for c in candidates] == [["d", "a", "a"], ["a", "a", "a"]]


def test_solve_markdown_explains_an_empty_secondary_workspace():
    lengths, start, goal, V, A = OTHER_DATA["empty-secondary"]
    data = {"lengths_m": lengths, "start": start, "goal": goal, "vmax_deg_s": V,
            "amax_deg_s2": A}
    text = run("solve", *data_args(data)).stdout
    assert "Secondary workspace: **empty**: no point is reached with every orientation" in text
    assert "the wrist circle is wider than the sub-arm's ring" in text
    assert "T(A' -> B')" in text and "T(A'' -> B'')" in text  # four candidates, all named


# --- variants -------------------------------------------------------------------------------

VARIANT_SEEDS = [0, 2012]


@pytest.fixture(scope="module")
def variants() -> dict[int, dict]:
    prefetch([("variant", "--seed", str(s), "--json") for s in VARIANT_SEEDS]
             + [("variant", "--seed", str(s), "--solution") for s in VARIANT_SEEDS])
    return {s: run_json("variant", "--seed", str(s), "--json") for s in VARIANT_SEEDS}


def test_variant_is_deterministic_and_depends_on_the_seed(variants):
    again = run("variant", "--seed", "0", "--json", script=True)  # a second, separate run
    assert json.loads(again.stdout) == variants[0]
    assert variants[0]["data"] != variants[2012]["data"]
    statement = run("variant", "--seed", "0").stdout
    assert statement and statement == run("variant", "--seed", "0", script=True).stdout


@pytest.mark.parametrize("seed", VARIANT_SEEDS)
def test_variant_data_make_a_good_exam_by_independent_checks(variants, seed):
    data = variants[seed]["data"]
    assert set(data) == {"lengths_m", "start", "goal", "vmax_deg_s", "amax_deg_s2",
                         "start_xy_m", "start_phi_deg", "goal_xy_m", "goal_phi_deg"}
    for end in ("start", "goal"):  # the unit-named keys hold the same numbers as the old ones
        assert [*data[f"{end}_xy_m"], data[f"{end}_phi_deg"]] == data[end]
    lengths, V, A = data["lengths_m"], data["vmax_deg_s"], data["amax_deg_s2"]
    assert all(v > 0 and abs(v / 0.05 - round(v / 0.05)) < 1e-9 for v in lengths)
    assert all(b > 0 and b % 10 == 0 for b in V + A)
    assert ik_count(lengths, data["start"]) >= 1
    assert ik_count(lengths, data["goal"], tol=1e-6) == 2
    # The two candidate motions, by hand: start and goal solutions from the JSON, each checked
    # by direct kinematics, then eqs. (2)-(4).
    sol = variants[seed]["solution"]
    for pose, key in ((data["start"], "ik_start_deg"), (data["goal"], "ik_goal_deg")):
        for q in sol[key]:
            assert fk(lengths, q)[:2] == pytest.approx(pose[:2], abs=1e-9)
    totals, cases = [], []
    for qa in sol["ik_start_deg"]:
        for qb in sol["ik_goal_deg"]:
            delta = wrap_deg(np.subtract(qb, qa))
            by_hand = [min_time(d, v, a) for d, v, a in zip(delta, V, A, strict=True)]
            totals.append(max(t for t, _ in by_hand))
            cases.append({c for _, c in by_hand})
    assert len(totals) >= 2
    ordered = sorted(totals)
    assert ordered[1] - ordered[0] >= 0.05
    assert len(cases[int(np.argmin(totals))]) >= 2
    assert sol["T_s"] == pytest.approx(min(totals), abs=1e-12)


@pytest.mark.parametrize("seed", VARIANT_SEEDS)
def test_variant_data_fed_to_solve_give_the_same_solution(variants, seed):
    prefetch([("solve", "--json", *data_args(variants[s]["data"])) for s in VARIANT_SEEDS])
    assert run_json("solve", "--json", *data_args(variants[seed]["data"])) == (
        variants[seed]["solution"])


@pytest.mark.parametrize("seed", VARIANT_SEEDS)
def test_variant_prints_the_statement_and_with_solution_what_solve_prints(variants, seed):
    data = variants[seed]["data"]
    statement = run("variant", "--seed", str(seed)).stdout
    for section in ("## Exercise 1", "## Exercise 2", "## Bonus exercise"):
        assert section in statement
    assert "Solution" not in statement
    l1, l2, l3 = (f"{v:g}" for v in data["lengths_m"])
    assert f"l1 = {l1} m, l2 = {l2} m and l3 = {l3} m" in statement
    assert f"V1 = {data['vmax_deg_s'][0]:g} deg/s" in statement
    assert f"A3 = {data['amax_deg_s2'][2]:g} deg/s^2" in statement
    assert f"p_B = ({data['goal'][0]:g}, {data['goal'][1]:g}) m" in statement
    full = run("variant", "--seed", str(seed), "--solution").stdout
    solved = run("solve", *data_args(data)).stdout
    assert full == statement + "\n" + solved


# --- bad input ------------------------------------------------------------------------------

#: One command per kind of bad input, each run as a subprocess: (arguments, words the message
#: must hold -- the option, what is wrong, what is allowed).
BAD_INPUT = {
    "negative length": (("solve", "--lengths", "1", "-1", "0.25"),
                        ["--lengths", "L2 must be a positive length in m", "got -1"]),
    "length not a number": (("solve", "--lengths", "1", "0.5", "abc"),
                            ["--lengths", "L3 must be a positive length in m", "'abc'"]),
    "start out of reach": (("solve", "--start", "2", "0", "0"),
                           ["--start", "out of reach", "[0.5, 1.5] m"]),
    "goal orientation out of reach": (("solve", "--goal", "1.75", "0", "90"),
                                      ["--goal", "out of reach", "[0.5, 1.5] m"]),
    "angle not finite": (("solve", "--goal", "1.25", "0.5", "nan"),
                         ["--goal", "PHI must be a finite angle in deg"]),
    "zero velocity bound": (("solve", "--vmax", "90", "0", "60"),
                            ["--vmax", "V2 must be a positive velocity bound in deg/s"]),
    "acceleration not a number": (("solve", "--amax", "fast", "160", "240"),
                                  ["--amax", "A1 must be a positive acceleration bound in "
                                   "deg/s^2", "'fast'"]),
    "negative seed": (("variant", "--seed", "-3"), ["--seed", "non-negative integer", "-3"]),
}

#: More of each kind, run in-process through ``main`` (the same code path, without the cost of
#: starting Python for each).
MORE_BAD_INPUT = {
    "zero length": (("solve", "--lengths", "0", "0.5", "0.25"),
                    ["--lengths", "L1 must be a positive length in m", "got 0"]),
    "too few lengths": (("solve", "--lengths", "1", "0.5"), ["--lengths", "expected 3"]),
    "goal at the base": (("solve", "--goal", "0", "0", "0"), ["--goal", "out of reach"]),
    "coordinate not a number": (("solve", "--start", "x", "0", "0"),
                                ["--start", "X must be a finite coordinate in m", "'x'"]),
    "infinite velocity bound": (("solve", "--vmax", "90", "120", "inf"),
                                ["--vmax", "V3 must be a positive velocity bound"]),
    "negative acceleration bound": (("solve", "--amax", "150", "160", "-2.4e2"),
                                    ["--amax", "A3 must be a positive acceleration bound",
                                     "got -2.4e2"]),
    "tiny negative length": (("solve", "--lengths", "1", "0.5", "-1e-3"),
                             ["--lengths", "L3 must be a positive length", "got -1e-3"]),
    "seed not a number": (("variant", "--seed", "abc"), ["--seed", "non-negative integer"]),
    "unknown option": (("solve", "--speed", "1"), ["unrecognized arguments: --speed"]),
}


def check_bad_input_message(command: str, stderr: str, words: list[str]) -> None:
    assert "Traceback" not in stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    assert lines[0].startswith(("planar3r: error: ", f"planar3r {command}: error: ")), lines[0]
    for word in words:
        assert word in lines[0], (word, lines[0])


@pytest.fixture(scope="module")
def bad_runs() -> None:
    prefetch([args for args, _ in BAD_INPUT.values()])


@pytest.mark.parametrize("case", BAD_INPUT)
def test_bad_input_gives_one_line_saying_what_is_allowed_and_exit_status_2(bad_runs, case):
    args, words = BAD_INPUT[case]
    result = run(*args)
    assert result.returncode == 2
    assert result.stdout == ""
    check_bad_input_message(args[0], result.stderr, words)


@pytest.mark.parametrize("case", MORE_BAD_INPUT)
def test_more_bad_input_through_main_gives_one_line_and_exit_status_2(capsys, case):
    from planar3r.cli import main

    args, words = MORE_BAD_INPUT[case]
    with pytest.raises(SystemExit) as stopped:
        main(list(args))
    assert stopped.value.code == 2
    out, err = capsys.readouterr()
    assert out == ""
    check_bad_input_message(args[0], err, words)


def test_bad_input_from_the_console_script_is_one_line_too():
    result = run("solve", "--lengths", "1", "-1", "0.25", script=True)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert result.stderr.strip() == (
        "planar3r solve: error: --lengths: L2 must be a positive length in m from 1e-06 to "
        "1e+06, got -1")


# --- figures --------------------------------------------------------------------------------

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.mark.slow
def test_figures_are_written_as_png_files(tmp_path):
    folder = tmp_path / "figs"
    result = run("solve", "--json", "--figures", str(folder))
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["T_s"] == pytest.approx(1.5)  # stdout stays pure JSON
    names = sorted(p.name for p in folder.iterdir())
    assert names == ["manipulability.png", "profiles.png", "workspaces.png"]
    for path in folder.iterdir():
        content = path.read_bytes()
        assert content.startswith(PNG_MAGIC) and len(content) > 10_000


def test_figures_into_a_path_that_is_a_file_is_bad_input(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    result = run("solve", "--figures", str(blocker / "figs"))
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "--figures" in result.stderr
