"""The numba backend's op table: how the generator emits each operator of ``shapedsl.ops``.

Each row is (source on int operands, source when an operand is a float); ``{0}``, ``{1}`` are the
operands.  The int forms are the checked int64 helpers of ``nbrt`` (overflow raises, as the
interpreter's ``int_bits`` limit does); the float forms are CPython-exact helpers where numba's
own operator differs (division by zero, ``**`` overflow and domain).  The semantics these must
match live in ``shapedsl.ops.OPS``; ``tests/validate/test_backends.py`` holds them to it.
"""
from __future__ import annotations

from shapedsl.ops import Op

NB_OPS: dict[Op, tuple[str, str]] = {
    Op.ADD: ("iadd({0}, {1})", "({0} + {1})"),
    Op.SUB: ("isub({0}, {1})", "({0} - {1})"),
    Op.MUL: ("imul({0}, {1})", "({0} * {1})"),
    Op.DIV: ("truediv({0}, {1})", "truediv({0}, {1})"),
    Op.FLOORDIV: ("ifloordiv({0}, {1})", "ffloordiv({0}, {1})"),
    Op.MOD: ("imod({0}, {1})", "fmod_py({0}, {1})"),
    # int ** int is an int for a non-negative exponent and a float otherwise
    Op.POW: ("pow_int({0}, {1}, st)", "py_fpow({0}, {1})"),
    Op.NEG: ("ineg({0})", "(-{0})"),
    Op.POS: ("{0}", "{0}"),
    Op.NOT: ("(not {0})", "(not {0})"),
    Op.EQ: ("({0} == {1})", "({0} == {1})"),
    Op.NE: ("({0} != {1})", "({0} != {1})"),
    Op.LT: ("({0} < {1})", "({0} < {1})"),
    Op.LE: ("({0} <= {1})", "({0} <= {1})"),
    Op.GT: ("({0} > {1})", "({0} > {1})"),
    Op.GE: ("({0} >= {1})", "({0} >= {1})"),
}

# the result type of an operator on two ints (DIV is always a float; POW is decided by the
# exponent: an int for a known non-negative one, otherwise "n")
INT_RESULT = {Op.DIV: "f", Op.POW: "n"}
