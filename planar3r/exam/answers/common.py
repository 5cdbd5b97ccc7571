"""What every answer's sentences share: one tolerance for equal times, lists of joints, comparisons
of lengths to round-off, a sentence's capital."""

from __future__ import annotations

from collections.abc import Sequence

from ...core.tolerances import RADIUS_RTOL, TIME_RTOL

# TIME_RTOL (:mod:`planar3r.core.tolerances`): two times within this fraction of the larger one are
# the same time, for ties between candidates and for the joints that finish exactly at ``T``.


def same_time(a: float, b: float) -> bool:
    """Whether two durations (s) are the same to :data:`TIME_RTOL`.

    >>> same_time(1.5, 1.5 + 1e-12), same_time(1.5, 1.75)
    (True, False)
    """
    return abs(a - b) <= TIME_RTOL * max(abs(a), abs(b))


def joints_text(joints: Sequence[int]) -> str:
    """'joint 1', 'joints 1 and 3', 'joints 1, 2 and 3' (1-based numbers).

    >>> joints_text([2]), joints_text([1, 3]), joints_text([1, 2, 3])
    ('joint 2', 'joints 1 and 3', 'joints 1, 2 and 3')
    """
    names = [str(k) for k in joints]
    if len(names) == 1:
        return f"joint {names[0]}"
    return f"joints {', '.join(names[:-1])} and {names[-1]}"


def compare_lengths(a: float, b: float, scale: float) -> str:
    """'<', '=' or '>' between two lengths (m), equal to round-off of ``scale``."""
    if abs(a - b) <= RADIUS_RTOL * scale:
        return "="
    return "<" if a < b else ">"


WEAK_RELATION = {"<": "≤", "=": "=", ">": "≥"}


def capital_first(text: str) -> str:
    """``text`` with a capital first letter (a sentence of its own)."""
    return text[:1].upper() + text[1:]


def sentence(text: str) -> str:
    """A clause of an answer as a sentence of its own: a capital first letter and a full stop
    (not a second one).

    >>> sentence("no link is longer"), sentence("Not unique: ... by T.")
    ('No link is longer.', 'Not unique: ... by T.')
    """
    text = capital_first(text.strip())
    return text if text.endswith((".", "?", "!")) else text + "."
