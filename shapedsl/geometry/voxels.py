"""Voxelisation of a shape on an N x N x N grid over the normalised cube [-1, 1]^3.

Voxel ``(i, j, k)`` (indices along x, y, z) has centre ``-1 + (i + 0.5) * h`` (and so on),
with ``h = 2 / N``.  It is occupied when its centre lies inside a cuboid or within half a voxel
of one, measured along each axis: ``lo - h/2 < centre < hi + h/2`` on all three axes, that is,
when the voxel's open cell overlaps the closed cuboid.  A part thinner than a voxel therefore
still occupies one layer, and a face that lies exactly on a voxel boundary does not spill into
the next voxel.  Parts outside the cube are clipped.

Fully vectorised: each box adds +/-1 at the 8 corners of its index range in a difference
array, and three cumulative sums give the coverage count of every voxel.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from shapedsl.geometry._common import GeometryError, box_bounds, part_boxes
from shapedsl.values import Part

DEFAULT_RESOLUTION = 64
#: Relative slack on the half-voxel test, so a face exactly on a voxel boundary (up to
#: floating-point error) counts as touching, not overlapping, the next voxel.
EPS = 1e-9


def voxel_centres(resolution: int = DEFAULT_RESOLUTION, lo: float = -1.0, hi: float = 1.0) -> np.ndarray:
    """The ``resolution`` voxel-centre coordinates along one axis."""
    h = (hi - lo) / resolution
    return lo + (np.arange(resolution) + 0.5) * h


def voxelize(parts: Sequence[Part], resolution: int = DEFAULT_RESOLUTION,
             bounds: tuple[float, float] = (-1.0, 1.0)) -> np.ndarray:
    """A boolean ``(N, N, N)`` occupancy grid, indexed ``[x, y, z]``, over ``bounds`` on every
    axis (default the normalised cube [-1, 1]^3)."""
    if not isinstance(resolution, (int, np.integer)) or resolution < 1 or resolution > 1024:
        raise GeometryError(f"voxel resolution must be an integer in [1, 1024], got {resolution!r}")
    lo_b, hi_b = float(bounds[0]), float(bounds[1])
    if not hi_b > lo_b:
        raise GeometryError(f"voxel bounds must have lo < hi, got {bounds!r}")
    boxes = part_boxes(parts)
    n = int(resolution)
    h = (hi_b - lo_b) / n
    lo, hi = box_bounds(boxes)
    # Voxel i's centre is lo_b + (i + 0.5) h; it overlaps [lo, hi] when lo - h/2 < c < hi + h/2,
    # i.e. (lo - lo_b)/h - 1 < i < (hi - lo_b)/h.
    slack = EPS * n
    first = np.floor((lo - lo_b) / h - 1 + slack).astype(np.int64) + 1
    last = np.ceil((hi - lo_b) / h - slack).astype(np.int64)  # exclusive
    first = np.clip(first, 0, n)
    last = np.clip(last, 0, n)
    keep = (last > first).all(axis=1)
    first, last = first[keep], last[keep]
    diff = np.zeros((n + 1, n + 1, n + 1), dtype=np.int32)
    for corner in range(8):
        sel = [(last if (corner >> (2 - a)) & 1 else first)[:, a] for a in range(3)]
        sign = -1 if bin(corner).count("1") % 2 else 1
        np.add.at(diff, (sel[0], sel[1], sel[2]), sign)
    count = diff.cumsum(axis=0).cumsum(axis=1).cumsum(axis=2)
    return count[:n, :n, :n] > 0


def occupied_volume(grid: np.ndarray, bounds: tuple[float, float] = (-1.0, 1.0)) -> float:
    """The volume of the occupied voxels."""
    h = (bounds[1] - bounds[0]) / grid.shape[0]
    return float(grid.sum()) * h ** 3
