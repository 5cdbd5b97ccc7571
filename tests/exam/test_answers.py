"""The answer objects agree with the answers, for any lengths and poses: every sentence the
project prints about a secondary-workspace piece, a pose's reachability, a profile case or a tie
says what the computed region, solutions or times are -- and what brute force finds.

The bug that started this: for ``l = (1, 1, 1.5)`` the solution sheet said "No disk around the
base" above a secondary workspace that is the disk ``rho <= 0.5 m``.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from support.arms import every_orientation_reachable, length

from planar3r import exam
from planar3r.core import formats
from planar3r.core.kinematics import fk
from planar3r.core.trajectory import min_time_profile
from planar3r.exam import ExamData, answers
from planar3r.exam.solution import build_solution, solution_markdown


@st.composite
def arms(draw) -> tuple[float, float, float]:
    """Link lengths of every kind: random, l1 = l2, l2 > l1, l3 > l1 + l2, and l3 exactly at
    each bound that decides a piece (|l1 - l2|, min(l1, l2), l1 + l2)."""
    l1, l2, l3 = draw(length), draw(length), draw(length)
    kind = draw(st.sampled_from(["random", "l1 = l2", "l2 > l1", "l3 > l1 + l2", "l3 = ra",
                                 "l3 = min", "l3 = Ra"]))
    if kind == "l1 = l2":
        l2 = l1
    elif kind == "l2 > l1":
        l1, l2 = sorted((l1, l2))
        l2 = l2 if l2 > l1 else l1 * 1.5
    elif kind == "l3 > l1 + l2":
        l3 = (l1 + l2) * draw(st.floats(1.01, 3.0))
    elif kind == "l3 = ra" and l1 != l2:
        l3 = abs(l1 - l2)
    elif kind == "l3 = min":
        l3 = min(l1, l2)
    elif kind == "l3 = Ra":
        l3 = l1 + l2
    return (l1, l2, l3)


def brute_force_contains(lengths, rho) -> np.ndarray:
    """Is the point at distance ``rho`` reached with every orientation? By sampling 721
    orientations and the wrist's distance (independent of planar3r), with a margin of 1e-9 of
    the arm's size for the round-off of exactly balanced lengths."""
    margin = every_orientation_reachable(*lengths, np.atleast_1d(rho), n_phi=721)
    return margin >= -1e-9 * sum(lengths)


def inside_points(lo: float, hi: float) -> np.ndarray:
    """Points strictly inside ``[lo, hi]`` (or its one point, for a circle)."""
    if hi - lo <= 1e-12 * max(1.0, hi):
        return np.array([max(lo, 0.0)])
    return np.linspace(lo, hi, 9)[1:-1]


@given(arms())
def test_every_secondary_piece_says_empty_exactly_when_the_region_lacks_it(lengths):
    answer = answers.secondary_workspace(*lengths)
    region = answer.region
    for piece in answer.pieces:
        assert ("is empty" in piece.reason) == piece.empty, piece.reason
        assert f"{piece.piece.capitalize()} piece" in piece.reason
        if piece.empty:
            assert piece.hi < max(piece.lo, 0.0)
            continue
        rho = inside_points(piece.lo, piece.hi)
        assert region.contains(rho, 0.0).all(), (piece.reason, region)
        assert brute_force_contains(lengths, rho).all(), piece.reason
    # The region is the union of the pieces that are not empty, and nothing else.
    rho = np.linspace(0, sum(lengths), 401)
    kept = [p for p in answer.pieces if not p.empty]
    tol = 1e-12 * sum(lengths)
    union = np.zeros_like(rho, dtype=bool)
    for p in kept:
        union |= (rho >= max(p.lo, 0) - tol) & (rho <= p.hi + tol)
    assert np.array_equal(union, region.contains(rho, 0.0))
    # ... and the region says what brute force finds, away from its edges.
    edges = np.array([e for a in region.annuli for e in a] + [-1.0])
    far = np.abs(rho[:, None] - edges[None, :]).min(axis=1) > 1e-6 * sum(lengths)
    assert np.array_equal(brute_force_contains(lengths, rho[far]), region.contains(rho[far], 0))


@given(arms())
def test_the_secondary_workspace_sentence_names_its_pieces_and_shape(lengths):
    answer = answers.secondary_workspace(*lengths)
    kept = [p.piece for p in answer.pieces if not p.empty]
    if not kept:
        assert answer.region.is_empty and "no point" in answer.reason
    elif answer.merged:
        assert "merge" in answer.reason and len(answer.region.annuli) == 1
    elif len(kept) == 1:
        assert f"only the {kept[0]} piece" in answer.reason
    else:
        assert len(answer.region.annuli) == 2 and "both pieces hold points" in answer.reason


def _sheet(lengths) -> str:
    """The Markdown sheet for an arm (poses that every arm reaches: the stretched arm and a
    bent one, rounded to the 4 decimals of the command line's input)."""
    start = fk(*lengths, [0.0, 0.0, 0.0])
    goal = fk(*lengths, [0.3, 1.1, -0.7])
    data = ExamData(lengths, (start[0], start[1], 0.0),
                    (goal[0], goal[1], math.degrees(goal[2])), exam.V_DEG_S, exam.A_DEG_S2)
    return solution_markdown(build_solution(data))


@given(arms())
def test_the_sheet_never_states_a_piece_empty_that_the_region_contains_or_the_reverse(lengths):
    text = _sheet(lengths)
    answer = answers.secondary_workspace(*lengths)
    for piece in answer.pieces:
        (line,) = [t for t in text.splitlines() if t.startswith(f"- {piece.piece.capitalize()}")]
        said_empty = "is empty" in line
        assert said_empty == piece.empty, line
        if not said_empty:  # what the sheet says holds points, the region and brute force hold
            rho = inside_points(piece.lo, piece.hi)
            assert answer.region.contains(rho, 0).all(), line
            assert brute_force_contains(lengths, rho).all(), line
        else:  # what it says is empty is not in the region (its would-be interval is reversed)
            assert piece.hi < max(piece.lo, 0.0)
    (verdict,) = [t for t in text.splitlines() if t.startswith("Secondary workspace: **")]
    assert f"**{answer.region.describe()}**" in verdict


def test_the_sheet_of_the_issue_says_disk_and_no_empty_disk():
    text = _sheet((1.0, 1.0, 1.5))
    assert "Secondary workspace: **disk**: ρ ≤ 0.5 m" in text
    (disk,) = [t for t in text.splitlines() if t.startswith("- Disk piece")]
    assert "is empty" not in disk and "= [0, 0.5] m" in disk
    assert "No disk" not in text


def test_json_pieces_are_the_answer_objects_for_the_exam_and_for_the_issues_arm():
    pieces = build_solution(exam.EXAM).as_dict()["secondary_workspace_pieces"]
    assert [(p["piece"], p["empty"]) for p in pieces] == [("annulus", False), ("disk", True)]
    assert pieces[0]["interval_m"] == pytest.approx([0.75, 1.25])
    assert pieces[1]["interval_m"] == pytest.approx([0.0, -0.25])  # before emptiness: lo > hi
    assert all(set(p) == {"piece", "interval_m", "empty", "reason"} for p in pieces)


# -- reachability -------------------------------------------------------------------------------

poses = st.tuples(st.floats(-4, 4), st.floats(-4, 4), st.floats(-math.pi, math.pi))


@given(arms(), poses)
def test_reachability_says_where_the_wrist_is_against_the_sub_arms_annulus(lengths, pose):
    answer = answers.reachability(*lengths, *pose)
    l1, l2, l3 = lengths
    x, y, phi = pose
    r = math.hypot(x - l3 * math.cos(phi), y - l3 * math.sin(phi))  # independent of planar3r
    tol = 1e-9 * sum(lengths)
    assert answer.reachable == (len(answer.solutions) > 0)
    if r > l1 + l2 + tol:
        assert not answer.reachable and "out of reach" in answer.reason
        assert answer.where == "beyond reach"
    elif r < abs(l1 - l2) - tol:
        assert not answer.reachable and "inside the hole" in answer.reason
    elif abs(l1 - l2) + tol < r < l1 + l2 - tol:
        assert len(answer.solutions) == 2 and answer.reason.startswith("two solutions")
    if answer.reachable and not answer.free_q1:
        assert f"{formats.length(r)} from the base" in answer.reason


def test_a_pose_with_the_wrist_on_the_base_says_any_q1():
    answer = answers.reachability(1, 1, 0.5, 0.5, 0.0, 0.0)
    assert answer.free_q1 and answer.count == "any q1"
    assert answer.reason.startswith("any q1: the wrist is on the base")


# -- profile cases, ties ------------------------------------------------------------------------

@given(st.floats(1e-6, math.pi), st.floats(1e-3, 1e3), st.floats(1e-3, 1e3))
def test_a_joints_case_sentence_compares_delta_with_v2_over_a_as_the_case_does(delta, V, A):
    case = answers.joint_case(2, min_time_profile(delta, V, A))
    threshold = V * V / A
    expected = "a" if delta > threshold * (1 + 1e-9) else "c" if delta < threshold * (
        1 - 1e-9) else "b"
    assert case.case == expected
    sign = {"a": ">", "b": "=", "c": "<"}[expected]
    assert f" {sign} V2²/A2 = " in case.reason and f"case {expected}:" in case.reason
    assert case.reason.endswith(f"= {formats.time(case.profile.T)}")


@given(st.floats(10, 360))
def test_candidates_tie_exactly_when_their_times_agree_and_the_readout_says_why(V3):
    # The exam's task and bounds with V3 changed: T' = max(1.5, 90/V3 + V3/240) (case a), which
    # equals T'' = 1.5 s for every V3 >= 76.1 deg/s.
    data = ExamData(exam.LENGTHS, exam.START, exam.GOAL, (90, 120, V3), exam.A_DEG_S2)
    choice = answers.choose(data.plan())
    T1 = max(1.5, 90 / V3 + V3 / 240) if 90 > V3**2 / 240 else max(1.5, 2 * math.sqrt(90 / 240))
    assert choice.candidates[0].T == pytest.approx(T1, rel=1e-12)
    tie = abs(T1 - 1.5) <= 1e-9 * 1.5
    assert bool(choice.ties) == tie
    assert bool(choice.tie_reason) == tie
    if tie:
        assert "set by joint 2, which turns by 90° in each" in choice.tie_reason


def test_one_tolerance_decides_ties_and_slack():
    assert answers.same_time(1.0, 1.0 + 0.5e-9) and not answers.same_time(1.0, 1.0 + 2e-9)
    assert answers.same_time(1e200, 1e200 * (1 + 1e-10))  # relative: huge times too


def test_no_second_copy_of_a_case_description_a_tie_tolerance_or_a_reachability_sentence():
    """The sentences live in planar3r/exam/answers/ only: grep the rest of the package."""
    from pathlib import Path

    package = Path(answers.__file__).parents[2]
    phrases = [r"coast at V", r"bang-bang", r"triangular", r"peak √", r"out of reach:",
               r"wrist point .* is .* from the base", r"TIE_S\b", r"TIME_RTOL\s*=", r"TIME_TOL",
               r"CASE_TEXT", r"CASE_MEANING", r"same time T"]
    offenders = []
    for path in package.rglob("*.py"):
        if path.parent.name == "answers" or path.name in ("trajectory.py", "workspace.py",
                                                            "tolerances.py"):
            continue  # the sentences, and the two docstrings that derive cases and pieces
        text = path.read_text()
        offenders += [f"{path.name}: {p}" for p in phrases if re.search(p, text)]
    assert offenders == []
