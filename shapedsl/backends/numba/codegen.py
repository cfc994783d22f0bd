"""IR → numba source: the fast executor for library functions.

The code generator reads every local's and return's type from :mod:`shapedsl.analysis.typeinfer` (one
specialisation per argument kinds, :func:`shapedsl.analysis.typeinfer.infer_specialised`), represents each as
a codegen type (int ``i``, float ``f``, number ``n`` = int-or-float whose Python type depends on
the data, bool ``b``, enum index ``E``/``S``, part ``P``, part list ``L``, frame ``F``; see
``types.from_infer``) and emits Python source that numba compiles in nopython mode.  A
local whose type infer cannot tell declines the function, with the reason.  It never emits user
text: identifiers become ``v_<k>``, strings become enum indices, numbers are re-printed from
their values.  Whatever it cannot translate exactly raises :class:`Unsupported`, and the
function is run on the reference interpreter instead; the differential tests hold both to the
same outcome on every parameter set (parts, or failure), including the step budget, which the
generated code charges exactly as the interpreter does.
"""
from __future__ import annotations

from typing import Optional

from shapedsl import ir, steps
from shapedsl.analysis.typeinfer import NEVER, infer_specialised, join_all
from shapedsl.ir import Scope
from shapedsl.ops import Op
from shapedsl.analysis.bound import maybe_unbound
from shapedsl.backends.numba.expr import ExprGen
from shapedsl.backends.numba.iteration import const_value, constant_tables, walked_items
from shapedsl.backends.numba.sink import accumulator, concat_operand, is_reset, is_result, sink_call
from shapedsl.backends.numba.types import (
    EMPTY, Opaque, Unsupported, _dict_type, _lit, _Scope, from_infer, nbtype, opaque, store_convert,
    to_infer)

__all__ = ["Module", "FunctionGen", "Unsupported"]


MAX_LINES = 800          # generated lines per function (the largest example proposal: ~200)


class Module:
    """The generated module: helpers and functions, emitted once each."""

    def __init__(self, lib, limits, sampler: Optional[str] = None):
        self.lib = lib
        self.limits = limits
        # a sampler module (sampler): every function takes the generator state ``rs``
        # and the run's record ``tr`` after ``st``
        self.sampler = sampler
        self.tail = ", rs, tr" if sampler else ""
        self.sites: list[tuple] = []                      # traced call sites (trace)
        self.origins: dict[str, int] = {}                # library function -> origin index
        self.templates: list[tuple] = []                 # f-string part names (trace)
        self.drawn_only: dict[str, bool] = {}            # globals only ever drawn from (random_calls)
        self.chunks: list[str] = []
        self.done: dict[tuple, tuple[str, str]] = {}      # (fn, argtypes) -> (identifier, return type)
        self.enum: dict[str, int] = {}                   # string -> index (one table per module)
        self.counter = 0
        self.plists: dict = {}
        self.typenames: dict[str, str] = {}
        self.dicts: dict[int, str] = {}
        self.helpers: dict = {}

    def fresh(self, stem: str) -> str:
        self.counter += 1
        return f"{stem}{self.counter}"

    def enum_index(self, s: str) -> int:
        if s not in self.enum:
            self.enum[s] = len(self.enum)
        return self.enum[s]

    def nbtype(self, t) -> str:
        """A module-level name for the numba type of t (types cannot be built inside njit)."""
        expr = nbtype(t)
        if expr not in self.typenames:
            self.typenames[expr] = f"TY{len(self.typenames)}"
            self.chunks.insert(0, f"{self.typenames[expr]} = {expr}\n")
        return self.typenames[expr]

    def helper(self, key, source: str) -> str:
        """A generated helper, emitted once per key; ``source`` has a ``{name}`` slot."""
        if key not in self.helpers:
            self.helpers[key] = self.fresh("hlp")
            self.chunks.append(source.replace("{name}", self.helpers[key]))
        return self.helpers[key]

    def seqlist(self, n: int, elem) -> str:
        key = (n, elem)
        if key not in self.plists:
            name = f"seq{len(self.plists)}"
            self.plists[key] = name
            args = ", ".join(f"a{i}" for i in range(n))
            body = "".join(f"    out.append(a{i})\n" for i in range(n))
            self.chunks.append(f"@njit(cache=True)\ndef {name}({args}):\n    out = List.empty_list({self.nbtype(elem)})\n"
                               f"{body}    return out\n")
        return self.plists[key]

    def const_dict(self, value: dict, span, key=None) -> tuple[str, str]:
        key = key or id(value)
        if key in self.dicts:
            return self.dicts[key], _dict_type(value, span)
        vtype = _dict_type(value, span)
        name = self.fresh("cdict")
        lines = [f"@njit(cache=True)\ndef {name}(k):"]
        for k, v in value.items():
            kc = str(self.enum_index(k)) if isinstance(k, str) else repr(k)
            lines.append(f"    if k == {kc}:\n        return {_lit(v)}")
        lines.append("    raise KeyError()")
        lines.append(f"\n\n@njit(cache=True)\ndef {name}_get(k, default):")
        for k, v in value.items():
            kc = str(self.enum_index(k)) if isinstance(k, str) else repr(k)
            lines.append(f"    if k == {kc}:\n        return {_lit(v)}")
        lines.append("    return default")
        self.chunks.append("\n".join(lines) + "\n")
        self.dicts[key] = name
        return name, vtype

    def function(self, name: str, argtypes: tuple[str, ...], span=None, sink: bool = False) -> tuple[str, str]:
        """A module function specialised for argtypes; ``sink``: the grid's entry, writing its
        result's parts into the CSR output (``sink``), returning their count."""
        key = (name, argtypes, sink)
        if key in self.done:
            if self.done[key] is None:
                raise Unsupported("recursion", span)
            return self.done[key]
        self.done[key] = None
        defn = self.lib.module.functions.get(name)
        if defn is None:
            raise Unsupported(f"call of {name}", span)
        ident, ret = FunctionGen.build(self, defn, argtypes, sink=accumulator(defn) if sink else None)
        self.done[key] = (ident, ret)
        return ident, ret

    def nested(self, defn: ir.FunctionDef, argtypes: tuple, free: tuple[str, ...], freetypes: tuple,
               span=None) -> tuple[str, str]:
        """A helper defined inside a function: a function of its own whose extra parameters
        carry the enclosing variables it reads, passed at call time (as a closure reads them)."""
        key = ("nested", id(defn), argtypes, free, freetypes)
        if key in self.done:
            if self.done[key] is None:
                raise Unsupported("recursion", span)
            return self.done[key]
        self.done[key] = None
        ident, ret = FunctionGen.build(self, defn, argtypes, free, freetypes)
        self.done[key] = (ident, ret)
        return ident, ret


class FunctionGen(ExprGen):
    """Generates one specialised function: ``def <ident>(<args>, st)``; ``st`` = [steps, parts]."""

    def __init__(self, mod: Module, defn: ir.FunctionDef, argtypes: tuple[str, ...],
                 free: tuple[str, ...] = (), freetypes: tuple = (), ft=None, opaque_keys: frozenset = frozenset(),
                 sink: Optional[str] = None):
        self.mod, self.defn, self.argtypes = mod, defn, argtypes
        self.sink = sink              # the accumulator whose parts go to buf[base:] (sink)
        self.traced = mod.sampler == defn.name and not free   # the sampler: records its library calls
        self.ft = ft                  # shapedsl.analysis.typeinfer's FunctionTypes for these argument kinds
        self.opaque_keys = opaque_keys  # variables an f-string reaches: their strings are opaque
        self.free, self.freetypes = free, freetypes
        self.nested_defs: dict[str, ir.FunctionDef] = {}
        self.types: dict[str, str] = {}
        self.ret: Optional[str] = None
        self.lines: list[str] = []
        self.indent = 1
        self.scopes: list[_Scope] = []
        self.counter = 0
        self.conditional = 0          # > 0 while emitting code that may not run (a branch)
        # locals some read may find unbound: each gets a flag, set by every assignment and
        # tested by every read, so such a read raises UnboundLocalError as CPython's does
        self.unsafe = maybe_unbound(defn)

    def fresh(self, stem: str) -> str:
        # names local to this function (the same on a retry with opaque strings)
        self.counter += 1
        return f"{stem}{self.counter}"
    # ------------------------------------------------------------ driver
    @classmethod
    def build(cls, mod: Module, defn: ir.FunctionDef, argtypes: tuple, free: tuple = (), freetypes: tuple = (),
              sink: Optional[str] = None):
        """Infer (shapedsl.analysis.typeinfer, seeded with the argument kinds) and generate; a string variable
        an f-string reaches is regenerated with opaque strings (a representation choice only)."""
        seeds = {p.name: to_infer(t) for p, t in zip(defn.params, argtypes)}
        enclosing = {n: to_infer(t) for n, t in zip(free, freetypes)} if free else None
        ft = infer_specialised(defn, mod.lib.types, seeds, enclosing)
        keys: frozenset = frozenset()
        while True:                             # a failed try emitted nothing of its own
            try:
                return cls(mod, defn, argtypes, free, freetypes, ft, keys, sink).generate()
            except Opaque as exc:
                if exc.key in keys or not exc.key:
                    raise Unsupported(f"an f-string where {exc.key or 'a value'} must be compared") from None
                keys = keys | {exc.key}

    def declare(self) -> None:
        """Every local's type, as shapedsl.analysis.typeinfer gives it for this specialisation."""
        for name, t in zip(self.free, self.freetypes):
            self.types[f"f:{name}"] = t
        self.tables = constant_tables(self.defn, self.unsafe)
        for name in sorted(self.defn.locals):
            if name in self.tables:             # only iterated: each use reads the display
                self.types[f"v:{name}"] = ("CD", name)
                continue
            t = from_infer(self.ft.variables.get(name, NEVER), f"'{name}'")
            if t is not None:
                self.types[f"v:{name}"] = self.represent(f"v:{name}", t)
        self.widened = []                       # parameters a later binding widens (x = x / 2)
        for p, t in zip(self.defn.params, self.argtypes):
            if self.types.get(f"v:{p.name}") in (None, from_infer(to_infer(t), p.name)):
                self.types[f"v:{p.name}"] = t   # the argument's own representation (E, F)
            else:
                self.widened.append((p.name, t))
        returned = [t for st, t in self.ft.returns if st is not None]
        self.ret = self.represent("ret", from_infer(join_all(returned), "the return value") or "N")

    def represent(self, key: str, t):
        return opaque(t) if key in self.opaque_keys else t

    def generate(self) -> tuple[str, str]:
        self.declare()
        self._pass()
        if len(self.lines) > MAX_LINES:
            # numba's compile time grows faster than the code: past this, longer than running
            # the function on the reference path for any grid validation makes
            raise Unsupported(f"{self.defn.name} is too large to compile quickly ({len(self.lines)} lines generated)")
        self.emit("check_steps(st)")
        if self.ret == "N":
            self.emit("return None")
        else:
            # falling off the end returns None in Python, which no caller can use as parts or
            # a number: the execution fails either way
            self.emit("raise TypeError()")
        ident = self.mod.fresh("u_")
        args = ", ".join([self.scopes[-1].names[p.name] for p in self.defn.params] +
                         [self.scopes[0].names[n] for n in self.free])
        extra = ", buf_, base_" if self.sink else ""
        head = f"@njit(cache=True)\ndef {ident}({args}{', ' if args else ''}st{self.mod.tail}{extra}):\n"
        self.mod.chunks.append(head + "\n".join(self.lines) + "\n")
        return ident, self.ret

    def _pass(self) -> None:
        self.lines, self.counter, self.indent = [], 0, 1
        self.scopes = ([_Scope("f", {n: f"f_{k}" for k, n in enumerate(self.free)})] if self.free else []) + \
            [self._func_scope()]
        self.charge(steps.CALL)
        for name, t in self.widened:
            ident, key = self.local(ir.Name(name, self.defn.span, Scope.LOCAL, 0))
            self.emit(f"{ident} = {store_convert(ident, t, self.types[key], key)}")
        self._unbound_flags()
        self.block(self.defn.body)

    def _unbound_flags(self) -> None:
        """Give every maybe-unbound local a typed placeholder (numba has no unbound state:
        reading a variable one branch never set reads stale memory) and a cleared flag."""
        scope = self.scopes[self._fn_index()]
        for name in sorted(self.unsafe):
            t = self.types.get(f"v:{name}")
            if t is None:
                continue                        # never assigned in translated code: reads decline
            ident, _ = self.local(ir.Name(name, self.defn.span, Scope.LOCAL, 0))
            self.emit(f"{ident} = {self.placeholder(t, name)}")
            self.emit(f"ub_{ident} = False")

    def placeholder(self, t, name: str) -> str:
        if t in ("i", "E", "S", "FS"):
            return "np.int64(0)"
        if t in ("f", "n"):
            return "0.0"
        if t == "b":
            return "False"
        if t in ("P", "F", "Fn"):
            return "(" + "0.0, " * ((10 if t == "P" else 7) if self.mod.sampler else 6) + ")"
        if t in ("L", EMPTY):
            return "List.empty_list(PART_T)"
        if isinstance(t, tuple) and t[0] == "A":
            return f"List.empty_list({self.mod.nbtype(t[1])})"
        if isinstance(t, tuple) and t[0] == "T":
            return "(" + "".join(self.placeholder(x, name) + ", " for x in t[1]) + ")"
        raise Unsupported(f"'{name}' may be read unbound and holds a {t}")

    def unbound_guard(self, node: ir.Name, ident: str, key: str) -> str:
        """The read of a local: checked where it may be unbound."""
        if key == f"v:{node.id}" and node.id in self.unsafe:
            return f"bound_read(ub_{ident}, {ident})"
        return ident

    def _func_scope(self) -> _Scope:
        sc = _Scope("v")
        for name in sorted(self.defn.locals):
            sc.names[name] = f"v_{len(sc.names)}"
        return sc

    def emit(self, line: str) -> None:
        self.lines.append("    " * self.indent + line)

    # ------------------------------------------------------------ statements
    def block(self, stmts) -> None:
        if not stmts:
            self.emit("pass")
        for st in stmts:
            self.charge(steps.STATEMENT)
            getattr(self, f"s_{type(st).__name__}", self.s_unsupported)(st)

    def s_unsupported(self, st):
        raise Unsupported(f"statement {type(st).__name__}", st.span)

    def s_Pass(self, st):
        pass

    def s_FunctionDef(self, st):
        # a nested helper: nothing runs here but the defaults (literals only) and the binding
        if any(p.default is not None and not isinstance(p.default, ir.Const) for p in st.params):
            raise Unsupported("nested function with computed defaults", st.span)
        if any(isinstance(n, (ir.Comprehension, ir.FunctionDef)) for n in ir.walk(st.body)):
            raise Unsupported("nested function with comprehensions or nested functions", st.span)
        if len(self.scopes) != (2 if self.free else 1):
            raise Unsupported("function defined inside a nested function", st.span)
        if st.name in self.unsafe:
            raise Unsupported(f"nested function '{st.name}' may be called before its definition", st.span)
        self.nested_defs[st.name] = st
        _, key = self.local(ir.Name(st.name, st.span, Scope.LOCAL, 0))
        if self.types.get(key) != ("FN", st.name):
            raise Unsupported(f"'{st.name}' is bound to a function and to other values", st.span)

    def s_Break(self, st):
        self.emit("break")

    def s_Continue(self, st):
        self.emit("continue")

    def s_ExprStmt(self, st):
        call = sink_call(st, self.sink) if self.sink else None
        if call is not None:
            code, t = self.expr(call.args[0])
            if call.func.attr == "append" and t == "P":
                self.emit(f"sk_ = sink_append(buf_, base_, sk_, {code}, st)")
            elif call.func.attr == "extend" and t in ("L", EMPTY):
                self.emit(f"sk_ = sink_extend(buf_, base_, sk_, {code}, st)")
            else:
                raise Unsupported(f"{call.func.attr} of a {t} to the part sink", st.span)
            return
        code, _ = self.expr(st.value, statement=True)
        self.emit(code)

    def s_Assert(self, st):
        self.emit(f"if not {self.test(st.test)}:")
        self.emit("    raise AssertionError()")

    def s_Raise(self, st):
        for a in st.args:
            self.expr(a)
        self.emit("raise ValueError()")

    def s_Return(self, st):
        if self.sink and is_result(st, self.sink):
            if concat_operand(st, self.sink) is not None:
                self.sink_concat(st)
            self.emit("check_steps(st)")
            self.emit("return sk_")
            return
        if st.value is None:
            if self.ret != "N":
                raise Unsupported("returns None on some path and a value on another", st.span)
            self.emit("check_steps(st)")
            self.emit("return None")
            return
        code, t = self.expr(st.value, statement=True)
        if t == "N":
            raise Unsupported("return of None", st.span)
        tmp = self.fresh("r")
        self.emit(f"{tmp} = {store_convert(code, t, self.ret, 'ret')}")
        self.emit("check_steps(st)")
        self.emit(f"return {tmp}")

    def s_Assign(self, st):
        if self.sink and is_reset(st, self.sink):
            # nothing observes the list before it is complete: its items go to the sink in order
            self.emit("sk_ = 0")
            for e in st.value.elts:
                code, t = self.expr(e)
                if t != "P":
                    raise Unsupported(f"a {t} in the part sink", st.span)
                self.emit(f"sk_ = sink_append(buf_, base_, sk_, {code}, st)")
            return
        if self.sink and concat_operand(st, self.sink) is not None:
            self.sink_concat(st)
            return
        value = st.value
        if len(st.targets) == 1 and isinstance(st.targets[0], ir.TupleTarget) and isinstance(value, ir.TupleExpr):
            tgt = st.targets[0]
            if len(tgt.elts) != len(value.elts):
                self.emit("raise ValueError()")
                return
            tmps = []
            for e in value.elts:
                code, t = self.expr(e)
                tmp = self.fresh("t")
                self.emit(f"{tmp} = {code}")
                tmps.append((tmp, t))
            for sub, (tmp, t) in zip(tgt.elts, tmps):
                self.store(sub, tmp, t)
            return
        if len(st.targets) == 1 and isinstance(st.targets[0], ir.Name) and st.targets[0].id in self.tables \
                and st.value is self.tables[st.targets[0].id]:
            # a constant table (see constant_tables): nothing runs but the walk of its keys
            # before CPython hashes them, which the interpreter charges
            keys = walked_items([const_value(k) for k in st.value.keys])
            if keys:
                self.charge(steps.ITEM * keys)
            return
        if isinstance(value, ir.IfExp) and any(isinstance(n, ir.Comprehension) for n in ir.walk((value.body, value.orelse))):
            self.branch_assign(st)
            return
        code, t = self.expr(value, statement=True)
        if len(st.targets) == 1:
            self.store(st.targets[0], code, t)
            return
        tmp = self.fresh("t")
        self.emit(f"{tmp} = {code}")
        for target in st.targets:
            self.store(target, tmp, t)

    def branch_assign(self, st) -> None:
        """``x = A if c else B`` where a branch holds a comprehension (emitted as a loop before
        the expression that uses it): the if statement it means, each loop inside its branch."""
        value = st.value
        want = self.infer_of(value, "a conditional expression")
        tmp = self.fresh("t")
        self.emit(f"if {self.test(value.test)}:")
        types = []
        for branch, head in ((value.body, "else:"), (value.orelse, None)):
            self.indent += 1
            t, (code,) = self.unify(want, (self.expr(branch),))
            self.emit(f"{tmp} = {code}")
            types.append(t)
            self.indent -= 1
            if head:
                self.emit(head)
        if types[0] != types[1]:
            raise Unsupported("a conditional expression whose branches differ in representation", st.span)
        for target in st.targets:
            self.store(target, tmp, types[0])

    def store(self, target, code: str, t) -> None:
        if isinstance(target, ir.TupleTarget) and isinstance(t, tuple) and t[0] == "A" and t[1] is not None:
            tmp = self.fresh("t")
            self.emit(f"{tmp} = {code}")
            self.emit(f"if len({tmp}) != {len(target.elts)}:")
            self.emit("    raise ValueError()")
            for k, sub in enumerate(target.elts):
                self.store(sub, f"{tmp}[{k}]", t[1])
            return
        if isinstance(target, ir.TupleTarget):
            if not (isinstance(t, tuple) and t[0] == "T"):
                raise Unsupported(f"unpacking a {t}", target.span)
            if len(t[1]) != len(target.elts):
                self.emit("raise ValueError()")
                return
            tmp = self.fresh("t")
            self.emit(f"{tmp} = {code}")
            for k, sub in enumerate(target.elts):
                self.store(sub, f"{tmp}[{k}]", t[1][k])
            return
        if not isinstance(target, ir.Name) or target.scope is not Scope.LOCAL:
            raise Unsupported("assignment target other than a local name", target.span)
        ident, key = self.local(target)
        vt = self.declared(target, key)
        if t == EMPTY:
            code = "List.empty_list(PART_T)" if vt in ("L", EMPTY) else f"List.empty_list({self.mod.nbtype(vt[1])})"
        self.emit(f"{ident} = {store_convert(code, t, vt, key)}")
        if key == f"v:{target.id}" and target.id in self.unsafe:
            self.emit(f"ub_{ident} = True")

    def declared(self, target: ir.Name, key: str):
        """The type of the variable a store binds: the function's own and the enclosing ones
        from ``declare``; a comprehension's from infer's type of the target."""
        if key not in self.types:
            if key.startswith(("v:", "f:")):
                raise Unsupported(f"shapedsl.analysis.typeinfer never binds '{target.id}'", target.span)
            t = from_infer(self.ft.of(target), f"'{target.id}'")
            if t is None:
                raise Unsupported(f"shapedsl.analysis.typeinfer never binds '{target.id}'", target.span)
            self.types[key] = self.represent(key, t)
        return self.types[key]

    def infer_of(self, node, what: str):
        """infer's type of an expression node of this function, as a codegen type."""
        t = from_infer(self.ft.of(node), what)
        if t is None:
            raise Unsupported(f"shapedsl.analysis.typeinfer gives {what} no type", node.span)
        return t

    def local(self, node: ir.Name) -> tuple[str, str]:
        scope = self.scopes[-1 - node.depth]
        if node.id not in scope.names:
            scope.names[node.id] = f"{scope.prefix}_{len(scope.names)}"
        return scope.names[node.id], f"{scope.prefix}:{node.id}"

    def sink_concat(self, st) -> None:
        """``v += x``, ``v = v + x``, ``return v + x`` of the sink: x's parts after v's, bounded and
        counted as ``plist_extend``/``plist_concat`` (the list_length and cell limits, no steps)."""
        code, t = self.expr(concat_operand(st, self.sink))
        if t not in ("L", EMPTY):
            raise Unsupported(f"a {t} added to the part sink", st.span)
        self.emit(f"sk_ = sink_concat(buf_, base_, sk_, {code}, st)")

    def s_AugAssign(self, st):
        if self.sink and concat_operand(st, self.sink) is not None:
            self.sink_concat(st)
            return
        if not isinstance(st.target, ir.Name):
            raise Unsupported("augmented assignment to a subscript", st.span)
        cur, ct = self.expr(st.target)
        code, t = self.expr(st.value)
        if st.op is Op.ADD and (ct in ("L", EMPTY) or isinstance(ct, tuple) and ct[0] == "A") \
                and (t in ("L", EMPTY) or isinstance(t, tuple) and t[0] == "A"):
            if t not in (ct, EMPTY):
                raise Unsupported(f"extending a {ct} with a {t}", st.span)
            self.emit(f"plist_extend({cur}, {code}, st)")      # `a += b` extends a in place
            return
        res, rt = self.binop(st.op, cur, ct, code, t, st.span)
        self.store(st.target, res, rt)

    def s_If(self, st):
        self.emit(f"if {self.test(st.test)}:")
        self.indent += 1
        self.block(st.body)
        self.indent -= 1
        if st.orelse:
            self.emit("else:")
            self.indent += 1
            self.block(st.orelse)
            self.indent -= 1

    def _loop_head(self):
        self.indent += 1
        self.loop_turn()

    def s_While(self, st):
        if st.orelse:
            raise Unsupported("while ... else", st.span)
        self.emit(f"while {self.test(st.test)}:")
        self._loop_head()
        self.block(st.body)
        self.indent -= 1

    def s_For(self, st):
        if st.orelse:
            raise Unsupported("for ... else", st.span)
        code, et = self.iteration(st.iter, st.span)
        item = self.fresh("it")
        self.emit(f"for {item} in {code}:")
        self._loop_head()
        self.store(st.target, item, et)
        self.block(st.body)
        self.indent -= 1
