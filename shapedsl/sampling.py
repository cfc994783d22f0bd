"""Executed programs drawn from a library's sampler: the data the recognition networks learn from.

A sampler (``sample_shape(CF)``) calls library functions; each outermost call becomes one
:class:`Call` (the function, its frame, every parameter value including defaults, and the parts
it returned), and the sampler's own result is the shape.  ``Library.sample`` yields these.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Iterator, Optional

from shapedsl.values import CoordFrame, Part

if TYPE_CHECKING:  # pragma: no cover
    from shapedsl.library import Library


_PARTS_ONLY = frozenset((Part,))
_new = object.__new__


@dataclass(frozen=True)
class Call:
    """One call of a library function made by a sampler or program."""
    function: str
    frame: CoordFrame
    params: dict            # parameter name -> value (defaults filled in), in signature order
    parts: tuple            # the parts this call returned (Part values)


@dataclass(frozen=True)
class SampledProgram:
    """One executed sampler run: the seed that reproduces it, the calls it made, its parts."""
    seed: int
    calls: tuple            # of Call, in execution order
    parts: tuple            # the sampler's result (validated Part values)


def _made(cls, **fields):
    """A frozen dataclass instance with these fields, without its generated __init__ (which sets
    each field through object.__setattr__): the same object, made in a third of the time."""
    obj = _new(cls)
    obj.__dict__.update(fields)
    return obj


def calls_from_trace(lib: "Library", trace: list) -> tuple:
    """The interpreter's trace (function, bound arguments, result) as :class:`Call` values,
    each copied out of the run as ``Library`` copies a result (``copy_out`` where a value is
    not plain)."""
    from shapedsl.library import _OUT_AS_IS, copy_out
    calls = []
    names = lib._trace_names     # function -> (frame name, parameter names)
    for name, bound, result in trace:
        if not _OUT_AS_IS.issuperset(map(type, bound.values())):
            bound = copy_out(bound, f"{name}()")
        if type(result) is list and _PARTS_ONLY.issuperset(map(type, result)):
            parts = tuple(result)
        else:
            result = copy_out(result, f"{name}()")
            parts = tuple(p for p in (result if isinstance(result, list) else ()) if isinstance(p, Part))
        sig = names.get(name)
        if sig is None:
            info = lib.functions[name].signature
            sig = names[name] = (info.frame_param.name if info.frame_param is not None else None,
                                 tuple(p.name for p in info.shape_params))
        frame_name, params_names = sig
        call = _new(Call)               # a frozen dataclass, made without its __init__ (see _made)
        call.__dict__.update(function=name, frame=bound.get(frame_name) if frame_name is not None else None,
                             params={n: bound[n] for n in params_names if n in bound}, parts=parts)
        calls.append(call)
    return tuple(calls)


def sample(lib: "Library", n: int, seed: int = 0, sampler: str = "sample_shape",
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

    def __init__(self, lib: "Library", n: int, seed: int, sampler: str, frame, skip_errors: bool, backend: str):
        from shapedsl.diagnostics import ShapeDSLError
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
        from shapedsl.diagnostics import ShapeDSLError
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
        from shapedsl.backends.numba.sampler import sampler_for
        executor, self.reason = sampler_for(self.lib, self.sampler, self.frame, self.n,
                                            force=self.requested == "numba")
        return executor
