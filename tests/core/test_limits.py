"""Every promise of the README's "Limits" kept at the edges the second review found: huge angles,
arms of any size, profiles sampled at huge times, far poses on the command line, figure links,
unit-named JSON keys, and slider values outside their range.

Truth: exact arithmetic (``fractions``, mpmath with enough digits), closed forms, the exam's
formulas written out again (tests/support/arms.py), the exam's numbers; never the package's own
functions.
"""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
import urllib.parse
import warnings
from fractions import Fraction
from pathlib import Path

import ipywidgets as widgets
import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from support.arms import exam_fk

from planar3r import Planar3R, min_time_profile
from planar3r.core import kinematics, manipulability
from planar3r.core.angles import wrap, wrap_degrees
from planar3r.exam import ExamData
from planar3r.exam.solution import build_solution

EXAM_LENGTHS = (1.0, 0.5, 0.25)
EXAM_V, EXAM_A = (90, 120, 60), (150, 160, 240)
#: The exam's two goal solutions in closed form (rad): the goal (1.25, 0.5, 0) puts the wrist at
#: (1, 0.5); q1'' = atan2(4, 3) with q2 = -90 deg.
GOAL_SOLUTIONS = np.array([[0.0, math.pi / 2, -math.pi / 2],
                           [math.atan2(4, 3), -math.pi / 2, math.pi / 2 - math.atan2(4, 3)]])


@pytest.fixture(autouse=True)
def warnings_are_errors():
    """No RuntimeWarning (overflow, invalid value) at any edge: each one is an error here."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        yield


def exact_wrap_degrees(x: float) -> Fraction:
    """``x`` deg in (-180, 180], in exact rational arithmetic."""
    r = Fraction(x) % 360
    return r - 360 if r > 180 else r


def exact_wrap(x: float) -> float:
    """``x`` rad reduced to (-pi, pi] with mpmath at enough digits for ``x``'s size."""
    with mpmath.workdps(40 + int(math.log10(max(abs(x), 1.0)))):
        a, two_pi = mpmath.mpf(x), 2 * mpmath.pi
        r = a - two_pi * mpmath.floor(a / two_pi)
        return float(r - two_pi if r > mpmath.pi else r)


# -- huge angles, reduced exactly in their unit ------------------------------------------------

@pytest.mark.parametrize("x, truth", [(3.6e17, 0.0), (1e20, -80.0), (400.0, 40.0),
                                      (-180.0, 180.0), (1e300, None), (-7.2e22 - 2**24, None)])
def test_wrap_degrees_reduces_huge_angles_exactly(x, truth):
    exact = exact_wrap_degrees(x)
    if truth is not None:
        assert exact == truth
    assert wrap_degrees(x) == float(exact)


@given(st.floats(-1e300, 1e300))
def test_wrap_degrees_is_the_exact_residue(x):
    assert wrap_degrees(x) == float(exact_wrap_degrees(x))


@pytest.mark.parametrize("x", [1e8, 1e16, -3e16, 1e22, 1e300, 5.0, -12.0])
def test_wrap_reduces_huge_radians_modulo_the_true_two_pi(x):
    assert wrap(x) == pytest.approx(exact_wrap(x), abs=4e-16 if abs(x) > 4 * math.pi else 1e-15)


@pytest.mark.parametrize("phi", [1e8, 1e16, -1e16, 1e22, 1e300])
def test_ik_round_trips_at_huge_orientations(phi):
    lengths = EXAM_LENGTHS
    # A position the arm reaches with the orientation phi (its exact residue, by mpmath).
    pose = exam_fk(*lengths, (0.3, 0.8, exact_wrap(phi) - 1.1))
    solutions = Planar3R(*lengths).ik(pose[0], pose[1], phi)
    assert len(solutions) == 2
    for s in solutions:
        back = exam_fk(*lengths, s)
        assert np.hypot(*(back[:2] - pose[:2])) <= 1e-12 * sum(lengths)
        assert abs(math.remainder(back[2] - exact_wrap(phi), 2 * math.pi)) <= 1e-12


def test_solve_reads_huge_degrees_as_the_angle_they_are():
    # 3.6e17 deg is exactly 10^15 turns: the exam's start (1.75, 0, 0) and goal (1.25, 0.5, 0).
    start = build_solution(ExamData(EXAM_LENGTHS, (1.75, 0, 3.6e17), (1.25, 0.5, 0), EXAM_V,
                                    EXAM_A)).as_dict()
    assert start["ik_start_deg"] == [[0.0, 0.0, 0.0]]
    assert start["T_s"] == pytest.approx(1.5, abs=1e-9)   # the exam's answer
    goal = build_solution(ExamData(EXAM_LENGTHS, (1.75, 0, 0), (1.25, 0.5, 3.6e17), EXAM_V,
                                   EXAM_A)).as_dict()
    assert np.allclose(goal["ik_goal_deg"], np.degrees(GOAL_SOLUTIONS), atol=1e-9)
    assert goal["T_s"] == pytest.approx(1.5, abs=1e-9)


@pytest.mark.parametrize("huge", [1e8, 1e16, -3e17])
def test_a_motion_between_huge_joint_angles_turns_by_their_exact_difference(huge):
    from planar3r import min_time_motion

    V, A = np.radians(EXAM_V), np.radians(EXAM_A)
    motion = min_time_motion([huge, 0, 0], [0, huge, 0], V, A)
    with mpmath.workdps(60):   # exact residues of -huge and +huge, then the shorter way round
        d1 = abs(exact_wrap(-exact_wrap(huge)))
        d2 = abs(exact_wrap(huge))
    assert np.abs(motion.delta[:2]) == pytest.approx([d1, d2], abs=1e-15)
    # eqs. (2)-(4) by hand for each joint
    times = [d / v + v / a if d >= v * v / a else 2 * math.sqrt(d / a)
             for d, v, a in ((d1, V[0], A[0]), (d2, V[1], A[1]))]
    assert motion.T == pytest.approx(max(times), rel=1e-12)


# -- arms of any size: the size-1 answers times the scale --------------------------------------

@pytest.mark.parametrize("scale", [1e155, 1e-160, 1e-300, 1e300, 1e-307])
def test_ik_of_the_exam_pose_scaled_gives_the_exams_angles(scale):
    l1, l2, l3 = (scale * v for v in EXAM_LENGTHS)
    solutions = kinematics.ik(l1, l2, l3, 1.25 * scale, 0.5 * scale, 0.0)
    assert solutions.shape == (2, 3)
    assert np.abs(solutions - GOAL_SOLUTIONS).max() <= 1e-12


@given(st.integers(-300, 300), st.floats(0.1, 10), st.floats(0.1, 10),
       st.floats(-math.pi, math.pi), st.floats(-3, 3), st.floats(-3, 3))
def test_ik_round_trips_at_any_scale(exponent, a, b, q1, q2, q3):
    scale = 10.0 ** exponent
    lengths = (scale, a * scale, b * scale)
    q = (q1, q2, q3)
    pose = exam_fk(*lengths, q)
    solutions = kinematics.ik(*lengths, *pose)
    assert len(solutions) >= 1
    for s in solutions:
        back = exam_fk(*lengths, s)
        assert np.hypot(*(back[:2] - pose[:2])) <= 1e-11 * sum(lengths)


def exact_max_manipulability(l1: float, l2: float, l3: float):
    """``H*`` and its maximiser for the size-1 lengths, by mpmath: the zero of the gradient of
    eq. (1)'s ``H^2`` near the exam's (1.48, 0.24) rad."""
    with mpmath.workdps(30):
        def h2(q2, q3):
            s23 = mpmath.sin(q2 + q3)
            s3 = mpmath.sin(q3)
            return ((l1 * (l2 * mpmath.sin(q2) + l3 * s23)) ** 2
                    + (l3 * (l1 * s23 + l2 * s3)) ** 2 + (l2 * l3 * s3) ** 2)

        q = mpmath.findroot([lambda a, b: mpmath.diff(h2, (a, b), (1, 0)),
                             lambda a, b: mpmath.diff(h2, (a, b), (0, 1))], (1.48, 0.24))
        return float(mpmath.sqrt(h2(q[0], q[1]))), (float(q[0]), float(q[1]))


@pytest.mark.parametrize("scale", [1e150, 1e-150, 1e100, 1e-100, 1.0])
def test_max_manipulability_scales_as_length_squared(scale):
    value, (q2, q3) = exact_max_manipulability(*EXAM_LENGTHS)
    assert round(value, 4) == 0.7955   # the exam's H*
    best = manipulability.max_manipulability(*(scale * v for v in EXAM_LENGTHS))
    assert best.value == pytest.approx(value * scale**2, rel=1e-12)
    assert best.grid_value == pytest.approx(0.7955 * scale**2, rel=1e-3)
    assert 0 < best.accuracy <= 1e-8 * scale**2
    assert np.allclose(best.configurations[0], (q2, q3), atol=1e-7)


@pytest.mark.parametrize("scale", [1e150, 1e-150])
def test_manipulability_of_a_huge_or_tiny_arm_is_finite_and_scaled(scale):
    q2, q3 = np.linspace(-3, 3, 7), np.linspace(-2, 2, 7)
    s23 = np.sin(q2 + q3)
    size1 = np.sqrt((1 * (0.5 * np.sin(q2) + 0.25 * s23)) ** 2
                    + (0.25 * (s23 + 0.5 * np.sin(q3))) ** 2 + (0.125 * np.sin(q3)) ** 2)
    H = manipulability.manipulability(*(scale * v for v in EXAM_LENGTHS), q2, q3)
    assert np.allclose(H, size1 * scale**2, rtol=1e-12, atol=0)


@pytest.mark.parametrize("scale", [1e150, 1e-150])
def test_critical_points_of_a_huge_or_tiny_arm_are_those_of_eq_1(scale):
    points = manipulability.critical_points(*(scale * v for v in EXAM_LENGTHS))
    assert points.lengths == tuple(scale * v for v in EXAM_LENGTHS)
    assert points.euler_characteristic == 0 and len(points.maxima) == 2   # the exam's two peaks
    with mpmath.workdps(30):
        def h2(q2, q3):   # eq. (1) at size 1
            s23, s3 = mpmath.sin(q2 + q3), mpmath.sin(q3)
            return ((0.5 * mpmath.sin(q2) + 0.25 * s23) ** 2 + (0.25 * (s23 + 0.5 * s3)) ** 2
                    + (0.125 * s3) ** 2)

        for p in points.points:
            q2, q3 = (mpmath.mpf(float(v)) for v in p.q)
            gradient = [mpmath.diff(h2, (q2, q3), order) for order in ((1, 0), (0, 1))]
            assert max(abs(g) for g in gradient) < 1e-10
            assert p.value == pytest.approx(float(mpmath.sqrt(h2(q2, q3))) * scale**2,
                                            rel=1e-9, abs=1e-12 * scale**2)
    ridges = points.ridges()
    assert len(ridges) == len(points.saddles) and any(r.is_pass for r in ridges)
    for ridge in ridges:   # each line climbs from its saddle onto the maximum it names
        for path, peak in zip(ridge.paths, ridge.peaks, strict=True):
            assert peak >= 0 and np.allclose(path[0], ridge.saddle.q)
            end = np.angle(np.exp(1j * (path[-1] - points.maxima[peak].q)))
            assert np.abs(end).max() < 1e-9


# -- profiles sampled at huge times --------------------------------------------------------------

@pytest.mark.parametrize("delta, V, A", [(1e10, 1.0, 1e-300), (math.pi, 1e308, 1e-308)])
def test_triangular_profiles_at_huge_times_sample_without_overflow(delta, V, A):
    p = min_time_profile(delta, V, A)
    with mpmath.workdps(40):
        d, a = mpmath.mpf(delta), mpmath.mpf(A)
        T = 2 * mpmath.sqrt(d / a)   # triangular: V is never reached
        assert abs(mpmath.mpf(p.T) - T) <= 1e-14 * T
        times = [T / 4, T / 2, 3 * T / 4, T]
        truth = [a * (T / 4) ** 2 / 2, d / 2, d - a * (T / 4) ** 2 / 2, d]
        q, qd, _ = p.sample([float(t) for t in times])
    assert q == pytest.approx([float(v) for v in truth], rel=1e-12)
    assert q[1] == pytest.approx(delta / 2, rel=1e-14)
    assert qd[1] == pytest.approx(math.sqrt(delta) * math.sqrt(A), rel=1e-12)


# -- the command line at far poses, figures in a folder with a space --------------------------

def solve(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-W", "error::RuntimeWarning", "-m", "planar3r",
                           "solve", *args], capture_output=True, text=True, timeout=300)


def test_a_goal_beyond_the_largest_float_is_refused_with_its_distance_and_no_warning():
    result = solve("--goal", "1.7e308", "1.7e308", "0")
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "Warning" not in result.stderr
    assert "∞" not in result.stderr and "inf" not in result.stderr
    with mpmath.workdps(20):
        distance = mpmath.nstr(mpmath.hypot(mpmath.mpf(1.7e308), mpmath.mpf(1.7e308)), 4)
    assert distance == "2.404e+308"
    assert f"{distance} m from the base" in result.stderr


def test_figure_links_are_percent_encoded_and_resolve(tmp_path):
    folder = tmp_path / "fig dir (v2)"
    result = solve("--figures", str(folder))
    assert result.returncode == 0, result.stderr
    links = re.findall(r"!\[[^\]]*\]\(([^)\s]*)\)", result.stdout)
    assert len(links) == 3
    for link in links:
        assert " " not in link
        assert Path(urllib.parse.unquote(link)).is_file()


# -- JSON keys with their units ------------------------------------------------------------------

def test_json_names_the_units_of_H_and_of_the_poses_and_keeps_the_old_keys():
    sol = build_solution(ExamData(EXAM_LENGTHS, (1.75, 0, 0), (1.25, 0.5, 0), EXAM_V, EXAM_A))
    payload = json.loads(json.dumps(sol.as_dict()))
    mh = payload["max_manipulability"]
    assert round(mh["H_m2"], 4) == 0.7955 and round(mh["grid_H_m2"], 4) == 0.7955
    assert 0 < mh["accuracy_m2"] < 1e-8
    for key in ("H", "accuracy", "grid_H"):
        assert mh[key] == mh[f"{key}_m2"]
    data = payload["data"]
    assert data["start_xy_m"] == [1.75, 0] and data["start_phi_deg"] == 0
    assert data["goal_xy_m"] == [1.25, 0.5] and data["goal_phi_deg"] == 0
    assert data["start"] == [1.75, 0, 0] and data["goal"] == [1.25, 0.5, 0]
    # Either set of keys reads back.
    new_only = {k: v for k, v in data.items() if k not in ("start", "goal")}
    assert ExamData.from_dict(new_only) == ExamData.from_dict(data)


# -- slider values outside their range are refused, not clamped -------------------------------

class _Line:
    """A one-slider explorer (as in planar3r.ui.live's docstring)."""

    @staticmethod
    def make():
        from planar3r.ui.live import Explorer

        class Line(Explorer):
            def __init__(self):
                super().__init__({"slope": widgets.FloatSlider(value=1.0, min=0.0, max=10.0),
                                  "n": widgets.IntSlider(value=2, min=1, max=5)}, 3, 2)

            def build(self):
                (self.line,) = self.fig.subplots().plot([0, 1], [0, 1])

            def update(self, slope, n):
                self.line.set_ydata([0, slope * n])
                return f"slope {slope:.1f} n {n}"

        return Line()


@pytest.mark.parametrize("name, value", [("slope", 50.0), ("slope", -1.0), ("n", 9),
                                         ("slope", math.nan)])
def test_a_value_outside_a_sliders_range_is_refused_naming_it(name, value):
    explorer = _Line.make()
    before, readout = explorer.controls[name].value, explorer.readout.value
    with pytest.raises(ValueError, match=rf"^{name} must be within its slider's range \["):
        explorer.controls[name].value = value
    assert explorer.controls[name].value == before and explorer.readout.value == readout


def test_a_value_inside_the_range_and_a_widened_range_still_work():
    explorer = _Line.make()
    explorer.controls["slope"].value = 3.0
    assert explorer.readout.value == "slope 3.0 n 2"
    explorer.controls["slope"].max = 50.0
    explorer.controls["slope"].value = 40.0
    assert explorer.readout.value == "slope 40.0 n 2"
    explorer.controls["slope"].min = 45.0     # a range moved past the value carries it along
    assert explorer.controls["slope"].value == 45.0


def test_a_value_the_page_sends_is_still_clamped_not_an_error_in_the_kernel():
    explorer = _Line.make()
    explorer.controls["slope"].set_state({"value": 10.000000000000002})   # as a comm message
    assert explorer.controls["slope"].value == 10.0
    assert explorer.readout.value == "slope 10.0 n 2"


def test_a_real_explorer_refuses_a_length_beyond_its_slider():
    from planar3r.ui.explorers import WorkspaceExplorer

    explorer = WorkspaceExplorer()
    high = explorer.controls["l1"].max
    with pytest.raises(ValueError, match=r"^l1 must be within its slider's range"):
        explorer.controls["l1"].value = high * 10
    assert explorer.controls["l1"].value <= high


# -- H on a full meshgrid: the grid path, and the same numbers ----------------------------------

def naive_H(l1, l2, l3, Q2, Q3):
    s2, s3, s23 = np.sin(Q2), np.sin(Q3), np.sin(Q2 + Q3)
    return np.sqrt((l1 * (l2 * s2 + l3 * s23)) ** 2 + (l3 * (l1 * s23 + l2 * s3)) ** 2
                   + (l2 * l3 * s3) ** 2)


@pytest.mark.parametrize("indexing", ["ij", "xy"])
@pytest.mark.parametrize("n", [50, 315])
def test_manipulability_on_a_meshgrid_is_eq_1(indexing, n):
    q2 = np.linspace(-np.pi, np.pi, n)
    q3 = np.linspace(-2.0, 3.0, n + 7)
    Q2, Q3 = np.meshgrid(q2, q3, indexing=indexing)
    H = Planar3R(*EXAM_LENGTHS).manipulability(Q2, Q3)
    assert H.shape == Q2.shape
    assert np.allclose(H, naive_H(*EXAM_LENGTHS, Q2, Q3), rtol=1e-12, atol=1e-15)


def test_a_meshgrid_with_one_point_changed_is_not_taken_for_a_grid():
    q = np.linspace(-np.pi, np.pi, 300)
    Q2, Q3 = np.meshgrid(q, q, indexing="ij")
    Q2[150, 151] += 0.5
    Q3[10, 20] -= 0.25
    H = Planar3R(*EXAM_LENGTHS).manipulability(Q2, Q3)
    assert np.allclose(H, naive_H(*EXAM_LENGTHS, Q2, Q3), rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_a_meshgrid_with_a_bad_angle_is_refused(bad):
    q = np.linspace(-np.pi, np.pi, 300)
    Q2, Q3 = np.meshgrid(q, q, indexing="ij")
    Q2[:, 7] = bad
    Q3b = Q3.copy()
    Q3b[5] = bad
    for args, name in (((Q2, Q3), "q2"), ((np.meshgrid(q, q, indexing="ij")[0], Q3b), "q3")):
        with pytest.raises(ValueError, match=rf"^{name} must be finite"):
            Planar3R(*EXAM_LENGTHS).manipulability(*args)
