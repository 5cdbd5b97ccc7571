"""Checking a student's answers: what each one means, to the tolerances of :mod:`.key`, with a
hint that never gives the correct value away."""

from __future__ import annotations

import math
import sys
import warnings
from typing import Any

import numpy as np

from ..exam import ExamData
from .cells import NOT_RUN, run_of
from .checks import CHECKS, Verdict
from .key import ANSWERS, NAMES, Truth, truth_of
from .values import WrongKindError, as_pieces, is_complex


def expected(name: str) -> str:
    answer = ANSWERS[name]
    return f"{answer.form}, in {answer.unit}"


def verdicts(data: ExamData, **answers: Any) -> list[Verdict]:
    """Check answers to the practice exam for ``data``, one :class:`Verdict` per answer.

    Parameters
    ----------
    data : ExamData
        The exam (a practice notebook's ``my_exam``).
    **answers
        Answers by name (:data:`NAMES`), in the units of :data:`ANSWERS`; ``...`` (Ellipsis)
        for one not answered yet; :data:`~planar3r.practice.cells.NOT_RUN` for one whose answer
        cell has not run (a ``'not run'`` verdict). Any value is accepted: one of the wrong kind
        gets a wrong verdict saying what was expected; a :class:`decimal.Decimal` keeps the
        digits it is written with (``Decimal('0.80')``: the two digits of ``H_max``).

    Returns
    -------
    list of Verdict
        In the order of ``answers``.

    Raises
    ------
    TypeError
        If a name is not one of :data:`NAMES`.

    Examples
    --------
    >>> from planar3r.exam import EXAM
    >>> [v.status for v in verdicts(EXAM, r1=0.25, R1="1.75", T=...)]
    ['right', 'wrong', 'unanswered']
    """
    unknown = [name for name in answers if name not in ANSWERS]
    if unknown:
        raise TypeError(f"unknown answer name {unknown[0]!r}: the names are {', '.join(NAMES)}")
    return verdicts_against(truth_of(data), answers)


def verdicts_against(truth: Truth, answers: dict[str, Any],
                     written: dict[str, str] | None = None) -> list[Verdict]:
    """:func:`verdicts` against a truth already at hand; ``written`` gives, by name, the text a
    number was written with where it is known (``'0.80'``: the digits of ``H_max``)."""
    written = written or {}
    out = []
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")  # a value of any kind: a verdict, never a warning
        for name, value in answers.items():
            if value is Ellipsis:
                out.append(Verdict(name, "unanswered", "not answered yet"))
                continue
            if value is NOT_RUN:
                out.append(Verdict(name, "not run", "not checked: its answer cell has not "
                                                    "run yet: run it, then this cell."))
                continue
            try:
                if name == "H_max":
                    out.append(CHECKS[name](name, value, truth, text=written.get(name)))
                else:
                    out.append(CHECKS[name](name, value, truth))
            except WrongKindError as error:
                out.append(Verdict(name, "wrong", f"expected {expected(name)}; got {error}"))
            except (OverflowError, ValueError, ArithmeticError):
                out.append(Verdict(name, "wrong", f"expected {expected(name)}; got numbers "
                                                  f"too large to work with"))
    return out


#: The MIME type of the output in which a check cell records the answers it checked, as data
#: (JSON), for :func:`planar3r.practice.grade` to read without running the notebook.
ANSWERS_MIME = "application/vnd.planar3r.answers+json"


#: At most this many numbers of one answer are recorded (a longer list is not: no right answer
#: has more than a dozen, and the grader reads a recorded output of at most
#: :data:`~planar3r.practice.reading.MAX_OUTPUT_BYTES`).
RECORD_LIMIT = 1000


def _as_data(value: Any, budget: list[int]) -> Any:
    """``value`` as JSON data (numbers, lists), or raise ValueError when it is not numbers."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [_as_data(v, budget) for v in value]
    if isinstance(value, (bool, np.bool_)) or is_complex(value):
        raise ValueError("not a real number")
    budget[0] -= 1
    if budget[0] < 0:
        raise ValueError("too long")
    if isinstance(value, (int, np.integer)) and abs(int(value)) < 2**63:
        return int(value)
    x = float(value)
    if not math.isfinite(x):
        raise ValueError("not finite")
    return x


def recorded_value(name: str, value: Any) -> Any:
    """``value`` as recorded: JSON data with the meaning the checker gave it (the pieces of
    ``secondary`` as ``[lo, hi]`` pairs, since JSON has no tuples to tell ``(0, 1)``, one
    interval, from ``[0, 1]``, two pieces)."""
    if name == "secondary":
        try:
            value = as_pieces(value)
        except (WrongKindError, ValueError, TypeError, OverflowError):
            pass
    return _as_data(value, [RECORD_LIMIT])


def _record(answers: dict[str, Any]) -> None:
    """In a Jupyter kernel, an output of :data:`ANSWERS_MIME` with the answers that are numbers
    (an empty text for people: it shows nothing); not those whose cell did not run."""
    try:
        from IPython import get_ipython
        from IPython.display import display
    except ImportError:  # pragma: no cover -- IPython comes with Jupyter
        return
    shell = get_ipython()
    if shell is None or not hasattr(shell, "kernel"):
        return
    recorded = {}
    for name, value in answers.items():
        if value is Ellipsis:
            continue
        try:
            recorded[name] = recorded_value(name, value)
        except (ValueError, TypeError, OverflowError, RecursionError):
            continue
    if recorded:
        sys.stdout.flush()  # the printed lines first, whole, then the data
        display({ANSWERS_MIME: {"answers": recorded}, "text/plain": ""}, raw=True)


def check(data: ExamData, **answers: Any) -> None:
    """Print one line per answer: ``✓ NAME ...``, ``✗ NAME ...`` (a hint), ``… NAME ...``.

    The check cell of a practice notebook: ``check(my_exam, T=T, q_goal=q_goal)``. See
    :func:`verdicts` for the parameters. In a Jupyter kernel whose set-up cell called
    :func:`~planar3r.practice.cells.watch_answer_cells`, an answer whose cell did not run
    through (a syntax error, an error, never run) gets ``… NAME not checked: ...`` instead of
    a verdict on a value the cell no longer says. It also records the answers that are numbers
    in an output of :data:`ANSWERS_MIME` (data, shown as nothing), from which a handed-in
    notebook is graded without running it.

    Examples
    --------
    >>> from planar3r.exam import EXAM
    >>> check(EXAM, R1=2, q_goal=...)
    ✗ R1 is not right: how far from the base can the tip get? Picture the configuration that \
takes it farthest.
    … q_goal not answered yet
    """
    unknown = [name for name in answers if name not in ANSWERS]
    if unknown:
        raise TypeError(f"unknown answer name {unknown[0]!r}: the names are {', '.join(NAMES)}")
    stale, written, judged = {}, {}, {}
    for name, value in answers.items():
        why, text = run_of(name, value)
        if why is not None:
            stale[name] = Verdict(name, "not run", f"not checked: {why}.")
        else:
            judged[name] = value
            if text is not None:
                written[name] = text
    checked = {v.name: v for v in verdicts_against(truth_of(data), judged, written)}
    print("\n".join((stale.get(name) or checked[name]).line for name in answers))
    _record(judged)
