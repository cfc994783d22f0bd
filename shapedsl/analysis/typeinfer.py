"""One type-inference pass over the IR, whose results ``check``, the library loader (the
interface contract, :mod:`shapedsl.analysis.contract`) and any backend read.

Public API::

    types = infer_module(module)          # ModuleTypes, for an ir.Module
    ft = types.functions["four_leg_base"] # FunctionTypes, one per top-level def
    ft.of(expr)                           # Type of any expression node of that function's body
    ft.variables["legs"]                  # Type of a local variable (all its bindings joined)
    ft.returns                            # [(Return node or None, Type)], None = falls off the end
    ft.calls_not_callable                 # [(Call node, Type)]: calls of a name bound to a value
    infer_types(fn_ir, module)            # the FunctionTypes of one FunctionDef

The lattice (:mod:`shapedsl.analysis.lattice`, re-exported here): ``Type(kind, args)`` with kinds ``int float bool str None Part CoordFrame
function module range`` (scalars and values), ``list`` (args: element), ``tuple`` (args: the
items), ``dict`` (args: key, value), ``iter`` (what ``zip``/``enumerate``/``.items()`` give:
args: element), ``union`` (args: the members, none of them a union) and ``unknown`` (the top:
the pass could not tell; never an error by itself).  ``NEVER`` is the bottom (the element of
``[]``).  :func:`join` is the least upper bound, except that unions wider than
``MAX_UNION`` members become ``unknown``.  The pass is flow-insensitive: a variable's type is
the join of everything bound to it anywhere in its function (a fixed point, so
``parts = []; parts.append(p)`` is a ``list[Part]``).  Parameters have the type of their
annotation, and nothing else is assumed about them.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

from shapedsl import ir
from shapedsl.frontend.names import METHOD_NAMES
from shapedsl.analysis.lattice import (
    MAX_UNION, Type, INT, FLOAT, BOOL, STR, NONE, PART, FRAME, RANGE, UNKNOWN, NEVER, NUMBER, MODULE,
    FUNCTION, FLOAT_FRAME, list_of, iter_of, from_annotation, join, join_all, is_numeric, element,
    field_type, BUILTIN_RESULTS, PRELUDE_RESULTS, STR_METHODS, facade_attr, facade_call)
from shapedsl.ops import Op


# ------------------------------------------------------------------ results
@dataclass
class FunctionTypes:
    defn: ir.FunctionDef
    variables: dict[str, Type] = field(default_factory=dict)
    returns: list[tuple[Optional[ir.Return], Type]] = field(default_factory=list)
    calls_not_callable: list[tuple[ir.Call, Type]] = field(default_factory=list)
    nested: dict[str, "FunctionTypes"] = field(default_factory=dict)
    _exprs: dict[int, Type] = field(default_factory=dict, repr=False)

    def of(self, expr) -> Type:
        """The type of an expression node of this function (``unknown`` for one not seen)."""
        return self._exprs.get(id(expr), UNKNOWN)

    @property
    def return_type(self) -> Type:
        return join_all(t for _, t in self.returns)


@dataclass
class ModuleTypes:
    module: ir.Module
    constants: dict[str, Type] = field(default_factory=dict)
    functions: dict[str, FunctionTypes] = field(default_factory=dict)


def infer_module(module: ir.Module) -> ModuleTypes:
    """Types of every module constant and every top-level function of ``module``."""
    mt = ModuleTypes(module)
    ctx = _Context(module, mt)
    const_env = _Env(None, {})
    inf = _FunctionInference(ctx, None, const_env)
    for st in module.constants:
        try:
            t = inf.expr(st.value)
        except RecursionError:
            t = UNKNOWN
        for target in st.targets:
            if isinstance(target, ir.Name):
                mt.constants[target.id] = join(mt.constants.get(target.id, NEVER), t)
    for name in module.functions:
        ctx.function(name)
    return mt


def infer_specialised(fn: ir.FunctionDef, types: ModuleTypes, params: dict[str, Type],
                      enclosing: Optional[dict[str, Type]] = None) -> FunctionTypes:
    """The types of ``fn`` for calls whose arguments have the types ``params`` (what a backend
    that compiles one version per argument kinds needs): those parameters have these types
    instead of their annotations, and every call it makes of a module function or nested helper
    is inferred for the types of that call's arguments too.  ``enclosing``: the types of the
    variables one scope up (``fn`` a nested helper).  ``types``: the module's (``lib.types``)."""
    ctx = _Context(types.module, ModuleTypes(types.module, dict(types.constants)), specialise=True)
    env = _Env(_Env(None, dict(enclosing)) if enclosing is not None else None, {})
    return _FunctionInference(ctx, fn, env, params).run()


def infer_types(fn: ir.FunctionDef, module: Optional[ir.Module] = None) -> FunctionTypes:
    """The types of one function (``module`` gives its globals; without it they are unknown)."""
    if module is not None and module.functions.get(fn.name) is fn:
        return infer_module(module).functions[fn.name]
    ctx = _Context(module, ModuleTypes(module) if module else None)
    return _FunctionInference(ctx, fn, _Env(None, {})).run()


class _Context:
    def __init__(self, module: Optional[ir.Module], mt: Optional[ModuleTypes], specialise: bool = False):
        self.module, self.mt = module, mt
        self.specialise = specialise          # calls inferred for their arguments' types
        self.special_memo: dict = {}
        self.in_progress: set[str] = set()
        # a nested function's return type, keyed by its definition and the types of every scope
        # it can read: a chain of helpers calling helpers is inferred once per state, not once per
        # visit (which grew as rounds ** depth); past the budget a call's type is unknown
        self.nested_memo: dict = {}
        self.nested_budget = _NESTED_BUDGET
        self.imports = {bound: (mod, attr) for bound, mod, attr in module.imports} if module else {}

    def function(self, name: str) -> Optional[FunctionTypes]:
        if self.mt is None or name not in self.module.functions:
            return None
        if name in self.mt.functions:
            return self.mt.functions[name]
        if name in self.in_progress:          # recursion (a check error anyway): no answer
            return None
        self.in_progress.add(name)
        defn = self.module.functions[name]
        try:
            ft = _FunctionInference(self, defn, _Env(None, {})).run()
        except RecursionError:                 # an expression nested too deep: nothing is known
            ft = FunctionTypes(defn, returns=[(None, UNKNOWN)])
        finally:
            self.in_progress.discard(name)
        self.mt.functions[name] = ft
        return ft

    def global_type(self, name: str) -> Type:
        if name in self.imports:
            mod, attr = self.imports[name]
            return MODULE if attr is None else facade_attr(mod, attr)
        if name in PRELUDE_RESULTS or (self.module is not None and name in self.module.functions):
            return Type("function", (name,))
        if self.mt is not None and name in self.mt.constants:
            return self.mt.constants[name]
        return UNKNOWN


class _Env:
    def __init__(self, parent: Optional["_Env"], vars: dict, transient: bool = False):
        self.parent, self.vars = parent, vars
        self.transient = transient            # a comprehension's scope: rebuilt on every visit
        self.defs: dict[str, ir.FunctionDef] = {}

    def up(self, depth: int) -> Optional["_Env"]:
        env = self
        for _ in range(depth):
            env = env.parent
            if env is None:
                return None
        return env


_MAX_ROUNDS = 8
_NESTED_BUDGET = 2_000          # nested-function inferences per module


def _scope_key(env: Optional["_Env"]) -> tuple:
    """The variable types of ``env`` and every scope around it (what a nested function reads)."""
    out = []
    while env is not None:
        out.append(frozenset(env.vars.items()))
        env = env.parent
    return tuple(out)


class _FunctionInference:
    def __init__(self, ctx: _Context, fn: Optional[ir.FunctionDef], env: _Env,
                 params: Optional[dict[str, Type]] = None):
        self.ctx, self.fn = ctx, fn
        self.params = params or {}
        self.env = env
        self.out = FunctionTypes(fn) if fn is not None else None
        self.changed = False
        self.final = False

    # ---------------------------------------------------------------- driver
    def run(self) -> FunctionTypes:
        fn, out = self.fn, self.out
        for p in fn.params:
            self.env.vars[p.name] = self.params.get(p.name) or from_annotation(p.type)
        for _ in range(_MAX_ROUNDS):
            self.changed = False
            self.block(fn.body)
            if not self.changed:
                break
        else:                                  # no fixed point: what did not settle is unknown
            for name in fn.locals:
                if name not in {p.name for p in fn.params}:
                    self.env.vars[name] = UNKNOWN
        self.final = True
        out.returns.clear()
        self.block(fn.body)
        if not _terminates(fn.body):
            out.returns.append((None, NONE))
        out.variables = dict(self.env.vars)
        if not self.ctx.specialise:            # specialised: a helper's types depend on its call
            for name, d in self.env.defs.items():
                out.nested[name] = _FunctionInference(self.ctx, d, _Env(self.env, {})).run()
        return out

    def record(self, node, t: Type) -> Type:
        if self.out is not None:
            self.out._exprs[id(node)] = t
        return t

    def bind_name(self, name: ir.Name, t: Type) -> None:
        env = self.env.up(name.depth) if name.scope is ir.Scope.LOCAL else None
        if env is None:
            return
        old = env.vars.get(name.id, NEVER)
        new = join(old, t)
        if new != old:
            env.vars[name.id] = new
            self.changed = self.changed or not env.transient

    def bind(self, target, t: Type) -> None:
        if isinstance(target, ir.Name):
            self.record(target, t)
            self.bind_name(target, t)
        elif isinstance(target, ir.TupleTarget):
            if t.kind == "tuple" and len(t.args) == len(target.elts):
                items = t.args
            else:
                items = (element(t),) * len(target.elts)
            for sub, it in zip(target.elts, items):
                self.bind(sub, it)
        elif isinstance(target, ir.Subscript):
            container = self.expr(target.value)
            self.expr(target.index)
            if isinstance(target.value, ir.Name):
                if container.kind == "list":
                    self.bind_name(target.value, list_of(t))
                elif container.kind == "dict":
                    self.bind_name(target.value, Type("dict", (self.of_index(target.index), t)))

    def of_index(self, index) -> Type:
        return self.out._exprs.get(id(index), UNKNOWN) if self.out is not None else UNKNOWN

    # ---------------------------------------------------------------- statements
    def block(self, stmts) -> None:
        for st in stmts:
            self.stmt(st)

    def stmt(self, st) -> None:
        if isinstance(st, ir.Assign):
            t = self.expr(st.value)
            for target in st.targets:
                self.bind(target, t)
        elif isinstance(st, ir.AugAssign):
            t = self.binop(st.op, self.expr(st.target) if not isinstance(st.target, ir.TupleTarget) else UNKNOWN,
                           self.expr(st.value))
            self.bind(st.target, t)
        elif isinstance(st, ir.ExprStmt):
            self.expr(st.value)
        elif isinstance(st, ir.If):
            self.expr(st.test)
            self.block(st.body)
            self.block(st.orelse)
        elif isinstance(st, ir.For):
            self.bind(st.target, element(self.expr(st.iter)))
            self.block(st.body)
            self.block(st.orelse)
        elif isinstance(st, ir.While):
            self.expr(st.test)
            self.block(st.body)
            self.block(st.orelse)
        elif isinstance(st, ir.Return):
            t = self.expr(st.value) if st.value is not None else NONE
            if self.final and self.out is not None:
                self.out.returns.append((st, t))
        elif isinstance(st, ir.Assert):
            self.expr(st.test)
            if st.msg is not None:
                self.expr(st.msg)
        elif isinstance(st, ir.Raise):
            for a in st.args:
                self.expr(a)
        elif isinstance(st, ir.FunctionDef):
            self.env.defs[st.name] = st
            self.bind_name(ir.Name(st.name, st.span), Type("function", (st.name,)))

    # ---------------------------------------------------------------- expressions
    def expr(self, e) -> Type:
        return self.record(e, self._expr(e))

    def _expr(self, e) -> Type:
        if isinstance(e, ir.Const):
            return _const(e.value)
        if isinstance(e, ir.Name):
            return self._name(e)
        if isinstance(e, ir.BinOp):
            left, right = self.expr(e.left), self.expr(e.right)
            if e.op is Op.POW and left in (INT, BOOL) and isinstance(e.right, ir.Const) \
                    and type(e.right.value) is int and e.right.value >= 0:
                return INT                     # int ** a non-negative int is an int
            return self.binop(e.op, left, right)
        if isinstance(e, ir.UnaryOp):
            return self._unary(e)
        if isinstance(e, ir.Compare):
            self.expr(e.left)
            for c in e.comparators:
                self.expr(c)
            return BOOL
        if isinstance(e, ir.BoolOp):
            return join_all([self.expr(v) for v in e.values])
        if isinstance(e, ir.IfExp):
            self.expr(e.test)
            return join(self.expr(e.body), self.expr(e.orelse))
        if isinstance(e, ir.Call):
            return self.call(e)
        if isinstance(e, ir.Attribute):
            return self._attribute(e)
        if isinstance(e, ir.Subscript):
            t, i = self.expr(e.value), self.expr(e.index)
            return self.subscript(t, i, e.index)
        if isinstance(e, ir.Slice):
            for part in (e.lower, e.upper, e.step):
                if part is not None:
                    self.expr(part)
            return Type("slice")
        if isinstance(e, ir.ListExpr):
            return list_of(join_all([self.expr(x) for x in e.elts]))
        if isinstance(e, ir.TupleExpr):
            return Type("tuple", tuple(self.expr(x) for x in e.elts))
        if isinstance(e, ir.DictExpr):
            return Type("dict", (join_all([self.expr(k) for k in e.keys]), join_all([self.expr(v) for v in e.values])))
        if isinstance(e, ir.Comprehension):
            return self.comprehension(e)
        if isinstance(e, ir.FString):
            for part in e.parts:
                if isinstance(part, ir.FormattedValue):
                    self.expr(part.value)
            return STR
        return UNKNOWN

    def _name(self, e: ir.Name) -> Type:
        if e.scope is ir.Scope.LOCAL:
            env = self.env.up(e.depth)
            return env.vars.get(e.id, NEVER if not self.final else UNKNOWN) if env is not None else UNKNOWN
        if e.scope is ir.Scope.GLOBAL:
            return self.ctx.global_type(e.id)
        return Type("function", (e.id,))

    def _unary(self, e: ir.UnaryOp) -> Type:
        t = self.expr(e.operand)
        if e.op is Op.NOT:
            return BOOL
        if t == NEVER:
            return NEVER
        return INT if t == BOOL else (t if is_numeric(t) else UNKNOWN)

    def _attribute(self, e: ir.Attribute) -> Type:
        t = self.expr(e.value)
        if t == NEVER:
            return NEVER
        if t == MODULE and isinstance(e.value, ir.Name) and e.value.id in self.ctx.imports:
            return facade_attr(self.ctx.imports[e.value.id][0], e.attr)
        fields = field_type(t)
        if fields is not None:
            if e.attr in ("dimensions", "position"):
                return Type("tuple", (fields,) * 3)
            return STR if e.attr == "name" else fields
        return Type("method", (t, e.attr)) if e.attr in METHOD_NAMES else UNKNOWN

    def subscript(self, t: Type, i: Type, index) -> Type:
        if t == NEVER:
            return NEVER
        sliced = i.kind == "slice"
        out = NEVER
        for m in t.members:
            if m.kind == "list":
                out = join(out, m if sliced else m.args[0])
            elif m == STR:
                out = join(out, STR)
            elif m.kind == "tuple":
                if sliced:
                    out = join(out, UNKNOWN)
                elif isinstance(index, ir.Const) and type(index.value) is int and -len(m.args) <= index.value < len(m.args):
                    out = join(out, m.args[index.value])
                else:
                    out = join(out, join_all(m.args) if m.args else UNKNOWN)
            elif m.kind == "dict":
                out = join(out, m.args[1])
            else:
                return UNKNOWN
        return UNKNOWN if out == NEVER else out

    def comprehension(self, e: ir.Comprehension) -> Type:
        saved = self.env
        try:
            for k, gen in enumerate(e.generators):
                it = self.expr(gen.iter)      # the first in the enclosing scope, as CPython's
                if k == 0:                    # one scope for every clause of the comprehension
                    self.env = _Env(self.env, {}, transient=True)
                self.bind(gen.target, element(it))
                for cond in gen.ifs:
                    self.expr(cond)
            elt = self.expr(e.elt)
            if e.kind is ir.CompKind.DICT:
                return Type("dict", (elt, self.expr(e.value)))
            return list_of(elt) if e.kind is ir.CompKind.LIST else iter_of(elt)
        finally:
            self.env = saved

    def binop(self, op: Op, a: Type, b: Type) -> Type:
        if NEVER in (a, b):                    # not bound yet in this round of the fixed point
            return NEVER
        if is_numeric(a) and is_numeric(b):
            out = NEVER
            for x in a.members:
                for y in b.members:
                    out = join(out, _arith(op, x, y))
            return out
        if op is Op.ADD and a.kind == b.kind and a.kind in ("list", "str"):
            return join(a, b)
        if op is Op.ADD and a.kind == b.kind == "tuple":
            return Type("tuple", a.args + b.args)
        if op is Op.MUL and a.kind in ("list", "str") and is_numeric(b):
            return a
        if op is Op.MUL and b.kind in ("list", "str") and is_numeric(a):
            return b
        if op is Op.MOD and a == STR:
            return STR
        return UNKNOWN

    def call(self, e: ir.Call) -> Type:
        f = self.expr(e.func)
        args = [self.expr(a) for a in e.args]
        kw = {k.name: self.expr(k.value) for k in e.keywords}
        if f == NEVER:
            return NEVER
        if f.kind == "method":
            return self.method(e, f.args[0], f.args[1], args)
        if f.kind != "function":
            if self.final and f not in (UNKNOWN, NEVER) and not any(m.kind == "function" for m in f.members) \
                    and self.out is not None:
                self.out.calls_not_callable.append((e, f))
            return UNKNOWN
        name = f.args[0] if f.args else ""
        if isinstance(e.func, ir.Name) and e.func.scope is ir.Scope.BUILTIN:
            return self.builtin(name, args, kw)
        if name.startswith(("math.", "random.")):
            return facade_call(name, args)
        if name in PRELUDE_RESULTS and not (self.ctx.module and name in self.ctx.module.functions):
            return PRELUDE_RESULTS[name]
        if isinstance(e.func, ir.Name) and e.func.scope is ir.Scope.LOCAL:
            env = self.env.up(e.func.depth)
            d = env.defs.get(e.func.id) if env is not None else None
            if d is None:
                return UNKNOWN
            seeds = self.argument_types(d, e, args, kw)
            return self.callee_return(d, env, seeds, self.ctx.nested_memo,
                                      (id(d), _scope_key(env), tuple(sorted(seeds.items()))))
        if self.ctx.specialise and self.ctx.module is not None and name in self.ctx.module.functions:
            d = self.ctx.module.functions[name]
            seeds = self.argument_types(d, e, args, kw)
            return self.callee_return(d, None, seeds, self.ctx.special_memo, (name, tuple(sorted(seeds.items()))))
        ft = self.ctx.function(name)
        return ft.return_type if ft is not None else UNKNOWN

    def argument_types(self, d: ir.FunctionDef, e: ir.Call, args: list[Type], kw: dict) -> dict:
        """Specialised: the type each parameter of ``d`` gets from this call (a default's when
        not passed); {} otherwise, or when the call does not bind (its error is the callee's)."""
        if not self.ctx.specialise or len(args) > len(d.params):
            return {}
        seeds = {p.name: t for p, t in zip(d.params, args)}
        for k, t in kw.items():
            if k in seeds or not any(p.name == k for p in d.params):
                return {}
            seeds[k] = t
        for p in d.params:
            if p.name not in seeds and isinstance(p.default, ir.Const):
                seeds[p.name] = _const(p.default.value)
        return seeds

    def callee_return(self, d: ir.FunctionDef, scope: Optional[_Env], seeds: dict, memo: dict, key) -> Type:
        """The return type of a call of ``d`` (a nested helper: ``scope`` the one it reads;
        parameters seeded by ``seeds``), memoised under ``key``: a chain of helpers calling
        helpers is inferred once per state, not once per visit; unknown in a recursion or past
        the budget."""
        if d.name in self.ctx.in_progress:
            return UNKNOWN
        known = memo.get(key)
        if known is not None:
            return known
        if self.ctx.nested_budget <= 0:
            return UNKNOWN
        self.ctx.nested_budget -= 1
        self.ctx.in_progress.add(d.name)
        try:
            t = _FunctionInference(self.ctx, d, _Env(scope, {}), seeds).run().return_type
        finally:
            self.ctx.in_progress.discard(d.name)
        memo[key] = t
        return t

    def builtin(self, name: str, args: list[Type], kw: dict) -> Type:
        if name == "CoordFrame" and len(args) + len(kw) == 6 and all(t == FLOAT for t in (*args, *kw.values())):
            return FLOAT_FRAME                 # CPython keeps the fields as given: all floats
        if name in BUILTIN_RESULTS:
            return BUILTIN_RESULTS[name]
        first = args[0] if args else UNKNOWN
        if first == NEVER and name in ("abs", "round", "sum"):
            return NEVER
        if name == "abs":
            return INT if first == BOOL else (first if is_numeric(first) else UNKNOWN)
        if name == "round":
            return INT if len(args) == 1 else (first if is_numeric(first) else UNKNOWN)
        if name in ("min", "max"):
            return element(first) if len(args) == 1 else join_all(args)
        if name == "sum":
            el = element(first)
            return join(INT if len(args) < 2 else args[1], el) if is_numeric(el) or el == NEVER else UNKNOWN
        if name in ("sorted", "list"):
            return list_of(element(first)) if args else list_of(NEVER)
        if name == "reversed":
            return iter_of(element(first))
        if name == "enumerate":
            return iter_of(Type("tuple", (INT, element(first))))
        if name == "zip":
            return iter_of(Type("tuple", tuple(element(a) for a in args)))
        if name == "dict" and not args:
            return Type("dict", (NEVER, NEVER))
        return UNKNOWN

    def method(self, e: ir.Call, recv: Type, attr: str, args: list[Type]) -> Type:
        target = e.func.value if isinstance(e.func, ir.Attribute) else None
        if recv.kind == "list":
            if isinstance(target, ir.Name) and args:
                if attr in ("append", "insert"):
                    self.bind_name(target, list_of(args[-1]))
                elif attr == "extend":
                    self.bind_name(target, list_of(element(args[0])))
            if attr == "pop":
                return recv.args[0]
            return INT if attr in ("index", "count") else NONE
        if recv == STR:
            return STR_METHODS.get(attr, STR)
        if recv.kind == "dict":
            k, v = recv.args
            if attr == "get":
                return join(v, args[1] if len(args) > 1 else NONE)
            return {"keys": iter_of(k), "values": iter_of(v), "items": iter_of(Type("tuple", (k, v)))}.get(attr, UNKNOWN)
        return UNKNOWN


def _const(v) -> Type:
    if v is None:
        return NONE
    if v is Ellipsis:
        return UNKNOWN
    return {bool: BOOL, int: INT, float: FLOAT, str: STR}.get(type(v), UNKNOWN)


def _arith(op: Op, x: Type, y: Type) -> Type:
    if op is Op.DIV:
        return FLOAT
    if x == FLOAT or y == FLOAT:
        return FLOAT
    if op is Op.POW:
        return NUMBER                          # int ** negative int is a float
    return INT


def _terminates(stmts) -> bool:
    """Whether running ``stmts`` never reaches their end (every path returns or raises)."""
    for st in stmts:
        if isinstance(st, (ir.Return, ir.Raise)):
            return True
        if isinstance(st, ir.If) and _terminates(st.body) and _terminates(st.orelse):
            return True
        if isinstance(st, ir.While) and isinstance(st.test, ir.Const) and st.test.value and not _breaks(st.body):
            return True
        if isinstance(st, ir.Assert) and isinstance(st.test, ir.Const) and not st.test.value:
            return True
    return False


def _breaks(stmts) -> bool:
    for st in stmts:
        if isinstance(st, ir.Break):
            return True
        if isinstance(st, ir.If) and (_breaks(st.body) or _breaks(st.orelse)):
            return True
    return False
