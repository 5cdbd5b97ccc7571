"""Canaries of the accessibility fixes the collection makes to ipywidgets and ipympl from outside
(planar3r/ui/a11y.py): each fails when the upstream code it works around changes, so that the fix is
looked at again (removed, once upstream fixes it)."""

from __future__ import annotations

from pathlib import Path

import ipympl
import ipywidgets

from planar3r.ui import a11y
from planar3r.ui.canvas import IPYMPL_TESTED


def _bundle(package: str) -> str:
    """The JavaScript of a JupyterLab extension installed with the environment."""
    import sys

    root = Path(sys.prefix) / "share" / "jupyter" / "labextensions" / package / "static"
    return "".join(p.read_text(errors="replace") for p in sorted(root.glob("*.js")))


def test_ipympl_still_takes_every_key_so_the_tab_fix_is_needed():
    # ipympl's key handler stops and prevents every key, Tab too (the keyboard trap that the
    # page script's capture-phase listener undoes).
    version = tuple(int(x) for x in ipympl.__version__.split(".")[:3])
    assert IPYMPL_TESTED[0] <= version < IPYMPL_TESTED[1]
    source = _bundle("jupyter-matplotlib")
    assert "key_event" in source and "stopPropagation(),t.preventDefault()" in source.replace(
        "e.stopPropagation(),e.preventDefault()", "t.stopPropagation(),t.preventDefault()"), \
        "ipympl's key handler changed: check whether Tab still is trapped (planar3r/ui/a11y.py)"
    assert 'setAttribute("tabindex","0")' in source


def test_ipywidgets_still_puts_the_tooltip_on_the_label_not_on_the_slider_handle():
    # The page script reads a slider's name from its tooltip, which ipywidgets 8 sets as the
    # label's title; the handle (role="slider") gets no aria-label of its own.
    assert ipywidgets.__version__.startswith("8.")
    source = _bundle("@jupyter-widgets/jupyterlab-manager")
    after = source.split('role="slider"')
    assert len(after) == 1 or "aria-label" not in after[1][:200]
    assert "updateTooltip" in source


def test_the_page_script_is_installed_once_and_names_sliders_from_their_tooltip():
    helper = a11y.page_helper()
    assert helper.value.count("onerror=") == 1
    assert "aria-valuetext" in a11y.SCRIPT and "stopPropagation" in a11y.SCRIPT
    assert "'Tab'" in a11y.SCRIPT


def test_ipympl_still_snapshots_its_canvas_on_every_frame_so_the_frame_script_is_needed():
    # ipympl 0.10's handle_binary makes a blob URL of the frame, then a data URL of its whole
    # offscreen canvas for a model attribute that its sync drops: planar3r.ui.canvas's
    # FRAME_SCRIPT answers that call (right after an image/png blob URL, on a canvas outside
    # the document) with an empty URL.
    from planar3r.ui.frames import FRAME_SCRIPT

    source = _bundle("jupyter-matplotlib")
    handler = source[source.index("handle_binary("):][:400]
    assert 'type:"image/png"' in handler and "createObjectURL" in handler, handler
    assert 'this.set("_data_url",this.offscreen_canvas.toDataURL())' in handler, handler
    assert "delete i.attrs._data_url" in source.replace("delete e.attrs._data_url",
                                                         "delete i.attrs._data_url")
    assert "isConnected" in FRAME_SCRIPT and "image/png" in FRAME_SCRIPT
    assert FRAME_SCRIPT in a11y.page_helper().value.replace("&#x27;", "'").replace(
        "&quot;", '"').replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&")
