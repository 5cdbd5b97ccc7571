"""The notebooks' interactive sections, one module per notebook, each an
:class:`planar3r.live.Explorer`:

- :mod:`planar3r.explorers.workspaces` (01): link-length sliders redraw both workspaces;
- :mod:`planar3r.explorers.singularities` (02): joint sliders move the arm and its ellipse;
- :mod:`planar3r.explorers.surface` (03): the H surface, contours and optimum, live;
- :mod:`planar3r.explorers.trajectory` (04): bound sliders replan the minimum-time motion.

They live in the package, not in the notebooks, so that the benchmark and the tests call the
same callbacks the sliders do. :mod:`planar3r.collection` says which notebook shows which.
"""
