"""The values of a run: user-level exceptions in flight, environments, loaded modules, user
functions, and CPython's rules for binding a call's arguments.  The interpreter
(:mod:`shapedsl.runtime.interp`), its expressions (:mod:`shapedsl.runtime.interp_expr`) and the
compiled path share them.
"""
from __future__ import annotations

from typing import Optional

from shapedsl import ir
from shapedsl.diagnostics import Span
from shapedsl.ops import LimitExceeded

_CONTAINERS = (list, tuple, dict)
_ALLOCATED = (list, tuple, dict, str)
_PY_ERRORS = (ArithmeticError, ValueError, TypeError, LookupError, AttributeError, AssertionError,
              NameError, RuntimeError)


class _Raised(Exception):
    """A user-level exception in flight: CPython class name, message, where."""

    def __init__(self, type_name: str, message: str, span: Span):
        super().__init__(message)
        self.type_name, self.message, self.span = type_name, message, span


GUARDED = (_Raised, LimitExceeded, RecursionError, MemoryError)   # what ends a run, made public by _guard


class Env:
    __slots__ = ("vars", "parent")

    def __init__(self, vars: dict, parent: Optional["Env"]):
        self.vars, self.parent = vars, parent


class ModuleState:
    """A loaded module: its globals (functions, constants, facades, imported names)."""

    def __init__(self, module: ir.Module, globals_: dict):
        self.module = module
        self.globals = globals_
        self.types = None         # shapedsl.analysis.typeinfer.ModuleTypes: the loader's (specialise infers it if absent)


class UserFunction:
    __slots__ = ("defn", "module", "env", "defaults", "is_library")

    def __init__(self, defn: ir.FunctionDef, module: ModuleState, env: Optional[Env], defaults: tuple):
        self.defn, self.module, self.env, self.defaults = defn, module, env, defaults
        # parts are attributed to the outermost library function below a program or sampler
        self.is_library = defn.kind == "library"

    @property
    def name(self) -> str:
        return self.defn.name

    def __repr__(self) -> str:
        return f"<function {self.defn.name}>"


def _pyerr(exc: BaseException, span: Span) -> _Raised:
    if isinstance(exc, RecursionError):
        raise LimitExceeded("call_depth", "nesting too deep at run time")
    return _Raised(type(exc).__name__, str(exc), span)


def unbound_error(name: str, depth: int, span: Span) -> _Raised:
    """Reading a local (``depth`` 0) or enclosing variable that has no value yet."""
    if depth == 0:
        return _Raised("UnboundLocalError", f"cannot access local variable '{name}' "
                       "where it is not associated with a value", span)
    return _Raised("NameError", f"cannot access free variable '{name}' where it is not "
                   "associated with a value in enclosing scope", span)


def bind_args(fn: UserFunction, args: list, kwargs: dict, span: Span) -> dict:
    """Bind a call's arguments to ``fn``'s parameters (defaults filled in), as CPython does,
    raising its TypeError for a bad call."""
    d = fn.defn
    params = d.params
    if len(args) > len(params):
        raise _Raised("TypeError", f"{d.name}() takes {len(params)} positional argument"
                      f"{'s' if len(params) != 1 else ''} but {len(args)} were given", span)
    bound = {p.name: a for p, a in zip(params, args)}
    for k, v in kwargs.items():
        if not any(p.name == k for p in params):
            raise _Raised("TypeError", f"{d.name}() got an unexpected keyword argument '{k}'", span)
        if k in bound:
            raise _Raised("TypeError", f"{d.name}() got multiple values for argument '{k}'", span)
        bound[k] = v
    n_required = len(params) - len(fn.defaults)
    missing = [p.name for p in params[:n_required] if p.name not in bound]
    if missing:
        raise _Raised("TypeError", f"{d.name}() missing {len(missing)} required positional argument"
                      f"{'s' if len(missing) > 1 else ''}: " + " and ".join(f"'{m}'" for m in missing), span)
    for p, default in zip(params[n_required:], fn.defaults):
        bound.setdefault(p.name, default)
    return bound
