"""The README's pictures, generated from the package itself:  python -m planar3r.figures docs

Run again (``make figures``) whenever the code that draws them changes; the PNGs are committed.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from . import exam, plotting
from .planning import plan_rest_to_rest


def plot_ellipses(arm, qs_deg) -> Figure:
    """The arm in a few configurations with its velocity manipulability ellipse (m/s per rad/s,
    drawn at 0.3 scale), one of them singular."""
    fig = Figure(figsize=(5, 5), layout="constrained")
    ax = fig.subplots()
    colors = ["tab:blue", "tab:green", "tab:red"]
    for q_deg, color in zip(qs_deg, colors, strict=False):
        q = np.radians(q_deg)
        H = float(arm.manipulability(q[1], q[2]))
        plotting.draw_arm(ax, arm, q, color=color,
                          label=f"q = ({q_deg[0]:g}°, {q_deg[1]:g}°, {q_deg[2]:g}°), H = {H:.3f}")
        ax.plot(*plotting.ellipse_xy(arm, q, scale=0.3).T, color=color, linewidth=1.5)
    plotting.square_axes(ax, sum(arm.lengths), "Velocity manipulability ellipses (scale 0.3)")
    ax.legend(loc="lower left", fontsize="small")
    return fig


def write_all(folder: Path) -> list[Path]:
    """Write the README's PNGs into ``folder``; return their paths."""
    folder.mkdir(parents=True, exist_ok=True)
    arm = exam.ARM
    plan = plan_rest_to_rest(arm, exam.R_A, exam.R_B, exam.V, exam.A)
    figures = {
        "01_workspaces.png": plotting.plot_workspaces(arm),
        "02_singularities.png": plot_ellipses(arm, [(30, 60, 45), (120, 90, -90), (0, 0, 180)]),
        "03_manipulability.png": plotting.plot_manipulability(arm),
        "04_profiles.png": plotting.plot_profiles(plan.best, exam.V, exam.A),
    }
    paths = []
    for name, fig in figures.items():
        path = folder / name
        fig.savefig(path, dpi=72, metadata={"Software": None})
        paths.append(path)
    return paths


def main(argv: list[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    for path in write_all(Path(argv[0] if argv else "docs")):
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
