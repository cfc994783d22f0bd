"""Run-time helpers of jitted samplers (``sampler``): parts that carry what a Python
``Part`` carries, ``random`` calls on the run's generator, and the record of the sampler's
library calls.

In a sampler module a frame is a 7-tuple (the six fields and its serial, 0 for the sampler's
own frame) and a part a 10-tuple of floats (:data:`SPART_T`): the six box fields, then
the library function it was made under (``st[ORIGIN]``, an index into the module's function
table, -1 for none), its name (an enum index, -1 for ``None``), a mask of the fields whose
Python type is ``int``, and its serial number in the run (``st[1]`` after it was counted), so
the decoder makes one ``Part`` object per serial and the sampler's result shares its parts with
the calls that returned them, as in CPython.

``st`` is the generated code's accounting array (``nbrt``: steps, parts, limits, redo, cells)
with one more slot, ``ORIGIN``.  The generator state ``rs`` is :mod:`shapedsl.backends.numba.nbrandom`'s.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, types

from shapedsl.backends.numba import nbrandom as NR
from shapedsl.backends.numba.rt import grow, isub, tup_get
from shapedsl.steps import ITEM

SPART_T = types.UniTuple(types.float64, 10)
ORIGIN = 8      # st[ORIGIN]: the library function parts are made under (-1: none)
RUN = 9         # st[RUN]: the run's number in its batch, from 1 (``rec_parts`` marks parts with it)
FRAMES = 10     # st[FRAMES]: frames made in the run (a frame's 7th field is its serial; 0: the sampler's own)
WIDTH = 10


@njit(cache=True)
def mkpart_s(w, h, d, x, y, z, name, mask, st):
    st[1] += 1
    if st[1] > st[3]:
        raise RuntimeError("part limit")
    return (w, h, d, x, y, z, float(st[ORIGIN]), float(name), float(mask), float(st[1]))


@njit(cache=True)
def sampler_state(step_limit, part_limit, list_limit, cell_limit):
    st = np.zeros(FRAMES + 1, dtype=np.int64)
    st[2] = step_limit
    st[3] = part_limit
    st[6] = list_limit
    st[7] = cell_limit
    return st


@njit(cache=True)
def start_run(st, rs, seed):
    """A fresh execution: the counters zeroed, no origin, the generator as after random.seed(seed)."""
    st[0] = 0
    st[1] = 0
    st[4] = 0
    st[5] = 0
    st[ORIGIN] = -1
    st[RUN] += 1
    st[FRAMES] = 0
    NR.seed_int(rs, seed)


# ----------------------------------------------------------------- random, as _rng_method runs it
@njit(cache=True)
def rnd_uniform_ii(rs, a, b):
    """``uniform(a, b)`` of two ints: CPython computes ``b - a`` exactly, then as a float."""
    d = isub(b, a)
    return float(a) + float(d) * NR.random(rs)


@njit(cache=True)
def rnd_pick(seq, rs, st):
    """``choice(seq)`` of a list: charged ``len(seq)`` steps, as the interpreter does."""
    n = len(seq)
    st[0] += ITEM * n
    return seq[NR.choice(rs, n)]


@njit(cache=True)
def rnd_tpick(t, rs, st):
    n = len(t)
    st[0] += ITEM * n
    return tup_get(t, NR.choice(rs, n))


@njit(cache=True)
def _charge_draws(seq, k, st):
    """What ``_rng_method`` does before ``choices``/``sample``: charge ``len(seq)`` steps, and
    fail on a k past the list limit."""
    st[0] += ITEM * len(seq)
    if k > st[6]:
        raise RuntimeError("list_length")


@njit(cache=True)
def _picked(seq, idx):
    """The list of ``seq``'s items at the indices ``idx`` (a list of seq's own type)."""
    out = seq[:0].copy()
    for i in idx:
        out.append(seq[i])
    return out


@njit(cache=True)
def rnd_choices(seq, k, rs, st):
    """``choices(seq, k=k)``."""
    _charge_draws(seq, k, st)
    grow(max(k, 0), st)
    return _picked(seq, NR.choices(rs, len(seq), k))


@njit(cache=True)
def rnd_choices_w(seq, weights, k, rs, st):
    """``choices(seq, weights, k=k)``: CPython's checks, then bisect over the running sums."""
    _charge_draws(seq, k, st)
    if len(weights) != len(seq):
        raise ValueError("The number of weights does not match the population")
    w = np.empty(len(weights))
    for i in range(len(weights)):
        w[i] = weights[i]
    grow(max(k, 0), st)
    return _picked(seq, NR.choices_weighted(rs, w, k))


# ----------------------------------------------------------------- the record of library calls
@njit(cache=True)
def rec_frame(tf, cf):
    for j in range(7):
        tf.append(cf[j])


@njit(cache=True)
def mkframe_s(w, h, d, x, y, z, st):
    """``CoordFrame(...)`` in a sampler module: the six fields and the frame's serial in the
    run, so the decoder gives a call the very frame object CPython would."""
    st[FRAMES] += 1
    return (w, h, d, x, y, z, float(st[FRAMES]))


@njit(cache=True)
def rec_parts(tr, res, st):
    """A call's returned parts into the record; each part's serial is marked as recorded in
    this run (``tr[4]``), so the result refers to it instead of repeating it."""
    tf, ti, seen = tr[0], tr[1], tr[4]
    ti.append(len(res))
    for p in res:
        for j in range(WIDTH):
            tf.append(p[j])
        seen[int(p[9])] = st[RUN]


@njit(cache=True)
def put_result(res, tr, st, out, ref):
    """The sampler's result: per part its serial where a call record holds it, else
    -(its row in ``out``), the row appended."""
    seen = tr[4]
    for p in res:
        if seen[int(p[9])] == st[RUN]:
            ref.append(p[9])
        else:
            ref.append(-float(len(out) // WIDTH))
            for j in range(WIDTH):
                out.append(p[j])


@njit(cache=True)
def parts_ok(res, part_limit):
    """The sampler's result as the API accepts it: at most Limits.parts parts, each finite
    with width, height and depth > 0."""
    if len(res) > part_limit:
        return False
    for p in res:
        for j in range(6):
            if not math.isfinite(p[j]):
                return False
        if p[0] <= 0.0 or p[1] <= 0.0 or p[2] <= 0.0:
            return False
    return True


@njit(cache=True)
def flist_array(lst):
    out = np.empty(len(lst))
    for i in range(len(lst)):
        out[i] = lst[i]
    return out


@njit(cache=True)
def ilist_array(lst):
    out = np.empty(len(lst), dtype=np.int64)
    for i in range(len(lst)):
        out[i] = lst[i]
    return out


@njit(cache=True)
def mkpart_sn(name, w, h, d, x, y, z, mask, st):
    """``make_part(name, ...)``: the name is evaluated before the fields."""
    return mkpart_s(w, h, d, x, y, z, name, mask, st)


@njit(cache=True)
def rnd_shuffle(lst, rs, st):
    """``shuffle(x)`` of a list, in place: charged ``len(x)``; CPython's swaps."""
    st[0] += ITEM * len(lst)
    for i in range(len(lst) - 1, 0, -1):
        j = NR.randbelow(rs, i + 1)
        a = lst[i]
        lst[i] = lst[j]
        lst[j] = a
    return None


@njit(cache=True)
def rnd_sample(seq, k, rs, st):
    """``sample(seq, k)``."""
    _charge_draws(seq, k, st)
    idx = NR.sample(rs, len(seq), k)
    grow(k, st)
    return _picked(seq, idx)


@njit(cache=True)
def rnd_triangular(rs, low, high, mode, has_mode):
    """``triangular(low, high, mode)`` as CPython computes it (mode None: the midpoint)."""
    u = NR.random(rs)
    if has_mode:
        if high - low == 0.0:
            return low
        c = (mode - low) / (high - low)
    else:
        c = 0.5
    if u > c:
        u = 1.0 - u
        c = 1.0 - c
        low, high = high, low
    return low + (high - low) * math.sqrt(u * c)
