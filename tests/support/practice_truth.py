"""Independent truth for the practice-mode tests: the exam's answers worked out again from the
data (inverse kinematics of the wrist, eqs. (2)-(4), eq. (1) on a brute-force grid, sampling of
the workspaces' definitions), the perturbations a wrong answer is made of, filling a notebook's
answer cells, and reading the numbers a printed line holds.

Nothing here calls :mod:`planar3r.practice`.
"""

from __future__ import annotations

import math
import re

import numpy as np

from support.arms import every_orientation_reachable, exam_fk, exam_H, runs_of_true

#: The answer names of the issue, in its order.
NAMES = ("r1", "R1", "secondary", "singular", "H_max", "q_max", "T", "q_goal")


def wrap_deg(a):
    """Angles in deg to (-180, 180]."""
    return 180.0 - np.mod(180.0 - np.asarray(a, dtype=float), 360.0)


def angle_gap_deg(a, b):
    """``|a - b|`` modulo 360 deg, elementwise, in [0, 180]."""
    return np.abs(np.mod(np.asarray(a, float) - np.asarray(b, float) + 180.0, 360.0) - 180.0)


def ik_deg(lengths, pose) -> list[np.ndarray]:
    """Every joint solution (deg) of the pose ``(x, y, phi_deg)``: the two-link elbow of the
    wrist point, then ``q3 = phi - q1 - q2``."""
    l1, l2, l3 = lengths
    x, y, phi_deg = pose
    phi = math.radians(phi_deg)
    wx, wy = x - l3 * math.cos(phi), y - l3 * math.sin(phi)
    c2 = (wx * wx + wy * wy - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    if abs(c2) > 1 + 1e-9:
        return []
    c2 = max(-1.0, min(1.0, c2))
    solutions = []
    for sign in (1, -1):
        q2 = sign * math.acos(c2)
        q1 = math.atan2(wy, wx) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2))
        q = wrap_deg(np.degrees([q1, q2, phi - q1 - q2]))
        if not any(np.all(angle_gap_deg(q, s) < 1e-3) for s in solutions):
            solutions.append(q)
    return solutions


def joint_time(delta_deg: float, V_deg: float, A_deg: float) -> float:
    """Eqs. (2)-(4) of the exam: the minimum rest-to-rest time (s) of one joint."""
    delta, V, A = abs(math.radians(delta_deg)), math.radians(V_deg), math.radians(A_deg)
    if delta < 1e-10:
        return 0.0
    if delta >= V * V / A:
        return delta / V + V / A
    return 2 * math.sqrt(delta / A)


def candidate_times(data) -> list[tuple[float, np.ndarray]]:
    """``(T, q_goal_deg)`` of every pairing of a start and a goal solution, joints each on their
    own fastest profile, turning the shorter way round."""
    out = []
    for qa in ik_deg(data.lengths_m, data.start):
        for qb in ik_deg(data.lengths_m, data.goal):
            delta = wrap_deg(qb - qa)
            T = max(joint_time(d, v, a) for d, v, a in
                    zip(delta, data.vmax_deg_s, data.amax_deg_s2, strict=True))
            out.append((T, qb))
    return out


def secondary_by_sampling(lengths, step: float = 1e-3) -> list[tuple[float, float]]:
    """The runs of distances (m) reached with every orientation, on a grid of ``step``."""
    rho = np.arange(0.0, sum(lengths) + step, step)
    ok = every_orientation_reachable(*lengths, rho) >= -1e-9
    return [(float(rho[a]), float(rho[b])) for a, b in runs_of_true(ok)]


def max_H_by_grid(lengths, n: int = 1441) -> tuple[float, np.ndarray]:
    """The largest H of eq. (1) on an ``n x n`` grid of (q2, q3), and where (deg)."""
    q = np.linspace(-np.pi, np.pi, n)
    H = exam_H(*lengths, q[:, None], q[None, :])
    i, j = np.unravel_index(np.argmax(H), H.shape)
    return float(H[i, j]), np.degrees([q[i], q[j]])


def fk_deg(lengths, q_deg) -> np.ndarray:
    """The exam's direct kinematics, ``(x, y, phi_deg)``."""
    x, y, phi = exam_fk(*lengths, np.radians(q_deg))
    return np.array([x, y, math.degrees(phi)])


# --- wrong answers --------------------------------------------------------------------------


def h_unit(h_max: float) -> float:
    """One unit of the second significant digit of ``h_max`` (the precision the question asks)."""
    return 10.0 ** (math.floor(math.log10(h_max)) - 1)


def lower_than_the_maximum(key: dict, data) -> list[float]:
    """A point (deg) on the way from the maximiser to the singular (0, 0) where H (eq. (1)) is
    below H* by one and a half units of the precision asked."""
    q = np.array(key["q_max"], dtype=float)
    for t in np.linspace(1.0, 0.0, 201):
        if exam_H(*data.lengths_m, *np.radians(t * q)) < key["H_max"] - 1.5 * h_unit(key["H_max"]):
            return [float(v) for v in t * q]
    raise AssertionError("H never falls on the way to a singular point")


def perturbations(key: dict, data) -> dict[str, tuple[str, object]]:
    """One wrong answer per case: ``{case: (name, value)}``, each the key's answer changed in a
    way the issue names (10 % on a radius, 5 deg on an angle, a missing singular pair, the other
    inverse-kinematics solution for ``q_goal``)."""
    r1, R1 = key["r1"], key["R1"]
    secondary = [list(p) for p in key["secondary"]]
    if secondary:
        hi = secondary[-1][1]
        secondary[-1][1] = hi * 1.1 if hi > 0 else 0.1 * R1  # the base point alone: a disk
    else:
        secondary = [[0.0, 0.1 * R1]]
    fast = [q for T, q in candidate_times(data) if abs(T - key["T"]) < 1e-6]
    others = [q for T, q in candidate_times(data)
              if not any(np.all(angle_gap_deg(q, f) < 0.5) for f in fast)]
    assert others, "a variant has two goal solutions with different times"
    singular_shifted = [list(p) for p in key["singular"]]
    singular_shifted[1][1] += 5.0
    return {
        "r1 +10 %": ("r1", r1 * 1.1 if r1 > 0.05 else r1 + 0.1 * R1),  # no hole: 10 % of R1
        "R1 +10 %": ("R1", R1 * 1.1),
        "secondary outer radius +10 %": ("secondary", secondary),
        "a singular pair missing": ("singular", key["singular"][:1] + key["singular"][2:]),
        "a singular angle +5 deg": ("singular", singular_shifted),
        "H_max +10 %": ("H_max", key["H_max"] * 1.1),
        # H is flat near its top: a point is wrong only where H is lower than H* by more than the
        # precision asked (a unit of its second significant digit), far from the maximiser
        "q_max where H is lower": ("q_max", lower_than_the_maximum(key, data)),
        "q_max at a singular point": ("q_max", [0.0, 0.0]),
        "T +10 %": ("T", key["T"] * 1.1),
        "T -10 %": ("T", key["T"] * 0.9),
        "q_goal the other IK solution": ("q_goal", [float(v) for v in others[0]]),
        "q_goal q1 +5 deg": ("q_goal", [key["q_goal"][0] + 5.0, *key["q_goal"][1:]]),
    }


def equivalents(key: dict) -> dict[str, tuple[str, object]]:
    """Right answers written differently: turns added, 180 written -180, pairs reordered and
    repeated, a bare interval, tuples, ints, arrays."""
    singular = [tuple(p) for p in key["singular"]]
    flipped = [(-a if a == 180 else a, b - 360.0) for a, b in reversed(singular)]
    q_max = key["q_max"]
    return {
        "r1 as an array": ("r1", np.float64(key["r1"])),
        # the tolerance is 1 mm per metre of the reach (= R1)
        "R1 nudged within 1 mm per metre": ("R1", key["R1"] * (1 + 0.0009)),
        "singular reordered, -180 and -360 turns": ("singular", flipped),
        "singular with a pair repeated as -180": ("singular", singular + [(-180.0, 0.0)]),
        "q_max the other maximiser": ("q_max", (-q_max[0], -q_max[1])),
        "q_max plus a turn": ("q_max", np.array(q_max) + 360.0),
        "q_goal minus a turn on each joint": ("q_goal", tuple(q - 360.0 for q in key["q_goal"])),
        "T nudged within 1 ms": ("T", key["T"] - 0.0009),
        "secondary as tuples": ("secondary", [tuple(p) for p in key["secondary"]]),
    }


# --- notebooks ------------------------------------------------------------------------------

ANSWER_LINE = re.compile(r"^(?P<name>\w+)\s*=\s*\.\.\.")


def answer_names(source: str) -> list[str]:
    """The names an answer cell leaves to fill in (its lines ``NAME = ...``)."""
    return [m.group("name") for line in source.splitlines() if (m := ANSWER_LINE.match(line))]


def fill(nb, answers: dict) -> None:
    """Write ``answers`` into the notebook's cells tagged ``answer``, in place: each line
    ``NAME = ...`` becomes ``NAME = <repr of the answer>`` (names not given stay ``...``)."""
    for cell in nb.cells:
        if "answer" not in cell.metadata.get("tags", []):
            continue
        lines = []
        for line in cell.source.splitlines():
            m = ANSWER_LINE.match(line)
            if m and m.group("name") in answers:
                value = answers[m.group("name")]
                value = value.tolist() if isinstance(value, np.ndarray) else value
                line = f"{m.group('name')} = {value!r}"
            lines.append(line)
        cell.source = "\n".join(lines)


def check_lines(nb) -> dict[str, str]:
    """What the executed notebook's cells tagged ``check`` printed: ``{name: line}``, the name
    being the line's second word. Fails if a line is printed twice or not by a check cell."""
    lines: dict[str, str] = {}
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        text = ""  # a kernel may send a cell's printed text in more than one output
        for output in cell.get("outputs", []):
            assert "check" in cell.metadata.get("tags", []), (cell.source, output)
            if output["output_type"] == "display_data":  # the answers recorded, as data
                assert set(output["data"]) == {"application/vnd.planar3r.answers+json",
                                               "text/plain"}, output
                assert output["data"]["text/plain"] == "", output  # shows nothing
                continue
            assert output["output_type"] == "stream" and output["name"] == "stdout", output
            text += output["text"]
        for line in text.splitlines():
            assert len(line.split()) > 1, (cell.source, cell.outputs)
            name = line.split()[1]
            assert name not in lines, f"{name} printed twice"
            lines[name] = line
    return lines


# --- the numbers in a line ------------------------------------------------------------------

NUMBER = re.compile(r"(?<![\w.])[-+−]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w])")


def numbers_in(line: str) -> list[float]:
    """The numbers written in ``line`` (not the digits of names such as l1 or q2)."""
    return [float(t.replace("−", "-")) for t in NUMBER.findall(line)]


def correct_values(name: str, key: dict) -> list[tuple[float, float]]:
    """``(value, tolerance)`` of every number of the correct answer to ``name``, in the unit of
    the answer and in the units a student may slip into (cm, mm; rad; ms)."""
    value = key[name]
    flat = [float(v) for v in np.ravel(np.asarray(value, dtype=float))] if not np.isscalar(
        value) else [float(value)]
    if name in ("r1", "R1", "secondary"):
        return [(v * f, 1e-3 * f) for v in flat for f in (1, 100, 1000)]
    if name in ("singular", "q_max", "q_goal"):
        return [(v, 0.5) for v in flat] + [(math.radians(v), 0.01) for v in flat] + [
            (wrap_deg(v) - 360, 0.5) for v in flat]
    if name == "T":
        return [(flat[0], 1e-3), (flat[0] * 1000, 1.0)]
    return [(flat[0], 1e-3), (flat[0] ** 2, 1e-3)]


def leaks(line: str, name: str, key: dict) -> list[float]:
    """The numbers of ``line`` that are (to their tolerance) a correct value of ``name``."""
    return [x for x in numbers_in(line)
            if any(abs(x - v) <= tol for v, tol in correct_values(name, key))]
