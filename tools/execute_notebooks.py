"""Re-execute notebooks in place, top to bottom in a fresh kernel, so that their committed
outputs are current:  python tools/execute_notebooks.py [notebooks/NN_*.ipynb ...]

nbclient can hang forever after a cell that displays an Output widget (nbclient issue #312); the
guard below stops it from syncing Output widgets' state, and every cell has a timeout. Widget
state is not stored (it would bloat the files and GitHub does not render it anyway).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import nbclient.output_widget
import nbformat
from nbclient import NotebookClient

nbclient.output_widget.OutputWidget.sync_state = lambda self: None

ROOT = Path(__file__).resolve().parents[1]


def execute(path: Path, timeout: int = 120) -> None:
    """Execute one notebook in place, with its folder as working directory."""
    nb = nbformat.read(path, as_version=4)
    os.environ.setdefault("PYTHONHASHSEED", "0")
    client = NotebookClient(nb, timeout=timeout, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}},
                            store_widget_state=False, record_timing=False)
    client.execute()
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            if output.get("output_type") == "stream" and output.get("name") == "stderr":
                raise SystemExit(f"{path}: a cell wrote to stderr:\n{output.get('text')}")
    nb.metadata.pop("widgets", None)
    nbformat.write(nb, path)
    print(f"executed {path.relative_to(ROOT)}")


def main(argv: list[str]) -> None:
    paths = [Path(a).resolve() for a in argv] or sorted((ROOT / "notebooks").glob("[0-9]*.ipynb"))
    for path in paths:
        execute(path)


if __name__ == "__main__":
    main(sys.argv[1:])
