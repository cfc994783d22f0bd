"""Run the same library under CPython (shapedsl.runtime.pyref) and under the reference interpreter,
and reduce both outcomes to comparable values: exact reprs of every part field (so int vs
float and the last bit of a float count) or the CPython exception class name."""
from __future__ import annotations

import math
import os
import random
import zlib

import shapedsl
from shapedsl.check import probes as probe_values
from shapedsl.runtime import pyref
from shapedsl.library import NO_DEFAULT
from shapedsl.values import FIELDS

FRAMES = [(0.8, 0.6, 0.7, 0.1, -0.2, 0.05), (1.0, 1.0, 1.0, 0.0, 0.0, 0.0), (0.45, 1.3, 0.35, -0.4, 0.6, 0.25)]

# The differential tests run every case with SHAPEDSL_FULL_DIFFERENTIAL=1 (the long run); by
# default the chair library and a fixed slice of the rest, 1 in ``slice`` by a stable hash of the
# case id, so the same cases run everywhere (a slice of 1 in 10 is part of the slice of 1 in 5:
# the numba modules of the smaller one are compiled by the larger one's test already).
FULL_DIFFERENTIAL = os.environ.get("SHAPEDSL_FULL_DIFFERENTIAL") == "1"


def in_default_slice(case_id: str, slice: int) -> bool:
    return FULL_DIFFERENTIAL or case_id.startswith("examples/chair/library.py") or \
        zlib.crc32(case_id.encode()) % slice == 0


def _fields(p):
    return tuple(repr(getattr(p, k)) for k in FIELDS) + (repr(getattr(p, "name", None)),)


def _valid(p) -> bool:
    vals = [getattr(p, k, None) for k in FIELDS]
    return all(type(v) in (int, float) and math.isfinite(v) for v in vals) and all(v > 0 for v in vals[:3])


def normalise_cpython(result):
    if not isinstance(result, list):
        return ("InvalidOutput",)
    if not all(all(hasattr(p, k) for k in FIELDS) and _valid(p) for p in result):
        return ("InvalidOutput",)
    return ("ok", tuple(_fields(p) for p in result))


def run_cpython(ns, name, frame, kwargs, seed=0):
    random.seed(seed)
    try:
        cf = ns["CoordFrame"](*frame)
        return normalise_cpython(ns[name](cf, **kwargs))
    except Exception as exc:  # noqa: BLE001 - any CPython exception is an outcome
        return ("raise", type(exc).__name__)


def run_shapedsl(lib, name, frame, kwargs, seed=0):
    try:
        parts = lib.call(name, shapedsl.CoordFrame(*frame), seed=seed, **kwargs)
        return ("ok", tuple(_fields(p) for p in parts))
    except shapedsl.UserCodeError as exc:
        return ("raise", exc.error_type)
    except shapedsl.InvalidOutputError:
        return ("InvalidOutput",)


def cpython_namespace(source: str, filename: str) -> dict:
    ns = pyref.namespace()
    exec(compile(source, filename, "exec"), ns)  # the test corpus is ours, not untrusted
    # a copied preamble redefines Part/CoordFrame; the language uses the built-in ones
    fresh = pyref.namespace()
    for k in ("Part", "CoordFrame", "make_part", "group_parts"):
        ns[k] = fresh[k]
    for k, v in list(ns.items()):
        if callable(v) and getattr(v, "__globals__", None) is ns:
            pass
    return ns


def parameter_sets(info, rng: random.Random, n: int = 4):
    params = [p for p in info.signature.shape_params]
    if any(p.default is NO_DEFAULT for p in params):
        # no defaults (LLM interfaces often have none): the values check's probes use
        doms, missing = probe_values.domains(params)
        if missing:
            return []
        base = probe_values.typical(doms)
        return [base] + [dict(base, **{k: v}) for k, d in doms.items() for v in d.variations()] + \
            [probe_values.draw(doms, rng) for _ in range(n)]
    base = {p.name: p.default for p in params}
    out = [dict(base)]
    for p in params:
        d = p.default
        if type(d) is bool:
            out.append(dict(base, **{p.name: not d}))
        elif p.options:
            out.extend(dict(base, **{p.name: o}) for o in p.options if o != d)
        elif type(d) is int:
            out.extend(dict(base, **{p.name: v}) for v in (d + 1, max(0, d - 1), d + 3))
        elif type(d) is float:
            out.append(dict(base, **{p.name: d * 0.7}))
            out.append(dict(base, **{p.name: d * 1.3}))
    for _ in range(n):
        s = {}
        for p in params:
            d = p.default
            if type(d) is bool:
                s[p.name] = rng.random() < 0.5
            elif p.options:
                s[p.name] = rng.choice(p.options)
            elif type(d) is int:
                s[p.name] = rng.randint(max(0, d - 2), d + 3)
            elif type(d) is float:
                lo, hi = p.range or (d * 0.5, d * 1.5)
                s[p.name] = rng.uniform(lo, hi)
            else:
                s[p.name] = d
        out.append(s)
    return out


def outcomes(lib, ns, rng: random.Random):
    """Every compared case of one library: (function, kwargs, frame, seed, CPython's outcome,
    shapedsl's outcome), for each library function and sampler."""
    for name, info in lib.functions.items():
        if info.kind not in ("library", "sampler"):
            continue
        sets = parameter_sets(info, rng) if info.kind == "library" else [{}]
        for kwargs in sets:
            for frame in FRAMES:
                for seed in ((0,) if info.kind == "library" else (0, 1, 7)):
                    yield (name, kwargs, frame, seed, run_cpython(ns, name, frame, kwargs, seed),
                           run_shapedsl(lib, name, frame, kwargs, seed))
