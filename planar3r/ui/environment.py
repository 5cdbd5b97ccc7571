"""Where a notebook runs, as far as its kernel can tell: whether Voila serves it as an app
(:func:`app_mode`), how much larger its live figures are drawn (:func:`display_scale`, from
``$PLANAR3R_SCALE``, which ``make present SCALE=`` sets), and whether a test executes it
(:data:`UNDER_TEST`).
"""

from __future__ import annotations

import os

#: True when a test (nbval, the benchmark) executes the notebook: long animations are shortened.
UNDER_TEST = os.environ.get("PLANAR3R_UNDER_TEST", "") not in ("", "0")

#: The environment variable that enlarges the live figures and readouts (``make present SCALE=``).
SCALE_VARIABLE = "PLANAR3R_SCALE"
#: The scales allowed: from half to four times the notebook's size.
SCALE_RANGE = (0.5, 4.0)


def app_mode() -> bool:
    """Whether this kernel runs a notebook served by Voila (app mode: no code, the answers hidden
    at first), rather than in JupyterLab, VS Code, nbval or plain Python.

    Voila marks the environment of every kernel it starts, which is all a kernel can see of it:

    - a kernel started for a page (``voila nb.ipynb``, ``make present``, or the
      ``/voila/render/...`` pages of Jupyter Server's Voila extension, i.e. Binder and
      JupyterLab's "Render with Voila") gets ``VOILA_PREHEAT=False`` and
      ``SERVER_SOFTWARE=voila/<version>``, next to the request's CGI-style variables;
    - a preheated kernel (``--preheat_kernel=True``, which ``make present`` uses) is started
      before any page is asked for and runs the notebook then: it gets ``VOILA_PREHEAT=True``
      but no ``SERVER_SOFTWARE`` (the request's variables reach it only if the notebook waits
      for them with ``voila.utils.wait_for_request``).

    Both set ``VOILA_PREHEAT``, which nothing else sets; ``SERVER_SOFTWARE`` is also looked at,
    in case a future Voila drops the first. Kernels that JupyterLab or nbval start inherit the
    environment of a server or test that is not Voila, and get neither.

    >>> app_mode()  # a plain Python process, or nbval's kernel
    False
    """
    return ("VOILA_PREHEAT" in os.environ
            or os.environ.get("SERVER_SOFTWARE", "").startswith("voila/"))


def display_scale() -> float:
    """How much larger than in the notebook the live figures and their readouts are drawn:
    ``$PLANAR3R_SCALE`` (``make present`` sets it from ``SCALE``, 1.5 unless told), else 1.

    The figures' resolution (dpi) and the readouts' font size are multiplied by it, so a figure
    looks the same, only larger: the explorers do not know about it. A frame costs about
    ``scale**2`` times as much to draw and send.

    Raises
    ------
    ValueError
        If the variable is set to something other than a number in ``SCALE_RANGE``.

    >>> display_scale()  # in a notebook or a test: as the explorers ask
    1.0
    """
    text = os.environ.get(SCALE_VARIABLE, "").strip()
    return parse_scale(text) if text else 1.0


def parse_scale(text: str) -> float:
    """A display scale from its text, e.g. ``"1.5"``, checked against ``SCALE_RANGE``.

    >>> parse_scale("1.5")
    1.5
    >>> parse_scale("12")
    Traceback (most recent call last):
    ...
    ValueError: PLANAR3R_SCALE (SCALE) must be a number from 0.5 to 4, got '12'
    """
    low, high = SCALE_RANGE
    try:
        scale = float(text)
    except ValueError:
        scale = float("nan")
    if not low <= scale <= high:
        raise ValueError(f"{SCALE_VARIABLE} (SCALE) must be a number from {low:g} to {high:g}, "
                         f"got {text!r}")
    return scale
