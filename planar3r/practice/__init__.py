"""Practice mode: an exam of their own for every student, with answers checked for correctness.

The answer key and the names students answer with are in :mod:`.key`, the checker and its hints
in :mod:`.checking` (what the kernel knows of the answer cells' runs in :mod:`.cells`), the
notebook in :mod:`.notebook`, a class's roster in :mod:`.roster`; all of it is importable from
here.

A practice notebook holds the statement of one variant (:func:`planar3r.exam.variant.draw_variant`),
the questions that have a numerical answer, and after each question an *answer cell* (lines
``NAME = ...``) and a *check cell* (``check(my_exam, NAME=NAME, ...)``). :func:`check` prints one
line per answer:

- ``✓ NAME ...`` when the answer is right, to the tolerances below;
- ``✗ NAME ...`` with a hint when it is wrong (or of the wrong kind: what was expected);
- ``… NAME not answered yet`` while it is still the Ellipsis ``...``;
- ``… NAME not checked: ...`` when the cell that sets it did not run through (a syntax error,
  an error, or never run: :mod:`.cells`), instead of a verdict on a value it no longer says.

Answers are checked for what they mean, not compared as strings: intervals and radii to
:data:`LENGTH_TOL_M` per metre of the arm's reach (:func:`length_tol`), however
the round-off falls and whether a point or circle piece is a number or a pair (``[0, 1]`` is
two such pieces, ``(0, 1)`` one interval); angles modulo 360 deg to :data:`ANGLE_TOL_DEG` (so
180 and -180 are the same), sets in any order; ``H_max`` right when it is ``H*`` to
:data:`H_MAX_DIGITS` significant digits, rounded or cut (0.79 or 0.80 for 0.7955, only 0.82
for 0.8202), with a hint about precision only when the digits given are right but too few;
``q_max`` right where ``H`` is within what the best point of the exam's grid (step 0.02 rad)
can miss ``H*`` by for that arm (:func:`~planar3r.practice.key.grid_miss`: the worst over
the grid's placements, evaluated), or within half a degree of a maximiser; ``T`` to
:data:`T_TOL_S`; and ``q_goal`` right when it is a goal configuration whose motion can take the
minimum time (with a free q1, every such q1). Complex, NaN, infinite, overflowing and negative
values are refused with a line saying so, never a warning. A hint points to the method or the
concept, never states the value or a formula that gives it (nor echoes the student's numbers,
which may be the correct ones in another unit).

The answer key (:func:`answer_key`) comes from the package's own functions: the workspaces,
singular configurations and maximum manipulability of :class:`~planar3r.core.arm.Planar3R`, and the
best candidate of :func:`~planar3r.core.planning.plan_rest_to_rest`. A class gets one notebook per
student id (:func:`write_roster`), each from a seed drawn from the id and the class's secret by
HMAC-SHA256 (:func:`student_seed`; the secret is kept in ``secret.txt`` beside ``key.csv``, never
in a notebook): the same secret and id give the same exam on any machine, and without the
secret nobody can tell a student's exam from the id. The notebooks handed in are graded
without running them (:func:`grade_folder`, :mod:`.reading`).

Examples
--------
>>> from planar3r.exam import EXAM
>>> key = answer_key(EXAM)
>>> key.R1, key.secondary, key.T
(1.75, ((0.75, 1.25),), 1.5)
>>> check(EXAM, R1=1.75, T=..., q_goal=(413.1, 270, 36.9), singular=[(0, 0), (180, 0)])
✓ R1 is right (to within 1.75 mm)
… T not answered yet
✓ q_goal is right (a goal configuration reached in the minimum time, to within half a degree)
✗ singular is not right: some singular pairs are missing: H² = det(J Jᵀ) is a sum of squares, \
one per 2×2 minor of J (eq. (1)), so H vanishes only where every one of them does: find each \
(q2, q3) where they all vanish, and list each once modulo a full turn.
"""

from .cells import NOT_RUN, watch_answer_cells
from .checking import ANSWERS_MIME, Verdict, check, verdicts
from .grading import GRADE_COLUMNS, GradingError, grade_folder, write_grades
from .key import (
    ANGLE_TOL_DEG,
    ANSWER_TAG,
    ANSWERS,
    AREA_TOL_M2,
    CHECK_TAG,
    EXAM_REACH_M,
    EXAM_VARIABLE,
    H_MAX_DIGITS,
    LENGTH_TOL_M,
    NAMES,
    QUESTIONS,
    T_TOL_S,
    Answer,
    PracticeKey,
    Question,
    answer_key,
    area_tol,
    grid_miss,
    length_tol,
    worked_solution,
)
from .notebook import answer_source, check_source, practice_notebook, setup_source, write_notebook
from .roster import (
    KEY_FILE,
    ROSTER_FILE,
    SECRET_FILE,
    RosterError,
    Student,
    key_rows,
    new_secret,
    notebook_name,
    read_class,
    read_roster,
    read_saved_class,
    read_secret,
    roster_seeds,
    student_seed,
    write_roster,
)

__all__ = [
    "ANGLE_TOL_DEG", "ANSWERS", "ANSWERS_MIME", "ANSWER_TAG", "AREA_TOL_M2", "Answer", "CHECK_TAG",
    "EXAM_REACH_M", "EXAM_VARIABLE", "GRADE_COLUMNS", "GradingError", "H_MAX_DIGITS", "KEY_FILE",
    "LENGTH_TOL_M", "NAMES", "NOT_RUN", "PracticeKey", "QUESTIONS", "Question", "ROSTER_FILE",
    "RosterError", "SECRET_FILE", "Student", "T_TOL_S", "Verdict", "answer_key", "answer_source",
    "area_tol", "check", "check_source", "grade_folder", "grid_miss", "key_rows", "length_tol",
    "new_secret", "notebook_name", "practice_notebook", "read_class", "read_roster",
    "read_saved_class", "read_secret", "roster_seeds", "setup_source", "student_seed", "verdicts",
    "watch_answer_cells", "worked_solution", "write_grades", "write_notebook", "write_roster",
]
