"""The specialised entry of the compiled path (:class:`shapedsl.backends.compiled.compiler.FunctionCompiler`'s
kind tracking, a mixin).

A top-level function with float, int, str or frame parameters is emitted twice: the generic
``_entry`` and ``_spec``, which assumes every such parameter holds exactly that type (a frame:
a CoordFrame of floats).  ``_entry`` starts with that test and calls ``_spec`` when it holds;
the fast lane (``shapedsl.backends.compiled.callplan``) calls ``_spec`` itself when its own argument checks prove
it.  Knowing kinds ("f" float, "i" int, "s" str, a tuple's item kinds, a sealed list's item
kind: :class:`ListOf`) lets the emitter drop type guards, int64 checks on float results,
container walks of scalars and the formatting dispatch of f-strings, call CPython's min/max on
lists of numbers, and mark parts made of floats valid at creation; it never changes what is
computed or charged.

The kinds of locals are read from the one type inference, :func:`shapedsl.analysis.typeinfer.infer_specialised`
seeded with the parameters' types (:func:`spec_kinds`); the emitter's own tracking only covers
the values of one emission (temporaries, fresh displays, the hoisted frame's fields) and checks
that every binding of an assumed local produces its kind.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from shapedsl import ir
from shapedsl.analysis.lattice import BOOL, CODES, PYTHON_TYPES
from shapedsl.analysis.typeinfer import (
    FLOAT, FLOAT_FRAME, INT, NEVER, STR, UNKNOWN, Type, infer_module, infer_specialised, join)
from shapedsl.runtime.interp import UserFunction
from shapedsl.ir import Scope, T
from shapedsl.values import FIELDS, CoordFrame


class Unsupported(Exception):
    """The generator does not translate this construct; the function runs on the interpreter."""


@dataclass(frozen=True)
class ListOf:
    """The kind of a list whose every item has kind ``item`` ("f", "i" or "s"): a fresh list
    display or list comprehension of such items, or a local list that is sealed
    (:func:`sealed_lists`) and only ever bound to such lists and appended such items."""
    item: object               # "f", "i", "s", a tuple of such kinds (a tuple's items), or None


EMPTY_LIST = ListOf(None)      # a binding of ``[]``: a list of any item kind


def is_shape(kind) -> bool:
    """Whether ``kind`` is one a sealed list's items, a tuple's items or a local can have:
    "f", "i", "s", or a tuple of such kinds (nested tuples too)."""
    return kind in ("f", "i", "s") or (type(kind) is tuple and all(is_shape(k) for k in kind))


def common_list(items: list) -> Optional[ListOf]:
    """The kind of a fresh list of items of kinds ``items``: ``ListOf`` their common kind,
    :data:`EMPTY_LIST` when there are none, None when they differ or are unknown."""
    if not items:
        return EMPTY_LIST
    return ListOf(items[0]) if is_shape(items[0]) and items.count(items[0]) == len(items) else None


def spec_types(fn: UserFunction) -> Optional[tuple]:
    """What the specialised entry of ``fn`` assumes, per parameter: float for a float parameter
    (declared, or with a float default), int and str for declared ones, CoordFrame (of float
    fields) for the frame parameter, else None (no assumption); None when no parameter has one."""
    n_required = len(fn.defn.params) - len(fn.defaults)
    out = []
    for i, p in enumerate(fn.defn.params):
        default = fn.defaults[i - n_required] if i >= n_required else None
        if p.type is T.FRAME and i == 0:
            out.append(CoordFrame)
        elif p.type is T.FLOAT or (p.type is T.ANY and type(default) is float):
            out.append(float)
        elif p.type is T.INT:
            out.append(int)
        elif p.type is T.STR:
            out.append(str)
        else:
            out.append(None)
    return tuple(out) if any(t is not None for t in out) else None


_MAX_EMISSIONS = 8
# the declared parameter types a specialised entry is compiled for, and the kinds it keeps
# (lattice's codes of float, int and str: a bool local gets no kind)
_SEED = {**{py: t for t, py in PYTHON_TYPES.items() if t is not BOOL}, CoordFrame: FLOAT_FRAME}
_KIND = {t: code for t, code in CODES.items() if t is not BOOL}


def _shape(t: Type):
    """The kind for infer's type ``t``: "f", "i", "s", a tuple of kinds for a tuple of such
    types (see :func:`is_shape`), or None."""
    if t in _KIND:
        return _KIND[t]
    if t.kind == "tuple" and t.args:
        items = tuple(_shape(a) for a in t.args)
        return items if None not in items else None
    return None


def spec_kinds(fn: UserFunction, spec: tuple) -> tuple[dict, bool]:
    """:func:`spec_analysis` without the nested functions' signatures."""
    return spec_analysis(fn, spec)[:2]


def spec_analysis(fn: UserFunction, spec: tuple) -> tuple[dict, bool, dict]:
    """What ``_spec`` of top-level ``fn`` knows, from :func:`shapedsl.analysis.typeinfer.infer_specialised`
    seeded with ``spec`` (:func:`spec_types`; a parameter with no assumption is unknown):
    ``({name: "f" | "i" | "s" | ListOf}, hoist)`` for every name whose every binding, in the
    function and in any comprehension or nested function (they share the generated code's local
    names), infer types exactly float, int (never bool) or str, and ``ListOf(item)`` for a
    sealed list (:func:`sealed_lists`) infer types a list of such items; ``hoist``: the frame
    parameter is never rebound (its fields can be read once, at entry); and
    :func:`nested_signatures`."""
    state = fn.module
    if state.types is None:                   # a module not loaded through Library
        state.types = infer_module(state.module)
    d = fn.defn
    ft = infer_specialised(d, state.types, {p.name: _SEED.get(t, UNKNOWN) for p, t in zip(d.params, spec)})
    bound: dict[str, Type] = {p.name: ft.variables.get(p.name, UNKNOWN) for p in d.params}
    nested = rebound_nested(d)                # inferred per call, not here: nothing known
    bound.update(dict.fromkeys(nested, UNKNOWN))
    rebound = set(nested)
    for node in ir.walk(d.body):
        for target in _targets(node):
            for name in ir.target_names(target):
                bound[name.id] = join(bound.get(name.id, NEVER), ft.of(name))
                rebound.add(name.id)
    kinds = {name: _shape(t) for name, t in bound.items() if _shape(t) is not None}
    for name in sealed_lists(d) - nested:     # infer's list type counts the appends too
        t = ft.variables.get(name, UNKNOWN)
        if t.kind == "list" and _shape(t.args[0]) is not None:
            kinds[name] = ListOf(_shape(t.args[0]))
    frame = d.params[0].name if spec[0] is CoordFrame else None
    return kinds, frame is not None and frame not in rebound and bound[frame] == FLOAT_FRAME, nested_signatures(d, ft)


def nested_signatures(d: ir.FunctionDef, ft) -> dict:
    """Per nested function of ``d`` that ``_spec`` also emits specialised (the id of its
    FunctionDef): the kind ("f", "i", "s" or None) infer gives each parameter at every call of
    it by name.  Only for a helper bound by its def alone (so every local name that calls it
    calls that def's function), without defaults, defining no function itself, rebinding no
    parameter, called somewhere with all its arguments by position; a call site takes the
    specialised copy only where the emitted arguments have these kinds."""
    nodes, count, calls = _helper_uses(d)
    out = {}
    for g in nodes:
        if not isinstance(g, ir.FunctionDef) or g is d or count.get(g.name) != 1:
            continue
        inner = list(ir.walk(g.body))
        if any(p.default is not None for p in g.params) or any(isinstance(n, ir.FunctionDef) for n in inner):
            continue
        sites = [args for args in calls.get(g.name, ()) if len(args) == len(g.params)]
        rebound = {t.id for n in inner for x in _targets(n) for t in ir.target_names(x)}
        sig = []
        for i, p in enumerate(g.params):
            t = NEVER
            for args in sites:
                t = join(t, ft.of(args[i]))
            sig.append(_KIND.get(t) if p.name not in rebound else None)
        if sites and any(sig):
            out[id(g)] = tuple(sig)
    return out


# built-ins that only read a list passed as their one positional argument (or, zip, any)
_READERS = frozenset(("len", "min", "max", "sum", "sorted", "enumerate", "list", "tuple", "zip", "any", "all"))


def sealed_lists(d: ir.FunctionDef) -> set:
    """The local names of ``d`` (and of the comprehensions and nested functions in it, which
    share the generated code's local names) that no list can escape through: every read of
    such a name indexes it (``xs[i]``, never as an assignment target), iterates it (``for``,
    a comprehension), appends one item to it (``xs.append(v)``) or is an argument of a reading
    built-in (:data:`_READERS`).  No other code can then hold the list, so its items are what
    its bindings and appends put there (``specialise``'s soundness check sees all of those)."""
    nodes = list(ir.walk(d))
    stored = {id(t) for n in nodes for t in _targets(n) for t in _subscripts(t)}
    allowed, names = set(), set()
    for n in nodes:
        if type(n) is ir.Subscript and id(n) not in stored and type(n.value) is ir.Name:
            allowed.add(id(n.value))
        elif type(n) in (ir.For, ir.CompFor) and type(n.iter) is ir.Name:
            allowed.add(id(n.iter))
        elif type(n) is ir.Call and not n.keywords:
            f = n.func
            if type(f) is ir.Attribute and f.attr == "append" and type(f.value) is ir.Name and len(n.args) == 1:
                allowed.add(id(f.value))
            elif type(f) is ir.Name and f.scope is Scope.BUILTIN and f.id in _READERS:
                allowed.update(id(a) for a in n.args if type(a) is ir.Name)
        for t in _targets(n):
            allowed.update(id(x) for x in ir.target_names(t))
        if type(n) is ir.Name and n.scope is Scope.LOCAL:
            names.add(n.id)
    escaped = {n.id for n in nodes if type(n) is ir.Name and n.scope is Scope.LOCAL and id(n) not in allowed}
    return names - escaped


def rebound_nested(d: ir.FunctionDef) -> set:
    """The names nested functions of ``d`` bind (their parameters, locals and own names)."""
    out = set()
    for node in ir.walk(d.body):
        if isinstance(node, ir.FunctionDef):
            out.update((node.name, *(p.name for p in node.params), *node.locals))
    return out


def _helper_uses(d: ir.FunctionDef) -> tuple[list, dict, dict]:
    """``(nodes, count, calls)`` of top-level ``d``: its IR nodes, how many bindings each local
    name has (targets, parameters, nested defs), and per name the argument tuples of its calls
    by position only (no keywords), in the function and everything nested in it."""
    nodes = list(ir.walk(d))
    count: dict[str, int] = {}
    for n in nodes:
        names = [t.id for x in _targets(n) for t in ir.target_names(x)]
        if isinstance(n, ir.FunctionDef):
            names += [p.name for p in n.params] + ([n.name] if n is not d else [])
        for name in names:
            count[name] = count.get(name, 0) + 1
    calls: dict[str, list] = {}
    for n in nodes:
        if type(n) is ir.Call and type(n.func) is ir.Name and n.func.scope is Scope.LOCAL and not n.keywords:
            calls.setdefault(n.func.id, []).append(n.args)
    return nodes, count, calls


def direct_helpers(d: ir.FunctionDef) -> dict:
    """The nested functions of top-level ``d`` whose value nothing but a call ever sees (the
    name of each -> the name of its generated Python function): bound by their def alone, without defaults, and every
    read of the name calls it with all its parameters by position.  Their local can hold the
    generated Python function itself, and every call call it, without a UserFunction closure."""
    nodes, count, _ = _helper_uses(d)
    called = {id(n.func) for n in nodes if type(n) is ir.Call and type(n.func) is ir.Name and not n.keywords}
    arity = {g.name: len(g.params) for g in nodes if isinstance(g, ir.FunctionDef) and g is not d}
    seen = {n.id for n in nodes if type(n) is ir.Name and n.scope is Scope.LOCAL and id(n) not in called}
    calls_ok = {}
    for n in nodes:
        if type(n) is ir.Call and id(n.func) in called and n.func.scope is Scope.LOCAL and n.func.id in arity:
            calls_ok[n.func.id] = calls_ok.get(n.func.id, True) and len(n.args) == arity[n.func.id]
    out = {}
    for g in nodes:
        if isinstance(g, ir.FunctionDef) and g is not d and count.get(g.name) == 1 and g.name not in seen \
                and calls_ok.get(g.name, True) and all(p.default is None for p in g.params):
            out[g.name] = f"_d{len(out)}"
    return out


def _subscripts(target) -> list:
    """The subscripts a binding target stores into."""
    if type(target) is ir.Subscript:
        return [target]
    if type(target) is ir.TupleTarget:
        return [s for t in target.elts for s in _subscripts(t)]
    return []


def _targets(node) -> tuple:
    """The binding targets of IR node ``node`` (a statement or a comprehension)."""
    if isinstance(node, ir.Assign):
        return tuple(node.targets)
    if isinstance(node, (ir.AugAssign, ir.For)):
        return (node.target,)
    if isinstance(node, ir.Comprehension):
        return tuple(g.target for g in node.generators)
    return ()


class SpecialisingEmitter:
    """The two emissions of a top-level function and the kinds of its values (a mixin of
    :class:`shapedsl.backends.compiled.compiler.FunctionCompiler`)."""

    def compile(self) -> str:
        """The generic entry ``_entry``; for a function with float or frame parameters also a
        specialised one, ``_spec``, which ``_entry`` calls when every parameter holds exactly the
        type :func:`spec_types` names (see :meth:`specialise`)."""
        generic = self.emit_pass("_entry", None, {}, False)
        spec = spec_types(self.fn)
        special = self.specialise(spec) if spec is not None else None
        if special is None:
            return "\n".join(generic) + "\n"
        params = [self.local(p.name) for p in self.fn.defn.params]
        conds = []
        for py, t in zip(params, spec):
            if t in (float, int, str):
                conds.append(f"_type({py}) is _{t.__name__}")
            elif t is CoordFrame:
                conds.append(f"_type({py}) is _CF")
                conds += [f"_type({py}.{f}) is _float" for f in FIELDS]
        args = "".join(", " + py for py in params)
        generic[1:1] = [f"    if {' and '.join(conds)}: return _spec(rt{args})"]
        return "\n".join(special + generic) + "\n"

    def specialise(self, spec: tuple) -> Optional[list]:
        """The lines of ``_spec``: the function again, knowing the parameters' types.  The kinds
        of its locals are :mod:`shapedsl.analysis.typeinfer`'s (:func:`spec_kinds`), and the fields of a
        frame parameter that is never rebound are read once, at entry.  The soundness check:
        every binding of an assumed local must produce its kind in the emitted code.  Where the
        emitter cannot see what infer saw (an item of a local list, a nested helper's result),
        that local loses its kind and the function is emitted again (kinds only ever shrink,
        so this ends); no ``_spec`` when the bound is reached."""
        try:
            kinds, hoist, nested = spec_analysis(self.fn, spec)
        except RecursionError:                 # an expression nested too deep for infer
            return None
        kinds = {self.local(name): k for name, k in kinds.items()}
        for _ in range(_MAX_EMISSIONS):
            lines = self.emit_pass("_spec", spec, kinds, hoist, nested)
            unseen = {py for py, k in kinds.items() if any(site != k and not (site == EMPTY_LIST and type(k) is ListOf)
                                                           for site in self.sites.get(py, ()))}
            if hoist and len(self.sites.get(self.frame_py, ())) != 1:
                return None                    # a rebinding spec_kinds missed (never expected)
            if not unseen:
                return lines
            kinds = {py: k for py, k in kinds.items() if py not in unseen}
        return None

    def emit_pass(self, name: str, spec: Optional[tuple], kinds: dict, hoist: bool, nested=None) -> list:
        """One emission of the top-level function as ``def name``; ``kinds``: locals known to
        hold a float ("f"), an int ("i"), a str ("s"), a tuple of such (a tuple of their kinds)
        or a sealed list of such (:class:`ListOf`) whenever they are bound; ``nested``: the
        nested functions to emit specialised too (:func:`nested_signatures`)."""
        self.lines, self.ind, self.spec, self.sites = [], 0, spec, {}
        self.nested_sigs, self.nested_spec, self.ret_kinds = nested or {}, {}, []
        self.floats = {py for py, k in kinds.items() if k == "f"}
        self.strs = {py for py, k in kinds.items() if k == "s"}
        self.ints = {py for py, k in kinds.items() if k == "i"}
        self.ranges, self.iters, self.comp_items = set(), {}, []
        self.seqs = {py: k for py, k in kinds.items() if type(k) is tuple}
        self.lists = {py: k for py, k in kinds.items() if type(k) is ListOf}
        self.frame_py = self.local(self.fn.defn.params[0].name) if hoist else None
        self.hoisted = set()
        if hoist:
            self.floats.update(f"_hf_{f}" for f in FIELDS)
        self.function(self.fn.defn, name, self.fn.is_library, top=True)
        return self.lines

    def site(self, py: str, kind) -> None:
        """An assignment of local ``py`` (parameters included) with a value of ``kind``, or an
        append to it of an item of kind ``ListOf(item)``: only "f", "i", "s" and lists of them
        count (a display's item kinds are not kept, a local's list may change)."""
        self.sites.setdefault(py, []).append(kind if is_shape(kind) or type(kind) is ListOf else None)

    def kind(self, v: str):
        """What expression ``v`` is known to hold: "f" a float, "i" an int, "s" a str, a tuple
        of item kinds (a tuple), a :class:`ListOf` (a list), or None."""
        if v in self.floats or type(self.known.get(v)) is float:
            return "f"
        if v in self.ints or type(self.known.get(v)) is int:
            return "i"
        if v in self.strs or (v.startswith("_k") and type(self.ns.get(v)) is str):
            return "s"
        shape = self.seqs.get(v)
        return self.lists.get(v) if shape is None else shape

    def scalar_node(self, node) -> bool:
        """Whether IR name or attribute ``node`` is known to hold a number or a str (a local of
        such a kind, a constant global, a field of the hoisted frame): ``segments``."""
        if type(node) is ir.Name:
            if node.scope is Scope.LOCAL:
                return self.kind(self.local(node.id)) in ("f", "i", "s")
            return node.scope is Scope.GLOBAL and type(self.globals.get(node.id)) in (int, float, str)
        return (self.frame_py is not None and node.attr in FIELDS and type(node.value) is ir.Name
                and node.value.scope is Scope.LOCAL and self.local(node.value.id) == self.frame_py)

    def mark(self, t: str, kind) -> None:
        """Record that ``t`` holds a value of ``kind`` (see :meth:`kind`)."""
        if kind == "f":
            self.floats.add(t)
        elif kind == "i":
            self.ints.add(t)
        elif kind == "s":
            self.strs.add(t)
        elif type(kind) is tuple:
            self.seqs[t] = kind
        elif type(kind) is ListOf:
            self.lists[t] = kind
