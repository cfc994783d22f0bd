"""The cost model: when compiling a function for a grid backend beats running it as it is.

A grid of E executions costs, on each path (CPU seconds, one core):

- the reference path (``Library.call``: the compiled Python of :mod:`shapedsl.backends.compiled.compiler`, per
  execution): ``E * EXECUTION_SECONDS["reference"]``;
- a jitted backend: ``COMPILE_SECONDS[backend]`` once per function and parameter kinds (code
  generation plus numba's compilation; nothing when its module is already in the on-disk cache,
  which the backend checks before asking) plus ``E * EXECUTION_SECONDS[backend]``.  The first
  compilation in a process costs ``STARTUP_SECONDS[backend]`` more (numba's own start-up); the
  rule leaves it out on purpose: counting it per grid would keep a run of many grids just
  above the break-even on the slower path for ever, and leaving it out costs at most that much
  once per process.

Compiling is worth it when it is cheaper: ``E >= break_even(backend)``.  The matching of
validation has the same choice (:func:`kernel_worth_compiling`): the numba kernel costs
``MATCH_KERNEL_COMPILE_SECONDS`` once per process, the same algorithm on Python floats
``hungarian_seconds(n)`` per assignment it has to solve (the rule does not look for a kernel in
numba's cache: a warm run matches on Python floats too, which for validation's batches is
about as fast as the kernel, 2 us per execution plus 11 us per 4 x 4 assignment against the
kernel's 11 us per execution).

The constants were measured on the project's 2-core machine (``benchmarks/validate.py
--constants`` measures them again: medians over implementation 0 of each of the chair
example's functions, CPU time in one process); a faster or slower machine scales both sides alike,
so the break-even stays about where it is.  The model only chooses a path: every path computes
the same results.
"""
from __future__ import annotations

import math

#: generating and numba-compiling one function for one tuple of parameter kinds, cold
#: (chair: 2.4-5.5 s per implementation, median 2.9 s)
COMPILE_SECONDS: dict[str, float] = {"numba": 3.0}

#: the first compilation in a process costs this much more (chair: 10.2-10.7 s, not 3); not
#: part of the rule (see the module doc)
STARTUP_SECONDS: dict[str, float] = {"numba": 7.0}

#: one execution of a typical library function (chair: 4-8 parts, a few loops; reference
#: 24-40 us, median 30; numba 1.5-2.6 us)
EXECUTION_SECONDS: dict[str, float] = {"reference": 35e-6, "numba": 2.0e-6}

#: compiling the matching kernel (``shapedsl.validate.kernel``) when it is not cached
MATCH_KERNEL_COMPILE_SECONDS = 3.0

def break_even(backend: str = "numba") -> int:
    """The smallest grid (executions) for which compiling ``backend`` beats the reference path;
    0 for a backend the model does not know."""
    if backend not in COMPILE_SECONDS:
        return 0
    saved = EXECUTION_SECONDS["reference"] - EXECUTION_SECONDS[backend]
    return math.ceil(COMPILE_SECONDS[backend] / saved)


def worth_compiling(executions: int, backend: str = "numba") -> bool:
    return executions >= break_even(backend)


def hungarian_seconds(n: int) -> float:
    """One n x n assignment on Python floats (``metric.hungarian``: 11 us at n = 4, 150 us at
    n = 16)."""
    return 3e-6 + 0.55e-6 * n * n


def kernel_worth_compiling(spent: float, next_batch: float) -> bool:
    """Whether to compile the matching kernel now, having spent ``spent`` (model seconds) on
    Python assignments in this process, with ``next_batch`` more to do: once the Python path
    would have cost as much as compiling, compile (so a run never pays more than twice the
    cheaper choice, whatever its size, without knowing its size in advance)."""
    return spent + next_batch >= MATCH_KERNEL_COMPILE_SECONDS


# ------------------------------------------------------------------ samplers (Library.sample)
#: generating and numba-compiling a sampler module (the sampler and every function it calls),
#: cold (chair: 31-34 CPU-s); and loading it when its module is in the on-disk cache (0.7-0.8 s)
SAMPLER_COMPILE_SECONDS = {"cold": 35.0, "cached": 1.0}

#: one chair program sampled, executed and returned as Python values, read as a stream
#: (benchmarks/sample.py; the jitted kernel itself takes ~15 us, the rest is making the
#: program's Part, Call and CoordFrame objects)
SAMPLE_SECONDS: dict[str, float] = {"reference": 90e-6, "numba": 76e-6}


def sampler_break_even(cached: bool) -> int:
    """The fewest programs for which jitting the sampler beats the reference path."""
    saved = SAMPLE_SECONDS["reference"] - SAMPLE_SECONDS["numba"]
    return math.ceil(SAMPLER_COMPILE_SECONDS["cached" if cached else "cold"] / saved)


def sampler_worth_compiling(programs: int, cached: bool) -> bool:
    return programs >= sampler_break_even(cached)
