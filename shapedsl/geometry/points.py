"""Seeded, area-weighted sampling of points on a shape's surface.

The surface sampled is the surface of the **union** of the cuboids (:func:`union_mesh`), so
faces inside the shape are removed: a face where two parts touch or overlap, or a part nested
inside another, gets no points, and the points are spread uniformly over what one would see of
the solid.  Triangles are picked with probability proportional to their area and points placed
uniformly in them (the square-root barycentric method), from ``numpy.random.default_rng(seed)``:
the same shape and seed always give the same points.

Defaults: :data:`DEFAULT_POINTS` (2,048) for quick looks and training, :data:`EVAL_POINTS`
(10,000) for evaluation (:func:`shapedsl.geometry.metrics.compare`).
"""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from shapedsl.geometry._common import GeometryError
from shapedsl.geometry.mesh import union_mesh
from shapedsl.geometry.triangles import face_areas
from shapedsl.values import Part

DEFAULT_POINTS = 2048
EVAL_POINTS = 10_000


def sample_mesh_surface(vertices: np.ndarray, faces: np.ndarray, n: int = DEFAULT_POINTS,
                        seed: Optional[int] = 0) -> np.ndarray:
    """``n`` points, ``(n, 3)`` float64, uniform over the area of a triangle mesh."""
    if not isinstance(n, (int, np.integer)) or n < 1:
        raise GeometryError(f"the number of points must be a positive integer, got {n!r}")
    areas = face_areas(vertices, faces)
    total = areas.sum()
    if not total > 0:
        raise GeometryError("the surface has zero area: there is nothing to sample")
    rng = np.random.default_rng(seed)
    tri = rng.choice(len(faces), size=int(n), p=areas / total)
    r1, r2 = rng.random(int(n)), rng.random(int(n))
    s = np.sqrt(r1)
    a, b, c = (vertices[faces[tri, k]] for k in range(3))
    return (1 - s)[:, None] * a + (s * (1 - r2))[:, None] * b + (s * r2)[:, None] * c


def sample_surface(parts: Sequence[Part], n: int = DEFAULT_POINTS, seed: Optional[int] = 0,
                   isolate: bool = False) -> np.ndarray:
    """``n`` seeded points on the surface of the union of the parts' cuboids."""
    um = union_mesh(parts, isolate=isolate)
    return sample_mesh_surface(um.vertices, um.faces, n, seed)
