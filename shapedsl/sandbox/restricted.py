"""The RestrictedPython tier: code outside the subset (a helper class, try/except, a lambda),
compiled with ``compile_restricted`` and run with the full guard set.

This module only ever runs inside the worker process (``shapedsl.sandbox.worker``), never in
the host: RestrictedPython says of itself that it is not a sandbox, so the process boundary
(rlimits, a scrubbed environment, a parent-side kill) is what contains it.

Guards: attribute reads through ``safer_getattr`` (no ``_`` names, no frame or code
attributes), guarded iteration and unpacking, a write guard that allows writes only to lists
and dicts made by the run and to instances of classes the run defined, safe built-ins only,
imports limited to read-only ``typing``/``math``/``random`` facades, and a per-call seeded
``random`` generator.  Names with one leading underscore (``_helper``) are allowed, as in the
subset; dunder names stay forbidden.
"""
from __future__ import annotations

import math
import operator
import random as _random
import types
import typing

from RestrictedPython import RestrictingNodeTransformer, compile_restricted_exec, safe_builtins
from RestrictedPython.Eval import default_guarded_getitem, default_guarded_getiter
from RestrictedPython.Guards import guarded_iter_unpack_sequence, guarded_unpack_sequence, safer_getattr
from RestrictedPython.PrintCollector import PrintCollector

from shapedsl import builtins as B
from shapedsl import pyref


class _Policy(RestrictingNodeTransformer):
    """RestrictedPython's policy, but `_helper` names are fine (dunders are not)."""

    def check_name(self, node, name, allow_magic_methods=False):
        if name and name.startswith("_") and not name.startswith("__") and name != "_":
            return
        return super().check_name(node, name, allow_magic_methods)


class RestrictedCompileError(Exception):
    pass


def compile_source(source: str, filename: str):
    result = compile_restricted_exec(source, filename, policy=_Policy)
    return result


# the same names as the subset's `math` and `random` (one table: shapedsl.builtins)
_MATH_NAMES = tuple(B.MATH.attrs)
_RANDOM_NAMES = tuple(B.RANDOM.attrs)


class _Facade(types.SimpleNamespace):
    """A read-only module: the write guard refuses it, and it has only whitelisted names."""


def _facades(seed: int) -> dict:
    gen = _random.Random(seed)
    return {
        "math": _Facade(**{n: getattr(math, n) for n in _MATH_NAMES}),
        "random": _Facade(**{n: getattr(gen, n) for n in _RANDOM_NAMES}),
        "typing": _Facade(**{n: getattr(typing, n) for n in ("List", "Tuple", "Dict", "Optional", "Any", "Union")}),
    }


_INPLACE = {"+=": operator.iadd, "-=": operator.isub, "*=": operator.imul, "/=": operator.itruediv,
            "//=": operator.ifloordiv, "%=": operator.imod, "**=": operator.ipow}


def make_globals(seed: int, user_classes: set) -> dict:
    facades = _facades(seed)

    def guarded_import(name, globals=None, locals=None, fromlist=(), level=0):
        if level or name not in facades:
            raise ImportError(f"import of {name!r} is not allowed (only typing, math, random)")
        return facades[name]

    def write_guard(ob):
        if type(ob) in (list, dict) or type(ob) in user_classes:
            return ob
        raise TypeError(f"cannot write to a {type(ob).__name__}: it is not the run's own object")

    def build_class(func, name, *bases, **kw):
        for b in bases:
            if b is not object and b not in user_classes:
                raise TypeError(f"class {name} may only derive from classes the library defines")
        cls = __build_class__(func, name, *bases, **kw)
        user_classes.add(cls)
        return cls

    builtins = {k: v for k, v in safe_builtins.items() if k not in ("setattr", "delattr", "id", "hash")}
    builtins.update({
        "__import__": guarded_import, "__build_class__": build_class,
        "min": min, "max": max, "sum": sum, "any": any, "all": all, "sorted": sorted,
        "reversed": reversed, "list": list, "tuple": tuple, "dict": dict, "enumerate": enumerate,
        "zip": zip, "map": map, "filter": filter, "print": lambda *a, **k: None,
    })
    ref = pyref.namespace()
    return {
        "__builtins__": builtins, "__name__": "shapedsl_restricted", "__metaclass__": type,
        "_getattr_": safer_getattr, "_getitem_": default_guarded_getitem,
        "_getiter_": default_guarded_getiter, "_iter_unpack_sequence_": guarded_iter_unpack_sequence,
        "_unpack_sequence_": guarded_unpack_sequence, "_write_": write_guard,
        "_inplacevar_": lambda op, x, y: _INPLACE[op](x, y), "_print_": PrintCollector,
        "_apply_": lambda f, *a, **k: f(*a, **k),
        "Part": ref["Part"], "CoordFrame": ref["CoordFrame"], "make_part": ref["make_part"],
        "group_parts": ref["group_parts"], "List": typing.List, **facades,
    }


def run_function(code, name: str, args: list, kwargs: dict, seed: int):
    """Execute the compiled module in fresh guarded globals and call ``name``."""
    g = make_globals(seed, set())
    exec(code, g)  # the code object comes from compile_restricted, inside the worker process
    fn = g.get(name)
    if not callable(fn):
        raise NameError(f"no function {name!r}")
    args = [g["CoordFrame"](*a["frame"]) if isinstance(a, dict) and set(a) == {"frame"} else a for a in args]
    return fn(*args, **kwargs)
