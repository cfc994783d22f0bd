"""Run-time helpers for generated numba code: CPython's semantics where numba's differ.

numba follows Python for ``//``, ``%``, ``round`` and division by zero, but returns NaN or inf
where CPython raises (``math.sqrt(-1)``, ``math.exp(1000)``, ``2.0 ** 5000``) and wraps int64
on overflow.  Each helper here raises instead, exactly where the reference interpreter does;
the differential tests hold the two to the same outcome on every parameter set.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, types
from numba.typed import List

PART_T = types.UniTuple(types.float64, 6)
INT_MAX = 9223372036854775807
INT_MIN = -9223372036854775808


@njit(cache=True)
def py_sqrt(x):
    if x < 0.0:
        raise ValueError("math domain error")
    return math.sqrt(x)


@njit(cache=True)
def py_log(x):
    if x <= 0.0:
        raise ValueError("math domain error")
    return math.log(x)


@njit(cache=True)
def py_log10(x):
    if x <= 0.0:
        raise ValueError("math domain error")
    return math.log10(x)


@njit(cache=True)
def py_log2(x):
    if x <= 0.0:
        raise ValueError("math domain error")
    return math.log2(x)


@njit(cache=True)
def py_asin(x):
    if x < -1.0 or x > 1.0:
        raise ValueError("math domain error")
    return math.asin(x)


@njit(cache=True)
def py_acos(x):
    if x < -1.0 or x > 1.0:
        raise ValueError("math domain error")
    return math.acos(x)


@njit(cache=True)
def py_exp(x):
    r = math.exp(x)
    if math.isinf(r) and not math.isinf(x):
        raise OverflowError("math range error")
    return r


@njit(cache=True)
def _finite_trig(x):
    if math.isinf(x):
        raise ValueError("math domain error")


@njit(cache=True)
def py_sin(x):
    _finite_trig(x)
    return math.sin(x)


@njit(cache=True)
def py_cos(x):
    _finite_trig(x)
    return math.cos(x)


@njit(cache=True)
def py_tan(x):
    _finite_trig(x)
    return math.tan(x)


@njit(cache=True)
def py_fpow(a, b):
    """float ** float (and math.pow), as CPython's float_pow."""
    a = float(a)
    b = float(b)
    if a == 0.0 and b < 0.0:
        raise ZeroDivisionError("0.0 cannot be raised to a negative power")
    if a < 0.0 and b != math.floor(b) and not math.isinf(b):
        raise ValueError("complex result of ** (the language has no complex numbers)")
    r = a ** b
    if math.isinf(r) and not math.isinf(a) and not math.isinf(b):
        raise OverflowError("(34, 'Numerical result out of range')")
    return r


@njit(cache=True)
def py_mpow(a, b):
    """math.pow: like float ** but a negative base to a fractional power is a domain error."""
    a = float(a)
    b = float(b)
    if a == 0.0 and b < 0.0:
        raise ValueError("math domain error")
    if a < 0.0 and b != math.floor(b) and not math.isinf(b):
        raise ValueError("math domain error")
    r = a ** b
    if math.isinf(r) and not math.isinf(a) and not math.isinf(b):
        raise OverflowError("math range error")
    return r


@njit(cache=True)
def py_int(x):
    """int(float): truncation; non-finite raises like CPython."""
    if math.isnan(x):
        raise ValueError("cannot convert float NaN to integer")
    if math.isinf(x) or x >= 9.223372036854775807e18 or x < -9.223372036854775808e18:
        raise OverflowError("integer does not fit in 64 bits")
    return np.int64(math.trunc(x))


@njit(cache=True)
def py_floor(x):
    return py_int(math.floor(x))


@njit(cache=True)
def py_ceil(x):
    return py_int(math.ceil(x))


@njit(cache=True)
def py_round(x):
    """round(float) -> int, half to even, like CPython."""
    if math.isnan(x) or math.isinf(x):
        raise ValueError("cannot round a non-finite float")
    f = math.floor(x)
    d = x - f
    if d > 0.5:
        f += 1.0
    elif d == 0.5:
        if f % 2.0 != 0.0:
            f += 1.0
    return py_int(f)


@njit(cache=True)
def iadd(a, b):
    r = a + b
    if (a >= 0) == (b >= 0) and (r >= 0) != (a >= 0):
        raise OverflowError("integer result does not fit in 64 bits")
    return r


@njit(cache=True)
def isub(a, b):
    r = a - b
    if (a >= 0) != (b >= 0) and (r >= 0) != (a >= 0):
        raise OverflowError("integer result does not fit in 64 bits")
    return r


@njit(cache=True)
def imul(a, b):
    if a == 0 or b == 0:
        return a * b
    r = a * b
    if r // b != a or (a == -1 and b == INT_MIN) or (b == -1 and a == INT_MIN):
        raise OverflowError("integer result does not fit in 64 bits")
    return r


@njit(cache=True)
def ipow(a, b):
    """int ** non-negative int, checked."""
    if b < 0:
        raise ValueError("negative exponent")
    r = np.int64(1)
    for _ in range(b):
        r = imul(r, a)
        if r == 0 or r == 1:
            if a == 0 or a == 1:
                return r
    return r


@njit(cache=True)
def ifloordiv(a, b):
    if b == 0:
        raise ZeroDivisionError("integer division or modulo by zero")
    if a == INT_MIN and b == -1:
        raise OverflowError("integer result does not fit in 64 bits")
    return a // b


@njit(cache=True)
def imod(a, b):
    if b == 0:
        raise ZeroDivisionError("integer division or modulo by zero")
    return a % b


@njit(cache=True)
def truediv(a, b):
    if b == 0:
        raise ZeroDivisionError("division by zero")
    return a / b


@njit(cache=True)
def ineg(a):
    if a == INT_MIN:
        raise OverflowError("integer result does not fit in 64 bits")
    return -a


@njit(cache=True)
def check_range_step(step):
    if step == 0:
        raise ValueError("range() arg 3 must not be zero")


# ----------------------------------------------------------------- budget and parts
# st = [steps, parts, step_limit, part_limit, redo]: the interpreter's accounting, kept exactly;
# redo != 0 marks an execution whose outcome only the reference interpreter can decide.
@njit(cache=True)
def redo(st):
    st[4] = 1
    raise RuntimeError("undecided: rerun on the reference interpreter")

@njit(cache=True)
def check_steps(st):
    if st[0] > st[2]:
        raise RuntimeError("step limit")


@njit(cache=True)
def chg(value, st, n):
    """Charge n steps and pass the value through (for charges inside expressions)."""
    st[0] += n
    return value


@njit(cache=True)
def mkpart(w, h, d, x, y, z, st):
    st[1] += 1
    if st[1] > st[3]:
        raise RuntimeError("part limit")
    return (w, h, d, x, y, z)


@njit(cache=True)
def pow_int(a, b, st):
    """int ** int: an int for b >= 0, a float for b < 0 (both as float64: type 'n')."""
    if b >= 0:
        return float(ipow(a, b))
    if a == 0:
        raise ZeroDivisionError("0.0 cannot be raised to a negative power")
    return float(a) ** float(b)


@njit(cache=True)
def ffloordiv(a, b):
    if b == 0.0:
        raise ZeroDivisionError("float floor division by zero")
    return a // b


@njit(cache=True)
def fmod_py(a, b):
    if b == 0.0:
        raise ZeroDivisionError("float modulo")
    return a % b


@njit(cache=True)
def pmax2(a, b):
    # CPython's max keeps the first of equal items and replaces only on a strict increase
    return b if b > a else a


@njit(cache=True)
def pmin2(a, b):
    return b if b < a else a


@njit(cache=True)
def iabs(a):
    if a == INT_MIN:
        raise OverflowError("integer result does not fit in 64 bits")
    return -a if a < 0 else a


@njit(cache=True)
def plist_get(lst, i):
    n = len(lst)
    if i < -n or i >= n:
        raise IndexError("list index out of range")
    return lst[i if i >= 0 else i + n]


@njit(cache=True)
def plist_append(lst, p):
    lst.append(p)
    return None


@njit(cache=True)
def plist_extend(lst, other):
    n = len(other)
    for k in range(n):
        lst.append(other[k])


@njit(cache=True)
def plist_extend_charged(lst, other, st):
    st[0] += len(other)
    plist_extend(lst, other)
    return None


@njit(cache=True)
def plist_concat(a, b):
    out = a.copy()
    plist_extend(out, b)
    return out


@njit(cache=True)
def raise_index():
    raise IndexError("tuple index out of range")


@njit(cache=True)
def tup_get(t, i):
    n = len(t)
    if i < -n or i >= n:
        raise IndexError("tuple index out of range")
    return t[i if i >= 0 else i + n]


@njit(cache=True)
def seq_sum(lst):
    total = 0
    for v in lst:
        total = total + v
    return total


@njit(cache=True)
def seq_max(lst):
    if len(lst) == 0:
        raise ValueError("max() arg is an empty sequence")
    best = lst[0]
    for v in lst:
        if v > best:
            best = v
    return best


@njit(cache=True)
def seq_min(lst):
    if len(lst) == 0:
        raise ValueError("min() arg is an empty sequence")
    best = lst[0]
    for v in lst:
        if v < best:
            best = v
    return best


@njit(cache=True)
def seq_reversed(lst):
    out = List()
    for k in range(len(lst) - 1, -1, -1):
        out.append(lst[k])
    return out


# ----------------------------------------------------------------- batch plumbing (shared)
@njit(cache=True)
def batch_buffers(e, step_limit, part_limit):
    offsets = np.zeros(e + 1, dtype=np.int64)
    status = np.zeros(e, dtype=np.int8)
    buf = np.empty((max(16, e * 8), 6))
    out = np.empty((part_limit, 6))
    st = np.zeros(5, dtype=np.int64)
    st[2] = step_limit
    st[3] = part_limit
    return offsets, status, buf, out, st


@njit(cache=True)
def batch_store(idx, m, out, buf, pos, offsets, status):
    """Validate execution idx's m parts (m = -1: it failed; -2: only the reference interpreter
    can decide it) and append them to buf; status 1 ok, 0 failed, 2 redo."""
    if m == -2:
        status[idx] = 2
        offsets[idx + 1] = pos
        return buf, pos
    good = m >= 0
    if good:
        for j in range(m):
            for c in range(6):
                if not math.isfinite(out[j, c]):
                    good = False
            if out[j, 0] <= 0.0 or out[j, 1] <= 0.0 or out[j, 2] <= 0.0:
                good = False
    if good:
        if pos + m > buf.shape[0]:
            cap = buf.shape[0]
            while pos + m > cap:
                cap *= 2
            nb = np.empty((cap, 6))
            nb[:pos] = buf[:pos]
            buf = nb
        buf[pos:pos + m] = out[:m]
        pos += m
    status[idx] = 1 if good else 0
    offsets[idx + 1] = pos
    return buf, pos
