"""The compiled path: Python source generated from the checked IR, one function at a time.

The tree-walking interpreter (``shapedsl.runtime.interp``) stays the specification; this module turns a
top-level :class:`~shapedsl.runtime.interp.UserFunction` into a Python function that does exactly what
the interpreter does, in the same order, at CPython speed:

* every operation that can fail is its own statement inside ``try`` (free in CPython 3.11 until
  something raises), and a failure becomes the interpreter's ``_Raised`` with the span of the
  node the interpreter would name, via the interpreter's own ``_pyerr``;
* the step budget, the statement span, call depth, allocation cells, the part count and the
  int64 bound are charged and checked where the interpreter charges and checks them, so the
  same limit fires at the same statement;
* anything else calls the interpreter's own helpers (``apply``, ``call_method``, ``subscript``,
  ``unpack``, ``format_value``, ``user_exception``, the built-ins' ``impl``) on the running
  :class:`~shapedsl.backends.compiled.runtime.CompiledRuntime`, so each rule has one definition;
* only numbers and arithmetic on ``int``/``float`` operands take inline fast paths, and those
  compute what the general path computes; a function with typed parameters also gets a
  specialised entry that knows its values' kinds (``shapedsl.backends.compiled.specialise``).

Statements and names are here; operators in ``operators``, calls in ``calls``,
comprehensions in ``comprehensions``, static step costs in ``segments``.

The generated source never contains user text: locals are ``_l<n>``, every constant, name and
span lives in the function's namespace (``_k<n>``), and that namespace has empty
``__builtins__``.  A node kind the generator does not know raises :class:`Unsupported`, and the
function runs on the interpreter instead (``CompiledRuntime.fallbacks`` says why).
"""
from __future__ import annotations

from contextlib import contextmanager
from typing import Optional

from shapedsl.runtime import builtins as B
from shapedsl import ir
from shapedsl.runtime.interp import UserFunction
from shapedsl.ir import Scope
from shapedsl.limits import Limits
from shapedsl.backends.compiled.calls import CallEmitter, _constant, inlinable
from shapedsl.backends.compiled.comprehensions import ComprehensionEmitter
from shapedsl.backends.compiled.operators import OperatorEmitter
from shapedsl.backends.compiled.specialise import (
    ListOf, SpecialisingEmitter, Unsupported, common_list, direct_helpers)
from shapedsl.backends.compiled.segments import SegmentEmitter
from shapedsl.values import FIELDS

_FRAME_ATTRS = frozenset(FIELDS + ("dimensions", "position"))


class FunctionCompiler(SegmentEmitter, SpecialisingEmitter, OperatorEmitter, CallEmitter, ComprehensionEmitter):
    """Generates the source of one top-level function; ``ns`` is its namespace."""

    def __init__(self, fn: UserFunction, limits: Limits, ns: dict, callee):
        self.fn, self.limits, self.ns, self.callee = fn, limits, ns, callee
        self.globals = fn.module.globals
        self.lines: list[str] = []
        self.ind = 1
        self.n_tmp = 0
        self.n_names = 0                     # locals named so far (_l<n>)
        self.consts: dict = {}
        self.names: dict[str, str] = {}
        self.bound: set[str] = set()
        self.outer: list = []                # per enclosing scope: its names bound when this one was made
        self.loops: list = []            # per enclosing loop: the flag a `break` sets, or None
        self.assigned: set[str] = set()      # names the function being generated assigns
        self.rets: list = []                 # (name, is_library) of the functions being generated
        self.known: dict[str, object] = {}   # expression -> its value, for numeric constants
        self.floats: set[str] = set()        # expressions that can only hold a float
        self.strs: set[str] = set()          # ... a str
        self.ints: set[str] = set()          # ... an int (never a bool)
        self.ranges: set[str] = set()        # ... a range (its items are ints)
        self.seqs: dict[str, tuple] = {}     # tuples (displays, tuple locals): the kind of each item
        self.iters: dict[str, object] = {}   # enumerate objects: the kind of their items
        self.lists: dict[str, object] = {}   # lists whose items have one kind (specialise.ListOf)
        self.comp_items: list = []           # the item kinds a list comprehension appends
        self.ret_kinds: list = []            # per function being generated: its returns' kinds
        self.nested_sigs: dict = {}          # nested functions to specialise (specialise.nested_signatures)
        self.direct = direct_helpers(fn.defn)  # nested functions called directly (no closure value)
        self.nested_spec: dict = {}          # their name -> (specialised copy, parameter kinds,
        #                                      return kind, the def when calls inline it: inline_nested)
        self.lo, self.hi = -(1 << (limits.int_bits - 1)), 1 << (limits.int_bits - 1)
        self.precharged = False              # emitting a segment whose steps are charged (stmts)
        # the specialised entry (see compile): per parameter of the top-level function, the
        # type the dispatch proved (float, CoordFrame with float fields) or None
        self.spec: Optional[tuple] = None
        self.sites: dict[str, list] = {}     # local -> per binding: its kind ("f", "i", "s", None)
        self.frame_py: Optional[str] = None  # the frame parameter's local, when its fields are hoisted
        self.hoisted: set[str] = set()       # frame fields read through the hoisted locals

    # ------------------------------------------------------------ emission
    def emit(self, text: str) -> None:
        if self.ind > 90:
            raise Unsupported("statements nested too deep for the generated code")
        self.lines.append("    " * self.ind + text)

    @contextmanager
    def block(self):
        self.ind += 1
        mark = len(self.lines)
        yield
        if len(self.lines) == mark:
            self.emit("pass")
        self.ind -= 1

    def tmp(self) -> str:
        self.n_tmp += 1
        return f"_t{self.n_tmp}"

    def k(self, value) -> str:
        """A namespace name holding ``value`` (constants, spans, helpers' arguments)."""
        key = (type(value), repr(value)) if type(value) in (int, float, str, bool) else id(value)
        name = self.consts.get(key)
        if name is None:
            name = f"_k{len(self.consts)}"
            self.consts[key] = name
            self.ns[name] = value
        return name

    def local(self, name: str) -> str:
        py = self.names.get(name)
        if py is None:
            py = self.names[name] = f"_l{self.n_names}"
            self.n_names += 1
        return py

    def raising(self, stmt: str, span) -> None:
        """``stmt`` inside try: a Python error becomes the interpreter's _Raised at ``span``."""
        self.emit("try:")
        self.emit(f"    {stmt}")
        self.emit("except _PYE as _e:")
        self.emit(f"    raise _pyerr(_e, {self.k(span)}) from None")

    def cells(self, n) -> None:
        """What ``rt.alloc`` charges for a new list, tuple or dict of n - 1 items (``n`` a
        number, or an expression of the generated code)."""
        mc = self.limits.memory_cells
        self.emit(f"rt.cells += {n}")
        self.emit(f"if rt.cells > {mc}: raise _LE('memory_cells', "
                  f"{self.k(f'more than {mc} cells allocated in one call')})")

    def charge_step(self, n: int = 1) -> None:
        if self.precharged:            # inside a segment: its total was charged at its start
            return
        self.emit(f"_n = rt.steps + {n}")
        self.emit("rt.steps = _n")
        self.emit("if _n >= rt.next_check: rt._check_budget()")

    # ------------------------------------------------------------ the function
    def function(self, d: ir.FunctionDef, pyname: str, lib: bool, top: bool = False, kinds=None):
        """``def pyname(rt, *params)``: what ``Interpreter.call_user`` does after binding;
        ``kinds``: per parameter of a nested function, the kind its specialised copy assumes
        (callers pass only such values: ``specialise.nested_signatures``).  Returns the kind
        every return of the function gives, or None."""
        saved = (self.bound, self.loops, self.assigned)
        params = [self.local(p.name) for p in d.params]
        for i, py in enumerate(params):
            t = self.spec[i] if top and self.spec is not None else None
            self.site(py, {float: "f", int: "i", str: "s"}.get(t))
        assumed = [(py, k) for py, k in zip(params, kinds or ()) if k is not None]
        for py, k in assumed:
            self.mark(py, k)
        if not top:        # a name bound where the def runs stays bound (no del): no check
            self.outer.append(frozenset(self.bound))
        self.bound, self.loops, self.assigned = {p.name for p in d.params}, [], set()
        self.emit(f"def {pyname}(rt{''.join(', ' + p for p in params)}):")
        self.ind += 1
        self.emit(f"if rt.depth >= {self.limits.call_depth}: raise _LE('call_depth', "
                  f"{self.k(f'more than {self.limits.call_depth} nested calls')})")
        self.emit("rt.depth += 1")
        self.charge_step()
        if lib:
            self.emit("_o = rt.origin")
            self.emit("_tr = None")
            self.emit("if _o is None:")
            self.emit(f"    rt.origin = {self.k(d.name)}")
            self.emit("    _tr = rt.trace")
            self.emit("    if _tr is not None: _ta = {" + ", ".join(
                f"{self.k(p.name)}: {py}" for p, py in zip(d.params, params)) + "}")
        mark = len(self.lines)
        self.emit("try:")
        self.ind += 1
        self.rets.append((d.name, lib))
        self.ret_kinds.append([])
        self.stmts(d.body)
        self.ret("None")
        self.rets.pop()
        returned = self.ret_kinds.pop()
        if d.body and type(d.body[-1]) is ir.Return:
            returned.pop()                     # the fall-through `return None` never runs
        for py, k in assumed:
            (self.floats if k == "f" else self.ints if k == "i" else self.strs).discard(py)
        self.ind -= 1
        self.emit("finally:")
        self.emit("    rt.depth -= 1")
        if lib:
            self.emit("    rt.origin = _o")
        # every name this function assigns starts unbound, so a read before it is caught
        indent = "    " * self.ind
        self.lines[mark:mark] = [f"{indent}{self.local(n)} = _U" for n in sorted(self.assigned - {p.name for p in d.params})]
        if top and self.frame_py is not None:      # a CoordFrame of floats (the dispatch checked)
            self.lines[mark:mark] = [f"{indent}_hf_{f} = {self.frame_py}.{f}" for f in FIELDS if f in self.hoisted]
        self.ind -= 1
        if not top:
            self.outer.pop()
        self.bound, self.loops, self.assigned = saved
        if returned and returned.count(returned[0]) == len(returned) and returned[0] in ("f", "i", "s"):
            return returned[0]
        return None

    def ret(self, value: str) -> None:
        name, lib = self.rets[-1]
        self.ret_kinds[-1].append(self.kind(value))
        if lib:
            # the value once (it may call functions), and the trace keeps its own copy of a
            # returned list, so a caller's in-place ``+=`` cannot change the recorded parts
            self.emit(f"_rv = {value}")
            self.emit(f"if _tr is not None: _tr.append(({self.k(name)}, _ta, _list(_rv) if _type(_rv) is _list else _rv))")
            value = "_rv"
        self.emit(f"return {value}")

    # ------------------------------------------------------------ statements
    def stmt(self, st) -> None:
        self.charge_step()
        self.emit(f"rt.span = {self.k(st.span)}")
        handler = getattr(self, f"s_{type(st).__name__}", None)
        if handler is None:
            raise Unsupported(f"statement {type(st).__name__}")
        handler(st)

    def s_Assign(self, st):
        v = self.ex(st.value)
        for t in st.targets:
            self.assign(t, v)

    def s_AugAssign(self, st):
        t = st.target
        if type(t) is ir.Name:
            cur = self.ex(t)
            v = self.ex(st.value)
            self.assign(t, self.binop(st.op, cur, v, st.span, inplace=True))
        elif type(t) is ir.Subscript:
            c, i = self.ex(t.value), self.ex(t.index)
            cur = self.tmp()
            self.raising(f"{cur} = {c}[{i}]", t.span)
            v = self.ex(st.value)
            r = self.binop(st.op, cur, v, st.span, inplace=True)
            self.raising(f"{c}[{i}] = {r}", t.span)
        else:
            raise Unsupported("augmented assignment target")

    def s_ExprStmt(self, st):
        self.ex(st.value)

    def s_If(self, st):
        t = self.ex(st.test)
        before = set(self.bound)
        self.emit(f"if {t}:")
        with self.block():
            self.stmts(st.body)
        after_body = self.bound
        self.bound = set(before)
        if st.orelse:
            self.emit("else:")
            with self.block():
                self.stmts(st.orelse)
        self.bound = after_body & self.bound

    def s_For(self, st):
        it = self.ex(st.iter)
        before = set(self.bound)
        item = self.tmp()
        self.mark(item, self.item_kind(it))    # a range's or a display's items: their kind
        self.emit("try:")
        with self.block():
            self.emit(f"for {item} in {it}:")
            self.loops.append(None)
            with self.block():
                self.turn(st.target, item, st.body)
            self.loops.pop()
            self.bound = set(before)
            if st.orelse:
                self.emit("else:")
                with self.block():
                    self.stmts(st.orelse)
        self.emit("except _PYE as _e:")
        self.emit(f"    raise _pyerr(_e, {self.k(st.span)}) from None")
        self.bound = before

    def s_While(self, st):
        before = set(self.bound)
        flag = self.tmp() if st.orelse else None
        if flag:
            self.emit(f"{flag} = False")
        self.emit("while True:")
        self.loops.append(flag)
        with self.block():
            t = self.ex(st.test)
            self.emit(f"if not {t}: break")
            self.charge_step()
            self.stmts(st.body)
        self.loops.pop()
        self.bound = set(before)
        if flag:
            self.emit(f"if not {flag}:")
            with self.block():
                self.stmts(st.orelse)
        self.bound = before

    def s_Break(self, st):
        if self.loops and self.loops[-1]:
            self.emit(f"{self.loops[-1]} = True")
        self.emit("break")

    def s_Continue(self, st):
        self.emit("continue")

    def s_FunctionDef(self, st):
        """A nested def: its defaults now, then a UserFunction whose entry is a Python closure."""
        defaults = [self.ex(p.default) for p in st.params if p.default is not None]
        pyname = self.direct.get(st.name) or self.tmp()
        lib = UserFunction(st, None, None, ()).is_library
        self.function(st, pyname, lib)
        sig = self.nested_sigs.get(id(st))
        if sig is not None:          # the copy for callers whose arguments have these kinds
            special = f"{pyname}s"
            ret = self.function(st, special, lib, kinds=sig)
            self.nested_spec[st.name] = (special, sig, ret, st if not lib and inlinable(st) else None)
        self.site(self.local(st.name), None)
        if st.name in self.direct:       # only calls read it (direct_helpers): no UserFunction needed
            self.emit(f"{self.local(st.name)} = {pyname}")
        else:
            self.emit(f"{self.local(st.name)} = _closure({self.k(st)}, _MS, ({''.join(d + ', ' for d in defaults)}), {pyname})")
        self.bound.add(st.name)
        self.assigned.add(st.name)

    def s_Pass(self, st):
        self.emit("pass")

    def s_Return(self, st):
        self.ret(self.ex(st.value) if st.value is not None else "None")

    def s_Assert(self, st):
        t = self.ex(st.test)
        self.emit(f"if not {t}:")
        with self.block():
            sp = self.k(st.span)
            if st.msg is None:
                self.emit(f"raise _Raised('AssertionError', '', {sp})")
            else:
                m = self.ex(st.msg)
                self.emit(f"raise _Raised('AssertionError', rt._str({m}, {sp}), {sp})")

    def s_Raise(self, st):
        args = [self.ex(a) for a in st.args]
        self.emit(f"raise rt.user_exception({self.k(st.exc_class)}, [{', '.join(args)}], {self.k(st.span)})")

    # ------------------------------------------------------------ targets
    def assign(self, t, v: str) -> None:
        kind = type(t)
        if kind is ir.Name:
            if t.scope is not Scope.LOCAL:
                raise Unsupported("assignment to a global")
            py = self.local(t.id)
            self.emit(f"{py} = {v}")
            self.site(py, self.kind(v))
            self.bound.add(t.id)
            self.assigned.add(t.id)
        elif kind is ir.TupleTarget:
            n = len(t.elts)
            items = self.tmp()
            self.emit(f"if _type({v}) is _tuple and _len({v}) == {n}: {items} = {v}")
            self.emit(f"else: {items} = rt.unpack({v}, {n}, {self.k(t.span)})")
            shape = self.kind(v)
            for i, sub in enumerate(t.elts):
                if type(shape) is tuple and len(shape) == n:
                    self.mark(f"{items}[{i}]", shape[i])
                self.assign(sub, f"{items}[{i}]")
        elif kind is ir.Subscript:
            c, i = self.ex(t.value), self.ex(t.index)
            self.emit(f"if _type({c}) is _list:")
            with self.block():
                self.raising(f"{c}[{i}] = {v}", t.span)
            self.emit(f"else: rt.setitem({c}, {i}, {v}, {self.k(t.span)})")
        else:
            raise Unsupported(f"assignment target {kind.__name__}")

    # ------------------------------------------------------------ expressions
    def ex(self, node) -> str:
        """Emit the statements computing ``node``; return a side-effect-free expression
        (a local, a temporary or a namespace constant) holding its value."""
        handler = getattr(self, f"e_{type(node).__name__}", None)
        if handler is None:
            raise Unsupported(f"expression {type(node).__name__}")
        return handler(node)

    def e_Const(self, node):
        v = node.value
        if v is None or v is True or v is False or (type(v) is int and 0 <= v < 1000):
            name = repr(v)
        else:
            name = self.k(v)
        if type(v) in (int, float):
            self.known[name] = v
        return name

    def e_Name(self, node):
        if node.scope is Scope.LOCAL:
            py = self.local(node.id)
            if node.depth == 0:
                self.assigned.add(node.id)     # a local of this scope, even if never assigned
            if node.depth > 0:
                bound = len(self.outer) >= node.depth and node.id in self.outer[-node.depth]
            else:
                bound = node.id in self.bound
            if not bound:
                self.emit(f"if {py} is _U: raise _unbound({self.k(node.id)}, {node.depth}, {self.k(node.span)})")
            return py
        if node.scope is Scope.BUILTIN:
            return self.k(B.FUNCTIONS[node.id])
        if node.id not in self.globals:     # never defined (check's SD301): NameError when reached
            self.emit(f"raise _Raised('NameError', {self.k(f'name {node.id!r} is not defined')}, {self.k(node.span)})")
            return "None"
        value = self.globals[node.id]
        if _constant(value):
            return self.k(value)
        t = self.tmp()
        self.emit(f"{t} = _G[{self.k(node.id)}]")    # lists and dicts are restored per call
        return t

    def static_global(self, node):
        """The value a global name holds, when it can never change (functions, facades)."""
        if type(node) is ir.Name and node.scope is Scope.GLOBAL and node.id in self.globals:
            v = self.globals[node.id]
            if isinstance(v, (UserFunction, B.Facade, B.Builtin)):
                return v
        return None

    def e_IfExp(self, node):
        t = self.tmp()
        c = self.ex(node.test)
        self.emit(f"if {c}:")
        with self.block():
            body = self.ex(node.body)
            self.emit(f"{t} = {body}")
        self.emit("else:")
        with self.block():
            orelse = self.ex(node.orelse)
            self.emit(f"{t} = {orelse}")
        if self.kind(body) == self.kind(orelse) in ("f", "i", "s"):
            self.mark(t, self.kind(body))
        return t

    def e_Attribute(self, node):
        fac = self.static_global(node.value)
        if isinstance(fac, B.Facade):
            value = fac.attrs[node.attr]
            name = self.k(value)
            if type(value) in (int, float):      # math.pi and friends: numeric constants
                self.known[name] = value
            return name
        if self.frame_py is not None and node.attr in FIELDS and type(node.value) is ir.Name \
                and node.value.scope is Scope.LOCAL and self.local(node.value.id) == self.frame_py:
            self.hoisted.add(node.attr)        # the frame parameter, never assigned: read at entry
            return f"_hf_{node.attr}"
        r = self.ex(node.value)
        t = self.tmp()
        sp = self.k(node.span)
        if node.attr in _FRAME_ATTRS:
            # only Part and CoordFrame have these attributes among the language's values
            self.emit(f"try: {t} = {r}.{node.attr}")
            self.emit(f"except _AE: {t} = rt._getattr({r}, {self.k(node.attr)}, {sp})")
        else:
            self.emit(f"{t} = rt._getattr({r}, {self.k(node.attr)}, {sp})")
        return t

    def e_Subscript(self, node):
        v, i = self.ex(node.value), self.ex(node.index)
        t = self.tmp()
        shape, index = self.kind(v), self.known.get(i)
        if type(shape) is ListOf and shape.item is not None and self.kind(i) == "i":
            self.raising(f"{t} = {v}[{i}]", node.span)     # a list, indexed by an int: an item
            self.mark(t, shape.item)
            return t
        if type(shape) is tuple and type(index) is int:      # a tuple, a constant index
            self.raising(f"{t} = {v}[{i}]", node.span)
            if -len(shape) <= index < len(shape):
                self.mark(t, shape[index])
            return t
        # a dict hashes its key in C: a container key goes through rt.subscript (key_check);
        # an index known to be a number or a str is neither a slice nor a container
        if self.kind(i) in ("i", "f", "s"):
            self.emit(f"if _type({v}) in _INDEXABLE:")
        else:
            self.emit(f"if _type({v}) in _INDEXABLE and _type({i}) is not _slice and (_type({v}) is not _dict or _type({i}) not in _CONT):")
        with self.block():
            self.raising(f"{t} = {v}[{i}]", node.span)
        self.emit(f"else: {t} = rt.subscript({v}, {i}, {self.k(node.span)})")
        return t

    def e_Slice(self, node):
        parts = [self.ex(x) if x is not None else "None" for x in (node.lower, node.upper, node.step)]
        t = self.tmp()
        self.emit(f"{t} = _slice({', '.join(parts)})")
        return t

    def e_ListExpr(self, node):
        elts = [self.ex(e) for e in node.elts]
        t = self.tmp()
        self.emit(f"{t} = [{', '.join(elts)}]")
        self.cells(len(elts) + 1)
        self.lists[t] = common_list([self.kind(e) for e in elts])
        return t

    def e_TupleExpr(self, node):
        elts = [self.ex(e) for e in node.elts]
        t = self.tmp()
        self.emit(f"{t} = ({''.join(e + ', ' for e in elts)})")
        self.cells(len(elts) + 1)
        self.seqs[t] = tuple(self.kind(e) for e in elts)
        return t

    def e_DictExpr(self, node):
        t = self.tmp()
        self.emit(f"{t} = {{}}")
        for kn, vn in zip(node.keys, node.values):
            key, value = self.ex(kn), self.ex(vn)
            if type(kn) is not ir.Const:
                self.emit(f"if _type({key}) in _CONT: rt.key_check({key})")
            self.raising(f"{t}[{key}] = {value}", kn.span)
        return t

    def e_FString(self, node):
        pieces = []
        for part in node.parts:
            if type(part) is str:
                pieces.append(self.k(part))
                continue
            v = self.ex(part.value)
            p = self.tmp()
            slow = f"rt.format_value({v}, {self.k(part.conversion)}, {self.k(part.spec)}, {self.k(part.span)})"
            kind = self.kind(v)
            if part.conversion == "" and part.spec == "" and kind == "s":
                pieces.append(v)
                continue
            if part.conversion == "" and part.spec == "" and kind in ("f", "i"):
                self.emit(f"{p} = _format({v})")
            elif part.conversion == "" and part.spec == "":
                self.emit(f"if _type({v}) is _str: {p} = {v}")
                self.emit(f"elif _type({v}) in _NUM: {p} = _format({v})")
                self.emit(f"else: {p} = {slow}")
            else:
                self.emit(f"{p} = {slow}")
            pieces.append(p)
        t = self.tmp()
        self.emit(f"{t} = _sjoin(({''.join(p + ', ' for p in pieces)}))")
        self.emit(f"if _len({t}) > {self.limits.string_length}: _check_size({t}, _L)")
        mc = self.limits.memory_cells
        self.emit(f"rt.cells += (_len({t}) >> 3) + 1")
        self.emit(f"if rt.cells > {mc}: raise _LE('memory_cells', "
                  f"{self.k(f'more than {mc} cells allocated in one call')})")
        self.strs.add(t)
        return t

    # ------------------------------------------------------------ calls
