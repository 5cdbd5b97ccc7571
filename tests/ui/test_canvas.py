"""planar3r.ui.canvas overrides private parts of ipympl and matplotlib's web canvas: this test fails
on a version that changes them, so that the overrides are revisited rather than silently wrong."""

from __future__ import annotations

import inspect
from importlib.metadata import version

from matplotlib.backends.backend_webagg_core import FigureCanvasWebAggCore

from planar3r.ui import canvas


def _version(text: str) -> tuple[int, ...]:
    return tuple(int(part) for part in text.split(".")[:3] if part.isdigit())


def test_the_installed_ipympl_is_a_version_the_overrides_were_written_for():
    low, high = canvas.IPYMPL_TESTED
    assert low <= _version(version("ipympl")) < high, (
        f"ipympl {version('ipympl')}: planar3r.ui.canvas was written for {low} <= version "
        f"< {high}; check LiveCanvas.get_diff_image and syncing_data_url against it, then widen "
        "the range (and the bound in pyproject.toml)")


def test_the_requirements_bound_ipympl_below_the_next_minor_version():
    from pathlib import Path

    root = Path(canvas.__file__).resolve().parents[2]
    high = ".".join(str(v) for v in canvas.IPYMPL_TESTED[1])
    assert f"ipympl>=0.9.4,<{high}" in (root / "pyproject.toml").read_text()


def test_matplotlibs_diff_image_still_keeps_the_state_the_override_uses():
    """LiveCanvas.get_diff_image re-implements FigureCanvasWebAggCore.get_diff_image on its
    private state: the original must still read and write exactly those attributes."""
    source = inspect.getsource(FigureCanvasWebAggCore.get_diff_image)
    for name in canvas.PRIVATE_STATE:
        assert f"self.{name}" in source, name
    assert "set_image_mode" in source and "buffer_rgba" in source
    fig = canvas.live_figure(2, 1, dpi=20)
    for name in canvas.PRIVATE_STATE:
        assert hasattr(fig.canvas, name), name


def test_ipympls_canvas_still_has_the_data_url_switch():
    """ipympl's Canvas turns the snapshot syncing on in __init__ and reads it when it sends a
    frame: the switch planar3r.ui.canvas turns off must still be that attribute."""
    from ipympl.backend_nbagg import Canvas

    assert "self.syncing_data_url = True" in inspect.getsource(Canvas.__init__)
    assert "syncing_data_url" in inspect.getsource(Canvas)
    fig = canvas.live_figure(2, 1, dpi=20)
    assert fig.canvas.syncing_data_url is False


def test_the_toolbar_is_ipympls_built_without_a_warning_and_ipympls_manager_still_builds_so():
    """live_figure builds ipympl's toolbar itself (canvas.manager_class): a figure warns of
    nothing, with every warning an error, and has ipympl's toolbar, whose buttons work; the
    manager it replaces must still build its toolbar the way manager_class does."""
    import warnings

    from ipympl.backend_nbagg import FigureManager, Toolbar

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fig = canvas.live_figure(2, 1, dpi=20)
    toolbar = fig.canvas.toolbar
    assert isinstance(toolbar, Toolbar) and toolbar is fig.canvas.manager.toolbar
    assert toolbar.canvas is fig.canvas
    assert [item[0] for item in toolbar.toolitems][:2] == ["Home", "Back"]
    toolbar.pan()  # a button the page sends: the matplotlib toolbar's state changes
    assert toolbar.mode.name == "PAN"
    source = inspect.getsource(FigureManager.__init__)
    assert "self.toolbar = Toolbar(self.canvas)" in source
    assert "self.web_sockets = [self.canvas]" in source
