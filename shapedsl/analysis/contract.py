"""The interface contract of a library function, checked on the typed IR (:mod:`shapedsl.analysis.typeinfer`).

A library function (``FunctionDef.kind == "library"``: a public def with a ``CoordFrame`` first
parameter, or a doc-string with ``Valid options:``) must take the frame first and then only
float/int/bool/str parameters, and return a flat list of parts on every path.  A function that
breaks the contract is *rejected* (its diagnostics are errors with the codes below, and it is
not callable as a library function); the rest of the file loads, runs and validates.

======  ==============================================================================
SD701   returns something that is not a list: a single Part, a number, a tuple, ...
SD702   returns a list that is mixed or nested (parts and other values, lists of lists)
SD703   returns nothing (None) on some path
SD704   its first parameter is not annotated ``CoordFrame``
SD705   a parameter without an annotation, or one other than float, int, bool, str
SD706   ``make_part``/``Part`` called with an argument of the wrong type or an unknown keyword
SD707   returns a function or module value
SD708   a literal part size that is infinite, NaN or <= 0
SD709   calls a name that it (or the module) binds to a value that is not a function
SD710   (warning, any function) mutates a module-level list or dict
======  ==============================================================================
"""
from __future__ import annotations

import math
from typing import Optional

from shapedsl import ir
from shapedsl.diagnostics import Diagnostic, Span, error, warning
from shapedsl.analysis.typeinfer import (
    NEVER, NONE, PART, STR, UNKNOWN, FunctionTypes, ModuleTypes, Type, is_numeric)
from shapedsl.analysis.lattice import CALLABLE_KINDS, VALUE_KINDS
from shapedsl.ir import T
from shapedsl.values import FIELDS

from shapedsl.frontend.lower import FUNCTION_CODES

REJECTING_CODES = FUNCTION_CODES
PARAM_TYPES = (T.FLOAT, T.INT, T.BOOL, T.STR)
_VALUES = VALUE_KINDS
_CALLABLE_KINDS = CALLABLE_KINDS
_PART_FIELDS = FIELDS
_MAKE_PART = ("part_name",) + FIELDS


def function_diagnostics(fn: ir.FunctionDef, types: ModuleTypes) -> list[Diagnostic]:
    """The contract problems of one top-level function (errors with REJECTING_CODES if it is a
    library function that breaks the contract) and its SD710 warnings."""
    ft = types.functions.get(fn.name)
    if ft is None:
        return []
    out = _library(fn, ft) if fn.kind == "library" and not ir.is_stub(fn) else []
    return out + _module_mutations(fn, types)


def _library(fn: ir.FunctionDef, ft: FunctionTypes) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    if not fn.params or fn.params[0].type is not T.FRAME:
        if fn.params:
            p0 = fn.params[0]
            msg = (f"the first parameter of library function '{fn.name}' must be the frame: '{p0.name}' "
                   + (f"is annotated '{p0.annotation}'" if p0.annotation else "has no annotation"))
        else:
            msg = f"library function '{fn.name}' takes no frame"
        out.append(error("SD704", fn.params[0].span if fn.params else fn.name_span, msg,
                         f"write def {fn.name}(CF: CoordFrame, ...)"))
    for p in fn.params[1:]:
        if out and p.type is T.FRAME:          # the frame, not first: SD704 says it already
            continue
        if p.annotation is None:
            out.append(error("SD705", p.span, f"parameter '{p.name}' of library function '{fn.name}' has no annotation",
                             "annotate it float, int, bool or str: the interface is typed"))
        elif p.type not in PARAM_TYPES:
            out.append(error("SD705", p.span, f"parameter '{p.name}' of library function '{fn.name}' is annotated "
                             f"'{p.annotation}'; library parameters are float, int, bool or str",
                             "a list parameter with a mutable default keeps state across calls in CPython"
                             if p.type in (T.LIST, T.DICT) else "use one float/int/bool/str parameter per value"))
    out += _returns(fn, ft)
    out += _part_calls(fn, ft)
    named: set[str] = set()
    for call, t in ft.calls_not_callable:
        name = call.func.id if isinstance(call.func, ir.Name) else "this value"
        if name in named:
            continue
        named.add(name)
        out.append(error("SD709", call.func.span if hasattr(call.func, "span") else call.span,
                         f"'{name}' is called here, but {fn.name} binds it to a {t} value, not a function",
                         "CPython raises TypeError: rename the variable"))
    return out


def _returns(fn: ir.FunctionDef, ft: FunctionTypes) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    seen: set[str] = set()

    def add(code: str, span: Span, message: str, hint: str) -> None:
        if code not in seen:
            seen.add(code)
            out.append(error(code, span, message, hint))

    for ret, t in ft.returns:
        span = ret.span if ret is not None else _end_span(fn)
        members = t.members
        if any(m.kind == "list" for m in members):
            # a variable that holds a list on some path and something else on another
            # (``parts = None`` first, say): the pass is flow-insensitive, so it cannot tell
            # which one reaches this return; only the list is checked
            members = tuple(m for m in members if m.kind == "list")
        for m in members:
            if m == NONE:
                add("SD703", span, f"library function '{fn.name}' returns None "
                    + ("here" if ret is not None else "when it reaches the end of its body"),
                    "return a list of parts on every path")
            elif m.kind in _CALLABLE_KINDS:
                add("SD707", span, f"library function '{fn.name}' returns a {m.kind} value, not a list of parts",
                    "call it: return f(CF), not f")
            elif m.kind == "list":
                # None slots (``[None] * n`` filled in later) are left to the run-time check
                bad = [e for e in m.args[0].members if e.kind in _VALUES and e not in (PART, NONE)]
                if bad:
                    nested = any(e.kind in ("list", "tuple") for e in bad)
                    what = "nested" if nested else "mixed" if PART in m.args[0].members else "wrong"
                    add("SD702", span, f"library function '{fn.name}' returns a {what} list ({m}); "
                        "it must be a flat list of parts",
                        "add lists with + or .extend(...), not .append(...)" if nested
                        else "every element must be a Part (make_part(...))")
            elif m.kind in _VALUES:
                add("SD701", span, f"library function '{fn.name}' returns {_a(m)}, not a list of parts",
                    "wrap it in a list: return [part]" if m == PART else "return a list of parts")
    return out


def _a(t: Type) -> str:
    return ("a single Part" if t == PART else f"an {t}" if str(t)[0] in "aeiou" else f"a {t}")


def _end_span(fn: ir.FunctionDef) -> Span:
    last = fn.body[-1].span if fn.body else fn.span
    return Span(fn.span.file, last.line, last.col, last.end_line, last.end_col)


def _part_calls(fn: ir.FunctionDef, ft: FunctionTypes) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    index = {id(e): i for n in ir.walk(fn.body) if isinstance(n, ir.ListExpr) for i, e in enumerate(n.elts)}
    for node in ir.walk(fn.body):
        if not isinstance(node, ir.Call) or not isinstance(node.func, ir.Name):
            continue
        if node.func.id == "make_part" and node.func.scope is ir.Scope.GLOBAL:
            names, fields = _MAKE_PART, _MAKE_PART
        elif node.func.id == "Part" and node.func.scope is ir.Scope.BUILTIN:
            names, fields = _PART_FIELDS + ("name",), _PART_FIELDS + ("name",)
        else:
            continue
        fname = node.func.id
        bound: list[tuple[str, object]] = list(zip(names, node.args))
        for k in node.keywords:
            if k.name not in fields:
                out.append(error("SD706", k.span, f"{fname}() got an unexpected keyword argument '{k.name}'",
                                 f"its parameters are {', '.join(fields)}"))
            else:
                bound.append((k.name, k.value))
        for pname, arg in bound:
            t = ft.of(arg)
            if pname in ("part_name", "name"):
                ok = all(m in (STR, NONE) or m.kind not in _VALUES for m in t.members)
                want = "a str"
            else:
                ok = t in (UNKNOWN, NEVER) or all(m.kind not in _VALUES or is_numeric(m) for m in t.members)
                want = "a number"
            if not ok:
                out.append(error("SD706", arg.span, f"argument '{pname}' of {fname}() is {_a(t)}, not {want}",
                                 "make_part(part_name, width, height, depth, x_pos, y_pos, z_pos)"))
            elif pname in FIELDS[:3]:               # the sizes
                v = _literal_number(arg)
                if v is not None and not (math.isfinite(v) and v > 0):
                    out.append(error("SD708", arg.span, f"{_label(node, bound, index)} has {pname} = {v!r}, "
                                     "not a finite number > 0", "sizes are positive fractions of the frame"))
    return out


def _label(call: ir.Call, bound: list, index: dict) -> str:
    """How the run-time check names the part a call makes: ``part 1 ('slab')``."""
    name = next((a.value for p, a in bound if p in ("part_name", "name") and isinstance(a, ir.Const)
                 and isinstance(a.value, str)), None)
    where = f"part {index[id(call)]}" if id(call) in index else "a part"
    return where + (f" ('{name}')" if name else "")


def _literal_number(e) -> Optional[float]:
    """The value of a literal number (``2``, ``-0.5``, ``math.inf``, ``float('nan')``), else None."""
    sign = 1
    while isinstance(e, ir.UnaryOp) and e.op.name in ("NEG", "POS"):
        sign, e = (-sign if e.op.name == "NEG" else sign), e.operand
    if sign == -1:
        v = _literal_number(e)
        return None if v is None else -v
    if isinstance(e, ir.Const) and type(e.value) in (int, float):
        return e.value
    if isinstance(e, ir.Attribute) and isinstance(e.value, ir.Name) and e.value.id == "math" \
            and e.attr in ("inf", "nan"):
        return getattr(math, e.attr)
    if isinstance(e, ir.Call) and isinstance(e.func, ir.Name) and e.func.id == "float" and len(e.args) == 1 \
            and isinstance(e.args[0], ir.Const) and isinstance(e.args[0].value, str):
        try:
            v = float(e.args[0].value)
        except ValueError:
            return None
        return v if not math.isfinite(v) else None
    return None


_MUTATING_METHODS = frozenset({"append", "extend", "insert", "pop", "remove", "clear", "sort", "reverse",
                               "update", "setdefault", "popitem"})


def _module_mutations(fn: ir.FunctionDef, types: ModuleTypes) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    seen: set[str] = set()
    for node in ir.walk(fn.body):
        target = None
        if isinstance(node, ir.Call) and isinstance(node.func, ir.Attribute) and node.func.attr in _MUTATING_METHODS:
            target = node.func.value
        elif isinstance(node, (ir.Assign, ir.AugAssign)):
            for t in (node.targets if isinstance(node, ir.Assign) else (node.target,)):
                if isinstance(t, ir.Subscript):
                    target = t.value
        if not (isinstance(target, ir.Name) and target.scope is ir.Scope.GLOBAL) or target.id in seen:
            continue
        kind = types.constants.get(target.id, UNKNOWN).kind
        if kind in ("list", "dict"):
            seen.add(target.id)
            out.append(warning("SD710", target.span, f"'{fn.name}' changes the module-level {kind} '{target.id}'",
                               "shapedsl restores module state after every call (CPython keeps the change "
                               "for the next call; see docs/language.md): copy it into a local first"))
    return out
