"""The one table of operator semantics.

The reference interpreter calls :func:`apply` (CPython's own operator plus shapedsl's limits)
and constant folding in the lowering calls the same :func:`apply`.  An operator's meaning lives
in one row here; each backend owns how it emits the operator (``shapedsl.backends.numba.ops``
for the numba generator), and its differential tests hold it to this table.
"""
from __future__ import annotations

import operator
from dataclasses import dataclass
from enum import Enum
from typing import Any, Callable

from shapedsl.limits import Limits


class Op(Enum):
    ADD = "+"
    SUB = "-"
    MUL = "*"
    DIV = "/"
    FLOORDIV = "//"
    MOD = "%"
    POW = "**"
    NEG = "neg"
    POS = "pos"
    NOT = "not"
    EQ = "=="
    NE = "!="
    LT = "<"
    LE = "<="
    GT = ">"
    GE = ">="
    IN = "in"
    NOT_IN = "not in"
    IS = "is"
    IS_NOT = "is not"


@dataclass(frozen=True)
class OpSpec:
    op: Op
    arity: int
    py: Callable[..., Any]          # CPython's semantics
    inplace: Callable[..., Any] | None = None   # `a op= b` (lists extend in place, as in CPython)


def _not_in(a, b):
    return a not in b


def _in(a, b):
    return a in b


OPS: dict[Op, OpSpec] = {spec.op: spec for spec in (
    # op, arity, CPython's semantics, in-place form
    OpSpec(Op.ADD, 2, operator.add, operator.iadd),
    OpSpec(Op.SUB, 2, operator.sub, operator.isub),
    OpSpec(Op.MUL, 2, operator.mul, operator.imul),
    OpSpec(Op.DIV, 2, operator.truediv, operator.itruediv),
    OpSpec(Op.FLOORDIV, 2, operator.floordiv, operator.ifloordiv),
    OpSpec(Op.MOD, 2, operator.mod, operator.imod),
    OpSpec(Op.POW, 2, operator.pow, operator.ipow),
    OpSpec(Op.NEG, 1, operator.neg),
    OpSpec(Op.POS, 1, operator.pos),
    OpSpec(Op.NOT, 1, operator.not_),
    OpSpec(Op.EQ, 2, operator.eq),
    OpSpec(Op.NE, 2, operator.ne),
    OpSpec(Op.LT, 2, operator.lt),
    OpSpec(Op.LE, 2, operator.le),
    OpSpec(Op.GT, 2, operator.gt),
    OpSpec(Op.GE, 2, operator.ge),
    OpSpec(Op.IN, 2, _in),
    OpSpec(Op.NOT_IN, 2, _not_in),
    OpSpec(Op.IS, 2, operator.is_),
    OpSpec(Op.IS_NOT, 2, operator.is_not),
)}

BINARY_SYMBOLS = {"+": Op.ADD, "-": Op.SUB, "*": Op.MUL, "/": Op.DIV, "//": Op.FLOORDIV,
                  "%": Op.MOD, "**": Op.POW}
UNARY_SYMBOLS = {"-": Op.NEG, "+": Op.POS}
COMPARE_SYMBOLS = {"==": Op.EQ, "!=": Op.NE, "<": Op.LT, "<=": Op.LE, ">": Op.GT, ">=": Op.GE,
                   "in": Op.IN, "not in": Op.NOT_IN, "is": Op.IS, "is not": Op.IS_NOT}


class LimitExceeded(Exception):
    """Raised by :func:`apply` and the built-ins; the interpreter adds the span."""

    def __init__(self, resource: str, message: str):
        super().__init__(message)
        self.resource = resource


def _is_int(v) -> bool:
    return type(v) is int


def _seq_len(v) -> int | None:
    return len(v) if isinstance(v, (str, list, tuple)) else None


def check_int(value, limits: Limits):
    """Integers stay within int64 (the fast backends' type); bigger is a limit error."""
    if type(value) is int:
        bound = 1 << (limits.int_bits - 1)
        if not -bound <= value < bound:
            raise LimitExceeded("int_bits", f"integer result does not fit in {limits.int_bits} bits")
    return value


def check_size(value, limits: Limits):
    if type(value) is str:
        if len(value) > limits.string_length:
            raise LimitExceeded("string_length", f"string longer than {limits.string_length} characters")
    elif isinstance(value, (list, tuple, dict)) and len(value) > limits.list_length:
        raise LimitExceeded("list_length", f"{type(value).__name__} longer than {limits.list_length} elements")
    return value


def _precheck(op: Op, a, b, limits: Limits) -> None:
    """Refuse work whose result would break a limit, before doing it."""
    if op is Op.POW and _is_int(a) and _is_int(b) and b > 0 and abs(a) > 1:
        if (abs(a).bit_length() - 1) * b >= limits.int_bits:
            raise LimitExceeded("int_bits", f"{a} ** {b} does not fit in {limits.int_bits} bits")
    elif op is Op.MUL:
        seq, n = (a, b) if _seq_len(a) is not None else (b, a)
        if _seq_len(seq) is not None and isinstance(n, int) and n > 0:
            total = len(seq) * n
            cap = limits.string_length if isinstance(seq, str) else limits.list_length
            if total > cap:
                raise LimitExceeded("string_length" if isinstance(seq, str) else "list_length",
                                    f"repetition would make {total} elements (limit {cap})")
    elif op is Op.MOD and type(a) is str:
        _check_printf(a, b, limits)
    elif op is Op.ADD:
        la, lb = _seq_len(a), (len(b) if isinstance(b, (str, list, tuple, range, dict)) else None)
        if la is not None and lb is not None:
            cap = limits.string_length if isinstance(a, str) else limits.list_length
            if la + lb > cap:
                raise LimitExceeded("string_length" if isinstance(a, str) else "list_length",
                                    f"concatenation would make {la + lb} elements (limit {cap})")


def printf_fields(fmt: str):
    """The (width, precision) texts of every conversion of a %-format, read as CPython's
    parser reads it: a ``(key)`` with nested brackets, flags, width, precision, a length
    modifier, the conversion character (``%%`` is a conversion too)."""
    i, n = 0, len(fmt)
    while True:
        i = fmt.find("%", i)
        if i < 0:
            return
        i += 1
        if i < n and fmt[i] == "(":
            depth, i = 1, i + 1
            while i < n and depth:
                depth += {"(": 1, ")": -1}.get(fmt[i], 0)
                i += 1
        while i < n and fmt[i] in "-+ #0":
            i += 1
        fields = []
        for lead in ("", "."):
            if lead:
                if i >= n or fmt[i] != ".":
                    fields.append(None)
                    break
                i += 1
            j = i + 1 if i < n and fmt[i] == "*" else i
            while j < n and fmt[j].isdigit():
                j += 1
            fields.append(fmt[i:j] or None)
            i = j
        while i < n and fmt[i] in "hlL":
            i += 1
        i += 1                                  # the conversion character
        yield fields[0], fields[1]


def _check_printf(fmt: str, args, limits: Limits) -> None:
    """`"%9999999d" % x` (also `"%(k)9999999d" % {...}` and huge precisions) would build a
    huge string before any size check: refuse it first."""
    for fields in printf_fields(fmt):
        for width in fields:
            if width == "*":
                raise TypeError("shapedsl: computed widths (*) in %-formatting are not supported")
            if width is not None and (len(width) > 7 or int(width) > limits.string_length):
                raise LimitExceeded("string_length", f"%-format field width {width} is too large")


def bounded_round(*args, **kwargs):
    """``round`` as CPython computes it, in bounded time.  CPython rounds an int to
    ``ndigits < 0`` by computing ``10 ** -ndigits`` (hours for ``-10**18``); once that exceeds
    ``2 * |x|`` every smaller ``ndigits`` gives 0, so it stops there: the same result."""
    if len(args) + len(kwargs) == 2 and args and isinstance(args[0], int):
        nd = kwargs["ndigits"] if kwargs else args[1]
        floor = -(abs(args[0]).bit_length() + 2)
        if type(nd) in (int, bool) and nd < floor:
            return round(args[0], floor)
    return round(*args, **kwargs)


def apply(op: Op, args: tuple, limits: Limits, inplace: bool = False):
    """Apply an operator with CPython's semantics under shapedsl's limits.

    Raises the CPython exception the operator raises (ZeroDivisionError, TypeError, ...) or
    :class:`LimitExceeded`.
    """
    spec = OPS[op]
    if spec.arity == 2:
        _precheck(op, args[0], args[1], limits)
    result = (spec.inplace if inplace else spec.py)(*args)
    if type(result) is int:
        check_int(result, limits)
    elif type(result) in (str, list, tuple):
        check_size(result, limits)
    elif type(result) is complex:  # (-8) ** 0.5 is complex in CPython; the language has no complex
        raise ValueError("complex result of ** (the language has no complex numbers)")
    return result
