"""Calls in the numba code generator: built-ins, ``math``, methods of lists and tables, part
constructors, user functions and nested helpers.  Mixed into ``expr.ExprGen``."""
from __future__ import annotations

import sys

from shapedsl import ir, steps
from shapedsl.ir import Scope
from shapedsl.values import FIELDS
from shapedsl.analysis.lattice import FLOAT
from shapedsl.backends.numba.random_calls import random_call
from shapedsl.backends.numba.trace import in_order, sampler_call, sampler_part
from shapedsl.backends.numba.types import (
    EMPTY, NUM, Unsupported, _lit, _num_type, conv, elem_of, store_convert)

_MATH1 = {"sqrt": ("py_sqrt", "f"), "sin": ("py_sin", "f"), "cos": ("py_cos", "f"), "tan": ("py_tan", "f"),
          "asin": ("py_asin", "f"), "acos": ("py_acos", "f"), "atan": ("math.atan", "f"),
          "exp": ("py_exp", "f"), "log": ("py_log", "f"), "log10": ("py_log10", "f"), "log2": ("py_log2", "f"),
          "fabs": ("math.fabs", "f"), "radians": ("math.radians", "f"), "degrees": ("math.degrees", "f"),
          "floor": ("py_floor", "i"), "ceil": ("py_ceil", "i"), "trunc": ("py_int", "i")}


class CallGen:
    """Call emission; needs what ``ExprGen`` needs, and ``expr``/``test``/``_consume``."""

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
                args = self._bind(node, ("part_name",) + FIELDS)
                if self.mod.sampler:
                    part = sampler_part(self, args[1:], args[0], node, label_first=True)
                    return f"chg({part}, st, {steps.CALL_RETURN})", "P"
                label = self._name_arg(args[0], node)
                nums = [self.number(a) for a in args[1:]]
                # make_part costs what the interpreter charges: one call + its return statement
                part = f"mkpart({', '.join(nums)}, st)"
                if label is not None:           # the name's fields run first, as arguments do
                    part = f"second({label}, {part})"
                return f"chg({part}, st, {steps.CALL_RETURN})", "P"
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
        """The code of a part name that must run (its value is not kept), or None."""
        if isinstance(node, ir.Const) and (node.value is None or isinstance(node.value, str)):
            return None
        code, t = self.expr(node)
        if t not in ("S", "E", "FS"):
            raise Unsupported("part name that is not a string", call.span)
        return code

    def _builtin(self, node, name: str) -> tuple[str, str]:
        args = node.args
        if name in ("sum", "min", "max", "any", "all") and len(args) == 1 and not node.keywords \
                and isinstance(args[0], ir.Comprehension) and args[0].kind is ir.CompKind.GEN:
            return self._consume(name, args[0])
        if name == "Part":
            return self._part(node)
        if name == "CoordFrame":
            return self._frame(node)
        if node.keywords:
            raise Unsupported(f"{name}() with keyword arguments", node.span)
        if name == "round" and len(args) == 2:
            return self._round_digits(node)
        codes = [self.expr(a) for a in args]
        if name in ("min", "max") and len(codes) >= 2 and all(t in NUM for _, t in codes):
            return self._extreme_of_arguments(node, name, codes)
        if len(codes) != 1:
            raise Unsupported(f"{name}() with {len(codes)} arguments", node.span)
        (c, t), = codes
        if name == "len" and (elem_of(t) is not None or t == EMPTY):
            return f"np.int64(len({c}))", "i"
        if name in ("sum", "min", "max") and elem_of(t) in NUM:
            return self._fold_sequence(node, name, c, t)
        if t not in NUM:
            raise Unsupported(f"{name}() of {t}", node.span)
        return self._numeric_builtin(node, name, c, t)

    def _part(self, node) -> tuple[str, str]:
        """``Part(w, h, d, x, y, z, name=...)``: the name's fields run where CPython runs them."""
        names = FIELDS
        kws = [k for k in node.keywords if k.name == "name"]
        stripped = ir.Call(node.func, node.args, tuple(k for k in node.keywords if k.name != "name"), node.span)
        if kws and not isinstance(kws[0].value, ir.Const) and node.keywords[-1] is not kws[0]:
            raise Unsupported("Part(name=...) before other keyword arguments", node.span)
        if self.mod.sampler:
            return sampler_part(self, self._bind(stripped, names), kws[0].value if kws else None, node), "P"
        label = self._name_arg(kws[0].value, node) if kws else None
        nums = [self.number(a) for a in self._bind(stripped, names)]
        part = f"mkpart({', '.join(nums)}, st)"
        return (f"first({part}, {label})" if label is not None else part), "P"

    def _frame(self, node) -> tuple[str, str]:
        fields = self._bind(node, FIELDS)
        nums = [self.number(a) for a in fields]
        # CPython keeps the fields as given: a frame of floats only where every field is one
        floats = all(self.ft.of(a) == FLOAT for a in fields)
        if self.mod.sampler:
            return f"mkframe_s({', '.join(nums)}, st)", "F" if floats else "Fn"
        return f"({', '.join(nums)})", "F" if floats else "Fn"

    def _extreme_of_arguments(self, node, name: str, codes: list) -> tuple[str, str]:
        """``min(a, b, ...)`` / ``max(...)`` of numbers: an item charged per argument."""
        t = self.infer_of(node, f"{name}()")
        if t not in NUM:
            raise Unsupported(f"{name}() that shapedsl.analysis.typeinfer types as {t}", node.span)
        fn = "pmax2" if name == "max" else "pmin2"
        acc = store_convert(codes[0][0], codes[0][1], t)
        for c, ct in codes[1:]:
            acc = f"{fn}({acc}, {store_convert(c, ct, t)})"
        return f"chg({acc}, st, {steps.ITEM * len(codes)})", t

    def _fold_sequence(self, node, name: str, c: str, t) -> tuple[str, str]:
        """``sum`` / ``min`` / ``max`` of a list of numbers: an item charged per element."""
        et = elem_of(t)
        if name == "sum" and sys.version_info >= (3, 12) and et != "i":
            raise Unsupported("sum() of floats (CPython 3.12+ sums with compensation)", node.span)
        rt = ("i" if et in ("i", "b") else et) if name == "sum" else et
        fn = "seq_sum_int" if name == "sum" and rt == "i" else f"seq_{name}"     # int sums are checked
        code = f"chg({fn}({c}), st, {steps.ITEM} * len({c}))"
        return (f"nx({code}, st)" if rt == "n" else code), rt

    def _numeric_builtin(self, node, name: str, c: str, t) -> tuple[str, str]:
        """abs, round, int, float and bool of one number."""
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

    def _round_digits(self, node) -> tuple[str, str]:
        """round(x, n) for a constant 0 <= n <= 15: an int stays itself; a float is k / 10**n
        where x * 10**n is clearly off a tie (else only the interpreter can decide)."""
        x, digits = node.args
        if not (isinstance(digits, ir.Const) and type(digits.value) is int and 0 <= digits.value <= 15):
            raise Unsupported("round() to a computed number of digits", node.span)
        code, t = self.expr(x)
        if t in ("i", "b"):
            return conv(code, t, "i"), "i"
        if t != "f":
            raise Unsupported(f"round() of {t} to digits", node.span)
        return f"py_round_digits({code}, {float(10 ** digits.value)!r}, st)", "f"

    def _method(self, node, f: ir.Attribute) -> tuple[str, str]:
        recv = f.value
        if isinstance(recv, ir.Name) and recv.scope is Scope.GLOBAL and \
                getattr(self.mod.lib.state.globals.get(recv.id), "name", None) == "random":
            return random_call(self, node, f.attr)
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
            if f.attr == "hypot" and len(fl) == 2:
                return f"py_hypot({fl[0]}, {fl[1]}, st)", "f"
            if f.attr == "log" and len(fl) == 2:
                return f"truediv(py_log({fl[0]}), py_log({fl[1]}))", "f"     # CPython's loghelper quotient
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
            if elem_of(t) is None:
                raise Unsupported(f"append to a list shapedsl.analysis.typeinfer types as {t}", node.span)
            key = self.local(recv)[1] if isinstance(recv, ir.Name) and recv.scope is Scope.LOCAL else ""
            return f"plist_append({code}, {store_convert(pc, pt, elem_of(t), key)}, st)", "N"
        if (t in ("L", EMPTY) or isinstance(t, tuple) and t[0] == "A") and f.attr == "extend" \
                and len(node.args) == 1 and not node.keywords:
            oc, ot = self.expr(node.args[0])
            if not (ot in ("L", EMPTY) or isinstance(ot, tuple) and ot[0] == "A"):
                raise Unsupported("extend with a non-list", node.span)
            if ot not in (t, EMPTY):
                raise Unsupported(f"extending a {t} with a {ot}", node.span)
            return f"plist_extend_charged({code}, {oc}, st)", "N"
        if isinstance(t, str) and t.startswith("D:") and f.attr == "get" and len(node.args) == 2 \
                and not node.keywords:
            kc, kt = self.expr(node.args[0])
            dc, dt = self.expr(node.args[1])
            if kt not in ("E", "S", "i") or dt not in NUM or not code.startswith("cdict"):
                raise Unsupported(f"dict.get({kt}, {dt})", node.span)
            rt = self.infer_of(node, "dict.get()")
            if rt not in NUM:
                raise Unsupported(f"dict.get() that shapedsl.analysis.typeinfer types as {rt}", node.span)
            out = f"{code}_get({kc}, {store_convert(dc, dt, rt)})"
            return (f"nx({out}, st)" if rt == "n" and t[2:] != rt else out), rt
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
                raise Unsupported(f"'{name}' may be read before it is assigned", node.span)
            if name in self.unsafe:
                raise Unsupported(f"nested function '{f.id}' reads '{name}', which may be unbound", node.span)
            if name not in fscope.names:
                fscope.names[name] = f"{fscope.prefix}_{len(fscope.names)}"
            freecodes.append(fscope.names[name])
            freetypes.append(ftype)
        codes, types, order = self._bind_user(node, defn)
        if self.mod.sampler and not in_order(order):
            raise Unsupported("a nested helper called with keywords out of order in a sampler", node.span)
        ident, ret = self.mod.nested(defn, tuple(types), free, tuple(freetypes), node.span)
        args = codes + freecodes
        return f"{ident}({', '.join(args)}{', ' if args else ''}st{self.mod.tail})", ret

    def _fn_index(self) -> int:
        """Index of this function's own scope in the scope stack (after a closure proxy)."""
        return 1 if self.free else 0

    def _bind_user(self, node, defn: ir.FunctionDef):
        """The arguments in parameter order (defaults filled in), their types, and for each the
        index of its argument in source order (None: a default).  Arguments are generated in
        source order, the order CPython evaluates them in."""
        params = defn.params
        if len(node.args) > len(params):
            raise Unsupported("too many arguments", node.span)
        where = {p.name: i for i, p in enumerate(params[:len(node.args)])}
        for j, k in enumerate(node.keywords):
            if k.name in where or not any(p.name == k.name for p in params):
                raise Unsupported("bad keyword argument", node.span)
            where[k.name] = len(node.args) + j
        given = [self.expr(a) for a in list(node.args) + [k.value for k in node.keywords]]
        codes, types, order = [], [], []
        for p in params:
            if p.name in where:
                c, t = given[where[p.name]]
            elif isinstance(p.default, ir.Const) and type(p.default.value) in (int, float, bool):
                c, t = _lit(p.default.value), _num_type(p.default.value)
            elif isinstance(p.default, ir.Const) and type(p.default.value) is str:
                c, t = str(self.mod.enum_index(p.default.value)), "S"
            else:
                raise Unsupported(f"argument {p.name} of {defn.name}", node.span)
            codes.append(c)
            types.append("E" if t == "S" else t)
            order.append(where.get(p.name))
        return codes, types, order

    def _user_call(self, node, defn: ir.FunctionDef) -> tuple[str, str]:
        codes, types, order = self._bind_user(node, defn)
        ident, ret = self.mod.function(defn.name, tuple(types), node.span)
        if self.mod.sampler:
            return sampler_call(self, node, defn, ident, ret, codes, types, order)
        return f"{ident}({', '.join(codes)}{', ' if codes else ''}st)", ret
