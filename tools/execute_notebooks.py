"""Re-execute notebooks in place, top to bottom in a fresh kernel, so that their committed
outputs are current:  python tools/execute_notebooks.py [NOTEBOOK_OR_FOLDER ...]

Without arguments: every notebook of the collection, notebooks/NN_*.ipynb, then the exercises,
notebooks/exercises/NN_*.ipynb (their stubs unfilled: the checks say "not written yet") and
their solutions, notebooks/exercises/solutions/NN_*.ipynb (every check ✓). A folder stands for
the NN_*.ipynb in it and in its subfolders.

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


#: The folders of the committed notebooks, in the order they are executed.
FOLDERS = (ROOT / "notebooks", ROOT / "notebooks" / "exercises",
           ROOT / "notebooks" / "exercises" / "solutions")


def notebooks(argv: list[str]) -> list[Path]:
    """The notebooks named (a folder: its numbered notebooks, recursively), or all of them."""
    if not argv:
        return [path for folder in FOLDERS for path in sorted(folder.glob("[0-9]*.ipynb"))]
    paths = []
    for arg in argv:
        path = Path(arg).resolve()
        paths += sorted(path.rglob("[0-9]*.ipynb")) if path.is_dir() else [path]
    return paths


def main(argv: list[str]) -> None:
    for path in notebooks(argv):
        execute(path)


if __name__ == "__main__":
    main(sys.argv[1:])
