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
subset; dunder names stay forbidden, and so does every name RestrictedPython itself uses (its
guards ``_write_``, ``_getattr_``, ..., its temporaries ``_tmp0``, ``_print``), in any position:
a library that could bind one would replace a guard.  Every call gets new globals and its own
Part and CoordFrame classes, so nothing one call (or library) does is visible to another.
"""
from __future__ import annotations

import ast
import inspect
import math
import operator
import re
import sys
import random as _random
import types
import typing

from RestrictedPython import RestrictingNodeTransformer, compile_restricted_exec, safe_builtins
from RestrictedPython.Eval import default_guarded_getitem, default_guarded_getiter
from RestrictedPython.Guards import guarded_iter_unpack_sequence, guarded_unpack_sequence, safer_getattr

from shapedsl.runtime import builtins as B
from shapedsl.frontend import names
from shapedsl.runtime import pyref
from shapedsl.ops import bounded_round


def _names_restricted_python_emits() -> frozenset:
    """Every name the RestrictedPython transformer writes into the code it produces
    (``ast.Name("_getattr_", ...)`` and the like), read from its own source, so that a guard a
    later RestrictedPython adds is reserved without a change here."""
    import RestrictedPython.transformer as T
    names = set()
    for node in ast.walk(ast.parse(inspect.getsource(T))):
        if isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant) \
                and isinstance(node.args[0].value, str) and getattr(node.func, "attr", getattr(node.func, "id", "")) == "Name":
            names.add(node.args[0].value)
    return frozenset(n for n in names if n.startswith("_"))


# names of RestrictedPython's protocol: what it emits, what its guards are called (any
# `_name_`), its temporaries (`_tmp<N>`), and every underscore name the tier's globals define
_RESERVED_SHAPE = re.compile(r"_.*_|_tmp\d*|_print")


def is_reserved(name: str) -> bool:
    return name in RESERVED_NAMES or _RESERVED_SHAPE.fullmatch(name) is not None


class _Policy(RestrictingNodeTransformer):
    """RestrictedPython's policy, but `_helper` names are fine (dunders and RestrictedPython's
    own names are not)."""

    def check_name(self, node, name, allow_magic_methods=False):
        if name and name.startswith("_") and not name.startswith("__") and name != "_":
            if is_reserved(name):
                self.error(node, f'"{name}" is a name RestrictedPython reserves for its guards.')
            return
        return super().check_name(node, name, allow_magic_methods)


class RestrictedCompileError(Exception):
    pass


def compile_source(source: str, filename: str):
    try:
        return compile_restricted_exec(source, filename, policy=_Policy)
    except RecursionError:
        pass
    except (UnicodeError, ValueError) as exc:        # a lone surrogate in a str source, a NUL
        return types.SimpleNamespace(code=None, warnings=(), used_names={},
                                     errors=(f"Line 1: the source cannot be compiled: {exc}",))
    # RestrictedPython's transformer recurses a few Python frames per AST level: a chain of a
    # few hundred operators (which the subset's loader accepts, up to max_expr_terms) exceeds
    # the default recursion limit.  Python-to-Python calls do not grow the C stack (3.11+), so
    # a higher limit for this one compile is safe; past it, a clean error
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, RP_RECURSION_LIMIT))
    try:
        return compile_restricted_exec(source, filename, policy=_Policy)
    except RecursionError:
        line = _deepest_line(source)
        return types.SimpleNamespace(code=None, warnings=(), used_names={}, errors=(
            f"Line {line}: expression nested too deep for the RestrictedPython tier "
            "(split it into several statements)",))
    finally:
        sys.setrecursionlimit(old)


RP_RECURSION_LIMIT = 20_000


def _deepest_line(source: str) -> int:
    """The line of the most deeply nested node (walked without recursion)."""
    try:
        tree = ast.parse(source)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return 1
    best, line = -1, 1
    stack = [(tree, 0, 1)]
    while stack:
        node, depth, at = stack.pop()
        at = getattr(node, "lineno", at)
        if depth > best:
            best, line = depth, at
        stack.extend((c, depth + 1, at) for c in ast.iter_child_nodes(node))
    return line


# the same names as the subset's facades (one whitelist, in shapedsl.runtime.builtins)
_MATH_NAMES = tuple(B.MATH.attrs)
_RANDOM_NAMES = names.RANDOM_FUNCTIONS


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


class _NoPrint:
    """What ``print`` becomes (RestrictedPython rewrites it to ``_print._call_print``): as in
    the subset it prints nothing, and it never turns its arguments into text (a nested aliased
    list would take for ever; ``flush=True`` and ``file=`` are accepted)."""

    def __init__(self, _getattr_=None):
        pass

    def _call_print(self, *objects, **kwargs):
        return None

    def __call__(self):
        return ""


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
        "round": bounded_round,       # CPython's round(7, -10**18) runs for hours
    })
    ref = pyref.namespace(fresh_classes=True)
    return {
        "__builtins__": builtins, "__name__": "shapedsl_restricted", "__metaclass__": type,
        "_getattr_": safer_getattr, "_getitem_": default_guarded_getitem,
        "_getiter_": default_guarded_getiter, "_iter_unpack_sequence_": guarded_iter_unpack_sequence,
        "_unpack_sequence_": guarded_unpack_sequence, "_write_": write_guard,
        "_inplacevar_": lambda op, x, y: _INPLACE[op](x, y), "_print_": _NoPrint,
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


RESERVED_NAMES = _names_restricted_python_emits() | frozenset(
    k for k in make_globals(0, set()) if k.startswith("_"))
