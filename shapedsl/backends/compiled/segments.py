"""Static step costs for the compiled path: which statements charge a number of steps known
before they run, so a run of them can be charged at once.

The interpreter charges every statement (and every call) as it starts, and raises the step
limit at the first charge that takes the count past ``Limits.steps``, naming the statement then
running (``rt.span``).  For a straight-line run of statements whose every charge is static (no
loop, no call that charges by itself, nothing that walks a container, no charge under a
condition), :class:`shapedsl.backends.compiled.compiler.FunctionCompiler` emits the run twice: when the run's
total still stays below the next check (``rt.next_check``, never past ``Limits.steps + 1``), no
charge in it can fire, so it adds the total once and runs without per-statement charges;
otherwise it runs the statement-by-statement version.  A statement that raises ends the run, so
charging its successors early is never observed.  :func:`static_cost` decides which statements
qualify and what they cost; :class:`SegmentEmitter` (the compiler's mixin) emits the segments,
a for-loop turn's own step included when binding its target cannot fail.
"""
from __future__ import annotations

from typing import Optional

from shapedsl.runtime import builtins as B
from shapedsl import ir
from shapedsl import steps as STEPS
from shapedsl.backends.compiled.calls import _DIRECT, _RANDOM_DIRECT, part_shim
from shapedsl.runtime.interp import UserFunction
from shapedsl.ir import Scope

_SIMPLE_STMTS = (ir.Assign, ir.ExprStmt, ir.Pass, ir.Return)
_LEAVES = (ir.Const, ir.Name)


def static_cost(st, static_global, scalar=None, inline=None) -> Optional[int]:
    """The steps statement ``st`` charges, when that is known statically (see the module doc);
    ``static_global(node)`` is the compiler's lookup of a global that cannot change,
    ``scalar(node)`` (optional) whether a name or attribute is known to hold a number or a str,
    which comparisons and f-strings never walk (so they charge nothing), and ``inline(call)``
    (optional) the steps of a call of a local function the compiler inlines, or None."""
    return _statement(st, _Cost(static_global, scalar, inline))


class _Cost:
    """The compiler's lookups, as static_cost's walk passes them down."""
    __slots__ = ("static_global", "scalar", "inline")

    def __init__(self, static_global, scalar, inline=None):
        self.static_global, self.scalar, self.inline = static_global, scalar, inline


def _statement(st, ctx) -> Optional[int]:
    kind = type(st)
    if kind not in _SIMPLE_STMTS:
        return None
    cost = STEPS.STATEMENT
    if kind is ir.Assign:
        for t in st.targets:
            if type(t) is ir.Subscript:
                c = _expr(t.value, ctx, True) if type(t.index) is not ir.Slice else None
                c2 = _expr(t.index, ctx, True) if c is not None else None
                if c2 is None:
                    return None
                cost += c + c2
            elif type(t) is not ir.Name:     # unpacking a non-sequence iterates (and charges)
                return None
    value = getattr(st, "value", None)
    if value is not None:
        c = _expr(value, ctx, True)
        if c is None:
            return None
        cost += c
    return cost


def _expr(node, ctx, unconditional: bool) -> Optional[int]:
    """Steps an expression charges (None: not static); ``unconditional``: it always runs."""
    kind = type(node)
    if kind in _LEAVES:
        return 0
    if kind is ir.BinOp:
        return _sum([node.left, node.right], ctx, unconditional)
    if kind is ir.UnaryOp:
        return _expr(node.operand, ctx, unconditional)
    if kind is ir.Attribute:
        return _expr(node.value, ctx, unconditional)
    if kind is ir.Subscript:
        return None if type(node.index) is ir.Slice else _sum([node.value, node.index], ctx,
                                                                unconditional)
    if kind in (ir.ListExpr, ir.TupleExpr):
        return _sum(node.elts, ctx, unconditional)
    if kind is ir.DictExpr:
        if not all(type(k) is ir.Const for k in node.keys):
            return None                     # a computed key is walked (deep_check charges)
        return _sum(node.values, ctx, unconditional)
    if kind is ir.BoolOp:                   # later operands may not run: nothing charged in them
        return _sum(node.values, ctx, False)
    if kind is ir.IfExp:
        return _sum([node.test, node.body, node.orelse], ctx, False)
    if kind is ir.Call:
        return _call(node, ctx, unconditional)
    if kind is ir.Compare and ctx.scalar is not None \
            and all(_is_scalar(n, ctx) for n in [node.left, *node.comparators]):
        return 0                            # nothing to walk: deep_check charges nothing
    if kind is ir.FString and ctx.scalar is not None \
            and all(type(p) is str or _is_scalar(p.value, ctx) for p in node.parts):
        return 0                            # format_value walks nothing
    return None                             # other comparisons, f-strings, comprehensions, slices


def _is_scalar(node, ctx) -> bool:
    if type(node) is ir.Const:
        return type(node.value) in (int, float, str, bool, type(None))
    return type(node) in (ir.Name, ir.Attribute) and ctx.scalar(node)


def _sum(nodes, ctx, unconditional: bool) -> Optional[int]:
    total = 0
    for n in nodes:
        c = _expr(n, ctx, unconditional)
        if c is None or (c and not unconditional):
            return None
        total += c
    return total


def _call(node, ctx, unconditional: bool) -> Optional[int]:
    f = node.func
    args = list(node.args) + [kw.value for kw in node.keywords]
    inner = _sum(args, ctx, unconditional)
    if inner is None:
        return None
    if type(f) is ir.Attribute:
        fac = ctx.static_global(f.value)
        if isinstance(fac, B.Facade):
            fn = fac.attrs[f.attr]
            name = getattr(fn, "name", "")
            if (name in _DIRECT or (name in _RANDOM_DIRECT and name != "random.choice")) and not node.keywords:
                return inner
            return None
        if f.attr == "append" and len(node.args) == 1 and not node.keywords:
            recv = _expr(f.value, ctx, unconditional)   # list.append never charges
            return None if recv is None else inner + recv
        return None
    if type(f) is not ir.Name:
        return None
    if f.scope is Scope.LOCAL:         # a nested helper the compiler inlines (charges no more)
        c = ctx.inline(node) if ctx.inline is not None and unconditional else None
        return None if c is None else inner + c
    if f.scope is Scope.BUILTIN:
        if f.id in ("Part", "CoordFrame") or (f.id in _DIRECT and not node.keywords):
            return inner
        return None
    target = ctx.static_global(f) if f.scope is Scope.GLOBAL else None
    if isinstance(target, UserFunction) and target.env is None and part_shim(target) is not None:
        if not unconditional:
            return None
        return inner + STEPS.CALL_RETURN     # the inlined helper's call and return
    return None


def _binds(target, kind) -> bool:
    """Whether binding ``target`` to a value of ``kind`` cannot fail: a name, or a tuple target
    whose every level unpacks a tuple of that many items (``kind`` a tuple of item kinds)."""
    if type(target) is ir.Name:
        return True
    return type(target) is ir.TupleTarget and type(kind) is tuple and len(kind) == len(target.elts) \
        and all(_binds(t, k) for t, k in zip(target.elts, kind))


class SegmentEmitter:
    """How :class:`shapedsl.backends.compiled.compiler.FunctionCompiler` emits statement lists: runs of statements
    of static cost as segments charged at once (a mixin)."""

    def stmts(self, body) -> None:
        i = 0
        while i < len(body):
            j, total = self.static_run(body, i)
            if j - i >= 2 and not self.precharged:
                self.segment(body[i:j], total)
                i = j
            else:
                self.stmt(body[i])
                i += 1

    def segment(self, run, total: int, turn=None) -> None:
        """Statements of static cost (``shapedsl.backends.compiled.segments``): charged at once when no
        charge among them can reach a check, else one by one.  ``turn``: a loop turn's step
        comes first (in ``total``), then ``turn()`` binds its target, which cannot fail."""
        before = set(self.bound)
        self.emit(f"if rt.steps + {total} < rt.next_check:")
        with self.block():
            self.emit(f"rt.steps += {total}")
            self.precharged = True
            if turn is not None:
                turn()
            for st in run:
                self.stmt(st)
            self.precharged = False
        self.bound = before
        self.emit("else:")
        with self.block():
            if turn is not None:
                self.charge_step()
                turn()
            for st in run:
                self.stmt(st)

    def static_run(self, body, start: int = 0) -> tuple[int, int]:
        """``(end, steps)``: the statements ``body[start:end]`` of static cost
        (``shapedsl.backends.compiled.segments``) and what they charge together."""
        j, total = start, 0
        while j < len(body):
            c = static_cost(body[j], self.static_global, self.scalar_node, self.inline_cost)
            if c is None:
                break
            total += c
            j += 1
        return j, total

    def inline_cost(self, node):
        """``segments``'s lookup: the steps of call ``node`` when it is inlined (its call
        and its return statement, and what the returned expression charges), else None."""
        d = self.inlined(node)
        if d is None:
            return None
        c = static_cost(d.body[0], self.static_global)
        return None if c is None else STEPS.CALL + c

    def turn(self, target, item: str, body) -> None:
        """One turn of a for-loop: its step, ``target`` bound to ``item``, the body.  When the
        target is a name or unpacks a tuple of known shape (binding it cannot fail: ``_binds``)
        and the body starts with statements of static
        cost, the turn's step joins their segment (see :meth:`segment`)."""
        j, total = self.static_run(body) if _binds(target, self.kind(item)) and not self.precharged else (0, 0)
        if j == 0:
            self.charge_step()
            self.assign(target, item)
            self.stmts(body)
            return
        self.segment(body[:j], total + 1, lambda: self.assign(target, item))
        self.stmts(body[j:])
