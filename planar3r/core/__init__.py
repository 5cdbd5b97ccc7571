"""The mathematics of the planar 3R arm, for any link lengths: the bottom layer, which imports
nothing else of the package.

:mod:`~planar3r.core.arm` (:class:`~planar3r.core.arm.Planar3R`, the arm with all of it),
:mod:`~planar3r.core.kinematics`, :mod:`~planar3r.core.manipulability`,
:mod:`~planar3r.core.workspace`, :mod:`~planar3r.core.trajectory` (minimum-time joint
profiles), :mod:`~planar3r.core.planning` (the Cartesian rest-to-rest task),
:mod:`~planar3r.core.angles`, :mod:`~planar3r.core.tolerances` (every tolerance a question is
decided with) and :mod:`~planar3r.core.validation` (the argument checks). Units are SI and angles
radians throughout; the package's own face, :mod:`planar3r`, hands on the main names.
"""
