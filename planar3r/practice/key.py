"""The answer key of a practice exam: the names students answer with, their units, and the
correct values computed by the package."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from ..core.angles import wrap
from ..core.manipulability import derivatives_of_squared, manipulability_squared
from ..core.planning import RestToRestPlan
from ..core.tolerances import GRID_END_RAD
from ..exam import GRID_STEP, DataError, ExamData, answers

#: The reach ``l1 + l2 + l3`` of the exam's arm, m.
EXAM_REACH_M = 1.75

#: Radii and interval ends are right to within this per metre of the arm's reach
#: ``l1 + l2 + l3`` (:func:`length_tol`): 1.75 mm for the exam's arm, at least 0.85 mm for a
#: variant's (so a length to the millimetre is always right), and a millimetre arm and a
#: kilometre arm are judged alike.
LENGTH_TOL_M = 1e-3

#: The precision the question asks of ``H_max``: this many significant digits. A value is right
#: when it is ``H*`` to them, rounded or cut (the exam's 0.79 for 0.7955, or 0.80; only 0.82 for
#: 0.8202): :func:`~planar3r.practice.values.same_to_digits`.
H_MAX_DIGITS = 2

#: One unit of the second significant digit of the exam's ``H*``, in m^2 (:func:`area_tol` for
#: any arm): the precision the question asks, in m^2 (no longer a tolerance of ``H_max`` or
#: ``q_max``: see :data:`H_MAX_DIGITS` and :func:`grid_miss`).
AREA_TOL_M2 = 1e-2

#: Angles are right to within this, modulo 360 deg, in deg.
ANGLE_TOL_DEG = 0.5

#: ``T`` is right to within this, in s.
T_TOL_S = 1e-3

#: The tag of the cells that hold the answers (``NAME = ...``), and of those that check them.
ANSWER_TAG = "answer"
CHECK_TAG = "check"

#: The name of the exam's data in a practice notebook (given to :func:`check`).
EXAM_VARIABLE = "my_exam"


class Answer(NamedTuple):
    """What one answer is, for the notebook and for the checker.

    ``form`` is what a value of the wrong kind hears was expected, so it holds no number (it
    could be a correct value); ``note`` completes it in the notebook; ``comment`` follows
    ``NAME = ...`` in the answer cell.
    """

    what: str
    unit: str
    form: str
    comment: str
    note: str = ""


#: Every answer of a practice exam, in the order of the exam. The notebook's table, its answer
#: cells' comments and the checker's "expected ..." all come from here.
ANSWERS: dict[str, Answer] = {
    "r1": Answer("inner radius of the primary workspace", "m", "a number",
                 "inner radius of the primary workspace"),
    "R1": Answer("outer radius of the primary workspace", "m", "a number",
                 "outer radius of the primary workspace"),
    "secondary": Answer("the secondary workspace, as the distances ρ from the base it holds", "m",
                        "a list of (lo, hi) intervals of ρ", "a list of (lo, hi) intervals of ρ; "
                        "a disk is (0, hi), empty is []", "a disk is (0, hi), empty is []; a "
                        "single point or circle r is (r, r) or just r, so [0, 1] is two such "
                        "pieces and [(0, 1)] one interval"),
    "singular": Answer("every singular configuration", "deg", "a list of (q2, q3) pairs",
                       "a list of (q2, q3) pairs"),
    "H_max": Answer("the maximum H* of the manipulability index H, to two significant digits",
                    "m²", "a number", "the maximum of H, to two significant digits"),
    "q_max": Answer("a configuration where H = H* (either of the two)", "deg", "a pair (q2, q3)",
                    "a pair (q2, q3) where H = H_max"),
    "T": Answer("the minimum time of the rest-to-rest motion", "s", "a number",
                "the minimum time"),
    "q_goal": Answer("the goal configuration that the minimum-time motion reaches", "deg",
                     "a triple (q1, q2, q3)", "a triple (q1, q2, q3): the goal configuration"),
}

#: The answer names, in the order of the exam.
NAMES = tuple(ANSWERS)


class Question(NamedTuple):
    """One question of a practice notebook: its heading, its text, and the answers it asks."""

    title: str
    text: str
    names: tuple[str, ...]


#: The questions of a practice notebook, with their place in the exam's statement.
QUESTIONS = (
    Question("primary workspace",
             "Exercise 1, question 1: the radii of the primary workspace, the annulus (or disk) "
             "of the points the end-effector reaches with at least one orientation.",
             ("r1", "R1")),
    Question("secondary workspace",
             "Exercise 1, question 2: the secondary workspace, the points reached with every "
             "orientation φ. It is a union of annuli around the base: give the intervals of the "
             "distance ρ = √(x² + y²) it holds, outwards.",
             ("secondary",)),
    Question("singular configurations",
             "Exercise 1, question 3: every configuration where the 2×3 Jacobian J(q) loses rank. "
             "They do not depend on q1: give the pairs (q2, q3), each once (angles modulo a full "
             "turn, in any order).",
             ("singular",)),
    Question("maximum manipulability",
             "The bonus exercise: the maximum H* of H = √det(J Jᵀ) over all configurations, to "
             "two significant digits (at least approximately, as the exam asks: H* rounded or "
             "cut to two digits is right, a wrong second digit is not), and a configuration "
             f"(q2, q3) where it is reached (either of the two; the best point of a grid of step "
             f"{GRID_STEP:g} rad will do, or any point where H is as close to H* as that can be).",
             ("H_max", "q_max")),
    Question("minimum time",
             "Exercise 2, question 1: the minimum time T of the rest-to-rest motion from r_A to "
             "r_B (joints not coordinated, each turning the shorter way round), and the goal "
             "configuration (q1, q2, q3) that the fastest motion ends in.",
             ("T", "q_goal")),
)


# --- the answer key ---------------------------------------------------------------------------


@dataclass(frozen=True)
class PracticeKey:
    """The answers of one practice exam, in the units of the notebook.

    Attributes
    ----------
    r1, R1 : float
        Radii of the primary workspace in m.
    secondary : tuple of (float, float)
        The secondary workspace as intervals ``(lo, hi)`` of ``rho`` in m, outwards.
    singular : tuple of (float, float)
        The singular ``(q2, q3)`` in deg.
    H_max : float
        The maximum manipulability in m^2.
    q_max : (float, float)
        One maximiser ``(q2, q3)`` in deg (the one with ``q2 > 0``).
    T : float
        The minimum time in s.
    q_goal : (float, float, float)
        The goal configuration of the fastest candidate, in deg, each in (-180, 180].
    """

    r1: float
    R1: float
    secondary: tuple[tuple[float, float], ...]
    singular: tuple[tuple[float, float], ...]
    H_max: float
    q_max: tuple[float, float]
    T: float
    q_goal: tuple[float, float, float]

    def as_json(self) -> dict[str, Any]:
        """The answers as JSON-ready data: numbers, and lists for the pairs and intervals.

        >>> from planar3r.exam import EXAM
        >>> answer_key(EXAM).as_json()["secondary"]
        [[0.75, 1.25]]
        """
        return {
            "r1": self.r1, "R1": self.R1,
            "secondary": [list(piece) for piece in self.secondary],
            "singular": [list(pair) for pair in self.singular],
            "H_max": self.H_max, "q_max": list(self.q_max),
            "T": self.T, "q_goal": list(self.q_goal),
        }

    def answers(self) -> dict[str, Any]:
        """The answers as a student writes them: ``{name: value}``, pairs as tuples."""
        return {name: getattr(self, name) for name in NAMES}


#: Significant digits kept in the key, relative to the quantity's scale (the arm's reach for a
#: length): round-off below this (a radius of 1e-16 m for a zero one, 0.4 m printed
#: 0.4000000000000001) is left out, far below every tolerance.
KEY_DECIMALS = 12


def _clean(x: float, scale: float = 1.0) -> float:
    """``x`` to :data:`KEY_DECIMALS` significant digits, 0 when below ``10^-12 scale`` (and no
    ``-0.0``)."""
    x = float(x)
    if abs(x) <= 10.0 ** -KEY_DECIMALS * abs(scale):
        return 0.0
    return float(f"{x:.{KEY_DECIMALS}g}") + 0.0


def _deg(angles) -> tuple[float, ...]:
    """Radians to degrees in (-180, 180], as a tuple of clean floats."""
    return tuple(_clean(a, 180.0) for a in np.degrees(wrap(np.asarray(angles, dtype=float))))


def _deg_pair(angles) -> tuple[float, float]:
    """A pair ``(q2, q3)`` in rad, in degrees as :func:`_deg` gives them."""
    q2, q3 = _deg(angles)
    return q2, q3


def _deg_configuration(angles) -> tuple[float, float, float]:
    """A configuration ``(q1, q2, q3)`` in rad, in degrees as :func:`_deg` gives them."""
    q1, q2, q3 = _deg(angles)
    return q1, q2, q3


def length_tol(data: ExamData) -> float:
    """The length tolerance of ``data``'s arm, m: :data:`LENGTH_TOL_M` per metre of its reach.

    >>> from planar3r.exam import EXAM
    >>> round(length_tol(EXAM), 9)
    0.00175
    """
    return LENGTH_TOL_M * sum(data.lengths_m)


def area_tol(h_max: float) -> float:
    """One unit of the last of :data:`H_MAX_DIGITS` significant digits of ``h_max`` (m^2).

    >>> area_tol(0.7955), area_tol(7.955e-7)
    (0.01, 1e-08)
    """
    exponent = math.floor(math.log10(h_max)) - (H_MAX_DIGITS - 1)
    return float(f"1e{exponent}")


def _grid_axis(step: float) -> np.ndarray:
    """The exam's grid axis ``-pi, -pi + step, ...`` up to ``pi``, rad (as
    :func:`~planar3r.core.manipulability.manipulability_grid` lays it)."""
    q = np.arange(-np.pi, np.pi + step / 2, step)
    return q[q <= np.pi + GRID_END_RAD]


def _lattice_around(lengths: tuple[float, float, float], q_star: np.ndarray, h_star: float
                    ) -> tuple[np.ndarray, np.ndarray, int]:
    """``K``, the Hessian of ``-H`` at the maximiser ``q_star`` (rad), its eigenvalues, and how
    many grid steps around ``q_star`` the best point of any grid can lie (in each angle).

    Near ``q*``, ``H ~ H* - d^T K d / 2``: a grid point ``d`` away is better than another when
    it is nearer in the metric of ``K``. The point of a grid nearest ``q*`` in that metric is no
    farther (in that metric) than the corner of ``q*``'s cell, so at most
    ``sqrt(2 k_max / k_min)`` steps away in plain distance."""
    _, _, hessian = derivatives_of_squared(*lengths, *q_star)
    # H = sqrt(H^2) and grad H^2 = 0 there; no curvature to speak of where H* is not positive
    K = -hessian / (2 * h_star) if h_star > 0 else np.zeros((2, 2))
    k_min, k_max = np.linalg.eigvalsh(K)
    reach = math.sqrt(2 * k_max / k_min) if k_min > 0 else 8.0
    return K, np.array([k_min, k_max]), int(math.ceil(min(reach, 8.0))) + 1


#: How :func:`grid_miss` samples the placements of a grid: ``n x n`` over one cell; then, from
#: the quadratic model's deepest holes (or, without a model, the worst sample), this many
#: rounds of a 9 x 9 grid around the worst so far, each a quarter as wide as the one before;
#: and by how much it widens what it found (relative), for what the sampling left out.
MISS_SAMPLES, MISS_ROUNDS, MISS_MARGIN = 12, 4, 0.01


#: A circle's lattice points on its rim, to round-off (relative): the points a vertex is the
#: centre of are as far from it as the radius, to a few ulps of the sums that give it.
_ROUND_OFF = 64 * float(np.finfo(float).eps)


def _deep_holes(M: np.ndarray, reach: int) -> list[np.ndarray]:
    """The placements ``u`` (in steps) farthest from every grid point in the metric ``M``: the
    Voronoi vertices of the integer lattice, each the centre of a circle through the origin and
    two lattice points with no lattice point inside; the deepest first."""
    n = np.arange(-reach, reach + 1, dtype=float)
    points = np.stack(np.meshgrid(n, n, indexing="ij"), axis=-1).reshape(-1, 2)
    points = points[np.any(points != 0, axis=1)]
    near = points[np.argsort(np.einsum("ki,ij,kj->k", points, M, points))[:12]]
    i, j = np.triu_indices(len(near), 1)
    a, b = near[i], near[j]  # the circles through the origin, a and b: centre c with
    system = np.stack([a @ M, b @ M], axis=1)  # 2 a.M c = a.M a, 2 b.M c = b.M b
    rhs = np.stack([np.einsum("ki,ij,kj->k", a, M, a), np.einsum("ki,ij,kj->k", b, M, b)],
                   axis=1) / 2
    solvable = np.abs(np.linalg.det(system)) > _ROUND_OFF * np.abs(system).sum(axis=(1, 2)) ** 2
    c = np.linalg.solve(system[solvable], rhs[solvable][..., None])[..., 0]
    r2 = np.einsum("ki,ij,kj->k", c, M, c)
    gaps = points[None, :, :] - c[:, None, :]
    empty = np.einsum("pki,ij,pkj->pk", gaps, M, gaps).min(axis=1) >= r2 * (1 - _ROUND_OFF)
    order = np.argsort(-r2[empty])
    return [np.mod(centre, 1.0) for centre in c[empty][order][:2]]


@functools.lru_cache(maxsize=1024)
def _grid_miss(lengths: tuple[float, float, float], q_star: tuple[float, float], h_star: float,
               step: float) -> float:
    q = np.array(q_star)
    K, _, reach = _lattice_around(lengths, q, h_star)
    n = np.arange(-reach, reach + 1, dtype=float)
    n2, n3 = (a.ravel() for a in np.meshgrid(n, n, indexing="ij"))

    def model(u: np.ndarray, m2: np.ndarray, m3: np.ndarray):
        d2, d3 = step * (u[:, :1] + m2), step * (u[:, 1:] + m3)
        return K[0, 0] * d2 * d2 + 2 * K[0, 1] * d2 * d3 + K[1, 1] * d3 * d3, d2, d3

    def miss(u: np.ndarray, m2: np.ndarray = n2, m3: np.ndarray = n3) -> np.ndarray:
        # the grid placed u steps (in [0, 1)^2) off q*: its points q* + step (u + n)
        cost, d2, d3 = model(u, m2, m3)
        near = np.argpartition(cost, 5, axis=1)[:, :6]  # the six nearest in K's metric
        d2, d3 = np.take_along_axis(d2, near, axis=1), np.take_along_axis(d3, near, axis=1)
        H = np.sqrt(manipulability_squared(*lengths, q[0] + d2, q[1] + d3))
        return h_star - H.max(axis=1)  # H itself, not the model: its third-order terms too

    def square(centre: np.ndarray, half: float, k: int) -> np.ndarray:
        s = np.linspace(-half, half, k)
        return centre + np.stack(np.meshgrid(s, s, indexing="ij"), axis=-1).reshape(-1, 2)

    def refined(at: np.ndarray, half: float) -> float:
        # around ``at`` the best grid point is one of the few nearest it: those alone
        nearest = np.argsort(model(at[None], n2, n3)[0][0])[:16]
        m2, m3 = n2[nearest], n3[nearest]
        worst = float(miss(at[None], m2, m3)[0])
        for _ in range(MISS_ROUNDS):
            placements = square(at, half, 9)
            misses = miss(placements, m2, m3)
            if misses.max() > worst:
                worst, at = float(misses.max()), placements[np.argmax(misses)]
            half /= 4
        return worst

    placements = square(np.array([0.5, 0.5]), 0.5 - 0.5 / MISS_SAMPLES, MISS_SAMPLES)
    misses = miss(placements)
    worst, at = float(misses.max()), placements[np.argmax(misses)]
    holes = _deep_holes(step * step * K, reach) if np.all(np.isfinite(K)) and \
        np.linalg.eigvalsh(K)[0] > 0 else []
    for start in holes or [at]:  # where the model's worst is (or, without one, the samples')
        worst = max(worst, refined(start, 1.0 / MISS_SAMPLES))
    return max(worst, 0.0) * (1 + MISS_MARGIN)


def grid_miss(data: ExamData, q_star_deg: tuple[float, float], h_star: float,
              step: float = GRID_STEP) -> float:
    """The most by which the best point of a grid of step ``step`` can fall short of ``H*``, for
    ``data``'s arm, m^2: a ``q_max`` where ``H`` is within this of ``H*`` is what the exam's
    method (``H`` on ``-pi:0.02:pi``, its best point) can give.

    Where the maximiser falls in a cell of the exam's grid depends on the arm, so the answer
    is the worst over every placement of the grid: placed ``u`` steps off the maximiser ``q*``
    (``u`` in [0, 1)^2), the grid's best point near it is the best of ``q* + step (u + n)``
    over ``n`` in Z^2, and falls short by ``H* - max_n H(q* + step (u + n))``; this is its
    maximum over ``u``, evaluated with ``H`` itself. Evaluated, not derived from the curvature
    alone: the curvature of ``H`` at ``q*`` (the Hessian ``K`` of ``-H``) says which grid
    points can be the best one (the few nearest ``q*`` in ``K``'s metric, at most
    ``sqrt(2 k_max / k_min)`` steps away) and its quadratic model ``d^T K d / 2`` would give the
    grid's covering radius in that metric; but the worst placement is a corner where two or
    three grid points tie, and there the third-order terms the model leaves out move the
    answer by up to about 1 % for the drawn variants. The placements are sampled (a
    :data:`MISS_SAMPLES`-square over the cell, then :data:`MISS_ROUNDS` rounds of refinement
    around the worst) and the worst found widened by :data:`MISS_MARGIN` for what sampling
    leaves out. About 3.5e-5 m^2 for the exam's arm: far below a unit of ``H*``'s second
    digit, so a point a few degrees from the maximiser is wrong.

    Parameters
    ----------
    data : ExamData
        The exam (its link lengths).
    q_star_deg : (float, float)
        A maximiser ``(q2*, q3*)`` in deg.
    h_star : float
        ``H*`` in m^2.
    step : float
        The grid's step in rad (the exam's 0.02).

    Examples
    --------
    >>> from planar3r.exam import EXAM
    >>> round(grid_miss(EXAM, (84.2373076, 14.1721002), 0.79553708376) * 1e5, 1)
    3.5
    """
    q = tuple(float(v) for v in np.radians(q_star_deg))
    return _grid_miss(tuple(float(v) for v in data.lengths_m), q, float(h_star), float(step))


def exam_grid_best(data: ExamData, q_star_deg: tuple[float, float],
                   step: float = GRID_STEP) -> tuple[float, float]:
    """The best point (deg) of the exam's own grid ``-pi:step:pi`` near the maximiser
    ``q_star_deg`` (deg): what the exam's method gives there.

    >>> from planar3r.exam import EXAM
    >>> [round(v, 4) for v in exam_grid_best(EXAM, (84.2373076, 14.1721002))]
    [84.7065, 13.6597]
    """
    axis = _grid_axis(step)
    q = np.radians(np.asarray(q_star_deg, dtype=float))
    h_star = float(np.sqrt(manipulability_squared(*data.lengths_m, *q)))
    _, _, reach = _lattice_around(data.lengths_m, q, h_star)
    near = []
    for angle in q:
        k = int(np.argmin(np.abs(np.mod(axis - angle + np.pi, 2 * np.pi) - np.pi)))
        near.append(axis[np.arange(k - reach, k + reach + 1) % len(axis)])
    H2 = manipulability_squared(*data.lengths_m, near[0][:, None], near[1][None, :])
    i, j = np.unravel_index(np.argmax(H2), H2.shape)
    return _deg_pair((near[0][i], near[1][j]))


@dataclass(frozen=True)
class Truth:
    """What the checker needs: the key, both maximisers and the exam grid's best point near
    each (in deg), what that grid can miss ``H*`` by (:func:`grid_miss`), the candidate
    motions, and the tolerances of this arm."""

    data: ExamData
    key: PracticeKey
    maximisers: tuple[tuple[float, float], ...]
    plan: RestToRestPlan
    grid_maximiser: tuple[float, float] = (0.0, 0.0)
    length_tol: float = LENGTH_TOL_M
    area_tol: float = AREA_TOL_M2
    grid_points: tuple[tuple[float, float], ...] = ()
    grid_miss: float = 0.0


def _with_the_grid(data: ExamData, key: PracticeKey, maximisers, plan: RestToRestPlan,
                   grid_maximiser: tuple[float, float]) -> Truth:
    grid_points = tuple(exam_grid_best(data, m) for m in maximisers)
    return Truth(data, key, maximisers, plan, grid_maximiser, length_tol(data),
                 area_tol(key.H_max), grid_points, grid_miss(data, maximisers[0], key.H_max))


@functools.lru_cache(maxsize=64)
def truth_of(data: ExamData) -> Truth:
    """The :class:`Truth` of the exam ``data``: its key, maximisers, plan and tolerances (cached:
    a class's notebooks share their exams' truths)."""
    arm = data.arm
    ((r1, R1),) = arm.primary_workspace().annuli
    size = sum(data.lengths_m)
    secondary = tuple((_clean(lo, size), _clean(hi, size))
                      for lo, hi in arm.secondary_workspace().annuli)
    singular = tuple(_deg_pair(pair) for pair in arm.singular_configurations())
    best_h = arm.max_manipulability(step=GRID_STEP)
    maximisers = tuple(_deg_pair(q) for q in best_h.configurations)
    plan = data.plan()
    for option, r in (("start", data.r_start), ("goal", data.r_goal)):
        reach = answers.reachability(*data.lengths_m, *r)
        if not reach.reachable:
            raise DataError(option, f"the pose is {reach.reason}")
    best = plan.best
    if best is None:  # reachable, yet no inverse-kinematics solution (at the reach's edge)
        raise DataError("start" if len(plan.q_start_solutions) == 0 else "goal",
                        "the pose is out of reach")
    key = PracticeKey(_clean(r1, size), _clean(R1, size), secondary, singular,
                      _clean(best_h.value, size**2), maximisers[0], _clean(best.T, best.T),
                      _deg_configuration(best.q_goal))
    return _with_the_grid(data, key, maximisers, plan, _deg_pair(best_h.grid_configuration))


def truth_from_key(data: ExamData, key: dict[str, Any]) -> Truth:
    """What the checker needs for ``data``, its answers taken from ``key`` (a row of a roster's
    ``key.csv``, as :meth:`PracticeKey.as_json` writes it) instead of computed again: grading a
    class costs the candidate motions and the grid's miss only (the exam grid's best points are
    found around the key's maximiser)."""
    plan = data.plan()
    if not plan.reachable:
        raise DataError("goal", "the pose is out of reach")
    q2, q3 = (float(v) for v in key["q_max"])
    g1, g2, g3 = (float(v) for v in key["q_goal"])
    as_key = PracticeKey(float(key["r1"]), float(key["R1"]),
                         tuple((float(a), float(b)) for a, b in key["secondary"]),
                         tuple((float(a), float(b)) for a, b in key["singular"]),
                         float(key["H_max"]), (q2, q3), float(key["T"]),
                         (g1, g2, g3))
    if not (math.isfinite(as_key.H_max) and as_key.H_max > 0):
        raise ValueError("H_max")
    maximisers = ((q2, q3), (_clean(-q2, 180.0), _clean(-q3, 180.0)))
    return _with_the_grid(data, as_key, maximisers, plan, (q2, q3))


def answer_key(data: ExamData) -> PracticeKey:
    """The answers of the practice exam for ``data``, computed by the package.

    Parameters
    ----------
    data : ExamData
        A variant whose poses are reachable.

    Returns
    -------
    PracticeKey
        ``r1, R1`` (m) from :meth:`Planar3R.primary_workspace`, ``secondary`` (m) from
        :meth:`Planar3R.secondary_workspace`, ``singular`` (deg) from
        :meth:`Planar3R.singular_configurations`, ``H_max`` (m^2) and ``q_max`` (deg) from
        :meth:`Planar3R.max_manipulability` on the exam's grid, ``T`` (s) and ``q_goal`` (deg)
        from the best candidate of :meth:`ExamData.plan`.

    Raises
    ------
    DataError
        If the start or the goal pose is out of reach.

    Examples
    --------
    >>> from planar3r.exam import EXAM
    >>> key = answer_key(EXAM)
    >>> key.r1, round(key.H_max, 4), [round(q, 2) for q in key.q_goal]
    (0.25, 0.7955, [53.13, -90.0, 36.87])
    """
    return truth_of(data).key


def worked_solution(data: ExamData) -> None:
    """Show the worked solution of the exam ``data`` (what ``planar3r practice --seed N --key
    --markdown`` prints): rendered as Markdown in a notebook, printed elsewhere.

    A practice notebook tells a student practising alone to run
    ``from planar3r.practice import worked_solution; worked_solution(my_exam)``: a call that
    works in the notebook's own kernel, with no command on a PATH.
    """
    from ..exam.solution import build_solution, solution_markdown

    text = solution_markdown(build_solution(data))
    try:
        from IPython import get_ipython
        from IPython.display import Markdown, display
    except ImportError:  # pragma: no cover -- IPython comes with Jupyter
        print(text, end="")
        return
    if get_ipython() is None:
        print(text, end="")
    else:
        display(Markdown(text))
