"""One module of named tolerances: no inline tolerance elsewhere, and one tolerance per question
-- the shape of a workspace and every sentence about it agree, near every boundary where the
shape changes."""

from __future__ import annotations

import ast
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

import planar3r
from planar3r.core import kinematics, tolerances, trajectory, workspace
from planar3r.exam import answers

PACKAGE = Path(planar3r.__file__).parent
ROOT = PACKAGE.parent
sys.path.insert(0, str(ROOT / "tools"))
import lint_rules  # noqa: E402 -- tools/lint_rules.py, what make lint runs


def inline_tolerances(source: str) -> list[str]:
    """What ``make lint`` finds as inline tolerances in ``source``: ``'line: value'``."""
    found = lint_rules.inline_tolerances(ast.parse(source), "x.py")
    return [f"{o.line}: {o.detail.split(' ')[0]}" for o in found]


def test_the_scan_finds_every_kind_of_inline_tolerance():
    assert inline_tolerances("ok = abs(a - b) <= 1e-9 * scale\n") == ["1: 1e-09"]
    assert inline_tolerances("np.allclose(a, b, atol=1e-12)\n") == ["1: 1e-12"]
    assert inline_tolerances("np.allclose(a, b, rtol=0.5, atol=0)\n") == ["1: 0.5"]
    assert inline_tolerances("def f(x, rtol=1e-9):\n    pass\n") == ["1: 1e-09"]
    assert inline_tolerances("def f(x, *, tol=2):\n    pass\n") == ["1: 2"]
    assert inline_tolerances("minimize(f, options={'gtol': 1e-14})\n") == ["1: 1e-14"]
    assert inline_tolerances("scale = max(np.abs(p).max(), 1e-12)\n") == ["1: 1e-12"]
    assert inline_tolerances("t = np.clip(x, 1e-9, None)\n") == ["1: 1e-09"]
    assert inline_tolerances("at_max = fraction >= 0.999\n") == ["1: 0.999"]
    assert inline_tolerances("ok = v * p >= x * (1 - 1e-12)\n") == ["1: 1e-12"]


def test_the_scan_leaves_what_is_not_a_tolerance():
    assert inline_tolerances("ok = abs(a - b) <= RTOL * scale\nx = 1e-9\n") == []
    assert inline_tolerances("DATA_RANGE = (1e-6, 1e6)\nmm = x / 1e-3\n") == []
    assert inline_tolerances("def f(x, tol=0.0):\n    return x > 0.5 and x < 1\n") == []
    assert inline_tolerances("ok = fraction >= 1 - AT_MAXIMUM_RTOL\n") == []


def test_no_module_but_tolerances_has_an_inline_tolerance():
    """Every module of the package (``make lint`` checks it too), but those on the lint's
    allowlist of known offenders (tools/lint_allowlist.txt), which only shrinks."""
    allowed = lint_rules.read_allowlist()
    found = [str(o) for path in sorted(PACKAGE.rglob("*.py"))
             for o in lint_rules.check_file(path)
             if o.rule == "inline-tolerance" and o.key() not in allowed]
    assert found == []


def test_every_tolerance_says_what_it_decides():
    """Each public constant of the module has a '#:' comment above it, saying its question."""
    source = Path(tolerances.__file__).read_text()
    lines = source.splitlines()
    names = []
    for node in ast.parse(source).body:
        if isinstance(node, ast.Assign) and node.targets[0].id.isupper() \
                and not node.targets[0].id.startswith("_"):
            names.append(node.targets[0].id)
            assert lines[node.lineno - 2].startswith("#:"), node.targets[0].id
            value = getattr(tolerances, node.targets[0].id)
            # round-off (below 1e-5), but for AT_MAXIMUM_RTOL: what a person moving a slider sees
            assert isinstance(value, float) and 0 < value <= 1e-3, node.targets[0].id
    assert len(names) == len(set(names)) >= 15


def test_the_old_names_are_the_same_tolerances():
    assert answers.TIME_RTOL is tolerances.TIME_RTOL == 1e-9
    assert trajectory.CASE_B_RTOL is tolerances.CASE_B_RTOL == 1e-9
    assert trajectory.NO_MOTION_RAD is tolerances.NO_MOTION_RAD == 1e-12
    assert workspace.RADIUS_RTOL is tolerances.RADIUS_RTOL == 8 * np.finfo(float).eps
    assert kinematics.RIM_RTOL is tolerances.RIM_RTOL == 32 * np.finfo(float).eps
    assert tolerances.SINGULAR_FRACTION == 1e-9


# -- the shape of the secondary workspace and its sentences ------------------------------------
ULP_OFFSETS = st.integers(-40, 40).map(lambda k: k * float(np.finfo(float).eps))
SMALL_OFFSETS = st.sampled_from([1e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-6]).flatmap(
    lambda x: st.sampled_from([x, -x]))
SLIDER = st.integers(1, 40).map(lambda k: k * 0.05)   # 0.05-step slider values, with round-off
LENGTH = st.one_of(SLIDER, st.floats(0.05, 2.0))
SIZE = st.sampled_from([1e-6, 1e-3, 1.0, 1e3, 1e6])


def _exact_pieces(l1: float, l2: float, l3: float) -> tuple[Fraction, Fraction]:
    """The annulus piece's width ``(Ra - l3) - (l3 + ra)`` and the disk piece's outer radius
    ``min(l3 - ra, Ra - l3)``, m, in exact rational arithmetic on the float lengths."""
    a, b, c = Fraction(l1), Fraction(l2), Fraction(l3)
    ra, Ra = abs(a - b), a + b
    return (Ra - c) - (c + ra), min(c - ra, Ra - c)


@settings(max_examples=400, deadline=None)
@given(l1=LENGTH, l2=LENGTH, boundary=st.sampled_from(["ra", "min", "Ra"]),
       offset=st.one_of(st.just(0.0), ULP_OFFSETS, SMALL_OFFSETS), size=SIZE)
@example(l1=1.0, l2=0.5, boundary="min", offset=-1e-11, size=1.0)   # the issue's case
@example(l1=1.0, l2=0.5, boundary="min", offset=0.0, size=1.0)      # 'point + circle'
@example(l1=0.45, l2=0.15, boundary="min", offset=0.0, size=1.0)    # 0.45 - 0.15 < 0.3
@example(l1=1.0, l2=1.0, boundary="min", offset=0.0, size=1.0)      # merged: a disk
def test_the_shape_and_its_sentences_agree_near_every_boundary(l1, l2, boundary, offset, size):
    """Lengths on (or a few ulps, or a little, off) the boundaries where the secondary
    workspace changes shape: ``l3 = |l1 - l2|`` (the disk piece is the base point),
    ``l3 = min(l1, l2)`` (the annulus piece is a circle), ``l3 = l1 + l2`` (the disk piece is
    the base point again)."""
    base = {"ra": abs(l1 - l2), "min": min(l1, l2), "Ra": l1 + l2}[boundary]
    l1, l2, l3 = l1 * size, l2 * size, (base + offset * (l1 + l2)) * size
    if not l3 > 0:
        return
    answer = answers.secondary_workspace(l1, l2, l3)
    region, shapes = answer.region, answer.region.shapes
    annulus, disk = answer.pieces
    text = answers.region_text(region)

    # one shape: the region's pieces, its name, and its sentence
    assert answer.shape == region.describe() == (" + ".join(shapes) if shapes else "empty")
    assert text.count("(a single circle)") == shapes.count("circle")
    assert text.count("a single point") == shapes.count("point")
    assert (shapes == ()) == (text == "no point") == (annulus.empty and disk.empty)
    # the pieces' sentences say what the shape says
    circle = "(exactly: the piece is a circle)" in annulus.reason
    point = "(exactly: the piece is the base point alone)" in disk.reason
    assert ("circle" in shapes) == (circle and not answer.merged)
    assert ("point" in shapes) == (point and not answer.merged)
    for piece in answer.pieces:
        assert piece.empty == (" is empty: " in piece.reason)

    # against exact arithmetic: beyond round-off of the arm's size, the shape is the exact one
    width, outer = _exact_pieces(l1, l2, l3)
    margin = Fraction(64 * float(np.finfo(float).eps)) * Fraction(l1 + l2 + l3)
    if width == 0:
        assert circle and not annulus.empty
    elif width > margin:
        assert not circle and not annulus.empty
    elif width < -margin:
        assert annulus.empty
    if outer == 0:
        assert point and not disk.empty
    elif outer > margin:
        assert not point and not disk.empty
    elif outer < -margin:
        assert disk.empty


def test_the_issue_case_is_a_thin_annulus_in_shape_and_sentence():
    answer = answers.secondary_workspace(1, 0.5, 0.5 - 1e-11)
    assert answer.shape == "annulus"
    assert "single circle" not in answers.region_text(answer.region)
    assert "exactly" not in answer.pieces[0].reason
    exact = answers.secondary_workspace(1, 0.5, 0.5)
    assert exact.shape == "point + circle"
    assert "(exactly: the piece is a circle)" in exact.pieces[0].reason
    assert "(exactly: the piece is the base point alone)" in exact.pieces[1].reason


@pytest.mark.parametrize("lengths, shape", [((1, 0.5, 0.5), "a single circle"),
                                            ((1, 0.5, 1.5), "a single point"),
                                            ((1, 0.5, 0.5 - 1e-11), "narrower than 5 %")])
def test_a_variant_names_a_thin_piece_as_the_shape_does(lengths, shape):
    from planar3r.exam import ExamData
    from planar3r.exam.variant import good_exam_problems

    data = ExamData(lengths, (sum(lengths), 0, 0), (1.25, 0.5, 0), (90, 120, 60),
                    (150, 160, 240))
    problems = good_exam_problems(data)
    assert any(shape in p for p in problems), problems
