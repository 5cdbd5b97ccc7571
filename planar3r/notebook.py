"""The first cell of every notebook: the same set-up in JupyterLab, Voila, VS Code and Colab.

>>> from planar3r.notebook import setup
"""

from __future__ import annotations

import os
import sys

#: True when a test (nbval, the benchmark) executes the notebook: long animations are shortened.
UNDER_TEST = os.environ.get("PLANAR3R_UNDER_TEST", "") not in ("", "0")


def setup() -> None:
    """Static figures inline at a modest resolution, short numpy printing, and on Colab the
    widget manager that ipympl and ipywidgets need."""
    import matplotlib
    import numpy as np

    matplotlib.rcParams.update({
        "figure.dpi": 80,
        "savefig.dpi": 80,
        "figure.max_open_warning": 0,
        "axes.titlesize": "medium",
    })
    np.set_printoptions(precision=4, suppress=True)
    if "google.colab" in sys.modules:  # pragma: no cover - only on Colab
        from google.colab import output

        output.enable_custom_widget_manager()
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover
        return
    shell = get_ipython()
    if shell is not None:
        shell.run_line_magic("matplotlib", "inline")
