"""Minimum-time rest-to-rest joint trajectories under velocity and acceleration bounds.

One joint moving by ``delta`` (rad) with ``|qd| <= V`` and ``|qdd| <= A`` is fastest on a
bang-coast-bang profile: accelerate at ``A`` for ``Ts``, coast, decelerate at ``A`` for ``Ts``.
With ``Delta = |delta|``, the exam's cases are

- ``'a'``: ``Delta > V^2 / A``, a coast phase at ``V``: ``Ts = V / A``, ``T = Delta / V + V / A``;
- ``'b'``: ``Delta = V^2 / A``, bang-bang reaching ``V`` at mid-point: ``T = 2 Ts = 2 V / A``;
- ``'c'``: ``Delta < V^2 / A``, triangular with peak ``sqrt(Delta A) < V``:
  ``Ts = sqrt(Delta / A)``, ``T = 2 Ts``;
- ``'d'``: ``Delta = 0``, no motion: ``T = 0``.

These are the cases of a joint's *fastest* profile. A profile made to last longer than that --
to end with the other joints -- is none of them: its case is ``'slowed'`` (:data:`SLOWED`). It
is still a trapezoid, but it coasts below ``V`` (:func:`timed_profile`, full acceleration, a
lowered coast velocity), or ramps below ``A`` too (:func:`straight_line_motion`, the joints'
share of one time scaling).

A motion of the arm puts every joint on a profile: uncoordinated (each joint as fast as it can,
``T = max(T_i)``, :func:`min_time_motion`), coordinated (every joint slowed to end exactly at a
common ``T``, :func:`coordinated_motion`: only the end times are shared) or on a straight line in
joint space (one time scaling ``s(t)`` for all joints, :func:`straight_line_motion`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .angles import wrap
from .tolerances import BOUNDS_RTOL, CASE_B_RTOL, MIN_TIME_RTOL, NO_MOTION_RAD
from .validation import (
    configuration,
    finite_array,
    finite_scalar,
    positive_bounds,
    positive_scalar,
)

# CASE_B_RTOL (``Delta = V^2 / A`` is the bang-bang case ``'b'``) and NO_MOTION_RAD (joint
# displacements below it, rad, count as no motion in the arm's motions, case ``'d'``;
# :func:`min_time_profile` itself treats only 0 as no motion) are in
# :mod:`planar3r.core.tolerances`.

#: The case of a profile that lasts longer than the joint's fastest one (the exam's cases a-d
#: describe fastest profiles only): it coasts below ``V``, and on a straight line it may ramp
#: below ``A``.
SLOWED = "slowed"


@dataclass(frozen=True)
class JointProfile:
    """A rest-to-rest trapezoidal (or triangular) velocity profile of one joint.

    Attributes
    ----------
    delta : float
        Signed displacement in rad: the joint moves from 0 to ``delta``.
    V, A : float
        The velocity (rad/s) and acceleration (rad/s^2) bounds.
    T : float
        Duration in s.
    Ts : float
        Duration of the acceleration phase (and of the deceleration phase) in s.
    peak_velocity : float
        The largest ``|qd|`` reached, in rad/s (``<= V``).
    case : str
        For a fastest profile, as the exam names them: ``'a'`` (a coast phase at ``V``), ``'b'``
        (bang-bang reaching ``V``), ``'c'`` (triangular, peak below ``V``) or ``'d'`` (no
        motion); ``'slowed'`` (:data:`SLOWED`) for a profile that lasts longer than the fastest,
        coasting below ``V``.
    ramp_acceleration : float or None
        The magnitude of the acceleration in the two ramps, rad/s^2, when it is below ``A`` (a
        joint's share of a straight line's time scaling); ``None``: the full ``A``.
    """

    delta: float
    V: float
    A: float
    T: float
    Ts: float
    peak_velocity: float
    case: str
    ramp_acceleration: float | None = None

    @property
    def acceleration(self) -> float:
        """The magnitude of the acceleration in the two ramps, rad/s^2: the bound ``A`` (or
        :attr:`ramp_acceleration` when it is given), 0 when the joint does not move."""
        if self.case == "d" or self.Ts <= 0:
            return 0.0
        return self.A if self.ramp_acceleration is None else self.ramp_acceleration

    def sample(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position (from 0 to ``delta``), velocity and acceleration at the times ``t`` (s).

        Before ``t = 0`` the joint rests at 0, after ``T`` at ``delta``.

        Returns
        -------
        q, qd, qdd : ndarray
            Each of the shape of ``t``, in rad, rad/s and rad/s^2.

        Examples
        --------
        >>> p = min_time_profile(1.0, V=1.0, A=2.0)
        >>> [x.tolist() for x in p.sample([0.5, 2.0])]
        [[0.25, 1.0], [1.0, 0.0], [0.0, 0.0]]
        """
        t = finite_array("t", t, "s")
        sign = np.sign(self.delta)
        a, v, T, Ts = self.acceleration, self.peak_velocity, self.T, self.Ts
        rising = (t >= 0) & (t < Ts)
        coasting = (t >= Ts) & (t < T - Ts)
        falling = (t >= max(T - Ts, 0.0)) & (t <= T)
        after = t > T
        # Each phase's formula sees only times of its own phase (clipped), and is written as
        # products of factors each at most a velocity (a t <= v) or a time, so none overflows
        # (t^2 would at t = 1e155 s, with a = 1e-300 rad/s^2).
        tr = np.clip(t, 0.0, Ts)
        tc = np.clip(t, Ts, max(T - Ts, Ts))
        tf = np.clip(T - t, 0.0, Ts)
        q = np.select([rising, coasting, falling, after],
                      [(a * tr) * (tr / 2), v * (tc - Ts / 2),
                       abs(self.delta) - (a * tf) * (tf / 2), abs(self.delta)], 0.0)
        qd = np.select([rising, coasting, falling], [a * tr, v, a * tf], 0.0)
        qdd = np.select([rising, coasting, falling], [a, 0.0, -a], 0.0)
        return sign * q, sign * qd, sign * qdd


def _bounds(V, A) -> tuple[float, float]:
    return positive_scalar("V", V, "rad/s"), positive_scalar("A", A, "rad/s^2")


def case_b_displacement(V: float, A: float) -> float:
    """``V^2 / A`` in rad: the displacement whose fastest profile is bang-bang (case ``'b'``), or
    ``inf`` when it is beyond any float (no displacement then reaches ``V``).

    >>> round(float(np.degrees(case_b_displacement(np.radians(120), np.radians(160)))), 9)
    90.0
    """
    V, A = _bounds(V, A)
    with np.errstate(over="ignore"):
        return float(np.float64(V) * (np.float64(V) / np.float64(A)))


def _compare_with_threshold(Delta: float, V: float, A: float) -> int:
    """The sign of ``Delta - V^2 / A`` (``0`` within :data:`CASE_B_RTOL`), computed as
    ``Delta / V`` against ``V / A`` so that nothing overflows."""
    with np.errstate(over="ignore"):
        # both finite, or right = inf (then Delta < V^2/A)
        left, right = Delta / V, np.float64(V) / np.float64(A)
    if np.isinf(right):
        return -1
    if abs(left - right) <= CASE_B_RTOL * max(left, right):
        return 0
    return 1 if left > right else -1


def min_time_profile(delta: float, V: float, A: float) -> JointProfile:
    """The fastest rest-to-rest motion of one joint over ``delta`` with ``|qd| <= V``,
    ``|qdd| <= A``.

    Parameters
    ----------
    delta : float
        Signed displacement in rad.
    V : float
        Velocity bound in rad/s, positive.
    A : float
        Acceleration bound in rad/s^2, positive.

    Returns
    -------
    JointProfile
        Case ``'a'``, ``'b'``, ``'c'`` or ``'d'`` with ``T`` and ``Ts`` by eqs. (2) and (4) of
        the exam (see the module's docstring), computed so that no intermediate overflows for
        any positive finite bounds (``Delta / V`` against ``V / A``, ``sqrt(Delta) / sqrt(A)``).

    Raises
    ------
    ValueError
        If ``delta`` is not finite, or ``V`` or ``A`` is not a positive finite number.

    Examples
    --------
    >>> V, A = np.radians(120), np.radians(160)           # joint 2 of the exam
    >>> p = min_time_profile(np.pi / 2, V, A)
    >>> p.case, round(p.T, 6), round(p.Ts, 6)
    ('b', 1.5, 0.75)
    >>> min_time_profile(-0.1, 1.0, 1.0).case
    'c'
    """
    delta = finite_scalar("delta", delta, "rad")
    V, A = _bounds(V, A)
    Delta = abs(delta)
    if Delta == 0:
        return JointProfile(delta, V, A, 0.0, 0.0, 0.0, "d")
    side = _compare_with_threshold(Delta, V, A)
    if side >= 0:
        Ts = V / A
        T = max(Delta / V + Ts, 2 * Ts)
        return JointProfile(delta, V, A, T, Ts, V, "b" if side == 0 else "a")
    root_delta, root_A = np.sqrt(Delta), np.sqrt(A)
    Ts = float(root_delta / root_A)
    return JointProfile(delta, V, A, 2 * Ts, Ts, float(min(root_delta * root_A, V)), "c")


def timed_profile(delta: float, T: float, V: float, A: float) -> JointProfile:
    """The rest-to-rest profile over ``delta`` that lasts exactly ``T``, at full acceleration ``A``
    and a lowered coast velocity ``v`` (so it stays within both bounds).

    Longer than the minimum time, the profile is none of the exam's cases a-d (they are the
    fastest profiles): its case is ``'slowed'``, a trapezoid coasting at ``v < V``.

    From ``Delta = v (T - v / A)``, the smaller root ``v = (A T - sqrt(A^2 T^2 - 4 A Delta)) / 2``
    -- written without the cancellation of that difference, and without squaring ``T``:

        v = 2 Delta / (T (1 + sqrt((1 - k)(1 + k)))),   k = Tc / T,   Tc = 2 sqrt(Delta / A),

    ``Tc`` being the triangular profile's time (at most the minimum time, so ``0 <= k <= 1``);
    ``Ts = v / A``.

    Parameters
    ----------
    delta : float
        Signed displacement in rad.
    T : float
        Duration in s, at least the minimum time of ``min_time_profile(delta, V, A)``.
    V, A : float
        Bounds in rad/s and rad/s^2.

    Raises
    ------
    ValueError
        If ``T`` is not a finite number of seconds at least the minimum time (or any argument
        is invalid).

    Examples
    --------
    >>> p = timed_profile(1.0, 3.0, V=1.0, A=2.0)
    >>> round(p.T, 6), round(p.peak_velocity, 6), p.peak_velocity <= 1.0, p.case
    (3.0, 0.354249, True, 'slowed')
    >>> round(timed_profile(1.0, 1e4, V=1.0, A=1e6).peak_velocity / 1e-4, 12)  # about Delta / T
    1.0
    """
    fastest = min_time_profile(delta, V, A)
    T = finite_scalar("T", T, "s")
    if T < fastest.T * (1 - MIN_TIME_RTOL):
        raise ValueError(f"T must be at least the minimum time {fastest.T:.6g} s, got {T!r}")
    if fastest.case == "d":
        return JointProfile(fastest.delta, fastest.V, fastest.A, T, 0.0, 0.0, "d")
    if T <= fastest.T * (1 + MIN_TIME_RTOL):
        # At the minimum time the fastest profile is the only one.
        return replace(fastest, T=T)
    V, A, Delta = fastest.V, fastest.A, abs(fastest.delta)
    k = min(2 * (np.sqrt(Delta) / np.sqrt(A)) / T, 1.0)
    v = float(2 * (Delta / T) / (1 + np.sqrt((1 - k) * (1 + k))))
    v = min(v, fastest.peak_velocity)
    return JointProfile(fastest.delta, V, A, T, v / A, float(v), SLOWED)


@dataclass(frozen=True)
class Motion:
    """A rest-to-rest motion of the three joints, each on its own profile.

    Attributes
    ----------
    q_start, q_goal : ndarray, shape (3,)
        Start and goal configurations in rad, as given. Each joint turns the shorter way round,
        so it ends at ``q_start + wrap(q_goal - q_start)``, the same angle as ``q_goal``.
    profiles : tuple of JointProfile
        One per joint.
    T : float
        Duration of the motion in s: the longest of the joints' times.
    """

    q_start: np.ndarray
    q_goal: np.ndarray
    profiles: tuple[JointProfile, ...]
    T: float

    @property
    def joint_times(self) -> np.ndarray:
        """Each joint's duration ``T_i`` in s, shape (3,)."""
        return np.array([p.T for p in self.profiles])

    @property
    def cases(self) -> tuple[str, ...]:
        """Each joint's case letter ('a' to 'd')."""
        return tuple(p.case for p in self.profiles)

    @property
    def delta(self) -> np.ndarray:
        """Signed joint displacements in rad, shape (3,)."""
        return np.array([p.delta for p in self.profiles])

    def sample(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Joint positions, velocities and accelerations at the times ``t`` (1-D, in s).

        Returns
        -------
        q, qd, qdd : ndarray, each of shape (len(t), 3)
            In rad, rad/s and rad/s^2; joints at rest before 0 and after their own end time.
        """
        t = np.atleast_1d(finite_array("t", t, "s"))
        samples = [p.sample(t) for p in self.profiles]  # three joints, each vectorised over t
        q, qd, qdd = (np.stack([s[k] for s in samples], axis=-1) for k in range(3))
        return self.q_start + q, qd, qdd

    def within_bounds(self, V, A, rtol: float = BOUNDS_RTOL) -> bool:
        """Whether every joint's peak velocity and acceleration respect ``V`` and ``A``."""
        V = positive_bounds("V", V, "rad/s", size=3)
        A = positive_bounds("A", A, "rad/s^2", size=3)
        return all(p.peak_velocity <= v * (1 + rtol) and p.acceleration <= a * (1 + rtol)
                   for p, v, a in zip(self.profiles, V, A, strict=True))


def _displacements(q_start, q_goal) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    q_start = configuration("q_start", q_start)
    q_goal = configuration("q_goal", q_goal)
    delta = wrap(wrap(q_goal) - wrap(q_start))  # each reduced first: exact for huge angles
    delta = np.where(np.abs(delta) < NO_MOTION_RAD, 0.0, delta)
    return q_start, q_goal, delta


def min_time_motion(q_start, q_goal, V, A) -> Motion:
    """Each joint on its own fastest profile (uncoordinated): ``T = max(T_i)``.

    The joints are revolute without limits, so each turns the shorter way round: its
    displacement is ``q_goal - q_start`` wrapped to (-pi, pi].

    Parameters
    ----------
    q_start, q_goal : array_like, shape (3,)
        Configurations in rad.
    V, A : float or array_like, shape (3,)
        Velocity (rad/s) and acceleration (rad/s^2) bounds per joint; a scalar serves all three.

    Examples
    --------
    >>> V, A = np.radians([90, 120, 60]), np.radians([150, 160, 240])
    >>> m = min_time_motion([0, 0, 0], np.radians([0, 90, -90]), V, A)
    >>> m.joint_times.round(4).tolist(), m.cases, round(m.T, 4)
    ([0.0, 1.5, 1.75], ('d', 'b', 'a'), 1.75)
    """
    q_start, q_goal, delta = _displacements(q_start, q_goal)
    V = positive_bounds("V", V, "rad/s", size=3)
    A = positive_bounds("A", A, "rad/s^2", size=3)
    profiles = tuple(min_time_profile(d, v, a) for d, v, a in zip(delta, V, A, strict=True))
    return Motion(q_start, q_goal, profiles, max(p.T for p in profiles))


def coordinated_motion(q_start, q_goal, V, A, T: float | None = None) -> Motion:
    """Every joint slowed (see :func:`timed_profile`) to end exactly at the common time ``T``.

    With the default ``T``, the minimum time of :func:`min_time_motion`, this is a second
    minimum-time trajectory whenever some joint has slack: the minimum-time trajectory is not
    unique.

    Parameters
    ----------
    q_start, q_goal, V, A
        As in :func:`min_time_motion`.
    T : float, optional
        Common duration in s, at least the minimum time.

    Examples
    --------
    >>> V, A = np.radians([90, 120, 60]), np.radians([150, 160, 240])
    >>> m = coordinated_motion([0, 0, 0], np.radians([53.13, -90, 36.87]), V, A)
    >>> m.joint_times.round(4).tolist(), m.within_bounds(V, A)
    ([1.5, 1.5, 1.5], True)
    """
    fastest = min_time_motion(q_start, q_goal, V, A)
    T = fastest.T if T is None else finite_scalar("T", T, "s")
    profiles = tuple(timed_profile(p.delta, T, p.V, p.A) for p in fastest.profiles)
    return Motion(fastest.q_start, fastest.q_goal, profiles, T)


def straight_line_scaling(delta, V, A) -> JointProfile:
    """The fastest time scaling ``s(t)`` (from 0 to 1) of the straight line in joint space
    ``q(t) = q_start + s(t) delta`` under the joint bounds ``|qd_i| <= V_i``, ``|qdd_i| <= A_i``.

    Along the line ``qd_i = delta_i sd`` and ``qdd_i = delta_i sdd``, so the joint bounds are
    bounds on the one scaling, the same at every point of the line (Lynch and Park, *Modern
    Robotics*, sect. 9.2):

        |sd| <= V_s = min_i V_i / |delta_i|,     |sdd| <= A_s = min_i A_i / |delta_i|

    over the joints that move, and the fastest ``s`` is the bang-coast-bang profile of a
    displacement 1 under ``V_s``, ``A_s`` (:func:`min_time_profile`):
    ``T = 1 / V_s + V_s / A_s`` if ``V_s^2 / A_s <= 1``, else ``T = 2 / sqrt(A_s)``.

    Parameters
    ----------
    delta : array_like, shape (n,)
        The joints' signed displacements in rad.
    V, A : float or array_like, shape (n,)
        Velocity (rad/s) and acceleration (rad/s^2) bounds per joint.

    Returns
    -------
    JointProfile
        The profile of ``s``: ``delta = 1``, ``V = V_s`` (1/s), ``A = A_s`` (1/s^2), its case
        a, b or c; when no joint moves, case d with ``T = 0`` (and ``V_s = A_s = inf``).

    Examples
    --------
    >>> V, A = np.radians([90, 120, 60]), np.radians([150, 160, 240])
    >>> s = straight_line_scaling(np.radians([53.13, -90, 36.87]), V, A)  # towards q_B''
    >>> round(s.V, 4), round(s.A, 4), s.case, round(s.T, 4)
    (1.3333, 1.7778, 'b', 1.5)
    >>> round(straight_line_scaling(np.radians([0, 90, -90]), V, A).T, 4)   # towards q_B'
    1.875
    """
    delta = np.abs(finite_array("delta", delta, "rad"))
    size = delta.shape[-1] if delta.ndim else 1
    V = positive_bounds("V", V, "rad/s", size=size)
    A = positive_bounds("A", A, "rad/s^2", size=size)
    moving = delta.reshape(-1) > 0
    if not moving.any():
        return JointProfile(0.0, np.inf, np.inf, 0.0, 0.0, 0.0, "d")
    d = delta.reshape(-1)[moving]
    V_s = float(np.min(np.asarray(V, dtype=float).reshape(-1)[moving] / d))
    A_s = float(np.min(np.asarray(A, dtype=float).reshape(-1)[moving] / d))
    return min_time_profile(1.0, V_s, A_s)


def straight_line_motion(q_start, q_goal, V, A, T: float | None = None) -> Motion:
    """The straight line in joint space from ``q_start`` to ``q_goal``, every joint on the one
    time scaling ``s(t)`` of :func:`straight_line_scaling` (or that scaling slowed to last ``T``):
    ``q(t) = q_start + s(t) delta``.

    Joint ``i`` then moves ``delta_i s(t)``: its ramps last as long as every other joint's, at
    ``|delta_i| A_s`` (the full ``A_i`` only for the joint that limits ``A_s``), and it coasts at
    ``|delta_i| V_s``. Its case is its own fastest one when the line takes exactly its minimum
    time, else ``'slowed'``. ``T`` of the line is at least :func:`min_time_motion`'s, with equality
    when the joint that sets the uncoordinated time also limits both ``V_s`` and ``A_s``.

    Parameters
    ----------
    q_start, q_goal, V, A
        As in :func:`min_time_motion` (each joint turns the shorter way round).
    T : float, optional
        The duration in s, at least the line's minimum time; by default that minimum.

    Examples
    --------
    >>> V, A = np.radians([90, 120, 60]), np.radians([150, 160, 240])
    >>> line = straight_line_motion([0, 0, 0], np.radians([53.13, -90, 36.87]), V, A)
    >>> round(line.T, 4), line.cases, [round(p.Ts, 4) for p in line.profiles]
    (1.5, ('slowed', 'b', 'slowed'), [0.75, 0.75, 0.75])
    >>> q, _, _ = line.sample([0.3, 0.9])
    >>> (q / np.radians([53.13, -90, 36.87])).round(6).tolist()   # the same fraction s(t)
    [[0.08, 0.08, 0.08], [0.68, 0.68, 0.68]]
    """
    q_start, q_goal, delta = _displacements(q_start, q_goal)
    V = positive_bounds("V", V, "rad/s", size=3)
    A = positive_bounds("A", A, "rad/s^2", size=3)
    s = straight_line_scaling(delta, V, A)
    if T is not None:
        T = finite_scalar("T", T, "s")
        if s.case == "d":
            s = replace(s, T=T) if T >= 0 else s
        else:
            s = timed_profile(1.0, T, s.V, s.A)
    profiles = []
    for d, v, a in zip(delta, V, A, strict=True):
        if d == 0 or s.case == "d":
            profiles.append(JointProfile(float(d), float(v), float(a), s.T, 0.0, 0.0, "d"))
            continue
        fastest = min_time_profile(d, v, a)
        own = s.T <= fastest.T * (1 + MIN_TIME_RTOL)
        profiles.append(JointProfile(
            float(d), float(v), float(a), s.T, s.Ts, abs(d) * s.peak_velocity,
            fastest.case if own else SLOWED, ramp_acceleration=abs(d) * s.acceleration))
    return Motion(q_start, q_goal, tuple(profiles), s.T)


def displacement_fractions(motion: Motion, t) -> np.ndarray:
    """How far each joint has got along its own displacement at the times ``t`` (s): ``(q_i(t) -
    q_start_i) / delta_i``, from 0 to 1 (``nan`` for a joint that does not move).

    The motion's path is the straight line of joint space exactly when the moving joints'
    fractions are equal at every instant (one time scaling ``s(t)`` for all).

    Returns
    -------
    ndarray, shape (len(t), 3)

    Examples
    --------
    >>> V, A = np.radians([90, 120, 60]), np.radians([150, 160, 240])
    >>> m = coordinated_motion([0, 0, 0], np.radians([53.13, -90, 36.87]), V, A)
    >>> displacement_fractions(m, [0.3]).round(3).tolist()    # joint 3 is far ahead
    [[0.127, 0.08, 0.176]]
    """
    q, _, _ = motion.sample(t)
    delta = motion.delta
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(delta != 0, (q - motion.q_start) / np.where(delta != 0, delta, 1.0),
                        np.nan)
