"""The notebooks' live side, on top of the exam and the pictures: what runs in a kernel with
ipywidgets and ipympl.

- :mod:`~planar3r.ui.environment` -- where a notebook runs: app mode, display scale, a test;
- :mod:`~planar3r.ui.cells` -- the first cell's :func:`~planar3r.ui.cells.setup`, tables, the
  arm's animation;
- :mod:`~planar3r.ui.a11y` -- text alternatives, names of controls, keyboard focus;
- :mod:`~planar3r.ui.canvas` -- the live figure's ipympl canvas;
- :mod:`~planar3r.ui.live` -- :class:`~planar3r.ui.live.Explorer`: sliders, a live figure and a
  readout, made of :mod:`~planar3r.ui.views` (what each exam question shows, rendered into the
  readout, the text alternative and the solution panels), :mod:`~planar3r.ui.layers` (the
  figure drawn in layers), :mod:`~planar3r.ui.reveal` (answers held back, question by
  question, with those a question builds on, and the solutions),
  :mod:`~planar3r.ui.sliders` (sliders that take only valid values) and
  :mod:`~planar3r.ui.markup` (the readouts' HTML);
- :mod:`~planar3r.ui.explorers` -- one interactive section per notebook;
- :mod:`~planar3r.ui.collection` -- the registry of the notebooks.

Importing this package imports none of them (ipywidgets is loaded by the modules that need it).
"""
