"""Every number the notebooks' text states is checked here against the package.

A number in a markdown cell is not computed by the notebook: it is typed. So each one is either
recomputed below from the package (a *claim*: the typed digits must be the package's value,
rounded to as many decimals as typed), or is data the text is given (the exam's lengths and
bounds, an angle of a formula, a year of a reference: *given*, with the reason). A number typed
into a markdown cell later that is neither fails
:func:`test_every_number_in_the_text_is_accounted_for`.

The last tests check, for each explorer with the answers hidden, that its readout shows nothing
the notebook's Predict prompts and room questions ask.
"""

from __future__ import annotations

import inspect
import json
import math
import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from planar3r import Planar3R, exam, plan_rest_to_rest, timed_profile
from planar3r.core.manipulability import (
    critical_points,
    gradient_and_hessian_of_squared,
    grid_maximum,
    manipulability_grid,
    max_manipulability,
)
from planar3r.core.trajectory import (
    coordinated_motion,
    displacement_fractions,
    min_time_profile,
    straight_line_motion,
)
from planar3r.exam import answers
from planar3r.plotting import plot_manipulability

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
ARM = Planar3R(1.0, 0.5, 0.25)          # the exam's lengths, typed here (not exam.ARM)
V_DEG = np.array([90.0, 120.0, 60.0])   # the exam's bounds, deg/s and deg/s^2
A_DEG = np.array([150.0, 160.0, 240.0])
NUMBER = re.compile(r"(?<![\w.])\d+(?:\.\d+)?")
SCIENTIFIC = re.compile(r"(\d+(?:\.\d+)?)\s*\\cdot\s*10\^\{(-?\d+)\}")   # 1.5\cdot10^{-5}

#: Integers any text may use without a check: 0 to 12 (counts, small factors of formulas, angles
#: of 0, questions and steps), subscripts, the exam's date and the notebooks' numbers.
GENERIC = {str(n) for n in range(13)} | {"12", "13", "23", "123", "01", "02", "03", "04",
                                         "2012", "1985", "2009", "2017"}


def markdown(name: str) -> str:
    """All markdown cells of notebook ``name`` (links and LaTeX thin spaces removed)."""
    nb = json.loads((NOTEBOOKS / name).read_text())
    text = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    text = re.sub(r"\]\([^)]*\)", "]", text)        # link targets: file names, not claims
    return text.replace("\\,", "").replace("\u2009", "")


def stated(name: str) -> set[str]:
    """The numbers typed in the text: ``1.5\\cdot10^{-5}`` as one token, ``1.5e-5``."""
    text = markdown(name)
    scientific = {f"{m}e{e}" for m, e in SCIENTIFIC.findall(text)}
    return scientific | set(NUMBER.findall(SCIENTIFIC.sub(" ", text)))


def matches(token: str, truth: float) -> bool:
    """Whether the typed ``token`` is ``truth`` rounded to the token's decimals (of the
    mantissa, for ``1.5e-5``)."""
    mantissa, _, exponent = token.partition("e")
    scale = 10.0 ** int(exponent or 0)
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return math.isclose(float(mantissa), round(float(truth) / scale, decimals), abs_tol=1e-12)


# -- the truths, from the package ------------------------------------------------------------

@cache
def nb01() -> dict[str, float]:
    l1, l2, l3 = ARM.lengths
    primary = ARM.primary_workspace()
    (r1, R1), = primary.annuli
    (r2, R2), = ARM.secondary_workspace().annuli
    (ra, Ra), = ARM.auxiliary_workspace().annuli
    _, Ra_small = Planar3R(1, 0.25, 0.5).auxiliary_workspace().annuli[0]
    return {
        "0.25": r1, "1.75": R1, "0.75": r2, "1.25": R2, "0.5": ra, "1.5": Ra,
        # (1, 1, 0.5): the disk rho <= 1.5; (1, 0.25, 0.5): ring 0.75..1.25, width 0.5
        "1.5 disk": Planar3R(1, 1, 0.5).secondary_workspace().annuli[0][1],
        "1.25 small": Ra_small,
        "0.8": 0.8,  # a preset's length, checked below to be the disk + annulus arm
        # the further problems and misconceptions: (0.4, 0.9, 0.3) and (1, 0.8, 0.5)
        "0.2": Planar3R(0.4, 0.9, 0.3).primary_workspace().annuli[0][0],
        "1.6": Planar3R(0.4, 0.9, 0.3).primary_workspace().annuli[0][1],
        "0.7": 0.4 + 0.3, "1.3": Planar3R(0.4, 0.9, 0.3).auxiliary_workspace().annuli[0][1],
        "0.6": 2 * 0.3, "2.3": Planar3R(1, 0.8, 0.5).primary_workspace().annuli[0][1],
    }


@cache
def nb02() -> dict[str, float]:
    H90 = float(ARM.manipulability(np.pi / 2, 0.0))
    iso = isotropy_at   # the ellipse's isotropy sigma2 / sigma1 at (q2, q3) in deg
    best = max_manipulability(*ARM.lengths)
    H_side = float(ARM.manipulability(0.0, np.pi / 2))           # (q2, q3) = (0, 90 deg)
    return {"0.625": H90**2, "0.7906": H90, "0.5625": (1 * (0.5 + 0.25)) ** 2,
            "0.0625": (0.25 * (1 + 0)) ** 2,
            "0.020": iso(ARM, 179, 0), "0.052": iso(ARM, 10, 8), "0.61": iso(ARM, 150, 0),
            "0.43": iso(ARM, *np.degrees(best.configurations[0])),
            "153.5": abs(np.degrees(roundest_configuration()[0])),
            "53.9": abs(np.degrees(roundest_configuration()[1])),
            "0.50": float(ARM.manipulability(*roundest_configuration())),
            "0.21875": H_side**2, "0.4677": H_side, "1.5": ARM.l1 + ARM.l2,
            "2.2361": float(Planar3R(1, 1, 1).manipulability(np.pi / 2, 0.0))}


@cache
def nb03() -> dict[str, float]:
    best = max_manipulability(*ARM.lengths)
    q, H = manipulability_grid(*ARM.lengths, 0.02)
    i, j = np.unravel_index(np.argmax(H), H.shape)
    critical = critical_points(*ARM.lengths)
    passes = [r.saddle.value for r in critical.ridges() if r.is_pass]
    q2s, q3s = np.degrees(best.configurations[0])
    equal = Planar3R(1, 1, 1).max_manipulability()
    e2, e3 = np.degrees(equal.configurations[0])
    surface_step = inspect.signature(plot_manipulability).parameters["surface_step"].default
    nodes = 2 * round(np.pi / surface_step) + 1            # as plot_manipulability draws it
    return {
        "0.795537": best.value, "84.237": q2s, "14.172": q3s, "84.24": q2s, "14.17": q3s,
        "84": q2s, "14": q3s,
        "0.7955": H[i, j], "0.80": H[i, j], "1.5e-5": best.value - H[i, j],
        "0.79": math.floor(100 * H[i, j]) / 100,
        "1.48": q[i], "0.24": q[j], "13.66": np.degrees(q[j]),
        "84.8": np.degrees(1.48), "84.80": np.degrees(1.48), "13.75": np.degrees(0.24),
        "13.8": np.degrees(0.24), "13.7": np.degrees(q[j]),
        "0.380": max(passes), "315": q.size, "99225": q.size**2,
        "2.634633": equal.value, "0.658658": Planar3R(0.5, 0.5, 0.5).max_manipulability().value,
        "44.707": e2, "64.855": e3, "44.71": e2, "64.86": e3,
        "3.5": np.degrees(2 * np.pi / (nodes - 1)),
        "48": inspect.signature(critical_points).parameters["starts"].default,
        "5.9279": Planar3R(1.5, 1.5, 1.5).max_manipulability().value,
        "0.943": -np.linalg.eigvalsh(
            gradient_and_hessian_of_squared(*ARM.lengths, *best.configurations[0])[1]
            / (2 * best.value))[0],
        "2.1e-4": 2 * math.sqrt(1e-8 / -np.linalg.eigvalsh(
            gradient_and_hessian_of_squared(*ARM.lengths, *best.configurations[0])[1]
            / (2 * best.value))[0]),
        "100": 100 * float(ARM.manipulability(*best.configurations[0])
                                            / best.value),
    }


@cache
def nb04() -> dict[str, float]:
    plan = plan_rest_to_rest(ARM, exam.R_A, exam.R_B, np.radians(V_DEG), np.radians(A_DEG))
    prime, second = plan.candidates                    # towards q_B' and q_B''
    choice = answers.choose(plan)
    d1, d3 = np.degrees(abs(second.delta[0])), np.degrees(abs(second.delta[2]))
    d3_prime = np.degrees(abs(prime.delta[2]))
    T2 = second.profiles[1].T
    V3_tie = (A_DEG[2] * T2 - math.sqrt((A_DEG[2] * T2) ** 2 - 4 * A_DEG[2] * d3_prime)) / 2
    V3_other = (A_DEG[2] * T2 + math.sqrt((A_DEG[2] * T2) ** 2 - 4 * A_DEG[2] * d3_prime)) / 2
    T_prime = prime.T
    V1_switch = (A_DEG[0] * T_prime
                 - math.sqrt((A_DEG[0] * T_prime) ** 2 - 4 * A_DEG[0] * d1)) / 2
    t = np.linspace(0, second.T, 1501)
    phi = np.degrees(ARM.fk(second.sample(t)[0])[:, 2])
    coordinated = coordinated_motion(second.q_start, second.q_goal, np.radians(V_DEG),
                                     np.radians(A_DEG))
    line_prime = straight_line_motion(prime.q_start, prime.q_goal, np.radians(V_DEG),
                                      np.radians(A_DEG))
    return {
        "1.75": T_prime, "1.5": choice.T, "1.1903": second.profiles[0].T,
        "0.8645": second.profiles[2].T, "53.13": np.degrees(second.q_goal[0]),
        "36.87": np.degrees(second.q_goal[2]), "0.5951": second.profiles[0].T / 2,
        "0.3542": d1 / A_DEG[0], "0.6145": d3 / V_DEG[2],
        "54": V_DEG[0] ** 2 / A_DEG[0], "15": V_DEG[2] ** 2 / A_DEG[2],
        "90": np.degrees(abs(second.delta[1])),
        "89.3": np.degrees(second.profiles[0].peak_velocity),
        "76.1": V3_tie, "284": V3_other, "146.97": math.sqrt(d3_prime * A_DEG[2]),
        "1.22": min_time_profile(np.radians(d3_prime), np.radians(1e3), np.radians(A_DEG[2])).T,
        "21600": d3_prime * A_DEG[2], "360": A_DEG[2] * T2, "180": A_DEG[2] * T2 / 2,
        "10800": (A_DEG[2] * T2 / 2) ** 2 - d3_prime * A_DEG[2],
        "262.5": A_DEG[0] * T_prime, "7969.5": A_DEG[0] * d1,
        "35.0": V1_switch, "35": V1_switch,
        "0.75": second.profiles[1].T / 2, "0.25": V_DEG[2] / A_DEG[2],
        "29.5": np.abs(phi).max(), "2.25": 1.5**2, "1.25": 1.0**2 + 0.5**2,
        "0.5": ARM.l2 * 1.0,
        # the exam's coordinated motion and the straight line (beyond the exam)
        "44.04": np.degrees(coordinated.profiles[0].peak_velocity),
        "26.54": np.degrees(coordinated.profiles[2].peak_velocity),
        "0.29": coordinated.profiles[0].Ts, "0.11": coordinated.profiles[2].Ts,
        "18": 100 * displacement_fractions(coordinated, [0.3])[0, 2],
        "1.875": line_prime.T, "0.375": line_prime.T - 1.5, "0.125": line_prime.T - T_prime,
        # the further problems
        "1.0607": min_time_profile(np.radians(45), np.radians(120), np.radians(160)).T,
        "84.85": np.degrees(min_time_profile(np.radians(45), np.radians(120),
                                             np.radians(160)).peak_velocity),
        "272.5": 120 / (second.profiles[0].T - 90 / 120),
    }


#: Numbers the text is given, per notebook: the exam's data and the parameters of the cells.
GIVEN = {
    "01_workspaces.ipynb": {
        "0.05": "the sliders' shortest link", "0.3": "lengths of example arms",
        "0.4": "a problem's l1", "0.9": "a problem's l2",
        "0.25": "l3", "0.5": "l2", "1": "l1", "0.75": "l2 + l3", "20": "20 000 samples (code)",
        "000": "20 000 samples (code)", "72": "orientations every 5 deg (code)",
        "180": "deg", "100": "per cent",
    },
    "02_singularities.ipynb": {
        "0.25": "l3", "0.5": "l2", "0.3": "the ellipse scale (code and explorer)",
        "0.6": "another arm's l1", "0.9": "its l2", "90": "the example pose, deg",
        "179": "a pose of the isotropy table, deg", "150": "another, deg",
    },
    "03_manipulability_surface.ipynb": {
        "0.02": "the exam's grid step", "0.25": "l3", "0.5": "l2, a length",
        "1.5": "the end of the range of l3 in the plot's call",
        "0.05": "l3 range (the plot's call)", "0.01": "the probe distance of the code",
        "30": "the exam's level curves", "180": "deg",
        "0.7": "an arm with four peaks", "1.6": "its l2", "0.65": "its l3",
    },
    "04_minimum_time_trajectory.ipynb": {
        "1.75": "p_A", "1.25": "p_B", "0.5": "l2, p_B", "0.25": "l3", "60": "V3", "90": "V1",
        "120": "V2", "150": "A1", "160": "A2", "240": "A3", "180": "deg", "2.12": "Sect. 2.12.1",
        "9.2": "Modern Robotics, section 9.2", "45": "a problem's displacement, deg",
        "0.3": "the instant of the fractions quoted (code: the doctest's)",
    },
}


def truths(name: str) -> dict[str, float]:
    return {"01": nb01, "02": nb02, "03": nb03, "04": nb04}[name[:2]]()


@pytest.mark.parametrize("name", sorted(GIVEN))
def test_every_stated_number_is_the_packages_value(name):
    text_numbers = stated(name)
    for token, truth in truths(name).items():
        token = token.split()[0]
        if token in text_numbers:
            assert matches(token, truth), f"{name}: the text says {token}, the package {truth!r}"


@pytest.mark.parametrize("name", sorted(GIVEN))
def test_every_number_in_the_text_is_accounted_for(name):
    checked = {t.split()[0] for t in truths(name)}
    unaccounted = stated(name) - checked - set(GIVEN[name]) - GENERIC
    assert not unaccounted, f"{name}: numbers typed in the text, checked by nothing: {unaccounted}"


def test_the_claims_hold_against_independent_truth():
    """A few truths above recomputed independently: the exam's numbers and closed forms."""
    t3, t4 = nb03(), nb04()
    assert t3["0.795537"] == pytest.approx(0.795537, abs=5e-7)      # refined, to 6 decimals
    assert (round(t3["84.237"], 3), round(t3["14.172"], 3)) == (84.237, 14.172)
    assert t3["1.48"] == pytest.approx(-math.pi + 231 * 0.02)        # grid index 231
    assert t4["53.13"] == pytest.approx(math.degrees(2 * math.atan(0.5)))
    assert t4["1.1903"] == pytest.approx(2 * math.sqrt(math.atan(4 / 3) / math.radians(150)))
    assert t4["76.1"] == pytest.approx(180 - math.sqrt(10_800))
    assert t4["0.8645"] == pytest.approx(36.8699 / 60 + 0.25, abs=1e-4)
    assert nb02()["0.7906"] == pytest.approx(math.sqrt(10) / 4)
    assert nb01()["0.8"] == 0.8 and answers.secondary_workspace(1, 0.8, 0.5).shape == \
        "disk + annulus"


# -- 03: the grid's accuracy, as the text tells it -------------------------------------------

def test_the_peak_is_elongated_as_the_text_says():
    """Curvatures of H^2 at the maximiser about -1.50 and -0.22: the steep one several times the
    flat one, so a shifted grid's best point can be more than half a step off on an axis."""
    peak = critical_points(*ARM.lengths).maxima[0]
    assert np.round(peak.curvatures, 2).tolist() == [-1.50, -0.22]
    assert peak.curvatures[0] / peak.curvatures[1] > 5
    q, H = manipulability_grid(*ARM.lengths, 0.02)
    i, j = np.unravel_index(np.argmax(H), H.shape)
    best = max_manipulability(*ARM.lengths)
    assert np.all(np.abs(np.array([q[i], q[j]]) - best.configurations[0]) < 0.01)  # the exam: in
    far = grid_maximum(*ARM.lengths, 0.02, (0.0019, 0.0114), maximum=best)
    assert np.abs(far.steps).max() > 0.5 and np.hypot(*far.steps) > 0.9             # shifted: out


# -- the explorers' hidden readouts ----------------------------------------------------------

def test_the_trajectory_explorer_does_not_count_ik_solutions_before_the_answers():
    from planar3r.ui.explorers.trajectory import TrajectoryExplorer
    ex = TrajectoryExplorer(show_answers=False)
    assert "IK solution" not in ex.readout.value
    ex.set(x_B=2.1)                                   # out of reach: said, but not why
    reason = answers.reachability(*ex.arm.lengths, 2.1, 0.5, 0.0).reason
    assert "unreachable goal" in ex.readout.value
    assert reason.split(":")[0] not in ex.readout.value
    ex.set(x_B=1.25)
    ex.answers_button.value = True
    count = answers.reachability(*ex.arm.lengths, 1.25, 0.5, 0.0).count  # "two solutions"
    assert f"IK solutions at the goal</td><td style=\"text-align:right\"><b>{count}" in \
        ex.readout.value


def test_the_surface_explorer_does_not_say_singular_before_the_answers():
    from planar3r.ui.explorers.surface import SurfaceExplorer
    ex = SurfaceExplorer(show_answers=False)
    ex.set(q2=0, q3=180)
    assert "singular" not in ex.readout.value
    ex.answers_button.value = True
    assert "singular" in ex.readout.value


def test_the_room_questions_are_the_answered_ones():
    """Each notebook's room questions (public cell) are asked again, word for word, above their
    answers (the hidden cell)."""
    for path in sorted(NOTEBOOKS.glob("0*.ipynb")):
        cells = {c.get("id"): "".join(c["source"]) for c in json.loads(path.read_text())["cells"]}
        answers_cell = next(v for k, v in cells.items() if k and k.endswith("try-answers"))
        public = next(v for v in cells.values() if "Questions for the room" in v)
        asked = re.findall(r"^- (.+?)(?=\n- |\Z)", public.split("Questions for the room")[1],
                           flags=re.S | re.M)
        assert asked, path.name
        for question in asked:
            question = " ".join(question.split())
            assert question in " ".join(answers_cell.split()), (path.name, question)


def test_the_coordinated_joint_1_profile_of_the_text_is_within_bounds():
    """04's claim that joint 1 may take any duration between T1 and T: its profile stays within
    the bounds (checked at the ends and the middle)."""
    plan = plan_rest_to_rest(ARM, exam.R_A, exam.R_B, np.radians(V_DEG), np.radians(A_DEG))
    p1 = plan.best.profiles[0]
    for tau in np.linspace(p1.T, plan.best.T, 3):
        p = timed_profile(p1.delta, tau, np.radians(90), np.radians(150))
        assert p.peak_velocity <= np.radians(90) * (1 + 1e-9)


# -- sentences true for every arm the sliders allow (issue 27) --------------------------------

def cells(name: str) -> list[dict]:
    return json.loads((NOTEBOOKS / name).read_text())["cells"]


def flat(text: str) -> str:
    return " ".join(text.split())


def says(name: str, *phrases: str) -> None:
    """The notebook's markdown states each phrase (whitespace aside): the claim a test checks."""
    text = flat(markdown(name))
    for phrase in phrases:
        assert flat(phrase) in text, f"{name} no longer says: {phrase!r}"


#: Link lengths on the workspace explorer's sliders (notebook 01): 0.05 to 1 m in steps of 0.05.
SLIDER_01 = np.round(np.arange(0.05, 1.0 + 1e-9, 0.05), 2)


@cache
def secondary_shapes_on_the_sliders() -> dict[tuple[float, float, float], str]:
    import itertools
    return {L: answers.secondary_workspace(*L).shape
            for L in itertools.product(SLIDER_01, repeat=3)}


def every_orientation_reached(lengths, rho: float, n: int = 360) -> bool:
    """Brute force, apart from the workspace code: the inverse kinematics at (rho, 0) for ``n``
    orientations."""
    arm = Planar3R(*lengths)
    return all(len(arm.ik(rho, 0.0, phi)) > 0 for phi in np.linspace(-np.pi, np.pi, n,
                                                                      endpoint=False))


def test_01_equal_first_links_give_a_disk_while_l3_is_short_then_the_base_then_nothing():
    """The issue's counterexamples to "l1 = l2 -> a disk of radius l1 + l2 - l3": (0.3, 0.3, 0.8)
    empty, (0.3, 0.3, 0.6) one point; and every l1 = l2 of the sliders."""
    says("01_workspaces.ipynb", "While $\\ell_3 < \\ell_1 + \\ell_2$ the secondary workspace is "
         "the disk $\\rho \\le \\ell_1 + \\ell_2 - \\ell_3$; at $\\ell_3 = \\ell_1 + \\ell_2$ it "
         "shrinks to the base alone, a single point; beyond, it is empty.")
    shapes = secondary_shapes_on_the_sliders()
    assert shapes[(0.3, 0.3, 0.8)] == "empty" and shapes[(0.3, 0.3, 0.6)] == "point"
    for (a, b, c), shape in shapes.items():
        if a != b:
            continue
        expected = "disk" if c < a + b - 1e-9 else "point" if abs(c - a - b) < 1e-9 else "empty"
        assert shape == expected, ((a, b, c), shape)
        if expected == "disk":
            (lo, hi), = answers.secondary_workspace(a, b, c).region.annuli
            assert lo == 0 and hi == pytest.approx(a + b - c)
    for L, rho in [((0.3, 0.3, 0.5), 0.1), ((0.3, 0.3, 0.6), 0.0)]:   # by brute force
        assert every_orientation_reached(L, rho - 1e-9 if rho else 0.0)
        assert not every_orientation_reached(L, rho + 0.01)
    assert not every_orientation_reached((0.3, 0.3, 0.8), 0.0)


def test_01_the_nine_shapes_are_the_only_ones_and_each_occurs_on_the_sliders():
    """01's list of shapes omitted "point + circle" (1, 0.5, 0.5) and "disk + circle"
    (1, 0.6, 0.6): now nine, and the sliders reach every one."""
    nine = ["annulus", "circle", "disk", "point", "disk + annulus", "disk + circle",
            "point + annulus", "point + circle", "empty"]
    says("01_workspaces.ipynb", "takes **nine** shapes: an annulus, a circle, a disk, a point, a "
         "disk plus an annulus, a disk plus a circle, a point plus an annulus, a point plus a "
         "circle, or nothing at all")
    shapes = secondary_shapes_on_the_sliders()
    assert set(shapes.values()) == set(nine)
    examples = {(1, 0.5, 0.25): "annulus", (1, 0.25, 0.5): "empty", (1, 1, 0.5): "disk",
                (1, 0.8, 0.5): "disk + annulus", (1, 0.3, 0.3): "circle", (0.3, 0.3, 0.6): "point",
                (1, 0.6, 0.6): "disk + circle", (1, 0.6, 0.4): "point + annulus",
                (1, 0.5, 0.5): "point + circle", (0.5, 0.25, 1): "empty"}
    for L, shape in examples.items():
        assert shapes[tuple(float(x) for x in L)] == shape, L
    # the thin pieces by brute force: the circle rho = 1 and the base of (1, 0.5, 0.5)
    assert every_orientation_reached((1, 0.5, 0.5), 1.0) and every_orientation_reached(
        (1, 0.5, 0.5), 0.0)
    assert not every_orientation_reached((1, 0.5, 0.5), 1.01)
    assert not every_orientation_reached((1, 0.5, 0.5), 0.5)


def test_01_room_answers_on_l3_against_the_shorter_link_hold_on_every_slider_arm():
    for (a, b, c) in secondary_shapes_on_the_sliders():
        answer = answers.secondary_workspace(a, b, c)
        annulus, disk = answer.pieces
        if c > min(a, b) + 1e-9:             # "the annulus piece disappears ..."
            assert annulus.empty
            assert disk.empty == (not abs(a - b) - 1e-9 <= c <= a + b + 1e-9), (a, b, c)
        elif abs(c - min(a, b)) < 1e-9:     # "... shrinks to a circle of radius max(l1, l2)"
            assert not annulus.empty and annulus.lo == pytest.approx(max(a, b))
            assert annulus.hi == pytest.approx(max(a, b))


def test_01_the_coverage_picture_is_full_exactly_over_the_pieces():
    from planar3r.core.workspace import orientations_reached
    says("01_workspaces.ipynb", "is 100 % at every sampled distance over the dark pieces and "
         "below 100 % at every one outside them — down to 0 % outside the primary workspace")
    phis = np.radians(np.arange(-180, 180, 5))
    for L in [(1, 0.5, 0.25), (1, 0.25, 0.5), (1, 1, 0.5), (1, 0.8, 0.5)]:
        arm = Planar3R(*L)
        rhos = np.linspace(0, sum(L) + 0.1, 121)              # as plot_orientation_coverage
        share = orientations_reached(*L, rhos, phis) / len(phis)
        inside = arm.secondary_workspace().contains(rhos, 0 * rhos)
        np.testing.assert_array_equal(share == 1, inside)
        outside_primary = ~arm.primary_workspace().contains(rhos, 0 * rhos)
        assert np.all(share[outside_primary] == 0)


def test_01_misconception_and_problem_numbers_are_the_packages():
    # no hole in the primary workspace, a gap in the secondary one
    assert answers.primary_workspace(0.75, 0.5, 0.5).r1 == 0
    assert answers.secondary_workspace(0.75, 0.5, 0.5).region.annuli == ((0.0, 0.25), (0.75, 0.75))
    assert answers.primary_workspace(1, 0.8, 0.5).R1 == pytest.approx(2.3)
    p = answers.primary_workspace(0.4, 0.9, 0.3)
    assert (p.r1, p.R1) == (pytest.approx(0.2), pytest.approx(1.6))
    s = answers.secondary_workspace(0.4, 0.9, 0.3)
    assert s.shape == "annulus" and s.region.annuli[0] == (pytest.approx(0.8), pytest.approx(1.0))
    # problem 4: every secondary workspace lies in the disk rho <= l1 + l2 - l3
    for L, shape in secondary_shapes_on_the_sliders().items():
        region = answers.secondary_workspace(*L).region
        if shape != "empty":
            assert region.annuli[-1][1] <= L[0] + L[1] - L[2] + 1e-9


@cache
def roundest_configuration() -> np.ndarray:
    """Where the exam's arm's ellipse is a circle (J J^T = sigma^2 I), near (153.5, -54) deg:
    Newton's method on the two equations, with a finite-difference Jacobian (rad)."""
    def F(x):
        J = ARM.jacobian([0.0, *x])
        M = J @ J.T
        return np.array([M[0, 0] - M[1, 1], M[0, 1]])

    x = np.radians([153.5, -54.0])
    for _ in range(25):
        h = 1e-7
        D = np.column_stack([(F(x + e) - F(x - e)) / (2 * h) for e in np.eye(2) * h])
        x = x - np.linalg.solve(D, F(x))
    return x


def isotropy_at(arm: Planar3R, q2_deg: float, q3_deg: float) -> float:
    s = np.linalg.svd(arm.jacobian(np.radians([0.0, q2_deg, q3_deg])), compute_uv=False)
    return float(s[1] / s[0])


def test_02_the_ellipse_thins_near_every_singular_pair_not_with_straightness():
    """The issue's counterexample to "the straighter the arm, the thinner the ellipse": nearly
    folded (179 deg, 0) is thinner than nearly straight (10 deg, 8 deg); (150 deg, 0) is rounder
    than (90 deg, 0). What holds for every arm: 0 at the four singular pairs, small near each."""
    says("02_singularities.ipynb", "what thins an ellipse is being near one of the four singular "
         "pairs — folded as much as stretched — not straightness")
    assert "the straighter the arm" not in flat(markdown("02_singularities.ipynb")).lower().replace(
        "*\"the straighter the arm, the thinner its ellipse.\"*", "")
    exam_arm = Planar3R(1, 0.5, 0.25)
    assert round(isotropy_at(exam_arm, 179, 0), 3) == 0.020
    assert round(isotropy_at(exam_arm, 10, 8), 3) == 0.052
    assert round(isotropy_at(exam_arm, 150, 0), 2) == 0.61 > round(isotropy_at(exam_arm, 90, 0), 2)
    rng = np.random.default_rng(271)
    for L in rng.uniform(0.05, 2.0, size=(40, 3)):            # the sliders of 02 and 03
        arm = Planar3R(*L)
        for q2, q3 in np.degrees(arm.singular_configurations()):
            direction = rng.normal(size=2)
            near = np.degrees(1e-6) * direction / np.linalg.norm(direction)
            assert isotropy_at(arm, q2 + near[0], q3 + near[1]) < 1e-3
        q = rng.uniform(-180, 180, size=2)
        far = np.min(np.abs(((q[None, :] - np.degrees(arm.singular_configurations())) + 180)
                            % 360 - 180).max(axis=1))
        assert far < 1 or isotropy_at(arm, *q) > 0


def test_02_the_roundest_ellipse_of_the_exams_arm_is_not_where_H_is_largest():
    arm = Planar3R(1, 0.5, 0.25)
    x = roundest_configuration()
    assert isotropy_at(arm, *np.degrees(x)) == pytest.approx(1.0, abs=1e-12)
    assert np.round(np.degrees(x), 1).tolist() == [153.5, -53.9]
    assert round(float(arm.manipulability(*x)), 2) == 0.50
    best = max_manipulability(1, 0.5, 0.25)
    assert round(isotropy_at(arm, *np.degrees(best.configurations[0])), 2) == 0.43
    says("02_singularities.ipynb", "near $(q_2, q_3) = \\pm(153.5°, -53.9°)$, where $H$ is only "
         "about 0.50 m²", "at the maximiser of $H$ its isotropy is 0.43")


def test_02_the_pose_task_is_singular_exactly_where_s2_vanishes_for_every_arm():
    says("02_singularities.ipynb", "$\\det \\boldsymbol J_r = \\ell_1\\ell_2 s_2$")
    rng = np.random.default_rng(272)
    for L, q in zip(rng.uniform(0.05, 2.0, (100, 3)), rng.uniform(-np.pi, np.pi, (100, 3)),
                    strict=True):
        arm = Planar3R(*L)
        J = np.vstack([arm.jacobian(q), np.ones(3)])          # typed here, not pose_jacobian
        assert np.linalg.det(J) == pytest.approx(L[0] * L[1] * np.sin(q[1]), abs=1e-12)
        assert float(arm.manipulability(0.0, np.pi / 2)) > 0   # s2 = 0, yet H > 0
    H = float(Planar3R(1, 0.5, 0.25).manipulability(0.0, np.pi / 2))
    assert round(H**2, 5) == 0.21875 and round(H, 4) == 0.4677


def test_02_the_toolbox_needs_the_right_rows_for_the_exams_H():
    rtb = pytest.importorskip("roboticstoolbox")
    says("02_singularities.ipynb", "its determinant is 0 for *every* configuration")
    robot = rtb.DHRobot([rtb.RevoluteDH(a=a) for a in (1.0, 0.5, 0.25)])
    rng = np.random.default_rng(273)
    for q in rng.uniform(-np.pi, np.pi, (10, 3)):
        assert robot.manipulability(q, axes="trans") == pytest.approx(0, abs=1e-12)
        assert robot.manipulability(q, axes=[True, True, False, False, False, False]) == \
            pytest.approx(float(ARM.manipulability(q[1], q[2])), abs=1e-12)


def test_03_the_morse_count_holds_for_arms_whose_critical_points_are_non_degenerate():
    """03's "maxima - saddles + minima = 0 on any smooth surface" holds for non-degenerate
    critical points only: cos x on the torus is smooth and has whole circles of critical
    points. The arms of the sliders: non-degenerate, the count 0, at least six saddles (problem
    4), the four zeros minima, maxima in mirror pairs."""
    says("03_manipulability_surface.ipynb", "whose critical points are all **non-degenerate**")
    assert "on any smooth surface wrapped" not in markdown("03_manipulability_surface.ipynb")
    x = np.linspace(-np.pi, np.pi, 401)
    X, _ = np.meshgrid(x, x, indexing="ij")
    critical = np.abs(np.sin(X)) < 1e-12                      # grad(cos x) = (-sin x, 0)
    assert critical.sum() >= 2 * x.size                       # two whole circles of them
    rng = np.random.default_rng(274)
    for L in [*rng.uniform(0.05, 2.0, (8, 3)), (0.7, 1.6, 0.65), (1, 0.5, 0.25)]:
        points = critical_points(*L)
        assert all(np.all(np.abs(p.curvatures) > 1e-9) for p in points.points)
        assert points.euler_characteristic == 0
        assert len(points.saddles) >= 6 and len(points.maxima) % 2 == 0
        zeros = [p for p in points.minima if p.value < 1e-9]
        assert len(zeros) == 4
        top = points.maxima[0].value
        assert [p.value for p in points.maxima[:2]] == pytest.approx([top, top])
        assert all(p.value < top * (1 - 1e-6) for p in points.maxima[2:])
    says("03_manipulability_surface.ipynb", "try $\\ell = (0.7, 1.6, 0.65)$ m")
    assert len(critical_points(0.7, 1.6, 0.65).maxima) == 4


def test_03_problem_answers_are_the_packages():
    assert round(max_manipulability(1.5, 1.5, 1.5).value, 4) == 5.9279
    best = max_manipulability(*ARM.lengths)
    _, K2 = gradient_and_hessian_of_squared(*ARM.lengths, *best.configurations[0])
    kappa1 = np.linalg.eigvalsh(K2 / (2 * best.value))[0]
    assert round(kappa1, 3) == -0.943
    step = 2 * math.sqrt(1e-8 / abs(kappa1))
    assert f"{step:.1e}" == "2.1e-04"
    # the bound holds on grids of that step, shifted anyhow (the cells around the maximiser)
    k = np.arange(-4, 5)
    for offset in np.random.default_rng(275).uniform(0, step, (50, 2)):
        q2 = best.configurations[0][0] + offset[0] + k[:, None] * step
        q3 = best.configurations[0][1] + offset[1] + k[None, :] * step
        assert best.value - ARM.manipulability(q2, q3).max() <= 1e-8 * (1 + 1e-3)


def test_04_the_coordinated_joints_1_and_3_are_slowed_and_the_animation_claims_no_github():
    from planar3r.core.trajectory import SLOWED
    plan = plan_rest_to_rest(ARM, exam.R_A, exam.R_B, np.radians(V_DEG), np.radians(A_DEG))
    m = coordinated_motion(plan.best.q_start, plan.best.q_goal, np.radians(V_DEG),
                           np.radians(A_DEG))
    assert m.cases == (SLOWED, "b", SLOWED)
    peaks = np.degrees([p.peak_velocity for p in m.profiles])
    assert np.round(peaks, 2).tolist() == [44.04, 120.0, 26.54]
    assert np.round([p.Ts for p in m.profiles], 2).tolist() == [0.29, 0.75, 0.11]
    says("04_minimum_time_trajectory.ipynb", "in **none of the exam's cases**",
         "GitHub's preview runs no JavaScript, so there the player stands still")
    text = markdown("04_minimum_time_trajectory.ipynb")
    assert "also plays on GitHub" not in text
    player = next(c for c in cells("04_minimum_time_trajectory.ipynb")
                  if "animation(arm, best)" in "".join(c["source"]))
    page = "".join(player["outputs"][0]["data"]["text/html"])
    assert "font-awesome" not in page and "https://" not in page
    assert re.search(r'<img alt="the arm moving from [^"]+" src="data:image/png', page)


def test_04_the_straight_line_takes_what_the_text_says_and_keeps_its_path():
    V, A = np.radians(V_DEG), np.radians(A_DEG)
    plan = plan_rest_to_rest(ARM, exam.R_A, exam.R_B, V, A)
    q_a, (q_b1, q_b2) = plan.best.q_start, plan.q_goal_solutions
    assert straight_line_motion(q_a, q_b2, V, A).T == pytest.approx(1.5)
    assert straight_line_motion(q_a, q_b1, V, A).T == pytest.approx(1.875)
    fractions = displacement_fractions(coordinated_motion(q_a, q_b2, V, A), [0.3])[0]
    assert np.round(100 * fractions).tolist() == [13, 8, 18]
    says("04_minimum_time_trajectory.ipynb", "joints 1, 2 and 3 have done 13, 8 and 18 % of "
         "their turns", "whatever the bounds, and the same if the whole motion is slowed down",
         "the coordinated path changes when the motion is slowed down, or when one joint's "
         "acceleration bound changes")
    # over the sliders' bounds (10 to 360 deg/s and deg/s^2): the line's path is the segment,
    # slowed or not, while the coordinated path moves with a bound
    rng = np.random.default_rng(276)
    t = np.linspace(0, 1, 101)
    moved = 0
    for Vd, Ad in zip(rng.uniform(10, 360, (20, 3)), rng.uniform(10, 360, (20, 3)),
                      strict=True):
        Vr, Ar = np.radians(Vd), np.radians(Ad)
        fastest_line = straight_line_motion(q_a, q_b2, Vr, Ar)
        for line in (fastest_line, straight_line_motion(q_a, q_b2, Vr, Ar, T=1.5 * fastest_line.T)):
            f = displacement_fractions(line, t * line.T)
            np.testing.assert_allclose(f, f[:, :1].repeat(3, 1), atol=1e-9)
        before = coordinated_motion(q_a, q_b2, Vr, Ar)
        slack = [i for i in range(3) if before.profiles[i].case == "slowed"]
        if not slack:
            continue
        stronger = Ar.copy()
        stronger[slack[0]] *= 1.5
        for after in (coordinated_motion(q_a, q_b2, Vr, stronger),
                      coordinated_motion(q_a, q_b2, Vr, Ar, T=1.5 * before.T)):
            path_before = displacement_fractions(before, t * before.T)
            path_after = displacement_fractions(after, t * after.T)
            assert not np.allclose(path_before, path_after, atol=1e-6)
            moved += 1
    assert moved > 10


def test_04_problem_answers_are_the_packages():
    p = min_time_profile(math.radians(45), math.radians(120), math.radians(160))
    assert p.case == "c" and round(p.T, 4) == 1.0607
    assert round(math.degrees(p.peak_velocity), 2) == 84.85
    plan = plan_rest_to_rest(ARM, exam.R_A, exam.R_B, np.radians(V_DEG), np.radians(A_DEG))
    T1 = plan.best.profiles[0].T
    A2_switch = 120 / (T1 - 90 / 120)                                 # 0.75 + 120/A2 = T1
    assert round(A2_switch, 1) == 272.5
    for a2, expected in ((A2_switch * 0.99, "joint 2"), (A2_switch * 1.01, "joint 1")):
        m = plan_rest_to_rest(ARM, exam.R_A, exam.R_B, np.radians(V_DEG),
                              np.radians([150, a2, 240])).candidates[1]
        slowest = int(np.argmax(m.joint_times)) + 1
        assert f"joint {slowest}" == expected
    for v2 in (120, 200, 360):                # a faster joint 2 does not help towards q_B''
        m = plan_rest_to_rest(ARM, exam.R_A, exam.R_B, np.radians([90, v2, 60]),
                              np.radians(A_DEG)).candidates[1]
        assert m.T == pytest.approx(1.5)
    line = straight_line_motion(plan.best.q_start, plan.q_goal_solutions[0], np.radians(V_DEG),
                                np.radians([150, 240, 240]))
    assert line.T == pytest.approx(1.75)


# -- Predicts: nothing visible before an answer gives it --------------------------------------

DETAILS = re.compile(r"<details>.*?</details>", flags=re.S)

#: For each notebook, each Predict in order: the phrases that give its answer away (regular
#: expressions). Each must be in the collapsed answer, and none in what a reader sees before it.
PREDICT_KEYS = {
    "01_workspaces.ipynb": [
        [r"1\.75", r"the longest"],
        [r"link 3 is the longest", r"the same hole", r"order of the links does not matter"],
        [r"\[0\.75, 1\.25\]", r"1\.5 - 0\.25 = 1\.25"],
        [r"\\rho \\le 1\.5", r"too small to go round its hole", r"wider than the sub-arm's ring"],
    ],
    "02_singularities.ipynb": [
        [r"turned, not resized", r"rigidly"],
        [r"is perpendicular to it", r"never along it"],
        [r"folded back", r"for any positive lengths"],
        [r"0\.020", r"not straightness"],
        [r"whatever \$q_3\$", r"\\det \\boldsymbol J_r = \\ell_1\\ell_2 s_2"],
    ],
    "03_manipulability_surface.ipynb": [
        [r"twin", r"peaks of equal height"],
        [r"\*\*saddle\*\*", r"at least two"],
        [r"elongated", r"Not always"],
        [r"multiplied by \$2\^2 = 4\$", r"angles stay the same"],
    ],
    "04_minimum_time_trajectory.ipynb": [
        [r"^Two:", r"elbow on one side or the other"],
        [r"only by 36\.87°", r"which turns by 90° either way"],
        [r"Infinitely many", r"time to spare"],
        [r"1\.875", r"the minimum time itself"],
    ],
}


def shown_text(cell: dict) -> str:
    """What a reader sees of a cell: a markdown cell without its collapsed answers; a code
    cell's source, its printed text and its pictures' text alternatives."""
    source = "".join(cell["source"])
    if cell["cell_type"] == "markdown":
        return DETAILS.sub(" ", source)
    parts = [source]
    for output in cell.get("outputs", []):
        parts.append("".join(output.get("text", "")))
        data = output.get("data", {})
        parts.append("".join(data.get("text/plain", "")))
        parts += re.findall(r'alt="([^"]*)"', "".join(data.get("text/html", "")))
    return "\n".join(parts)


@pytest.mark.parametrize("name", sorted(PREDICT_KEYS))
def test_nothing_shown_before_a_predicts_answer_gives_it(name):
    """For each Predict: its cell ends with its collapsed answer (nothing under it in the same
    cell), and no key phrase of the answer is in the cells above (headings, learning goals,
    code, outputs, figures' text alternatives) or in the Predict's own visible text."""
    nb_cells = cells(name)
    predicts = [k for k, c in enumerate(nb_cells)
                if c["cell_type"] == "markdown" and "**Predict.**" in "".join(c["source"])]
    keys = PREDICT_KEYS[name]
    assert len(predicts) == len(keys), f"{name}: {len(predicts)} Predicts, keys for {len(keys)}"
    for k, phrases in zip(predicts, keys, strict=True):
        source = "".join(nb_cells[k]["source"])
        prompt = source[source.index("**Predict.**"):]
        assert prompt.rstrip().endswith("</details>"), (name, k, "text after the answer")
        answer = " ".join(DETAILS.findall(prompt)[-1].split())
        before = " ".join(shown_text(c) for c in nb_cells[:k]) + " " + shown_text(nb_cells[k])
        before = " ".join(before.split())
        answer_body = answer.split("</summary>", 1)[1]
        for phrase in phrases:
            found = re.search(phrase, answer_body.strip(), flags=re.M | re.I)
            assert found, (name, k, f"the key {phrase!r} is not in the answer")
            assert not re.search(phrase.lstrip("^"), before, flags=re.I), \
                (name, k, f"{phrase!r} is shown before the answer")


# -- the static figures' text alternatives, as committed ---------------------------------------

@pytest.mark.parametrize("name", sorted(GIVEN))
def test_the_committed_figures_text_alternatives_are_plain_words(name):
    alts = [alt for c in cells(name) if c["cell_type"] == "code"
            for o in c.get("outputs", [])
            for alt in re.findall(r'<img[^>]* alt="([^"]*)"', "".join(
                o.get("data", {}).get("text/html", "")))]
    assert alts, name
    for alt in alts:
        text = alt.replace("&#x27;", "'").replace("&quot;", '"')
        assert not re.search(r"[$\\^{}]", text), (name, text)
        assert re.search(r"\d", text), (name, "no number in", text)
