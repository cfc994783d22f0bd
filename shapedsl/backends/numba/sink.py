"""The part sink: a library function whose result list is a plain accumulator writes its parts
straight into the grid's CSR output array instead of building a numba typed list.

:func:`accumulator` finds the list a function returns when every use of it is one of
``v = [part, ...]`` (or ``[]``), ``v.append(part)``, ``v.extend(parts)`` (as statements),
``v += parts``, ``v = v + parts``, ``return v`` and ``return v + parts``: nothing else reads it,
aliases it, indexes it or closes over it, and no read of it may find it unbound.
Such a list is never observed before it is returned, so the rows the generated code writes at
``buf[base + k]`` (``k`` its length) are exactly the parts the list would hold.  The grid keeps
``min(Limits.parts, Limits.list_length)`` free rows ahead of every execution; a list that would
grow past ``Limits.parts`` entries (the same part appended again and again: a result that long
fails, unless the list is emptied again) is redone on the interpreter.  Any
other function, or an accumulator the generator cannot translate this way, takes the typed
list path.
"""
from __future__ import annotations

from typing import Optional

from shapedsl import ir
from shapedsl.analysis.bound import maybe_unbound
from shapedsl.ops import Op

SINK_METHODS = ("append", "extend")


def sink_call(st, name: str) -> Optional[ir.Call]:
    """The call of ``st`` when it is the statement ``name.append(x)`` or ``name.extend(x)``."""
    if not (isinstance(st, ir.ExprStmt) and isinstance(st.value, ir.Call)):
        return None
    call = st.value
    f = call.func
    if isinstance(f, ir.Attribute) and f.attr in SINK_METHODS and _is_local(f.value, name) \
            and len(call.args) == 1 and not call.keywords:
        return call
    return None


def is_reset(st, name: str) -> bool:
    """Whether ``st`` is ``name = [...]`` (a list display)."""
    return isinstance(st, ir.Assign) and len(st.targets) == 1 and _is_local(st.targets[0], name) \
        and isinstance(st.value, ir.ListExpr)


def is_result(st, name: str) -> bool:
    """Whether ``st`` is ``return name`` or ``return name + other``."""
    return isinstance(st, ir.Return) and (_is_local(st.value, name) or _concat(st.value, name) is not None)


def concat_operand(st, name: str):
    """``other`` where ``st`` is ``name += other``, ``name = name + other`` or ``return name +
    other``; else None."""
    if isinstance(st, ir.AugAssign) and st.op is Op.ADD and _is_local(st.target, name):
        return st.value
    if isinstance(st, ir.Assign) and len(st.targets) == 1 and _is_local(st.targets[0], name):
        return _concat(st.value, name)
    if isinstance(st, ir.Return):
        return _concat(st.value, name)
    return None


def _uses(st, name: str) -> int:
    """The uses of ``name`` a sink statement makes itself (0: st is not one)."""
    if sink_call(st, name) is not None or isinstance(st, ir.Return) and _is_local(st.value, name):
        return 1
    if concat_operand(st, name) is not None:
        return 2 if isinstance(st, ir.Assign) else 1
    return 1 if is_reset(st, name) else 0


def _concat(e, name: str):
    if isinstance(e, ir.BinOp) and e.op is Op.ADD and _is_local(e.left, name):
        return e.right
    return None


def accumulator(defn: ir.FunctionDef) -> Optional[str]:
    """The name of the list ``defn`` returns on every path, if it is a plain accumulator."""
    stmts = list(_own_statements(defn.body))
    returns = [st for st in stmts if isinstance(st, ir.Return)]
    heads = [st.value.left if isinstance(st.value, ir.BinOp) else st.value for st in returns]
    if not returns or not all(isinstance(h, ir.Name) for h in heads):
        return None
    name = heads[0].id
    if not all(is_result(st, name) for st in returns) or name in maybe_unbound(defn) \
            or any(p.name == name for p in defn.params):
        return None
    allowed = sum(_uses(st, name) for st in stmts)
    uses = sum(1 for n in ir.walk(defn.body) if isinstance(n, ir.Name) and n.id == name)
    return name if uses == allowed else None


def _is_local(node, name: str) -> bool:
    return isinstance(node, ir.Name) and node.id == name and node.scope is ir.Scope.LOCAL and node.depth == 0



def _own_statements(body):
    """The statements of a function body, nested blocks included, nested functions' not."""
    for st in body:
        yield st
        for block in ("body", "orelse"):
            if not isinstance(st, ir.FunctionDef) and isinstance(getattr(st, block, None), (list, tuple)):
                yield from _own_statements(getattr(st, block))
