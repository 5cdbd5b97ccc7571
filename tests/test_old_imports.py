"""Every import that worked before the package was laid out in layers still works: each old
module path (``planar3r.live``, ``planar3r.kinematics``, ``planar3r.explorers.surface``...) is the
module itself under its new name, with every public name it had, and patching an old name
patches what the package uses (:mod:`planar3r._moved`).

The data below is the contract: the modules and names of the package as they were, written once
from the sources of the commit before the move. The checks run in fresh processes, so that no
module is imported already by another test.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: Every module of the package before the layers (main at 205ec4b), with the public names it
#: defined or listed in its ``__all__``: computed from ``git show 205ec4b:planar3r/<file>`` (the
#: top-level ``def``, ``class`` and assignments of each file, and its ``__all__``).
DEFINED = {
    "planar3r": (
        "CriticalPoints", "JointProfile", "ManipulabilityMaximum", "Motion", "Planar3R", "Region",
        "RestToRestPlan", "__version__", "coordinated_motion", "min_time_motion",
        "min_time_profile", "plan_rest_to_rest", "timed_profile", "wrap",
    ),
    "planar3r._checks": (
        "configuration", "finite_array", "finite_scalar", "link_lengths", "positive_bounds",
        "positive_length", "positive_scalar",
    ),
    "planar3r.a11y": (
        "EXPLORER", "FIGURE_TEXT", "FOCUS_COLOR", "SCRIPT", "STYLE", "figure_alt", "figure_text",
        "figure_text_html", "name_control", "page_helper", "paragraphs",
    ),
    "planar3r.angles": ("radians_of_degrees", "wrap", "wrap_degrees"),
    "planar3r.answers": (
        "CASES", "Candidate", "CaseRule", "Choice", "JointCase", "MotionTimes", "PrimaryWorkspace",
        "Reachability", "SINGULAR_REASON", "SecondaryPiece", "SecondaryWorkspace",
        "SingularConfiguration", "Uniqueness", "choose", "fmt", "fmt_deg", "joint_case",
        "joints_text", "motion_times", "nearest_singular", "primary_workspace", "reachability",
        "region_text", "same_time", "secondary_workspace", "singular_configurations", "uniqueness",
    ),
    "planar3r.arm": ("Planar3R",),
    "planar3r.canvas": (
        "IPYMPL_TESTED", "PRIVATE_STATE", "canvas_class", "live_figure", "png_bytes",
    ),
    "planar3r.cli": (
        "EXIT_BAD_INPUT", "MAX_SEED_DIGITS", "PROGRESS_MIN", "build_parser", "main", "progress_bar",
        "write_figures",
    ),
    "planar3r.collection": ("NOTEBOOKS", "Notebook", "notebook"),
    "planar3r.exam": (
        "A", "ARM", "A_DEG_S2", "DATA_RANGE", "DataError", "EXAM", "ExamData", "GOAL", "GRID_STEP",
        "LENGTHS", "R_A", "R_B", "START", "V", "V_DEG_S",
    ),
    "planar3r.explorers": (  # its __all__: the explorer classes, by planar3r.collection
        "SingularityExplorer", "SurfaceExplorer", "TrajectoryExplorer", "WorkspaceExplorer",
    ),
    "planar3r.explorers.singularities": (
        "ELLIPSE_SCALE", "MAP_STEP", "SINGULAR_FRACTION", "SingularityExplorer", "view_half_width",
    ),
    "planar3r.explorers.surface": (
        "LEVELS", "SINGULAR_FRACTION", "STEP", "SURFACE_POINTS", "SurfaceExplorer",
    ),
    "planar3r.explorers.trajectory": ("TrajectoryExplorer",),
    "planar3r.explorers.workspaces": ("PRESETS", "PRESET_QUESTIONS", "WorkspaceExplorer"),
    "planar3r.figures": ("ELLIPSE_POSES", "main", "write_all"),
    "planar3r.kinematics": (
        "arm_scale", "fk", "ik", "jacobian", "joint_positions", "wrist_on_base",
    ),
    "planar3r.live": (
        "BODY_TEXT_PX", "Explorer", "HIDE_ANSWERS", "HIDE_ITS", "HIDE_SOLUTION", "LIVE_DPI",
        "SHOW_ANSWERS", "SHOW_ITS", "SHOW_SOLUTION", "SliderRangeError", "angle_slider",
        "bound_slider", "figure_html", "html_table", "length_slider", "question_html",
        "spoken_name", "text", "triple", "wrap_degrees",
    ),
    "planar3r.manipulability": (
        "CriticalPoint", "CriticalPoints", "GRID_STEP", "GridMaximum", "MIN_GRID_STEP",
        "ManipulabilityMaximum", "Ridge", "critical_points", "gradient_and_hessian_of_squared",
        "grid_maximum", "manipulability", "manipulability_grid", "manipulability_squared",
        "max_manipulability", "saddle_ridges", "singular_configurations", "singular_points_deg",
        "velocity_ellipse",
    ),
    "planar3r.notebook": (
        "SCALE_RANGE", "SCALE_VARIABLE", "Table", "UNDER_TEST", "animation", "app_mode", "cell",
        "display_scale", "figure_img", "parse_scale", "setup", "table",
    ),
    "planar3r.planning": ("RestToRestPlan", "plan_rest_to_rest"),
    "planar3r.plotting": (
        "ARM_COLOR", "BOUND_STYLE", "DPI", "ELLIPSE_COLOR", "LINK_COLORS", "MANIPULABILITY_CMAP",
        "MAX_WIDTH", "OPTIMUM_COLORS", "RIM_COLORS", "ROUND_LIMITS", "SADDLE_STYLE",
        "SECONDARY_COLOR", "WORKSPACE_COLOR", "circle_xy", "draw_arm", "draw_bounds",
        "draw_level_curves", "draw_links", "draw_profiles", "draw_region", "draw_surface",
        "ellipse_xy", "figure", "finish", "joint_title", "legend_below", "level_curves",
        "manipulability_axes", "manipulability_levels", "motion_animation", "pair_label",
        "plot_H_along_q1", "plot_configurations", "plot_dh_frames", "plot_ellipses",
        "plot_equal_link_optima", "plot_joint_positions", "plot_manipulability",
        "plot_maximiser_path", "plot_orientation_coverage", "plot_primary_workspace",
        "plot_primary_workspaces", "plot_profile_cases", "plot_profiles", "plot_profiles_compared",
        "plot_sampled_workspace", "plot_secondary_shapes", "plot_secondary_workspace",
        "plot_singular_configurations", "plot_tip_path", "plot_workspaces", "plot_wrist_circles",
        "profile_grid", "profile_times", "region_path", "round_up", "set_arm", "set_bounds",
        "set_level_curves", "set_profiles", "set_surface", "snap_limit", "square_axes",
        "surface_axes", "surface_quads", "wrapped_path_deg", "zoom_on_motion",
    ),
    "planar3r.plotting.basics": (
        "ARM_COLOR", "DPI", "LINK_COLORS", "MAX_WIDTH", "MIN_FILL", "OKABE_ITO", "ROUND_LIMITS",
        "SECONDARY_COLOR", "WORKSPACE_COLOR", "circle_xy", "draw_arm", "draw_links", "ellipse_xy",
        "figure", "finish", "legend_below", "plot_configurations", "plot_dh_frames", "round_up",
        "set_arm", "snap_limit", "square_axes",
    ),
    "planar3r.plotting.manipulability": (
        "ELLIPSE_COLOR", "MANIPULABILITY_CMAP", "OPTIMUM_COLORS", "SADDLE_STYLE",
        "draw_level_curves", "draw_surface", "level_curves", "manipulability_axes",
        "manipulability_levels", "pair_label", "plot_H_along_q1", "plot_ellipses",
        "plot_equal_link_optima", "plot_manipulability", "plot_maximiser_path",
        "plot_singular_configurations", "set_level_curves", "set_surface", "surface_axes",
        "surface_quads", "wrapped_path_deg",
    ),
    "planar3r.plotting.trajectories": (
        "BOUND_STYLE", "draw_bounds", "draw_profiles", "joint_title", "motion_animation",
        "plot_joint_positions", "plot_profile_cases", "plot_profiles", "plot_profiles_compared",
        "plot_tip_path", "profile_grid", "profile_times", "set_bounds", "set_profiles",
        "zoom_on_motion",
    ),
    "planar3r.plotting.workspaces": (
        "RIM_COLORS", "draw_region", "plot_orientation_coverage", "plot_primary_workspace",
        "plot_primary_workspaces", "plot_sampled_workspace", "plot_secondary_shapes",
        "plot_secondary_workspace", "plot_workspaces", "plot_wrist_circles", "region_path",
    ),
    "planar3r.practice": (
        "ANGLE_TOL_DEG", "ANSWERS", "ANSWERS_MIME", "ANSWER_TAG", "AREA_TOL_M2", "Answer",
        "CHECK_TAG", "EXAM_REACH_M", "EXAM_VARIABLE", "GRADE_COLUMNS", "GradingError",
        "H_MAX_DIGITS", "KEY_FILE", "LENGTH_TOL_M", "NAMES", "PracticeKey", "QUESTIONS", "Question",
        "RosterError", "SECRET_FILE", "T_TOL_S", "Verdict", "answer_key", "answer_source",
        "area_tol", "check", "check_source", "grade_folder", "key_rows", "length_tol", "new_secret",
        "notebook_name", "practice_notebook", "read_roster", "read_secret", "roster_seeds",
        "setup_source", "student_seed", "verdicts", "write_grades", "write_notebook",
        "write_roster",
    ),
    "planar3r.practice._files": ("write_atomically",),
    "planar3r.practice.checking": ("ANSWERS_MIME", "Verdict", "check", "verdicts"),
    "planar3r.practice.grading": (
        "GRADE_COLUMNS", "GradingError", "MARKS", "Report", "Row", "grade_folder", "grade_notebook",
        "grades_csv", "read_key", "summary_lines", "write_chart", "write_grades",
    ),
    "planar3r.practice.key": (
        "ANGLE_TOL_DEG", "ANSWERS", "ANSWER_TAG", "AREA_TOL_M2", "Answer", "CHECK_TAG",
        "EXAM_REACH_M", "EXAM_VARIABLE", "H_MAX_DIGITS", "KEY_DECIMALS", "LENGTH_TOL_M", "NAMES",
        "PracticeKey", "QUESTIONS", "Question", "T_TOL_S", "answer_key", "area_tol", "length_tol",
        "truth_from_key",
    ),
    "planar3r.practice.notebook": (
        "answer_source", "check_source", "practice_notebook", "setup_source", "write_notebook",
    ),
    "planar3r.practice.reading": (
        "Answer", "CONSTANTS", "FUNCTIONS", "MAX_INT_BITS", "MAX_ITEMS", "MAX_NODES",
        "MAX_NOTEBOOK_BYTES", "NotebookError", "UnreadableError", "answers_in_source", "evaluate",
        "read_notebook", "recorded_answers",
    ),
    "planar3r.practice.roster": (
        "HEADER_NAMES", "KEY_COLUMNS", "KEY_FILE", "RosterError", "SECRET_BYTES", "SECRET_FILE",
        "SEED_MODULUS", "STUDENT_ID", "check_secret", "key_row", "key_rows", "new_secret",
        "notebook_name", "read_roster", "read_secret", "roster_seeds", "student_seed",
        "write_roster",
    ),
    "planar3r.solution": ("Solution", "build_solution", "solution_markdown"),
    "planar3r.tolerances": (
        "BOUNDS_RTOL", "CASE_B_RTOL", "CHECK_EDGE_DEG", "CHECK_EDGE_RTOL", "CONTAINS_RTOL",
        "CRITICAL_MERGE_RAD", "CRITICAL_RTOL", "CRITICAL_ZERO_RAD", "FOLDED_TIP_RTOL",
        "GRID_END_RAD", "HALF_TURN_RTOL", "MAXIMISER_GTOL", "MIN_TIME_RTOL", "NEGATIVE_LENGTH_RTOL",
        "NO_MOTION_RAD", "RADIANS_SLACK_RAD", "RADIUS_RTOL", "RIM_RTOL", "SINGULAR_FRACTION",
        "TIME_RTOL",
    ),
    "planar3r.trajectory": (
        "JointProfile", "Motion", "case_b_displacement", "coordinated_motion", "min_time_motion",
        "min_time_profile", "timed_profile",
    ),
    "planar3r.variant": (
        "GOAL_Q2_RANGE_DEG", "MAX_TRIES", "MIN_CASE_MARGIN", "MIN_DISPLACEMENT_DEG",
        "MIN_SECONDARY_WIDTH", "MIN_TIME_GAP_S", "draw_variant", "good_exam_problems",
        "statement_markdown",
    ),
    "planar3r.workspace": (
        "Region", "RimPose", "innermost_configuration", "interval_is_empty", "orientations_reached",
        "primary_workspace", "secondary_pieces", "secondary_rim_configurations",
        "secondary_workspace", "snap", "two_link_workspace",
    ),
}

#: The public names each of them had from another module of the package (``from .x import y``):
#: they worked too (``planar3r.live.live_figure``, ``answers.TIME_RTOL``).
HANDED_ON = {
    "planar3r.answers": ("TIME_RTOL",),  # documented in the README ("Limits")
    "planar3r.arm": ("GRID_STEP", "finite_array", "positive_length"),
    "planar3r.canvas": ("display_scale",),
    "planar3r.cli": (
        "DataError", "ExamData", "Solution", "build_solution", "draw_variant", "solution_markdown",
        "statement_markdown",
    ),
    "planar3r.exam": ("Planar3R", "RestToRestPlan", "plan_rest_to_rest", "radians_of_degrees"),
    "planar3r.explorers": ("NOTEBOOKS",),
    "planar3r.explorers.singularities": (
        "Planar3R", "manipulability_grid", "singular_points_deg", "velocity_ellipse",
    ),
    "planar3r.explorers.surface": (
        "Planar3R", "manipulability", "manipulability_grid", "max_manipulability",
        "singular_points_deg",
    ),
    "planar3r.explorers.trajectory": (
        "Explorer", "LIVE_DPI", "Motion", "Planar3R", "RestToRestPlan", "angle_slider",
        "bound_slider", "coordinated_motion", "figure_html", "min_time_profile",
        "plan_rest_to_rest", "question_html", "radians_of_degrees", "text", "triple",
    ),
    "planar3r.explorers.workspaces": (
        "Explorer", "LIVE_DPI", "Planar3R", "Region", "SECONDARY_COLOR", "circle_xy", "draw_arm",
        "draw_region", "figure_html", "html_table", "length_slider", "question_html", "region_path",
        "set_arm", "square_axes", "text", "triple",
    ),
    "planar3r.figures": ("NOTEBOOKS", "plan_rest_to_rest"),
    "planar3r.kinematics": ("RIM_RTOL", "finite_scalar", "link_lengths", "wrap"),
    "planar3r.live": ("app_mode", "display_scale", "live_figure", "positive_scalar"),
    "planar3r.planning": (
        "Motion", "Planar3R", "finite_array", "min_time_motion", "min_time_profile",
        "positive_bounds", "wrap", "wrist_on_base",
    ),
    "planar3r.plotting.basics": ("Planar3R", "velocity_ellipse"),
    "planar3r.plotting.manipulability": (
        "GRID_STEP", "Planar3R", "draw_arm", "draw_links", "ellipse_xy", "figure", "finish",
        "legend_below", "manipulability_grid", "singular_points_deg", "square_axes",
        "velocity_ellipse", "wrap",
    ),
    "planar3r.plotting.trajectories": (
        "Motion", "Planar3R", "draw_arm", "figure", "finish", "legend_below", "min_time_profile",
        "set_arm", "square_axes",
    ),
    "planar3r.plotting.workspaces": (
        "Planar3R", "Region", "SECONDARY_COLOR", "WORKSPACE_COLOR", "circle_xy", "draw_arm",
        "draw_links", "figure", "finish", "legend_below", "orientations_reached", "square_axes",
    ),
    "planar3r.practice.grading": (
        "DataError", "ExamData", "KEY_COLUMNS", "KEY_FILE", "MAX_NOTEBOOK_BYTES", "NAMES",
        "NotebookError", "draw_variant", "read_notebook", "truth_from_key", "verdicts",
        "write_atomically",
    ),
    "planar3r.practice.key": ("DataError", "ExamData", "GRID_STEP", "RestToRestPlan", "wrap"),
    "planar3r.practice.notebook": (
        "ANGLE_TOL_DEG", "ANSWERS", "ANSWER_TAG", "CHECK_TAG", "EXAM_VARIABLE", "ExamData",
        "H_MAX_DIGITS", "LENGTH_TOL_M", "QUESTIONS", "T_TOL_S", "statement_markdown",
        "write_atomically",
    ),
    "planar3r.practice.reading": ("ANSWERS_MIME", "ANSWER_TAG", "CHECK_TAG", "NAMES"),
    "planar3r.practice.roster": (
        "ExamData", "NAMES", "answer_key", "draw_variant", "write_atomically", "write_notebook",
    ),
    "planar3r.solution": (
        "DataError", "ExamData", "GRID_STEP", "ManipulabilityMaximum", "Region", "fmt", "wrap",
    ),
    "planar3r.trajectory": (
        "BOUNDS_RTOL", "CASE_B_RTOL", "MIN_TIME_RTOL", "NO_MOTION_RAD", "configuration",
        "finite_array", "finite_scalar", "positive_bounds", "positive_scalar", "wrap",
    ),
    "planar3r.variant": ("ExamData", "wrap"),
    "planar3r.workspace": (
        "CONTAINS_RTOL", "FOLDED_TIP_RTOL", "RADIUS_RTOL", "link_lengths", "wrap",
    ),
}
#: Where each of them is now: the same module object, under this name (``planar3r.notebook``,
#: split in two, is in :data:`SPLIT`).
NOW = {
    "planar3r": "planar3r",
    "planar3r._checks": "planar3r.core._checks",
    "planar3r.a11y": "planar3r.ui.a11y",
    "planar3r.angles": "planar3r.core.angles",
    "planar3r.answers": "planar3r.exam.answers",
    "planar3r.arm": "planar3r.core.arm",
    "planar3r.canvas": "planar3r.ui.canvas",
    "planar3r.cli": "planar3r.cli",
    "planar3r.collection": "planar3r.ui.collection",
    "planar3r.exam": "planar3r.exam",
    "planar3r.explorers": "planar3r.ui.explorers",
    "planar3r.explorers.singularities": "planar3r.ui.explorers.singularities",
    "planar3r.explorers.surface": "planar3r.ui.explorers.surface",
    "planar3r.explorers.trajectory": "planar3r.ui.explorers.trajectory",
    "planar3r.explorers.workspaces": "planar3r.ui.explorers.workspaces",
    "planar3r.figures": "planar3r.figures",
    "planar3r.kinematics": "planar3r.core.kinematics",
    "planar3r.live": "planar3r.ui.live",
    "planar3r.manipulability": "planar3r.core.manipulability",
    "planar3r.planning": "planar3r.core.planning",
    "planar3r.plotting": "planar3r.plotting",
    "planar3r.plotting.basics": "planar3r.plotting.basics",
    "planar3r.plotting.manipulability": "planar3r.plotting.manipulability",
    "planar3r.plotting.trajectories": "planar3r.plotting.trajectories",
    "planar3r.plotting.workspaces": "planar3r.plotting.workspaces",
    "planar3r.practice": "planar3r.practice",
    "planar3r.practice._files": "planar3r.practice._files",
    "planar3r.practice.checking": "planar3r.practice.checking",
    "planar3r.practice.grading": "planar3r.practice.grading",
    "planar3r.practice.key": "planar3r.practice.key",
    "planar3r.practice.notebook": "planar3r.practice.notebook",
    "planar3r.practice.reading": "planar3r.practice.reading",
    "planar3r.practice.roster": "planar3r.practice.roster",
    "planar3r.solution": "planar3r.exam.solution",
    "planar3r.tolerances": "planar3r.core.tolerances",
    "planar3r.trajectory": "planar3r.core.trajectory",
    "planar3r.variant": "planar3r.exam.variant",
    "planar3r.workspace": "planar3r.core.workspace",
}

#: The module that was split, by its old name: where each of its names is now.
SPLIT = {
    "planar3r.notebook": {
        "planar3r.ui.environment": ("SCALE_RANGE", "SCALE_VARIABLE", "UNDER_TEST", "app_mode",
                                    "display_scale", "parse_scale"),
        "planar3r.ui.cells": ("Table", "animation", "cell", "figure_img", "setup", "table"),
    },
}

#: An old module that is a package's face now: its own names are defined in this module of it.
DEFINED_IN = {"planar3r.exam": "planar3r.exam.data"}


def run(script: str, *args: str) -> str:
    """Run ``script`` in a fresh Python (as an instructor's script runs); its stdout."""
    done = subprocess.run([sys.executable, "-c", script, *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


CHECK_NAMES = """
import importlib, json, sys

defined, handed_on, now, split, defined_in, first = json.loads(sys.argv[1])
if first == "new":
    for name in [*now.values(), *(m for parts in split.values() for m in parts)]:
        importlib.import_module(name)
problems = []
for old, names in defined.items():
    found = {}
    exec(f"from {old} import {', '.join(names)}" if names else f"import {old}", found)
    module = importlib.import_module(old)
    if sys.modules[old] is not module:
        problems.append(f"{old}: sys.modules holds another module")
    if old in split:
        homes = {name: part for part, held in split[old].items() for name in held}
        assert sorted(homes) == sorted(names), old
    else:
        new = importlib.import_module(now[old])
        if module is not new:
            problems.append(f"{old} is not {now[old]}")
        homes = dict.fromkeys(names, defined_in.get(old, now[old]))
    for name in names:
        if found[name] is not getattr(importlib.import_module(homes[name]), name):
            problems.append(f"{old}.{name} is not {homes[name]}.{name}")
    for name in handed_on.get(old, ()):
        if not hasattr(module, name):
            problems.append(f"{old}.{name} is missing")
files = {}
for module in list(sys.modules.values()):
    if getattr(module, "__name__", "").startswith("planar3r") and getattr(module, "__file__", None):
        files.setdefault(module.__file__, set()).add(id(module))
problems += [f"{f} loaded twice" for f, ids in files.items() if len(ids) > 1]
print(json.dumps(problems))
"""


@pytest.mark.parametrize("first", ["old", "new"])
def test_every_old_module_is_the_module_itself_with_every_name_it_had(first):
    data = json.dumps([DEFINED, HANDED_ON, NOW, SPLIT, DEFINED_IN, first])
    assert json.loads(run(CHECK_NAMES, data)) == []


def test_the_old_modules_are_attributes_of_the_package_as_before():
    run("""
import importlib, sys
import planar3r

# the notebooks' first cells, word for word
from planar3r import Planar3R, answers, exam, plotting
from planar3r.notebook import animation, setup, table, SCALE_VARIABLE, parse_scale
from planar3r.manipulability import velocity_ellipse
from planar3r.workspace import orientations_reached
from planar3r.explorers.workspaces import WorkspaceExplorer
from planar3r.collection import notebook

assert answers is planar3r.exam.answers and exam is sys.modules["planar3r.exam"]
assert planar3r.explorers.WorkspaceExplorer is WorkspaceExplorer
assert notebook("01").explorer_class() is WorkspaceExplorer
for old in sys.argv[1:]:
    module = getattr(planar3r, old.split(".")[1])
    assert module is importlib.import_module(old), old
    assert old.split(".")[1] in dir(planar3r), old
""", *[old for old in [*NOW, *SPLIT] if old.count(".") == 1 and NOW.get(old) != old])


def test_reading_an_old_attribute_imports_it_and_a_wrong_one_is_an_attribute_error():
    run("""
import sys
import planar3r

assert "planar3r.kinematics" not in sys.modules
assert planar3r.kinematics.fk is sys.modules["planar3r.core.kinematics"].fk
try:
    planar3r.no_such_module
except AttributeError as error:
    assert "no_such_module" in str(error)
else:
    raise AssertionError("planar3r.no_such_module")
""")


def test_patching_an_old_name_patches_what_the_package_uses():
    run("""
from unittest import mock

import planar3r.exam
import planar3r.kinematics
import planar3r.live
import planar3r.notebook
import planar3r.ui.cells as cells
import planar3r.ui.environment as environment
from planar3r.core import kinematics
from planar3r.ui import canvas, live
from planar3r.ui.explorers import surface

with mock.patch("planar3r.live.live_figure") as fake:
    assert live.live_figure is fake
assert live.live_figure is canvas.live_figure
with mock.patch("planar3r.kinematics.fk") as fake:
    assert kinematics.fk is fake and planar3r.kinematics.fk is fake
with mock.patch.object(planar3r.live, "Explorer") as fake:
    assert live.Explorer is fake
with mock.patch("planar3r.explorers.surface.max_manipulability") as fake:
    assert surface.max_manipulability is fake
with mock.patch("planar3r.exam.EXAM", "patched"):
    assert surface.exam.EXAM == "patched"  # the explorers read the exam's data through its face

# the split module: each name is read, set and deleted where it lives now
original = environment.display_scale
with mock.patch("planar3r.notebook.display_scale", return_value=2.0) as fake:
    assert environment.display_scale is fake and environment.display_scale() == 2.0
assert environment.display_scale is original
assert "display_scale" not in vars(planar3r.notebook)
with mock.patch("planar3r.notebook.UNDER_TEST", "patched"):
    assert environment.UNDER_TEST == "patched"
with mock.patch.object(planar3r.notebook, "table") as fake:
    assert cells.table is fake
assert cells.table is planar3r.notebook.table
""")


def test_pickles_that_name_the_old_modules_still_load():
    run("""
import pickle

from planar3r.core.workspace import Region
from planar3r.ui.cells import Table

assert pickle.loads(b"cplanar3r.workspace\\nRegion\\n.") is Region
assert pickle.loads(b"cplanar3r.notebook\\nTable\\n.") is Table
""")


def _imported(path: Path) -> list[str]:
    """Every module an import in ``path`` names (``from planar3r import answers``: also
    ``planar3r.answers``), relative imports made absolute."""
    parts = path.relative_to(ROOT).with_suffix("").parts
    package = ".".join(parts[:-1])  # of a module, or of an __init__.py: its folder
    names = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                base = f"{anchor}.{base}" if base else anchor
            names += [base, *(f"{base}.{alias.name}" for alias in node.names)]
    return names


def test_the_projects_own_code_imports_the_new_names():
    """Only the notebooks (and this test) name the old modules: the rest imports them where they
    are, without the finder."""
    old = {name for name in [*NOW, *SPLIT] if NOW.get(name) != name}
    here = Path(__file__).resolve()
    files = [p for folder in ("planar3r", "tests", "tools", "benchmarks")
             for p in (ROOT / folder).rglob("*.py")
             if p != here and p.name != "_moved.py"]
    offenders = [f"{p.relative_to(ROOT)}: {name}" for p in files for name in _imported(p)
                 if name in old or any(name.startswith(f"{o}.") for o in old)]
    assert offenders == []
