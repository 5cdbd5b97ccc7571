"""Old names, kept working for one more release: each use warns, naming the new name and the
release that removes the old one.

Every old name of the package goes through here -- a module's path from before the layers
(:mod:`planar3r._moved`), an explorer's keyword of the first releases
(:data:`planar3r.ui.sliders.RENAMED`), a retired function (``answers.fmt``) -- so that all say
the same thing, with the same warning class and the same :data:`REMOVED_IN`:

>>> import warnings
>>> with warnings.catch_warnings(record=True) as caught:
...     warnings.simplefilter("always")
...     warn_renamed("planar3r.live", "planar3r.ui.live", what="module")
>>> print(caught[0].message)
the module planar3r.live is deprecated and goes in planar3r 0.2.0: use planar3r.ui.live
>>> issubclass(caught[0].category, DeprecationWarning)
True
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Callable, Mapping
from types import FrameType
from typing import Any

#: The release that removes every old name still kept (the next minor release).
REMOVED_IN = "0.2.0"


class Planar3RDeprecationWarning(DeprecationWarning):
    """An old name of planar3r was used: it works until :data:`REMOVED_IN`."""


def message(old: str, new: str, what: str = "name") -> str:
    """The one sentence every old name says: what it is, what replaces it, when it goes."""
    return f"the {what} {old} is deprecated and goes in planar3r {REMOVED_IN}: use {new}"


def _caller(skip: tuple[str, ...]) -> FrameType | None:
    """The innermost frame outside this module, the import machinery and the files ``skip``
    (path endings): the code that used the old name."""
    frame: FrameType | None = sys._getframe(1)
    while frame is not None:
        name = frame.f_code.co_filename
        if not (name == __file__ or "importlib" in name or name.endswith(skip)):
            return frame
        frame = frame.f_back
    return None


def warn_renamed(old: str, new: str, what: str = "name",
                 skip: tuple[str, ...] = ()) -> None:
    """Warn (:class:`Planar3RDeprecationWarning`) that ``old`` is used where ``new`` is meant.

    The warning is attributed to the code that used the old name -- the first frame outside
    this module, the import machinery and the files whose paths end with one of ``skip`` --,
    so that Python's filters show it to a notebook's or a script's author, and ``error::
    DeprecationWarning:planar3r.*`` turns the package's own uses into errors.
    """
    text = message(old, new, what)
    frame = _caller(skip)
    if frame is None:  # pragma: no cover -- there is always a caller
        warnings.warn(text, Planar3RDeprecationWarning, stacklevel=2)
        return
    module_globals = frame.f_globals
    warnings.warn_explicit(text, Planar3RDeprecationWarning, frame.f_code.co_filename,
                           frame.f_lineno, module=module_globals.get("__name__", "<unknown>"),
                           registry=module_globals.setdefault("__warningregistry__", {}))


def module_getattr(module: str, old: Mapping[str, tuple[str, Any]]) -> Callable[[str], Any]:
    """A module's ``__getattr__`` that gives each of its old names (``old``: the old name, the
    new one's full name and the object), with a warning; any other name is an AttributeError.

    >>> __getattr__ = module_getattr("planar3r.exam.answers",
    ...                              {"fmt": ("planar3r.core.formats.number", len)})
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     __getattr__("fmt") is len
    True
    """

    def __getattr__(name: str) -> Any:  # noqa: N807 -- a module's __getattr__ (PEP 562)
        if name in old:
            new, value = old[name]
            warn_renamed(f"{module}.{name}", new)
            return value
        raise AttributeError(f"module {module!r} has no attribute {name!r}")

    return __getattr__
