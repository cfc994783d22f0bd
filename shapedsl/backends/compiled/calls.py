"""Calls in the compiled path: how :class:`shapedsl.backends.compiled.compiler.FunctionCompiler` emits
a call of a built-in, a method, a random function, ``Part``/``CoordFrame``, a top-level user
function (bound statically with the interpreter's ``bind_args``; ``make_part``-like helpers
inlined) or any other callable value (the interpreter's ``call_value``).  Every fast path here
computes what the built-in's ``impl`` computes, in the same order, charging the same steps.
"""
from __future__ import annotations


from shapedsl.runtime import builtins as B
from shapedsl.frontend import names
from shapedsl import ir
from shapedsl import steps as STEPS
from shapedsl.runtime.interp import UserFunction, _Raised, bind_args
from shapedsl.ir import Scope
from shapedsl.backends.compiled.specialise import ListOf, is_shape
from shapedsl.runtime.state import is_frozen
from shapedsl.values import FIELDS, CoordFrame

_IMMUTABLE = (int, float, str, bool, type(None), CoordFrame, B.Builtin, B.Facade, UserFunction, range)


def _constant(value) -> bool:
    """A global or default that no call can change (a tuple only if its whole graph is frozen:
    a list inside it is restored per call, so it must be read afresh)."""
    return isinstance(value, _IMMUTABLE) or type(value) is tuple and is_frozen(value)

# built-ins whose impl, called with positional arguments only, is this Python function
# (then check_int on an int result where ``True``): the table's own ``direct`` (shapedsl.runtime.builtins)
_DIRECT = {b.name: b.direct for b in list(B.FUNCTIONS.values()) + list(B.MATH.attrs.values())
           if isinstance(b, B.Builtin) and b.direct is not None}

# random functions whose _rng_method, for positional arguments, is the generator's own method
# (choice after charging the sequence's length; randint/randrange then check_int)
_RANDOM_DIRECT = frozenset(f"random.{n}" for n in ("random", "uniform", "randint", "randrange", "choice", "gauss",
                                                    "normalvariate", "triangular", "betavariate", "expovariate",
                                                    "lognormvariate"))


# direct built-ins whose result is always a float (or they raise)
_FLOAT_RESULT = frozenset({"float"} | {f"math.{n}" for n in names.MATH_FLOAT_FUNCTIONS
                                        if n not in ("isclose", "isfinite", "isinf", "isnan")})
# random functions whose result is always a float
_RANDOM_FLOAT = frozenset(f"random.{n}" for n in ("random", "uniform", "gauss", "normalvariate", "triangular",
                                                   "betavariate", "expovariate", "lognormvariate"))


class _Arg:
    """A placeholder for argument ``i`` while binding a call statically."""
    __slots__ = ("i",)

    def __init__(self, i: int):
        self.i = i


class CallEmitter:
    """The call-emitting half of :class:`shapedsl.backends.compiled.compiler.FunctionCompiler` (a mixin)."""

    def e_Call(self, node):
        f = node.func
        if type(f) is ir.Attribute:
            fac = self.static_global(f.value)
            if isinstance(fac, B.Facade):
                return self.call_builtin(fac.attrs[f.attr], node)
            return self.call_method(f, node)
        target = None
        if type(f) is ir.Name:
            target = self.static_global(f) if f.scope is Scope.GLOBAL else (
                B.FUNCTIONS[f.id] if f.scope is Scope.BUILTIN else None)
        if isinstance(target, B.Builtin):
            return self.call_builtin(target, node)
        if isinstance(target, UserFunction) and target.env is None:
            return self.call_user(target, node)
        special = self.nested_spec.get(f.id) if type(f) is ir.Name and f.scope is Scope.LOCAL else None
        fv = self.ex(f)
        t = self.tmp()
        if not node.keywords:      # a nested function called with all its parameters: its entry
            vals = [self.ex(a) for a in node.args]
            if special is not None and len(vals) == len(special[1]) \
                    and all(k is None or self.kind(v) == k for v, k in zip(vals, special[1])):
                # the name's one binding is that def: its copy for arguments of these kinds
                if special[3] is not None and f.depth == 0:
                    return self.inline_nested(special[3], vals)
                self.emit(f"{t} = {special[0]}(rt{''.join(', ' + v for v in vals)})")
                self.mark(t, special[2])
                return t
            if type(f) is ir.Name and f.scope is Scope.LOCAL and f.id in self.direct:
                # its local holds the generated function itself, called with all its parameters
                self.emit(f"{t} = {self.direct[f.id]}(rt{''.join(', ' + v for v in vals)})")
                return t
            self.emit(f"if _type({fv}) is _CLOSURE and {fv}.arity == {len(vals)}: "
                      f"{t} = {fv}.entry(rt{''.join(', ' + v for v in vals)})")
            self.emit(f"else: {t} = rt.call_value({fv}, [{', '.join(vals)}], {{}}, {self.k(node.span)})")
            return t
        args, kwargs = self.arguments(node)
        self.emit(f"{t} = rt.call_value({fv}, {args}, {kwargs}, {self.k(node.span)})")
        return t

    def inlined(self, node):
        """The nested helper's def that call ``node`` is inlined as (see :meth:`e_Call`), when
        that is sure before its arguments are emitted (each a local name, a constant or a
        hoisted frame field of the kind the helper's copy assumes), else None."""
        f = node.func
        special = self.nested_spec.get(f.id) if type(f) is ir.Name and f.scope is Scope.LOCAL else None
        if special is None or special[3] is None or f.depth != 0 or node.keywords \
                or len(node.args) != len(special[1]):
            return None
        for a, k in zip(node.args, special[1]):
            if k is None:
                continue
            if type(a) is ir.Const:
                have = {float: "f", int: "i", str: "s"}.get(type(a.value))
            elif type(a) is ir.Name and a.scope is Scope.LOCAL and a.depth == 0:
                have = self.kind(self.local(a.id))
            else:
                have = "f" if self.scalar_node(a) and type(a) is ir.Attribute else None
            if have != k:
                return None
        return special[3]

    def inline_nested(self, d: ir.FunctionDef, vals: list) -> str:
        """A call of nested helper ``d`` (:func:`inlinable`), from the scope that defines it,
        with argument values ``vals``: its body inline, as its copy runs it (the depth check,
        the call's and the return statement's steps, the return's span, its expression with
        the parameters bound to ``vals``); the value needs no call depth (it makes no calls)."""
        ret = d.body[0]
        self.emit(f"if rt.depth >= {self.limits.call_depth}: raise _LE('call_depth', "
                  f"{self.k(f'more than {self.limits.call_depth} nested calls')})")
        self.charge_step(STEPS.CALL_RETURN)   # the call and its return, no span between
        self.emit(f"rt.span = {self.k(ret.span)}")
        saved = (self.bound, self.assigned, {p.name: self.names.get(p.name) for p in d.params})
        self.outer.append(frozenset(self.bound))   # the helper's scope one up: this one, now
        self.bound, self.assigned = {p.name for p in d.params}, set()
        self.names.update({p.name: v for p, v in zip(d.params, vals)})
        try:
            return self.ex(ret.value)
        finally:
            self.outer.pop()
            self.bound, self.assigned = saved[0], saved[1]
            for name, py in saved[2].items():
                if py is None:
                    del self.names[name]
                else:
                    self.names[name] = py

    def arguments(self, node) -> tuple[str, str]:
        args = [self.ex(a) for a in node.args]
        kws = [(self.k(kw.name), self.ex(kw.value)) for kw in node.keywords]
        return "[" + ", ".join(args) + "]", "{" + ", ".join(f"{k}: {v}" for k, v in kws) + "}"

    def call_method(self, f, node):
        recv = self.ex(f.value)
        m, fv, attr = self.tmp(), self.tmp(), self.k(f.attr)
        is_append = f.attr == "append" and len(node.args) == 1 and not node.keywords
        list_impl = B.METHODS[list].get(f.attr)
        if list_impl is not None:
            self.emit(f"if _type({recv}) is _list: {m} = {self.k(list_impl)}")
            self.emit(f"else: {m} = _method({recv}, {attr})")
        else:
            self.emit(f"{m} = _method({recv}, {attr})")
        self.emit(f"if {m} is None: {fv} = rt._getattr({recv}, {attr}, {self.k(f.span)})")
        t = self.tmp()
        sp = self.k(node.span)
        if is_append:
            a = self.ex(node.args[0])
            if recv in self.lists and type(f.value) is ir.Name:    # a sealed local list: a binding
                self.site(recv, ListOf(self.kind(a)) if is_shape(self.kind(a)) else None)
            self.emit(f"if {m} is _APPEND and _len({recv}) < {self.limits.list_length}:")
            self.emit(f"    {recv}.append({a})")
            self.emit("    rt.cells += 1")
            self.emit(f"    {t} = None")
            self.emit(f"elif {m} is not None: {t} = rt.call_method({m}, {recv}, {attr}, [{a}], {{}}, {sp})")
            self.emit(f"else: {t} = rt.call_value({fv}, [{a}], {{}}, {sp})")
            return t
        args, kwargs = self.arguments(node)
        self.emit(f"if {m} is not None: {t} = rt.call_method({m}, {recv}, {attr}, {args}, {kwargs}, {sp})")
        self.emit(f"else: {t} = rt.call_value({fv}, {args}, {kwargs}, {sp})")
        return t

    def call_builtin(self, fn: B.Builtin, node):
        t = self.tmp()
        if fn.name in ("Part", "CoordFrame"):
            return self.call_box(fn, node)
        direct = _DIRECT.get(fn.name)
        if direct is not None and not node.keywords and (fn.name != "enumerate" or len(node.args) == 1):
            pyfn, checked = direct
            args = [self.ex(a) for a in node.args]
            self.raising(f"{t} = {self.k(pyfn)}({', '.join(args)})", node.span)
            if fn.name in _FLOAT_RESULT or (fn.name == "abs" and len(args) == 1 and self.kind(args[0]) == "f"):
                self.floats.add(t)
            elif checked:
                self.emit(f"if _type({t}) is _int and not {self.lo} <= {t} < {self.hi}: _check_int({t}, _L)")
            if fn.name == "range":
                self.ranges.add(t)
            elif fn.name == "enumerate" and self.item_kind(args[0]) is not None:
                self.iters[t] = ("i", self.item_kind(args[0]))     # (index, item) tuples
            elif fn.name in ("len", "int") or (fn.name == "round" and len(args) == 1):
                self.ints.add(t)
            return t
        if fn.name in _RANDOM_DIRECT and not node.keywords and (fn.name != "random.choice" or len(node.args) == 1):
            return self.call_random(fn, node, t)
        if fn.name in ("min", "max") and len(node.args) == 1 and not node.keywords \
                and type(node.args[0]) is ir.Comprehension and node.args[0].kind is ir.CompKind.GEN:
            items = self.e_Comprehension(node.args[0], collect=True)    # what _minmax's list() makes
            return self.minmax_list(fn, items, node, t)
        if fn.name in ("min", "max") and len(node.args) == 1 and not node.keywords:
            items = self.ex(node.args[0])
            listof = self.kind(items)
            if type(listof) is ListOf and listof.item in ("f", "i"):
                self.emit(f"_n = rt.steps + _len({items})")     # iterate's charge for a list
                self.emit("rt.steps = _n")
                self.emit("if _n >= rt.next_check: rt._check_budget()")
                return self.minmax_list(fn, items, node, t)
            self.raising(f"{t} = {self.k(fn)}.impl(rt, [{items}], {{}})", node.span)
            self.emit(f"if _type({t}) in _ALLOC: rt.alloc({t})")
            return t
        if fn.name in ("min", "max") and len(node.args) >= 2 and not node.keywords:
            args = [self.ex(a) for a in node.args]         # what _minmax does with 2+ arguments
            self.charge_step(len(args))
            if all(self.kind(a) == "f" for a in args):
                self.raising(f"{t} = {self.k(min if fn.name == 'min' else max)}({', '.join(args)})", node.span)
                self.floats.add(t)
                return t
            for a in args:
                self.emit(f"if _type({a}) in _CONT: rt.deep_check({a})")
            self.raising(f"{t} = {self.k(min if fn.name == 'min' else max)}({', '.join(args)})", node.span)
            self.emit(f"if _type({t}) in _ALLOC: rt.alloc({t})")
            return t
        args, kwargs = self.arguments(node)
        self.raising(f"{t} = {self.k(fn)}.impl(rt, {args}, {kwargs})", node.span)
        self.emit(f"if _type({t}) in _ALLOC: rt.alloc({t})")
        return t

    def minmax_list(self, fn: B.Builtin, items: str, node, t: str) -> str:
        """``min(items)`` / ``max(items)`` of a list whose items ``_minmax`` has charged: the
        deep check of each item (none needed for a list of numbers or strs), CPython's own
        min or max, the allocation check of its result."""
        listof = self.kind(items)
        known = listof.item if type(listof) is ListOf else None
        if known is None:
            self.emit(f"for _v in {items}:")
            self.emit("    if _type(_v) in _CONT: rt.deep_check(_v)")
        self.raising(f"{t} = {self.k(min if fn.name == 'min' else max)}({items})", node.span)
        if known in ("f", "i"):
            self.mark(t, known)
        else:
            self.emit(f"if _type({t}) in _ALLOC: rt.alloc({t})")
        return t

    def call_random(self, fn: B.Builtin, node, t: str) -> str:
        """``random.<name>(positional args)`` on the run's generator, as ``_rng_method`` does it:
        no generator (a call without a seed) takes the built-in's own path, which raises."""
        args = [self.ex(a) for a in node.args]
        g = self.tmp()
        self.emit(f"{g} = rt._rng")
        self.emit(f"if {g} is _UNSEEDED: {g} = rt.rng")
        self.emit(f"if {g} is None:")
        with self.block():
            self.raising(f"{t} = {self.k(fn)}.impl(rt, [{', '.join(args)}], {{}})", node.span)
        self.emit("else:")
        with self.block():
            method = fn.name.split(".")[1]
            if method == "choice":
                self.emit(f"_c = _len({args[0]}) if _hasattr({args[0]}, '__len__') else 1")
                self.emit("_n = rt.steps + _c")
                self.emit("rt.steps = _n")
                self.emit("if _n >= rt.next_check: rt._check_budget()")
            self.raising(f"{t} = {g}.{method}({', '.join(args)})", node.span)
            if method in ("randint", "randrange"):
                self.emit(f"if not {self.lo} <= {t} < {self.hi}: _check_int({t}, _L)")
                self.ints.add(t)
        if method == "choice":
            common = self.item_kind(args[0])    # a display: the chosen item has their common kind
            if common in ("f", "s"):
                self.mark(t, common)
                if common == "s":            # what rt.alloc charges for a str
                    mc = self.limits.memory_cells
                    self.emit(f"rt.cells += (_len({t}) >> 3) + 1")
                    self.emit(f"if rt.cells > {mc}: raise _LE('memory_cells', "
                              f"{self.k(f'more than {mc} cells allocated in one call')})")
                return t
            self.emit(f"if _type({t}) in _ALLOC: rt.alloc({t})")
        elif fn.name in _RANDOM_FLOAT:
            self.floats.add(t)
        return t

    def call_box(self, fn: B.Builtin, node):
        """Part(...) and CoordFrame(...): the binding is known from the call's shape, so it is
        done once here with the built-in's own ``_bind_box``."""
        vals = [self.ex(a) for a in node.args] + [self.ex(kw.value) for kw in node.keywords]
        t = self.tmp()
        extra = ("name",) if fn.name == "Part" else ()
        try:
            bound = B._bind_box(fn.name, list(range(len(node.args))),
                                {kw.name: len(node.args) + j for j, kw in enumerate(node.keywords)}, extra)
        except TypeError as exc:
            self.emit(f"raise _Raised('TypeError', {self.k(str(exc))}, {self.k(node.span)})")
            return "None"
        fields = ", ".join(vals[bound[k]] for k in FIELDS)
        if fn.name == "Part":
            name = vals[bound["name"]] if "name" in bound else "None"
            self.emit("_n = rt.parts + 1")
            self.emit("rt.parts = _n")
            self.emit(f"if _n > {self.limits.parts}: raise _LE('parts', {self.k(f'more than {self.limits.parts} parts')})")
            self.emit(f"{t} = _new_part({fields}, {name}, rt.origin{self.part_floats([vals[bound[k]] for k in FIELDS], name)})")
        else:
            self.emit(f"{t} = _new_frame({fields})")
        return t

    def part_floats(self, fields: list, name: str) -> str:
        """``_new_part``'s last argument: ``, True`` where the fields are known floats and the
        name None or a str (the part may be marked valid), else nothing."""
        if all(self.kind(f) == "f" for f in fields) and (name == "None" or self.kind(name) == "s"):
            return ", True"
        return ""

    def call_user(self, target: UserFunction, node):
        """A call of a top-level function, bound here with the interpreter's own ``bind_args``."""
        vals = [self.ex(a) for a in node.args] + [self.ex(kw.value) for kw in node.keywords]
        n = len(node.args)
        try:
            bound = bind_args(target, [_Arg(i) for i in range(n)],
                              {kw.name: _Arg(n + j) for j, kw in enumerate(node.keywords)}, node.span)
        except _Raised as exc:
            self.emit(f"raise _Raised('TypeError', {self.k(exc.message)}, {self.k(node.span)})")
            return "None"
        params = target.defn.params
        n_required = len(params) - len(target.defaults)
        args = []
        for i, p in enumerate(params):
            v = bound[p.name]
            if isinstance(v, _Arg):
                args.append(vals[v.i])
            elif _constant(v):
                args.append(self.k(v))
            else:                                  # a list or dict default: restored per call
                args.append(f"{self.k(target)}.defaults[{i - n_required}]")
        t = self.tmp()
        shim = part_shim(target)
        if shim is not None:       # make_part and its like: the callee's few steps, inline
            fields, name, span = shim
            self.emit(f"if rt.depth >= {self.limits.call_depth}: raise _LE('call_depth', "
                      f"{self.k(f'more than {self.limits.call_depth} nested calls')})")
            self.charge_step(2)    # the call and its return statement, with no span between
            self.emit(f"rt.span = {self.k(span)}")
            self.emit("_n = rt.parts + 1")
            self.emit("rt.parts = _n")
            self.emit(f"if _n > {self.limits.parts}: raise _LE('parts', {self.k(f'more than {self.limits.parts} parts')})")
            floats = self.part_floats([args[i] for i in fields], "None" if name is None else args[name])
            self.emit(f"{t} = _new_part({', '.join(args[i] for i in fields)}, "
                      f"{'None' if name is None else args[name]}, rt.origin{floats})")
            return t
        self.emit(f"{t} = {self.callee(target)}(rt{''.join(', ' + a for a in args)})")
        return t


# what an inlined helper's returned expression may contain: nothing that calls, makes a scope
# or needs the call depth
_INLINE = (ir.Name, ir.Const, ir.BinOp, ir.UnaryOp, ir.Attribute, ir.IfExp, ir.Compare, ir.BoolOp)


def inlinable(d: ir.FunctionDef) -> bool:
    """Whether nested function ``d`` is only ``return <expression>`` of names, constants,
    attributes and operators (no call, comprehension or subscript): its calls can be inlined."""
    if len(d.body) != 1 or type(d.body[0]) is not ir.Return or d.body[0].value is None:
        return False
    return all(type(n) in _INLINE for n in ir.walk(d.body[0].value))


def part_shim(fn: UserFunction):
    """For a helper whose body is only ``return Part(p, q, ...)`` of its own parameters (the
    prelude's make_part): the parameter index of each Part field, of the name (or None) and
    the return statement's span; None for any other function."""
    d = fn.defn
    if fn.is_library or len(d.body) != 1 or type(d.body[0]) is not ir.Return:
        return None
    call = d.body[0].value
    if type(call) is not ir.Call or type(call.func) is not ir.Name or call.func.scope is not Scope.BUILTIN \
            or call.func.id != "Part":
        return None
    index = {p.name: i for i, p in enumerate(d.params)}
    names = list(call.args) + [kw.value for kw in call.keywords]
    if not all(type(a) is ir.Name and a.scope is Scope.LOCAL and a.depth == 0 and a.id in index for a in names):
        return None
    try:
        bound = B._bind_box("Part", list(range(len(call.args))),
                            {kw.name: len(call.args) + j for j, kw in enumerate(call.keywords)}, ("name",))
    except TypeError:
        return None
    fields = tuple(index[names[bound[k]].id] for k in FIELDS)
    return fields, (index[names[bound["name"]].id] if "name" in bound else None), d.body[0].span


