"""Run-time helpers of the generated batch entry points: the per-grid buffers, the validation of
an execution's parts (finite, sizes > 0, as the API checks them) and their CSR store, for the
typed-list path (parts copied from a scratch array) and the part sink (``sink``: parts
written in place at the end of the CSR array)."""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from shapedsl.backends.numba.rt import grow, redo
from shapedsl.steps import ITEM


@njit(cache=True)
def batch_buffers(e, step_limit, part_limit, list_limit, cell_limit):
    offsets = np.zeros(e + 1, dtype=np.int64)
    status = np.zeros(e, dtype=np.int8)
    buf = np.empty((max(16, e * 8), 6))
    out = np.empty((part_limit, 6))
    st = np.zeros(8, dtype=np.int64)
    st[2] = step_limit
    st[3] = part_limit
    st[6] = list_limit
    st[7] = cell_limit
    return offsets, status, buf, out, st


@njit(cache=True)
def rows_ok(a, start, m):
    """Whether rows a[start:start + m] are valid parts (finite, width/height/depth > 0)."""
    for j in range(start, start + m):
        for c in range(6):
            if not math.isfinite(a[j, c]):
                return False
        if a[j, 0] <= 0.0 or a[j, 1] <= 0.0 or a[j, 2] <= 0.0:
            return False
    return True


@njit(cache=True)
def batch_store(idx, m, out, buf, pos, offsets, status):
    """Validate execution idx's m parts (m = -1: it failed; -2: only the reference interpreter
    can decide it) and append them to buf; status 1 ok, 0 failed, 2 redo."""
    if m == -2:
        status[idx] = 2
        offsets[idx + 1] = pos
        return buf, pos
    good = m >= 0 and rows_ok(out, 0, m)
    if good:
        buf = room(buf, pos, m)
        buf[pos:pos + m] = out[:m]
        pos += m
    status[idx] = 1 if good else 0
    offsets[idx + 1] = pos
    return buf, pos


@njit(cache=True)
def room(buf, pos, m):
    """buf, or a copy twice as large (as often as needed), with m free rows after pos."""
    if pos + m <= buf.shape[0]:
        return buf
    cap = buf.shape[0]
    while pos + m > cap:
        cap *= 2
    nb = np.empty((cap, 6))
    nb[:pos] = buf[:pos]
    return nb


# ----------------------------------------------------------------- the part sink
@njit(cache=True)
def sink_append(buf, base, k, p, st):
    """``parts.append(p)`` of a sunk list of length k whose rows start at buf[base]."""
    if k >= st[6]:
        raise RuntimeError("list_length")
    if k >= st[3]:
        # past the head-room the grid keeps (Limits.parts rows; a longer result fails, unless
        # the list is emptied again): the interpreter decides
        redo(st)
    put_row(buf, base + k, p)
    return k + 1


@njit(cache=True)
def sink_extend(buf, base, k, other, st):
    """``parts.extend(other)``: charged and bounded as ``plist_extend_charged``."""
    st[0] += ITEM * len(other)
    return sink_concat(buf, base, k, other, st)


@njit(cache=True)
def sink_concat(buf, base, k, other, st):
    """``parts += other`` / ``parts + other`` of a sunk list: bounded as ``plist_extend`` and
    ``plist_concat`` (the list_length and cell limits), no steps charged."""
    n = len(other)
    grow(k + n, st)
    if k + n > st[3]:
        redo(st)
    for j in range(n):
        put_row(buf, base + k + j, other[j])
    return k + n


@njit(cache=True)
def put_row(a, r, p):
    """Row r of a (n, 6) array := the part p."""
    a[r, 0] = p[0]
    a[r, 1] = p[1]
    a[r, 2] = p[2]
    a[r, 3] = p[3]
    a[r, 4] = p[4]
    a[r, 5] = p[5]


@njit(cache=True)
def sink_store(idx, m, buf, pos, offsets, status):
    """As ``batch_store`` for m rows already written at buf[pos]: keep them (advance pos) when
    the execution succeeded with valid parts."""
    if m >= 0 and rows_ok(buf, pos, m):
        status[idx] = 1
        pos += m
    else:
        status[idx] = 2 if m == -2 else 0
    offsets[idx + 1] = pos
    return pos


@njit(cache=True)
def trim(buf, pos):
    """The first pos rows: a view where they fill at least half of buf (a copy of tens of MB
    cost a fifth of a grid's time), else a copy (not to keep a mostly empty buffer alive)."""
    if 2 * pos >= buf.shape[0]:
        return buf[:pos]
    return buf[:pos].copy()
