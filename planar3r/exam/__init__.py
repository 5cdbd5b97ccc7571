"""The exam: its data, its answers, its solution sheet and new variants of it, on top of
:mod:`planar3r.core`.

Its data -- the type of a variant's numbers (:class:`ExamData`) and the numbers of the exam of
January 11, 2012 -- are in :mod:`~planar3r.exam.data` and importable from here
(``from planar3r.exam import EXAM``); :mod:`~planar3r.exam.answers` holds every answer with the
facts that explain it, :mod:`~planar3r.exam.solution` a variant's whole solution (JSON,
Markdown) and :mod:`~planar3r.exam.variant` draws new variants.

>>> from planar3r.exam import EXAM
>>> EXAM.lengths_m, ARM
((1.0, 0.5, 0.25), Planar3R(l1=1.0, l2=0.5, l3=0.25))
"""

# Names of the core that exam.py (now data.py) had too, so that ``from planar3r.exam import
# Planar3R`` still works: handed on, not the exam's own (not in __all__).
from ..core.angles import radians_of_degrees as radians_of_degrees
from ..core.arm import Planar3R as Planar3R
from ..core.planning import RestToRestPlan as RestToRestPlan
from ..core.planning import plan_rest_to_rest as plan_rest_to_rest
from .data import (
    A_DEG_S2,
    ARM,
    DATA_RANGE,
    EXAM,
    GOAL,
    GRID_STEP,
    LENGTHS,
    R_A,
    R_B,
    START,
    V_DEG_S,
    A,
    DataError,
    ExamData,
    V,
)

__all__ = [
    "A",
    "ARM",
    "A_DEG_S2",
    "DATA_RANGE",
    "EXAM",
    "GOAL",
    "GRID_STEP",
    "LENGTHS",
    "R_A",
    "R_B",
    "START",
    "V",
    "V_DEG_S",
    "DataError",
    "ExamData",
]
