"""The numba kernel of the corner-distance matching (see ``metric``): module-level functions,
so numba can cache them on disk (functions built inside a closure cannot be cached)."""
import math

import numba
import numpy as np

from shapedsl.boxes import D, H, W, X, Y, Z  # the (n, 6) layout: size, then centre
from shapedsl.validate.assignment import hungarian


@numba.njit(cache=True)
def _corners(boxes):
    c = np.empty((boxes.shape[0], 8, 3))
    for i in range(boxes.shape[0]):
        k = 0
        for sx in (-0.5, 0.5):
            for sy in (-0.5, 0.5):
                for sz in (-0.5, 0.5):
                    c[i, k, 0] = boxes[i, X] + sx * boxes[i, W]
                    c[i, k, 1] = boxes[i, Y] + sy * boxes[i, H]
                    c[i, k, 2] = boxes[i, Z] + sz * boxes[i, D]
                    k += 1
    return c


@numba.njit(cache=True)
def _cost(pred, target):
    m, n = pred.shape[0], target.shape[0]
    cp = _corners(pred)
    ct = _corners(target)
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


# the assignment (Kuhn-Munkres with potentials) is written once, on Python lists, in
# ``assignment``; numba compiles the same function here
_hungarian = numba.njit(cache=True)(hungarian)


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
