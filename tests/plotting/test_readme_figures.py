"""The README's pictures are the ones the package draws now (``make figures`` regenerates them)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from matplotlib import image

from planar3r import figures

DOCS = Path(__file__).resolve().parents[2] / "docs"


@pytest.mark.slow
def test_committed_readme_figures_match_what_make_figures_draws(tmp_path):
    fresh = figures.write_all(tmp_path)
    assert fresh, "no figures written"
    for path in fresh:
        committed = DOCS / path.name
        assert committed.exists(), f"docs/{path.name} missing: run `make figures`"
        old, new = image.imread(committed), image.imread(path)
        assert old.shape == new.shape, f"docs/{path.name} is stale: run `make figures`"
        # Tolerant of font rasterisation across versions, not of a changed picture.
        difference = np.abs(old[..., :3] - new[..., :3]).mean()
        assert difference < 0.01, f"docs/{path.name} is stale ({difference:.3f}): make figures"
