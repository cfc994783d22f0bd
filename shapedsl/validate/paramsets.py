"""ShapeLib stage (d), step 2: the expanded parameter set of a function.

Per parameter, the distinct proposed values: floats merged greedily with a minimum gap
(default 0.025), bools and enums all their values, ints the observed values plus the documented
range.  The cartesian product is capped (default 10,000) by seeded subsampling; the proposed
parameterisations themselves always come first.
"""
from __future__ import annotations

import itertools
import math
import random
from typing import Any, Sequence

from shapedsl.ir import T
from shapedsl.library import FunctionInfo


def merge_floats(values: Sequence[float], gap: float) -> list[float]:
    """Greedy merge: sorted values, keep one whenever it is at least ``gap`` above the last kept."""
    kept: list[float] = []
    for v in sorted(set(values)):
        if not kept or v - kept[-1] >= gap:
            kept.append(v)
    return kept


def candidate_values(info: FunctionInfo, proposed: list[dict], gap: float) -> dict[str, list[Any]]:
    out: dict[str, list[Any]] = {}
    for p in info.signature.shape_params:
        seen = [d[p.name] for d in proposed if p.name in d]
        if p.type is T.BOOL or type(p.default) is bool:
            vals = [False, True]
        elif p.options:
            vals = list(p.options) + [v for v in dict.fromkeys(seen) if v not in p.options]
        elif p.type is T.INT or type(p.default) is int:
            vals = sorted({v for v in seen if type(v) is int} | ({p.default} if type(p.default) is int else set()))
            if p.range:
                lo, hi = int(math.ceil(p.range[0])), int(math.floor(p.range[1]))
                if hi - lo <= 64:
                    vals = sorted(set(vals) | set(range(lo, hi + 1)))
        elif p.type is T.FLOAT or type(p.default) is float:
            vals = merge_floats([float(v) for v in seen if type(v) in (int, float)] or [p.default], gap)
        else:
            vals = list(dict.fromkeys(seen)) or [p.default]
        out[p.name] = vals
    return out


def expand(info: FunctionInfo, proposed: list[dict], gap: float = 0.025, max_sets: int = 10_000,
           seed: int = 0) -> list[dict]:
    """The parameter sets to execute: proposed ones first, then the (capped) cartesian product."""
    names = [p.name for p in info.signature.shape_params]
    first: list[dict] = []
    seen_keys: set[tuple] = set()
    for d in proposed:
        key = tuple(_key(d[n]) for n in names)
        if key not in seen_keys:
            seen_keys.add(key)
            first.append({n: d[n] for n in names})
    if len(first) >= max_sets:
        return first[:max_sets]
    cands = candidate_values(info, proposed, gap)
    axes = [cands[n] for n in names]
    total = math.prod(len(a) for a in axes)
    budget = max_sets - len(first)
    if total <= budget:
        combos = itertools.product(*axes)
    else:
        rng = random.Random(f"{seed}:{info.name}")
        picks = rng.sample(range(total), budget)
        combos = (_unrank(i, axes) for i in sorted(picks))
    out = list(first)
    for combo in combos:
        key = tuple(_key(v) for v in combo)
        if key not in seen_keys:
            seen_keys.add(key)
            out.append(dict(zip(names, combo)))
    return out[:max_sets]


def _unrank(index: int, axes: list[list]) -> tuple:
    out = []
    for axis in reversed(axes):
        index, r = divmod(index, len(axis))
        out.append(axis[r])
    return tuple(reversed(out))


def _key(v):
    return (type(v).__name__, v if not isinstance(v, list) else tuple(v))
