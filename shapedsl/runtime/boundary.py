"""Values crossing the boundary of a run: what callers pass in (:func:`copy_in`,
:func:`to_frame`), what a run hands back (:func:`copy_out`, :func:`validate_parts`) and the rows
the worker process sends (:func:`parts_to_wire`, :func:`parts_from_wire`).

Every path that returns parts to a caller (``Library.call`` in process, the worker, the compiled
fast lane, samplers) checks them here, so they all accept and refuse the same results.
"""
from __future__ import annotations

import math

from shapedsl.diagnostics import InvalidOutputError, ResourceLimitError, ShapeDSLError, Span, error
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.values import FIELDS, CoordFrame, Part

_INF = math.inf


def copy_in(value):
    """Copy caller data into a run: lists and dicts are rebuilt; everything else is immutable."""
    if isinstance(value, list):
        return [copy_in(v) for v in value]
    if isinstance(value, tuple):
        return tuple(copy_in(v) for v in value)
    if isinstance(value, dict):
        return {copy_in(k): copy_in(v) for k, v in value.items()}
    if isinstance(value, (CoordFrame, Part, int, float, str, bool, type(None))):
        if isinstance(value, float) and not math.isfinite(value):
            raise ShapeDSLError(f"argument {value!r} is not finite",
                                [error("SD304", Span.unknown(), f"argument {value!r} is not finite")])
        return value
    if all(hasattr(value, k) for k in FIELDS):      # a CoordFrame-like object from another library
        return to_frame(value)
    raise ShapeDSLError(f"argument of type {type(value).__name__} cannot be passed to a shapedsl function")


def copy_out(value, where: str, depth: int = 0):
    """What a run returns to its caller: plain data only, never a live iterator that would
    run user code outside the sandbox when consumed."""
    if isinstance(value, (int, float, str, bool, type(None), CoordFrame, Part, range)):
        return value
    if depth > 100:
        raise InvalidOutputError(f"{where} returned values nested too deep")
    if isinstance(value, list):
        return [copy_out(v, where, depth + 1) for v in value]
    if isinstance(value, tuple):
        return tuple(copy_out(v, where, depth + 1) for v in value)
    if isinstance(value, dict):
        return {copy_out(k, where, depth + 1): copy_out(v, where, depth + 1) for k, v in value.items()}
    raise InvalidOutputError(f"{where} returned a {type(value).__name__}, which cannot leave the sandbox")


_OUT_AS_IS = frozenset((int, float, str, bool, type(None), CoordFrame, Part))


def to_frame(cf) -> CoordFrame:
    if type(cf) is CoordFrame and all(type(v) in _NUMBER and -_INF < v < _INF for v in cf.as_tuple()):
        return cf                 # immutable: the caller's frame itself is safe to pass in
    if isinstance(cf, CoordFrame):
        vals = cf.as_tuple()
    elif isinstance(cf, (list, tuple)) and len(cf) == 6:
        vals = tuple(cf)
    elif all(hasattr(cf, k) for k in FIELDS):
        vals = tuple(getattr(cf, k) for k in FIELDS)
    else:
        raise ShapeDSLError(f"expected a CoordFrame, got {type(cf).__name__}")
    for k, v in zip(FIELDS, vals):
        if type(v) not in (int, float) or not math.isfinite(v):
            raise ShapeDSLError(f"CoordFrame.{k} must be a finite number, got {v!r}")
    return CoordFrame(*vals)



_NUMBER = (int, float)


def validate_parts(result, where: str, span: Span | None = None, limits: Limits = DEFAULT_LIMITS) -> list[Part]:
    """A function's output must be a list of finite, positive-size parts."""
    if not isinstance(result, list):
        raise InvalidOutputError(f"{where} returned {type(result).__name__}, not a list of parts", span)
    if len(result) > limits.parts:
        raise ResourceLimitError("parts", f"{where} returned {len(result)} parts (limit {limits.parts})", span)
    if plain_parts(result, limits.parts):     # the common case, checked in one pass
        return list(result)
    for i, p in enumerate(result):
        if not isinstance(p, Part):
            raise InvalidOutputError(f"{where} returned a list whose item {i} is a {type(p).__name__}, not a Part", span)
        if p.name is not None and not isinstance(p.name, str):
            raise InvalidOutputError(f"{where}: part {i} has a name of type {type(p.name).__name__} (names are strings)", span)
        label = f"part {i}" + (f" ('{p.name}')" if p.name else "")
        for k, v in zip(FIELDS, p.as_tuple()):
            if type(v) not in (int, float):
                raise InvalidOutputError(f"{where}: {label} has {k} of type {type(v).__name__}", span)
            if not math.isfinite(v):
                raise InvalidOutputError(f"{where}: {label} has non-finite {k} = {v!r}", span)
        for k in FIELDS[:3]:
            v = getattr(p, k)
            if v <= 0:
                raise InvalidOutputError(f"{where}: {label} has {k} = {v!r} (sizes must be > 0)", span)
    return list(result)


def parts_to_wire(parts: list[Part]) -> list[list]:
    """Validated parts as rows for the worker's JSON channel: the six fields keep their type
    (JSON keeps 1 and 1.0 apart), then name and origin."""
    return [list(p._state()) for p in parts]


def parts_from_wire(rows, function: str, span: Span | None = None, limits: Limits = DEFAULT_LIMITS) -> list[Part]:
    """The worker's rows back as Parts, checked as an in-process call's result is
    (:func:`validate_parts`): a worker call and an in-process call return the same parts."""
    if not isinstance(rows, list) or not all(isinstance(r, list) and len(r) == 8 for r in rows):
        raise ShapeDSLError("the worker sent a malformed part")
    parts = []
    for r in rows:
        if not (all(type(v) in _NUMBER for v in r[:6]) and all(v is None or isinstance(v, str) for v in r[6:])):
            raise ShapeDSLError("the worker sent a malformed part")
        parts.append(Part(*r[:6], name=r[6], origin=r[7]))
    return validate_parts(parts, f"{function}()", span, limits)


def plain_parts(result, limit: int, _type=type, _Part=Part, _float=float, _str=str, _list=list) -> bool:
    """Whether a run's result is a list of at most ``limit`` parts whose fields are floats, sizes
    positive, all finite, names None or a str: a subset of what ``validate_parts`` accepts (int
    fields, or floats whose sum overflows, take its general loop), checked fast."""
    if _type(result) is not _list or len(result) > limit:
        return False
    for p in result:
        if _type(p) is not _Part:
            return False
        if p._valid is True:         # made by the compiled path and proved so (_new_part with floats=True)
            continue
        w, h, d, x, y, z = p.width, p.height, p.depth, p.x_pos, p.y_pos, p.z_pos
        if not (_type(w) is _float and _type(h) is _float and _type(d) is _float and _type(x) is _float
                and _type(y) is _float and _type(z) is _float and w > 0.0 and h > 0.0 and d > 0.0
                and -_INF < w + h + d + x + y + z < _INF):
            return False
        n = p.name
        if n is not None and _type(n) is not _str:
            return False
    return True
