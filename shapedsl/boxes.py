"""The ``(n, 6)`` box array, defined once for every module that handles parts as numbers
(geometry, validation, the numba kernels).

A row is one axis-aligned cuboid in the order of :class:`~shapedsl.values.Part`'s fields:

    (width, height, depth, x_pos, y_pos, z_pos)   -- size, then centre

so ``Part(*row)`` and ``part.as_tuple()`` convert without reordering.  Index a row with the
constants below (``boxes[:, SIZE]``, ``boxes[i, X]``), never with bare numbers, and convert
with :func:`from_parts` / :func:`to_parts`, never by hand.

Two normalisations live here, each once: the seed format's (:func:`normalisation`: centred,
farthest part corner at radius 1) and the unit box (:func:`unit_box`: centred, longest side of
the bounding box a given length), both applied with :func:`transform` and undone with
:func:`untransform`.
"""
from __future__ import annotations

from typing import Any, Iterable, Optional, Sequence

import numpy as np

from shapedsl.values import FIELDS, Part

# FIELDS (values.py, Part's own field order) names the six columns, in order.
#: Column indices (plain ints, so numba kernels read them as compile-time constants).
W, H, D, X, Y, Z = range(6)
#: The size columns (width, height, depth) and the centre columns (x, y, z).
SIZE = slice(W, D + 1)
CENTER = slice(X, Z + 1)


def row(part: Any) -> tuple[float, ...]:
    """One row: the six fields of anything with Part's fields, as floats."""
    return tuple(float(getattr(part, f)) for f in FIELDS)


def from_parts(parts: Iterable[Any]) -> np.ndarray:
    """``(n, 6)`` float64 rows of anything with Part's fields (no checks; see
    ``shapedsl.geometry._common.part_boxes`` for the checked version)."""
    return np.array([row(p) for p in parts], dtype=np.float64).reshape(-1, 6)


def to_parts(boxes: np.ndarray, like: Optional[Sequence[Any]] = None) -> list[Part]:
    """Parts of float rows; with ``like`` (as many parts), each keeps the name and origin of
    its part there."""
    rows = np.asarray(boxes, dtype=np.float64).reshape(-1, 6).tolist()
    if like is None:
        return [Part(*r) for r in rows]
    return [Part(*r, name=getattr(p, "name", None), origin=getattr(p, "origin", None)) for r, p in zip(rows, like)]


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


def envelope(boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The min and max corner, each ``(3,)``, of the bounding box of all boxes (as
    :func:`shapedsl.values.bounding_frame` of their parts)."""
    lo, hi = bounds(np.asarray(boxes, dtype=np.float64).reshape(-1, 6))
    return lo.min(axis=0), hi.max(axis=0)


def transform(boxes: np.ndarray, center: Sequence[float], scale: float) -> np.ndarray:
    """``(boxes - center) * scale``: centres moved and scaled, sizes scaled."""
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 6)
    return make((boxes[:, CENTER] - np.asarray(center, dtype=np.float64)) * scale, boxes[:, SIZE] * scale)


def untransform(boxes: np.ndarray, center: Sequence[float], scale: float) -> np.ndarray:
    """The inverse of :func:`transform`: ``boxes / scale + center``."""
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 6)
    return make(boxes[:, CENTER] / scale + np.asarray(center, dtype=np.float64), boxes[:, SIZE] / scale)


def unit_box(lo: Sequence[float], hi: Sequence[float], side: float = 1.0) -> tuple[np.ndarray, float]:
    """The normalisation to the unit box, the one definition of it: the bounding box
    ``[lo, hi]`` centred at the origin and its longest side scaled to ``side`` (1 for the
    evaluation's reconstruction metrics, 2 for the recognition networks' [-1, 1] frame).
    Returns ``(center, scale)`` for :func:`transform`."""
    lo, hi = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
    return (lo + hi) / 2, side / float((hi - lo).max())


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
    lo, hi = envelope(boxes)
    mid = (lo + hi) / 2
    reach = np.abs(boxes[:, CENTER] - mid) + boxes[:, SIZE] / 2
    radius = float(np.sqrt((reach * reach).sum(axis=1)).max())
    if not radius > 0 or not np.isfinite(radius):
        raise ValueError(f"cannot normalise: farthest corner at radius {radius}")
    return (float(mid[0]), float(mid[1]), float(mid[2])), 1.0 / radius
