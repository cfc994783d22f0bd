"""Run a library function on frames x parameter sets on a named backend, exactly.

Parameter sets are grouped by the kinds of their values (an int given to a float parameter is
an int in CPython, so it gets an executor of its own, never a float stand-in); each group runs
on the backend, or on the reference interpreter when the backend declines it or when the group
is too small to be worth compiling (``min_executions``: see :mod:`shapedsl.backends.cost`);
executions the backend marks for ``redo`` are rerun on the
reference interpreter.  The result says which path ran most executions and why any fell back.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from shapedsl.backends import cost
from shapedsl.backends.base import (Declined, GridResult, NotWorthCompiling, concat, get_backend, grid_strings,
                                    group_by_kinds, splice)
from shapedsl.backends.per_call import execute_one, run_reference
from shapedsl.limits import DEFAULT_LIMITS, Limits


@dataclass
class GridRun:
    result: GridResult
    backend: str                         # the backend that ran the most executions
    reason: Optional[str] = None         # why executions fell back to the reference interpreter
    fast_executions: int = 0
    redone: int = 0


def run_grid(lib, name: str, frames: np.ndarray, paramsets: list[dict], limits: Limits = DEFAULT_LIMITS,
             backend: str = "numba", min_executions: Optional[int] = 0) -> GridRun:
    """``min_executions``: compile an executor that is not cached only for a group of at least
    this many executions; None: where the cost model (:mod:`shapedsl.backends.cost`) says
    compiling pays; 0: whenever the backend can."""
    frames = np.ascontiguousarray(np.asarray(frames, dtype=np.float64).reshape(-1, 6))
    info = lib.functions[name]
    names = [p.name for p in info.signature.shape_params]
    n_frames, n = len(frames), len(paramsets)
    reasons: list[str] = []
    try:
        be = get_backend(backend) if info.tier == "subset" else None
        if be is None:
            reasons.append("RestrictedPython tier: runs in the worker process")
        groups = group_by_kinds(names, paramsets)
    except Declined as exc:
        be, groups = None, {}
        reasons.append(str(exc))
    if be is None or backend == "reference":
        res = run_reference(lib, name, frames, paramsets, limits)
        return GridRun(res, "reference", "; ".join(reasons) or None)
    strings = grid_strings(info, paramsets)
    results, fast, redone = [], 0, 0
    for kinds, idx in sorted(groups.items(), key=lambda kv: -len(kv[1])):
        sub = [paramsets[k] for k in idx]
        executions = n_frames * len(sub)
        need = cost.break_even(backend) if min_executions is None else min_executions
        try:
            ex = be.compile(lib, name, kinds, limits, strings, worth=lambda: executions >= need)
            res = ex.run(frames, sub)
            fast += executions
        except Declined as exc:
            why = str(exc)
            if isinstance(exc, NotWorthCompiling):    # the cost model's choice, with its numbers
                why = (f"{executions} executions: the reference path is quicker than compiling "
                       f"(compiling pays from {need}; shapedsl.backends.cost)")
            reasons.append(f"{dict(zip(names, kinds))}: {why}" if len(groups) > 1 else why)
            res = run_reference(lib, name, frames, sub, limits)
        results.append((idx, res))
    merged = results[0][1] if len(results) == 1 and results[0][0] == list(range(n)) else concat(results, n_frames, n)
    if len(merged.redo):
        fixes = {int(e): execute_one(lib, name, frames[e // n], paramsets[e % n], limits) for e in merged.redo}
        redone = len(fixes)
        merged = splice(merged, fixes)
    path = backend if fast * 2 >= n_frames * n and fast else "reference"
    return GridRun(merged, path, "; ".join(reasons) or None, fast, redone)
