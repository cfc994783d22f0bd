"""``Library.batch``: one library function on many frames x many parameter sets, as NumPy arrays.

Execution ``e = g * len(paramsets) + k`` is frame ``g`` with parameter set ``k``; its parts are
the rows ``parts[offsets[e]:offsets[e + 1]]`` (width, height, depth, x, y, z: the
:mod:`shapedsl.boxes` layout) and ``ok[e]`` says whether it returned valid parts (False: it
raised, hit a limit or returned something that is not a list of valid parts; it then has no
rows).  Every execution computes exactly what ``Library.call`` computes (the backends are
differential-tested against the reference interpreter, and whatever a backend cannot decide
exactly is rerun on the reference path); ``backend`` says which path ran most executions and
``reason`` why any fell back.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from shapedsl.backends.base import GRID_DEFAULT
from shapedsl.diagnostics import ShapeDSLError


@dataclass(frozen=True)
class Batch:
    parts: np.ndarray          # (total, 6) float64: size then centre of every part
    offsets: np.ndarray        # (E + 1,) int64: execution e's parts are parts[offsets[e]:offsets[e + 1]]
    ok: np.ndarray             # (E,) bool: execution e returned valid parts
    backend: str               # "numba" or "reference": what ran most executions
    reason: Optional[str] = None   # why executions ran on the reference path, if any did

    def __len__(self) -> int:
        return len(self.ok)

    def execution(self, e: int) -> np.ndarray:
        """The (n, 6) parts of execution ``e``."""
        return self.parts[self.offsets[e]:self.offsets[e + 1]]


def as_frames(frames) -> np.ndarray:
    """An (n, 6) float64 array of frames (width, height, depth, x, y, z), each finite."""
    try:
        arr = np.asarray(frames, dtype=np.float64)
    except (TypeError, ValueError):
        raise ShapeDSLError("frames must be an (n, 6) array of numbers (width, height, depth, x, y, z)") from None
    if arr.ndim == 1 and arr.shape == (6,):
        arr = arr.reshape(1, 6)
    if arr.ndim != 2 or arr.shape[1] != 6:
        raise ShapeDSLError(f"frames must have shape (n, 6) (width, height, depth, x, y, z), got {arr.shape}")
    if not np.isfinite(arr).all():
        raise ShapeDSLError("frames must be finite")
    return np.ascontiguousarray(arr)


def run_batch(lib, name: str, frames, paramsets=None, limits=None, backend: str = "auto") -> Batch:
    """See :meth:`shapedsl.Library.batch`."""
    from shapedsl.backends.grid import run_grid
    info = lib.functions.get(name)
    if info is None:
        lib.call_raw(name)      # raises the "no function" error
    if info.kind != "library":
        raise ShapeDSLError(f"{name}() is a {info.kind}; batch runs library functions")
    frames = as_frames(frames)
    paramsets = [{}] if paramsets is None else list(paramsets)
    if not all(isinstance(ps, dict) for ps in paramsets):
        raise ShapeDSLError("paramsets must be a list of dicts (parameter name -> value)")
    limits = limits or lib.limits
    if backend == "auto":
        # compiling costs seconds (once; then it is cached on disk): below the cost model's
        # break-even a batch runs on the reference path unless an executor is cached
        backend, min_executions = GRID_DEFAULT, None
    else:
        min_executions = 0
    good, full = complete_paramsets(info, paramsets)
    n, m = len(paramsets), len(good)
    if m == 0:
        return Batch(np.zeros((0, 6)), np.zeros(len(frames) * n + 1, dtype=np.int64),
                     np.zeros(len(frames) * n, dtype=bool), "reference", "no parameter set fits the signature")
    run = run_grid(lib, name, frames, full, limits, backend, min_executions)
    res = run.result
    if m == n:
        return Batch(res.parts, res.offsets, res.ok, run.backend, run.reason)
    # parameter sets that do not fit the signature fail every execution, as Library.call raises
    counts = np.zeros((len(frames), n), dtype=np.int64)
    ok = np.zeros((len(frames), n), dtype=bool)
    counts[:, good] = np.diff(res.offsets).reshape(len(frames), m)
    ok[:, good] = res.ok.reshape(len(frames), m)
    offsets = np.zeros(len(frames) * n + 1, dtype=np.int64)
    np.cumsum(counts.ravel(), out=offsets[1:])
    return Batch(res.parts, offsets, ok.ravel(), run.backend, run.reason)


def complete_paramsets(info, paramsets: list[dict]) -> tuple[list[int], list[dict]]:
    """The indices of the parameter sets that fit ``info``'s typed signature (what
    ``Library.call`` checks before running) and those sets with every default filled in."""
    from shapedsl.runtime.arguments import check_arguments
    params = info.signature.shape_params
    good, full = [], []
    for k, ps in enumerate(paramsets):
        try:
            check_arguments(info, [], ps)
        except ShapeDSLError:
            continue
        good.append(k)
        full.append({p.name: ps[p.name] if p.name in ps else p.default for p in params})
    return good, full
