"""Shape similarity: Chamfer distance, F-score and voxel IoU.

All three are computed in the frame the parts are given in; programs and seed shapes use the
normalised frame (bounding box centred at the origin, farthest corner at radius 1), where the
defaults below are meant.  ``A`` is the target (reference), ``B`` the prediction.

Points are :func:`~shapedsl.geometry.points.sample_surface` samples of each union surface
(``n_points`` each, default 10,000), both drawn with the same seed, so a shape compared with
itself scores exactly CD 0, F 1 and IoU 1.  With ``d(p, S) = min over q in S of ||p - q||``
(Euclidean, nearest neighbours by ``scipy.spatial.cKDTree``):

* **Chamfer distance** ``CD = mean_{a in A} d(a, B) + mean_{b in B} d(b, A)``: the *sum* of the
  two directional means of *unsquared* distances, in normalised units, with no further scaling.
  ``squared=True`` uses ``d^2`` instead (the other common convention).  The two directional
  terms are reported too (see :class:`Metrics`); halve ``chamfer`` for the convention that
  averages the two directions instead of adding them.
* **F-score at tau** (default 0.03): precision = fraction of B's points with ``d(b, A) <= tau``,
  recall = fraction of A's points with ``d(a, B) <= tau``, ``F = 2 P R / (P + R)`` (0 when both
  are 0).
* **Voxel IoU**: ``|VA & VB| / |VA | VB|`` of the two occupancy grids (:func:`voxelize`,
  default 64^3 over [-1, 1]^3).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Optional, Sequence

import numpy as np

from shapedsl.geometry._common import GeometryError, require
from shapedsl.geometry.points import EVAL_POINTS, sample_surface
from shapedsl.geometry.voxels import DEFAULT_RESOLUTION, voxelize
from shapedsl.values import Part

DEFAULT_TAU = 0.03


def nearest_distances(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """For each point of ``src``, the Euclidean distance to the nearest point of ``dst``."""
    spatial = require("scipy.spatial", "nearest-neighbour distances")
    src, dst = np.asarray(src, dtype=np.float64), np.asarray(dst, dtype=np.float64)
    if src.ndim != 2 or dst.ndim != 2 or src.shape[1] != 3 or dst.shape[1] != 3 or not len(src) or not len(dst):
        raise GeometryError("point sets must be non-empty (n, 3) arrays")
    d, _ = spatial.cKDTree(dst).query(src, k=1)
    return d


def chamfer_distance(a: np.ndarray, b: np.ndarray, squared: bool = False) -> float:
    """``mean d(a, B) + mean d(b, A)`` (``d^2`` when ``squared``); 0 for identical sets."""
    dab, dba = nearest_distances(a, b), nearest_distances(b, a)
    if squared:
        dab, dba = dab ** 2, dba ** 2
    return float(dab.mean() + dba.mean())


def fscore(target: np.ndarray, pred: np.ndarray, tau: float = DEFAULT_TAU) -> tuple[float, float, float]:
    """``(F, precision, recall)`` at threshold ``tau`` (distances ``<= tau`` count)."""
    if not tau > 0:
        raise GeometryError(f"the F-score threshold tau must be > 0, got {tau!r}")
    precision = float((nearest_distances(pred, target) <= tau).mean())
    recall = float((nearest_distances(target, pred) <= tau).mean())
    f = 0.0 if precision + recall == 0 else 2 * precision * recall / (precision + recall)
    return f, precision, recall


def voxel_iou(va: np.ndarray, vb: np.ndarray) -> float:
    """Intersection over union of two boolean grids of the same shape (1.0 when both are empty)."""
    if va.shape != vb.shape:
        raise GeometryError(f"voxel grids differ in shape: {va.shape} vs {vb.shape}")
    union = np.logical_or(va, vb).sum()
    return 1.0 if union == 0 else float(np.logical_and(va, vb).sum() / union)


@dataclass(frozen=True)
class Metrics:
    """The result of :func:`compare`.  ``chamfer = chamfer_a_to_b + chamfer_b_to_a``, where
    ``chamfer_a_to_b`` is the mean distance from A's (target's) points to B and
    ``chamfer_b_to_a`` from B's (prediction's) points to A."""

    chamfer: float
    chamfer_a_to_b: float
    chamfer_b_to_a: float
    fscore: float
    precision: float
    recall: float
    iou: float
    tau: float
    n_points: int
    resolution: int
    squared: bool
    seed: Optional[int]

    def to_json(self) -> dict:
        return asdict(self)


def compare(parts_a: Sequence[Part], parts_b: Sequence[Part], n_points: int = EVAL_POINTS,
            tau: float = DEFAULT_TAU, resolution: int = DEFAULT_RESOLUTION, seed: Optional[int] = 0,
            squared: bool = False) -> Metrics:
    """Chamfer distance, F-score at ``tau`` and voxel IoU between target A and prediction B."""
    if not tau > 0:
        raise GeometryError(f"the F-score threshold tau must be > 0, got {tau!r}")
    pa = sample_surface(parts_a, n_points, seed)
    pb = sample_surface(parts_b, n_points, seed)
    dab, dba = nearest_distances(pa, pb), nearest_distances(pb, pa)
    precision = float((dba <= tau).mean())
    recall = float((dab <= tau).mean())
    f = 0.0 if precision + recall == 0 else 2 * precision * recall / (precision + recall)
    if squared:
        dab, dba = dab ** 2, dba ** 2
    iou = voxel_iou(voxelize(parts_a, resolution), voxelize(parts_b, resolution))
    return Metrics(float(dab.mean() + dba.mean()), float(dab.mean()), float(dba.mean()), f, precision,
                   recall, iou, float(tau), int(n_points), int(resolution), bool(squared), seed)
