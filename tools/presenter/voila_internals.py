"""The presenter's one use of Voila's internals, kept here with the versions it was written for
(``tests/presenting/test_internals.py`` fails on a Voila or Jupyter Server that changes them, and
``pyproject.toml``'s ``present`` extra bounds both below the next version).

**Gzip compression.** Tornado compresses responses when its ``Application`` is built with
``compress_response=True``; Voila 0.5 builds it, in ``Voila.start``, from the dict its
``init_settings`` returns and applies ``Voila.tornado_settings`` only to the application already
built, where ``compress_response`` no longer has an effect. No public option reaches the
constructor, so :class:`RoomVoila` adds to what ``init_settings`` returns the application's
``transforms`` (Tornado's public constructor argument, which ``compress_response`` only chooses a
default for): :class:`presenter.compression.CachedGzip`, which compresses a static file once
for the room instead of at every page. A page's 5.3 MB (nearly all of it Voila's and the
widgets' JavaScript) travel as 1.7 MB.
"""

from __future__ import annotations

import logging

from voila.app import Voila

#: The versions this module was written for: lowest included, highest excluded.
VOILA_TESTED = ((0, 5), (0, 6))
JUPYTER_SERVER_TESTED = ((2, 10), (3,))


class NotTrustedFilter(logging.Filter):
    """Drops Jupyter Server's "Notebook <path> is not trusted" warning (its contents manager's,
    logged every time a notebook is read: ten times for a pool of ten), and nothing else.

    Trust says whether a notebook server may show a notebook's *stored* outputs (HTML,
    JavaScript) without running it; Voila never shows them, it runs the notebook and shows
    what that run gives. The warning tells an instructor nothing about the app.

    >>> NotTrustedFilter().filter(logging.makeLogRecord(
    ...     {"msg": "Notebook %s is not trusted", "args": ("01.ipynb",)}))
    False
    >>> NotTrustedFilter().filter(logging.makeLogRecord({"msg": "Kernel died"}))
    True
    """

    MESSAGE = "Notebook %s is not trusted"

    def filter(self, record: logging.LogRecord) -> bool:
        return record.msg != self.MESSAGE


class RoomVoila(Voila):
    """Voila, its Tornado application built with the room's gzip transform
    (:class:`presenter.compression.CachedGzip`). (Its log, the logger named after the class,
    which its contents manager logs through too, drops the "not trusted" warnings:
    :class:`NotTrustedFilter`, added by :func:`presenter.launch.serve`.)"""

    def init_settings(self):  # Voila.start builds its tornado Application from these
        from .compression import CachedGzip

        return {**super().init_settings(), "transforms": [CachedGzip]}
