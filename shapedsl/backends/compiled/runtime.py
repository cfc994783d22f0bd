"""Run time of the compiled path: the runtime object, the per-function cache, the
namespace generated code sees.

:class:`CompiledRuntime` *is* an :class:`~shapedsl.runtime.interp.Interpreter` (same budget, limits,
``random`` generator, trace and error translation); it only dispatches calls of user functions
to their generated code when :mod:`shapedsl.backends.compiled.compiler` could translate them, and to the
interpreter otherwise, per function, so the two paths mix freely within one run.
"""
from __future__ import annotations

import warnings
from typing import Callable, Optional

from shapedsl.runtime import builtins as B
from shapedsl.backends.compiled.compiler import FunctionCompiler, Unsupported
from shapedsl.runtime.interp import (
    _PY_ERRORS, _UNSEEDED, Interpreter, ModuleState, UserFunction, _pyerr, _Raised, bind_args, unbound_error)
from shapedsl.limits import Limits
from shapedsl.ops import LimitExceeded, apply, check_int, check_size
from shapedsl.values import CoordFrame, Part, _new_frame, _new_part  # noqa: F401  (generated code calls them)


class _Unbound:
    """The value of a local that has not been assigned yet (generated code checks for it)."""
    __slots__ = ()

    def __repr__(self) -> str:  # pragma: no cover - never reaches user code
        return "<unbound>"


_U = _Unbound()
_new = object.__new__


class _Closure(UserFunction):
    """A nested function made by generated code: a UserFunction (same type name in every
    message) whose ``entry`` is the generated Python closure."""
    __slots__ = ("entry", "arity")


_Closure.__name__ = _Closure.__qualname__ = "UserFunction"
_CLOSED = object()      # the env of a closure: never None, so it is never compiled on its own


def _closure(defn, state, defaults, entry) -> _Closure:
    fn = _Closure(defn, state, _CLOSED, defaults)
    fn.entry = entry
    fn.arity = -1 if defaults else len(defn.params)    # called with this many: no binding to do
    return fn


def _method(recv, attr: str):
    """The built-in method ``recv.attr`` (as the interpreter's e_Call finds it), or None."""
    table = B.METHODS.get(type(recv))
    return table.get(attr) if table else None


# the type sets are frozensets: `type(v) in S` hashes once instead of comparing each member
_BASE = {
    "__builtins__": {}, "_U": _U, "_PYE": _PY_ERRORS, "_pyerr": _pyerr, "_Raised": _Raised,
    "_LE": LimitExceeded, "_AE": AttributeError, "_unbound": unbound_error, "_apply": apply, "_check_int": check_int,
    "_check_size": check_size, "_type": type, "_len": len, "_iter": iter, "_slice": slice,
    "_format": format, "_sjoin": "".join, "_int": int, "_float": float, "_str": str, "_list": list,
    "_tuple": tuple, "_dict": dict, "_NUM": frozenset((int, float)), "_CONT": frozenset((list, tuple, dict)),
    "_ALLOC": frozenset((list, tuple, dict, str)), "_INDEXABLE": frozenset((list, tuple, dict, str)), "_CF": CoordFrame, "_PART": Part, "_new_part": _new_part,
    "_new_frame": _new_frame, "_method": _method, "_closure": _closure, "_APPEND": B.METHODS[list]["append"],
    "_CLOSURE": _Closure, "_UNSEEDED": _UNSEEDED, "_hasattr": hasattr,
}

# (id of the function, limits) -> (function, entry or None, reason); the function is kept alive
_CACHE: dict[tuple[int, Limits], tuple[UserFunction, Optional[Callable], str]] = {}
_MAX_CACHE = 4096


def _interpreted(fn: UserFunction) -> Callable:
    def entry(rt, *args):
        return Interpreter.call_user(rt, fn, list(args), {}, rt.span)
    return entry


class _Lazy:
    """A statically called function, compiled (or given to the interpreter) on its first call."""
    __slots__ = ("fn", "limits", "ns", "name")

    def __init__(self, fn, limits, ns, name):
        self.fn, self.limits, self.ns, self.name = fn, limits, ns, name

    def __call__(self, rt, *args):
        entry = compiled_entry(self.fn, self.limits) or _interpreted(self.fn)
        self.ns[self.name] = entry
        return entry(rt, *args)


def compile_function(fn: UserFunction, limits: Limits) -> tuple[Optional[Callable], str, str]:
    """(entry, reason it is None, generated source) for a top-level function."""
    if fn.env is not None:
        return None, "a nested function (runs on the interpreter with its parent's scope)", ""
    ns = dict(_BASE)
    ns["_G"], ns["_L"] = fn.module.globals, limits
    ns["_MS"] = ModuleState(None, fn.module.globals)
    callees: dict[int, str] = {}

    def callee(target: UserFunction) -> str:
        name = callees.get(id(target))
        if name is None:
            name = callees[id(target)] = f"_c{len(callees)}"
            hit = _CACHE.get((id(target), limits))
            ns[name] = hit[1] if hit and hit[1] else _Lazy(target, limits, ns, name)
        return name
    try:
        src = FunctionCompiler(fn, limits, ns, callee).compile()
    except Unsupported as exc:
        return None, str(exc), ""
    except RecursionError:
        return None, "expression nested too deep for the generator", ""
    try:
        with warnings.catch_warnings():     # `None[1]` after a NameError that always raises first
            warnings.simplefilter("ignore", SyntaxWarning)
            code = compile(src, f"<shapedsl compiled {fn.name}>", "exec")
        exec(code, ns)                      # source generated from IR only
    except (SyntaxError, RecursionError, MemoryError, ValueError) as exc:
        return None, f"generated code does not compile: {type(exc).__name__}: {exc}", src
    entry = ns["_entry"]
    entry.spec = ns.get("_spec")       # the specialised entry (FunctionCompiler.compile), or None
    return entry, "", src


def compiled_entry(fn: UserFunction, limits: Limits) -> Optional[Callable]:
    key = (id(fn), limits)
    hit = _CACHE.get(key)
    if hit is None or hit[0] is not fn:
        entry, reason, _ = compile_function(fn, limits)
        if len(_CACHE) >= _MAX_CACHE:
            _CACHE.clear()
        hit = _CACHE[key] = (fn, entry, reason)
    return hit[1]


def fallback_reason(fn: UserFunction, limits: Limits) -> Optional[str]:
    """Why ``fn`` runs on the interpreter under the compiled path, or None if it is compiled."""
    compiled_entry(fn, limits)
    hit = _CACHE[(id(fn), limits)]
    return None if hit[1] is not None else hit[2]


class CompiledRuntime(Interpreter):
    """An interpreter whose calls of user functions run their generated code where there is some."""

    def call_user(self, fn: UserFunction, args: list, kwargs: dict, span):
        if type(fn) is _Closure:
            entry = fn.entry
        else:
            hit = _CACHE.get((id(fn), self.limits))
            entry = hit[1] if hit is not None and hit[0] is fn else compiled_entry(fn, self.limits)
        if entry is None:
            return Interpreter.call_user(self, fn, args, kwargs, span)
        params, defaults = fn.defn.params, fn.defaults
        n_args, n_required = len(args), len(params) - len(defaults)
        if not kwargs and n_required <= n_args <= len(params):     # positional only: no binding work
            return entry(self, *args, *defaults[n_args - n_required:])
        bound = bind_args(fn, args, kwargs, span)
        return entry(self, *[bound[p.name] for p in params])
