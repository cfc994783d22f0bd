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

from shapedsl.backends import cost as cost_model
from shapedsl.boxes import CENTER, SIZE
from shapedsl.validate.assignment import hungarian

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


# ------------------------------------------- the kernel's algorithm, without numba
def _assigned_mean(cost: list[list[float]], threshold: float) -> float:
    """``kernel.match_one`` after its cost matrix."""
    n = len(cost)
    total = 0.0
    for i, j in enumerate(hungarian(cost)):
        c = cost[i][j]
        if c > threshold:
            return INVALID
        total += c
    return total / n


def _axis_terms(pred: np.ndarray, target: np.ndarray, axis: int) -> tuple[np.ndarray, np.ndarray]:
    """Along one axis, for every (execution, predicted part i, target part j): the largest over
    the corners of i of the smallest squared difference to a corner of j, and the other way."""
    size, centre = SIZE.start + axis, CENTER.start + axis
    p_lo = (pred[..., centre] + -0.5 * pred[..., size])[:, :, None]   # (m, n, 1), as the kernel
    p_hi = (pred[..., centre] + 0.5 * pred[..., size])[:, :, None]
    t_lo = (target[:, centre] + -0.5 * target[:, size])[None, None, :]  # (1, 1, n)
    t_hi = (target[:, centre] + 0.5 * target[:, size])[None, None, :]
    ll, lh, hl, hh = (np.square(a - b) for a, b in ((p_lo, t_lo), (p_lo, t_hi), (p_hi, t_lo), (p_hi, t_hi)))
    return (np.maximum(np.minimum(ll, lh), np.minimum(hl, hh)),
            np.maximum(np.minimum(ll, hl), np.minimum(lh, hh)))


def cost_matrices(pred: np.ndarray, target: np.ndarray) -> np.ndarray:
    """``(m, n, n)`` corner distances of m predicted sets of n parts against one target, equal
    bit for bit to the kernel's ``_cost`` without its 8 x 8 corner pairs: a corner's squared
    distance is ``(dx*dx + dy*dy) + dz*dz``, rounding (of +, and of sqrt) is monotone, and each
    term depends on one axis only, so the min over target corners and the max over predicted
    corners of that sum are the sums of the per-axis mins and maxes, rounded alike."""
    (fx, bx), (fy, by), (fz, bz) = (_axis_terms(pred, target, a) for a in range(3))
    return np.maximum(np.sqrt((fx + fy) + fz), np.sqrt((bx + by) + bz))


def survivors(pred: np.ndarray, offsets: np.ndarray, ok: np.ndarray, target: np.ndarray,
              threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """The executions that need an assignment solved, and their cost matrices ``(m, n, n)``:
    those that returned as many parts as the target, where every predicted and every target
    part has some partner within ``threshold`` (otherwise any assignment pairs one of them
    beyond it: the match is invalid whatever it is)."""
    target = np.ascontiguousarray(target, dtype=np.float64).reshape(-1, 6)
    n = len(target)
    offsets = np.asarray(offsets, dtype=np.int64)
    same = np.flatnonzero(np.asarray(ok, dtype=bool) & (np.diff(offsets) == n)) if n else np.zeros(0, np.int64)
    pred = np.asarray(pred, dtype=np.float64)
    cost = cost_matrices(pred[offsets[same][:, None] + np.arange(n)[None, :]].reshape(-1, n, 6), target)
    good = (cost.min(axis=2) <= threshold).all(axis=1) & (cost.min(axis=1) <= threshold).all(axis=1)
    return same[good], cost[good]


def match_batch_python(pred: np.ndarray, offsets: np.ndarray, ok: np.ndarray, target: np.ndarray,
                       threshold: float = 0.25, found: tuple | None = None) -> np.ndarray:
    """:func:`match_batch` without numba, equal to it bit for bit: the cost matrices vectorised
    in numpy with the kernel's arithmetic, the kernel's assignment on Python floats, and only
    for the :func:`survivors` (``found``: their result, when the caller has it already)."""
    out = np.full(len(ok), INVALID)
    idx, costs = found if found is not None else survivors(pred, offsets, ok, target, threshold)
    for k, cost in zip(idx.tolist(), costs.tolist()):
        out[k] = _assigned_mean(cost, threshold)
    return out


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


_python_spent = 0.0      # model seconds of assignments solved by match_batch_python in this process


def match_batch_auto(pred: np.ndarray, offsets: np.ndarray, ok: np.ndarray, target: np.ndarray,
                     threshold: float = 0.25) -> np.ndarray:
    """:func:`match_batch` or :func:`match_batch_python` (the same results), whichever the cost
    model (:func:`shapedsl.backends.cost.kernel_worth_compiling`) says is cheaper: the kernel
    once it is loaded, the Python floats until their cost would pay for compiling it."""
    global _python_spent
    if _KERNEL is None:
        found = survivors(pred, offsets, ok, target, threshold)
        more = len(found[0]) * cost_model.hungarian_seconds(len(target))
        if not cost_model.kernel_worth_compiling(_python_spent, more) or not _kernel_available():
            _python_spent += more
            return match_batch_python(pred, offsets, ok, target, threshold, found)
    return match_batch(pred, offsets, ok, target, threshold)


def _kernel_available() -> bool:
    try:
        kernel()
    except ImportError:        # no numba (the `fast` extra): Python floats it is
        return False
    return True


def match_batch(pred: np.ndarray, offsets: np.ndarray, ok: np.ndarray, target: np.ndarray,
                threshold: float = 0.25) -> np.ndarray:
    """Errors of many executions against one target: ``pred[offsets[k]:offsets[k+1]]`` is
    execution k's parts; ``ok[k]`` is False for a failed execution (error inf)."""
    _, batch = kernel()
    return batch(np.ascontiguousarray(pred, dtype=np.float64).reshape(-1, 6),
                 np.ascontiguousarray(offsets, dtype=np.int64),
                 np.ascontiguousarray(ok, dtype=np.bool_),
                 np.ascontiguousarray(target, dtype=np.float64).reshape(-1, 6), float(threshold))
