"""Operators in the compiled path: how :class:`shapedsl.backends.compiled.compiler.FunctionCompiler`
emits arithmetic, unary operators, comparisons and ``and``/``or`` as ``apply`` and the
interpreter compute them (CPython's own operator where that is provably the same), a mixin.
"""
from __future__ import annotations

from shapedsl import ir
from shapedsl.ops import Op

_ARITH = {Op.ADD: "+", Op.SUB: "-", Op.MUL: "*", Op.DIV: "/", Op.FLOORDIV: "//", Op.MOD: "%"}
_CMP = {Op.EQ: "==", Op.NE: "!=", Op.LT: "<", Op.LE: "<=", Op.GT: ">", Op.GE: ">=", Op.IN: "in",
        Op.NOT_IN: "not in", Op.IS: "is", Op.IS_NOT: "is not"}


class OperatorEmitter:
    """The operator-emitting part of :class:`shapedsl.backends.compiled.compiler.FunctionCompiler` (a mixin)."""

    def binop(self, op: Op, a: str, b: str, span, inplace: bool = False) -> str:
        """``a op b`` as ``apply`` computes it.  CPython's own operator is used directly where
        ``apply`` could only add the int64 check: ``-``, ``/`` and ``//`` never touch sequences,
        and ``+``, ``*``, ``%`` do not either once an operand is a float (or, for ``+``, a number)."""
        t = self.tmp()
        kinds = (self.kind(a), self.kind(b))
        if op in _ARITH and kinds[0] in ("f", "i") and kinds[1] in ("f", "i"):
            # numbers known on both sides (the specialised entry): CPython's operator, and the
            # int64 check only where both are ints
            self.native(t, a, _ARITH[op], b, span, inplace)
            if kinds == ("i", "i") and op is not Op.DIV:
                self.emit(f"if not {self.lo} <= {t} < {self.hi}: _check_int({t}, _L)")
                self.ints.add(t)
            else:
                self.floats.add(t)
            return t
        guard, floats = self._native_guard(op, a, b, inplace)
        sym = _ARITH.get(op)
        if guard is not None:
            if guard:
                self.emit(f"if {guard}:")
                self.ind += 1
            self.native(t, a, sym, b, span, inplace)
            if op is not Op.DIV and not floats and guard != f"_type({a}) is _float":
                self.emit(f"if _type({t}) is _int and not {self.lo} <= {t} < {self.hi}: _check_int({t}, _L)")
            if not guard:
                if floats or op is Op.DIV:
                    self.floats.add(t)
                return t
            self.ind -= 1
            self.emit("else:")
            self.ind += 1
        if inplace:
            self.emit(f"{t} = rt._inplace({self.k(op)}, {a}, {b}, {self.k(span)})")
        elif op is Op.ADD and not floats:
            # list + list within the length limit: what apply computes, without its checks
            self.emit(f"if _type({a}) is _list and _type({b}) is _list and "
                      f"_len({a}) + _len({b}) <= {self.limits.list_length}: {t} = {a} + {b}")
            self.emit("else:")
            with self.block():
                self.raising(f"{t} = _apply({self.k(op)}, ({a}, {b}), _L)", span)
            self.emit(f"if _type({t}) in _ALLOC: rt.alloc({t})")
        else:
            self.raising(f"{t} = _apply({self.k(op)}, ({a}, {b}), _L)", span)
            self.emit(f"if _type({t}) in _ALLOC: rt.alloc({t})")
        if guard:
            self.ind -= 1
        return t

    def _native_guard(self, op: Op, a: str, b: str, inplace: bool):
        """``(guard, floats)``: the test under which CPython's own operator may compute
        ``a op b`` (None: never; "": always), and whether the result is known to be a float."""
        ka, kb = self.known.get(a), self.known.get(b)
        # an operand known to be a float makes every arithmetic result a float (or an error)
        floats = type(ka) is float or type(kb) is float or a in self.floats or b in self.floats
        if inplace:                        # `lst += x` extends: only the left operand tells
            floats = type(ka) is float or a in self.floats
        numbers = ka is not None or kb is not None or floats
        guard = None                       # None: no native path; "": native always
        if floats and op in _ARITH and (op is not Op.MOD or type(ka) is float or a in self.floats):
            guard = ""             # (`fmt % 1.5` with a str fmt formats: it must go through apply)
        elif op in (Op.SUB, Op.DIV, Op.FLOORDIV) and not inplace:
            guard = ""
        elif op is Op.ADD and numbers and not inplace:
            guard = ""
        elif op is Op.MUL and floats and not inplace:
            guard = ""
        elif op in _ARITH:
            # numbers on both sides (or a float on the left) never reach apply's sequence checks
            guard = f"_type({a}) in _NUM" if inplace or op is Op.MOD else \
                f"_type({a}) is _float or (_type({a}) is _int and _type({b}) in _NUM)"
        return guard, floats

    def native(self, t: str, a: str, sym: str, b: str, span, inplace: bool) -> None:
        """``t = a sym b`` (``t = a; t sym= b`` in place) with CPython's operator, its error at ``span``."""
        self.emit("try:")
        if inplace:
            self.emit(f"    {t} = {a}")
            self.emit(f"    {t} {sym}= {b}")
        else:
            self.emit(f"    {t} = {a} {sym} {b}")
        self.emit("except _PYE as _e:")
        self.emit(f"    raise _pyerr(_e, {self.k(span)}) from None")

    def e_BinOp(self, node):
        spine = []
        while type(node) is ir.BinOp:
            spine.append(node)
            node = node.left
        acc = self.ex(node)
        for n in reversed(spine):
            acc = self.binop(n.op, acc, self.ex(n.right), n.span)
        return acc

    def e_UnaryOp(self, node):
        v = self.ex(node.operand)
        t = self.tmp()
        if node.op is Op.NOT:
            self.emit(f"{t} = not {v}")
        elif node.op is Op.NEG and self.kind(v) == "f":
            self.emit(f"{t} = -{v}")
            self.floats.add(t)
        elif node.op is Op.NEG:
            self.emit(f"if _type({v}) is _float: {t} = -{v}")
            self.emit("else:")
            with self.block():
                self.raising(f"{t} = _apply({self.k(node.op)}, ({v},), _L)", node.span)
        else:
            self.raising(f"{t} = _apply({self.k(node.op)}, ({v},), _L)", node.span)
        return t

    def e_Compare(self, node):
        t = self.tmp()
        left = self.ex(node.left)
        left_const = type(node.left) is ir.Const
        depth = 0
        for i, (op, comp) in enumerate(zip(node.ops, node.comparators)):
            right = self.ex(comp)
            unknown = [x for x, c in ((left, left_const), (right, type(comp) is ir.Const))
                       if not c and self.kind(x) not in ("f", "i", "s")]
            if unknown:
                self.emit(f"if {' or '.join(f'_type({x}) in _CONT' for x in unknown)}: "
                          f"rt.deep_check({left}); rt.deep_check({right})")
            self.raising(f"{t} = {left} {_CMP[op]} {right}", node.span)
            if i < len(node.ops) - 1:
                self.emit(f"if {t}:")
                self.ind += 1
                depth += 1
            left, left_const = right, type(comp) is ir.Const
        self.ind -= depth
        return t

    def e_BoolOp(self, node):
        t = self.tmp()
        depth = 0
        for i, v in enumerate(node.values):
            self.emit(f"{t} = {self.ex(v)}")
            if i < len(node.values) - 1:
                self.emit(f"if {'' if node.is_and else 'not '}{t}:")
                self.ind += 1
                depth += 1
        self.ind -= depth
        return t
