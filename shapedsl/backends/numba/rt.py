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

from shapedsl.steps import ITEM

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
    if a < 0.0 and not math.isinf(b) and b != np.floor(b):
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
    if a < 0.0 and not math.isinf(b) and b != np.floor(b):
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
    return np.int64(np.trunc(x))


@njit(cache=True)
def py_floor(x):
    return py_int(np.floor(x))   # numba's math.floor returns an int64 (wrapping)


@njit(cache=True)
def py_ceil(x):
    return py_int(np.ceil(x))


@njit(cache=True)
def py_round(x):
    """round(float) -> int, half to even, like CPython."""
    if math.isnan(x) or math.isinf(x):
        raise ValueError("cannot round a non-finite float")
    f = np.floor(x)
    d = x - f
    if d > 0.5:
        f += 1.0
    elif d == 0.5:
        if f % 2.0 != 0.0:
            f += 1.0
    return py_int(f)


# The overflow checks test the operands before the operation: LLVM treats signed overflow as
# undefined, so a test of the wrapped result (``(a * b) // b != a``) may be folded away.
@njit(cache=True)
def py_round_digits(x, scale, st):
    """round(float, n) with scale = 10.0 ** n: CPython rounds the exact decimal value of x.
    Where y = x * scale is clearly off a tie (by more than its rounding error), the rounded
    integer k is certain and k / scale is CPython's correctly rounded result."""
    if not math.isfinite(x):
        return x
    y = x * scale
    if not abs(y) < 4503599627370496.0:
        redo(st)
    k = np.floor(y)
    frac = y - k                        # exact for |y| < 2**52
    if abs(frac - 0.5) <= 4.0 * np.spacing(abs(y)) + 1e-300:
        redo(st)
    if frac > 0.5:
        k += 1.0
    r = k / scale
    return math.copysign(0.0, x) if r == 0.0 else r


@njit(cache=True)
def _dl_mul(x, y):
    # Dekker's exact product via Veltkamp splitting, as CPython's mathmodule.c
    t = x * 134217729.0
    xh = t - (t - x)
    xl = x - xh
    t = y * 134217729.0
    yh = t - (t - y)
    yl = y - yh
    p = xh * yh
    q = xh * yl + xl * yh
    z = p + q
    return z, p - z + q + xl * yl


@njit(cache=True)
def py_hypot(a, b, st):
    """math.hypot(a, b) as CPython's vector_norm computes it (not libm's hypot); below the
    normal range only the interpreter is exact."""
    a = abs(a)
    b = abs(b)
    mx = a if a > b else b
    if math.isinf(a) or math.isinf(b):
        return math.inf
    if math.isnan(a) or math.isnan(b):
        return math.nan
    if mx == 0.0:
        return mx
    m, e = math.frexp(mx)
    if e < -1021:
        redo(st)
    scale = math.ldexp(1.0, -e)
    csum = 1.0
    frac1 = 0.0
    frac2 = 0.0
    for x in (a, b):
        x = x * scale
        hi, lo = _dl_mul(x, x)
        s = csum + hi
        frac2 += (csum - s) + hi
        csum = s
        frac1 += lo
    h = math.sqrt(csum - 1.0 + (frac1 + frac2))
    hi, lo = _dl_mul(-h, h)
    s = csum + hi
    frac2 += (csum - s) + hi
    csum = s
    frac1 += lo
    x = csum - 1.0 + (frac1 + frac2)
    h += x / (2.0 * h)
    return h / scale


@njit(cache=True)
def drop(fields):
    return np.int64(0)


@njit(cache=True)
def first(a, b):
    """Both arguments evaluated (left to right), the first kept."""
    return a


@njit(cache=True)
def second(a, b):
    return b


@njit(cache=True)
def iadd(a, b):
    if (b > 0 and a > INT_MAX - b) or (b < 0 and a < INT_MIN - b):
        raise OverflowError("integer result does not fit in 64 bits")
    return a + b


@njit(cache=True)
def isub(a, b):
    if (b < 0 and a > INT_MAX + b) or (b > 0 and a < INT_MIN + b):
        raise OverflowError("integer result does not fit in 64 bits")
    return a - b


@njit(cache=True)
def imul(a, b):
    if a == 0 or b == 0:
        return a * b
    if a == INT_MIN or b == INT_MIN:
        if a != 1 and b != 1:
            raise OverflowError("integer result does not fit in 64 bits")
        return a * b
    aa = -a if a < 0 else a
    bb = -b if b < 0 else b
    if aa > INT_MAX // bb:
        # |a * b| >= 2**63: only -2**63 itself fits
        if (a < 0) == (b < 0) or (bb & (bb - 1)) != 0 or aa != INT_MAX // bb + 1:
            raise OverflowError("integer result does not fit in 64 bits")
    return a * b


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
def bound_read(flag, value):
    """A local that some path leaves unbound: CPython's UnboundLocalError when it is."""
    if not flag:
        raise UnboundLocalError("local variable referenced before assignment")
    return value


@njit(cache=True)
def check_range_step(step):
    if step == 0:
        raise ValueError("range() arg 3 must not be zero")
    return step


@njit(cache=True)
def raise_type_index(seq):
    """``seq[<float>]``: CPython's TypeError (typed as an item of seq for numba)."""
    if len(seq) >= 0:
        raise TypeError("indices must be integers, not float")
    return seq[0]


# ----------------------------------------------------------------- budget and parts
# st = [steps, parts, step_limit, part_limit, redo, cells, list_limit, cell_limit]: the
# interpreter's accounting, kept exactly (cells: only those of concatenations, see ``grow``);
# redo != 0 marks an execution whose outcome only the reference interpreter can decide.
@njit(cache=True)
def redo(st):
    st[4] = 1
    raise RuntimeError("undecided: rerun on the reference interpreter")

@njit(cache=True)
def nx(x, st):
    """A value of type "n" (CPython's type depends on the data) computed as a float: exact while
    it is not -0.0 (no int is) and |x| < 2**53; otherwise only the interpreter can decide."""
    if not abs(x) < 9007199254740992.0 or (x == 0.0 and math.copysign(1.0, x) < 0.0):
        redo(st)
    return x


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
def grow(n, st):
    """A list about to hold n elements: the interpreter's list_length limit, and the cells that
    concatenations allocate (past half the memory_cells limit only the interpreter can tell)."""
    if n > st[6]:
        raise RuntimeError("list_length")
    st[5] += n + 1
    if st[5] * 2 > st[7]:
        redo(st)


@njit(cache=True)
def plist_append(lst, p, st):
    if len(lst) >= st[6]:
        raise RuntimeError("list_length")
    lst.append(p)
    return None


@njit(cache=True)
def plist_extend(lst, other, st):
    n = len(other)
    grow(len(lst) + n, st)
    for k in range(n):
        lst.append(other[k])


@njit(cache=True)
def plist_extend_charged(lst, other, st):
    st[0] += ITEM * len(other)
    plist_extend(lst, other, st)
    return None


@njit(cache=True)
def plist_concat(a, b, st):
    grow(len(a) + len(b), st)
    out = a.copy()
    for k in range(len(b)):
        out.append(b[k])
    return out


@njit(cache=True)
def plist_slice(lst, lo, has_lo, hi, has_hi, st):
    n = len(lst)
    a = 0
    b = n
    if has_lo:
        a = min(max(lo + n if lo < 0 else lo, 0), n)
    if has_hi:
        b = min(max(hi + n if hi < 0 else hi, 0), n)
    if b < a:
        b = a
    grow(b - a, st)
    st[0] += ITEM * (b - a)
    return lst[a:b]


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
def seq_sum_int(lst):
    total = np.int64(0)
    for v in lst:
        total = iadd(total, np.int64(v))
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
