"""The assignment of the corner-distance matching, written once below both of its users: the
numba kernel (:mod:`shapedsl.validate.kernel`) compiles this very function and the Python path
(:mod:`shapedsl.validate.metric`) runs it on lists, so the two agree bit for bit."""
from __future__ import annotations

import math


def hungarian(cost) -> list[int]:
    """Row -> column of a minimum-cost assignment of a square matrix (shortest augmenting
    paths, Kuhn-Munkres with potentials, O(n^3)).  Plain Python on lists, which numba compiles
    too: the kernel (``shapedsl.validate.kernel``) runs this very function, and
    ``shapedsl.validate.metric`` the same on Python floats, so both paths make
    the same operations in the same order and agree bit for bit."""
    n = len(cost)
    inf = math.inf
    u = [0.0] * (n + 1)
    v = [0.0] * (n + 1)
    p = [0] * (n + 1)
    way = [0] * (n + 1)
    for i in range(1, n + 1):
        p[0] = i
        j0 = 0
        minv = [inf] * (n + 1)
        used = [False] * (n + 1)
        while True:
            used[j0] = True
            i0 = p[j0]
            row, ui = cost[i0 - 1], u[i0]
            delta = inf
            j1 = 0
            for j in range(1, n + 1):
                if not used[j]:
                    cur = row[j - 1] - ui - v[j]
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
    assign = [0] * n
    for j in range(1, n + 1):
        assign[p[j] - 1] = j - 1
    return assign
