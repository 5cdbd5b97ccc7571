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
    grid_maximum,
    manipulability_grid,
    max_manipulability,
)
from planar3r.core.trajectory import min_time_profile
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
    }


@cache
def nb02() -> dict[str, float]:
    H90 = float(ARM.manipulability(np.pi / 2, 0.0))
    return {"0.625": H90**2, "0.7906": H90, "0.5625": (1 * (0.5 + 0.25)) ** 2,
            "0.0625": (0.25 * (1 + 0)) ** 2}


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
    }


#: Numbers the text is given, per notebook: the exam's data and the parameters of the cells.
GIVEN = {
    "01_workspaces.ipynb": {
        "0.25": "l3", "0.5": "l2", "1": "l1", "0.75": "l2 + l3", "20": "20 000 samples (code)",
        "000": "20 000 samples (code)", "72": "orientations every 5 deg (code)",
        "180": "deg", "100": "per cent",
    },
    "02_singularities.ipynb": {
        "0.25": "l3", "0.5": "l2", "0.3": "the ellipse scale (code and explorer)",
        "0.6": "another arm's l1", "0.9": "its l2", "90": "the example pose, deg",
    },
    "03_manipulability_surface.ipynb": {
        "0.02": "the exam's grid step", "0.25": "l3", "0.5": "l2, a length",
        "1.5": "the end of the range of l3 in the plot's call",
        "0.05": "l3 range (the plot's call)", "0.01": "the probe distance of the code",
        "30": "the exam's level curves", "180": "deg",
    },
    "04_minimum_time_trajectory.ipynb": {
        "1.75": "p_A", "1.25": "p_B", "0.5": "l2, p_B", "0.25": "l3", "60": "V3", "90": "V1",
        "120": "V2", "150": "A1", "160": "A2", "240": "A3", "180": "deg", "2.12": "Sect. 2.12.1",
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
    assert "2 IK solution(s)" in ex.readout.value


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
