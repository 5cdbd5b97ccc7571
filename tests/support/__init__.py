"""The tests' helpers, one module per job (``hub``: a real JupyterHub on this machine).

Until the arms' helpers move here from ``tests/support.py`` (``support.arms``), this package
hands on that module's names, so that ``from support import exam_H`` keeps working."""

from pathlib import Path as _Path

_OLD = _Path(__file__).resolve().parent.parent / "support.py"
if _OLD.is_file():
    exec(compile(_OLD.read_text(), str(_OLD), "exec"))  # noqa: S102
