"""The corner distance between cuboid sets, and the optimal one-to-one matching.

For a predicted cuboid A and a target cuboid B, with corner sets C(A), C(B) (8 corners each):

    d(A, B) = max( max_{a in C(A)} min_{b in C(B)} |a - b|,
                   max_{b in C(B)} min_{a in C(A)} |a - b| )

i.e. the Hausdorff distance between the two corner sets: the largest distance from a corner
of either cuboid to the nearest corner of the other, which makes it symmetric.  Two sets match
only if they have the same number of cuboids; then an optimal one-to-one assignment minimises
the summed distance, the match is invalid if any assigned distance exceeds the threshold
(0.25 in the shape's unit-sphere frame), and its error is the mean assigned distance.

Boxes are ``(n, 6)`` arrays in the layout of :mod:`shapedsl.boxes` (size, then centre).  :func:`match_batch` is the
numba kernel used by validation and recognition; :func:`match_reference` is the plain
numpy + scipy version it is tested against.
"""
from __future__ import annotations

import math

import numpy as np

from shapedsl.boxes import CENTER, SIZE

INVALID = math.inf
_SIGNS = np.array([[sx, sy, sz] for sx in (-0.5, 0.5) for sy in (-0.5, 0.5) for sz in (-0.5, 0.5)])


def corners(boxes: np.ndarray) -> np.ndarray:
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 6)
    return boxes[:, None, CENTER] + _SIGNS[None, :, :] * boxes[:, None, SIZE]


def cost_matrix(pred: np.ndarray, target: np.ndarray) -> np.ndarray:
    cp, ct = corners(pred), corners(target)
    diff = cp[:, None, :, None, :] - ct[None, :, None, :, :]          # (m, n, 8, 8, 3)
    dist = np.sqrt(((diff[..., 0] * diff[..., 0] + diff[..., 1] * diff[..., 1]) + diff[..., 2] * diff[..., 2]))
    return np.maximum(dist.min(axis=3).max(axis=2), dist.min(axis=2).max(axis=2))


def match_reference(pred: np.ndarray, target: np.ndarray, threshold: float = 0.25) -> float:
    """Mean assigned corner distance, or inf when counts differ or a pair is too far."""
    from scipy.optimize import linear_sum_assignment
    pred = np.asarray(pred, dtype=np.float64).reshape(-1, 6)
    target = np.asarray(target, dtype=np.float64).reshape(-1, 6)
    if len(pred) != len(target) or len(pred) == 0:
        return INVALID
    cost = cost_matrix(pred, target)
    rows, cols = linear_sum_assignment(cost)
    assigned = cost[rows, cols]
    if assigned.max() > threshold:
        return INVALID
    return float(assigned.sum() / len(assigned))


# ----------------------------------------------------------------- the numba kernel
def _build_kernel():
    from shapedsl.validate import kernel as k     # needs numba: the `fast` extra
    return k.match_one, k.match_batch


_KERNEL = None


def kernel():
    global _KERNEL
    if _KERNEL is None:
        _KERNEL = _build_kernel()
    return _KERNEL


def match(pred: np.ndarray, target: np.ndarray, threshold: float = 0.25) -> float:
    """The numba kernel on one pair of sets (falls back to the reference without numba)."""
    try:
        match_one, _ = kernel()
    except ImportError:
        return match_reference(pred, target, threshold)
    return float(match_one(np.ascontiguousarray(pred, dtype=np.float64).reshape(-1, 6),
                           np.ascontiguousarray(target, dtype=np.float64).reshape(-1, 6), threshold))


def match_batch(pred: np.ndarray, offsets: np.ndarray, ok: np.ndarray, target: np.ndarray,
                threshold: float = 0.25) -> np.ndarray:
    """Errors of many executions against one target: ``pred[offsets[k]:offsets[k+1]]`` is
    execution k's parts; ``ok[k]`` is False for a failed execution (error inf)."""
    _, batch = kernel()
    return batch(np.ascontiguousarray(pred, dtype=np.float64).reshape(-1, 6),
                 np.ascontiguousarray(offsets, dtype=np.int64),
                 np.ascontiguousarray(ok, dtype=np.bool_),
                 np.ascontiguousarray(target, dtype=np.float64).reshape(-1, 6), float(threshold))
