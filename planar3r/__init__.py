"""planar3r: the planar 3R arm of a Robotics I exam, solved for any link lengths.

The arm (:class:`Planar3R`) holds kinematics, Jacobian, inverse kinematics, manipulability and
workspaces; :mod:`planar3r.trajectory` the minimum-time joint profiles; :mod:`planar3r.planning`
the Cartesian rest-to-rest task; :mod:`planar3r.exam` the exam's data. Units are SI and angles
radians throughout.

>>> import planar3r
>>> arm = planar3r.Planar3R(1, 0.5, 0.25)
>>> arm.primary_workspace().annuli, arm.secondary_workspace().annuli
(((0.25, 1.75),), ((0.75, 1.25),))
"""

from .angles import wrap
from .arm import Planar3R
from .manipulability import CriticalPoints, ManipulabilityMaximum
from .planning import RestToRestPlan, plan_rest_to_rest
from .trajectory import (
    JointProfile,
    Motion,
    coordinated_motion,
    min_time_motion,
    min_time_profile,
    timed_profile,
)
from .workspace import Region

__all__ = [
    "CriticalPoints",
    "JointProfile",
    "ManipulabilityMaximum",
    "Motion",
    "Planar3R",
    "Region",
    "RestToRestPlan",
    "coordinated_motion",
    "min_time_motion",
    "min_time_profile",
    "plan_rest_to_rest",
    "timed_profile",
    "wrap",
]

__version__ = "0.1.0"
