"""Every explorer at the edges (issue 30, point 4), with the issue's reproducers: every keyword
takes a valid value -- an arm of 1e155 m or 1e-300 m draws, computed at size 1 and scaled, as
the package does --, an invalid one is a ``ValueError`` naming the keyword and its range, a
value too large to draw is refused before any memory is taken, and nothing the project does (or
ipympl, as the project uses it) warns, with every warning an error.

Truth: the closed forms (the workspaces' radii scale with the lengths; ``H / H*`` and the
maximisers do not depend on the arm's size; eq. (1) evaluated here, its maximum by brute force).
"""

from __future__ import annotations

import html
import math
import re
import tracemalloc
import warnings

import numpy as np
import pytest
from support.arms import exam_H

from planar3r.core import formats
from planar3r.ui.explorers.singularities import SingularityExplorer
from planar3r.ui.explorers.surface import SurfaceExplorer
from planar3r.ui.explorers.trajectory import TrajectoryExplorer
from planar3r.ui.explorers.workspaces import WorkspaceExplorer

HUGE = (1e155, 5e154, 2.5e154)  # the exam's arm times 1e155
TINY = (1e-300, 1e-300, 1e-300)


def plain(explorer) -> str:
    return html.unescape(re.sub(r"<[^>]+>", " ", explorer.readout.value))


def exercised(explorer, solutions: bool = True) -> None:
    """What a lecture does to an explorer: reveal each question, move a slider, save the
    picture, open each solution (with ``solutions``)."""
    for button in explorer.reveal_buttons:
        button.value = True
    name = next(iter(explorer.controls))
    control = explorer.controls[name]
    explorer.set(**{name: control.min if control.value != control.min else control.max})
    assert explorer.png().startswith(b"\x89PNG")
    for k in range(len(explorer.questions) if solutions else 0):
        assert "<ol>" in explorer.solution_html(k)


def brute_force_H_star(l1, l2, l3) -> float:
    q = np.radians(np.arange(-180, 180, 0.25))
    return float(exam_H(l1, l2, l3, q[:, None], q[None, :]).max())


# -- a valid value works, warning-free --------------------------------------------------------
@pytest.mark.parametrize("make", [
    lambda: WorkspaceExplorer(lengths=(1.0, 0.8, 0.5), max_length=2.0, step=0.1, width=6.0,
                              height=4.0, dpi=90, show_answers=False),
    lambda: SingularityExplorer(q_deg=(10, 45, -30), lengths=(1, 1, 1), ellipse_scale=0.5,
                                show_answers=True),
    lambda: SurfaceExplorer(q_deg=(30, 30), lengths=(1, 1, 0.5), surface_points=21, step=0.05,
                            levels=10, show_answers=False),
    lambda: TrajectoryExplorer(V_deg_s=(80, 100, 70), A_deg_s2=(100, 120, 140),
                               goal=(1.2, 0.4, 10), start=(1.75, 0, 0), lengths=(1, 0.5, 0.25),
                               show=1, samples=50, width=9.0, height=4.0, dpi=100,
                               show_answers=False),
], ids=["01", "02", "03", "04"])
def test_every_keyword_takes_a_valid_value_and_nothing_warns(make):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # ipympl's toolbar included (traitlets warned once)
        explorer = make()
        exercised(explorer, solutions=False)


def test_the_workspaces_of_a_1e155_m_and_a_1e300_m_arm_are_drawn_and_printed():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        explorer = WorkspaceExplorer(lengths=HUGE, show_answers=True)
        exercised(explorer)
        explorer.set(l1=HUGE[0], l2=HUGE[1], l3=HUGE[2])
        # the exam's radii, 1e155 times: r1 = l1 - l2 - l3, R1 = l1 + l2 + l3
        r1, R1 = HUGE[0] - HUGE[1] - HUGE[2], sum(HUGE)
        assert formats.interval(r1, R1) in plain(explorer)
        assert explorer.primary.region.area == math.inf  # beyond floats: ∞ m², not an error
        assert "∞ m²" in plain(explorer)
        explorer = WorkspaceExplorer(lengths=(1e300, 1, 1), show_answers=True)
        assert explorer.primary.R1 == pytest.approx(1e300)
        exercised(explorer, solutions=False)


@pytest.mark.parametrize("lengths", [HUGE, (1e-300, 1, 1), TINY],
                         ids=["1e155", "1e-300:1", "1e-300"])
def test_the_surface_of_an_arm_of_any_size_is_drawn_at_size_1_and_scaled(lengths):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        explorer = SurfaceExplorer(lengths=lengths, show_answers=True)
        exercised(explorer, solutions=lengths is HUGE)  # (the solutions' pictures: at size 1)
    explorer.set(l1=lengths[0], l2=lengths[1], l3=lengths[2], q2=60, q3=45)
    size = 2.0 ** math.floor(math.log2(sum(lengths)))  # any power of two: H/H* is the same
    unit = [length / size for length in lengths]
    truth = exam_H(*unit, math.radians(60), math.radians(45)) / brute_force_H_star(*unit)
    assert explorer.verdict.fraction == pytest.approx(truth, rel=2e-4)
    assert formats.percentage(explorer.verdict.fraction) in plain(explorer)
    # the surface's axis holds H at size 1, labelled in units of the scale squared
    top = explorer.ax_surface.get_zlim()[1]
    assert 0 < top < 10 and np.isfinite(explorer.surface.get_array()).all()


@pytest.mark.parametrize("lengths", [TINY, HUGE], ids=["1e-300", "1e155"])
def test_the_singularities_of_an_arm_of_any_size_are_drawn_with_the_map_of_size_1(lengths):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        explorer = SingularityExplorer(lengths=lengths, q_deg=(30, 90, 0), show_answers=True)
        exercised(explorer)
    explorer.set(l1=lengths[0], l2=lengths[1], l3=lengths[2], q2=90, q3=0)
    size = 2.0 ** math.floor(math.log2(sum(lengths)))
    unit = [length / size for length in lengths]
    truth = exam_H(*unit, math.pi / 2, 0.0) / brute_force_H_star(*unit)
    assert explorer.verdict.fraction == pytest.approx(truth, rel=2e-4)
    assert "regular:" in plain(explorer)
    shown = explorer.image.get_array()
    assert np.nanmax(shown) == pytest.approx(1.0, abs=1e-3)  # H / H* on the map, whatever size


# -- an invalid value is refused, naming the keyword -----------------------------------------
@pytest.mark.parametrize("make, keyword", [
    (lambda: TrajectoryExplorer(width=0), "width"),
    (lambda: TrajectoryExplorer(height=float("nan")), "height"),
    (lambda: TrajectoryExplorer(dpi=-1), "dpi"),
    (lambda: TrajectoryExplorer(samples=-1), "samples"),
    (lambda: TrajectoryExplorer(samples=2.5), "samples"),
    (lambda: SurfaceExplorer(surface_points=-5), "surface_points"),
    (lambda: SurfaceExplorer(levels=0), "levels"),
    (lambda: SurfaceExplorer(step=0), "step"),
    (lambda: SurfaceExplorer(step=4.0), "step"),
    (lambda: SingularityExplorer(ellipse_scale=float("nan")), "ellipse_scale"),
    (lambda: SingularityExplorer(ellipse_scale=-1), "ellipse_scale"),
    (lambda: WorkspaceExplorer(max_length=float("inf")), "max_length"),
    (lambda: WorkspaceExplorer(step="fine"), "step"),
    (lambda: WorkspaceExplorer(width=-3), "width"),
])
def test_an_invalid_value_is_a_value_error_naming_the_keyword_and_its_range(make, keyword):
    with pytest.raises(ValueError, match=rf"^{keyword}\b") as raised:
        make()
    assert re.search(r"positive|from \d|in \[|at most", str(raised.value)), raised.value


# -- a value too large to draw is refused before any memory is taken ---------------------------
@pytest.mark.parametrize("make, keyword", [
    (lambda: TrajectoryExplorer(samples=10**9), "samples"),
    (lambda: SurfaceExplorer(surface_points=10**6), "surface_points"),
    (lambda: SurfaceExplorer(levels=10**9), "levels"),
    (lambda: TrajectoryExplorer(dpi=1e5), "dpi"),
    (lambda: WorkspaceExplorer(dpi=1e5), "dpi"),
    (lambda: WorkspaceExplorer(width=1e4, height=1e4), "width"),
    (lambda: SurfaceExplorer(step=1e-4), "step"),
])
def test_a_value_too_large_to_draw_is_refused_before_any_memory_is_taken(make, keyword):
    tracemalloc.start()
    try:
        with pytest.raises(ValueError, match=rf"^{keyword}\b"):
            make()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 20e6, f"{peak / 1e6:.0f} MB taken before {keyword} was refused"
