"""What tests read of a library's private state, in one place, for each version it was written
for: each reader's canary is in ``tests/test_library_internals.py``."""

from __future__ import annotations

import numpy as np


def polygon_vertices(collection) -> np.ndarray:
    """The 3D vertices a drawn ``Poly3DCollection`` holds, shape ``(N, 3)``, polygon after
    polygon: matplotlib 3.11 keeps them as ``_faces`` (polygons, vertices, 3), 3.10 as ``_vec``
    (x, y, z, 1 by vertex)."""
    faces = getattr(collection, "_faces", None)
    if faces is not None:
        return np.asarray(faces).reshape(-1, 3)
    return np.asarray(collection._vec)[:3].T
