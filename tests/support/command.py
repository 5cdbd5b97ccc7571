"""The command line run in the test's own process, as a user types it."""

from __future__ import annotations

from planar3r.cli import main


def run(capsys, *args: str) -> tuple[int, str, str]:
    """``planar3r ARGS...`` by its ``main``: (exit code, stdout, stderr), ``capsys`` being
    pytest's fixture (an exit by ``SystemExit``, argparse's, gives its code)."""
    try:
        code = main(list(args))
    except SystemExit as stop:
        code = stop.code
    out, err = capsys.readouterr()
    return code, out, err
