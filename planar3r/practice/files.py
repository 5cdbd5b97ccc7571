"""Writing files so that none is ever half-written, nor lost: the text goes to a temporary file
beside it, which then replaces it in one step (:func:`os.replace`); a file about to be replaced
by something else is first copied aside (:func:`keep_aside`), into the folder's ``kept/``."""

from __future__ import annotations

import datetime
import os
import shutil
import tempfile
from pathlib import Path

#: The mode of every file a student receives (a notebook, a feedback file): readable by all,
#: written by its owner.
STUDENT_MODE = 0o644

#: The mode of the instructor's files (the key, the secret, the roster, the grades).
PRIVATE_MODE = 0o600

#: The folder, beside the files of a class, where a file is kept before it is replaced.
KEPT_DIR = "kept"


def write_atomically(path: Path, data: str | bytes, mode: int | None = None) -> Path:
    """Write ``data`` (text as UTF-8) to ``path`` in one step: a reader sees the old file or the
    new one, never a part; on any error the old file is left as it was.

    Parameters
    ----------
    path : Path
        The file; its folder must exist.
    data : str or bytes
    mode : int, optional
        Permission bits for the new file (:data:`PRIVATE_MODE` for a secret,
        :data:`STUDENT_MODE` for a file a student reads); default: what the umask leaves of
        ``0o666``, as :func:`open` would give.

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
        os.chmod(temporary, _default_mode() if mode is None else mode)
        os.replace(temporary, path)
    except BaseException:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        raise
    return path


def _default_mode() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def stamp(moment: datetime.datetime | None = None) -> str:
    """A UTC time as it names kept files: ``20270111T093000.123456Z`` (sorts in time order)."""
    moment = datetime.datetime.now(datetime.timezone.utc) if moment is None else moment
    return moment.astimezone(datetime.timezone.utc).strftime("%Y%m%dT%H%M%S.%fZ")


def keep_aside(path: Path, folder: Path | None = None) -> Path:
    """Copy ``path`` into ``folder/kept/`` (default: the folder ``path`` is in) as
    ``<stamp>-<name>``, with its mode, before it is replaced; return the copy's path.

    The original is left in place (the caller replaces it atomically after), so that an
    interruption at any point loses nothing.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = write_atomically(Path(d) / "s001.ipynb", "answers")
    ...     kept = keep_aside(p)
    ...     kept.parent.name, kept.name.endswith("-s001.ipynb"), kept.read_text()
    ('kept', True, 'answers')
    """
    path = Path(path)
    target_dir = (path.parent if folder is None else Path(folder)) / KEPT_DIR
    target_dir.mkdir(exist_ok=True)
    os.chmod(target_dir, 0o700)
    base = f"{stamp()}-{path.name}"
    target, k = target_dir / base, 1
    while target.exists():
        k += 1
        target = target_dir / f"{base}.{k}"
    temporary = target_dir / f".{target.name}.tmp"
    shutil.copy2(path, temporary)
    os.replace(temporary, target)
    return target
