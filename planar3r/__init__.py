"""planar3r: the planar 3R arm of a Robotics I exam, solved for any link lengths.

The arm (:class:`Planar3R`) holds kinematics, Jacobian, inverse kinematics, manipulability and
workspaces; :mod:`planar3r.core.trajectory` the minimum-time joint profiles;
:mod:`planar3r.core.planning` the Cartesian rest-to-rest task; :mod:`planar3r.exam` the exam's
data. Units are SI and angles radians throughout.

The package is in layers, each importing only those below it: :mod:`planar3r.core` (the
mathematics), then :mod:`planar3r.exam` and :mod:`planar3r.plotting`, then :mod:`planar3r.ui`
(the notebooks' live side) and :mod:`planar3r.practice`, then the command line
(:mod:`planar3r.cli`) and the README's pictures (:mod:`planar3r.figures`). The modules' names
from before the layers (``planar3r.live``, ``planar3r.kinematics``, ...) still work until
planar3r 0.2.0, each with a ``DeprecationWarning`` naming its new name (:mod:`planar3r._moved`).

>>> import planar3r
>>> arm = planar3r.Planar3R(1, 0.5, 0.25)
>>> arm.primary_workspace().annuli, arm.secondary_workspace().annuli
(((0.25, 1.75),), ((0.75, 1.25),))
"""

from . import _moved
from .core.angles import wrap
from .core.arm import Planar3R
from .core.manipulability import CriticalPoints, ManipulabilityMaximum
from .core.planning import RestToRestPlan, plan_rest_to_rest
from .core.trajectory import (
    JointProfile,
    Motion,
    coordinated_motion,
    min_time_motion,
    min_time_profile,
    timed_profile,
)
from .core.workspace import Region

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

_moved.install()


def __getattr__(name: str):
    """``planar3r.live``, ``planar3r.kinematics``...: an old module name, read as an attribute."""
    return _moved.old_attribute(__name__, name)


def __dir__() -> list[str]:
    return sorted({*globals(), *_moved.old_names(__name__)})
