"""Definite assignment: which locals of a function may be read while unbound.

A name assigned on one branch only, or a loop variable read after a loop that may run zero
times, raises ``UnboundLocalError`` in CPython.  Compiled code has no unbound state (reading
such a variable reads whatever memory holds), so a backend must know exactly which reads need
a run-time check.  :func:`maybe_unbound` is sound: every name with a read that is not preceded
by an assignment on every path is in the result; a backend keeps a "bound" flag for those and
raises where CPython does.
"""
from __future__ import annotations

from shapedsl import ir
from shapedsl.ir import Scope

_ALL = None      # the state after a statement that never falls through: every name is "bound"


def _meet(a, b):
    if a is _ALL:
        return b
    if b is _ALL:
        return a
    return a & b


class _Analysis:
    def __init__(self):
        self.unsafe: set[str] = set()
        self.free: dict[str, set[str]] = {}    # nested function -> enclosing names it reads

    def _call_reads(self, node, bound: frozenset, level: int) -> None:
        """A call of a nested helper reads the enclosing variables it uses, at call time."""
        f = node.func
        if isinstance(f, ir.Name) and f.scope is Scope.LOCAL and f.depth == level and f.id in self.free:
            for name in self.free[f.id]:
                if name not in bound:
                    self.unsafe.add(name)

    def reads(self, node, bound: frozenset, level: int) -> None:
        """Check every read in an expression; ``level``: comprehension scopes entered."""
        if node is None:
            return
        if isinstance(node, ir.Name):
            if node.scope is Scope.LOCAL and node.depth == level and node.id not in bound:
                self.unsafe.add(node.id)
            return
        if isinstance(node, ir.Comprehension):
            # the first iterable runs in the enclosing scope; the rest inside the comprehension
            self.reads(node.generators[0].iter, bound, level)
            for i, gen in enumerate(node.generators):
                if i:
                    self.reads(gen.iter, bound, level + 1)
                for cond in gen.ifs:
                    self.reads(cond, bound, level + 1)
            self.reads(node.elt, bound, level + 1)
            self.reads(node.value, bound, level + 1)
            return
        if isinstance(node, ir.FunctionDef):
            return
        if isinstance(node, ir.Call):
            self._call_reads(node, bound, level)
        for name in node.__dataclass_fields__:
            child = getattr(node, name)
            if isinstance(child, tuple):
                for c in child:
                    if hasattr(c, "__dataclass_fields__") and not isinstance(c, ir.Span):
                        self.reads(c, bound, level)
            elif hasattr(child, "__dataclass_fields__") and not isinstance(child, ir.Span):
                self.reads(child, bound, level)

    def target(self, t, bound: frozenset) -> frozenset:
        if isinstance(t, ir.Name):
            return bound | {t.id} if t.scope is Scope.LOCAL and t.depth == 0 else bound
        if isinstance(t, ir.TupleTarget):
            for sub in t.elts:
                bound = self.target(sub, bound)
            return bound
        self.reads(t, bound, 0)            # a subscript target reads its container and index
        return bound

    def block(self, stmts, bound):
        """The names bound after ``stmts`` (``_ALL`` if they never fall through)."""
        for st in stmts:
            if bound is _ALL:
                return _ALL
            bound = self.stmt(st, bound)
        return bound

    def stmt(self, st, bound):
        if isinstance(st, ir.Assign):
            self.reads(st.value, bound, 0)
            for t in st.targets:
                bound = self.target(t, bound)
            return bound
        if isinstance(st, ir.AugAssign):
            self.reads(st.target, bound, 0)
            self.reads(st.value, bound, 0)
            return self.target(st.target, bound)
        if isinstance(st, ir.If):
            self.reads(st.test, bound, 0)
            return _meet(self.block(st.body, bound), self.block(st.orelse, bound))
        if isinstance(st, (ir.For, ir.While)):
            if isinstance(st, ir.For):
                self.reads(st.iter, bound, 0)
                inner = self.target(st.target, bound)
            else:
                self.reads(st.test, bound, 0)
                inner = bound
            self.block(st.body, inner)       # may run zero times: nothing it binds counts after
            self.block(st.orelse, bound)     # skipped by a break: nothing it binds counts either
            return bound
        if isinstance(st, (ir.Return, ir.Raise)):
            for name in st.__dataclass_fields__:
                child = getattr(st, name)
                if hasattr(child, "__dataclass_fields__") or isinstance(child, tuple):
                    for c in child if isinstance(child, tuple) else (child,):
                        self.reads(c, bound, 0)
            return _ALL
        if isinstance(st, (ir.Break, ir.Continue)):
            return _ALL
        if isinstance(st, ir.FunctionDef):
            for p in st.params:
                self.reads(p.default, bound, 0)
            self.free[st.name] = {n.id for n in ir.walk(st.body) if isinstance(n, ir.Name)
                                  and n.scope is Scope.LOCAL and n.depth >= 1}
            return bound | {st.name}
        self.reads(st, bound, 0)             # ExprStmt, Assert, Pass
        return bound


def maybe_unbound(defn: ir.FunctionDef, bound_on_entry=()) -> frozenset:
    """Locals of ``defn`` that some read may find unbound."""
    a = _Analysis()
    a.block(defn.body, frozenset(p.name for p in defn.params) | frozenset(bound_on_entry))
    return frozenset(a.unsafe)
