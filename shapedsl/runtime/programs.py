"""Executed programs as values: each outermost library call a :class:`Call` (the function, its
frame, every parameter value including defaults, and the parts it returned), a sampler run a
:class:`SampledProgram`.  The interpreter's trace becomes calls here (:func:`calls_from_trace`);
the jitted sampler (``shapedsl.backends.numba.sampler``) decodes into the same values.
"""
from __future__ import annotations

from dataclasses import dataclass

from shapedsl.runtime.boundary import _OUT_AS_IS, copy_out
from shapedsl.values import CoordFrame, Part

_PARTS_ONLY = frozenset((Part,))
_new = object.__new__


@dataclass(frozen=True)
class Call:
    """One call of a library function made by a sampler or program."""
    function: str
    frame: CoordFrame
    params: dict            # parameter name -> value (defaults filled in), in signature order
    parts: tuple            # the parts this call returned (Part values)


@dataclass(frozen=True)
class SampledProgram:
    """One executed sampler run: the seed that reproduces it, the calls it made, its parts."""
    seed: int
    calls: tuple            # of Call, in execution order
    parts: tuple            # the sampler's result (validated Part values)


def _made(cls, **fields):
    """A frozen dataclass instance with these fields, without its generated __init__ (which sets
    each field through object.__setattr__): the same object, made in a third of the time."""
    obj = _new(cls)
    obj.__dict__.update(fields)
    return obj


def calls_from_trace(lib, trace: list) -> tuple:
    """The interpreter's trace (function, bound arguments, result) as :class:`Call` values,
    each copied out of the run as ``Library`` copies a result (``copy_out`` where a value is
    not plain)."""
    calls = []
    names = lib._trace_names     # function -> (frame name, parameter names)
    for name, bound, result in trace:
        if not _OUT_AS_IS.issuperset(map(type, bound.values())):
            bound = copy_out(bound, f"{name}()")
        if type(result) is list and _PARTS_ONLY.issuperset(map(type, result)):
            parts = tuple(result)
        else:
            result = copy_out(result, f"{name}()")
            parts = tuple(p for p in (result if isinstance(result, list) else ()) if isinstance(p, Part))
        sig = names.get(name)
        if sig is None:
            info = lib.functions[name].signature
            sig = names[name] = (info.frame_param.name if info.frame_param is not None else None,
                                 tuple(p.name for p in info.shape_params))
        frame_name, params_names = sig
        call = _new(Call)               # a frozen dataclass, made without its __init__ (see _made)
        call.__dict__.update(function=name, frame=bound.get(frame_name) if frame_name is not None else None,
                             params={n: bound[n] for n in params_names if n in bound}, parts=parts)
        calls.append(call)
    return tuple(calls)
