"""Three-way differential runs: one library's function under CPython, under the reference
interpreter and on every registered grid backend, reduced to the mismatches between them.

CPython vs interpreter compares exact outcomes (every part field's repr, or the exception class);
every backend vs the interpreter compares grid results bit for bit (which executions fail, the
part counts, every float's bits, so -0.0 and 0.0 differ).  Used by the regression tests, the
seeded fuzzer slice in the test suite and the long fuzzer run in ``benchmarks/``.
"""
from __future__ import annotations

import signal
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

import shapedsl
from differential import FRAMES, cpython_namespace, run_cpython, run_shapedsl
from shapedsl.backends.base import backend_names
from shapedsl.backends.grid import run_grid
from shapedsl.backends.per_call import run_reference


@dataclass
class Report:
    calls: int = 0                                   # executions compared (per path)
    mismatches: list = field(default_factory=list)   # (where, what) per difference
    declined: dict = field(default_factory=dict)     # backend -> reason it did not run the function
    fast: dict = field(default_factory=dict)         # backend -> executions it ran itself


class _CPythonTimeout(BaseException):
    pass


@contextmanager
def _alarm(seconds: float):
    """CPython has no step limit: a run past ``seconds`` is not compared."""
    def _raise(*_):
        raise _CPythonTimeout()
    old = signal.signal(signal.SIGALRM, _raise)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def _bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).view(np.int64)


def compare(source: str, name: str, paramsets: list[dict], frames=FRAMES, backends=None,
            cpython: bool = True, limits: shapedsl.Limits = shapedsl.Limits()) -> Report:
    """Run ``name`` of the library in ``source`` on frames x paramsets on every path."""
    lib = shapedsl.compile_library(source, "<threeway>", limits=limits)
    rep = Report()
    frames_a = np.array(frames, dtype=np.float64).reshape(-1, 6)
    if cpython:
        ns = cpython_namespace(source, "<threeway>")
        for frame in frames:
            for kw in paramsets:
                try:
                    with _alarm(1.0):
                        cp = run_cpython(ns, name, frame, dict(kw))
                except (_CPythonTimeout, RecursionError, MemoryError):
                    continue
                try:
                    sd = run_shapedsl(lib, name, frame, dict(kw))
                except shapedsl.ResourceLimitError:
                    continue            # the language's limits (int_bits, steps): CPython has none
                if cp != sd:
                    rep.mismatches.append((f"interpreter {kw} {frame}", f"CPython {cp} interpreter {sd}"))
    ref = run_reference(lib, name, frames_a, paramsets, limits)
    rep.calls = len(ref.ok)
    for be in backends or backend_names():
        run = run_grid(lib, name, frames_a, paramsets, limits, backend=be, min_executions=0)
        res = run.result
        if run.reason:
            rep.declined[be] = run.reason
        rep.fast[be] = run.fast_executions
        if not np.array_equal(ref.ok, res.ok):
            bad = np.flatnonzero(ref.ok != res.ok)
            rep.mismatches.append((be, f"ok differs at executions {bad[:5].tolist()}: "
                                       f"reference {ref.ok[bad[:5]].tolist()}"))
        elif not np.array_equal(ref.offsets, res.offsets):
            rep.mismatches.append((be, "part counts differ"))
        elif not np.array_equal(_bits(ref.parts), _bits(res.parts)):
            rep.mismatches.append((be, "part values differ"))
    return rep


def library(body: str, params: str = "", prelude: str = "") -> str:
    """A one-function library ``f(CF, <params>)`` around ``body`` (indented by this helper)."""
    lines = "\n".join("    " + line for line in body.strip("\n").split("\n"))
    return (f"from typing import List\nimport math\n{prelude}\n\n"
            f"def f(CF: CoordFrame{', ' + params if params else ''}) -> List[Part]:\n"
            f"    \"\"\"Regression case.\"\"\"\n{lines}\n")
