"""The backend seam: what a grid backend is, the registry of backends, and the grid runner.

A backend compiles one library function for a tuple of *parameter kinds* (the CPython type of
each shape parameter's value: int ``i``, float ``f``, bool ``b``, str enum ``E``) and runs it on
frames x parameter sets, returning a :class:`GridResult` in CSR form: execution ``g * N + k`` is
frame g with parameter set k, its parts are ``parts[offsets[e]:offsets[e + 1]]`` (rows of size
then centre), ``ok[e]`` says whether it returned valid parts.  An execution a backend cannot
decide exactly is listed in ``redo``; :func:`run_grid` reruns those on the reference interpreter
(the specification), so a backend may stay exact by declining single executions as well as
whole functions.

Backends register by name (:data:`BACKENDS`); importing a backend's module happens only when it
is used, so optional dependencies (numba) fail only then, with an install hint.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Callable, Optional, Protocol

import numpy as np

from shapedsl.limits import DEFAULT_LIMITS, Limits


class Declined(Exception):
    """A backend cannot run this function exactly (the message says why)."""


class NotWorthCompiling(Declined):
    """The workload is smaller than what compiling it would cost (and nothing is cached)."""


@dataclass
class GridResult:
    parts: np.ndarray                    # (total, 6): size then centre
    offsets: np.ndarray                  # (E + 1,) int64
    ok: np.ndarray                       # (E,) bool
    redo: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))   # executions to rerun


class Executor(Protocol):
    kinds: tuple[str, ...]

    def run(self, frames: np.ndarray, paramsets: list[dict]) -> GridResult: ...


class Backend(Protocol):
    name: str

    def compile(self, lib, name: str, kinds: tuple[str, ...], limits: Limits, strings: tuple[str, ...] = (),
                worth: Optional[Callable[[], bool]] = None) -> Executor:
        """An executor for ``name`` on parameters of these kinds, or :class:`Declined`.
        ``strings``: every string a parameter may take.  ``worth``: asked only when compiling
        would cost real time (nothing cached); False declines with :class:`NotWorthCompiling`."""
        ...


# name -> "module:attribute" of a zero-argument factory; the reference interpreter is the spec
BACKENDS: dict[str, str] = {
    "reference": "shapedsl.backends.per_call:ReferenceBackend",
    "numba": "shapedsl.backends.numba.executor:NumbaBackend",
}
GRID_DEFAULT = "numba"
_INSTANCES: dict[str, Backend] = {}


class BackendUnavailable(Declined):
    pass


def get_backend(name: str) -> Backend:
    """The registered backend ``name``; :class:`BackendUnavailable` (with an install hint) when its
    dependency is missing."""
    if name not in _INSTANCES:
        module, attr = BACKENDS[name].split(":")
        try:
            factory = getattr(importlib.import_module(module), attr)
        except ImportError as exc:
            raise BackendUnavailable(f"backend {name} needs a missing package ({exc}); "
                                     "pip install 'shapedsl[fast]'") from None
        _INSTANCES[name] = factory()
    return _INSTANCES[name]


def backend_names(include_reference: bool = True) -> list[str]:
    return [n for n in BACKENDS if include_reference or n != "reference"]


def value_kind(value) -> str:
    """The kind of one parameter value: its CPython type, which decides every operation on it."""
    t = type(value)
    if t is bool:
        return "b"
    if t is int:
        return "i"
    if t is float:
        return "f"
    if t is str:
        return "E"
    raise Declined(f"a parameter value of type {t.__name__}")


def group_by_kinds(names: list[str], paramsets: list[dict]) -> dict[tuple[str, ...], list[int]]:
    """Parameter sets grouped by the kinds of their values (insertion order: most common first
    is not promised; callers sort)."""
    groups: dict[tuple[str, ...], list[int]] = {}
    for k, ps in enumerate(paramsets):
        groups.setdefault(tuple(value_kind(ps[n]) for n in names), []).append(k)
    return groups


def grid_strings(info, paramsets: list[dict]) -> tuple[str, ...]:
    return tuple(sorted({v for ps in paramsets for v in ps.values() if isinstance(v, str)}
                        | {o for p in info.signature.shape_params for o in p.options}))


def concat(results: list[tuple[list[int], GridResult]], n_frames: int, n: int) -> GridResult:
    """Merge per-group results (each over frames x its parameter-set indices) into one grid in
    frame-major order over all n parameter sets."""
    counts = np.zeros(n_frames * n, dtype=np.int64)
    ok = np.zeros(n_frames * n, dtype=bool)
    pieces: dict[int, tuple[GridResult, int]] = {}
    redo = []
    for idx, res in results:
        m = len(idx)
        for g in range(n_frames):
            for j, k in enumerate(idx):
                e = g * n + k
                src = g * m + j
                counts[e] = res.offsets[src + 1] - res.offsets[src]
                ok[e] = res.ok[src]
                pieces[e] = (res, src)
        redo.extend((r // m) * n + idx[r % m] for r in res.redo)
    offsets = np.zeros(n_frames * n + 1, dtype=np.int64)
    np.cumsum(counts, out=offsets[1:])
    parts = np.empty((int(offsets[-1]), 6))
    for e, (res, src) in pieces.items():
        parts[offsets[e]:offsets[e + 1]] = res.parts[res.offsets[src]:res.offsets[src + 1]]
    return GridResult(parts, offsets, ok, np.array(sorted(redo), dtype=np.int64))


def splice(base: GridResult, fixes: dict[int, tuple[bool, np.ndarray]]) -> GridResult:
    """Replace the outcome of some executions (index -> (ok, parts))."""
    if not fixes:
        return GridResult(base.parts, base.offsets, base.ok)
    e_n = len(base.ok)
    counts = np.diff(base.offsets)
    ok = base.ok.copy()
    for e, (good, rows) in fixes.items():
        counts[e] = len(rows)
        ok[e] = good
    offsets = np.zeros(e_n + 1, dtype=np.int64)
    np.cumsum(counts, out=offsets[1:])
    parts = np.empty((int(offsets[-1]), 6))
    for e in range(e_n):
        rows = fixes[e][1] if e in fixes else base.parts[base.offsets[e]:base.offsets[e + 1]]
        parts[offsets[e]:offsets[e + 1]] = rows
    return GridResult(parts, offsets, ok)
