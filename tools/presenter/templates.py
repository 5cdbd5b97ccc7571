"""The page Voila serves: its lab template without the links to a CDN (``share/jupyter/voila/
templates/planar3r`` beside this module), found through ``JUPYTER_PATH``, where Jupyter looks
for templates first (:func:`page_env`, :func:`voila_options`)."""

from __future__ import annotations

import os
from pathlib import Path

#: The template's name, and the data folder that holds it (``voila/templates/<name>``).
TEMPLATE = "planar3r"
DATA = Path(__file__).resolve().parent / "share" / "jupyter"
#: The links the template leaves out of Voila's lab template (checked by
#: tests/test_present_internals.py against Voila's installed template).
CDN_LINKS = tuple(
    f'<link rel="stylesheet" href="https://cdn.jsdelivr.net/npm/@fortawesome/fontawesome-free@^5/'
    f'css/{name}.min.css" type="text/css" />' for name in ("all", "v4-shims"))


def page_env(env: dict[str, str]) -> dict[str, str]:
    """``env`` with :data:`DATA` first on ``JUPYTER_PATH``, where Voila finds :data:`TEMPLATE`.

    >>> page_env({})["JUPYTER_PATH"] == str(DATA)
    True
    """
    path = [str(DATA), *(p for p in env.get("JUPYTER_PATH", "").split(os.pathsep) if p)]
    return {**env, "JUPYTER_PATH": os.pathsep.join(path)}


def voila_options() -> list[str]:
    """Voila's options for the page: :data:`TEMPLATE`."""
    return [f"--template={TEMPLATE}"]
