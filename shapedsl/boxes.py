"""The ``(n, 6)`` box array, defined once for every module that handles parts as numbers
(geometry, validation, the numba kernels).

A row is one axis-aligned cuboid in the order of :class:`~shapedsl.values.Part`'s fields:

    (width, height, depth, x_pos, y_pos, z_pos)   -- size, then centre

so ``Part(*row)`` and ``part.as_tuple()`` convert without reordering.  Index a row with the
constants below (``boxes[:, SIZE]``, ``boxes[i, X]``), never with bare numbers.
"""
from __future__ import annotations

from typing import Any, Iterable, Sequence

import numpy as np

#: Field names of the six columns, in order.
FIELDS = ("width", "height", "depth", "x_pos", "y_pos", "z_pos")
#: Column indices (plain ints, so numba kernels read them as compile-time constants).
W, H, D, X, Y, Z = range(6)
#: The size columns (width, height, depth) and the centre columns (x, y, z).
SIZE = slice(W, D + 1)
CENTER = slice(X, Z + 1)


def from_parts(parts: Iterable[Any]) -> np.ndarray:
    """``(n, 6)`` float64 rows of anything with Part's fields (no checks; see
    ``shapedsl.geometry._common.part_boxes`` for the checked version)."""
    rows = [tuple(float(getattr(p, f)) for f in FIELDS) for p in parts]
    return np.array(rows, dtype=np.float64).reshape(-1, 6)


def make(center: Sequence[float], size: Sequence[float]) -> np.ndarray:
    """``(n, 6)`` rows from ``(n, 3)`` centres and ``(n, 3)`` sizes (or one of each)."""
    c = np.asarray(center, dtype=np.float64).reshape(-1, 3)
    s = np.asarray(size, dtype=np.float64).reshape(-1, 3)
    out = np.empty((max(len(c), len(s)), 6), dtype=np.float64)
    out[:, SIZE] = s
    out[:, CENTER] = c
    return out


def centers(boxes: np.ndarray) -> np.ndarray:
    return boxes[:, CENTER]


def sizes(boxes: np.ndarray) -> np.ndarray:
    return boxes[:, SIZE]


def bounds(boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-box min and max corners, each ``(n, 3)``."""
    half = boxes[:, SIZE] / 2
    return boxes[:, CENTER] - half, boxes[:, CENTER] + half


def from_bounds(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Rows from per-box min and max corners."""
    return make((lo + hi) / 2, hi - lo)


def normalisation(boxes: np.ndarray) -> tuple[tuple[float, float, float], float]:
    """The seed format's normalisation, the one definition of it (docs/seed-format.md): the
    bounding box of all boxes is centred at the origin and the shape is scaled so that the box
    corner farthest from that centre lies at radius 1 (a bounding-box corner need not be a part
    corner, so the rule uses the part corners).  Returns ``(center, scale)`` with
    ``normalised = (original - center) * scale`` and ``original = normalised / scale + center``.

    Raises ``ValueError`` for no boxes, or a farthest corner at radius 0 or not finite.
    """
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 6)
    if len(boxes) == 0:
        raise ValueError("cannot normalise a shape with no parts")
    lo, hi = bounds(boxes)
    mid = (lo.min(axis=0) + hi.max(axis=0)) / 2
    reach = np.abs(boxes[:, CENTER] - mid) + boxes[:, SIZE] / 2
    radius = float(np.sqrt((reach * reach).sum(axis=1)).max())
    if not radius > 0 or not np.isfinite(radius):
        raise ValueError(f"cannot normalise: farthest corner at radius {radius}")
    return (float(mid[0]), float(mid[1]), float(mid[2])), 1.0 / radius
