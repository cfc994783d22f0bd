"""Jitted grid executions/s/core (issue 11): one library function on frames x parameter sets
on every registered grid backend, against the reference interpreter on a sample of the same
executions, in the same process.  Per core = executions per CPU second of this (single-threaded)
process, which stays meaningful on a busy machine; wall-clock figures are printed too.  The
numba backend is also timed on its typed-list path (the path before the part sink, which writes
an accumulator's parts straight into the CSR output: shapedsl/backends/numba_sink.py), the two
interleaved, best of ``--repeat`` runs each, and their results compared bit for bit.

    nice .venv/bin/python benchmarks/grid.py [--library examples/chair/library.py]
        [--function four_leg_base] [--frames 5] [--sets 20000]
"""
from __future__ import annotations

import argparse
import os
import random
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def paramsets(info, n: int, rng: random.Random) -> list[dict]:
    out = []
    for _ in range(n):
        ps = {}
        for p in info.signature.shape_params:
            d = p.default
            if p.options:
                ps[p.name] = rng.choice(p.options)
            elif type(d) is bool:
                ps[p.name] = rng.random() < 0.5
            elif type(d) is int:
                lo, hi = p.range or (max(0, d - 2), d + 2)
                ps[p.name] = rng.randint(int(lo), int(hi))
            else:
                lo, hi = p.range or (d * 0.5, d * 1.5)
                ps[p.name] = rng.uniform(lo, hi)
        out.append(ps)
    return out


def timed(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--library", default=str(ROOT / "examples/chair/library.py"))
    ap.add_argument("--function", default="four_leg_base")
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--sets", type=int, default=20_000)
    ap.add_argument("--reference-sample", type=int, default=400)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    import shapedsl
    from shapedsl.backends.base import backend_names, get_backend, grid_strings, group_by_kinds
    from shapedsl.backends.per_call import run_reference
    lib = shapedsl.load_library(args.library)
    info = lib.functions[args.function]
    rng = random.Random(0)
    frames = np.array([[rng.uniform(0.3, 1.2) for _ in range(3)] + [rng.uniform(-0.3, 0.3) for _ in range(3)]
                       for _ in range(args.frames)])
    sets = paramsets(info, args.sets, rng)
    names = [p.name for p in info.signature.shape_params]
    (kinds, idx), = sorted(group_by_kinds(names, sets).items(), key=lambda kv: -len(kv[1]))[:1]
    sets = [sets[k] for k in idx]
    e = len(frames) * len(sets)
    sample = sets[:args.reference_sample]
    ref, ref_w, ref_c = timed(lambda: run_reference(lib, args.function, frames[:1], sample))
    ref_rate = len(sample) / ref_c
    print(f"{args.function}: {len(frames)} frames x {len(sets)} parameter sets = {e} executions, kinds {kinds}; "
          f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(f"reference interpreter: {ref_rate:,.0f} executions/CPU-s ({len(sample) / ref_w:,.0f}/s wall), "
          f"sample of {len(sample)}")
    strings = grid_strings(info, sets)
    for name in backend_names(include_reference=False):
        be = get_backend(name)
        ex, comp_w, _ = timed(lambda: be.compile(lib, args.function, kinds, lib.limits, strings))
        runs = {name: ex}
        if name == "numba":
            from shapedsl.backends.numba.executor import compile_batch
            runs["numba, typed-list path"] = compile_batch(lib, args.function, kinds, lib.limits, strings, sink=False)
        best = {}
        for _ in range(args.repeat):                         # interleaved: the same load on both
            for label, r in runs.items():
                r.run(frames[:1], sets[:10])                 # warm
                res, w, c = timed(lambda: r.run(frames, sets))
                if label not in best or c < best[label][2]:
                    best[label] = (res, w, c)
        for label, (res, w, c) in best.items():
            agree = np.array_equal(res.ok[:len(sample)], ref.ok)
            print(f"{label}: {e / c / 1e6:.2f} M executions/s/core (CPU), {e / w / 1e6:.2f} M/s wall; "
                  f"{e / c / ref_rate:,.0f}x the interpreter; first frame agrees with the interpreter: {agree}; "
                  f"redone {len(res.redo)}")
        print(f"{name}: compile or load {comp_w:.1f} s")
        if len(best) == 2:
            (a, _, ca), (b, _, cb) = best.values()
            same = np.array_equal(a.ok, b.ok) and np.array_equal(a.offsets, b.offsets) and \
                np.array_equal(a.parts.view(np.int64), b.parts.view(np.int64))
            print(f"part sink / typed-list path: {cb / ca:.2f}x executions per CPU-s; results bit for bit equal: {same}")


if __name__ == "__main__":
    sys.exit(main())
