"""One formatter per quantity (:mod:`planar3r.core.formats`): each on the exam's numbers as the
exam prints them and on the edges of a float, and the same value printed the same way in the
solution sheet, an explorer's readout, its text alternative (``describe()``) and its worked
solution, and the practice key.

The exam's numbers are computed here from its closed forms, not read from the package: the
radii ``l1 - l2 + l3`` and ``l1 + l2 - l3``, ``T = 2 V2/A2`` (joint 2 in case b), joint 1's
``T1'' = 2 sqrt(Delta1/A1)`` with ``Delta1 = 2 arctan(1/2)``, ``H*`` on a fine grid.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from support.arms import exam_H

from planar3r.core import formats
from planar3r.exam import EXAM, answers
from planar3r.exam.solution import build_solution, solution_markdown
from planar3r.practice import answer_key

L1, L2, L3 = EXAM.lengths_m
R2, BIG_R2 = L1 - L2 + L3, L1 + L2 - L3               # 0.75 m, 1.25 m
T = 2 * math.radians(120) / math.radians(160)          # joint 2, case b: 1.5 s
DELTA1 = 2 * math.atan(0.5)                            # q1 of q_B'': 53.13 deg
T1 = 2 * math.sqrt(DELTA1 / math.radians(150))         # case c: 1.1903 s


def fine_grid_H_star() -> float:
    """``H*`` of eq. (1) on a grid of 0.05 deg around the exam's maximiser (84.24, 14.17)."""
    q2 = np.radians(np.arange(83.0, 85.5, 0.05))
    q3 = np.radians(np.arange(13.0, 15.5, 0.05))
    return float(exam_H(L1, L2, L3, q2[:, None], q3[None, :]).max())


# -- each formatter on the exam's numbers -------------------------------------------------------

@pytest.mark.parametrize(("text", "expected"), [
    (lambda: formats.length(R2), "0.75 m"),
    (lambda: formats.length(BIG_R2), "1.25 m"),
    (lambda: formats.length(L1 + L2 + L3), "1.75 m"),
    (lambda: formats.angle(DELTA1), "53.13°"),
    (lambda: formats.angle(math.pi / 2 - DELTA1), "36.87°"),
    (lambda: formats.angle(-math.pi / 2), "-90°"),
    (lambda: formats.radians(0.02), "0.02 rad"),
    (lambda: formats.time(T), "1.5 s"),
    (lambda: formats.time(T1), "1.1903 s"),
    (lambda: formats.manipulability(fine_grid_H_star()), "0.7955 m²"),
    (lambda: formats.manipulability(0.79549), "0.7955 m²"),
    (lambda: formats.area(math.pi * (BIG_R2**2 - R2**2)), "3.1416 m²"),
    (lambda: formats.speed(1.36), "1.36 m/s"),
    (lambda: formats.velocity(math.radians(120)), "120 deg/s"),
    (lambda: formats.acceleration(math.radians(160)), "160 deg/s²"),
    (lambda: formats.percentage(0.99375), "99.4 %"),
])
def test_each_quantity_prints_the_exams_numbers_as_the_exam_does(text, expected):
    assert text() == expected


def test_lists_intervals_and_bounds_write_the_unit_once():
    assert formats.listed([1, 0.5, 0.25]) == "1, 0.5, 0.25 m"
    assert formats.vector([0, math.pi / 2, -math.pi / 2]) == "(0°, 90°, -90°)"
    assert formats.vector([1.25, 0.5], formats.length) == "(1.25, 0.5) m"
    assert formats.vector(np.radians([90, 120, 60]), formats.velocity) == "(90, 120, 60) deg/s"
    assert formats.interval(R2, BIG_R2) == "[0.75, 1.25] m"
    assert formats.interval(0, -0.25) == "[0, -0.25] m"
    assert formats.bounds(R2, BIG_R2) == "0.75 ≤ ρ ≤ 1.25 m"


@pytest.mark.parametrize(("lo", "hi"), [(1.0, 1.0), (1 - 1e-9, 1 + 1e-9), (0.99996, 1.00004)])
def test_bounds_whose_ends_print_the_same_say_rho_equals(lo, hi):
    assert formats.bounds(lo, hi) == "ρ = 1 m"  # never "1 ≤ ρ ≤ 1 m"


def test_a_thin_annulus_is_said_rho_equals_in_the_region_text():
    from planar3r.core.workspace import Region

    assert answers.region_text(Region(((1 - 1e-9, 1 + 1e-9),))) == "ρ = 1 m"


# -- the edges: 0, -0, infinities, tiny and huge numbers, rounding up -----------------------

@pytest.mark.parametrize(("quantity", "unit"), [
    (formats.length, " m"), (formats.time, " s"), (formats.manipulability, " m²"),
    (formats.area, " m²"), (formats.speed, " m/s"), (formats.radians, " rad"),
])
def test_the_edges_of_a_float(quantity, unit):
    assert quantity(0.0) == quantity(-0.0) == f"0{unit}"
    assert quantity(math.inf) == f"∞{unit}" and quantity(-math.inf) == f"−∞{unit}"
    assert quantity(1e-300) == f"1e-300{unit}" and quantity(-1e-300) == f"-1e-300{unit}"
    assert quantity(1e300) == f"1e+300{unit}"
    assert quantity(0.99995) == f"1{unit}"           # rounds up to 1, not 1.0000 or 0.9999
    assert quantity(1e-5) == f"1e-05{unit}"           # below the 4 decimals: not lost as 0
    assert quantity(123456.78) == f"123456.78{unit}"
    assert quantity(1.2e6) == f"1.2e+06{unit}"
    assert quantity(1.0, unit=False) == "1"


def test_the_edges_of_the_quantities_shown_in_other_units():
    assert formats.angle(0.0) == formats.angle(-0.0) == "0°"
    assert formats.angle(math.inf) == "∞°"
    assert formats.angle(-1e-300) == "0°"            # below 1e-12 of half a turn: round-off
    assert formats.angle(math.radians(0.999951)) == "1°"
    assert formats.angle(math.radians(1e-5)) == "1e-05°"
    assert formats.angle(1e300) == "5.73e+301°"
    assert formats.velocity(-0.0) == "0 deg/s" and formats.velocity(math.inf) == "∞ deg/s"
    assert formats.velocity(math.radians(1e-6)) == "1e-06 deg/s"   # the data's smallest bound
    assert formats.acceleration(math.radians(1e6)) == "1e+06 deg/s²"  # and its largest
    assert formats.percentage(0.0) == formats.percentage(-0.0) == "0 %"
    assert formats.percentage(7e-17) == "0 %" and formats.percentage(0.9999995) == "100 %"
    assert formats.percentage(math.inf) == "∞ %"


def test_a_scale_prints_round_off_as_zero_and_nothing_else():
    assert formats.length(6.1e-17, scale=1.75) == "0 m"   # a tip at x = cos(90°) l...
    assert formats.length(-6.1e-17, scale=1.75) == "0 m"
    assert formats.length(1e-9, scale=1.75) == "1e-09 m"  # ... but not a nanometre
    assert formats.manipulability(5.7e-17, scale=0.7955) == "0 m²"
    assert formats.length(6.1e-17) == "6.1e-17 m"        # without a scale, kept


def test_one_number_rule():
    assert formats.number(1.19029) == "1.1903" and formats.number(180, 0) == "180"
    assert formats.number(0.123456, 6) == "0.123456" and formats.number(math.nan) == "nan"


# -- one value, one way, everywhere ------------------------------------------------------------

@pytest.fixture(scope="module")
def sheet() -> str:
    return solution_markdown(build_solution(EXAM))


def test_the_sheet_prints_the_exams_answers_with_the_formatters(sheet):
    for text in (formats.manipulability(fine_grid_H_star()), formats.time(T),
                 formats.time(T1), formats.bounds(R2, BIG_R2), formats.angle(DELTA1)):
        assert text in sheet, text
    assert f"H* = {formats.manipulability(answer_key(EXAM).H_max)}" in sheet
    assert f"T = min{{T', T''}} = {formats.time(answer_key(EXAM).T)}" in sheet
    assert "1 ≤ ρ ≤ 1" not in sheet and "m^2" not in sheet and " deg)" not in sheet


def test_h_star_is_printed_the_same_in_the_sheet_readouts_descriptions_and_solutions(sheet):
    from planar3r.ui.explorers.singularities import SingularityExplorer
    from planar3r.ui.explorers.surface import SurfaceExplorer

    h_star = formats.manipulability(answer_key(EXAM).H_max)
    assert h_star == "0.7955 m²" and f"H* = {h_star}" in sheet
    surface = SurfaceExplorer(show_answers=True)
    assert f"<b>{h_star}</b>" in surface.readout.value        # the row H* (refined)
    assert f"H* = {h_star}" in " ".join(surface.describe())
    assert f"H* = {h_star}" in surface.solution_html(1)  # question 2, the global maximum
    maximiser = formats.vector(build_solution(EXAM).maximum.configurations[0])
    assert maximiser in sheet and maximiser in surface.readout.value
    assert maximiser in " ".join(surface.describe()) and maximiser in surface.solution_html(1)
    grid = formats.vector(build_solution(EXAM).maximum.grid_configuration)
    assert grid.endswith("°)") and grid in sheet and grid in surface.readout.value  # in degrees
    singular = SingularityExplorer(show_answers=True)
    assert f"<b>{h_star}</b>" in singular.readout.value        # the row H* = max of H
    assert f"H* = {h_star}" in " ".join(singular.describe())


def test_t_is_printed_the_same_in_the_sheet_readout_description_and_solution(sheet):
    from planar3r.ui.explorers.trajectory import TrajectoryExplorer

    t = formats.time(answer_key(EXAM).T)
    t1 = formats.time(T1)
    assert (t, t1) == ("1.5 s", "1.1903 s")
    explorer = TrajectoryExplorer(show_answers=True)
    readout, described = explorer.readout.value, " ".join(explorer.describe())
    for text in (sheet, readout, explorer.solution_html(0)):
        assert f"T = min{{T', T''}} = {t}" in text
        assert f"T'' = max{{{formats.time(T1, unit=False)}, " in text
    assert f"takes T = {t}" in described and f"T1 = {t1}" in described
    assert f"T1 = 2 √(Δ1/A1) = {t1}" in explorer.solution_html(1) and t1 in sheet
    assert "1.5000" not in readout + described  # no other format of the same time


def test_r2_is_printed_the_same_in_the_sheet_readout_description_and_solution(sheet):
    from planar3r.ui.explorers.workspaces import WorkspaceExplorer

    key = answer_key(EXAM)
    ((lo, hi),) = key.secondary
    assert formats.interval(lo, hi) == formats.interval(R2, BIG_R2) == "[0.75, 1.25] m"
    explorer = WorkspaceExplorer(show_answers=True)
    readout, described, solution = (explorer.readout.value, " ".join(explorer.describe()),
                                    explorer.solution_html(1))
    for text in (sheet, readout, described, solution):
        assert formats.interval(lo, hi) in text, text        # the annulus piece
    for text in (sheet, described, solution):
        assert formats.bounds(lo, hi) in text, text          # the region: 0.75 ≤ ρ ≤ 1.25 m
    assert f"Primary workspace: **annulus**, {formats.bounds(key.r1, key.R1)}" in sheet
    assert formats.interval(key.r1, key.R1) in readout


def test_the_free_q1_sentence_is_one_sentence_wherever_it_is_said():
    from planar3r.exam import ExamData
    from planar3r.ui.explorers.trajectory import TrajectoryExplorer

    data = ExamData((1, 1, 0.5), (0.5, 0, 0), (1.2, 0.3, 30), (90, 120, 60), (150, 160, 240))
    sentence = answers.free_q1("start")
    sol = build_solution(data)
    assert answers.capital_first(sentence) in solution_markdown(sol)
    assert sentence in sol.uniqueness.reason
    explorer = TrajectoryExplorer(show_answers=True, lengths=(1, 1, 0.5), start=(0.5, 0, 0),
                                  goal=(1.2, 0.3, 30))
    assert answers.capital_first(sentence) in explorer.readout.value


def test_the_sum_of_squares_and_the_symmetry_are_said_once_for_every_text(sheet):
    from planar3r.practice import verdicts
    from planar3r.ui.explorers.singularities import SingularityExplorer
    from planar3r.ui.explorers.surface import SurfaceExplorer

    assert answers.VANISHING_RULE in sheet and answers.SUM_OF_SQUARES in sheet
    assert answers.VANISHING_RULE in SingularityExplorer().solution_html(0)
    (hint,) = verdicts(EXAM, singular=[(0, 0)])
    # the practice hint names the concept (a sum of squares), never when it vanishes (that
    # gives the four configurations away): tests/practice/test_hints.py
    assert "sum of squares" in hint.message and answers.VANISHING_RULE not in hint.message
    symmetry = build_solution(EXAM).maximum.symmetry
    assert symmetry in sheet and symmetry in SurfaceExplorer().solution_html(1)
    (hint,) = verdicts(EXAM, q_max=(10, 10))
    assert answers.MAXIMISER_SYMMETRY in hint.message
