"""Exercises in which the student writes the functions: the checks of ``notebooks/exercises/``.

Each exercise notebook has, per exercise, a stub the student fills in and a check cell that
calls one of the functions below with the student's function. The check calls it on a few
hundred inputs it has never seen -- arms, configurations, bounds, grid steps, drawn with a fixed
seed, the edges first (:mod:`.cases`) -- and compares each answer with the package's. It prints
one line:

- ``✓ NAME agrees with the package on all N ...`` when every answer agrees;
- ``✗ NAME is not right on K of N ...`` with the smallest counterexample it finds
  (:mod:`.shrinking`), what the function gave there and what the package gives, and the call
  that reproduces it (:mod:`.phrasing`); an exception in the student's code is reported with
  the input that raised it and the line of the cell;
- ``… NAME not written yet`` while the function is still a stub.

It never shows the expected function nor its code: only values at one input. Everything runs
in the student's own kernel (nothing is sent anywhere; no grading service); the practice
grader (:mod:`planar3r.practice`) still never runs a notebook.

One module per notebook -- :mod:`.workspaces` (01), :mod:`.singularities` (02),
:mod:`.surface` (03), :mod:`.trajectory` (04) -- and the shared machinery: :mod:`.cases`,
:mod:`.shrinking`, :mod:`.running` (calling the student's function), :mod:`.phrasing` and
:mod:`.checking` (the check itself, :class:`~.checking.Exercise`).

>>> from planar3r.exercises import check_jacobian
>>> def jacobian(l1, l2, l3, q):
...     ...
>>> check_jacobian(jacobian)
… jacobian not written yet (it returns None: replace the ... by your code, and return the result)
"""

from .checking import RTOL, Exercise
from .phrasing import Counterexample, Verdict
from .singularities import (
    DET_JJT,
    JACOBIAN,
    SINGULAR,
    check_det_JJT,
    check_jacobian,
    check_singular_pairs,
)
from .surface import GRID_SEARCH, REFINE, check_grid_search, check_refine
from .trajectory import CANDIDATES, MIN_TIME, check_candidate_times, check_min_time
from .workspaces import PRIMARY, SECONDARY, check_primary_radii, check_secondary_annuli

#: Every exercise, by the name of the function the student writes, in the order of the
#: notebooks.
EXERCISES: dict[str, Exercise] = {e.name: e for e in (
    PRIMARY, SECONDARY, JACOBIAN, DET_JJT, SINGULAR, GRID_SEARCH, REFINE, MIN_TIME, CANDIDATES)}

__all__ = [
    "CANDIDATES", "DET_JJT", "EXERCISES", "GRID_SEARCH", "JACOBIAN", "MIN_TIME", "PRIMARY",
    "REFINE", "RTOL", "SECONDARY", "SINGULAR", "Counterexample", "Exercise", "Verdict",
    "check_candidate_times", "check_det_JJT", "check_grid_search", "check_jacobian",
    "check_min_time", "check_primary_radii", "check_refine", "check_secondary_annuli",
    "check_singular_pairs",
]
