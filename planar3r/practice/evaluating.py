"""The evaluator of a handed-in answer's right-hand side, and the budget of a notebook's reading.

:func:`evaluate` computes a syntax tree (:func:`ast.parse` of an answer cell, never run) made of
literals (numbers, tuples, lists, ``...``), arithmetic and the math
functions and constants a student writes (``math.*``, ``np.*``, ``round``, ``abs``, ...), each
result checked (a number, or an array of at most :data:`MAX_ITEMS` numbers; integers of at most
:data:`MAX_INT_BITS` bits). Anything else -- a name it cannot know, an import, a call of
anything else, an attribute -- raises :class:`UnreadableError` with the reason.
:class:`Budget` is what is left of one notebook's reading: source bytes, syntax nodes, time
(:mod:`.reading` spends it).

>>> import ast
>>> evaluate(ast.parse("(90 - 5.2, round(math.degrees(0.2475), 1))", mode="eval").body, {})
(84.8, 14.2)
"""

from __future__ import annotations

import ast
import math
import operator
import time
from collections.abc import Callable
from typing import Any

import numpy as np

#: The answer cells of one notebook together: at most this many bytes of source are parsed.
SOURCE_BUDGET = 128 * 1024

#: The answer cells of one notebook together: at most this many syntax nodes are read (a pair
#: written as ``(84.8, 13.7)`` is four).
MAX_NODES = 100_000

#: At most this much of the process's time (CPU seconds) is spent reading one notebook's answers.
TIME_BUDGET_S = 1.0

#: Integers in an answer are at most this many bits (no ``10 ** 10 ** 10``).
MAX_INT_BITS = 4096

#: Arrays and lists computed by an answer hold at most this many numbers.
MAX_ITEMS = 1_000_000


class UnreadableError(Exception):
    """An answer the grader cannot compute without running code; the message says why."""


class BudgetError(UnreadableError):
    """A source left unread for its size or the notebook's budget: what it assigns is unknown,
    so an earlier value of the same name is no answer either."""


class Budget:
    """What is left of one notebook's reading budget: source bytes, syntax nodes and time
    (:data:`SOURCE_BUDGET`, :data:`MAX_NODES`, :data:`TIME_BUDGET_S`; the process's time, so
    that a busy machine does not turn an honest notebook down)."""

    def __init__(self, source_bytes: int = SOURCE_BUDGET, nodes: int = MAX_NODES,
                 seconds: float = TIME_BUDGET_S):
        self.source_bytes = source_bytes
        self.nodes = nodes
        self.deadline = time.process_time() + seconds

    def spend_source(self, size: int) -> None:
        """Take ``size`` bytes of source, or raise :class:`UnreadableError` if not left."""
        if size > self.source_bytes:
            raise BudgetError(f"the notebook's answer cells are longer than the "
                                  f"{SOURCE_BUDGET // 1024} KB the grader reads")
        self.source_bytes -= size

    def spend_nodes(self, n: int) -> None:
        """Take ``n`` syntax nodes, or raise :class:`UnreadableError` (also past the time)."""
        self.nodes -= n
        if self.nodes < 0:
            raise BudgetError(f"the notebook's answers are more than the "
                                  f"{MAX_NODES:,} syntax items the grader reads")
        self.on_time()

    def on_time(self) -> None:
        if time.process_time() > self.deadline:
            raise BudgetError(f"the notebook takes longer than {number_text(TIME_BUDGET_S)}"
                                  f" s to read")


def number_text(x: float) -> str:
    return f"{x:g}"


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

_BINARY: dict[type[ast.operator], Callable[[Any, Any], Any]] = {
    ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
    ast.Div: operator.truediv, ast.FloorDiv: operator.floordiv, ast.Mod: operator.mod,
    ast.Pow: operator.pow}
_UNARY: dict[type[ast.unaryop], Callable[[Any], Any]] = {ast.UAdd: operator.pos,
                                                          ast.USub: operator.neg}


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


def _broadcast_size(values: list[Any]) -> int:
    """How many numbers numpy would make of ``values`` broadcast together (0 when none is an
    array or a list)."""
    shapes = []
    for v in values:
        if isinstance(v, np.ndarray):
            shapes.append(v.shape)
        elif isinstance(v, (list, tuple)):
            try:
                shapes.append(np.shape(v))
            except ValueError:  # ragged: numpy refuses it too
                continue
    if not shapes:
        return 0
    try:
        return math.prod(np.broadcast_shapes(*shapes))
    except ValueError:  # shapes that do not broadcast: numpy refuses them too
        return 0


def evaluate(node: ast.AST, names: dict[str, Any], budget: Budget | None = None) -> Any:
    """The value of the expression ``node``, computed without running code.

    Parameters
    ----------
    node : ast.AST
        An expression (e.g. ``ast.parse("1 + 0.5", mode="eval").body``).
    names : dict
        Values of names the expression may use (the answers given before it).
    budget : Budget, optional
        The notebook's: its time is checked at every arithmetic operation and call.

    Returns
    -------
    The value: a number, a tuple or list of values, a numpy array, a string, ``...``.

    Raises
    ------
    UnreadableError
        If the expression is not literals, arithmetic on numbers, the functions of
        :data:`FUNCTIONS` and the constants of :data:`CONSTANTS` and ``names``; if it would
        make an array of more than :data:`MAX_ITEMS` numbers; if the budget is spent.

    Examples
    --------
    >>> evaluate(ast.parse("(1 + 0.5 + 0.25, round(1.5012, 3))", mode="eval").body, {})
    (1.75, 1.501)
    >>> evaluate(ast.parse("open('x', 'w')", mode="eval").body, {})
    Traceback (most recent call last):
    ...
    planar3r.practice.evaluating.UnreadableError: calls open, which the grader does not run
    """
    if isinstance(node, ast.Constant):
        if node.value is Ellipsis or isinstance(node.value, (int, float, complex, str)):
            return _checked(node.value)
        raise UnreadableError(f"a constant of type {type(node.value).__name__}")
    if isinstance(node, (ast.Tuple, ast.List)):
        if any(isinstance(item, ast.Starred) for item in node.elts):
            raise UnreadableError("a starred item")
        items = [evaluate(item, names, budget) for item in node.elts]
        return tuple(items) if isinstance(node, ast.Tuple) else items
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        value = evaluate(node.operand, names, budget)
        if not (_is_number(value) or isinstance(value, (complex, np.ndarray))):
            raise UnreadableError("a sign before something that is not a number")
        return _UNARY[type(node.op)](value)
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        left, right = evaluate(node.left, names, budget), evaluate(node.right, names, budget)
        for side in (left, right):
            if not (_is_number(side) or isinstance(side, (complex, np.ndarray))):
                raise UnreadableError("arithmetic on something that is not a number")
        if budget is not None:
            budget.on_time()
        if _broadcast_size([left, right]) > MAX_ITEMS:
            raise UnreadableError("an array too large to work with")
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
        keywords = [(k.arg, k.value) for k in node.keywords if k.arg is not None]
        if any(isinstance(a, ast.Starred) for a in node.args) or \
                len(keywords) != len(node.keywords):  # (a ** argument has no name)
            raise UnreadableError("a call with * or ** arguments")
        args = [evaluate(a, names, budget) for a in node.args]
        kwargs: dict[str, Any] = {}
        for keyword, given in keywords:
            if keyword == "dtype" and _dotted(given) in ("float", "int", "np.float64",
                                                         "numpy.float64"):
                kwargs["dtype"] = float if _dotted(given) != "int" else int
            else:
                kwargs[keyword] = evaluate(given, names, budget)
        if any(isinstance(a, str) for a in [*args, *kwargs.values()]):
            raise UnreadableError(f"calls {name} on a string")
        if budget is not None:
            budget.on_time()
        if _broadcast_size([*args, *kwargs.values()]) > MAX_ITEMS:
            raise UnreadableError("an array too large to work with")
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


