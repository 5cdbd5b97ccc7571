"""Pictures of the arm, its workspaces, its manipulability and its trajectories.

One module per topic -- :mod:`~planar3r.plotting.basics` (colours, the arm, circles, the velocity
ellipse, square axes), :mod:`~planar3r.plotting.workspaces`,
:mod:`~planar3r.plotting.manipulability` (its 3D surface a :mod:`~planar3r.plotting.surfaces`
height field, its level curves drawn simplified, :mod:`~planar3r.plotting.lines`) and
:mod:`~planar3r.plotting.trajectories` -- each in two
layers: small drawing functions that add artists to given axes and can later move them in place
(used by the live explorers too), and ``plot_*`` functions that return a whole labelled
:class:`~matplotlib.figure.Figure` (used by the notebooks' static figures, the command line and
the README's pictures). Everything is importable from here: ``plotting.plot_workspaces(arm)``.

Figures are made without pyplot, so none is left open in a global state; in a notebook a
returned figure is displayed as an image. Angles shown are in degrees. Geometry that is not
drawing lives with the arm (e.g. :meth:`planar3r.Planar3R.secondary_rim_configurations`).
"""

from .basics import (
    ARM_COLOR,
    DPI,
    LINK_COLORS,
    MAX_WIDTH,
    ROUND_LIMITS,
    SECONDARY_COLOR,
    WORKSPACE_COLOR,
    base_tip_line,
    circle_xy,
    draw_arm,
    draw_links,
    ellipse_xy,
    figure,
    finish,
    legend_below,
    plot_configurations,
    plot_dh_frames,
    round_up,
    save_png,
    set_arm,
    snap_limit,
    square_axes,
)
from .lines import SimplifiedLines
from .manipulability import (
    ELLIPSE_COLOR,
    MANIPULABILITY_CMAP,
    OPTIMUM_COLORS,
    SADDLE_STYLE,
    area_unit,
    draw_level_curves,
    draw_surface,
    h_limit,
    level_curves,
    level_paths,
    manipulability_axes,
    manipulability_levels,
    pair_label,
    plot_ellipses,
    plot_equal_link_optima,
    plot_H_along_q1,
    plot_manipulability,
    plot_maximiser_path,
    plot_singular_configurations,
    set_level_curves,
    set_surface,
    surface_axes,
    surface_quads,
    wrapped_path_deg,
)
from .surfaces import HeightField
from .trajectories import (
    BOUND_STYLE,
    draw_bounds,
    draw_profiles,
    joint_title,
    motion_animation,
    plot_joint_positions,
    plot_profile_cases,
    plot_profiles,
    plot_profiles_compared,
    plot_tip_path,
    profile_grid,
    profile_times,
    set_bounds,
    set_profiles,
    zoom_on_motion,
)
from .workspaces import (
    RIM_COLORS,
    draw_region,
    plot_orientation_coverage,
    plot_primary_workspace,
    plot_primary_workspaces,
    plot_sampled_workspace,
    plot_secondary_shapes,
    plot_secondary_workspace,
    plot_workspaces,
    plot_wrist_circles,
    region_path,
)

__all__ = [
    "ARM_COLOR", "BOUND_STYLE", "DPI", "ELLIPSE_COLOR", "LINK_COLORS", "MANIPULABILITY_CMAP",
    "MAX_WIDTH", "OPTIMUM_COLORS", "RIM_COLORS", "ROUND_LIMITS", "SADDLE_STYLE", "SECONDARY_COLOR",
    "WORKSPACE_COLOR", "HeightField", "SimplifiedLines", "area_unit", "base_tip_line",
    "circle_xy", "draw_arm",
    "draw_bounds", "draw_level_curves", "draw_links", "draw_profiles", "draw_region",
    "draw_surface", "ellipse_xy", "figure", "finish", "h_limit", "save_png",
    "joint_title", "legend_below", "level_curves", "level_paths", "manipulability_axes",
    "manipulability_levels", "motion_animation", "pair_label", "plot_configurations",
    "plot_dh_frames", "plot_ellipses",
    "plot_equal_link_optima", "plot_H_along_q1", "plot_joint_positions", "plot_manipulability",
    "plot_maximiser_path", "plot_orientation_coverage", "plot_primary_workspace",
    "plot_primary_workspaces", "plot_profile_cases", "plot_profiles", "plot_profiles_compared",
    "plot_sampled_workspace", "plot_secondary_shapes", "plot_secondary_workspace",
    "plot_singular_configurations", "plot_tip_path", "plot_workspaces", "plot_wrist_circles",
    "profile_grid", "profile_times", "region_path", "round_up", "set_arm", "set_bounds",
    "set_level_curves", "set_profiles", "set_surface", "snap_limit", "square_axes", "surface_axes",
    "surface_quads", "wrapped_path_deg", "zoom_on_motion",
]
