"""The live explorer of notebook 01: link-length sliders redraw both workspaces in place.

Expected numbers come from elsewhere than the code under test: the exam's answers, the closed form
``r1 = max(0, 2 max(l) - sum(l))``, and a brute-force search over orientations for the secondary
workspace (a point is dexterous iff the wrist stays in the sub-arm's annulus for every ``phi``).
"""

from __future__ import annotations

import numpy as np
import pytest

from planar3r.core import formats
from planar3r.ui.explorers.workspaces import PRESETS, WorkspaceExplorer

EXAM = (1.0, 0.5, 0.25)

#: Lengths (m) of every kind: the exam, each shape of the secondary workspace, no hole in the
#: primary, l1 < l2, the sub-arm folding onto the base, the sliders' extremes.
CASES = [
    EXAM,
    (0.5, 1.0, 0.25),   # l1 < l2: the exam's formula for r2 no longer holds
    (1.0, 1.0, 0.5),    # disk
    (1.0, 0.8, 0.5),    # disk + annulus
    (1.0, 0.25, 0.5),   # empty, l3 < l1 + l2
    (0.5, 0.25, 1.0),   # empty, l3 > l1 + l2
    (0.7, 0.7, 0.7),    # no hole in the primary workspace
    (0.05, 0.05, 0.05),
    (1.0, 1.0, 1.0),
    (0.05, 1.0, 0.05),  # a long middle link
]


@pytest.fixture(scope="module")
def explorer():
    return WorkspaceExplorer()


def brute_force_secondary(l1, l2, l3, rho, n_phi=721):
    """Whether each distance ``rho`` (m) is reached with every orientation on a grid of
    ``n_phi`` orientations: the wrist ``p - l3 (cos phi, sin phi)`` must be in
    ``[|l1 - l2|, l1 + l2]`` for all of them (with a small tolerance for round-off)."""
    phi = np.linspace(-np.pi, np.pi, n_phi)
    wrist = np.hypot(rho[:, None] - l3 * np.cos(phi), -l3 * np.sin(phi))
    return np.all((wrist >= abs(l1 - l2) - 1e-12) & (wrist <= l1 + l2 + 1e-12), axis=1)


def radii(xy):
    return np.hypot(*np.asarray(xy, dtype=float).T)


def test_starts_with_the_exam_numbers_in_the_readout(explorer):
    explorer.set(l1=1.0, l2=0.5, l3=0.25)
    text = explorer.readout.value
    assert "[0.25, 1.75] m" in text            # primary: r1, R1
    assert "[0.5, 1.5] m" in text              # the sub-arm's annulus
    assert "[0.75, 1.25] m" in text            # secondary: r2, R2
    assert "annulus" in text and "agrees" in text


@pytest.mark.parametrize("lengths", CASES)
def test_readout_shows_the_primary_radii_of_the_closed_form(explorer, lengths):
    explorer.set(**dict(zip(("l1", "l2", "l3"), lengths, strict=True)))
    r1 = max(0.0, 2 * max(lengths) - sum(lengths))
    reach = sum(lengths)  # the scale of the closed form's round-off (printed 0)
    assert formats.interval(r1, reach, scale=reach) in explorer.readout.value


@pytest.mark.parametrize("lengths", CASES)
def test_secondary_workspace_drawn_and_printed_matches_brute_force(explorer, lengths):
    l1, l2, l3 = lengths
    explorer.set(l1=l1, l2=l2, l3=l3)
    rho = np.linspace(0, l1 + l2 + l3, 1501)
    truth = brute_force_secondary(l1, l2, l3, rho)
    drawn = explorer.secondary.region.contains(rho, 0.0)
    # Away from the rims (within two grid steps), the region and the brute force agree.
    step = rho[1] - rho[0]
    rims = np.array([r for piece in explorer.secondary.region.annuli for r in piece])
    far = np.ones_like(rho, dtype=bool) if rims.size == 0 else (
        np.min(np.abs(rho[:, None] - rims[None, :]), axis=1) > 2 * step)
    np.testing.assert_array_equal(drawn[far], truth[far])
    text = explorer.readout.value
    if explorer.secondary.region.is_empty:
        assert not truth.any()
        assert "empty" in text and "no point is reached with every orientation" in text
        # on the panel too: the answer object's reason
        assert explorer.empty_note.get_visible()
        assert explorer.empty_note.get_text().replace("\n", " ") == explorer.secondary.reason
        assert len(explorer.secondary_patch.get_path().vertices) <= 1
        return
    assert explorer.empty_note.get_text() == ""
    for inner, outer in explorer.secondary.region.annuli:
        assert formats.interval(inner, outer) in text
    if truth.any():  # (a piece may be a mere circle, thinner than the grid)
        # The filled patch reaches out as far as the brute force finds dexterous points.
        r = radii(explorer.secondary_patch.get_path().vertices)
        assert r.max() == pytest.approx(rho[truth].max(), abs=2 * step)


@pytest.mark.parametrize("lengths", CASES)
def test_artists_move_to_the_new_lengths(explorer, lengths):
    l1, l2, l3 = lengths
    explorer.set(l1=l1, l2=l2, l3=l3)
    R1, r1 = l1 + l2 + l3, max(0.0, 2 * max(lengths) - sum(lengths))
    # The stretched arm: base, elbow, wrist, tip along x0.
    np.testing.assert_allclose(np.column_stack(explorer.stretched.get_data()),
                               np.cumsum([[0, 0], [l1, 0], [l2, 0], [l3, 0]], axis=0),
                               atol=1e-12)
    # The folded arm ends on the inner rim; the primary patch spans [r1, R1].
    folded = np.column_stack(explorer.folded.get_data())
    assert radii(folded[-1:])[0] == pytest.approx(r1, abs=1e-9)
    for patch in (explorer.primary_patch, explorer.primary_shadow):
        r = radii(patch.get_path().vertices)
        assert r.max() == pytest.approx(R1)
        if r1 > 0:
            assert r.min() == pytest.approx(r1)
    # The dashed circles are the sub-arm's annulus.
    ra, Ra = abs(l1 - l2), l1 + l2
    for line, radius in zip(explorer.aux_circles, (ra, Ra), strict=True):
        np.testing.assert_allclose(radii(np.column_stack(line.get_data())), radius, atol=1e-12)
    # Each drawn rim arm has its tip on a rim and its wrist on a dashed circle; the dotted
    # circle of wrist positions around the tip has radius l3.
    rims = [r for piece in explorer.secondary.region.annuli for r in piece if r > 0]
    drawn = [line for line in explorer.rim_arms if len(line.get_xdata())]
    assert len(drawn) == len(set(rims))
    for line, circle in zip(explorer.rim_arms, explorer.wrist_circles, strict=True):
        points = np.column_stack(line.get_data())
        if not len(points):
            assert not len(circle.get_xdata())
            continue
        segments = np.linalg.norm(np.diff(points, axis=0), axis=1)
        np.testing.assert_allclose(segments, lengths, atol=1e-9)
        assert min(abs(radii(points[-1:])[0] - r) for r in rims) < 1e-9
        wrist = radii(points[2:3])[0]
        assert min(abs(wrist - ra), abs(wrist - Ra)) < 1e-9
        ring = np.column_stack(circle.get_data()) - points[-1]
        np.testing.assert_allclose(radii(ring), l3, atol=1e-12)


def test_figure_is_updated_in_place_not_rebuilt(explorer):
    fig, axes = explorer.fig, list(explorer.fig.axes)
    counts = [(len(ax.lines), len(ax.patches), len(ax.texts)) for ax in axes]
    for lengths in CASES:
        explorer.set(**dict(zip(("l1", "l2", "l3"), lengths, strict=True)))
    assert explorer.fig is fig and explorer.fig.axes == axes
    assert [(len(ax.lines), len(ax.patches), len(ax.texts)) for ax in axes] == counts
    # Fixed limits: nothing jumps while sliding.
    for ax in axes:
        assert ax.get_xlim() == pytest.approx((-3.3, 3.3))


def test_moving_one_slider_updates_the_readout(explorer):
    explorer.set(l1=1.0, l2=0.5, l3=0.25)
    explorer.controls["l3"].value = 0.3   # as a student's drag does: the observer path
    assert "[0.8, 1.2] m" in explorer.readout.value   # [l1 - l2 + l3, l1 + l2 - l3]


def test_degenerate_pieces_are_named_not_hidden(explorer):
    # l3 = min(l1, l2) = |l1 - l2|: the annulus shrinks to a circle, the disk to the base point.
    explorer.set(l1=1.0, l2=0.5, l3=0.5)
    text = explorer.readout.value
    assert "point + circle" in text
    assert "[1, 1] m" in text


@pytest.mark.parametrize("name", list(PRESETS))
def test_presets_show_the_shape_they_are_named_after(explorer, name):
    explorer.use_preset(name)
    shape = name.split(": ")[-1]
    assert explorer.secondary.shape == shape
    assert tuple(explorer.values().values()) == pytest.approx(PRESETS[name])


def test_starts_from_a_variant_and_widens_the_sliders_for_long_links():
    variant = WorkspaceExplorer(lengths=(1, 0.8, 0.5))
    assert tuple(variant.values().values()) == pytest.approx((1, 0.8, 0.5))
    assert "disk + annulus" in variant.readout.value
    long = WorkspaceExplorer(lengths=(1.5, 0.5, 0.25))
    assert long.controls["l1"].max >= 1.5
    assert long.ax_primary.get_xlim() == pytest.approx((-1.1 * 4.5, 1.1 * 4.5))


def test_invalid_initial_lengths_are_refused_with_a_clear_message():
    with pytest.raises(ValueError, match="l2 must be a positive finite length"):
        WorkspaceExplorer(lengths=(1, 0, 0.25))


def test_the_static_picture_shows_the_moving_artists(explorer):
    # The PNG saved with the notebook (what GitHub shows) includes the animated artists.
    from io import BytesIO

    from PIL import Image

    explorer.set(l1=1.0, l2=0.5, l3=0.25)
    image = np.asarray(Image.open(BytesIO(explorer.png())).convert("RGB")).astype(int)
    dark = np.all(np.abs(image - 115) < 6, axis=-1)   # SECONDARY_COLOR "0.45" = grey 115
    assert dark.sum() > 1000


def test_length_changes_are_blitted_without_a_full_redraw(explorer):
    # The axes never change, so a length change must not redraw them: that keeps it in budget.
    draws = []
    cid = explorer.fig.canvas.mpl_connect("draw_event", draws.append)
    try:
        explorer.set(l1=0.9)
        explorer.controls["l2"].value = 0.4
    finally:
        explorer.fig.canvas.mpl_disconnect(cid)
    assert draws == []
    assert "0.9, 0.4, 0.25 m" in explorer.readout.value


def test_widget_has_sliders_preset_buttons_figure_and_readout(explorer):
    import ipywidgets as widgets

    box = explorer.widget
    controls, reveal, toggle, view, described, solutions, helper = box.children
    assert reveal.children == tuple(explorer.reveal_buttons)
    assert described is explorer.figure_text
    assert "__planar3rA11y" in helper.value  # the page's accessibility script (planar3r.ui.a11y)
    sliders, presets = controls.children
    assert [s.description for s in sliders.children] == ["l1 [m]", "l2 [m]", "l3 [m]"]
    assert view.children == (explorer.fig.canvas, explorer.readout)
    assert toggle is explorer.answers_button and toggle.description == "Hide answers"
    assert [b.children[0].description for b in solutions.children] == [
        "Question 1 — the primary workspace — show the solution",
        "Question 2 — the secondary workspace — show the solution"]
    buttons = {b.description: b for b in presets.children if isinstance(b, widgets.Button)}
    assert set(buttons) == set(PRESETS)
    buttons["disk + annulus"].click()
    assert explorer.secondary.shape == "disk + annulus"
