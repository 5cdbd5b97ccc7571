"""The README's pictures, generated from the package itself:  python -m planar3r.figures docs

Run again (``make figures``) whenever the code that draws them changes; the PNGs are committed.
They are drawn by the same functions as the notebooks' figures, at the same size and resolution
(:data:`planar3r.plotting.DPI`), so they are legible at 100 % and on a projector.
"""

from __future__ import annotations

import sys
from pathlib import Path

from . import exam, plotting
from .core.planning import plan_rest_to_rest
from .ui.collection import NOTEBOOKS

#: The configurations (deg) of the README's velocity-ellipse picture, the last one singular.
ELLIPSE_POSES = [(30, 60, 45), (120, 90, -90), (0, 0, 180)]


def write_all(folder: Path) -> list[Path]:
    """Write the README's PNGs into ``folder``; return their paths."""
    folder.mkdir(parents=True, exist_ok=True)
    arm = exam.ARM
    best = plan_rest_to_rest(arm, exam.R_A, exam.R_B, exam.V, exam.A).best
    assert best is not None  # the exam's poses are reachable
    pictures = {  # by notebook (planar3r.ui.collection names each picture's file)
        "01": lambda: plotting.plot_workspaces(arm),
        "02": lambda: plotting.plot_ellipses(arm, ELLIPSE_POSES),
        "03": lambda: plotting.plot_manipulability(arm),
        "04": lambda: plotting.plot_profiles(best, exam.V, exam.A),
    }
    missing = [n.number for n in NOTEBOOKS if n.number not in pictures]
    if missing:
        raise RuntimeError(f"no README picture is drawn for notebook(s) {', '.join(missing)}")
    paths = []
    for entry in NOTEBOOKS:
        draw = pictures[entry.number]
        path = folder / entry.picture
        plotting.save_png(draw(), path)
        paths.append(path)
    return paths


def main(argv: list[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    for path in write_all(Path(argv[0] if argv else "docs")):
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
