"""The planar 3R arm of the exam as one immutable object: kinematics, Jacobian, inverse
kinematics, manipulability and workspaces, all for its own link lengths."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import kinematics, manipulability, workspace
from .manipulability import GRID_STEP, CriticalPoints, ManipulabilityMaximum
from .validation import finite_array, positive_length


@dataclass(frozen=True)
class Planar3R:
    """A planar 3R arm with link lengths ``l1, l2, l3`` in m (DH joint variables as in the exam).

    Examples
    --------
    >>> arm = Planar3R(1, 0.5, 0.25)
    >>> arm.fk([0, 0, 0]).tolist()
    [1.75, 0.0, 0.0]
    >>> arm.secondary_workspace().annuli
    ((0.75, 1.25),)
    >>> Planar3R(1, -0.5, 0.25)
    Traceback (most recent call last):
    ...
    ValueError: l2 must be a positive finite length in metres, got -0.5
    """

    l1: float
    l2: float
    l3: float

    def __post_init__(self) -> None:
        for name in ("l1", "l2", "l3"):
            object.__setattr__(self, name, positive_length(name, getattr(self, name)))

    @property
    def lengths(self) -> tuple[float, float, float]:
        """``(l1, l2, l3)`` in m."""
        return (self.l1, self.l2, self.l3)

    def _q(self, q) -> np.ndarray:
        return finite_array("q", q, "rad", last=3)

    def fk(self, q) -> np.ndarray:
        """Pose ``[x, y, phi]`` (m, m, rad in (-pi, pi]) for ``q`` of shape ``(..., 3)``.
        See :func:`planar3r.core.kinematics.fk`."""
        return kinematics.fk(*self.lengths, self._q(q))

    def joint_positions(self, q) -> np.ndarray:
        """Base, elbow, wrist and tip positions, shape ``(..., 4, 2)`` in m.
        See :func:`planar3r.core.kinematics.joint_positions`."""
        return kinematics.joint_positions(*self.lengths, self._q(q))

    def jacobian(self, q) -> np.ndarray:
        """The exam's 2x3 position Jacobian, shape ``(..., 2, 3)`` in m/rad.
        See :func:`planar3r.core.kinematics.jacobian`."""
        return kinematics.jacobian(*self.lengths, self._q(q))

    def pose_jacobian(self, q) -> np.ndarray:
        """The 3x3 Jacobian of the pose ``(x, y, phi)``, shape ``(..., 3, 3)``; its determinant
        is ``l1 l2 s2``. See :func:`planar3r.core.kinematics.pose_jacobian`.

        >>> round(float(np.linalg.det(Planar3R(1, 0.5, 0.25).pose_jacobian([0, np.pi / 2, 0]))), 12)
        0.5
        """
        return kinematics.pose_jacobian(*self.lengths, self._q(q))

    def ik(self, x: float, y: float, phi: float) -> np.ndarray:
        """All ``n`` (0, 1 or 2) joint solutions for the pose ``(x, y, phi)``, shape ``(n, 3)``.
        See :func:`planar3r.core.kinematics.ik`."""
        return kinematics.ik(*self.lengths, x, y, phi)

    def manipulability(self, q2, q3) -> np.ndarray:
        """``H = sqrt(det(J J^T))`` in m^2 by eq. (1) of the exam; ``q2``, ``q3`` in rad, broadcast.
        See :func:`planar3r.core.manipulability.manipulability`."""
        return manipulability.manipulability(*self.lengths, q2, q3)  # it checks q2, q3

    def singular_configurations(self) -> np.ndarray:
        """The ``(q2, q3)`` pairs where ``H = 0``, shape ``(4, 2)`` in rad (any ``q1``), the same
        for every set of positive lengths. See
        :func:`planar3r.core.manipulability.singular_configurations`.

        Examples
        --------
        >>> np.degrees(Planar3R(1, 0.5, 0.25).singular_configurations()).tolist()
        [[0.0, 0.0], [0.0, 180.0], [180.0, 0.0], [180.0, 180.0]]
        """
        return manipulability.singular_configurations()

    def max_manipulability(
        self, step: float = GRID_STEP
    ) -> ManipulabilityMaximum:
        """Global maximum ``H*`` and its two maximisers, refined from a grid.
        See :func:`planar3r.core.manipulability.max_manipulability`."""
        return manipulability.max_manipulability(*self.lengths, step=step)

    def manipulability_critical_points(self) -> CriticalPoints:
        """Every critical point of ``H(q2, q3)``: maxima, saddles, minima (the singular zeros).
        See :func:`planar3r.core.manipulability.critical_points`."""
        return manipulability.critical_points(*self.lengths)

    def primary_workspace(self) -> workspace.Region:
        """Points reachable with some orientation.
        See :func:`planar3r.core.workspace.primary_workspace`."""
        return workspace.primary_workspace(*self.lengths)

    def secondary_workspace(self) -> workspace.Region:
        """Points reachable with every orientation.
        See :func:`planar3r.core.workspace.secondary_workspace`."""
        return workspace.secondary_workspace(*self.lengths)

    def auxiliary_workspace(self) -> workspace.Region:
        """Workspace of the two-link sub-arm ``(l1, l2)``: where the wrist can be."""
        return workspace.two_link_workspace(self.l1, self.l2)

    def innermost_configuration(self) -> np.ndarray:
        """A configuration (rad) with the tip on the inner rim of the primary workspace.
        See :func:`planar3r.core.workspace.innermost_configuration`."""
        return workspace.innermost_configuration(*self.lengths)

    def secondary_rim_configurations(self) -> list[workspace.RimPose]:
        """One configuration per rim of the secondary workspace.
        See :func:`planar3r.core.workspace.secondary_rim_configurations`."""
        return workspace.secondary_rim_configurations(*self.lengths)
