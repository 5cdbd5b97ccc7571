"""What a slider costs: the benchmark behind ``make bench`` (``python -m benchmarks``).

- :mod:`benchmarks.grid`: ``H`` on the exam's 315 x 315 grid, 1000 x 1000 and 2000 x 2000,
  against the exam's double loop written in Python;
- :mod:`benchmarks.sliders`: every notebook's sliders, from the new value to the drawn frame;
- :mod:`benchmarks.notebooks`: all notebooks re-executed by nbval;
- :mod:`benchmarks.present`: time to interactive of ``make present`` in a real browser, warm
  and from a cold start.

It prints a Markdown table (median, spread, samples, budget) under a description of the machine,
and asserts nothing about time.
"""
