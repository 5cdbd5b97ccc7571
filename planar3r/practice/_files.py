"""Writing files so that none is ever half-written: the text goes to a temporary file beside it,
which then replaces it in one step (:func:`os.replace`)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def write_atomically(path: Path, data: str | bytes, mode: int | None = None) -> Path:
    """Write ``data`` (text as UTF-8) to ``path`` in one step: a reader sees the old file or the
    new one, never a part; on any error the old file is left as it was.

    Parameters
    ----------
    path : Path
        The file; its folder must exist.
    data : str or bytes
    mode : int, optional
        Permission bits for the new file (e.g. ``0o600`` for a secret).

    Raises
    ------
    OSError
        If the file cannot be written.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = write_atomically(Path(folder) / "a.txt", "hello")
    ...     path.read_text(), sorted(p.name for p in Path(folder).iterdir())
    ('hello', ['a.txt'])
    """
    path = Path(path)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    fd, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as out:
            out.write(raw)  # no fsync: the point is never half a file, not surviving a crash
        if mode is not None:
            os.chmod(temporary, mode)
        os.replace(temporary, path)
    except BaseException:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        raise
    return path
