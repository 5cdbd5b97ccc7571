"""Reading the answers of a handed-in practice notebook without running it.

A handed-in notebook is data, never code: nothing in it is executed, imported or evaluated by
Python. Its answer cells (tag :data:`~planar3r.practice.ANSWER_TAG`) are *parsed*
(:func:`ast.parse`), and the right-hand side of each ``NAME = ...`` is computed by
:func:`.evaluating.evaluate`, a small evaluator of literals (numbers, tuples, lists, ``...``),
arithmetic and the math functions and constants a student uses (``math.*``, ``np.*``,
``round``, ``abs``, ...). Anything else -- a name it cannot know, an import, a call of anything
else, an attribute -- makes that answer *unreadable*, with the reason; the grader then takes
the value the check cell recorded as data in its output
(:data:`~planar3r.practice.checking.ANSWERS_MIME`) when the student ran it.

The work per notebook is bounded, whatever it holds: the file is scanned, not parsed
(:mod:`.scanning`: only its top levels are followed, each cell's members known by their size in
the file); an answer cell's source larger than :data:`MAX_CELL_BYTES` and a check cell's
outputs larger than :data:`MAX_OUTPUT_BYTES` are refused *before* they are parsed, as JSON or
as Python; and the notebook as a whole gets a budget (:class:`.evaluating.Budget`): at most
:data:`.evaluating.SOURCE_BUDGET` bytes of answer cells parsed, :data:`.evaluating.MAX_NODES`
syntax nodes evaluated and :data:`.evaluating.TIME_BUDGET_S` seconds of the process's time.
What is beyond a limit is unreadable, with the reason; the rest of the notebook is read as
usual.
"""

from __future__ import annotations

import ast
import json
import re
import warnings
from typing import Any, NamedTuple

import numpy as np

from .checking import ANSWERS_MIME
from .evaluating import Budget, BudgetError, UnreadableError, evaluate
from .key import ANSWER_TAG, CHECK_TAG, NAMES
from .scanning import Node, ScanError, parse_json, scan

#: A notebook file larger than this (bytes) is not read.
MAX_NOTEBOOK_BYTES = 64 * 1024 * 1024

#: An answer cell whose source takes more than this in the file (bytes) is not parsed (its
#: answers are unreadable): an answer cell holds a few lines. Parsing Python takes about a
#: kilobyte of memory per number written, so this also bounds the parse.
MAX_CELL_BYTES = 32 * 1024

#: A check cell's outputs taking more than this in the file (bytes) are not parsed (the answers
#: it recorded are not read); they hold a few printed lines and a few numbers.
MAX_OUTPUT_BYTES = 256 * 1024

#: A cell's metadata taking more than this in the file (bytes) is not read (nor its tags).
MAX_METADATA_BYTES = 64 * 1024

class Answer(NamedTuple):
    """One answer as read from a notebook: ``status`` is ``'value'`` (``value`` holds it),
    ``'missing'`` (not answered: ``...`` or no line for it) or ``'unreadable'`` (``reason``
    says why); ``text`` is the number as written when the answer is a number literal
    (``'0.80'``: its digits, which the float ``0.8`` has lost)."""

    status: str
    value: Any = None
    reason: str = ""
    text: str = ""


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
            reason: str | None, text: str = "") -> None:
    if isinstance(target, ast.Name):
        if reason is not None:
            answers[target.id] = Answer("unreadable", reason=reason)
            known.pop(target.id, None)
        elif value is Ellipsis:
            answers[target.id] = Answer("missing")
            known.pop(target.id, None)
        else:
            answers[target.id] = Answer("value", value, text=text)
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


def _literal_text(node: ast.AST | None, source: str) -> str:
    """The text of a number literal, signed or not, as written (``''`` for anything else)."""
    if node is None:
        return ""
    inner = node.operand if isinstance(node, ast.UnaryOp) and isinstance(
        node.op, (ast.UAdd, ast.USub)) else node
    if isinstance(inner, ast.Constant) and type(inner.value) in (int, float):
        return ast.get_source_segment(source, node) or ""
    return ""


def answers_in_source(source: str, known: dict[str, Any] | None = None,
                      budget: Budget | None = None) -> dict[str, Answer]:
    """The answers an answer cell's source gives, by name, read without running it.

    Each ``NAME = expression`` (also ``NAME: type = ...``, ``a, b = x, y``, ``NAME += x``) is
    computed with :func:`evaluate`; any other statement that binds a name makes that name
    unreadable (the grader does not run it). Names given earlier (``known``) may be used. The
    source is parsed only if it is within ``budget`` (one is made when none is given).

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
    budget = Budget() if budget is None else budget
    answers: dict[str, Answer] = {}
    if len(source) > MAX_CELL_BYTES:
        raise BudgetError(f"an answer cell longer than the {MAX_CELL_BYTES // 1024} KB the "
                          f"grader reads")
    budget.spend_source(len(source.encode("utf-8", "surrogatepass")))
    try:
        tree = ast.parse(source)
    except SyntaxError as error:
        raise UnreadableError(f"not Python (line {error.lineno}: {error.msg})") from None
    except (ValueError, RecursionError, MemoryError):
        raise UnreadableError("not Python the grader can read") from None
    budget.spend_nodes(sum(1 for _ in ast.walk(tree)))
    for statement in tree.body:
        targets = _targets(statement)  # (an assignment's: none for any other statement)
        if not isinstance(statement, (ast.Assign, ast.AnnAssign, ast.AugAssign)) or \
                statement.value is None:  # not an assignment, or an annotation alone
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
                    value = evaluate(expression, known, budget)
                else:
                    value = evaluate(statement.value, known, budget)
        except UnreadableError as error:
            reason = str(error)
        except (RecursionError, MemoryError):
            reason = "too deeply nested to read"
        text = "" if isinstance(statement, ast.AugAssign) else _literal_text(statement.value,
                                                                              source)
        for target in targets:
            _assign(target, value, answers, known, reason, text)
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
            if len(payload) > MAX_OUTPUT_BYTES:
                continue
            try:
                payload = json.loads(payload)
            except (ValueError, RecursionError):
                continue
        answers = payload.get("answers") if isinstance(payload, dict) else None
        if isinstance(answers, dict):
            out.update({k: v for k, v in answers.items() if k in NAMES})
    return out


def _size(n: int) -> str:
    """A size in the file for a reason: ``'2.8 MB'``, ``'40 KB'``."""
    return f"{n / 2**20:.1f} MB" if n >= 2**20 else f"{max(1, round(n / 1024))} KB"


class _Cell(NamedTuple):
    """A cell of a scanned notebook: its type, tags and the nodes of its source and outputs."""

    kind: str
    tags: list[str]
    source: Node | None
    outputs: Node | None


def _small(raw: bytes, node: Node | None, limit: int) -> Any:
    """The value of a node no larger than ``limit`` bytes (None when larger, missing, broken)."""
    if node is None or node.size > limit:
        return None
    try:
        return parse_json(raw, node)
    except (ValueError, RecursionError):
        return None


def _cells(raw: bytes, items: list[Node], notes: list[str]) -> list[_Cell]:
    """The cells of a notebook, from the items of its ``cells`` list (objects only)."""
    cells = []
    for k, item in enumerate(items, start=1):
        members = item.members  # (a cell is on a level the scan follows: an object has them)
        if item.kind != "object" or members is None:
            continue
        kind = _small(raw, members.get("cell_type"), 64)
        metadata = _small(raw, members.get("metadata"), MAX_METADATA_BYTES)
        if members.get("metadata") is not None and members["metadata"].size > MAX_METADATA_BYTES:
            notes.append(f"cell {k}: its metadata ({_size(members['metadata'].size)}) is too "
                         f"large to read, so are its tags")
        cells.append(_Cell(kind if isinstance(kind, str) else "", _tags({"metadata": metadata}),
                           members.get("source"), members.get("outputs")))
    return cells


#: How much of the start and of the end of a source too long to parse is searched for the
#: answer names it assigns (bytes each).
_NAMES_WINDOW = 4 * 1024


def _assigned(source: str) -> list[str]:
    """The answer names a source seems to assign (``NAME =`` somewhere in it)."""
    return [name for name in NAMES if name in source and re.search(
        r"(?<![\w.])" + name + r"\s*(?::[^=\n]*)?=(?!=)", source)]


def _names_in(raw: bytes, node: Node) -> list[str]:
    """The answer names a source too long to parse seems to assign (``NAME =`` in its first or
    last :data:`_NAMES_WINDOW` bytes in the file: where a cell's lines are, around a long one)."""
    head = raw[node.start:min(node.end, node.start + _NAMES_WINDOW)]
    tail = raw[max(node.start, node.end - _NAMES_WINDOW):node.end]
    head, tail = (part.replace(b"\\n", b"\n").replace(b"\\t", b"\t") for part in (head, tail))
    return [name for name in NAMES if any(
        name.encode() in part and re.search(
            rb"(?<![\w.])" + name.encode() + rb"\s*(?::[^=\n]*)?=(?!=)", part)
        for part in (head, tail))]


def _student(raw: bytes, top: dict[str, Node]) -> str | None:
    """The student id in a notebook's metadata (``top``: the notebook's members), if any."""
    metadata = top.get("metadata")
    ours = metadata.members.get("planar3r") if metadata is not None and metadata.members else None
    practice = ours.members.get("practice") if ours is not None and ours.members else None
    practice = _small(raw, practice, MAX_METADATA_BYTES)
    student = practice.get("student") if isinstance(practice, dict) else None
    return student if isinstance(student, str) else None


def read_notebook(raw: bytes, notes: list[str] | None = None
                  ) -> tuple[dict[str, Answer], str | None]:
    """The answers of a handed-in notebook (its bytes), by answer name, and its student id as
    its metadata says (None if it says none); what could not be read beyond the answers (a
    check cell's outputs too large, a cell's metadata too large) is added to ``notes``.

    Bounded work, whatever the file holds (see the module's docstring): an answer cell's source
    over :data:`MAX_CELL_BYTES`, a check cell's outputs over :data:`MAX_OUTPUT_BYTES` and what is
    beyond the notebook's :class:`Budget` are not parsed, their answers unreadable with the
    reason.

    Raises
    ------
    NotebookError
        If it is not a notebook (not JSON, truncated, too large, not nbformat 4, more than
        :data:`~planar3r.practice.scanning.TOKEN_BUDGET` items in its top levels) or not a
        practice notebook (no answer cell).
    """
    if len(raw) > MAX_NOTEBOOK_BYTES:
        raise NotebookError(f"larger than {MAX_NOTEBOOK_BYTES // 2**20} MB, not read")
    try:
        top = scan(raw)
    except ScanError as error:
        raise NotebookError(f"not a notebook: {error}") from None
    members = top.members if top.kind == "object" else None  # (the top level: it has them)
    cells_list = members.get("cells") if members is not None else None
    if members is None or cells_list is None or cells_list.kind != "array" or \
            cells_list.items is None:
        if top.kind == "scalar":
            try:
                raw[top.start:top.end].decode("utf-8")
            except UnicodeDecodeError:
                raise NotebookError("not UTF-8 text, so not a notebook") from None
            raise NotebookError("not a notebook: its JSON is broken or truncated") from None
        raise NotebookError("not a Jupyter notebook (no list of cells)")
    version = _small(raw, members.get("nbformat"), 64)
    if version != 4 or isinstance(version, bool):
        raise NotebookError(f"not a Jupyter notebook of format 4 (nbformat "
                            f"{str(version)[:20]!s})")
    notes = [] if notes is None else notes
    cells = _cells(raw, cells_list.items, notes)
    if not any(ANSWER_TAG in c.tags and c.kind == "code" for c in cells):
        raise NotebookError("not a practice notebook: no answer cell (tag 'answer')")
    budget = Budget()
    known: dict[str, Any] = {}
    found: dict[str, Answer] = {}
    recorded: dict[str, Any] = {}
    too_large: list[str] = []  # the check cells' outputs not read
    for cell in cells:
        if ANSWER_TAG in cell.tags and cell.kind == "code":
            _read_answer_cell(raw, cell.source, known, found, budget)
        if CHECK_TAG in cell.tags and cell.outputs is not None:
            if cell.outputs.size > MAX_OUTPUT_BYTES:
                too_large.append(_size(cell.outputs.size))
                notes.append(f"a check cell's outputs ({_size(cell.outputs.size)}, more than the "
                             f"{MAX_OUTPUT_BYTES // 1024} KB the grader reads) not read")
                continue
            outputs = _small(raw, cell.outputs, MAX_OUTPUT_BYTES)
            recorded.update(recorded_answers({"outputs": outputs}))
    answers: dict[str, Answer] = {}
    for name in NAMES:
        answer = found.get(name, Answer("missing"))
        if answer.status == "unreadable" and name in recorded:
            answer = Answer("value", recorded[name], reason="from the check cell's output")
        elif name not in found and name in recorded:
            answer = Answer("value", recorded[name], reason="from the check cell's output")
        elif answer.status == "unreadable" and too_large:
            answer = answer._replace(reason=f"{answer.reason}; and a check cell's outputs "
                                            f"({too_large[0]}) are too large to read")
        answers[name] = answer
    return answers, _student(raw, members)


def _read_answer_cell(raw: bytes, node: Node | None, known: dict[str, Any],
                      found: dict[str, Answer], budget: Budget) -> None:
    """The answers of one answer cell into ``found``, within its size limit and the budget."""
    if node is None:
        return
    reason = None
    if node.size > MAX_CELL_BYTES:
        reason = (f"an answer cell of {_size(node.size)}, longer than the "
                  f"{MAX_CELL_BYTES // 1024} KB the grader reads")
    else:
        try:  # out of time, or of source to read: not even parsed as JSON
            budget.on_time()
            if node.size > budget.source_bytes:
                budget.spend_source(node.size)
        except BudgetError as error:
            reason = str(error)
    if reason is not None:
        for name in _names_in(raw, node):
            found[name] = Answer("unreadable", reason=reason)
            known.pop(name, None)
        return
    try:
        source = _source({"source": parse_json(raw, node)})
    except (ValueError, RecursionError, NotebookError):
        for name in _names_in(raw, node):
            found.setdefault(name, Answer("unreadable", reason="an answer cell whose source is "
                                                               "not text (not UTF-8, or broken)"))
        return
    try:
        found.update(answers_in_source(source, known, budget))
    except BudgetError as error:  # not read: what it assigns replaces nothing known
        for name in _assigned(source):
            found[name] = Answer("unreadable", reason=str(error))
            known.pop(name, None)
    except UnreadableError as error:  # not Python: a kernel would not run it either
        for name in NAMES:
            if name not in found and name in source:
                found[name] = Answer("unreadable", reason=str(error))
