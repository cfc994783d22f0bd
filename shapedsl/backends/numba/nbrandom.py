"""CPython's ``random`` in numba-jitted code, bit for bit.

A generator state is a tuple ``(mt, pos, gauss)`` of NumPy arrays (the 624 Mersenne Twister
words, the next word's index, and ``gauss``'s cached second value), made by :func:`new_state`
and seeded like ``random.seed(n)`` for an int ``n``: ``init_by_array`` over the 32-bit words of
``abs(n)``, least significant first (:func:`seed_words` in Python, :func:`seed_int` jitted for
int64 seeds).  Every draw follows CPython 3.11's ``Lib/random.py`` and ``_randommodule.c``:
``random()`` from two 32-bit outputs (a >> 5, b >> 6), ``getrandbits`` (words least
significant first), ``_randbelow`` by rejection on ``getrandbits(n.bit_length())``,
``randrange``/``randint``, ``choice``, ``choices`` (unweighted: ``floor(random() * n)``;
weighted: ``bisect_right`` over the cumulative weights with ``hi = n - 1``), ``uniform``,
``shuffle``, ``sample`` (both of CPython's branches, pool and set), ``gauss`` (with its cached
pair) and ``normalvariate``.  Sequence functions return indices into the caller's sequence.

Weights are float64 here: integer weights accumulate exactly as in CPython while their sums
stay below 2**53.  ``tests/test_nbrandom.py`` holds every function equal to CPython over many
seeds (exact float equality).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

N, M = 624, 397
_MATRIX_A, _UPPER, _LOWER = np.uint32(0x9908B0DF), np.uint32(0x80000000), np.uint32(0x7FFFFFFF)
NV_MAGICCONST = 4 * math.exp(-0.5) / math.sqrt(2.0)
TWOPI = 2.0 * math.pi


def new_state():
    """An unseeded state (seed it before drawing)."""
    return (np.zeros(N, dtype=np.uint32), np.full(1, N, dtype=np.int64), np.zeros(2, dtype=np.float64))


def seed_words(n: int) -> np.ndarray:
    """The init_by_array key of ``random.seed(n)`` for an int: abs(n)'s 32-bit words."""
    n = abs(int(n))
    words = [0] if n == 0 else []
    while n:
        words.append(n & 0xFFFFFFFF)
        n >>= 32
    return np.array(words, dtype=np.uint32)


def seeded(n: int):
    """A state seeded as ``random.Random(n)``."""
    state = new_state()
    init_by_array(state, seed_words(n))
    return state


@njit(cache=True)
def _init_genrand(mt, s):
    mt[0] = np.uint32(s)
    for i in range(1, N):
        prev = np.uint64(mt[i - 1])
        mt[i] = np.uint32((np.uint64(1812433253) * (prev ^ (prev >> np.uint64(30))) + np.uint64(i))
                          & np.uint64(0xFFFFFFFF))


@njit(cache=True)
def init_by_array(state, key):
    mt, pos, gauss = state
    _init_genrand(mt, 19650218)
    mask = np.uint64(0xFFFFFFFF)
    i, j = 1, 0
    n_key = len(key)
    for _ in range(max(N, n_key)):
        prev = np.uint64(mt[i - 1])
        mt[i] = np.uint32(((np.uint64(mt[i]) ^ (((prev ^ (prev >> np.uint64(30))) * np.uint64(1664525)) & mask))
                           + np.uint64(key[j]) + np.uint64(j)) & mask)
        i += 1
        j += 1
        if i >= N:
            mt[0] = mt[N - 1]
            i = 1
        if j >= n_key:
            j = 0
    for _ in range(N - 1):
        prev = np.uint64(mt[i - 1])
        mt[i] = np.uint32(((np.uint64(mt[i]) ^ (((prev ^ (prev >> np.uint64(30))) * np.uint64(1566083941)) & mask))
                           - np.uint64(i)) & mask)
        i += 1
        if i >= N:
            mt[0] = mt[N - 1]
            i = 1
    mt[0] = np.uint32(0x80000000)
    pos[0] = N
    gauss[0] = 0.0


@njit(cache=True)
def seed_int(state, n):
    """``random.seed(n)`` for an int64 ``n``."""
    u = np.uint64(n) if n >= 0 else np.uint64(0) - np.uint64(n)
    if u >> np.uint64(32):
        key = np.empty(2, dtype=np.uint32)
        key[0] = np.uint32(u & np.uint64(0xFFFFFFFF))
        key[1] = np.uint32(u >> np.uint64(32))
    else:
        key = np.empty(1, dtype=np.uint32)
        key[0] = np.uint32(u)
    init_by_array(state, key)


@njit(cache=True)
def _twist(mt):
    for kk in range(N - M):
        y = (mt[kk] & _UPPER) | (mt[kk + 1] & _LOWER)
        mt[kk] = mt[kk + M] ^ (y >> np.uint32(1)) ^ (_MATRIX_A if y & np.uint32(1) else np.uint32(0))
    for kk in range(N - M, N - 1):
        y = (mt[kk] & _UPPER) | (mt[kk + 1] & _LOWER)
        mt[kk] = mt[kk + (M - N)] ^ (y >> np.uint32(1)) ^ (_MATRIX_A if y & np.uint32(1) else np.uint32(0))
    y = (mt[N - 1] & _UPPER) | (mt[0] & _LOWER)
    mt[N - 1] = mt[M - 1] ^ (y >> np.uint32(1)) ^ (_MATRIX_A if y & np.uint32(1) else np.uint32(0))


@njit(cache=True)
def genrand_uint32(state):
    mt, pos, _ = state
    if pos[0] >= N:
        _twist(mt)
        pos[0] = 0
    y = mt[pos[0]]
    pos[0] += 1
    y ^= y >> np.uint32(11)
    y ^= (y << np.uint32(7)) & np.uint32(0x9D2C5680)
    y ^= (y << np.uint32(15)) & np.uint32(0xEFC60000)
    y ^= y >> np.uint32(18)
    return y


@njit(cache=True)
def random(state):
    a = genrand_uint32(state) >> np.uint32(5)
    b = genrand_uint32(state) >> np.uint32(6)
    return (float(a) * 67108864.0 + float(b)) * (1.0 / 9007199254740992.0)


@njit(cache=True)
def getrandbits(state, k):
    """``getrandbits(k)`` for 0 <= k <= 63 (an int64)."""
    if k < 0:
        raise ValueError("number of bits must be non-negative")
    if k == 0:
        return 0
    if k <= 32:
        return np.int64(genrand_uint32(state) >> np.uint32(32 - k))
    lo = np.uint64(genrand_uint32(state))
    hi = np.uint64(genrand_uint32(state)) >> np.uint64(64 - k)
    return np.int64(lo | (hi << np.uint64(32)))


@njit(cache=True)
def _bit_length(n):
    k = 0
    while n:
        n >>= 1
        k += 1
    return k


@njit(cache=True)
def randbelow(state, n):
    """``_randbelow(n)`` for 0 < n < 2**63."""
    k = _bit_length(n)
    r = getrandbits(state, k)
    while r >= n:
        r = getrandbits(state, k)
    return r


@njit(cache=True)
def randrange(state, start, stop, step):
    """``randrange(start, stop, step)`` for ints (``randrange(n)``: :func:`randrange1`)."""
    width = stop - start
    if step == 1:
        if width > 0:
            return start + randbelow(state, width)
        raise ValueError("empty range for randrange()")
    if step > 0:
        n = (width + step - 1) // step
    elif step < 0:
        n = (width + step + 1) // step
    else:
        raise ValueError("zero step for randrange()")
    if n <= 0:
        raise ValueError("empty range for randrange()")
    return start + step * randbelow(state, n)


@njit(cache=True)
def randrange1(state, stop):
    if stop > 0:
        return randbelow(state, stop)
    raise ValueError("empty range for randrange()")


@njit(cache=True)
def randint(state, a, b):
    return randrange(state, a, b + 1, 1)


@njit(cache=True)
def choice(state, n):
    """The index ``choice`` picks from a sequence of length ``n``."""
    if n == 0:
        raise IndexError("Cannot choose from an empty sequence")
    return randbelow(state, n)


@njit(cache=True)
def uniform(state, a, b):
    return a + (b - a) * random(state)


@njit(cache=True)
def choices(state, n, k):
    """The indices ``choices(population, k=k)`` picks (no weights) from ``n`` items."""
    out = np.empty(max(k, 0), dtype=np.int64)
    fn = n + 0.0
    for i in range(len(out)):
        out[i] = np.int64(math.floor(random(state) * fn))
    return out


@njit(cache=True)
def _bisect_right(a, x, lo, hi):
    while lo < hi:
        mid = (lo + hi) // 2
        if x < a[mid]:
            hi = mid
        else:
            lo = mid + 1
    return lo


@njit(cache=True)
def choices_cum(state, cum_weights, k):
    """The indices ``choices(population, cum_weights=cum_weights, k=k)`` picks."""
    n = len(cum_weights)
    if n == 0:
        raise IndexError("list index out of range")
    total = cum_weights[n - 1] + 0.0
    if total <= 0.0:
        raise ValueError("Total of weights must be greater than zero")
    if not math.isfinite(total):
        raise ValueError("Total of weights must be finite")
    out = np.empty(max(k, 0), dtype=np.int64)
    for i in range(len(out)):
        out[i] = _bisect_right(cum_weights, random(state) * total, 0, n - 1)
    return out


@njit(cache=True)
def choices_weighted(state, weights, k):
    """The indices ``choices(population, weights=weights, k=k)`` picks."""
    cum = np.empty(len(weights), dtype=np.float64)
    acc = 0.0
    for i in range(len(weights)):
        acc = weights[i] if i == 0 else acc + weights[i]
        cum[i] = acc
    return choices_cum(state, cum, k)


@njit(cache=True)
def shuffle(state, x):
    """``shuffle(x)`` in place on a 1-d array."""
    for i in range(len(x) - 1, 0, -1):
        j = randbelow(state, i + 1)
        x[i], x[j] = x[j], x[i]


@njit(cache=True)
def sample(state, n, k):
    """The indices ``sample(population, k)`` picks from ``n`` items, in selection order."""
    if not 0 <= k <= n:
        raise ValueError("Sample larger than population or is negative")
    result = np.empty(k, dtype=np.int64)
    setsize = 21
    if k > 5:
        setsize += 4 ** int(math.ceil(math.log(k * 3) / math.log(4)))
    if n <= setsize:
        pool = np.arange(n)
        for i in range(k):
            j = randbelow(state, n - i)
            result[i] = pool[j]
            pool[j] = pool[n - i - 1]
    else:
        selected = {np.int64(-1)}
        for i in range(k):
            j = randbelow(state, n)
            while j in selected:
                j = randbelow(state, n)
            selected.add(j)
            result[i] = j
    return result


@njit(cache=True)
def gauss(state, mu, sigma):
    cache = state[2]
    if cache[0] != 0.0:
        z = cache[1]
        cache[0] = 0.0
    else:
        x2pi = random(state) * TWOPI
        g2rad = math.sqrt(-2.0 * math.log(1.0 - random(state)))
        z = math.cos(x2pi) * g2rad
        cache[0] = 1.0
        cache[1] = math.sin(x2pi) * g2rad
    return mu + z * sigma


@njit(cache=True)
def normalvariate(state, mu, sigma):
    while True:
        u1 = random(state)
        u2 = 1.0 - random(state)
        z = NV_MAGICCONST * (u1 - 0.5) / u2
        zz = z * z / 4.0
        if zz <= -math.log(u2):
            break
    return mu + z * sigma
