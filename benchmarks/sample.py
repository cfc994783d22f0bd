"""Benchmark (not a test): programs/s of each example category's sampler through
``Library.sample`` (sampled, executed, every library call recorded with its parameters and
parts) on the reference path (``backend="reference"``: the compiled Python of
``shapedsl.backends.compiled.compiler``) and jitted (``backend="numba"``: ``shapedsl.backends.numba.sampler``,
CPython's random in numba), against plain CPython running the same sampler (``random.seed(s)`` then
``sample_shape(frame)`` on the source exec'd in ``shapedsl.runtime.pyref.namespace()``, which records
nothing), and the reference interpreter (``lib.engine = "interpreter"``), measured in the same
process.

    python benchmarks/sample.py [--n 500] [--repeat 5] [--category chair ...]

The programs are consumed as a stream (each dropped once its calls are counted, as the
CPython loop drops its result; a caller that keeps them all also pays for their memory).
Before timing, the programs' parts are checked equal to CPython's for the same seeds, and the
jitted programs equal to the reference path's.  Times
are process CPU time, best of ``--repeat`` interleaved runs; the first samples (which compile
each function) are not timed.
"""
from __future__ import annotations

import argparse
import math
import random
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    import shapedsl
    from shapedsl.runtime import pyref
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=500, help="programs per timing run")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--category", nargs="*")
    args = ap.parse_args()
    paths = sorted((ROOT / "examples").glob("*/library.py"))
    print(f"{'category':10s} {'sample/s':>9s} {'numba/s':>9s} {'CPython/s':>10s} {'ratio':>6s} {'numba':>6s} "
          f"{'interp/s':>9s} {'gain':>6s}  calls/program")
    for path in paths:
        if args.category and path.parent.name not in args.category:
            continue
        lib = shapedsl.load_library(path)
        if "sample_shape" not in lib.functions:
            continue
        ns = pyref.namespace()
        exec(compile(lib.source, str(path), "exec"), ns)
        pcf = ns["CoordFrame"](1.0, 1.0, 1.0, 0.0, 0.0, 0.0)

        def cpython(seed0: int) -> None:
            for s in range(seed0, seed0 + args.n):
                random.seed(s)
                ns["sample_shape"](pcf)
        jitted = lib.sample(50, seed=10 ** 6, backend="numba")     # warm (compiles) and check
        for prog, jit in zip(lib.sample(50, seed=10 ** 6, backend="reference"), jitted):
            random.seed(prog.seed)
            want = [(p.width, p.height, p.depth, p.x_pos, p.y_pos, p.z_pos) for p in ns["sample_shape"](pcf)]
            assert [p.as_tuple() for p in prog.parts] == want, f"{path.parent.name} seed {prog.seed} differs"
            assert (jit.seed, [p.as_tuple() for p in jit.parts], [(c.function, c.params) for c in jit.calls]) == \
                (prog.seed, want, [(c.function, c.params) for c in prog.calls]), f"numba: seed {prog.seed} differs"
        best_s = best_c = best_j = math.inf
        calls = 0
        for r in range(args.repeat):
            t = time.process_time()
            made = n_calls = 0
            for prog in lib.sample(args.n, seed=r * args.n, backend="reference"):   # a stream, as a trainer reads it
                made += 1
                n_calls += len(prog.calls)
            best_s = min(best_s, time.process_time() - t)
            calls = n_calls / made
            t = time.process_time()
            run = lib.sample(args.n, seed=r * args.n, backend="numba")
            for prog in run:
                pass
            best_j = min(best_j, time.process_time() - t)
            t = time.process_time()
            cpython(r * args.n)
            best_c = min(best_c, time.process_time() - t)
        lib.engine = "interpreter"           # the reference path, for comparison
        t = time.process_time()
        m = max(20, args.n // 10)
        list(lib.sample(m, seed=0))
        ri = m / (time.process_time() - t)
        lib.engine = "compiled"
        rs, rc, rj = args.n / best_s, args.n / best_c, args.n / best_j
        jit = f"{rj:9.0f}" if jitted.backend == "numba" else f"{'-':>9s}"
        print(f"{path.parent.name:10s} {rs:9.0f} {jit} {rc:10.0f} {rs / rc:5.2f}x {rj / rc:5.2f}x {ri:9.0f} "
              f"{rs / ri:5.1f}x  {calls:.1f}" + ("" if jitted.backend == "numba" else f"  (numba: {jitted.reason})"),
              flush=True)


if __name__ == "__main__":
    main()
