"""Calling a student's function: its result or the exception it raised, never a traceback on
the screen and never a warning.

A function is *not written yet* when it raises ``NotImplementedError`` or returns ``None`` (the
body of a stub is ``...``, which returns ``None``; a body that forgets its ``return`` does too).

>>> def half(x):
...     return x / 2
>>> call(half, 3.0).value, call(half, "3").error_text
(1.5, "TypeError: unsupported operand type(s) for /: 'str' and 'int'")
>>> def stub(x):
...     ...
>>> call(stub, 1.0).unwritten
True
"""

from __future__ import annotations

import linecache
import traceback
import warnings
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np


class Outcome(NamedTuple):
    """What one call of a student's function gave.

    Attributes
    ----------
    value : object
        Its result (``None`` when it raised).
    error : BaseException or None
        The exception it raised, if any.
    line : str
        Where in the student's own code it raised: ``'line 4 of its cell: `c2 = x / y`'`` (''
        when it did not raise, or raised outside the student's code).
    """

    value: Any
    error: BaseException | None = None
    line: str = ""

    @property
    def unwritten(self) -> bool:
        """Whether the function is still a stub: it raised ``NotImplementedError`` or returned
        ``None``."""
        return isinstance(self.error, NotImplementedError) or (
            self.error is None and self.value is None)

    @property
    def error_text(self) -> str:
        """The exception as a person reads it: ``'ZeroDivisionError: division by zero'``."""
        if self.error is None:
            return ""
        message = str(self.error)
        name = type(self.error).__name__
        return f"{name}: {message}" if message else name


def _student_line(error: BaseException, func: Callable) -> str:
    """The last line of the traceback that is in the file the function was defined in (a
    notebook cell), as ``'line N of its cell: `source`'``."""
    code = getattr(func, "__code__", None)
    filename = getattr(code, "co_filename", None)
    if filename is None:
        return ""
    frames = [f for f in traceback.extract_tb(error.__traceback__) if f.filename == filename]
    if not frames:
        return ""
    frame = frames[-1]
    source = (frame.line or linecache.getline(frame.filename, frame.lineno or 0)).strip()
    where = f"line {frame.lineno} of its cell"
    return f"{where}: `{source}`" if source else where


def call(func: Callable, *args: Any) -> Outcome:
    """``func(*args)`` with numpy's floating-point warnings and every other warning silenced,
    its exception caught (``KeyboardInterrupt`` and ``SystemExit`` still stop the check)."""
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            return Outcome(func(*args))
    except Exception as error:  # anything the student's code raises is a verdict, not a crash
        return Outcome(None, error, _student_line(error, func))
