"""The corner distance between cuboid sets, and the optimal one-to-one matching.

For a predicted cuboid A and a target cuboid B, with corner sets C(A), C(B) (8 corners each):

    d(A, B) = max( max_{a in C(A)} min_{b in C(B)} |a - b|,
                   max_{b in C(B)} min_{a in C(A)} |a - b| )

i.e. the Hausdorff distance between the two corner sets: the largest distance from a corner
of either cuboid to the nearest corner of the other, which makes it symmetric.  Two sets match
only if they have the same number of cuboids; then an optimal one-to-one assignment minimises
the summed distance, the match is invalid if any assigned distance exceeds the threshold
(0.25 in the shape's unit-sphere frame), and its error is the mean assigned distance.

Boxes are arrays of rows ``(w, h, d, x, y, z)`` (size, then centre).  :func:`match_batch` is the
numba kernel used by validation and recognition; :func:`match_reference` is the plain
numpy + scipy version it is tested against.
"""
from __future__ import annotations

import math

import numpy as np

INVALID = math.inf
_SIGNS = np.array([[sx, sy, sz] for sx in (-0.5, 0.5) for sy in (-0.5, 0.5) for sz in (-0.5, 0.5)])


def corners(boxes: np.ndarray) -> np.ndarray:
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 6)
    return boxes[:, None, 3:6] + _SIGNS[None, :, :] * boxes[:, None, 0:3]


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
    import numba

    @numba.njit(cache=True)
    def _cost(pred, target):
        m, n = pred.shape[0], target.shape[0]
        cp = np.empty((m, 8, 3))
        ct = np.empty((n, 8, 3))
        for i in range(m):
            k = 0
            for sx in (-0.5, 0.5):
                for sy in (-0.5, 0.5):
                    for sz in (-0.5, 0.5):
                        cp[i, k, 0] = pred[i, 3] + sx * pred[i, 0]
                        cp[i, k, 1] = pred[i, 4] + sy * pred[i, 1]
                        cp[i, k, 2] = pred[i, 5] + sz * pred[i, 2]
                        k += 1
        for j in range(n):
            k = 0
            for sx in (-0.5, 0.5):
                for sy in (-0.5, 0.5):
                    for sz in (-0.5, 0.5):
                        ct[j, k, 0] = target[j, 3] + sx * target[j, 0]
                        ct[j, k, 1] = target[j, 4] + sy * target[j, 1]
                        ct[j, k, 2] = target[j, 5] + sz * target[j, 2]
                        k += 1
        cost = np.empty((m, n))
        dist = np.empty((8, 8))
        for i in range(m):
            for j in range(n):
                for a in range(8):
                    for b in range(8):
                        dx = cp[i, a, 0] - ct[j, b, 0]
                        dy = cp[i, a, 1] - ct[j, b, 1]
                        dz = cp[i, a, 2] - ct[j, b, 2]
                        dist[a, b] = math.sqrt((dx * dx + dy * dy) + dz * dz)
                worst = 0.0
                for a in range(8):
                    best = np.inf
                    for b in range(8):
                        best = min(best, dist[a, b])
                    worst = max(worst, best)
                for b in range(8):
                    best = np.inf
                    for a in range(8):
                        best = min(best, dist[a, b])
                    worst = max(worst, best)
                cost[i, j] = worst
        return cost

    @numba.njit(cache=True)
    def _hungarian(cost):
        # O(n^3) shortest augmenting paths (Kuhn-Munkres with potentials), square matrices.
        n = cost.shape[0]
        u = np.zeros(n + 1)
        v = np.zeros(n + 1)
        p = np.zeros(n + 1, dtype=np.int64)
        way = np.zeros(n + 1, dtype=np.int64)
        for i in range(1, n + 1):
            p[0] = i
            j0 = 0
            minv = np.full(n + 1, np.inf)
            used = np.zeros(n + 1, dtype=np.bool_)
            while True:
                used[j0] = True
                i0 = p[j0]
                delta = np.inf
                j1 = 0
                for j in range(1, n + 1):
                    if not used[j]:
                        cur = cost[i0 - 1, j - 1] - u[i0] - v[j]
                        if cur < minv[j]:
                            minv[j] = cur
                            way[j] = j0
                        if minv[j] < delta:
                            delta = minv[j]
                            j1 = j
                for j in range(n + 1):
                    if used[j]:
                        u[p[j]] += delta
                        v[j] -= delta
                    else:
                        minv[j] -= delta
                j0 = j1
                if p[j0] == 0:
                    break
            while True:
                j1 = way[j0]
                p[j0] = p[j1]
                j0 = j1
                if j0 == 0:
                    break
        assign = np.empty(n, dtype=np.int64)      # row -> column
        for j in range(1, n + 1):
            assign[p[j] - 1] = j - 1
        return assign

    @numba.njit(cache=True)
    def match_one(pred, target, threshold):
        n = target.shape[0]
        if pred.shape[0] != n or n == 0:
            return np.inf
        cost = _cost(pred, target)
        assign = _hungarian(cost)
        total = 0.0
        for i in range(n):
            c = cost[i, assign[i]]
            if c > threshold:
                return np.inf
            total += c
        return total / n

    @numba.njit(cache=True)
    def match_batch(pred, offsets, ok, target, threshold):
        e = offsets.shape[0] - 1
        out = np.empty(e)
        for k in range(e):
            if ok[k]:
                out[k] = match_one(pred[offsets[k]:offsets[k + 1]], target, threshold)
            else:                  # a failed execution
                out[k] = np.inf
        return out

    return match_one, match_batch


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
