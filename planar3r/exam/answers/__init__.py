"""The exam's answers, each together with the facts that explain it.

Every explanation the project prints -- the solution sheet, its JSON, the explorers' readouts,
the notebooks' text -- formats one of these frozen objects; none writes its own. Each object
holds the numbers that decide its answer (an interval and its ends, a distance and the range it
is compared with, a displacement and ``V^2/A``) and says, in one sentence (``reason``), what
decides it, with those numbers. An output that wants less (a readout that holds the answers back)
formats fewer fields; it never rephrases them.

- :func:`primary_workspace` -- its radii and which link leaves a hole;
- :func:`secondary_workspace` -- its two pieces (:class:`SecondaryPiece`: the annulus between the
  sub-arm's rims, the disk around its hole), each with its interval and the condition that
  decides whether it is empty;
- :func:`reachability` -- whether a pose is reached, and where its wrist point lies against the
  sub-arm's annulus (outside, in the hole, on a rim, on the base: any ``q1``);
- :func:`singular_configurations` -- the four singular ``(q2, q3)`` and what the arm looks like;
- :func:`singularities` -- how they follow from eq. (1): ``H²`` a sum of three squares that does
  not depend on ``q1`` (:data:`SUM_OF_SQUARES`), zero iff each square is
  (:data:`VANISHING_RULE`);
- :func:`configuration_verdict` -- whether a configuration is singular, and why;
- :func:`manipulability_surface` -- ``H`` over the exam's grid of ``(q2, q3)``, and its zeros;
- :func:`max_manipulability` -- ``H*``, its two maximisers (:data:`MAXIMISER_SYMMETRY`), the
  exam's grid value and the ascent's accuracy;
- :func:`joint_case` -- a joint's profile case (a-d), decided by ``Delta`` against ``V^2/A``;
- :func:`motion_times` -- a motion's time, the joints that set it and those with slack;
- :func:`choose` -- the candidate motions of a task, the fastest, and ties (one tolerance,
  :data:`~planar3r.core.tolerances.TIME_RTOL`);
- :func:`uniqueness` -- whether the minimum-time trajectory is unique, and why (and
  :func:`free_q1`, the sentence for a pose whose wrist is on the base).

One module per question: :mod:`.workspaces` (Exercise 1, questions 1-2), :mod:`.singularities`
(questions 3-4), :mod:`.manipulability` (the bonus exercise), :mod:`.reachability` and
:mod:`.trajectory` (Exercise 2); :mod:`.common` holds what their sentences share.

Lengths in m, angles in rad, times in s, as everywhere in the package; sentences show degrees.
Every number in a sentence is written by the formatter of its quantity
(:mod:`planar3r.core.formats`).

>>> from planar3r.exam.answers import secondary_workspace
>>> answer = secondary_workspace(1, 1, 1.5)
>>> [(p.piece, p.empty) for p in answer.pieces], answer.region.annuli
([('annulus', True), ('disk', False)], ((0.0, 0.5),))
>>> import textwrap
>>> print(textwrap.fill(answer.pieces[1].reason, 96))
Disk piece [0, min(l3 − |l1 − l2|, l1 + l2 − l3)] = [0, 0.5] m: the wrist circle goes round the
sub-arm's hole, since |l1 − l2| = 0 m ≤ l3 = 1.5 m ≤ l1 + l2 = 2 m.
"""

import math

from ...core import formats
from ...core.deprecation import module_getattr
from ...core.tolerances import TIME_RTOL
from .common import (
    WEAK_RELATION,
    capital_first,
    compare_lengths,
    joints_text,
    same_time,
    sentence,
)
from .manipulability import (
    MAXIMISER_SYMMETRY,
    ManipulabilitySurface,
    MaxManipulability,
    manipulability_surface,
    max_manipulability,
)
from .reachability import (
    Reachability,
    reachability,
)
from .singularities import (
    SINGULAR_REASON,
    SINGULAR_SHAPE,
    SUM_OF_SQUARES,
    VANISHING_RULE,
    ConfigurationVerdict,
    SingularConfiguration,
    Singularities,
    configuration_verdict,
    nearest_singular,
    singular_configurations,
    singularities,
)
from .trajectory import (
    CASES,
    NO_MOTION,
    Candidate,
    CaseRule,
    Choice,
    JointCase,
    MotionTimes,
    Uniqueness,
    choose,
    free_q1,
    joint_case,
    motion_times,
    prime_marks,
    uniqueness,
)
from .workspaces import (
    PrimaryWorkspace,
    SecondaryPiece,
    SecondaryWorkspace,
    primary_workspace,
    region_text,
    secondary_workspace,
)

__all__ = [
    "TIME_RTOL",
    "CASES",
    "Candidate",
    "CaseRule",
    "Choice",
    "ConfigurationVerdict",
    "JointCase",
    "MAXIMISER_SYMMETRY",
    "ManipulabilitySurface",
    "MaxManipulability",
    "MotionTimes",
    "NO_MOTION",
    "PrimaryWorkspace",
    "Reachability",
    "SINGULAR_REASON",
    "SINGULAR_SHAPE",
    "SUM_OF_SQUARES",
    "SecondaryPiece",
    "SecondaryWorkspace",
    "SingularConfiguration",
    "Singularities",
    "Uniqueness",
    "VANISHING_RULE",
    "WEAK_RELATION",
    "capital_first",
    "choose",
    "compare_lengths",
    "configuration_verdict",
    "free_q1",
    "joint_case",
    "joints_text",
    "manipulability_surface",
    "max_manipulability",
    "motion_times",
    "nearest_singular",
    "primary_workspace",
    "prime_marks",
    "reachability",
    "region_text",
    "same_time",
    "secondary_workspace",
    "sentence",
    "singular_configurations",
    "singularities",
    "uniqueness",
]


def _fmt_deg(angle: float, digits: int = formats.ANGLE_DECIMALS) -> str:
    """The first releases' ``answers.fmt_deg``: :func:`planar3r.core.formats.angle`, to
    ``digits`` decimals (round-off below 1e-12 of half a turn printed 0, as there)."""
    return formats.number(math.degrees(angle), digits, scale=180.0) + "°"


#: The formatters of the first releases, until planar3r 0.2.0: every number is written by its
#: quantity's formatter in :mod:`planar3r.core.formats`.
__getattr__ = module_getattr(__name__, {
    "fmt": ("planar3r.core.formats.number", formats.number),
    "fmt_deg": ("planar3r.core.formats.angle", _fmt_deg),
})
