"""Every explorer holds the answers back until asked, and takes only values its sliders can hold.

Answers off: neither the readout nor the figure shows anything that answers an exam question --
checked against the exam's own printed numbers and against what planar3r computes for other
lengths -- and moving a slider keeps them off. Answers on: the same numbers appear, and the
figure's pixels change. The step-by-step solutions show the worked steps for the current
parameters. Out-of-range initial values widen a slider or are refused, naming the argument.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from planar3r import Planar3R, exam, plan_rest_to_rest
from planar3r.exam import answers
from planar3r.ui.collection import NOTEBOOKS
from planar3r.ui.explorers.singularities import SingularityExplorer
from planar3r.ui.explorers.surface import SurfaceExplorer
from planar3r.ui.explorers.trajectory import TrajectoryExplorer
from planar3r.ui.explorers.workspaces import WorkspaceExplorer
from planar3r.ui.reveal import HIDE_ANSWERS, SHOW_ANSWERS


def numbers(text: str) -> list[float]:
    """Every number printed in an HTML text (tags removed)."""
    plain = re.sub(r"<[^>]+>", " ", text)
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?", plain)]


def printed(value: float, text: str, decimals: int) -> bool:
    """Whether ``value`` is printed in ``text`` to ``decimals`` decimals (any rounding shown)."""
    return any(abs(x - value) < 0.51 * 10.0**-decimals for x in numbers(text))


def pixels(explorer) -> np.ndarray:
    return np.asarray(explorer.fig.canvas.get_renderer().buffer_rgba()).copy()


# -- what each explorer must hide: the exam's answers, and planar3r's for other data ----------

def workspace_answers(l1, l2, l3) -> list[tuple[float, int]]:
    sec = Planar3R(l1, l2, l3).secondary_workspace()
    prim = Planar3R(l1, l2, l3).primary_workspace()
    return [(r, 3) for piece in prim.annuli + sec.annuli for r in piece if r > 0]


def surface_answers(l1, l2, l3) -> list[tuple[float, int]]:
    best = Planar3R(l1, l2, l3).max_manipulability()
    q2, q3 = np.degrees(best.configurations[0])
    return [(best.value, 4), (q2, 2), (q3, 2)]


def trajectory_answers(V, A) -> list[tuple[float, int]]:
    plan = plan_rest_to_rest(exam.ARM, exam.R_A, exam.R_B, np.radians(V), np.radians(A))
    return [(m.T, 4) for m in plan.candidates] + [(t, 4) for m in plan.candidates
                                                  for t in m.joint_times if t > 0]


def test_the_workspace_explorer_hides_radii_and_shapes_until_asked():
    ex = WorkspaceExplorer(show_answers=False)
    assert ex.answers_button.description == SHOW_ANSWERS
    hidden = pixels(ex)
    text = ex.readout.value
    assert "Question" in text
    for value, decimals in [(0.75, 3), (1.25, 3), (1.75, 3)]:  # the exam's radii (r1 = l3)
        assert not printed(value, text, decimals), value
    assert not any(word in text for word in ("annulus", "disk", "empty", "hole"))
    assert not ex.secondary_patch.get_visible() and not ex.primary_patch.get_visible()
    ex.set(l1=1.0, l2=0.8, l3=0.5)  # a slider moved: still hidden
    assert ex.answers_button.value is False
    for value, decimals in workspace_answers(1.0, 0.8, 0.5):
        assert not printed(value, ex.readout.value, decimals), value
    ex.answers_button.value = True
    assert ex.answers_button.description == HIDE_ANSWERS
    for value, decimals in workspace_answers(1.0, 0.8, 0.5):
        assert printed(value, ex.readout.value, decimals), value
    assert "disk + annulus" in ex.readout.value
    ex.set(l1=1.0, l2=0.5, l3=0.25)
    assert not np.array_equal(pixels(ex), hidden)  # the figure shows the workspaces now


def test_the_singularity_explorer_gives_no_verdict_and_no_h_star_until_asked():
    ex = SingularityExplorer(q_deg=(30, 0, 0), show_answers=False)  # a singular pose
    text = ex.readout.value
    assert "singular:" not in text and "regular:" not in text  # the verdict
    H_star = exam.ARM.max_manipulability().value
    assert not printed(H_star, text, 4) and "H*" not in text
    assert not ex.image.get_visible() and not ex.singular.get_visible()
    ex.set(q2=90)
    assert "regular:" not in ex.readout.value
    hidden = pixels(ex)
    ex.answers_button.value = True
    assert "regular:" in ex.readout.value and printed(H_star, ex.readout.value, 4)
    assert not np.array_equal(pixels(ex), hidden)
    ex.set(q2=0)
    assert "singular:" in ex.readout.value and "stretched" in ex.readout.value


@pytest.mark.parametrize("lengths", [exam.LENGTHS, (1.0, 1.0, 0.5)])
def test_the_surface_explorer_hides_h_star_and_the_maximisers(lengths):
    ex = SurfaceExplorer(lengths=lengths, show_answers=False)
    for value, decimals in surface_answers(*lengths):
        assert not printed(value, ex.readout.value, decimals), value
    assert "0.7955" not in ex.readout.value
    assert not any(line.get_visible() for line in ex.map_optima + ex.surface_optima)
    assert not ex.optimal_arm.get_visible()
    assert "H*" not in ex.surface_title.get_text()
    hidden = pixels(ex)
    ex.answers_button.value = True
    for value, decimals in surface_answers(*lengths):
        assert printed(value, ex.readout.value, decimals), value
    assert not np.array_equal(pixels(ex), hidden)


def test_the_trajectory_explorer_hides_times_cases_and_the_fastest_mark():
    ex = TrajectoryExplorer(show_answers=False)
    text = ex.readout.value
    for value, decimals in trajectory_answers(exam.V_DEG_S, exam.A_DEG_S2):
        assert not printed(value, text, decimals), value
    assert "★" not in text and "case" not in text and "1.5 s" not in text
    assert all(not line.get_visible() for line in ex.profile_lines.flat)
    assert all(t.get_text().startswith("joint") and "case" not in t.get_text()
               for t in ex.titles)
    ex.set(V1=30)
    for value, decimals in trajectory_answers((30, 120, 60), exam.A_DEG_S2):
        assert not printed(value, ex.readout.value, decimals), value
    hidden = pixels(ex)
    ex.answers_button.value = True
    assert "★" in ex.readout.value and "T = min{T', T''} = 1.75 s" in ex.readout.value
    assert not np.array_equal(pixels(ex), hidden)


@pytest.mark.parametrize("entry", NOTEBOOKS, ids=lambda e: e.number)
def test_every_question_has_a_worked_solution_for_the_current_parameters(entry):
    ex = entry.explorer_class()(show_answers=False)
    assert ex.questions and all(q.startswith(("Question", "Bonus")) for q in ex.questions)
    for k, (button, panel) in enumerate(ex._solutions):
        assert button.description == f"{ex.questions[k]} — show the solution"
        assert panel.value == ""
        button.value = True
        assert button.description == f"{ex.questions[k]} — hide the solution"
        assert "<ol>" in panel.value and 'src="data:image/png;base64,' in panel.value
        button.value = False
        assert panel.value == ""


def test_a_changed_arm_gets_its_own_solution():
    ex = WorkspaceExplorer(show_answers=False)
    button, panel = ex._solutions[1]
    button.value = True
    assert "[0.75, 1.25] m" in panel.value
    ex.set(l1=1.0, l2=1.0, l3=0.5)
    disk = answers.secondary_workspace(1.0, 1.0, 0.5)
    assert disk.pieces[1].reason.split(":")[0] in panel.value.replace("&lt;", "<")
    assert "merge into one disk" in panel.value


def test_the_solutions_of_the_trajectory_follow_the_bounds():
    ex = TrajectoryExplorer(show_answers=False)
    button, panel = ex._solutions[0]
    button.value = True
    assert "T = min{T', T''} = 1.5 s" in panel.value
    ex.set(V1=30)
    assert "T = min{T', T''} = 1.75 s" in panel.value


# -- out-of-range and invalid initial values --------------------------------------------------

def test_initial_values_outside_a_slider_widen_it():
    ex = SurfaceExplorer(lengths=(3, 3, 3))
    assert [ex.controls[f"l{i}"].value for i in (1, 2, 3)] == [3, 3, 3]
    assert ex.best.value == pytest.approx(Planar3R(3, 3, 3).max_manipulability().value)
    ex = TrajectoryExplorer(V_deg_s=(720, 120, 60))
    assert ex.controls["V1"].value == 720 and ex.controls["V1"].max >= 720
    ex = WorkspaceExplorer(lengths=(0.01, 0.5, 0.25))
    assert ex.controls["l1"].value == 0.01


def test_initial_angles_wrap():
    assert SingularityExplorer(q_deg=(400, 0, 0)).controls["q1"].value == 40
    assert SingularityExplorer(q_deg=(-190, 540, 180)).values()["q2"] == 180
    assert SurfaceExplorer(q_deg=(370, -370)).values()["q2"] == 10


@pytest.mark.parametrize("make, name", [
    (lambda: TrajectoryExplorer(V_deg_s=(0, 120, 60)), "V1"),
    (lambda: TrajectoryExplorer(V_deg_s=(90, -1, 60)), "V2"),
    (lambda: TrajectoryExplorer(A_deg_s2=(150, 160, float("nan"))), "A3"),
    (lambda: TrajectoryExplorer(V_deg_s=(90, 120)), "V_deg_s"),
    (lambda: TrajectoryExplorer(goal=(1, 2)), "goal"),
    (lambda: TrajectoryExplorer(show=7), "show"),
    (lambda: WorkspaceExplorer(step=0), "step"),
    (lambda: WorkspaceExplorer(lengths=(1, 0, 0.25)), "l2"),
    (lambda: SingularityExplorer(q_deg=(0, float("inf"), 0)), "q2"),
    (lambda: SurfaceExplorer(q_deg=(1, 2, 3)), "q_deg"),
])
def test_invalid_initial_values_are_refused_naming_the_argument(make, name):
    with pytest.raises(ValueError, match=rf"^{name} must"):
        make()


def test_setting_a_value_outside_a_slider_is_refused_not_clamped():
    ex = WorkspaceExplorer()
    with pytest.raises(ValueError, match=r"^l3 must be within its slider's range"):
        ex.set(l3=5.0)
    assert ex.controls["l3"].value == 0.25
