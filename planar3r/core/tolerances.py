"""Every tolerance the package decides a question with, one name per question.

Each constant says which question it decides, in which unit or relative to what, and why it has
its value. The modules that decide (workspace, kinematics, manipulability, trajectory, answers,
the practice checker) import them from here; their old names (``answers.TIME_RTOL``,
``trajectory.CASE_B_RTOL``, ``workspace.RADIUS_RTOL``, ...) are the same objects, re-exported.

The practice key's tolerances for a student's answer (``practice.LENGTH_TOL_M``, ``T_TOL_S``,
...) are not here: they are the marking scheme, not round-off, and live with the key.

>>> from planar3r.core import tolerances, trajectory, workspace
>>> from planar3r.exam import answers
>>> answers.TIME_RTOL is tolerances.TIME_RTOL, trajectory.CASE_B_RTOL == tolerances.CASE_B_RTOL
(True, True)
>>> workspace.RADIUS_RTOL == tolerances.RADIUS_RTOL
True
"""

from __future__ import annotations

import numpy as np

_EPS = float(np.finfo(float).eps)

# -- workspaces: radii (m) ---------------------------------------------------------------------
#: Whether two radii are equal, relative to the arm's size ``l1 + l2 + l3`` (for a
#: :class:`~planar3r.core.workspace.Region` alone, relative to its outermost radius). It decides
#: every question about the ends of a piece: empty or a circle, a circle or an annulus, the base
#: point or a disk, two pieces touching (they merge), a radius snapped to the value it is meant to
#: be, and '=' in a sentence comparing two lengths. Radii are sums of two or three lengths, so they
#: carry a few ulps of the arm's size: ``0.45 - 0.15 < 0.15 + 0.15`` by 5.6e-17. One tolerance for
#: all of them, so that a shape and every sentence about it agree.
RADIUS_RTOL = 8 * _EPS

#: Whether a point lies in a region with its boundary (:meth:`Region.contains`), relative to the
#: outermost radius, and at least 1e-12 m: the points come from the caller (forward kinematics,
#: a sampled grid) with their own round-off, a few ulps of the reach or more, while the radii
#: are exact to a few ulps; 1e-12 keeps a point computed on a rim inside.
CONTAINS_RTOL = 1e-12

#: Whether a wrist point is on a rim of the sub-arm's annulus (one inverse-kinematics solution)
#: or on the base (every ``q1``), relative to ``l1 + l2 + l3``: the wrist
#: ``p - l3 (cos phi, sin phi)`` carries a few ulps of ``|p| + l3``, at most twice the size.
RIM_RTOL = 32 * _EPS

#: Whether a stretched or folded configuration (angles 0 and pi) puts the tip on the primary
#: workspace's inner rim, relative to ``l1 + l2 + l3``: the tip carries ``sin(pi) = 1.2e-16``
#: terms and round-off of the sums, while two candidates' tips that differ, differ by twice a
#: link length.
FOLDED_TIP_RTOL = 1e-9

# -- trajectories: times (s) and displacements (rad) ---------------------------------------------
#: Whether two durations are the same time, relative to the larger: ties between candidate
#: motions, and the joints that finish exactly at ``T`` (no slack). Times are quotients and
#: square roots of the data, so they differ by a few ulps where they are equal in exact
#: arithmetic; 1e-9 stays far above that and far below any difference a person could time.
TIME_RTOL = 1e-9

#: Whether ``Delta = V^2 / A`` -- the boundary between the trapezoidal case 'a' and the
#: triangular case 'c', the bang-bang case 'b' -- relative to ``V / A`` (compared as ``Delta / V``
#: against ``V / A``); in a timed profile, whether the coast is negligible (relative to ``T``) and
#: the peak velocity reaches ``V`` (relative to ``V``). The same 1e-9 as :data:`TIME_RTOL`.
CASE_B_RTOL = 1e-9

#: Joint displacements below this, in rad, count as no motion (case 'd') in the arm's motions:
#: the round-off of inverse kinematics, about 1e-15 rad, with room to spare.
NO_MOTION_RAD = 1e-12

#: Whether an asked duration is the minimum time itself, relative to the minimum time: a
#: ``T`` shorter by less than this is round-off of the minimum time (accepted, as the fastest
#: profile), not a duration too short to move in.
MIN_TIME_RTOL = 1e-12

#: Whether a profile's peak velocity and acceleration respect the bounds ``V`` and ``A``,
#: relative to each bound: a profile at its bounds reaches them up to round-off.
BOUNDS_RTOL = 1e-9

#: Whether a joint turns by exactly half a turn (then both ways round take the same time),
#: relative to pi: displacements are wrapped differences of angles, exact to a few ulps.
HALF_TURN_RTOL = 1e-12

# -- manipulability: the H grid and its critical points ------------------------------------------
#: Whether the last point of ``arange(-pi, pi + step / 2, step)`` is pi, in rad: the grid's
#: steps accumulate round-off of a few ulps of pi.
GRID_END_RAD = 1e-12

#: Whether the gradient or a curvature of ``H^2`` is zero at a point found by Newton's method
#: (a critical point; a degenerate one), relative to the size of ``H^2``,
#: ``(l1 l2 + l1 l3 + l2 l3)^2`` (m^4, per rad or rad^2): Newton's iterations leave a few ulps.
CRITICAL_RTOL = 1e-9

#: Whether two critical points found from different starts are one point, in rad on the torus
#: of ``(q2, q3)``: after Newton's iterations the copies of one point agree to round-off, far
#: below 1e-6 rad, while distinct critical points are isolated and lie much farther apart.
CRITICAL_MERGE_RAD = 1e-6

#: Whether a critical point's ``q2`` is zero (then ``q3`` orders a symmetric pair), in rad.
CRITICAL_ZERO_RAD = 1e-9

#: The gradient norm at which Newton's method stops polishing the grid's best point of
#: ``H^2 / H_grid^2`` (dimensionless, per rad): below the round-off of ``H^2`` itself, so it stops
#: at the true maximum to float precision (or once no step makes ``H^2`` grow).
MAXIMISER_GTOL = 1e-14

#: Whether ``H`` at a configuration is zero -- a singular configuration -- as a fraction of the
#: arm's largest ``H*``: at a singularity ``H`` is round-off (about 1e-16 of ``H*``), while on the
#: explorers' 1-degree steps a regular configuration has ``H / H*`` above 1e-3.
SINGULAR_FRACTION = 1e-9

#: Whether ``H`` at a configuration is the maximum ``H*`` as far as a person moving the sliders
#: can tell, as a fraction of ``H*`` (``H / H* >= 1 - AT_MAXIMUM_RTOL``): ``H`` is flat at its
#: maximum, so a configuration within the sliders' 1-degree resolution of a maximiser has
#: ``H / H*`` within about 1e-4 of 1, while one a few steps away is off by more than 1e-3.
AT_MAXIMUM_RTOL = 1e-3

#: Whether the three link lengths are equal (then the maximisers of ``H`` have a closed form, and
#: ``H* / l^2`` is the arm's number), relative to the largest: lengths set by sliders or typed are
#: equal exactly or differ by far more than round-off.
EQUAL_LENGTHS_RTOL = 1e-9

# -- kinematics in the plane ---------------------------------------------------------------------
#: Whether the tip is on the base (then the line through the base and the tip has no direction,
#: and the first link's is used), relative to ``l1 + l2 + l3``: the tip of a folded arm is
#: round-off of the lengths, a few ulps of their sum.
TIP_ON_BASE_RTOL = 1e-12

# -- drawing --------------------------------------------------------------------------------------
#: Whether two drawn links lie on one line and share a piece of it (then the later one is drawn
#: beside the earlier, dashed), relative to the drawing's extent: a folded arm's links overlap
#: exactly, up to the round-off of forward kinematics (a few ulps of the reach).
LINK_OVERLAP_RTOL = 1e-9

#: Whether a drawn length is zero -- a link of no length, a figure of no extent --, relative to
#: the drawing's extent; and the floor, in m, of an extent or a direction's length divided by.
DRAWN_ZERO_RTOL = 1e-12

#: Whether a value is an axis' round limit (``1.25``, ``2.5``...) that it lies just below,
#: relative to it: an extent computed from the lengths carries a few ulps.
ROUND_LIMIT_RTOL = 1e-12

#: The shortest duration a time axis spans, in s: a motion that does not move (``T = 0``) still
#: gets an axis to draw its rest on.
MIN_DRAWN_DURATION_S = 1e-9

# -- printing --------------------------------------------------------------------------------------
#: Whether a printed value is round-off, printed 0, as a fraction of its quantity's scale
#: (:mod:`planar3r.core.formats`: half a turn for an angle, a whole for a fraction, and in the
#: readouts the arm's reach for a tip or a tip speed, ``H*`` for ``H``): a tip at
#: ``x = 6e-17 m`` when ``q1 = 90°``, ``H = 6e-17 m²`` at a singular configuration. Far below every
#: decimal the exam's numbers are printed to, and above the round-off of a computation (a few
#: ulps of its scale).
PRINTED_ZERO_RTOL = 1e-12

# -- the practice checker: a student's answers ---------------------------------------------------
#: How far beyond its tolerance an answer is still within it, relative to the tolerance: an
#: answer exactly on the edge (``0.5`` deg off, ``1`` ms off) is within, whatever the round-off
#: of the difference.
CHECK_EDGE_RTOL = 1e-9

#: The same for an angle's gap, in deg: a gap is computed modulo 360 deg, so its round-off is of
#: 360 deg (about 1e-13 deg), not of the tolerance.
CHECK_EDGE_DEG = 1e-9

#: Whether a length a student gives is negative (a sign error, not the 0 it should be), relative
#: to the arm's reach ``l1 + l2 + l3``: a ``-1e-17`` from ``l3 - (l1 - l2)`` is 0.
NEGATIVE_LENGTH_RTOL = 1e-9

#: How far beyond a full turn ``2 pi`` (rad) angles may be and still read as an answer given in
#: radians instead of degrees: a computed ``2 pi`` may exceed the float ``2 pi`` by round-off.
RADIANS_SLACK_RAD = 1e-9
