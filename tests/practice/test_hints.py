"""A hint never gives the answer away (issue 27, point 4; the README's promise): over many
variants and many wrong answers to every question, no hint holds a correct value (in the answer's
unit or one a student may slip into), no expression in the link lengths that evaluates to one,
and none of the formula shapes that give an answer in words or symbols (the sum of the links for
R1, the longest link minus the others for r1, the conditions that pick the singular
configurations, the joint-time formulas for T, the inverse kinematics for q_goal).

The detector is checked too: it flags the hints the checker gave before."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from support.practice_truth import NAMES, leaks, perturbations

from planar3r.exam import EXAM
from planar3r.exam.variant import draw_variant
from planar3r.practice import answer_key, verdicts

#: Formula shapes that give (or nearly give) an answer, in words or symbols, by answer name; a
#: hint for any answer may hold none of them.
FORBIDDEN = [re.compile(p, re.IGNORECASE) for p in (
    # R1: the sum of the links
    r"\badd(ing)? (up|together)\b", r"\bsum of (the )?(link|three|lengths)", r"total length",
    r"l1\s*\+\s*l2\s*\+\s*l3",
    # r1: the longest link minus the other two
    r"minus the other", r"longest link minus", r"l1\s*[−-]\s*l2\s*[−-]\s*l3",
    r"2\s*max", r"max\s*\(\s*0",
    # secondary: the ends of its pieces
    r"\|\s*l1\s*[−-]\s*l2\s*\|", r"l1\s*\+\s*l2\s*[−-]\s*l3", r"l3\s*[+±]\s*\|", r"ρ\s*[+±]\s*l3",
    r"\|\s*ρ\s*[−-]\s*l3\s*\|", r"\[\s*\|", r"l3\s*[−-]\s*\|",
    # singular: when the three minors vanish, the configurations themselves
    r"s3,?\s*s23,? and s2", r"\bs2\s*=\s*s3\s*=\s*0", r"(sin|s)\s*q?[23]\s*=\s*0", r"\biff\b",
    r"stretched or folded", r"\b(0|180)\s*(or|and)\s*(180|0|π)\b", r"multiples? of (π|180|a half)",
    r"half[- ]turns?\b.*\b(q2|q3)",
    # T: the joint times of the exam's eqs. (2)-(4)
    r"Δ\s*/\s*V\s*\+\s*V\s*/\s*A", r"2\s*√\s*\(?\s*Δ\s*/\s*A", r"√\s*\(\s*4\s*Δ",
    # q_goal: the inverse kinematics
    r"a?cos\s*\(", r"arccos", r"atan2", r"arctan",
)]

#: Runs of the text made of the links' names, numbers, signs and bars: candidate expressions.
EXPRESSION = re.compile(r"[|(\s]*l[123](?:[\s|()]*[+−\-*/][\s|()]*(?:l[123]|\d+(?:\.\d+)?))+"
                        r"[\s|)]*")


def expressions(line: str) -> list[str]:
    return [m.group(0).strip() for m in EXPRESSION.finditer(line)]


def value_of(expression: str, lengths) -> float | None:
    """The value of an expression in l1, l2, l3 (``|x|`` is ``abs(x)``), None if it is none."""
    text = expression.replace("−", "-")
    for _ in range(3):
        text = re.sub(r"\|([^|]+)\|", r"abs(\1)", text)
    text = re.sub(r"l([123])", lambda m: repr(lengths[int(m.group(1)) - 1]), text)
    if not re.fullmatch(r"[\d.eabs()+\-*/\s]+", text):
        return None
    try:
        return float(eval(text, {"__builtins__": {}}, {"abs": abs}))  # noqa: S307 -- digits only
    except (SyntaxError, TypeError, ZeroDivisionError, ValueError):
        return None


def key_lengths(key: dict) -> list[float]:
    """Every length of the key (the radii and the ends of the secondary pieces), m."""
    return [key["r1"], key["R1"], *np.ravel(key["secondary"]).tolist()]


def giveaways(line: str, name: str, key: dict, lengths) -> list[str]:
    """What in ``line`` gives an answer away: a correct value of ``name`` (the test support's
    ``leaks``), an expression in the lengths equal to a length of the key, a formula shape."""
    found = [f"the number {x}" for x in leaks(line, name, key)]
    for expression in expressions(line):
        value = value_of(expression, lengths)
        if value is not None and any(math.isclose(value, v, abs_tol=1e-9)
                                     for v in key_lengths(key)):
            found.append(f"{expression!r} = {value}")
    found += [f"the shape {p.pattern!r}" for p in FORBIDDEN if p.search(line)]
    return found


def wrong_answers(key: dict, data) -> list[tuple[str, object]]:
    """Many wrong answers to every question: the issue's perturbations, scalings, unit slips,
    wrong shapes and kinds."""
    out = [pair for pair in perturbations(key, data).values()]
    for name in ("r1", "R1", "H_max", "T"):
        x = key[name]
        out += [(name, v) for v in (0.0, 0.5 * x + 0.3, 1.5 * x + 0.1, 2.5 * x + 1, -0.1,
                                    100 * x + 50, x * x + 0.2, "1", [x, x])]
    secondary = [list(p) for p in key["secondary"]]
    out += [("secondary", v) for v in (
        [], [[0.0, key["R1"]]], [[key["r1"], key["R1"]]], secondary[:1] * 3,
        [[b, a] for a, b in secondary], [[a + 0.05, b] for a, b in secondary],
        [[a, b + 0.07] for a, b in secondary], [0.3, 0.9], (0.1, 0.2, 0.3),
        [[100 * a, 100 * b] for a, b in secondary], [[-0.2, 0.4]])]
    singular = [list(p) for p in key["singular"]]
    out += [("singular", v) for v in (
        [], singular[:2], singular + [[90, 0]], [[90, 90]], np.radians(singular).tolist(),
        [[0, 0, 0]], 0)]
    q = key["q_max"]
    out += [("q_max", v) for v in ((0, 0), (q[0] + 30, q[1]), (q[0], q[1] - 30), (-q[0], q[1]),
                                   (90, 0), [q[0], q[1], 0], np.radians(q).tolist()[:1])]
    g = key["q_goal"]
    out += [("q_goal", v) for v in ((0, 0, 0), (g[0] + 10, g[1], g[2]), (g[0], -g[1], g[2]),
                                    np.radians(g).tolist(), (g[0], g[1]))]
    return out


SEEDS = [None, *range(0, 24), 139, 2027]


@pytest.mark.parametrize("seed", SEEDS)
def test_no_hint_holds_a_correct_value_or_a_formula_that_gives_one(seed):
    data = EXAM if seed is None else draw_variant(seed)
    key = answer_key(data).as_json()
    seen = set()
    for name, value in wrong_answers(key, data):
        (verdict,) = verdicts(data, **{name: value})
        if verdict.status == "right" or verdict.line in seen:
            continue
        seen.add(verdict.line)
        assert not giveaways(verdict.line, name, key, data.lengths_m), (name, value,
                                                                         verdict.line)
    # every question got hints to look at
    assert {line.split()[1] for line in seen} == set(NAMES)


@pytest.mark.parametrize("hint, name", [
    ("✗ R1 is not right: the stretched arm reaches farthest — add up the link lengths.", "R1"),
    ("✗ r1 is not right: how close to the base can the tip come? If one link is longer than "
     "the other two together, a hole is left around the base (the longest link minus the other "
     "two); otherwise the arm can fold its tip onto the base.", "r1"),
    ("✗ singular is not right: some singular pairs are missing: H² is a sum of three squares, "
     "so H vanishes iff each of them does: iff s3, s23 and s2 all vanish, for any q1 and any "
     "positive lengths.", "singular"),
    ("✗ secondary is not right: at distance ρ the wrist circle (radius l3 around the tip) spans "
     "[|ρ − l3|, ρ + l3], and every orientation is reached where that stays inside the sub-arm's "
     "annulus [|l1 − l2|, l1 + l2].", "secondary"),
    ("✗ R1 is not right: try l1 + l2 + l3.", "R1"),
    ("✗ secondary is not right: the outer end is l1+l2-l3.", "secondary"),
    ("✗ T is not right: each joint takes Δ/V + V/A.", "T"),
])
def test_the_detector_flags_the_hints_that_gave_the_answer_away(hint, name):
    key = answer_key(EXAM).as_json()
    assert giveaways(hint, name, key, EXAM.lengths_m), hint


def test_an_expression_in_the_lengths_is_evaluated_with_the_arms_numbers():
    assert value_of("l1 + l2 + l3", (1, 0.5, 0.25)) == 1.75
    assert value_of("|l1 − l2|", (0.5, 1, 0.25)) == 0.5
    assert value_of("l3 + |l1 − l2|", (1, 0.5, 0.25)) == 0.75
    assert expressions("spans [|ρ − l3|, ρ + l3] inside [|l1 − l2|, l1 + l2]") == [
        "|l1 − l2|", "l1 + l2"]
