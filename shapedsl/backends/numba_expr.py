"""Expressions of the numba code generator: each IR expression becomes numba source and a
codegen type, or :class:`Unsupported`.  Mixed into ``numba_codegen.FunctionGen``."""
from __future__ import annotations

import re
import sys

from shapedsl import ir
from shapedsl.ir import Scope
from shapedsl.ops import Op
from shapedsl.backends.numba_ops import INT_RESULT, NB_OPS
from shapedsl.backends.numba_types import (EMPTY, NUM, Unsupported, _lit, _num_type, _Scope, conv, convert,
                                          elem_of, join, join_elem)

_FIELD_INDEX = {"width": 0, "height": 1, "depth": 2, "x_pos": 3, "y_pos": 4, "z_pos": 5}
_MATH1 = {"sqrt": ("py_sqrt", "f"), "sin": ("py_sin", "f"), "cos": ("py_cos", "f"), "tan": ("py_tan", "f"),
          "asin": ("py_asin", "f"), "acos": ("py_acos", "f"), "atan": ("math.atan", "f"),
          "exp": ("py_exp", "f"), "log": ("py_log", "f"), "log10": ("py_log10", "f"), "log2": ("py_log2", "f"),
          "fabs": ("math.fabs", "f"), "radians": ("math.radians", "f"), "degrees": ("math.degrees", "f"),
          "floor": ("py_floor", "i"), "ceil": ("py_ceil", "i"), "trunc": ("py_int", "i")}
_MATH_CONST = {"pi": "math.pi", "e": "math.e", "tau": "math.tau", "inf": "math.inf", "nan": "math.nan"}
_INT_SPEC = re.compile(r"^(.?[<>^=])?[+\- ]?#?0?\d*[,_]?[bdoxXneEfFgG%]?$")
_FLOAT_SPEC = re.compile(r"^(.?[<>^=])?[+\- ]?#?0?\d*[,_]?(\.\d+)?[eEfFgG%]?$")
_STR_SPEC = re.compile(r"^(.?[<>^])?\d*s?$")



class ExprGen:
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
        if t == "L":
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
                if self.final:
                    raise Unsupported(f"'{node.id}' may be used before it is assigned", node.span)
                return ident, "i"               # provisional, until inference settles
            return ident, t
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
            return f"plist_concat({a}, {b})", "L"
        if node.op is Op.ADD and isinstance(at, tuple) and at == bt and at[0] == "A":
            return f"plist_concat({a}, {b})", at
        return self.binop(node.op, a, at, b, bt, node.span)

    def binop(self, op: Op, a, at, b, bt, span) -> tuple[str, str]:
        if at not in NUM or bt not in NUM:
            raise Unsupported(f"operator {op.value} on {at} and {bt}", span)
        nb_int, nb_float = NB_OPS[op]
        if at in ("i", "b") and bt in ("i", "b"):
            code = nb_int.format(conv(a, at, "i"), conv(b, bt, "i"))
            return code, INT_RESULT.get(op, "i")
        rt = "f" if "f" in (at, bt) else "n"
        a = conv(a, at, "f") if at in ("i", "b") else a
        b = conv(b, bt, "f") if bt in ("i", "b") else b
        return nb_float.format(a, b), ("f" if op is Op.DIV else rt)

    def e_UnaryOp(self, node):
        if node.op is Op.NOT:
            return f"(not {self.test(node.operand)})", "b"
        code, t = self.expr(node.operand)
        if t not in NUM:
            raise Unsupported("unary operator on a non-number", node.span)
        nb_int, nb_float = NB_OPS[node.op]
        if t in ("i", "b"):
            return nb_int.format(conv(code, t, "i")), "i"
        return nb_float.format(code), t

    def e_Compare(self, node):
        parts = []
        left, lt = self.expr(node.left)
        for op, comp in zip(node.ops, node.comparators):
            if op in (Op.IN, Op.NOT_IN):
                if not isinstance(comp, (ir.TupleExpr, ir.ListExpr)):
                    raise Unsupported("'in' other than membership in a literal tuple", node.span)
                alts = [self._eq(left, lt, *self.expr(e), node.span) for e in comp.elts] or ["False"]
                test = "(" + " or ".join(alts) + ")"
                parts.append(test if op is Op.IN else f"(not {test})")
                continue
            right, rt = self.expr(comp)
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
        if at == bt and at not in NUM:
            return f"({a} if {test} else {b})", at
        if {at, bt} == {"L", EMPTY}:
            return f"({a} if {test} else {b})", "L"
        t = join(at, bt)
        return f"({conv(a, at, t)} if {test} else {conv(b, bt, t)})", t

    def e_Attribute(self, node):
        if isinstance(node.value, ir.Name) and node.value.scope is Scope.GLOBAL and node.attr in _MATH_CONST \
                and getattr(self.mod.lib.state.globals.get(node.value.id), "name", None) == "math":
            return _MATH_CONST[node.attr], "f"
        code, t = self.expr(node.value)
        if t in ("F", "P") and node.attr in _FIELD_INDEX:
            return f"{code}[{_FIELD_INDEX[node.attr]}]", "f"
        if t in ("F", "P") and node.attr in ("dimensions", "position"):
            o = 0 if node.attr == "dimensions" else 3
            return f"({code}[{o}], {code}[{o + 1}], {code}[{o + 2}])", ("T", ("f", "f", "f"))
        raise Unsupported(f"attribute .{node.attr} of {t}", node.span)

    def e_Subscript(self, node):
        code, t = self.expr(node.value)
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
        if t.startswith("D:") and kt in ("E", "S", "i"):
            return f"{code}({key})", t[2:]
        raise Unsupported(f"subscript of {t} by {kt}", node.span)

    def e_ListExpr(self, node):
        if not node.elts:
            return "List.empty_list(PART_T)", EMPTY
        codes = [self.expr(e) for e in node.elts]
        et = None
        for _, t in codes:
            et = join_elem(et, t)
        items = ", ".join(convert(c, t, et) for c, t in codes)
        return f"{self.mod.seqlist(len(codes), et)}({items})", ("L" if et == "P" else ("A", et))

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
        for part in node.parts:
            if isinstance(part, str):
                continue
            code, t = self.expr(part.value)
            spec = part.spec
            ok = (t in ("i", "b") and _INT_SPEC.match(spec)) or (t == "f" and _FLOAT_SPEC.match(spec)) or \
                 (t == "n" and _FLOAT_SPEC.match(spec) and not spec.endswith(("d", "b", "o", "x", "X"))) or \
                 (t in ("E", "S") and _STR_SPEC.match(spec)) or (part.conversion and not spec)
            if not ok or not _pure(part.value):
                raise Unsupported("f-string field that may raise", part.span)
        return "0", "S"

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
                item = self.fresh("it")
                self.emit(f"for {item} in {code}:")
                self.indent += 1
                self.emit("st[0] += 1")
                self.emit("check_steps(st)")
                self.store(gen.target, item, et)
                for cond in gen.ifs:
                    self.emit(f"if not {self.test(cond)}:")
                    self.emit("    continue")
            code, t = self.expr(node.elt)
            if t in ("N", EMPTY) or isinstance(t, str) and t.startswith("D:"):
                raise Unsupported(f"comprehension of {t}", node.span)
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
        as CPython's do).  Charges what the interpreter charges: a step per item produced by
        the generator, and one more per item the built-in consumes."""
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
            item = self.fresh("it")
            self.emit(f"for {item} in {code}:")
            self.indent += 1
            self.emit("st[0] += 1")
            self.emit("check_steps(st)")
            self.store(clause.target, item, et)
            for cond in clause.ifs:
                self.emit(f"if not {self.test(cond)}:")
                self.emit("    continue")
            self.emit("st[0] += 1")           # the consuming built-in's own step for this item
            if name in ("any", "all"):
                t = self.test(gen.elt)
                self.emit(f"if {'' if name == 'any' else 'not '}{t}:")
                self.emit(f"    {seen} = True")
                self.emit("    break")
                self.indent = saved_indent
                return (f"{seen}" if name == "any" else f"(not {seen})"), "b"
            v, vt = self.expr(gen.elt)
            if vt not in NUM:
                raise Unsupported(f"{name}() of {vt} values", gen.span)
            if name == "sum":
                if vt not in ("i", "b") and sys.version_info >= (3, 12):
                    raise Unsupported("sum() of floats (CPython 3.12+ sums with compensation)", gen.span)
                if vt in ("i", "b"):
                    self.emit(f"{acc} = iadd({acc}, {conv(v, vt, 'i')})")
                    rt = "i"
                else:
                    self.lines[init_at] = self.lines[init_at].replace(f"{acc} = 0", f"{acc} = 0.0")
                    self.emit(f"{acc} = {acc} + {v}")
                    rt = "n"                # an empty sum is the int 0
            else:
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
        finally:
            self.indent = saved_indent
            if scope in self.scopes:
                self.scopes.remove(scope)
        if name in ("min", "max"):
            self.emit(f"if not {seen}:")
            self.emit("    raise ValueError()")
        return acc, rt

    def _range_args(self, it, span) -> list[str]:
        if not (isinstance(it, ir.Call) and isinstance(it.func, ir.Name) and it.func.id == "range"
                and it.func.scope is Scope.BUILTIN and 1 <= len(it.args) <= 3 and not it.keywords):
            raise Unsupported("iteration over something other than range()", span)
        args = []
        for a in it.args:
            code, t = self.expr(a)
            if t == "f":
                self.emit("raise TypeError()")   # range() of a float: CPython's TypeError
                return ["0"] * len(it.args)
            if t not in ("i", "b"):
                raise Unsupported("range() of a value that may be a float", a.span)
            args.append(conv(code, t, "i"))
        return args

    def e_Call(self, node):
        f = node.func
        if isinstance(f, ir.Attribute):
            return self._method(node, f)
        if not isinstance(f, ir.Name):
            raise Unsupported("call of a computed value", node.span)
        if f.scope is Scope.BUILTIN:
            return self._builtin(node, f.id)
        if f.scope is Scope.LOCAL:
            return self._nested_call(node, f)
        if f.scope is Scope.GLOBAL:
            value = self.mod.lib.state.globals.get(f.id)
            if f.id == "make_part" and getattr(value, "defn", None) is not None and value.module.module.filename == "<prelude>":
                args = self._bind(node, ("part_name", "width", "height", "depth", "x_pos", "y_pos", "z_pos"))
                self._name_arg(args[0], node)
                nums = [self.number(a) for a in args[1:]]
                # make_part costs what the interpreter charges: one call + its return statement
                return f"chg(mkpart({', '.join(nums)}, st), st, 2)", "P"
            if getattr(value, "defn", None) is not None and f.id in self.mod.lib.module.functions:
                return self._user_call(node, value.defn)
        raise Unsupported(f"call of {f.id}", node.span)

    def _bind(self, node, names: tuple) -> list:
        if len(node.args) > len(names):
            raise Unsupported("too many arguments", node.span)
        bound = dict(zip(names, node.args))
        for k in node.keywords:
            if k.name not in names or k.name in bound:
                raise Unsupported("bad keyword argument", node.span)
            bound[k.name] = k.value
        if any(n not in bound for n in names):
            raise Unsupported("missing argument", node.span)
        return [bound[n] for n in names]

    def number(self, node) -> str:
        code, t = self.expr(node)
        if t not in NUM:
            raise Unsupported("a part field that is not a number", node.span)
        return conv(code, t, "f")

    def _name_arg(self, node, call):
        if isinstance(node, ir.Const) and (node.value is None or isinstance(node.value, str)):
            return
        _, t = self.expr(node)
        if t not in ("S", "E"):
            raise Unsupported("part name that is not a string", call.span)

    def _builtin(self, node, name: str) -> tuple[str, str]:
        args = node.args
        if name in ("sum", "min", "max", "any", "all") and len(args) == 1 and not node.keywords \
                and isinstance(args[0], ir.Comprehension) and args[0].kind is ir.CompKind.GEN:
            return self._consume(name, args[0])
        if name == "Part":
            names = ("width", "height", "depth", "x_pos", "y_pos", "z_pos")
            kws = [k for k in node.keywords if k.name == "name"]
            stripped = ir.Call(node.func, node.args, tuple(k for k in node.keywords if k.name != "name"), node.span)
            if kws:
                self._name_arg(kws[0].value, node)
            nums = [self.number(a) for a in self._bind(stripped, names)]
            return f"mkpart({', '.join(nums)}, st)", "P"
        if name == "CoordFrame":
            nums = [self.number(a) for a in self._bind(node, ("width", "height", "depth", "x_pos", "y_pos", "z_pos"))]
            return f"({', '.join(nums)})", "F"
        if node.keywords:
            raise Unsupported(f"{name}() with keyword arguments", node.span)
        codes = [self.expr(a) for a in args]
        if name in ("min", "max") and len(codes) >= 2 and all(t in NUM for _, t in codes):
            t = None
            for _, ct in codes:
                t = join(t, ct if ct != "b" else "i")
            fn = "pmax2" if name == "max" else "pmin2"
            acc = conv(codes[0][0], codes[0][1], t)
            for c, ct in codes[1:]:
                acc = f"{fn}({acc}, {conv(c, ct, t)})"
            return f"chg({acc}, st, {len(codes)})", t
        if len(codes) != 1:
            raise Unsupported(f"{name}() with {len(codes)} arguments", node.span)
        (c, t), = codes
        if name == "len" and (elem_of(t) is not None or t == EMPTY):
            return f"np.int64(len({c}))", "i"
        if name in ("sum", "min", "max") and elem_of(t) in NUM:
            et = elem_of(t)
            if name == "sum" and sys.version_info >= (3, 12) and et != "i":
                raise Unsupported("sum() of floats (CPython 3.12+ sums with compensation)", node.span)
            rt = ("i" if et in ("i", "b") else et) if name == "sum" else et
            return f"chg(seq_{name}({c}), st, len({c}))", rt
        if t not in NUM:
            raise Unsupported(f"{name}() of {t}", node.span)
        if name == "abs":
            return (f"iabs({conv(c, t, 'i')})", "i") if t in ("i", "b") else (f"abs({c})", t)
        if name == "round":
            return (conv(c, t, "i"), "i") if t in ("i", "b") else (f"py_round({c})", "i")
        if name == "int":
            return (conv(c, t, "i"), "i") if t in ("i", "b") else (f"py_int({c})", "i")
        if name == "float":
            return f"float({c})", "f"
        if name == "bool":
            return f"({c} != 0)", "b"
        raise Unsupported(f"built-in {name}()", node.span)

    def _method(self, node, f: ir.Attribute) -> tuple[str, str]:
        recv = f.value
        if isinstance(recv, ir.Name) and recv.scope is Scope.GLOBAL and \
                getattr(self.mod.lib.state.globals.get(recv.id), "name", None) == "math":
            if node.keywords:
                raise Unsupported("math function with keywords", node.span)
            codes = [self.expr(a) for a in node.args]
            if any(t not in NUM for _, t in codes):
                raise Unsupported(f"math.{f.attr} of a non-number", node.span)
            fl = [conv(c, t, "f") if t in ("i", "b") else c for c, t in codes]
            if f.attr in _MATH1 and len(fl) == 1:
                fn, rt = _MATH1[f.attr]
                return f"{fn}({fl[0]})", rt
            if f.attr == "atan2" and len(fl) == 2:
                return f"math.atan2({fl[0]}, {fl[1]})", "f"
            if f.attr == "pow" and len(fl) == 2:
                return f"py_mpow({fl[0]}, {fl[1]})", "f"
            if f.attr == "copysign" and len(fl) == 2:
                return f"math.copysign({fl[0]}, {fl[1]})", "f"
            raise Unsupported(f"math.{f.attr}", node.span)
        code, t = self.expr(recv)
        if (t == "L" or t == EMPTY or isinstance(t, tuple) and t[0] == "A") and f.attr == "append" \
                and len(node.args) == 1 and not node.keywords:
            pc, pt = self.expr(node.args[0])
            new = "L" if pt == "P" else ("A", pt)
            merged = join(t, new)
            if isinstance(recv, ir.Name) and recv.scope is Scope.LOCAL:
                _, key = self.local(recv)
                self.types[key] = join(self.types.get(key), merged)
            return f"plist_append({code}, {convert(pc, pt, elem_of(merged))})", "N"
        if t == "L" and f.attr == "extend" and len(node.args) == 1 and not node.keywords:
            oc, ot = self.expr(node.args[0])
            if ot not in ("L", EMPTY):
                raise Unsupported("extend with a non-list", node.span)
            return f"plist_extend_charged({code}, {oc}, st)", "N"
        raise Unsupported(f"method .{f.attr} of {t}", node.span)

    def _nested_call(self, node, f: ir.Name) -> tuple[str, str]:
        _, key = self.local(f)
        t = self.types.get(key)
        if not (isinstance(t, tuple) and t[0] == "FN" and f.depth == len(self.scopes) - self._fn_index() - 1):
            raise Unsupported(f"call of the local value '{f.id}'", node.span)
        defn = self.nested_defs.get(t[1])
        if defn is None:
            raise Unsupported(f"call of '{f.id}' before its definition", node.span)
        free = tuple(sorted({n.id for n in ir.walk(defn.body) if isinstance(n, ir.Name)
                             and n.scope is Scope.LOCAL and n.depth >= 1}))
        if any(isinstance(n, ir.Name) and n.scope is Scope.LOCAL and n.depth > 1 for n in ir.walk(defn.body)):
            raise Unsupported("nested function reading two scopes up", node.span)
        fscope = self.scopes[self._fn_index()]
        freecodes, freetypes = [], []
        for name in free:
            ftype = self.types.get(f"{fscope.prefix}:{name}")
            if name in self.nested_defs or isinstance(ftype, tuple) and ftype[0] == "FN":
                raise Unsupported("nested function calling another nested function", node.span)
            if ftype is None:
                if self.final:
                    raise Unsupported(f"'{name}' may be read before it is assigned", node.span)
                ftype = "i"
            if name not in fscope.names:
                fscope.names[name] = f"{fscope.prefix}_{len(fscope.names)}"
            freecodes.append(fscope.names[name])
            freetypes.append(ftype)
        codes, types = self._bind_user(node, defn)
        ident, ret = self.mod.nested(defn, tuple(types), free, tuple(freetypes), node.span)
        args = codes + freecodes
        return f"{ident}({', '.join(args)}{', ' if args else ''}st)", ret

    def _fn_index(self) -> int:
        """Index of this function's own scope in the scope stack (after a closure proxy)."""
        return 1 if self.free else 0

    def _bind_user(self, node, defn: ir.FunctionDef):
        params = defn.params
        if len(node.args) > len(params):
            raise Unsupported("too many arguments", node.span)
        bound = {p.name: a for p, a in zip(params, node.args)}
        for k in node.keywords:
            if k.name in bound or not any(p.name == k.name for p in params):
                raise Unsupported("bad keyword argument", node.span)
            bound[k.name] = k.value
        codes, types = [], []
        for p in params:
            if p.name in bound:
                c, t = self.expr(bound[p.name])
            elif p.default is not None and isinstance(p.default, ir.Const) and type(p.default.value) in (int, float, bool):
                c, t = _lit(p.default.value), _num_type(p.default.value)
            else:
                raise Unsupported(f"argument {p.name} of {defn.name}", node.span)
            codes.append(c)
            types.append("E" if t == "S" else t)
        return codes, types

    def _user_call(self, node, defn: ir.FunctionDef) -> tuple[str, str]:
        codes, types = self._bind_user(node, defn)
        ident, ret = self.mod.function(defn.name, tuple(types), node.span)
        return f"{ident}({', '.join(codes)}{', ' if codes else ''}st)", ret


def _pure(node) -> bool:
    """Expressions that cannot raise: names, constants, frame fields, + - * of those."""
    if isinstance(node, (ir.Name, ir.Const)):
        return True
    if isinstance(node, ir.Attribute):
        return _pure(node.value)
    if isinstance(node, ir.BinOp) and node.op in (Op.ADD, Op.SUB, Op.MUL):
        return _pure(node.left) and _pure(node.right)
    return False
