"""The manipulability index ``H = sqrt(det(J J^T))`` of the planar 3R arm: the formula, its grid,
its maximum and its critical points.

Eq. (1) of the exam writes ``det(J J^T)`` as the sum of the squares of the three 2x2 minors of the
position Jacobian, each a function of ``q2`` and ``q3`` only:

    H^2 = (l1 (l2 s2 + l3 s23))^2 + (l3 (l1 s23 + l2 s3))^2 + (l2 l3 s3)^2.

One module per idea:

- :mod:`.index` -- ``H`` and ``H^2`` by eq. (1), for any shapes, and on a grid (the exam's);
- :mod:`.singular` -- where ``H`` vanishes (the same four ``(q2, q3)`` for every arm);
- :mod:`.ellipse` -- the velocity ellipse of a Jacobian, its condition number and isotropy;
- :mod:`.derivatives` -- the gradient and Hessian of ``H^2``, the one source of both;
- :mod:`.maximum` -- the global maximum ``H*`` (grid, then ascent) and the best point of a grid;
- :mod:`.critical` -- every critical point over the torus, and the ridges between them.

>>> from planar3r.core.manipulability import max_manipulability
>>> round(max_manipulability(1, 0.5, 0.25).value, 4)
0.7955
"""

from .critical import CriticalPoint, CriticalPoints, Ridge, critical_points, saddle_ridges
from .derivatives import derivatives_of_squared, gradient_and_hessian_of_squared
from .ellipse import condition_number, isotropy, velocity_ellipse
from .index import (
    GRID_STEP,
    MIN_GRID_STEP,
    checked_grid_step,
    grid_axis,
    manipulability,
    manipulability_grid,
    manipulability_squared,
)
from .maximum import GridMaximum, ManipulabilityMaximum, grid_maximum, max_manipulability
from .singular import singular_configurations, singular_points_deg

__all__ = [
    "GRID_STEP",
    "MIN_GRID_STEP",
    "CriticalPoint",
    "CriticalPoints",
    "GridMaximum",
    "ManipulabilityMaximum",
    "Ridge",
    "checked_grid_step",
    "condition_number",
    "critical_points",
    "derivatives_of_squared",
    "gradient_and_hessian_of_squared",
    "grid_axis",
    "grid_maximum",
    "isotropy",
    "manipulability",
    "manipulability_grid",
    "manipulability_squared",
    "max_manipulability",
    "saddle_ridges",
    "singular_configurations",
    "singular_points_deg",
    "velocity_ellipse",
]
