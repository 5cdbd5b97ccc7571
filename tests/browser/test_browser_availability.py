"""Without Chromium the browser tests skip with a message saying how to get it, except where
PLANAR3R_REQUIRE_BROWSER=1 (CI): there they fail. No browser is needed to check this."""

from __future__ import annotations

import pytest
from _pytest.outcomes import Failed, Skipped
from support import browser as browser_support


@pytest.fixture
def no_chromium(monkeypatch):
    monkeypatch.setattr(browser_support, "chromium_executable", lambda: None)


def test_missing_chromium_skips_with_how_to_install_it(no_chromium, monkeypatch):
    monkeypatch.delenv("PLANAR3R_REQUIRE_BROWSER", raising=False)
    with pytest.raises(Skipped, match="apt-get install chromium"):
        browser_support.chromium_or_skip()


def test_missing_chromium_fails_where_the_browser_is_required(no_chromium, monkeypatch):
    monkeypatch.setenv("PLANAR3R_REQUIRE_BROWSER", "1")
    with pytest.raises(Failed, match="apt-get install chromium"):
        browser_support.chromium_or_skip()


def test_ci_requires_the_browser_and_installs_it_with_apt():
    script = (browser_support.ROOT / ".ci" / "run").read_text()
    assert "export PLANAR3R_REQUIRE_BROWSER=1" in script
    assert "apt-get install" in script and "chromium" in script
    assert "playwright install" not in script
