"""Expressions of the numba code generator: each IR expression becomes numba source and a
codegen type, or :class:`Unsupported`.  Mixed into ``codegen.FunctionGen``."""
from __future__ import annotations

import re
import sys

from shapedsl import ir, steps
from shapedsl.ir import Scope
from shapedsl.ops import Op
from shapedsl.backends.numba.calls import CallGen
from shapedsl.backends.numba.iteration import IterGen
from shapedsl.backends.numba.trace import fstring_name
from shapedsl.backends.numba.ops import INT_RESULT, NB_OPS
from shapedsl.backends.numba.types import (
    EMPTY, NUM, Opaque, Unsupported, _lit, _num_type, _Scope, conv, elem_of, opaque, store_convert)

_FIELD_INDEX = {"width": 0, "height": 1, "depth": 2, "x_pos": 3, "y_pos": 4, "z_pos": 5}
_MATH_CONST = {"pi": "math.pi", "e": "math.e", "tau": "math.tau", "inf": "math.inf", "nan": "math.nan"}
_INT_SPEC = re.compile(r"^(.?[<>^=])?[+\- ]?#?0?\d*[,_]?[bdoxXneEfFgG%]?$")
_FLOAT_SPEC = re.compile(r"^(.?[<>^=])?[+\- ]?#?0?\d*[,_]?(\.\d+)?[eEfFgG%]?$")
_STR_SPEC = re.compile(r"^(.?[<>^])?\d*s?$")
# on type "n" (an int or a float, carried as a float) these may give what no int gives (-0.0, or
# an int past 2**53); ``nx`` sends such an execution to the reference interpreter
_N_GUARDED = (Op.ADD, Op.SUB, Op.MUL, Op.FLOORDIV, Op.MOD, Op.POW)



class ExprGen(CallGen, IterGen):
    """Expression emission; needs ``self.mod``, ``self.scopes``, ``self.types``, ``emit`` and ``local``."""

    # ------------------------------------------------------------ expressions
    def test(self, node) -> str:
        if isinstance(node, ir.BoolOp):
            op = " and " if node.is_and else " or "
            codes = [self.test(node.values[0])]
            self.conditional += 1
            try:
                codes += [self.test(v) for v in node.values[1:]]
            finally:
                self.conditional -= 1
            return "(" + op.join(codes) + ")"
        if isinstance(node, ir.UnaryOp) and node.op is Op.NOT:
            return f"(not {self.test(node.operand)})"
        code, t = self.expr(node)
        if t in NUM:
            return f"({code} != 0)"
        if t == "L" or isinstance(t, tuple) and t[0] == "A":
            return f"(len({code}) != 0)"
        if t == "E":
            raise Unsupported("truth value of a string", node.span)
        raise Unsupported(f"truth value of {t}", node.span)

    def expr(self, node, statement: bool = False) -> tuple[str, str]:
        fn = getattr(self, f"e_{type(node).__name__}", None)
        if fn is None:
            raise Unsupported(f"expression {type(node).__name__}", node.span)
        if isinstance(node, ir.Comprehension) and self.conditional:
            # a comprehension is emitted as a loop before the expression that uses it; that
            # keeps its effects (steps, parts, errors) only where the expression always runs
            raise Unsupported("comprehension inside a conditional expression", node.span)
        return fn(node)

    def e_Const(self, node):
        v = node.value
        if isinstance(v, str):
            return str(self.mod.enum_index(v)), "S"
        if v is None:
            return "None", "N"
        return _lit(v), _num_type(v)

    def e_Name(self, node):
        if node.scope is Scope.LOCAL:
            ident, key = self.local(node)
            t = self.types.get(key)
            if t is None:
                raise Unsupported(f"'{node.id}' may be used before it is assigned", node.span)
            return self.unbound_guard(node, ident, key), t
        if node.scope is Scope.GLOBAL:
            value = self.mod.lib.state.globals.get(node.id)
            if type(value) in (int, float, bool):
                return _lit(value), _num_type(value)
            if isinstance(value, str):
                return str(self.mod.enum_index(value)), "S"
            if isinstance(value, dict):
                name, vt = self.mod.const_dict(value, node.span)
                return name, "D:" + vt
            if isinstance(value, (tuple, list)) and value and all(type(v) in (int, float, bool) for v in value):
                # a module-level sequence of numbers, as an immutable tuple (appending to it
                # is not translated, so reading it is exact)
                return "(" + "".join(_lit(v) + ", " for v in value) + ")", ("T", tuple(_num_type(v) for v in value))
        raise Unsupported(f"use of '{node.id}' as a value", node.span)

    def e_BinOp(self, node):
        a, at = self.expr(node.left)
        b, bt = self.expr(node.right)
        if node.op is Op.ADD and at in ("L", EMPTY) and bt in ("L", EMPTY):
            return f"plist_concat({a}, {b}, st)", "L"
        if node.op is Op.ADD and isinstance(at, tuple) and at == bt and at[0] == "A":
            return f"plist_concat({a}, {b}, st)", at
        if node.op is Op.POW and at in ("i", "b") and bt in ("i", "b") and isinstance(node.right, ir.Const) \
                and node.right.value >= 0:
            return f"ipow({conv(a, at, 'i')}, {conv(b, bt, 'i')})", "i"
        return self.binop(node.op, a, at, b, bt, node.span)

    def binop(self, op: Op, a, at, b, bt, span) -> tuple[str, str]:
        if at not in NUM or bt not in NUM:
            raise Unsupported(f"operator {op.value} on {at} and {bt}", span)
        nb_int, nb_float = NB_OPS[op]
        if at in ("i", "b") and bt in ("i", "b"):
            code = nb_int.format(conv(a, at, "i"), conv(b, bt, "i"))
            rt = INT_RESULT.get(op, "i")
            return (f"nx({code}, st)" if rt == "n" else code), rt
        rt = "f" if "f" in (at, bt) else "n"
        a = conv(a, at, "f") if at in ("i", "b") else a
        b = conv(b, bt, "f") if bt in ("i", "b") else b
        code = nb_float.format(a, b)
        if rt == "n" and op in _N_GUARDED:
            code = f"nx({code}, st)"
        return code, ("f" if op is Op.DIV else rt)

    def e_UnaryOp(self, node):
        if node.op is Op.NOT:
            return f"(not {self.test(node.operand)})", "b"
        code, t = self.expr(node.operand)
        if t not in NUM:
            raise Unsupported("unary operator on a non-number", node.span)
        nb_int, nb_float = NB_OPS[node.op]
        if t in ("i", "b"):
            return nb_int.format(conv(code, t, "i")), "i"
        code = nb_float.format(code)
        return (f"nx({code}, st)" if t == "n" and node.op is Op.NEG else code), t

    def e_Compare(self, node):
        parts = []
        left, lt = self.expr(node.left)
        for k, (op, comp) in enumerate(zip(node.ops, node.comparators)):
            # a later operand of a chain runs only when the comparisons before it hold
            self.conditional += k > 0
            try:
                if op in (Op.IN, Op.NOT_IN):
                    if len(node.ops) > 1:
                        raise Unsupported("'in' inside a chained comparison", node.span)
                    test = self._membership(left, lt, comp, node.span)
                    parts.append(test if op is Op.IN else f"(not {test})")
                    continue
                right, rt = self.expr(comp)
            finally:
                self.conditional -= k > 0
            if op in (Op.EQ, Op.NE):
                eq = self._eq(left, lt, right, rt, node.span)
                parts.append(eq if op is Op.EQ else f"(not {eq})")
            elif op in (Op.LT, Op.LE, Op.GT, Op.GE) and lt in NUM and rt in NUM:
                parts.append(f"({left} {op.value} {right})")
            else:
                raise Unsupported(f"comparison {op.value} of {lt} and {rt}", node.span)
            left, lt = right, rt
        if len(node.ops) > 1 and not all(isinstance(c, (ir.Name, ir.Const)) for c in node.comparators[:-1]):
            raise Unsupported("chained comparison with a computed middle operand", node.span)
        return "(" + " and ".join(parts) + ")", "b"

    def _membership(self, x, xt, seq, span) -> str:
        """``x in (a, b, ...)``: x first, then every element (CPython builds the tuple before
        it looks), then the comparisons; the interpreter charges a step per element walked."""
        if not isinstance(seq, (ir.TupleExpr, ir.ListExpr)):
            raise Unsupported("'in' other than membership in a literal tuple", span)
        if xt not in NUM and xt not in ("S", "E"):
            raise Unsupported(f"'in' of a {xt}", span)
        elts = [self.expr(e) for e in seq.elts]
        tests = []
        for k, (_, et) in enumerate(elts):
            if et not in NUM and et not in ("S", "E"):
                raise Unsupported(f"'in' a sequence holding {et}", span)
            tests.append(self._eq("x", xt, f"t[{k}]", et, span))
        name = self.mod.helper(("in", tuple(tests), xt in NUM),
                               "@njit(cache=True)\ndef {name}(x, t, st):\n" +
                               ("    if x != x:\n        redo(st)\n" if xt in NUM else "") +
                               f"    return {' or '.join(tests) or 'False'}\n")
        items = "(" + "".join(c + ", " for c, _ in elts) + ")"
        return f"chg({name}({x}, {items}, st), st, {steps.ITEM * len(elts)})"

    def _eq(self, a, at, b, bt, span) -> str:
        if at in NUM and bt in NUM:
            return f"({a} == {b})"
        if {at, bt} <= {"E", "S"}:
            return f"({a} == {b})"
        if (at in NUM and bt in ("E", "S")) or (bt in NUM and at in ("E", "S")):
            return "False"
        raise Unsupported(f"equality of {at} and {bt}", span)

    def e_BoolOp(self, node):
        codes = [self.expr(node.values[0])]
        self.conditional += 1
        try:
            codes += [self.expr(v) for v in node.values[1:]]
        finally:
            self.conditional -= 1
        if all(t == "b" for _, t in codes):
            op = " and " if node.is_and else " or "
            return "(" + op.join(c for c, _ in codes) + ")", "b"
        raise Unsupported("and/or on non-bool values", node.span)

    def e_IfExp(self, node):
        test = self.test(node.test)
        self.conditional += 1
        try:
            a, at = self.expr(node.body)
            b, bt = self.expr(node.orelse)
        finally:
            self.conditional -= 1
        t, (a, b) = self.unify(self.infer_of(node, "a conditional expression"), ((a, at), (b, bt)))
        return f"({a} if {test} else {b})", t

    def unify(self, t, items):
        """The codes of values converted to the codegen type t of infer's type of the expression
        that holds them (strings opaque where an f-string is among them)."""
        try:
            return t, [store_convert(c, ct, t) for c, ct in items]
        except Opaque:
            t = opaque(t)
            return t, [store_convert(c, ct, t) for c, ct in items]

    def e_Attribute(self, node):
        if isinstance(node.value, ir.Name) and node.value.scope is Scope.GLOBAL and node.attr in _MATH_CONST \
                and getattr(self.mod.lib.state.globals.get(node.value.id), "name", None) == "math":
            return _MATH_CONST[node.attr], "f"
        code, t = self.expr(node.value)
        if t in ("F", "Fn", "P") and node.attr in _FIELD_INDEX:
            return f"{code}[{_FIELD_INDEX[node.attr]}]", self.infer_of(node, f".{node.attr}")
        if t in ("F", "Fn", "P") and node.attr in ("dimensions", "position"):
            o = 0 if node.attr == "dimensions" else 3
            return f"({code}[{o}], {code}[{o + 1}], {code}[{o + 2}])", self.infer_of(node, f".{node.attr}")
        raise Unsupported(f"attribute .{node.attr} of {t}", node.span)

    def e_Subscript(self, node):
        if isinstance(node.value, ir.DictExpr) and not isinstance(node.index, ir.Slice) and node.value.keys:
            return self._display_lookup(node)
        code, t = self.expr(node.value)
        if isinstance(node.index, ir.Slice):
            return self._slice(node, code, t)
        key, kt = self.expr(node.index)
        if (t == "L" or isinstance(t, tuple) and t[0] == "A" and t[1] is not None) and kt in ("i", "b"):
            return f"plist_get({code}, {conv(key, kt, 'i')})", elem_of(t)
        if isinstance(t, tuple) and t[0] == "T":
            n = len(t[1])
            if isinstance(node.index, ir.Const) and type(node.index.value) is int:
                k = node.index.value
                if not -n <= k < n:
                    return "raise_index()", t[1][0] if t[1] else "i"
                k = k + n if k < 0 else k
                return f"{code}[{k}]", t[1][k]
            if elem_of(t) is not None and kt in ("i", "b"):
                return f"tup_get({code}, {conv(key, kt, 'i')})", elem_of(t)
        if isinstance(t, tuple) and t[0] in ("A", "T") and kt == "f":
            if elem_of(t) is None:
                raise Unsupported(f"subscript of {t} by a float", node.span)
            return f"raise_type_index({code})", elem_of(t)
        if isinstance(t, str) and t.startswith("D:") and kt in ("E", "S", "i"):
            return f"{code}({key})", t[2:]
        raise Unsupported(f"subscript of {t} by {kt}", node.span)

    def _display_lookup(self, node) -> tuple[str, str]:
        """``{k0: v0, k1: v1, ...}[key]`` with constant keys of one kind (str or int): every
        value is evaluated, in order, then the key, as CPython builds the dict and looks it up
        (a repeated key keeps its last value; a missing key raises KeyError)."""
        d = node.value
        keys = [k.value if isinstance(k, ir.Const) else None for k in d.keys]
        kinds = {type(k) for k in keys}
        if not (kinds == {str} or kinds == {int}):
            raise Unsupported("a dict display whose keys are not constants of one type", node.span)
        want = self.infer_of(node, "a dict lookup")
        t, values = self.unify(want, [self.expr(v) for v in d.values])
        kc, kt = self.expr(node.index)
        if (kt not in ("E", "S")) if str in kinds else (kt not in ("i", "b")):
            raise Unsupported(f"a dict display looked up by a {kt}", node.span)
        last = {k: i for i, k in enumerate(keys)}
        name = self.mod.fresh("dsel")
        lines = [f"@njit(cache=True)\ndef {name}({''.join(f'v{i}, ' for i in range(len(values)))}k):"]
        for k, i in last.items():
            kcode = str(self.mod.enum_index(k)) if isinstance(k, str) else repr(k)
            lines.append(f"    if k == {kcode}:\n        return v{i}")
        lines.append("    raise KeyError()")
        self.mod.chunks.append("\n".join(lines) + "\n")
        key = conv(kc, kt, "i") if kt == "b" else kc
        return f"{name}({''.join(v + ', ' for v in values)}{key})", t

    def _slice(self, node, code, t) -> tuple[str, str]:
        """lst[lo:hi] of a list (CPython's clamping; a step per item, as the interpreter)."""
        sl = node.index
        if not (t == "L" or isinstance(t, tuple) and t[0] == "A" and t[1] is not None) or sl.step is not None:
            raise Unsupported(f"slice of {t}", node.span)
        bounds = []
        for b in (sl.lower, sl.upper):
            if b is None:
                bounds += ["0", "False"]
                continue
            bc, bt = self.expr(b)
            if bt not in ("i", "b"):
                raise Unsupported(f"slice bound of {bt}", node.span)
            bounds += [conv(bc, bt, "i"), "True"]
        return f"plist_slice({code}, {', '.join(bounds)}, st)", t

    def e_ListExpr(self, node):
        if not node.elts:
            return "List.empty_list(PART_T)", EMPTY
        codes = [self.expr(e) for e in node.elts]
        lt = self.infer_of(node, "a list")
        if elem_of(lt) is None:
            raise Unsupported(f"a list literal that shapedsl.analysis.typeinfer types as {lt}", node.span)
        et, items = self.unify(elem_of(lt), codes)
        return f"{self.mod.seqlist(len(codes), et)}({', '.join(items)})", ("L" if et == "P" else ("A", et))

    def e_TupleExpr(self, node):
        codes = [self.expr(e) for e in node.elts]
        for _, t in codes:
            if t in ("N", "D") or (isinstance(t, str) and t.startswith("D:")):
                raise Unsupported(f"tuple holding {t}", node.span)
        return "(" + "".join(c + ", " for c, _ in codes) + ")", ("T", tuple(t for _, t in codes))

    def e_DictExpr(self, node):
        if not all(isinstance(k, ir.Const) and isinstance(v, ir.Const) for k, v in zip(node.keys, node.values)):
            raise Unsupported("dict other than a literal table", node.span)
        table = {k.value: v.value for k, v in zip(node.keys, node.values)}
        name, vt = self.mod.const_dict(table, node.span, key=("local", node.span.line, node.span.col))
        return name, "D:" + vt

    def e_FString(self, node):
        fields = []
        for part in node.parts:
            if isinstance(part, str):
                continue
            code, t = self.expr(part.value)
            spec = part.spec
            ok = (t in ("i", "b") and _INT_SPEC.match(spec)) or (t == "f" and _FLOAT_SPEC.match(spec)) or \
                 (t == "n" and _FLOAT_SPEC.match(spec) and not spec.endswith(("d", "b", "o", "x", "X"))) or \
                 (t in ("E", "S") and _STR_SPEC.match(spec)) or (part.conversion and not spec)
            if not ok:
                raise Unsupported("f-string field whose format may raise", part.span)
            fields.append((code, t))
        if self.mod.sampler:      # its text is decoded from the run's name record (trace)
            return fstring_name(self, node, fields), "FS"
        fields = [c for c, _ in fields]
        # its text is not computed (usable only as a part name); its fields run, for their
        # errors and steps, and a spec that fits the field's type cannot raise
        return (f"drop(({''.join(c + ', ' for c in fields)}))" if fields else "np.int64(0)"), "FS"

    def e_Comprehension(self, node):
        if node.kind is not ir.CompKind.LIST:
            raise Unsupported(f"{node.kind.value} comprehension", node.span)
        out = self.fresh("comp")
        self.emit(f"{out} = List.empty_list(PART_T)")
        create_at = len(self.lines) - 1
        scope = _Scope(self.fresh("c"))
        saved_indent = self.indent
        try:
            for i, gen in enumerate(node.generators):
                code, et = self.iteration(gen.iter, gen.span)    # the first in the enclosing scope
                if i == 0:
                    self.scopes.append(scope)
                self.clause_loop(gen, code, et)
            code, t = self.expr(node.elt)
            if t in ("N", EMPTY) or isinstance(t, str) and t.startswith("D:"):
                raise Unsupported(f"comprehension of {t}", node.span)
            lt = self.infer_of(node, "a comprehension")
            if elem_of(lt) is None:
                raise Unsupported(f"a comprehension that shapedsl.analysis.typeinfer types as {lt}", node.span)
            t, (code,) = self.unify(elem_of(lt), [(code, t)])
            self.emit(f"{out}.append({code})")
            if t != "P":
                self.lines[create_at] = self.lines[create_at].replace("PART_T", self.mod.nbtype(t))
        finally:
            self.indent = saved_indent
            if scope in self.scopes:
                self.scopes.remove(scope)
        return out, ("L" if t == "P" else ("A", t))

    def _consume(self, name: str, gen: ir.Comprehension) -> tuple[str, str]:
        """sum/min/max/any/all over a generator expression, as one loop (any/all stop early,
        as CPython's do).  Charges what the interpreter charges: a loop turn per item produced
        by the generator, and an item per item the built-in consumes."""
        if self.conditional:
            raise Unsupported("generator expression inside a conditional expression", gen.span)
        if len(gen.generators) != 1:
            raise Unsupported("generator expression with several for clauses", gen.span)
        clause = gen.generators[0]
        acc, seen = self.fresh("acc"), self.fresh("seen")
        init_at = len(self.lines)
        self.emit(f"{acc} = 0")
        self.emit(f"{seen} = False")
        code, et = self.iteration(clause.iter, clause.span)
        scope = _Scope(self.fresh("c"))
        self.scopes.append(scope)
        saved_indent = self.indent
        try:
            self.clause_loop(clause, code, et)
            self.charge(steps.ITEM)           # the consuming built-in's own step for this item
            if name in ("any", "all"):
                return self._consume_test(name, gen, seen)
            v, vt = self.expr(gen.elt)
            if vt not in NUM:
                raise Unsupported(f"{name}() of {vt} values", gen.span)
            if name == "sum":
                rt = self._consume_sum(acc, init_at, v, vt, gen.span)
            else:
                rt = self._consume_extreme(name, acc, seen, init_at, v, vt)
        finally:
            self.indent = saved_indent
            if scope in self.scopes:
                self.scopes.remove(scope)
        if name in ("min", "max"):
            self.emit(f"if not {seen}:")
            self.emit("    raise ValueError()")
        return acc, rt

    def _consume_test(self, name: str, gen: ir.Comprehension, seen: str) -> tuple[str, str]:
        """any/all: the loop stops at the first item that decides."""
        t = self.test(gen.elt)
        self.emit(f"if {'' if name == 'any' else 'not '}{t}:")
        self.emit(f"    {seen} = True")
        self.emit("    break")
        return (f"{seen}" if name == "any" else f"(not {seen})"), "b"

    def _consume_sum(self, acc: str, init_at: int, v: str, vt: str, span) -> str:
        """sum: ints added exactly (checked for int64), floats as CPython < 3.12 adds them."""
        if vt not in ("i", "b") and sys.version_info >= (3, 12):
            raise Unsupported("sum() of floats (CPython 3.12+ sums with compensation)", span)
        if vt in ("i", "b"):
            self.emit(f"{acc} = iadd({acc}, {conv(v, vt, 'i')})")
            return "i"
        self.lines[init_at] = self.lines[init_at].replace(f"{acc} = 0", f"{acc} = 0.0")
        self.emit(f"{acc} = {acc} + {v}")
        return "n"                          # an empty sum is the int 0

    def _consume_extreme(self, name: str, acc: str, seen: str, init_at: int, v: str, vt: str) -> str:
        """min/max: the first of equal items is kept, as CPython keeps it."""
        rt = "i" if vt == "b" else vt
        init = "0" if rt == "i" else "0.0"
        self.lines[init_at] = self.lines[init_at].replace(f"{acc} = 0", f"{acc} = {init}")
        cmp = ">" if name == "max" else "<"
        val = conv(v, vt, rt) if vt != rt else v
        tmp = self.fresh("v")
        self.emit(f"{tmp} = {val}")
        self.emit(f"if not {seen} or {tmp} {cmp} {acc}:")
        self.emit(f"    {acc} = {tmp}")
        self.emit(f"    {seen} = True")
        return rt
