"""The reference interpreter as a grid backend: every execution through ``Library.call``.

It is the specification the other backends are held to, the fallback for whatever they decline,
and where executions a backend marks for ``redo`` are decided."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from shapedsl.backends.base import GridResult
from shapedsl.diagnostics import ShapeDSLError
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.values import CoordFrame


def execute_one(lib, name: str, frame, paramset: dict, limits: Limits) -> tuple[bool, np.ndarray]:
    """One execution's outcome: (returned valid parts, rows of size then centre)."""
    try:
        parts = lib.call(name, CoordFrame(*(float(v) for v in frame)), limits=limits, **paramset)
    except ShapeDSLError:
        return False, np.zeros((0, 6))
    return True, np.array([[float(v) for v in p.as_tuple()] for p in parts], dtype=np.float64).reshape(-1, 6)


def run_reference(lib, name: str, frames: np.ndarray, paramsets: list[dict],
                  limits: Limits = DEFAULT_LIMITS) -> GridResult:
    rows, offsets, ok = [], [0], []
    for f in np.asarray(frames, dtype=np.float64).reshape(-1, 6):
        for ps in paramsets:
            good, parts = execute_one(lib, name, f, ps, limits)
            ok.append(good)
            rows.append(parts)
            offsets.append(offsets[-1] + len(parts))
    parts = np.concatenate(rows) if rows else np.zeros((0, 6))
    return GridResult(parts.reshape(-1, 6), np.array(offsets, dtype=np.int64), np.array(ok, dtype=bool))


@dataclass
class ReferenceExecutor:
    lib: object
    name: str
    kinds: tuple[str, ...]
    limits: Limits

    def run(self, frames: np.ndarray, paramsets: list[dict]) -> GridResult:
        return run_reference(self.lib, self.name, frames, paramsets, self.limits)


class ReferenceBackend:
    name = "reference"

    def compile(self, lib, name: str, kinds: tuple[str, ...], limits: Limits = DEFAULT_LIMITS,
                strings: tuple[str, ...] = (), worth: Optional[Callable[[], bool]] = None) -> ReferenceExecutor:
        return ReferenceExecutor(lib, name, kinds, limits)
