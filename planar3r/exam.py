"""The data of the Robotics I exam of January 11, 2012, in SI units (radians).

The statement gives the bounds in degrees; they are converted here once, so that the rest of the
package works in rad, rad/s and rad/s^2.
"""

from __future__ import annotations

import numpy as np

from .arm import Planar3R

#: Link lengths (m).
LENGTHS = (1.0, 0.5, 0.25)

#: The exam's arm.
ARM = Planar3R(*LENGTHS)

#: Start task vector ``(x, y, phi)`` of Exercise 2, in m, m, rad.
R_A = np.array([1.75, 0.0, 0.0])

#: Goal task vector ``(x, y, phi)`` of Exercise 2, in m, m, rad.
R_B = np.array([1.25, 0.5, 0.0])

#: Joint velocity bounds, 90, 120, 60 deg/s, in rad/s.
V = np.radians([90.0, 120.0, 60.0])

#: Joint acceleration bounds, 150, 160, 240 deg/s^2, in rad/s^2.
A = np.radians([150.0, 160.0, 240.0])

#: Step of the exam's grid for the bonus exercise, in rad.
GRID_STEP = 0.02
