"""Triangle-array facts that both the boolean (:mod:`shapedsl.geometry._boolean`) and the mesh
stage (:mod:`shapedsl.geometry.mesh`) read: numpy only, below both of them.

A mesh here is ``vertices`` (V, 3) float64 and ``faces`` (F, 3) int64, counter-clockwise seen
from outside.
"""
from __future__ import annotations

import numpy as np


def face_areas(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def edges_closed(faces: np.ndarray) -> bool:
    """True when each directed edge occurs exactly once and is matched by its reverse."""
    if len(faces) == 0:
        return False
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    n = int(faces.max()) + 1
    fwd = e[:, 0] * n + e[:, 1]
    rev = e[:, 1] * n + e[:, 0]
    fwd_sorted = np.sort(fwd)
    if np.any(fwd_sorted[1:] == fwd_sorted[:-1]):
        return False
    return bool(np.array_equal(fwd_sorted, np.sort(rev)))


def compact(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Drop unused vertices and renumber ``faces``."""
    used, inverse = np.unique(faces.reshape(-1), return_inverse=True)
    return vertices[used], inverse.reshape(-1, 3).astype(np.int64)
