"""The reference interpreter as a grid backend: every execution through ``Library.call``.

It is the specification the other backends are held to, the fallback for whatever they decline,
and where executions a backend marks for ``redo`` are decided."""
from __future__ import annotations

from dataclasses import dataclass
from operator import attrgetter
from typing import Callable, Optional

import numpy as np

from shapedsl.backends.base import GridResult
from shapedsl.diagnostics import ShapeDSLError
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.values import FIELDS, CoordFrame


_ROW = attrgetter(*FIELDS)      # a part's six numbers: size, then centre


def execute_one(lib, name: str, frame, paramset: dict, limits: Limits) -> tuple[bool, np.ndarray]:
    """One execution's outcome: (returned valid parts, rows of size then centre)."""
    ok, rows = _execute(lib, name, _frame(frame), paramset, limits)
    return ok, np.array(rows, dtype=np.float64).reshape(-1, 6)


def _frame(frame) -> CoordFrame:
    return CoordFrame(*(float(v) for v in frame))


# Library.call's own arguments: a library parameter of one of these names is passed by position
_CALL_KEYWORDS = frozenset(("name", "cf", "seed", "limits"))


def _execute(lib, name: str, cf: CoordFrame, paramset: dict, limits: Limits) -> tuple[bool, list]:
    try:
        if _CALL_KEYWORDS.isdisjoint(paramset):
            parts = lib.call(name, cf, limits=limits, **paramset)
        else:
            params = lib.functions[name].signature.shape_params
            parts = lib.call(name, cf, *(paramset[p.name] if p.name in paramset else p.default for p in params),
                             limits=limits)
    except ShapeDSLError:
        return False, []
    return True, [_ROW(p) for p in parts]


def run_reference(lib, name: str, frames: np.ndarray, paramsets: list[dict],
                  limits: Limits = DEFAULT_LIMITS) -> GridResult:
    """Every (frame, parameter set) through ``Library.call``: one frame object per frame (the
    fast lane checks a frame it has seen once) and one array for all rows at the end."""
    rows, offsets, ok = [], [0], []
    n_rows = 0
    for f in np.asarray(frames, dtype=np.float64).reshape(-1, 6):
        cf = _frame(f)
        for ps in paramsets:
            good, parts = _execute(lib, name, cf, ps, limits)
            ok.append(good)
            rows += parts
            n_rows += len(parts)
            offsets.append(n_rows)
    return GridResult(np.array(rows, dtype=np.float64).reshape(-1, 6), np.array(offsets, dtype=np.int64),
                      np.array(ok, dtype=bool))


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
