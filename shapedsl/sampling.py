"""Executed programs drawn from a library's sampler: the data the recognition networks learn from.

A sampler (``sample_shape(CF)``) calls library functions; each outermost call becomes one
:class:`Call` (the function, its frame, every parameter value including defaults, and the parts
it returned), and the sampler's own result is the shape.  ``Library.sample`` yields these
(values defined in :mod:`shapedsl.runtime.programs`, which the jitted sampler decodes into).
"""
from __future__ import annotations

from typing import Iterator, Optional

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.runtime.programs import Call, SampledProgram, _made, calls_from_trace  # noqa: F401  (the API names)
from shapedsl.values import CoordFrame


def sample(lib, n: int, seed: int = 0, sampler: str = "sample_shape",
           frame: Optional[CoordFrame] = None, skip_errors: bool = True, backend: str = "auto") -> "Samples":
    """The ``n`` executed programs of ``sampler``, seeds ``seed, seed + 1, ...`` (see :class:`Samples`)."""
    return Samples(lib, n, seed, sampler, frame, skip_errors, backend)


class Samples:
    """An iterator over ``n`` executed programs from ``sampler``, seeds ``seed, seed + 1, ...``.

    A run that raises (a sampler bug on some seed) is skipped when ``skip_errors`` and does not
    count towards ``n``; at most ``10 * n + 100`` seeds are tried, so a sampler that always
    fails ends the iteration instead of looping forever.

    ``backend``: ``"numba"`` runs the sampler jitted (:mod:`shapedsl.backends.numba.sampler`:
    CPython's ``random`` bit for bit, a chunk of seeds per call) where it translates, any seed
    it cannot decide on the reference path; ``"reference"`` runs every seed through
    ``Library.call_traced``; ``"auto"`` jits when the cost model says the run is long enough
    (``shapedsl.backends.cost.sampler_worth_compiling``).  Every path yields the same programs.
    After the first program, ``.backend`` names the path that ran and ``.reason`` says why it
    is not numba, if it is not.
    """

    CHUNK = 2048                 # seeds per jitted call

    def __init__(self, lib, n: int, seed: int, sampler: str, frame, skip_errors: bool, backend: str):
        if backend not in ("auto", "numba", "reference"):
            raise ShapeDSLError(f"unknown sampling backend {backend!r} (auto, numba, reference)")
        self.lib, self.n, self.seed, self.sampler, self.skip_errors = lib, n, seed, sampler, skip_errors
        self.frame = frame if frame is not None else CoordFrame(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
        self.requested = backend
        self.backend: Optional[str] = None
        self.reason: Optional[str] = None
        self._it = self._programs()

    def __iter__(self) -> "Samples":
        return self

    def __next__(self) -> SampledProgram:
        return next(self._it)

    def _programs(self) -> Iterator[SampledProgram]:
        executor = self._executor()
        self.backend = "numba" if executor is not None else "reference"
        made, s, end = 0, self.seed, self.seed + 10 * self.n + 100
        while made < self.n and s < end:
            if executor is None:
                seeds, chunk = [s], None
            else:
                seeds = list(range(s, min(end, s + max(16, min(self.CHUNK, 2 * (self.n - made))))))
                chunk = executor.execute(seeds, [self.frame] * len(seeds))
            for i, k in enumerate(seeds):
                program = chunk.program(i) if chunk is not None else None
                if program is None:
                    program = self._reference(k)
                if program is None:
                    continue
                yield program
                made += 1
                if made == self.n:
                    return
            s = seeds[-1] + 1

    def _reference(self, s: int) -> Optional[SampledProgram]:
        try:
            parts, calls = self.lib.call_traced(self.sampler, self.frame, seed=s)
        except ShapeDSLError:
            if not self.skip_errors:
                raise
            return None
        return _made(SampledProgram, seed=s, calls=calls, parts=tuple(parts))

    def _executor(self):
        """The jitted sampler this run uses, or None (``reason`` says why)."""
        if self.requested == "reference":
            self.reason = "the reference path was asked for"
            return None
        from shapedsl.backends.numba.sampler import sampler_for   # imports numba (the [fast] extra)
        executor, self.reason = sampler_for(self.lib, self.sampler, self.frame, self.n,
                                            force=self.requested == "numba")
        return executor
