"""Reading the answers of a handed-in practice notebook without running it.

A handed-in notebook is data, never code: nothing in it is executed, imported or evaluated by
Python. Its answer cells (tag :data:`~planar3r.practice.ANSWER_TAG`) are *parsed*
(:func:`ast.parse`), and the right-hand side of each ``NAME = ...`` is computed by
:func:`evaluate`, a small evaluator of literals (numbers, tuples, lists, ``...``), arithmetic and
the math functions and constants a student uses (``math.*``, ``np.*``, ``round``, ``abs``, ...).
Anything else -- a name it cannot know, an import, a call of anything else, an attribute -- makes
that answer *unreadable*, with the reason; the grader then takes the value the check cell
recorded as data in its output (:data:`~planar3r.practice.checking.ANSWERS_MIME`) when the
student ran it.
"""

from __future__ import annotations

import ast
import json
import math
import operator
import warnings
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from .checking import ANSWERS_MIME
from .key import ANSWER_TAG, CHECK_TAG, NAMES

#: A notebook file larger than this (bytes) is not read.
MAX_NOTEBOOK_BYTES = 64 * 1024 * 1024

#: An answer cell with more syntax nodes than this is not read (a list of 100 000 pairs has
#: about 300 000).
MAX_NODES = 1_500_000

#: Integers in an answer are at most this many bits (no ``10 ** 10 ** 10``).
MAX_INT_BITS = 4096

#: Arrays and lists computed by an answer hold at most this many numbers.
MAX_ITEMS = 1_000_000


class UnreadableError(Exception):
    """An answer the grader cannot compute without running code; the message says why."""


_CONSTANTS: dict[str, Any] = {"pi": math.pi, "e": math.e, "tau": math.tau, "inf": math.inf,
                              "nan": math.nan}


def _bounded_round(x: Any, ndigits: Any = None) -> Any:
    if ndigits is not None and (not isinstance(ndigits, int) or abs(ndigits) > 400):
        raise UnreadableError("round() with a number of digits out of range")
    if isinstance(x, np.ndarray):
        return np.round(x, 0 if ndigits is None else ndigits)
    return round(x, ndigits) if ndigits is not None else round(x)


def _bounded_array(value: Any, dtype: Any = None) -> np.ndarray:
    if dtype not in (None, float, int, np.float64, np.int64):
        raise UnreadableError("an array of a type the grader does not read")
    array = np.asarray(value, dtype=dtype)
    if array.dtype.kind not in "iuf":
        raise UnreadableError("an array that is not of numbers")
    return array


_MATH = {name: getattr(math, name) for name in (
    "sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "degrees", "radians", "hypot",
    "exp", "log", "log10", "log2", "fabs", "floor", "ceil")}
_NUMPY = {name: getattr(np, name) for name in (
    "sqrt", "sin", "cos", "tan", "arcsin", "arccos", "arctan", "arctan2", "degrees", "radians",
    "deg2rad", "rad2deg", "hypot", "exp", "log", "log10", "log2", "abs", "absolute", "floor",
    "ceil", "float64")}
_NUMPY.update(round=_bounded_round, around=_bounded_round, array=_bounded_array,
              asarray=_bounded_array)
_BUILTINS: dict[str, Callable] = {"round": _bounded_round, "abs": abs, "min": min, "max": max,
                                  "float": float, "int": int, "tuple": tuple, "list": list}

#: What an answer may call, by the name it is written with: ``math.sqrt``, ``np.sqrt``,
#: ``numpy.sqrt``, ``sqrt`` (as after ``from math import sqrt``), ``round``, ...
FUNCTIONS: dict[str, Callable] = {
    **{f"math.{k}": v for k, v in _MATH.items()},
    **{f"{module}.{k}": v for module in ("np", "numpy") for k, v in _NUMPY.items()},
    **_MATH, **_BUILTINS,
}

#: The constants an answer may use: ``pi``, ``math.pi``, ``np.pi``, ``e``, ``tau``, ``inf``, ...
CONSTANTS: dict[str, Any] = {
    **_CONSTANTS,
    **{f"{module}.{k}": v for module in ("math", "np", "numpy") for k, v in _CONSTANTS.items()
       if not (k == "tau" and module != "math")},
}

_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
           ast.Div: operator.truediv, ast.FloorDiv: operator.floordiv, ast.Mod: operator.mod,
           ast.Pow: operator.pow}
_UNARY = {ast.UAdd: operator.pos, ast.USub: operator.neg}


def _dotted(node: ast.AST) -> str | None:
    """``'np.sqrt'`` for the expression ``np.sqrt``, None for anything but names and dots."""
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        head = _dotted(node.value)
        return None if head is None else f"{head}.{node.attr}"
    return None


def _shown(node: ast.AST, limit: int = 40) -> str:
    """The source of ``node``, cut to ``limit`` characters, for a reason."""
    try:
        text = ast.unparse(node)
    except Exception:  # pragma: no cover -- a tree parsed from source unparses
        return "an expression"
    text = " ".join(text.split())
    return text if len(text) <= limit else text[:limit - 1] + "…"


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(
        x, (bool, np.bool_))


def _checked(x: Any) -> Any:
    """``x``, if it is of a size the grader works with."""
    if isinstance(x, int) and not isinstance(x, bool) and x.bit_length() > MAX_INT_BITS:
        raise UnreadableError("an integer too large to work with")
    if isinstance(x, np.ndarray) and x.size > MAX_ITEMS:
        raise UnreadableError("an array too large to work with")
    return x


def evaluate(node: ast.AST, names: dict[str, Any]) -> Any:
    """The value of the expression ``node``, computed without running code.

    Parameters
    ----------
    node : ast.AST
        An expression (e.g. ``ast.parse("1 + 0.5", mode="eval").body``).
    names : dict
        Values of names the expression may use (the answers given before it).

    Returns
    -------
    The value: a number, a tuple or list of values, a numpy array, a string, ``...``.

    Raises
    ------
    UnreadableError
        If the expression is not literals, arithmetic on numbers, the functions of
        :data:`FUNCTIONS` and the constants of :data:`CONSTANTS` and ``names``.

    Examples
    --------
    >>> evaluate(ast.parse("(1 + 0.5 + 0.25, round(1.5012, 3))", mode="eval").body, {})
    (1.75, 1.501)
    >>> evaluate(ast.parse("open('x', 'w')", mode="eval").body, {})
    Traceback (most recent call last):
    ...
    planar3r.practice.reading.UnreadableError: calls open, which the grader does not run
    """
    if isinstance(node, ast.Constant):
        if node.value is Ellipsis or isinstance(node.value, (int, float, complex, str)):
            return _checked(node.value)
        raise UnreadableError(f"a constant of type {type(node.value).__name__}")
    if isinstance(node, (ast.Tuple, ast.List)):
        if any(isinstance(item, ast.Starred) for item in node.elts):
            raise UnreadableError("a starred item")
        items = [evaluate(item, names) for item in node.elts]
        return tuple(items) if isinstance(node, ast.Tuple) else items
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        value = evaluate(node.operand, names)
        if not (_is_number(value) or isinstance(value, (complex, np.ndarray))):
            raise UnreadableError("a sign before something that is not a number")
        return _UNARY[type(node.op)](value)
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        left, right = evaluate(node.left, names), evaluate(node.right, names)
        for side in (left, right):
            if not (_is_number(side) or isinstance(side, (complex, np.ndarray))):
                raise UnreadableError("arithmetic on something that is not a number")
        if isinstance(node.op, ast.Pow) and isinstance(left, int) and isinstance(right, int) \
                and right > 0 and left not in (0, 1, -1) \
                and right * max(left.bit_length(), 1) > MAX_INT_BITS:
            raise UnreadableError("an integer too large to work with")
        try:
            return _checked(_BINARY[type(node.op)](left, right))
        except (ArithmeticError, ValueError, TypeError) as error:
            raise UnreadableError(f"arithmetic that fails ({type(error).__name__})") from None
    if isinstance(node, ast.Call):
        name = _dotted(node.func)
        if name is None or name not in FUNCTIONS or name in names:
            shown = name if name is not None else _shown(node.func)
            raise UnreadableError(f"calls {shown}, which the grader does not run")
        if any(isinstance(a, ast.Starred) for a in node.args) or any(
                k.arg is None for k in node.keywords):
            raise UnreadableError("a call with * or ** arguments")
        args = [evaluate(a, names) for a in node.args]
        kwargs = {}
        for k in node.keywords:
            if k.arg == "dtype" and _dotted(k.value) in ("float", "int", "np.float64",
                                                         "numpy.float64"):
                kwargs["dtype"] = float if _dotted(k.value) != "int" else int
            else:
                kwargs[k.arg] = evaluate(k.value, names)
        if any(isinstance(a, str) for a in [*args, *kwargs.values()]):
            raise UnreadableError(f"calls {name} on a string")
        try:
            return _checked(FUNCTIONS[name](*args, **kwargs))
        except UnreadableError:
            raise
        except Exception as error:  # a math function given what it does not take
            raise UnreadableError(f"calls {name}, which fails there ({type(error).__name__})") \
                from None
    if isinstance(node, (ast.Name, ast.Attribute)):
        name = _dotted(node)
        if name is not None and name in names:
            return names[name]
        if name is not None and name in CONSTANTS:
            return CONSTANTS[name]
        shown = name if name is not None else "an attribute"
        raise UnreadableError(f"uses {shown}, a name the grader cannot know")
    raise UnreadableError(f"{type(node).__name__.lower()} syntax, which the grader does not run")


class Answer(NamedTuple):
    """One answer as read from a notebook: ``status`` is ``'value'`` (``value`` holds it),
    ``'missing'`` (not answered: ``...`` or no line for it) or ``'unreadable'`` (``reason``
    says why)."""

    status: str
    value: Any = None
    reason: str = ""


def _targets(node: ast.AST) -> list[ast.AST]:
    if isinstance(node, ast.Assign):
        return list(node.targets)
    if isinstance(node, (ast.AnnAssign, ast.AugAssign)):
        return [node.target]
    return []


def _bound_names(statement: ast.AST) -> set[str]:
    """Every name a statement binds (assignments, imports, loops, definitions, ...)."""
    out = set()
    for node in ast.walk(statement):
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            out.add(node.id)
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            out.add(node.name)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            out.update((a.asname or a.name).split(".")[0] for a in node.names)
    return out


def _assign(target: ast.AST, value: Any, answers: dict[str, Answer], known: dict[str, Any],
            reason: str | None) -> None:
    if isinstance(target, ast.Name):
        if reason is not None:
            answers[target.id] = Answer("unreadable", reason=reason)
            known.pop(target.id, None)
        elif value is Ellipsis:
            answers[target.id] = Answer("missing")
            known.pop(target.id, None)
        else:
            answers[target.id] = Answer("value", value)
            known[target.id] = value
        return
    if isinstance(target, (ast.Tuple, ast.List)):
        elts = target.elts
        if reason is None and not (isinstance(value, (tuple, list)) and len(value) == len(elts)):
            reason = "unpacks a value that is not a sequence of that many items"
        for k, elt in enumerate(elts):
            _assign(elt, None if reason else value[k], answers, known, reason)
        return
    base = target  # q_max[0] = ..., a.b = ...: the answer it changes is not read
    while isinstance(base, (ast.Subscript, ast.Attribute, ast.Starred)):
        base = base.value
    if isinstance(base, ast.Name):
        answers[base.id] = Answer("unreadable", reason=f"{base.id} is changed in part, which "
                                                       f"the grader does not follow")
        known.pop(base.id, None)


def answers_in_source(source: str, known: dict[str, Any] | None = None) -> dict[str, Answer]:
    """The answers an answer cell's source gives, by name, read without running it.

    Each ``NAME = expression`` (also ``NAME: type = ...``, ``a, b = x, y``, ``NAME += x``) is
    computed with :func:`evaluate`; any other statement that binds a name makes that name
    unreadable (the grader does not run it). Names given earlier (``known``) may be used.

    Examples
    --------
    >>> found = answers_in_source("r1 = 0.25  # m\\nR1 = 1 + 0.5 + 0.25\\nT = ...\\n"
    ...                           "q_max = f(1)")
    >>> {n: a.status for n, a in found.items()}
    {'r1': 'value', 'R1': 'value', 'T': 'missing', 'q_max': 'unreadable'}
    >>> found["R1"].value, found["q_max"].reason
    (1.75, 'calls f, which the grader does not run')
    """
    known = {} if known is None else known
    answers: dict[str, Answer] = {}
    try:
        tree = ast.parse(source)
    except SyntaxError as error:
        raise UnreadableError(f"not Python (line {error.lineno}: {error.msg})") from None
    except (ValueError, RecursionError, MemoryError):
        raise UnreadableError("not Python the grader can read") from None
    if sum(1 for _ in ast.walk(tree)) > MAX_NODES:
        raise UnreadableError("too long to read")
    for statement in tree.body:
        targets = _targets(statement)
        if not targets or (isinstance(statement, ast.AnnAssign) and statement.value is None):
            for name in _bound_names(statement):
                answers[name] = Answer("unreadable", reason=f"{name} is given by a statement "
                                                            f"the grader does not run")
                known.pop(name, None)
            continue
        reason = None
        value: Any = None
        try:
            with warnings.catch_warnings(), np.errstate(all="ignore"):
                warnings.simplefilter("ignore")
                if isinstance(statement, ast.AugAssign):
                    expression = ast.BinOp(left=ast.Name(statement.target.id, ast.Load())
                                           if isinstance(statement.target, ast.Name)
                                           else statement.target,
                                           op=statement.op, right=statement.value)
                    value = evaluate(expression, known)
                else:
                    value = evaluate(statement.value, known)
        except UnreadableError as error:
            reason = str(error)
        except (RecursionError, MemoryError):
            reason = "too deeply nested to read"
        for target in targets:
            _assign(target, value, answers, known, reason)
    return answers


class NotebookError(Exception):
    """A handed-in file that cannot be read as a practice notebook; the message says why."""


def _source(cell: dict) -> str:
    source = cell.get("source", "")
    if isinstance(source, list) and all(isinstance(s, str) for s in source):
        return "".join(source)
    if isinstance(source, str):
        return source
    raise NotebookError("a cell's source is not text")


def _tags(cell: dict) -> list[str]:
    metadata = cell.get("metadata")
    tags = metadata.get("tags", []) if isinstance(metadata, dict) else []
    return [t for t in tags if isinstance(t, str)] if isinstance(tags, list) else []


def recorded_answers(cell: dict) -> dict[str, Any]:
    """The answers a check cell recorded in its outputs (:data:`ANSWERS_MIME`), by name."""
    out: dict[str, Any] = {}
    outputs = cell.get("outputs", [])
    if not isinstance(outputs, list):
        return out
    for output in outputs:
        data = output.get("data") if isinstance(output, dict) else None
        payload = data.get(ANSWERS_MIME) if isinstance(data, dict) else None
        if isinstance(payload, str):  # some tools store JSON outputs as text
            try:
                payload = json.loads(payload)
            except ValueError:
                continue
        answers = payload.get("answers") if isinstance(payload, dict) else None
        if isinstance(answers, dict):
            out.update({k: v for k, v in answers.items() if k in NAMES})
    return out


def read_notebook(raw: bytes) -> tuple[dict[str, Answer], str | None]:
    """The answers of a handed-in notebook (its bytes), by answer name, and its student id as
    its metadata says (None if it says none).

    Raises
    ------
    NotebookError
        If it is not a notebook (not JSON, truncated, too large, not nbformat 4) or not a
        practice notebook (no answer cell).
    """
    if len(raw) > MAX_NOTEBOOK_BYTES:
        raise NotebookError(f"larger than {MAX_NOTEBOOK_BYTES // 2**20} MB, not read")
    try:
        nb = json.loads(raw.decode("utf-8-sig"))
    except UnicodeDecodeError:
        raise NotebookError("not UTF-8 text, so not a notebook") from None
    except RecursionError:
        raise NotebookError("nested too deeply to be a notebook") from None
    except ValueError as error:
        raise NotebookError(f"not a notebook: its JSON is broken or truncated ({error})") \
            from None
    if not isinstance(nb, dict) or not isinstance(nb.get("cells"), list):
        raise NotebookError("not a Jupyter notebook (no list of cells)")
    if nb.get("nbformat") != 4:
        raise NotebookError(f"not a Jupyter notebook of format 4 (nbformat "
                              f"{str(nb.get('nbformat'))[:20]!s})")
    cells = [c for c in nb["cells"] if isinstance(c, dict)]
    answer_cells = [c for c in cells if ANSWER_TAG in _tags(c) and c.get("cell_type") == "code"]
    if not answer_cells:
        raise NotebookError("not a practice notebook: no answer cell (tag 'answer')")
    known: dict[str, Any] = {}
    found: dict[str, Answer] = {}
    recorded: dict[str, Any] = {}
    for cell in cells:
        tags = _tags(cell)
        if ANSWER_TAG in tags and cell.get("cell_type") == "code":
            try:
                found.update(answers_in_source(_source(cell), known))
            except UnreadableError as error:
                for name in NAMES:
                    if name not in found and name in _source(cell):
                        found[name] = Answer("unreadable", reason=str(error))
        if CHECK_TAG in tags:
            recorded.update(recorded_answers(cell))
    answers: dict[str, Answer] = {}
    for name in NAMES:
        answer = found.get(name, Answer("missing"))
        if answer.status == "unreadable" and name in recorded:
            answer = Answer("value", recorded[name], reason="from the check cell's output")
        elif name not in found and name in recorded:
            answer = Answer("value", recorded[name], reason="from the check cell's output")
        answers[name] = answer
    metadata = nb.get("metadata")
    practice = metadata.get("planar3r", {}).get("practice", {}) if isinstance(
        metadata, dict) and isinstance(metadata.get("planar3r"), dict) else {}
    student = practice.get("student") if isinstance(practice, dict) else None
    return answers, student if isinstance(student, str) else None
