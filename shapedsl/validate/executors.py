"""Execute one implementation on every (group frame, parameter set) pair.

Two paths with one result format, CSR arrays ``(parts, offsets, ok)`` over executions in
frame-major order (execution ``g * N + k`` is frame g with parameter set k):

- ``fast``: a compiled grid backend (``shapedsl.backends``; numba by default) where the cost
  model (``shapedsl.backends.cost``) says compiling pays, else the reference path;
- ``reference``: the reference interpreter through the public API (``Library.call``).

A function the fast path cannot translate runs on the reference path, and the result says so.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from shapedsl.backends.base import GRID_DEFAULT
from shapedsl.backends.grid import run_grid
from shapedsl.library import Library
from shapedsl.limits import DEFAULT_LIMITS, Limits


@dataclass
class Executed:
    parts: np.ndarray       # (total, 6): size then centre
    offsets: np.ndarray     # (E + 1,)
    ok: np.ndarray          # (E,) bool
    path: str               # "fast" | "reference"
    reason: Optional[str] = None   # why the fast path was not taken


def run_reference(lib: Library, name: str, frames: np.ndarray, paramsets: list[dict],
                  limits: Limits = DEFAULT_LIMITS) -> Executed:
    from shapedsl.backends.per_call import run_reference as _run
    res = _run(lib, name, frames, paramsets, limits)
    return Executed(res.parts, res.offsets, res.ok, "reference")


def run_fast(lib: Library, name: str, frames: np.ndarray, paramsets: list[dict],
             limits: Limits = DEFAULT_LIMITS, min_executions: Optional[int] = None,
             backend: str = GRID_DEFAULT) -> Executed:
    """A compiled grid backend, falling back to the reference path (with the reason) where it
    declines or where compiling would cost more than it saves (``min_executions``: compile an
    uncached executor only for this many executions; None: the cost model's break-even,
    :mod:`shapedsl.backends.cost`; 0: whenever the backend can); see ``shapedsl.backends.grid``."""
    g = run_grid(lib, name, frames, paramsets, limits, backend, min_executions)
    path = "fast" if g.backend != "reference" else "reference"
    return Executed(g.result.parts, g.result.offsets, g.result.ok, path, g.reason)


def run(lib: Library, name: str, frames: np.ndarray, paramsets: list[dict], fast: bool = True,
        limits: Limits = DEFAULT_LIMITS, min_executions: Optional[int] = None) -> Executed:
    if fast:
        return run_fast(lib, name, frames, paramsets, limits, min_executions)
    return run_reference(lib, name, frames, paramsets, limits)
