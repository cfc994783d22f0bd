"""The fast lane of ``Library.call``: a call plan made once per function, so that a call whose
frame and arguments are plain values costs little more than the generated code it runs.

A :class:`CallPlan` holds what ``Library.call`` would otherwise work out on every call: the
function's compiled entry (``shapedsl.backends.compiled.runtime``), the index of each parameter, the Python
types its typed signature accepts, its enum options, and its defaults.  :meth:`CallPlan.bind`
checks a call's frame and arguments against those and returns the entry's positional arguments,
or None when anything is unusual (an int frame field, a NaN, an unknown keyword, a value of
another type, a list): the caller then takes the general path, which raises the precise error
(``shapedsl.runtime.arguments.check_arguments``, ``copy_in``, ``bind_args``) or does the general work.
So the fast lane accepts a subset of what the general path accepts, and computes the same.
"""
from __future__ import annotations

from typing import Optional

from shapedsl.backends.compiled.specialise import spec_types
from shapedsl.backends.compiled.runtime import CompiledRuntime, compiled_entry
from shapedsl.runtime.interp import GUARDED
from shapedsl.ir import T
from shapedsl.limits import Limits
from shapedsl.values import CoordFrame

_INF = float("inf")
_MISSING = object()
_PLAIN = (int, float, str, bool, type(None))      # values copy_in returns as they are
# what check_arguments accepts per parameter type (bool is not an int here, as there)
_ACCEPTS = {T.FLOAT: frozenset((int, float)), T.INT: frozenset((int,)), T.BOOL: frozenset((bool,)),
            T.STR: frozenset((str,))}
_ANY = frozenset(_PLAIN)
DECLINED = object()          # CallPlan.call: this call takes the general path


class CallPlan:
    """How to call one function of one library quickly (see the module doc)."""
    __slots__ = ("name", "fn", "n_params", "index", "accepts", "options", "defaults", "checked",
                 "loaded", "exact", "defaults_exact", "frame", "required", "last")

    def __init__(self, info, fn):
        params = info.signature.params
        self.name, self.fn = info.name, fn
        self.n_params = len(params)
        self.index = {p.name: i for i, p in enumerate(params) if i > 0}
        self.checked = info.kind == "library"     # the typed signature binds at the boundary
        self.accepts = tuple(_ACCEPTS.get(p.type, _ANY) if self.checked else _ANY for p in params)
        self.options = tuple(frozenset(p.options) if p.options and p.type is T.STR and self.checked else None
                             for p in params)
        self.defaults = tuple(p.default if p.has_default else _MISSING for p in params)
        self.required = _MISSING in self.defaults[1:]     # some parameter after the frame has no default
        # what the function's specialised entry assumes (the frame: bind checks it always)
        spec = spec_types(fn) or (None,) * len(params)
        self.exact = (None,) + tuple(t if t is not CoordFrame else None for t in spec[1:])
        self.defaults_exact = all(t is None or d is _MISSING or type(d) is t
                                  for t, d in zip(self.exact, self.defaults))
        self.frame = None                                  # the last frame that passed bind's check
        self.last = (None, None, None, None)               # see call
        self.loaded: tuple = (None, None, None, [])        # (limits, entry, specialised entry, runtimes)

    def bind(self, cf, args: tuple, kwargs: dict):
        """``(values, exact)``: the entry's arguments for ``(cf, *args, **kwargs)`` and whether
        they hold what the specialised entry assumes; or None (take the general path)."""
        if cf is not self.frame:           # frames are immutable: one that passed, passes
            if type(cf) is not CoordFrame:
                return None
            w, h, d, x, y, z = cf.width, cf.height, cf.depth, cf.x_pos, cf.y_pos, cf.z_pos
            if not (type(w) is float and type(h) is float and type(d) is float and type(x) is float
                    and type(y) is float and type(z) is float and -_INF < w + h + d + x + y + z < _INF):
                return None
            self.frame = cf
        vals = list(self.defaults)
        vals[0] = cf
        if not args and not kwargs:
            return None if self.required else (tuple(vals), self.defaults_exact)
        n = len(args) + 1
        if n > self.n_params:
            return None
        accepts, options, exact = self.accepts, self.options, self.exact
        ok = self.defaults_exact
        for i, v in enumerate(args, 1):
            t = type(v)
            if t not in accepts[i] or (t is float and not -_INF < v < _INF) \
                    or (options[i] is not None and v not in options[i]):
                return None
            if t is not exact[i] and exact[i] is not None:
                ok = False
            vals[i] = v
        if kwargs:
            index = self.index
            for k, v in kwargs.items():
                i = index.get(k)
                if i is None or i < n:
                    return None
                t = type(v)
                if t not in accepts[i] or (t is float and not -_INF < v < _INF) \
                        or (options[i] is not None and v not in options[i]):
                    return None
                if t is not exact[i] and exact[i] is not None:
                    ok = False
                vals[i] = v
        if _MISSING in vals:
            return None
        if not ok:           # a default may be overridden: the values decide
            ok = all(t is None or type(v) is t for t, v in zip(exact, vals))
        return tuple(vals), ok

    def call(self, cf, args: tuple, kwargs: dict, seed, limits: Limits, trace: Optional[list] = None):
        """The compiled entry's result on the bound arguments (``trace``: the interpreter's
        trace list), or :data:`DECLINED` when :meth:`bind` declines or the function has no
        compiled entry under these limits (the caller takes the general path)."""
        loaded = self.loaded               # one tuple, so threads never mix two limits' entries
        if loaded[0] is not limits:
            entry = compiled_entry(self.fn, limits)
            loaded = self.loaded = (limits, entry, getattr(entry, "spec", None), [])
        last = self.last                   # (frame, limits, values, entry) of a call with defaults only
        if last[0] is cf and last[1] is limits and not args and not kwargs:
            vals, entry = last[2], last[3]
        else:
            if loaded[1] is None:
                return DECLINED
            bound = self.bind(cf, args, kwargs)
            if bound is None:
                return DECLINED
            vals, exact = bound
            entry = loaded[2] if exact and loaded[2] is not None else loaded[1]
            if not args and not kwargs:
                self.last = (cf, limits, vals, entry)
        pool = loaded[3]                   # runtimes under these limits whose run ended normally
        try:
            rt = pool.pop()
        except IndexError:
            rt = CompiledRuntime(limits, seed)
        else:
            rt.reset(seed)
        rt.trace = trace
        try:
            result = entry(rt, *vals)
        except GUARDED as exc:
            raise rt.public_error(exc, self.name) from None
        pool.append(rt)    # nothing of the run refers to it now: the result is plain data
        return result


def make_plan(lib, name: str) -> Optional[CallPlan]:
    """A plan for ``lib``'s function ``name``, or None when its calls must take the general
    path: the RestrictedPython tier, a first parameter that is not a frame, or a module with
    mutable state (lists or dicts in globals or defaults, restored around every call)."""
    info = lib.functions[name]
    params = info.signature.params
    if name in lib.python or info.signature.frame_param is None:
        return None
    if not lib._snapshot().empty:      # module state that calls restore: the general path
        return None
    if any(p.has_default and type(p.default) not in _PLAIN for p in params):
        return None
    return CallPlan(info, lib.state.globals[name])


