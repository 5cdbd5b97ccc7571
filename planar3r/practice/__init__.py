"""Practice mode: an exam of their own for every student, with answers checked for correctness.

The answer key and the names students answer with are in :mod:`.key`, the checker and its hints
in :mod:`.checking`, the notebook in :mod:`.notebook`, a class's roster in :mod:`.roster`; all of
it is importable from here.

A practice notebook holds the statement of one variant (:func:`planar3r.variant.draw_variant`),
the questions that have a numerical answer, and after each question an *answer cell* (lines
``NAME = ...``) and a *check cell* (``check(my_exam, NAME=NAME, ...)``). :func:`check` prints one
line per answer:

- ``✓ NAME ...`` when the answer is right, to the tolerances below;
- ``✗ NAME ...`` with a hint when it is wrong (or of the wrong kind: what was expected);
- ``… NAME not answered yet`` while it is still the Ellipsis ``...``.

Answers are checked for what they mean, not compared as strings: intervals and radii to
:data:`LENGTH_TOL_M`, angles modulo 360 deg to :data:`ANGLE_TOL_DEG` (so 180 and -180 are the
same), sets in any order, ``H_max`` to :data:`AREA_TOL_M2`, ``T`` to :data:`T_TOL_S`, and
``q_goal`` right when it is an inverse-kinematics solution of the goal whose candidate motion
takes the minimum time. A hint never contains the correct value (nor echoes the student's
numbers, which may be the correct ones in another unit).

The answer key (:func:`answer_key`) comes from the package's own functions: the workspaces,
singular configurations and maximum manipulability of :class:`~planar3r.arm.Planar3R`, and the
best candidate of :func:`~planar3r.planning.plan_rest_to_rest`. A class gets one notebook per
student id (:func:`write_roster`), each from a seed derived from the id by SHA-256
(:func:`student_seed`): the same id gives the same exam on any machine.

Examples
--------
>>> from planar3r.exam import EXAM
>>> key = answer_key(EXAM)
>>> key.R1, key.secondary, key.T
(1.75, ((0.75, 1.25),), 1.5)
>>> check(EXAM, R1=1.75, T=..., q_goal=(413.1, 270, 36.9), singular=[(0, 0), (180, 0)])
✓ R1 is right (to within 1 mm)
… T not answered yet
✓ q_goal is right (a goal configuration reached in the minimum time, to within half a degree)
✗ singular is not right: some singular pairs are missing: H vanishes only where s3, s23 and \
s2 all vanish (any q1): list every pair (q2, q3) where they do, each once modulo a full turn.
"""

from .checking import Verdict, check, verdicts
from .key import (
    ANGLE_TOL_DEG,
    ANSWER_TAG,
    ANSWERS,
    AREA_TOL_M2,
    CHECK_TAG,
    EXAM_VARIABLE,
    LENGTH_TOL_M,
    NAMES,
    QUESTIONS,
    T_TOL_S,
    Answer,
    PracticeKey,
    Question,
    answer_key,
)
from .notebook import answer_source, check_source, practice_notebook, setup_source, write_notebook
from .roster import (
    RosterError,
    key_rows,
    notebook_name,
    read_roster,
    roster_seeds,
    student_seed,
    write_roster,
)

__all__ = [
    "ANGLE_TOL_DEG", "ANSWERS", "ANSWER_TAG", "AREA_TOL_M2", "CHECK_TAG", "EXAM_VARIABLE",
    "LENGTH_TOL_M", "NAMES", "QUESTIONS", "T_TOL_S", "Answer", "PracticeKey", "Question",
    "RosterError", "Verdict", "answer_key", "answer_source", "check", "check_source", "key_rows",
    "notebook_name", "practice_notebook", "read_roster", "roster_seeds", "setup_source",
    "student_seed", "verdicts", "write_notebook", "write_roster",
]
