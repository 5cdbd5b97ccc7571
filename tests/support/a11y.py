"""What the accessibility tests share: axe-core (an npm package, installed by ``.ci/run`` into
``tests/browser/axe/node_modules``) run on a page, and the keyboard's path through it."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from support.browser import browser_required

AXE = (Path(__file__).resolve().parents[1] / "browser" / "axe" / "node_modules" / "axe-core"
       / "axe.min.js")
#: The WCAG 2.1 A and AA rules of axe-core.
WCAG_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
#: What must never be found.
BLOCKING = ("serious", "critical")


def axe_source() -> str:
    """axe-core's script, or a skip saying how to install it (a failure when required)."""
    if not AXE.is_file():
        reason = ("axe-core is not installed: npm ci --prefix tests/browser/axe (.ci/run does "
                  "it)")
        if browser_required() or os.environ.get("PLANAR3R_REQUIRE_AXE"):
            pytest.fail(reason, pytrace=False)
        pytest.skip(reason)
    return AXE.read_text(encoding="utf-8")


def axe_violations(page, selector: str | None = None) -> list[dict]:
    """The serious and critical WCAG 2.1 A/AA violations axe-core finds in the page (or in the
    elements matching ``selector``), each as axe reports it."""
    if not page.evaluate("() => typeof window.axe !== 'undefined'"):
        page.add_script_tag(content=axe_source())
    result = page.evaluate(
        """([selector, tags]) => axe.run(selector ? {include: [[selector]]} : document,
                                       {runOnly: {type: 'tag', values: tags}})""",
        [selector, WCAG_TAGS])
    return [v for v in result["violations"] if v["impact"] in BLOCKING]


def describe(violations: list[dict]) -> str:
    return "\n".join(
        f"- {v['id']} ({v['impact']}): {v['help']}; "
        + "; ".join(f"{n['target']}: {n['failureSummary'][:200]}" for n in v["nodes"][:4])
        for v in violations)


#: What the focused element is, for the keyboard walk: a short description, whether it lies in
#: the figure (ipympl's canvas or toolbar), and its focus ring's width (px).
FOCUSED = """() => {
  const el = document.activeElement;
  if (!el || el === document.body) return null;
  const style = getComputedStyle(el);
  const slider = el.closest('.widget-slider');
  const label = slider && slider.querySelector('.widget-label');
  return {
    tag: el.tagName.toLowerCase(),
    role: el.getAttribute('role') || '',
    name: el.getAttribute('aria-label') || el.getAttribute('title') || el.innerText.trim(),
    text: (el.innerText || '').trim(),
    slider: label ? label.innerText.trim() : '',
    valuetext: el.getAttribute('aria-valuetext') || '',
    canvas: el.classList.contains('jupyter-matplotlib-canvas-div'),
    explorer: !!el.closest('.p3r-explorer'),
    toolbar: !!el.closest('.jupyter-matplotlib-toolbar'),
    outline: style.outlineStyle !== 'none' ? parseFloat(style.outlineWidth) : 0,
    boxShadow: style.boxShadow !== 'none',
  };
}"""


def tab_walk(page, start, presses: int, key: str = "Tab") -> list[dict]:
    """Focus ``start`` (a locator), then press ``key`` ``presses`` times: what had the focus
    after each press (None: the page's body)."""
    start.focus()
    seen = [page.evaluate(FOCUSED)]
    for _ in range(presses):
        page.keyboard.press(key)
        seen.append(page.evaluate(FOCUSED))
    return seen
