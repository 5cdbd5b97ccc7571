"""The static figures' text alternatives (:func:`planar3r.ui.a11y.figure_alt`, the ``alt`` of
every picture a notebook shows) and the notebooks' tables (:func:`planar3r.ui.cells.table`).

A text alternative is read, not rendered: no TeX (``$\\ell$``, ``$V^2/A$``, ``towards $q_B''$``),
and more than a title -- what each panel shows, with the numbers of the objects drawn (recomputed
here from the exam's formulas, not read back from the plotting code).
"""

from __future__ import annotations

import math
import re

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import planar3r  # noqa: E402
from planar3r import exam, plotting  # noqa: E402
from planar3r.core import formats  # noqa: E402
from planar3r.core.trajectory import coordinated_motion, straight_line_motion  # noqa: E402
from planar3r.ui.a11y import figure_alt, plain  # noqa: E402
from planar3r.ui.cells import cell, table  # noqa: E402

ARM = planar3r.Planar3R(1.0, 0.5, 0.25)
TEX = re.compile(r"[$\\^{}]|_(?=\w)")


@pytest.mark.parametrize(("tex", "words"), [
    (r"$\ell$ = (1, 0.5, 0.25) m", "ℓ = (1, 0.5, 0.25) m"),
    (r"$V^2/A$ = 54°", "V²/A = 54°"),
    (r"towards $q_B''$", "towards qB''"),
    (r"$\ddot q_1$ [deg/s$^2$]", "d²q1/dt² [deg/s²]"),
    (r"$\dot{q}_{2}$", "dq2/dt"),
    (r"$\sqrt{\det JJ^T}$", "√(det JJᵀ)"),
    (r"$(q_2^*, q_3^*)$", "(q2*, q3*)"),
    (r"$z_0, \dots, z_3$", "z0, …, z3"),
    (r"$\phi_A$ and $\Delta$", "φA and Δ"),
    (r"$1.5\cdot10^{-5}$ m$^2$", "1.5·10⁻⁵ m²"),
    ("case a: Δ = 90°\nT = 1.6 s", "case a: Δ = 90°; T = 1.6 s"),
])
def test_plain_reads_the_figures_tex_as_words(tex, words):
    assert plain(tex) == words


def _figures():
    plan = planar3r.plan_rest_to_rest(ARM, exam.R_A, exam.R_B, exam.V, exam.A)
    best = plan.best
    fig = plotting.figure(5.8, 6.4)
    plotting.plot_primary_workspace(ARM, fig.subplots())
    yield "primary", fig, ["0.25", "1.75", "x0 from", "m"]
    fig = plotting.figure(6.4, 7.4)
    plotting.plot_secondary_workspace(ARM, fig.subplots(), wrist_circles=True)
    yield "secondary", fig, ["[0.75, 1.25] m"]
    q = np.radians([120.0, 90.0, 0.0])
    s = np.linalg.svd(ARM.jacobian(q), compute_uv=False)
    yield "ellipses", plotting.plot_ellipses(ARM, [(120, 90, 0)]), [
        formats.speed(s[0], unit=False), formats.manipulability(s[0] * s[1])]
    yield "singular", plotting.plot_singular_configurations(ARM), ["(0°, ±180°)", "H = 0 m²"]
    H_star = math.sqrt(max(ARM.manipulability(*np.radians([84.237, 14.172])), 0) ** 2)
    yield "surface", plotting.plot_manipulability(ARM), [
        f"H* = {formats.manipulability(H_star)}", "colour scale: H from 0 to", "q2 from -180"]
    yield "cases", plotting.plot_profile_cases([90, 54, 30, 0], V=math.radians(90),
                                                A=math.radians(150)), ["V²/A = 54°", "case c"]
    yield "profiles", plotting.plot_profiles(best, exam.V, exam.A), [
        "T1 = 1.1903 s", "d²q1/dt²", "deg/s²"]
    coordinated = coordinated_motion(best.q_start, best.q_goal, exam.V, exam.A)
    line = straight_line_motion(best.q_start, best.q_goal, exam.V, exam.A)
    yield "compared", plotting.plot_profiles_compared(
        [best, coordinated, line], ["fastest", "coordinated", "straight"], exam.V, exam.A), [
        "dashed: slowed, 1.5 s", "case b, 1.5 s", "key: fastest"]
    yield "tip", plotting.plot_tip_path(ARM, best), ["largest deviation 29.52°", "φ from"]


@pytest.fixture(scope="module")
def figures():
    return list(_figures())


def test_every_static_figures_text_alternative_is_plain_words_with_its_numbers(figures):
    for name, fig, numbers in figures:
        alt = figure_alt(fig, "Figure")
        assert not TEX.search(alt), (name, alt)
        for number in numbers:
            assert number in alt, (name, number, alt)
        # more than the titles: what the legend and the axes say too
        titles = [plain(ax.get_title()) for ax in fig.axes]
        assert len(alt) > len(" ".join(titles)) + 20, (name, alt)


def test_a_table_writes_each_quantity_with_its_formatter():
    t = table(["joint", "T_i [s]", "Δ [deg]", "peak [deg/s]", "ok"],
              [[1, 1.19029, 0.927295218, math.radians(89.27), True],
               [2, 1.5, -math.pi / 2, math.radians(120), False]],
              [None, formats.time, formats.angle, formats.velocity, None])
    assert t.rows == (("1", "1.1903", "53.13", "89.27", "yes"), ("2", "1.5", "-90", "120", "no"))
    # the default for a number is formats.number: no trailing zeros, never -0
    assert [cell(1.5), cell(-0.0), cell(0.79553708)] == ["1.5", "0", "0.7955"]
    with pytest.raises(ValueError, match="one spec per column"):
        table(["a", "b"], [[1, 2]], [None])
