"""Jitted samplers: ``sample_shape(CF)`` for many seeds in one numba call, CPython's ``random``
bit for bit (:mod:`shapedsl.backends.numba.nbrandom`), returning what ``Library.call_traced`` returns.

:func:`compile_sampler` generates a sampler module (``codegen.Module(sampler=...)``:
every function takes the generator state, parts carry origin, name, int fields and identity,
the sampler's library calls are recorded, see ``trace``), caches it on disk as grid
modules are cached, and returns a :class:`SamplerExecutor`.  Its ``sample_batch`` entry seeds
the generator as ``random.seed(seed)`` for each run, runs the sampler on that run's frame and
returns flat arrays: per run a status (1 ok, 0 failed, 2 only the interpreter can decide) and
offsets into the result parts and the call record.  :meth:`SamplerExecutor.run` decodes them
into :class:`shapedsl.runtime.programs.SampledProgram` values equal to the interpreter's: the same
calls (function, frame, every parameter with its Python type), the same parts (fields with
their Python types, name, origin), and the result sharing its ``Part`` objects with the calls
that returned them.  A run that did not succeed here is left to the caller (``None``), which
runs it on the reference path, so failures, limits and skipped seeds are the interpreter's.
"""
from __future__ import annotations

import weakref
from dataclasses import dataclass
from typing import Any, Optional

import numpy as np

from shapedsl.backends.numba.codegen import Module, Unsupported
from shapedsl.backends.numba.executor import _HEADER, cached_path, load_generated
from shapedsl.backends.numba.random_calls import HEADER as RANDOM_HEADER
from shapedsl import boxes
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.runtime.programs import Call, SampledProgram, _made
from shapedsl.values import _new_frame, _new_part

_ENTRY = """

TY_F = types.float64
TY_I = types.int64


@njit(cache=True)
def sample_batch(seeds, frames, step_limit, part_limit):
    n = seeds.shape[0]
    st = sampler_state(step_limit, part_limit, {list_limit}, {cell_limit})
    rs = (np.zeros(624, dtype=np.uint32), np.full(1, 624, dtype=np.int64), np.zeros(2))
    tf = List.empty_list(TY_F)
    ti = List.empty_list(TY_I)
    tr = (tf, ti, List.empty_list(TY_F), List.empty_list(TY_I), np.zeros(part_limit + 2, dtype=np.int64))
    out = List.empty_list(TY_F)
    ref = List.empty_list(TY_F)
    status = np.zeros(n, dtype=np.int8)
    offs = np.zeros((n + 1, 4), dtype=np.int64)
    for k in range(n):
        cf = (frames[k, 0], frames[k, 1], frames[k, 2], frames[k, 3], frames[k, 4], frames[k, 5], 0.0)
        start_run(st, rs, seeds[k])
        try:
            res = {entry}(cf, st, rs, tr)
            check_steps(st)
            if parts_ok(res, part_limit):
                status[k] = 1
                put_result(res, tr, st, out, ref)
        except Exception:
            status[k] = 2 if st[4] != 0 else 0
        offs[k + 1, 0] = len(ref)
        offs[k + 1, 1] = len(tf)
        offs[k + 1, 2] = len(ti)
        offs[k + 1, 3] = len(out)
    return (status, offs, flist_array(out), flist_array(ref), flist_array(tf), ilist_array(ti), flist_array(tr[2]),
            ilist_array(tr[3]))
"""

_EXACT = 9007199254740992.0      # 2**53: an int field past it is not exact as a float


def generate_sampler_source(lib, sampler: str, limits: Limits = DEFAULT_LIMITS) -> tuple[str, Module]:
    """The sampler module's source and the generator's module (enum table, call sites, origins)."""
    if sampler not in lib.module.functions:
        raise Unsupported(f"no function {sampler}")
    mod = Module(lib, limits, sampler=sampler)
    entry, ret = mod.function(sampler, ("F",))
    if ret != "L":
        raise Unsupported(f"{sampler} does not return a list of parts on every path")
    src = _HEADER.format(name=sampler) + RANDOM_HEADER + "PART_T = SPART_T\n\n" + "\n\n".join(mod.chunks) + \
        _ENTRY.format(entry=entry, list_limit=limits.list_length, cell_limit=limits.memory_cells)
    return src, mod


@dataclass
class SamplerExecutor:
    """A compiled sampler: :meth:`run` gives each seed's program, or None where the
    reference path must decide."""
    name: str
    batch: Any
    limits: Limits
    strings: list            # enum index -> str
    origins: list            # origin index -> library function name
    sites: list              # call site -> (function, parameter names, kinds)
    templates: list          # f-string part names: (pieces, fields): text and (kind, conversion, spec)
    signatures: dict         # function -> (frame parameter name or None, shape parameter names)
    path: Any

    def __post_init__(self):
        # each f-string template as a str.format string: f"{x!r:>4}" is "{!r:>4}".format(x)
        self._formats = ["".join(p.replace("{", "{{").replace("}", "}}") if isinstance(p, str) else
                                 "{" + (f"!{p[1]}" if p[1] else "") + (f":{p[2]}" if p[2] else "") + "}"
                                 for p in pieces) for pieces, _ in self.templates]
        # per template: 1 + its field count where no field is a float (the record is the key)
        self._exact = [0 if any(k == "f" for k, _, _ in fields) else 1 + len(fields) for _, fields in self.templates]
        self._texts: dict = {}

    def run(self, seeds, frames: list) -> list[Optional[SampledProgram]]:
        """Each seed's program, or None where the reference path must decide (``frames``: one
        CoordFrame of float fields per seed; a call given the sampler's own frame receives that
        object, a frame the sampler made receives one object per frame made, as in CPython)."""
        chunk = self.execute(seeds, frames)
        return [chunk.program(k) for k in range(len(chunk))]

    def execute(self, seeds, frames: list) -> "_Chunk":
        """The jitted runs of ``seeds``; ``.program(k)`` decodes run k (one at a time, so a
        stream of programs keeps only the one in use alive)."""
        arr = boxes.from_parts(frames)
        status, offs, out, ref, tf, ti, nf, ni = self.batch(np.asarray(seeds, dtype=np.int64), arr,
                                                            self.limits.steps, self.limits.parts)
        return _Chunk(self, list(seeds), frames, status.tolist(), offs.tolist(), out.tolist(), ref.tolist(),
                      tf.tolist(), ti.tolist(), (nf.tolist(), ni.tolist()))

    def _program(self, c: "_Chunk", k: int) -> Optional[SampledProgram]:
        if c.status[k] != 1:
            return None
        self._names = c.names
        made: dict = {(0.0,): c.frames[k]}       # frames by (serial,), parts by serial
        (r0, f0, i0, _), (r1, _, i1, _) = c.offs[k], c.offs[k + 1]
        try:
            calls = self._calls(c.tf, f0, c.ti, i0, i1, made)
            parts = []
            for v in c.ref[r0:r1]:
                p = made.get(v) if v > 0.0 else None
                if p is None:
                    p = self._parts(c.out, -10 * int(v), 1, made)[0]
                parts.append(p)
        except _Undecided:
            return None
        return _made(SampledProgram, seed=c.seeds[k], calls=calls, parts=tuple(parts))

    def _parts(self, f: list, j: int, n: int, made: dict) -> tuple:
        """The n parts whose rows start at f[j] (10 floats each, see ``rt_sample``), one Part
        object per serial number in the run."""
        out = []
        strings, origins = self.strings, self.origins
        for j in range(j, j + 10 * n, 10):
            w, h, d, x, y, z, origin, name, mask, serial = f[j:j + 10]
            p = made.get(serial)
            if p is None:
                if mask:
                    fields = [w, h, d, x, y, z]
                    for b in range(6):
                        if int(mask) >> b & 1:
                            if not abs(fields[b]) < _EXACT:
                                raise _Undecided()
                            fields[b] = int(fields[b])
                    w, h, d, x, y, z = fields
                name = None if name == -1.0 else strings[int(name)] if name >= 0 else self._fsname(-2 - int(name))
                # marked valid as the compiled path marks its float parts (a result passed
                # parts_ok; a call's parts need not have)
                p = made[serial] = _new_part(w, h, d, x, y, z, name, None if origin < 0 else origins[int(origin)],
                                             not mask)
            out.append(p)
        return tuple(out)

    def _fsname(self, k: int) -> str:
        """The text of the f-string recorded at ``ni[k]``, formatted as CPython formats it
        (remembered for a template without float fields: a sampler repeats its names)."""
        nf, ni = self._names
        t = ni[k]
        m = self._exact[t]
        if m:
            key = tuple(ni[k:k + m])
            text = self._texts.get(key)
            if text is None:
                text = self._texts[key] = self._format(k)
            return text
        return self._format(k)

    def _format(self, k: int) -> str:
        nf, ni = self._names
        t = ni[k]
        values = []
        for kind in self.templates[t][1]:
            k += 1
            v = ni[k]
            values.append(nf[v] if kind[0] == "f" else self.strings[v] if kind[0] == "E" else
                          (v != 0) if kind[0] == "b" else v)
        try:
            return self._formats[t].format(*values)
        except (ValueError, TypeError):
            raise _Undecided() from None   # the interpreter raises it

    def _calls(self, tf: list, fp: int, ti: list, ip: int, end: int, made: dict) -> tuple:
        calls = []
        strings, sites, signatures = self.strings, self.sites, self.signatures
        while ip < end:
            function, names, kinds = sites[ti[ip]]
            ip += 1
            bound = {}
            for name, kind in zip(names, kinds):
                if kind == "F":
                    key = (tf[fp + 6],)
                    frame = made.get(key)
                    if frame is None:
                        frame = made[key] = _new_frame(*tf[fp:fp + 6])
                    bound[name] = frame
                    fp += 7
                elif kind == "f":
                    bound[name] = tf[fp]
                    fp += 1
                else:
                    v = ti[ip]
                    ip += 1
                    bound[name] = strings[v] if kind == "E" else (v != 0) if kind == "b" else v
            n = ti[ip]
            ip += 1
            parts = self._parts(tf, fp, n, made)
            fp += 10 * n
            frame_name, shape_names = signatures[function]
            calls.append(_made(Call, function=function,
                               frame=bound.get(frame_name) if frame_name is not None else None,
                               params={n_: bound[n_] for n_ in shape_names if n_ in bound}, parts=parts))
        return tuple(calls)


@dataclass
class _Chunk:
    """The arrays of one ``sample_batch`` call, as Python lists (see :meth:`SamplerExecutor.execute`)."""
    executor: SamplerExecutor
    seeds: list
    frames: list
    status: list
    offs: list
    out: list
    ref: list
    tf: list
    ti: list
    names: tuple

    def __len__(self) -> int:
        return len(self.seeds)

    def program(self, k: int) -> Optional[SampledProgram]:
        return self.executor._program(self, k)


class _Undecided(Exception):
    """A value the arrays cannot give exactly (an int field past 2**53)."""


def _cached(src: str) -> bool:
    return cached_path(src, "sds").exists()


def compile_sampler(lib, sampler: str = "sample_shape", limits: Limits = DEFAULT_LIMITS) -> SamplerExecutor:
    """Generate, cache, import and compile the sampler module (raises Unsupported)."""
    try:
        src, mod = generate_sampler_source(lib, sampler, limits)
    except RecursionError:
        raise Unsupported(f"{sampler} nests expressions too deeply to translate") from None
    return _load(lib, sampler, limits, src, mod)


def _load(lib, sampler: str, limits: Limits, src: str, mod: Module) -> SamplerExecutor:
    if limits.int_bits != 64:
        raise Unsupported(f"int_bits={limits.int_bits}: the generated code checks int64 overflow only")
    module, path = load_generated(src, "sds")
    strings = [None] * len(mod.enum)
    for s, i in mod.enum.items():
        strings[i] = s
    signatures = {}
    for function, _, _ in mod.sites:
        sig = lib.functions[function].signature
        signatures[function] = (sig.frame_param.name if sig.frame_param is not None else None,
                                tuple(p.name for p in sig.shape_params))
    origins = [None] * len(mod.origins)
    for fn, i in mod.origins.items():
        origins[i] = fn
    templates = [(t, tuple(p for p in t if not isinstance(p, str))) for t in mod.templates]
    ex = SamplerExecutor(sampler, module.sample_batch, limits, strings, origins, list(mod.sites), templates,
                         signatures, path)
    try:                       # compile now, so typing failures surface here as Unsupported
        ex.batch(np.zeros(0, dtype=np.int64), np.zeros((0, 6)), limits.steps, limits.parts)
    except Exception as exc:  # numba typing/lowering errors
        raise Unsupported(f"numba could not compile {sampler}: {type(exc).__name__}: "
                          f"{str(exc).splitlines()[0][:200]}") from None
    return ex


_EXECUTORS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()   # lib -> {(sampler, limits): outcome}


def sampler_for(lib, sampler: str, frame, n: int, force: bool = False):
    """``(executor, None)`` when ``lib.sample`` should run ``sampler`` jitted for ``n``
    programs on ``frame``, else ``(None, reason)``.  Unless ``force``, the cost model decides
    (``cost.sampler_worth_compiling``: a module already in the on-disk cache is cheap)."""
    from shapedsl.backends import cost
    info = lib.functions.get(sampler)
    limits = lib.limits
    if info is None or info.rejected:
        return None, f"{sampler} is not a function of this library that can run"
    if sampler in lib.python or limits.isolate:
        return None, f"{sampler} runs in the worker process"
    if lib.engine != "compiled" and not force:
        return None, f"the library's engine is {lib.engine!r}"
    if not all(type(v) is float for v in frame.as_tuple()):
        return None, "the frame's fields are not all floats (the jitted sampler takes float frames)"
    too_few = f"{n} programs are too few to pay for compiling the sampler (shapedsl.backends.cost)"
    if not force and not cost.sampler_worth_compiling(n, cached=True):
        return None, too_few
    memo = _EXECUTORS.setdefault(lib, {})
    key = (sampler, limits)
    outcome = memo.get(key)
    if outcome is None:
        try:
            try:
                src, mod = generate_sampler_source(lib, sampler, limits)
            except RecursionError:
                raise Unsupported("it nests expressions too deeply to translate") from None
            if not force and not cost.sampler_worth_compiling(n, cached=_cached(src)):
                return None, too_few
            outcome = memo[key] = _load(lib, sampler, limits, src, mod)
        except Unsupported as exc:
            outcome = memo[key] = str(exc)
    if isinstance(outcome, str):
        return None, f"{sampler} does not translate: {outcome}"
    return outcome, None
