"""What the kernel knows of a practice notebook's answer cells: whether the cell that last set an
answer ran through, and the digits its numbers were written with.

A check cell is handed the answers' current values (``check(my_exam, r1=r1)``). Without more, it
would judge a value the student no longer sees: an answer cell that failed (``R1 = 1.55 m``, a
syntax error) leaves the names it sets as an earlier run left them, and an answer cell never run
leaves them undefined. The set-up cell calls :func:`watch_answer_cells`, which registers two
IPython hooks and gives every answer name not yet defined the placeholder :data:`NOT_RUN`:

- ``post_run_cell`` records, for every answer name a cell sets (read from its text, so also when
  it does not parse), whether that run succeeded and with which error, and the literal text of
  each number it assigns (``H_max = 0.80``: two significant digits, though the float is 0.8);
- ``pre_run_cell`` keeps the text of the cell being run, for the numbers written in the check
  call itself (``check(my_exam, H_max=0.80)``).

:func:`planar3r.practice.check` then says ``not checked`` for an answer whose value is the
placeholder or whose cell's last run failed, instead of judging it. Outside IPython nothing is
registered and every answer is judged as given.
"""

from __future__ import annotations

import ast
import re
import warnings
from typing import Any, NamedTuple

from .key import NAMES


class _NotRun:
    """The value of an answer name until its answer cell has run."""

    def __repr__(self) -> str:
        return "<not run yet: run this answer's cell>"

    def __reduce__(self) -> str:
        return "NOT_RUN"


#: The placeholder an answer name holds until a cell that sets it has run.
NOT_RUN = _NotRun()


class CellRun(NamedTuple):
    """The last run of a cell that set an answer: whether it ran through (``ok``), the error
    that stopped it, in words without its message (``'a SyntaxError on line 2'``: a message
    may echo a number), and the literal texts of the numbers it assigned, by name."""

    ok: bool
    error: str = ""
    texts: dict[str, str] = {}  # noqa: RUF012 -- a NamedTuple's default, never changed


#: By answer name: the last run of a cell that set it.
RUNS: dict[str, CellRun] = {}

#: The text of the cell being run (set before it runs).
_current: list[str] = [""]

#: The hooks registered, with the shell they were registered on.
_registered: list[tuple[Any, Any, Any]] = []

_ASSIGNMENT = re.compile(r"^(?P<lhs>[^=#'\"]*?)\s*(?:[-+*/%@&|^]|//|\*\*|>>|<<)?=(?!=)")
_ANNOTATED = re.compile(r"^\s*(?P<name>[A-Za-z_]\w*)\s*:")


def names_set_by(source: str) -> set[str]:
    """The answer names a cell's text sets: from its syntax tree when it parses (the targets of
    its assignments, outside function and class bodies), else line by line (what stands left of
    an ``=``), so that a cell with a syntax error is known by the names it meant to set.

    >>> sorted(names_set_by("r1 = 0.75\\nR1 = 1.55 m"))
    ['R1', 'r1']
    >>> sorted(names_set_by("T, q_goal = 1.5, (0, 0, 0)\\nx = T"))
    ['T', 'q_goal']
    """
    try:
        tree = ast.parse(source)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        found = set()
        for line in source.splitlines():
            for pattern in (_ASSIGNMENT, _ANNOTATED):
                m = pattern.match(line)
                if m:
                    found.update(re.findall(r"[A-Za-z_]\w*", m.group(1)))
        return found & set(NAMES)
    found = set()
    todo: list[ast.AST] = list(tree.body)
    while todo:
        node = todo.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef, ast.Lambda)):
            continue
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            found.add(node.id)
        todo.extend(ast.iter_child_nodes(node))
    return found & set(NAMES)


def _number_text(node: ast.AST, source: str) -> str | None:
    """The text of a number literal (signed or not), as written; None for anything else."""
    inner = node.operand if isinstance(node, ast.UnaryOp) and isinstance(
        node.op, (ast.UAdd, ast.USub)) else node
    if isinstance(inner, ast.Constant) and type(inner.value) in (int, float):
        return ast.get_source_segment(source, node)
    return None


def literal_texts(source: str) -> dict[str, str]:
    """The text of every number literal a cell assigns to an answer name, or hands to
    ``check`` as a keyword: ``{'H_max': '0.80'}``.

    >>> literal_texts("H_max = 0.80\\nq_max = (84.8, 13.7)\\ncheck(my_exam, T=1.50)")
    {'H_max': '0.80', 'T': '1.50'}
    """
    try:
        tree = ast.parse(source)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return {}
    texts = {}
    for statement in tree.body:
        if isinstance(statement, (ast.Assign, ast.AnnAssign)) and statement.value is not None:
            targets = statement.targets if isinstance(statement, ast.Assign) else \
                [statement.target]
            text = _number_text(statement.value, source)
            for target in targets:
                if text is not None and isinstance(target, ast.Name) and target.id in NAMES:
                    texts[target.id] = text
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "check":
            for keyword in node.keywords:
                text = _number_text(keyword.value, source)
                if keyword.arg in NAMES and text is not None:
                    texts[keyword.arg] = text
    return texts


def _error_words(error: BaseException | None, shell: Any) -> str:
    """``'a SyntaxError on line 2'``: the error's type and the cell's line, never its message."""
    if error is None:
        return "an error"
    kind = type(error).__name__
    article = "an" if kind[:1].lower() in "aeiou" else "a"
    line = getattr(error, "lineno", None) if isinstance(error, SyntaxError) else None
    tb = error.__traceback__
    while line is None and tb is not None:  # the cell's own frame: its globals are the user's
        if tb.tb_frame.f_globals is getattr(shell, "user_ns", None):
            line = tb.tb_lineno
        tb = tb.tb_next
    return f"{article} {kind}" + (f" on line {line}" if line else "")


def _pre_run_cell(info: Any) -> None:
    _current[0] = getattr(info, "raw_cell", "") or ""


def _post_run_cell(result: Any, shell: Any) -> None:
    try:
        source = getattr(getattr(result, "info", None), "raw_cell", None) or _current[0]
        names = names_set_by(source)
        if not names:
            return
        ok = bool(result.success)
        error = "" if ok else _error_words(result.error_before_exec or result.error_in_exec,
                                           shell)
        texts = literal_texts(source) if ok else {}
        for name in names:
            RUNS[name] = CellRun(ok, error, {name: texts[name]} if name in texts else {})
    except Exception:  # a hook never breaks the student's notebook  # pragma: no cover
        pass


def watch_answer_cells() -> None:
    """In a Jupyter kernel, let each check cell say when the cell of an answer did not run
    (the set-up cell of a practice notebook calls it; see the module's docstring). Calling it
    again registers nothing twice and keeps every answer already given; outside IPython it does
    nothing."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover -- IPython comes with Jupyter
        return
    shell = get_ipython()
    if shell is None:
        return
    for old_shell, old_pre, old_post in _registered:
        for event, hook in (("pre_run_cell", old_pre), ("post_run_cell", old_post)):
            try:
                old_shell.events.unregister(event, hook)
            except ValueError:
                pass
    _registered.clear()

    def post(result: Any) -> None:
        _post_run_cell(result, shell)

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        shell.events.register("pre_run_cell", _pre_run_cell)
        shell.events.register("post_run_cell", post)
    _registered.append((shell, _pre_run_cell, post))
    for name in NAMES:
        shell.user_ns.setdefault(name, NOT_RUN)


def current_shell_value(name: str) -> Any:
    """The value ``name`` has in the kernel (a sentinel when it has none, or outside one)."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover
        return _ABSENT
    shell = get_ipython()
    return _ABSENT if shell is None else shell.user_ns.get(name, _ABSENT)


_ABSENT = object()


def run_of(name: str, value: Any) -> tuple[str | None, str | None]:
    """Why ``value``, handed to a check as ``name``, is not to be judged (None when it is),
    and the literal text it was written with (None when unknown): the words of a ``not
    checked`` line, and the digits of a number."""
    if value is NOT_RUN:
        return "its answer cell has not run yet: run it, then this cell", None
    run = RUNS.get(name)
    current = literal_texts(_current[0]).get(name)
    if run is None or value is not current_shell_value(name):
        return None, current  # a value written in the check call, or never tracked
    if not run.ok:
        return (f"its answer cell did not run through (it stopped with {run.error}), so its "
                f"value is not what the cell says: fix the cell and run it, then this cell"), None
    return None, run.texts.get(name, current)
