"""The data of the Robotics I exam of January 11, 2012.

Given once in the statement's units (m, deg, deg/s, deg/s^2), as a person reads them, and once in
the package's SI units (radians), which the rest of the package works in.
"""

from __future__ import annotations

import numpy as np

from .arm import Planar3R

#: Link lengths (m).
LENGTHS = (1.0, 0.5, 0.25)

#: The exam's arm.
ARM = Planar3R(*LENGTHS)

#: Start and goal poses of Exercise 2 as stated: ``(x, y, phi)`` in m, m, deg.
START = (1.75, 0.0, 0.0)
GOAL = (1.25, 0.5, 0.0)

#: Joint velocity bounds as stated, deg/s.
V_DEG_S = (90.0, 120.0, 60.0)

#: Joint acceleration bounds as stated, deg/s^2.
A_DEG_S2 = (150.0, 160.0, 240.0)

#: Start task vector ``(x, y, phi)`` in m, m, rad.
R_A = np.array([START[0], START[1], np.radians(START[2])])

#: Goal task vector ``(x, y, phi)`` in m, m, rad.
R_B = np.array([GOAL[0], GOAL[1], np.radians(GOAL[2])])

#: Joint velocity bounds in rad/s.
V = np.radians(V_DEG_S)

#: Joint acceleration bounds in rad/s^2.
A = np.radians(A_DEG_S2)

#: Step of the exam's grid for the bonus exercise, in rad.
GRID_STEP = 0.02
