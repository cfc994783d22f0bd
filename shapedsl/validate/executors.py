"""Execute one implementation on every (group frame, parameter set) pair.

Two paths with one result format, CSR arrays ``(parts, offsets, ok)`` over executions in
frame-major order (execution ``g * N + k`` is frame g with parameter set k):

- ``fast``: the numba executor generated from the IR (``shapedsl.backends.numba_exec``);
- ``reference``: the reference interpreter through the public API (``Library.call``).

A function the fast path cannot translate runs on the reference path, and the result says so.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import Library
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.values import CoordFrame


@dataclass
class Executed:
    parts: np.ndarray       # (total, 6): size then centre
    offsets: np.ndarray     # (E + 1,)
    ok: np.ndarray          # (E,) bool
    path: str               # "fast" | "reference"
    reason: Optional[str] = None   # why the fast path was not taken


def run_reference(lib: Library, name: str, frames: np.ndarray, paramsets: list[dict],
                  limits: Limits = DEFAULT_LIMITS) -> Executed:
    rows: list[tuple] = []
    offsets = [0]
    ok = []
    for f in frames:
        cf = CoordFrame(*(float(v) for v in f))
        for ps in paramsets:
            try:
                parts = lib.call(name, cf, limits=limits, **ps)
            except ShapeDSLError:
                ok.append(False)
                offsets.append(len(rows))
                continue
            rows.extend(tuple(float(v) for v in p.as_tuple()) for p in parts)
            ok.append(True)
            offsets.append(len(rows))
    return Executed(np.array(rows, dtype=np.float64).reshape(-1, 6), np.array(offsets, dtype=np.int64),
                    np.array(ok, dtype=bool), "reference")


# Compiling one implementation costs about 1-2 s the first time (then it loads from the
# on-disk cache in milliseconds); the interpreter runs about 1,500-5,000 executions a second.
FAST_MIN_EXECUTIONS = 1500


def run_fast(lib: Library, name: str, frames: np.ndarray, paramsets: list[dict],
             limits: Limits = DEFAULT_LIMITS, min_executions: int = FAST_MIN_EXECUTIONS) -> Executed:
    """The numba path, falling back to the reference path (with the reason) when needed."""
    try:
        from shapedsl.backends.numba_codegen import Unsupported
        from shapedsl.backends.numba_exec import compile_batch
    except ImportError as exc:   # numba not installed: the `fast` extra
        ex = run_reference(lib, name, frames, paramsets, limits)
        ex.reason = f"numba is not installed ({exc}); pip install 'shapedsl[fast]'"
        return ex
    if lib.functions[name].tier != "subset":
        ex = run_reference(lib, name, frames, paramsets, limits)
        ex.reason = "RestrictedPython tier: runs in the worker process"
        return ex
    try:
        batch = compile_batch(lib, name, paramsets, limits, min_executions=min_executions,
                              executions=len(frames) * len(paramsets))
    except Unsupported as exc:
        ex = run_reference(lib, name, frames, paramsets, limits)
        ex.reason = str(exc)
        return ex
    names = [p.name for p in lib.functions[name].signature.shape_params]
    parts, offsets, ok = batch.run(np.asarray(frames, dtype=np.float64).reshape(-1, 6), paramsets, names)
    return Executed(parts, offsets, ok, "fast")


def run(lib: Library, name: str, frames: np.ndarray, paramsets: list[dict], fast: bool = True,
        limits: Limits = DEFAULT_LIMITS, min_executions: int = FAST_MIN_EXECUTIONS) -> Executed:
    if fast:
        return run_fast(lib, name, frames, paramsets, limits, min_executions)
    return run_reference(lib, name, frames, paramsets, limits)
