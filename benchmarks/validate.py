"""Benchmark (not a test): a paper-scale chair validation on the fast path and on the
reference path (interpreter + scipy assignment), on the same inputs, in the same process.

    python benchmarks/validate.py [--seed examples/chair] [--max-params 10000] [--gap 0.005]

It prints the work done, a cold fast run (fresh numba caches, new process, imports and
compilation included), a warm fast run, the reference run, and ends with the line
``speedup N.Nx (reference A s, fast B s)`` comparing the warm fast run with the reference.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run(seed: str, max_params: int, gap: float, fast: bool):
    from shapedsl.validate.pipeline import Options, validate
    start = time.perf_counter()
    res = validate(seed, Options(max_params=max_params, gap=gap, fast=fast))
    return time.perf_counter() - start, res


def work(res) -> tuple[int, int]:
    execs = sum(len(f.groups) * f.n_paramsets * len(f.impls) for f in res.functions.values())
    fast = sum(i.backend == "fast" for f in res.functions.values() for i in f.impls)
    return execs, fast


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", default=str(ROOT / "examples" / "chair"))
    ap.add_argument("--max-params", type=int, default=10_000)
    ap.add_argument("--gap", type=float, default=0.005, help="smaller than the default 0.025: more parameter sets")
    ap.add_argument("--cold-only", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.cold_only:
        t, res = run(args.seed, args.max_params, args.gap, True)
        print(f"{t:.3f}")
        return

    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, SHAPEDSL_CACHE=cache, NUMBA_CACHE_DIR=os.path.join(cache, "numba-rt"))
        start = time.perf_counter()
        subprocess.run([sys.executable, __file__, "--cold-only", "--seed", args.seed, "--max-params",
                        str(args.max_params), "--gap", str(args.gap)], check=True, env=env,
                       stdout=subprocess.DEVNULL)
        cold = time.perf_counter() - start
    run(args.seed, args.max_params, args.gap, True)            # compile (or load from cache)
    fast_s, fast = run(args.seed, args.max_params, args.gap, True)
    execs, n_fast = work(fast)
    n_impls = sum(len(f.impls) for f in fast.functions.values())
    print(f"seed {args.seed}: {len(fast.functions)} functions, {n_impls} implementations "
          f"({n_fast} on the fast path), {execs} executions + matchings")
    print(f"fast path: cold {cold:.1f} s (new process, empty caches), warm {fast_s:.2f} s")
    ref_s, ref = run(args.seed, args.max_params, args.gap, False)
    same = all(a.best_errors == b.best_errors or all(
        (x is None and y is None) or (x is not None and y is not None and abs(x - y) < 1e-12)
        for x, y in zip(a.best_errors, b.best_errors))
        for f in fast.functions for a, b in zip(fast.functions[f].impls, ref.functions[f].impls))
    print(f"reference path: {ref_s:.1f} s; same best errors as the fast path: {same}")
    print(f"speedup {ref_s / fast_s:.1f}x (reference {ref_s:.1f} s, fast {fast_s:.2f} s)")


if __name__ == "__main__":
    main()
