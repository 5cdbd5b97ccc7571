"""The browser rows of the benchmark (``python -m benchmarks --only browser``) measure what they
say, here with a few presses: every press on every explorer's sliders is answered with new
pixels, answers hidden and shown. Nothing here is about time: the numbers are the benchmark's
to report (``make bench``), not a test's to assert."""

from __future__ import annotations

import pytest

from benchmarks import browser as bench
from planar3r.ui.collection import NOTEBOOKS

pytestmark = [pytest.mark.browser, pytest.mark.slow]


def test_every_key_press_of_the_benchmark_is_answered_with_new_pixels(browser, voila):
    rows = []
    for entry in NOTEBOOKS:
        rows += bench.measure(browser, voila, entry, presses=2, quick=True, warmup=1)
    assert not [r.note for r in rows if "errors" in r.name], "the page reported errors"
    for entry in NOTEBOOKS:
        for mode in ("hidden", "shown"):
            name = f"answers {mode}"
            row = next((r for r in rows if r.name.startswith(entry.number) and
                        "browser key → pixels" in r.name and r.name.endswith(name)), None)
            assert row is not None, f"no row {entry.number} … {name}"
            assert len(row.samples) >= 2, row.note
            assert all(sample > 0 for sample in row.samples), row.samples
            assert "unanswered" not in row.note and "same picture" not in row.note, row.note
            assert len(row.cpu) == len(row.samples), "the kernel's CPU time was not measured"
            assert row.groups and all(row.groups.values()), "no presses by slider"
        # every press split into its parts, from the kernel's record of its frame
        profile = next(r for r in rows if r.name.startswith(entry.number)
                       and "where a press's time goes" in r.name)
        assert len(profile.samples) >= 4, profile.note
        assert "compute" in profile.note and "decode" in profile.note, profile.note
