"""The whole solution of one variant of the exam, as plain data -- and as Markdown.

An instructor states a variant in the exam's units (:class:`planar3r.exam.ExamData`);
:func:`build_solution` answers every question of the exam with the ``planar3r`` functions and
returns plain data that :func:`json.dumps` writes as it is; :func:`solution_markdown` prints it
as a solution sheet, in the exam's order.

>>> from planar3r import exam
>>> data = exam.ExamData(exam.LENGTHS, (1.75, 0, 0), (1.25, 0.5, 0), (90, 120, 60), (150, 160, 240))
>>> sol = build_solution(data)
>>> sol["primary_workspace_m"], sol["secondary_workspace_m"], sol["T_s"]
([[0.25, 1.75]], [[0.75, 1.25]], 1.5)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .angles import wrap
from .exam import GRID_STEP, DataError, ExamData
from .trajectory import Motion

#: Two joint times closer than this (s) count as equal: for ties between candidates and for the
#: joints that finish exactly at ``T`` (no slack).
TIME_TOL_S = 1e-9

#: What each case letter of the exam means, for the solution sheet.
CASE_MEANING = {
    "a": "Delta > V^2/A: accelerate at A, coast at V, decelerate at A; T = Delta/V + V/A",
    "b": "Delta = V^2/A: bang-bang, V reached only at mid-time; T = 2 V/A",
    "c": "Delta < V^2/A: triangular, peak sqrt(Delta A) < V at mid-time; T = 2 sqrt(Delta/A)",
    "d": "Delta = 0: the joint does not move; T = 0",
}


def check_reachable(data: ExamData) -> None:
    """Raise :class:`DataError` (option ``'start'`` or ``'goal'``) for a pose out of reach.

    A pose ``(x, y, phi)`` is reachable iff its wrist point ``(x - l3 cos phi, y - l3 sin phi)``
    lies in the two-link sub-arm's annulus ``[|l1 - l2|, l1 + l2]`` around the base.
    """
    arm = data.arm
    ra, Ra = abs(arm.l1 - arm.l2), arm.l1 + arm.l2
    for option, pose, r in (("start", data.start, data.r_start), ("goal", data.goal, data.r_goal)):
        if len(arm.ik(*r)):
            continue
        wrist = math.hypot(r[0] - arm.l3 * math.cos(r[2]), r[1] - arm.l3 * math.sin(r[2]))
        x, y, phi = (_fmt(v, 4) for v in pose)
        raise DataError(option, (
            f"pose (x={x} m, y={y} m, phi={phi} deg) is out of reach: its wrist point "
            f"(x - l3 cos phi, y - l3 sin phi) is {_fmt(wrist, 4)} m from the base, but links "
            f"l1, l2 reach only {_fmt(ra, 4)} to {_fmt(Ra, 4)} m from it; choose x, y, phi that "
            f"put the wrist in that range"))


def _deg(a) -> Any:
    """Radians to degrees as plain floats (lists for arrays), ``-0.0`` turned into ``0.0``."""
    d = np.degrees(np.asarray(a, dtype=float)) + 0.0
    return d.tolist()


def _annuli(region) -> list[list[float]]:
    return [[float(inner), float(outer)] for inner, outer in region.annuli]


def _primes(n: int) -> list[str]:
    return [""] if n == 1 else ["'" * (k + 1) for k in range(n)]


def _candidate(motion: Motion, label: str, i: int, j: int, data: ExamData) -> dict[str, Any]:
    threshold = data.V**2 / data.A  # rad: Delta at which the coast phase vanishes (case b)
    return {
        "label": label,
        "start_solution": i,
        "goal_solution": j,
        "q_start_deg": _deg(motion.q_start),
        "q_goal_deg": _deg(motion.q_goal),
        "delta_deg": _deg(motion.delta),
        "case_b_displacement_deg": _deg(threshold),
        "cases": list(motion.cases),
        "accel_times_s": [p.Ts for p in motion.profiles],
        "peak_velocity_deg_s": _deg([p.peak_velocity for p in motion.profiles]),
        "joint_times_s": motion.joint_times.tolist(),
        "T_s": float(motion.T),
    }


def _uniqueness(candidates: list[dict], best: int) -> tuple[bool, str]:
    """Whether the minimum-time trajectory is unique, and why (one sentence or two)."""
    T = candidates[best]["T_s"]
    ties = [c["label"] for k, c in enumerate(candidates)
            if k != best and abs(c["T_s"] - T) <= TIME_TOL_S]
    if T <= TIME_TOL_S:
        return True, "Unique: the goal configuration is the start one, no motion is needed."
    chosen = candidates[best]
    slack = [k + 1 for k, t in enumerate(chosen["joint_times_s"]) if t < T - TIME_TOL_S]
    half_turn = [k + 1 for k, d in enumerate(chosen["delta_deg"]) if abs(abs(d) - 180) < 1e-9]
    reasons = []
    if ties:
        others = " and ".join(ties)
        reasons.append(f"the motion {others} reaches another goal configuration in the same "
                       f"time T")
    if slack:
        one = len(slack) == 1
        reasons.append(
            f"{_joints(slack)} of {chosen['label']} finish{'es' if one else ''} before T, so "
            f"{'it' if one else 'they'} can move more slowly or with some extra motion and still "
            f"stop at {'its' if one else 'their'} goal by T: infinitely many trajectories take "
            f"the minimum time (for instance all joints coordinated to end together at T)")
    if half_turn:
        one = len(half_turn) == 1
        reasons.append(f"{_joints(half_turn)} turn{'s' if one else ''} by 180 deg, which takes "
                       f"the same time either way round")
    if reasons:
        return False, "Not unique: " + "; ".join(reasons) + "."
    return True, ("Unique: every joint needs exactly T, and each joint's bang-coast-bang "
                  "(or bang-bang) profile is its only fastest rest-to-rest motion.")


def build_solution(data: ExamData) -> dict[str, Any]:
    """Solve every question of the exam for ``data``; return the answers as plain data.

    Parameters
    ----------
    data : ExamData

    Returns
    -------
    dict
        JSON-ready, units in the key names, angles in degrees, full precision:

        - ``data``: the input, :meth:`ExamData.as_dict`;
        - ``primary_workspace_m``, ``secondary_workspace_m``, ``auxiliary_workspace_m``: lists of
          ``[inner, outer]`` radii (an empty list for an empty region), and the matching
          ``*_shape`` ('annulus', 'disk', 'disk + annulus', 'empty', ...);
        - ``singular_configurations_deg``: the ``[q2, q3]`` pairs with ``H = 0``;
        - ``max_manipulability``: ``{"H": H*, "q2_q3_deg": [[q2*, q3*], [-q2*, -q3*]],
          "accuracy": ..., "grid_step_rad": ..., "grid_H": ..., "grid_q2_q3_deg": [...]}``;
        - ``ik_start_deg``, ``ik_goal_deg``: the inverse-kinematics solutions;
        - ``candidates``: one per pair of solutions, with ``q_start_deg``, ``q_goal_deg``,
          ``delta_deg``, ``cases``, ``accel_times_s``, ``peak_velocity_deg_s``,
          ``joint_times_s``, ``T_s``, a ``label`` such as ``"A -> B''"``;
        - ``best_candidate`` (index), ``T_s``, ``q_start_deg`` and ``q_goal_deg`` of the best;
        - ``unique`` (bool) and ``uniqueness`` (the reason, a sentence).

    Raises
    ------
    DataError
        If the start or the goal pose is out of reach.

    Examples
    --------
    >>> from planar3r import exam
    >>> data = ExamData(exam.LENGTHS, (1.75, 0, 0), (1.25, 0.5, 0), (90, 120, 60),
    ...                 (150, 160, 240))
    >>> sol = build_solution(data)
    >>> [(c["label"], round(c["T_s"], 4), c["cases"]) for c in sol["candidates"]]
    [("A -> B'", 1.75, ['d', 'b', 'a']), ("A -> B''", 1.5, ['c', 'b', 'a'])]
    >>> [round(q, 2) for q in sol["q_goal_deg"]], sol["unique"]
    ([53.13, -90.0, 36.87], False)
    """
    check_reachable(data)
    arm = data.arm
    primary, secondary = arm.primary_workspace(), arm.secondary_workspace()
    auxiliary = arm.auxiliary_workspace()
    best_h = arm.max_manipulability(step=GRID_STEP)  # the exam's grid, then refined
    plan = data.plan()
    n_goal = len(plan.q_goal_solutions)
    start_names = _primes(len(plan.q_start_solutions))
    goal_names = _primes(n_goal)
    candidates = [
        _candidate(m, f"A{start_names[k // n_goal]} -> B{goal_names[k % n_goal]}",
                   k // n_goal, k % n_goal, data)
        for k, m in enumerate(plan.candidates)
    ]
    best = next(k for k, m in enumerate(plan.candidates) if m is plan.best)
    unique, why = _uniqueness(candidates, best)
    return {
        "data": data.as_dict(),
        "primary_workspace_m": _annuli(primary),
        "primary_workspace_shape": primary.describe(),
        "secondary_workspace_m": _annuli(secondary),
        "secondary_workspace_shape": secondary.describe(),
        "auxiliary_workspace_m": _annuli(auxiliary),
        "auxiliary_workspace_shape": auxiliary.describe(),
        "singular_configurations_deg": _deg(arm.singular_configurations()),
        "max_manipulability": {
            "H": best_h.value,
            "q2_q3_deg": _deg(best_h.configurations),
            "accuracy": best_h.accuracy,
            "grid_step_rad": GRID_STEP,
            "grid_H": best_h.grid_value,
            "grid_q2_q3_deg": _deg(wrap(best_h.grid_configuration)),
        },
        "ik_start_deg": _deg(plan.q_start_solutions),
        "ik_goal_deg": _deg(plan.q_goal_solutions),
        "candidates": candidates,
        "best_candidate": best,
        "T_s": float(plan.T),
        "q_start_deg": candidates[best]["q_start_deg"],
        "q_goal_deg": candidates[best]["q_goal_deg"],
        "unique": unique,
        "uniqueness": why,
    }


# --- Markdown -------------------------------------------------------------------------------


def _fmt(x: float, digits: int = 4) -> str:
    """``x`` rounded to ``digits`` decimals, without trailing zeros (and no ``-0``)."""
    text = f"{round(float(x), digits) + 0.0:.{digits}f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _vec(values, digits: int) -> str:
    return "(" + ", ".join(_fmt(v, digits) for v in values) + ")"


def _region_text(annuli: list[list[float]]) -> str:
    """``0.75 <= rho <= 1.25 m``-style bounds on ``rho = sqrt(x^2 + y^2)`` for each piece."""
    parts = []
    for inner, outer in annuli:
        if inner == 0:
            parts.append(f"rho <= {_fmt(outer)} m")
        elif inner == outer:
            parts.append(f"rho = {_fmt(outer)} m")
        else:
            parts.append(f"{_fmt(inner)} <= rho <= {_fmt(outer)} m")
    return " or ".join(parts)


def _joints(indices: list[int]) -> str:
    """'joint 1', 'joints 1 and 3', 'joints 1, 2 and 3'."""
    names = [str(k) for k in indices]
    if len(names) == 1:
        return f"joint {names[0]}"
    return f"joints {', '.join(names[:-1])} and {names[-1]}"


def _secondary_explanation(l1: float, l2: float, l3: float) -> list[str]:
    ra, Ra = abs(l1 - l2), l1 + l2
    lines = [
        f"The wrist (joint 3) must be able to lie anywhere on the circle of radius l3 = "
        f"{_fmt(l3)} m around the end-effector, so that whole circle must be in the workspace "
        f"of the sub-arm (l1, l2), the annulus [ra, Ra] = [|l1 - l2|, l1 + l2] = "
        f"[{_fmt(ra)}, {_fmt(Ra)}] m. At distance rho the circle spans [|rho - l3|, rho + l3], "
        f"hence rho in [l3 + ra, Ra - l3] = [{_fmt(l3 + ra)}, {_fmt(Ra - l3)}] m "
        f"or rho in [0, min(l3 - ra, Ra - l3)] = [0, {_fmt(min(l3 - ra, Ra - l3))}] m "
        f"(a piece with its upper end below its lower end is empty).",
    ]
    if l3 + ra > Ra - l3:
        lines.append(f"- The annulus piece is empty: 2 l3 = {_fmt(2 * l3)} m > Ra - ra = "
                     f"{_fmt(Ra - ra)} m, the last link is too long for the circle to fit "
                     f"between the sub-arm's bounds.")
    if l3 < ra:
        lines.append(f"- No disk around the base: l3 = {_fmt(l3)} m < ra = {_fmt(ra)} m, the "
                     f"wrist cannot reach the whole circle around the base.")
    elif l3 > Ra - l3:
        lines.append(f"- No disk around the base: 2 l3 = {_fmt(2 * l3)} m > Ra = {_fmt(Ra)} m, "
                     f"the wrist circle around the base is out of the sub-arm's reach.")
    else:
        lines.append(f"- A disk around the base: ra = {_fmt(ra)} m <= l3 = {_fmt(l3)} m <= "
                     f"Ra - l3 = {_fmt(Ra - l3)} m, so near the base the whole wrist circle "
                     f"stays within the sub-arm's reach.")
    return lines


def solution_markdown(sol: dict[str, Any]) -> str:
    """The solution sheet for ``sol`` (from :func:`build_solution`), in the exam's order.

    Lengths and times to 4 decimals, angles in degrees to 2.

    Examples
    --------
    >>> from planar3r import exam
    >>> data = ExamData(exam.LENGTHS, (1.75, 0, 0), (1.25, 0.5, 0), (90, 120, 60),
    ...                 (150, 160, 240))
    >>> text = solution_markdown(build_solution(data))
    >>> "T = min{T', T''} = 1.5 s" in text
    True
    """
    d = sol["data"]
    l1, l2, l3 = d["lengths_m"]
    out: list[str] = []
    add = out.append
    add("# Solution")
    add("")
    add(f"Data: l1 = {_fmt(l1)} m, l2 = {_fmt(l2)} m, l3 = {_fmt(l3)} m; "
        f"r_A = (x, y, phi) = ({_fmt(d['start'][0])} m, {_fmt(d['start'][1])} m, "
        f"{_fmt(d['start'][2], 2)} deg), r_B = ({_fmt(d['goal'][0])} m, {_fmt(d['goal'][1])} m, "
        f"{_fmt(d['goal'][2], 2)} deg); V = {_vec(d['vmax_deg_s'], 2)} deg/s, "
        f"A = {_vec(d['amax_deg_s2'], 2)} deg/s^2.")
    add("")
    add("## Exercise 1")
    add("")
    add("### Primary workspace")
    add("")
    ((r1, R1),) = sol["primary_workspace_m"]  # always one interval: r1 <= R1
    terms = (abs(l1 - l2) - l3, abs(l2 - l3) - l1, abs(l1 - l3) - l2)
    add(f"Points reached with at least one orientation. R1 = l1 + l2 + l3 = {_fmt(R1)} m; "
        f"r1 = max{{|l1 - l2| - l3, |l2 - l3| - l1, |l1 - l3| - l2, 0}} = "
        f"max{{{', '.join(_fmt(t) for t in terms)}, 0}} = {_fmt(r1)} m.")
    add("")
    shape = sol["primary_workspace_shape"]
    add(f"Primary workspace: **{shape}**, {_region_text(sol['primary_workspace_m'])} "
        f"(rho = sqrt(x^2 + y^2), distance from the base).")
    if r1 == 0:
        add("No link is longer than the other two together, so the arm can fold its tip onto "
            "the base: there is no hole.")
    add("")
    add("### Secondary workspace")
    add("")
    add("Points reached with every orientation phi in (-180, 180] deg.")
    add("")
    explanation, *notes = _secondary_explanation(l1, l2, l3)
    add(explanation)
    add("")
    out.extend(notes)
    add("")
    if sol["secondary_workspace_m"]:
        where = ", " + _region_text(sol["secondary_workspace_m"])
    else:
        where = ": no point is reached with every orientation"
    add(f"Secondary workspace: **{sol['secondary_workspace_shape']}**{where}.")
    add("")
    add("### Singular configurations")
    add("")
    add("H^2 = det(J J^T) = (l1 (l2 s2 + l3 s23))^2 + (l3 (l1 s23 + l2 s3))^2 + (l2 l3 s3)^2 "
        "(eq. (1)), independent of q1. It vanishes iff s3 = 0, s23 = 0 and s2 = 0, so for any "
        "q1 and any positive lengths the singular (q2, q3) are")
    add("")
    add(", ".join(f"({_fmt(a, 2)}, {_fmt(b, 2)}) deg" for a, b in
                  sol["singular_configurations_deg"])
        + " (180 deg being the same as -180 deg): the arm stretched or folded along a ray from "
          "the base.")
    add("")
    add("### Maximum manipulability")
    add("")
    mh = sol["max_manipulability"]
    (a2, a3), (b2, b3) = mh["q2_q3_deg"]
    add(f"H* = {_fmt(mh['H'])} m^2 at (q2*, q3*) = ({_fmt(a2, 2)}, {_fmt(a3, 2)}) deg and at "
        f"the symmetric ({_fmt(b2, 2)}, {_fmt(b3, 2)}) deg, since H(q2, q3) = H(-q2, -q3); any "
        f"q1. On the exam's grid (step {mh['grid_step_rad']} rad) the best value is "
        f"{_fmt(mh['grid_H'])} m^2 at ({_fmt(mh['grid_q2_q3_deg'][0], 2)}, "
        f"{_fmt(mh['grid_q2_q3_deg'][1], 2)}) deg; refined by a quasi-Newton ascent "
        f"(accuracy {mh['accuracy']:.1e} m^2).")
    add("")
    add("## Exercise 2")
    add("")
    add("### Inverse kinematics")
    add("")
    for name, key in (("A", "ik_start_deg"), ("B", "ik_goal_deg")):
        sols = sol[key]
        names = _primes(len(sols))
        count = "one solution" if len(sols) == 1 else f"{len(sols)} solutions"
        listed = "; ".join(f"q_{name}{p} = {_vec(q, 2)} deg" for p, q in zip(names, sols,
                                                                             strict=True))
        add(f"- r_{name}: {count}, {listed}.")
    add("")
    add("Every pairing of a start and a goal solution is a candidate; each joint moves on its "
        "own fastest rest-to-rest profile (joints not coordinated), turning the shorter way "
        "round (Delta_i = |q_i(T) - q_i(0)| <= 180 deg), and a candidate takes "
        "T = max{T1, T2, T3}.")
    add("")
    add("### Candidate motions")
    for c in sol["candidates"]:
        tag = c["label"].split(" -> ")[1][1:]  # the primes of the goal solution
        start_tag = c["label"].split(" -> ")[0][1:]
        name = f"T{start_tag}{tag}" if len(sol["ik_start_deg"]) == 1 else f"T({c['label']})"
        add("")
        add(f"**{c['label']}**: from {_vec(c['q_start_deg'], 2)} deg to "
            f"{_vec(c['q_goal_deg'], 2)} deg.")
        add("")
        add("| joint | Delta (deg) | V^2/A (deg) | case | Ts (s) | peak velocity (deg/s) "
            "| T_i (s) |")
        add("|---|---|---|---|---|---|---|")
        for k in range(3):
            add(f"| {k + 1} | {_fmt(abs(c['delta_deg'][k]), 2)} | "
                f"{_fmt(c['case_b_displacement_deg'][k], 2)} | {c['cases'][k]} | "
                f"{_fmt(c['accel_times_s'][k])} | {_fmt(c['peak_velocity_deg_s'][k], 2)} | "
                f"{_fmt(c['joint_times_s'][k])} |")
        add("")
        add(f"{name} = max{{{', '.join(_fmt(t) for t in c['joint_times_s'])}}} = "
            f"{_fmt(c['T_s'])} s.")
    add("")
    add("Cases (eqs. (2)-(4) of the exam):")
    add("")
    for letter in sorted({x for c in sol["candidates"] for x in c["cases"]}):
        add(f"- {letter}: {CASE_MEANING[letter]}.")
    add("")
    add("### Minimum time")
    add("")
    best = sol["candidates"][sol["best_candidate"]]
    if len(sol["ik_start_deg"]) == 1:
        names = [f"T{c['label'].split(' -> ')[1][1:]}" for c in sol["candidates"]]
    else:
        names = [f"T({c['label']})" for c in sol["candidates"]]
    add(f"T = min{{{', '.join(names)}}} = {_fmt(sol['T_s'])} s, with the motion "
        f"{best['label']}: from q(0) = {_vec(sol['q_start_deg'], 2)} deg to the goal "
        f"configuration q(T) = {_vec(sol['q_goal_deg'], 2)} deg (joint cases "
        f"{', '.join(best['cases'])}).")
    add("")
    add("### Uniqueness")
    add("")
    add(sol["uniqueness"])
    return "\n".join(out) + "\n"
