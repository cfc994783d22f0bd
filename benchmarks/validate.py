"""Benchmark (not a test): a paper-scale chair validation on the fast path and on the
reference path (interpreter + scipy assignment), on the same inputs, in the same process.

    python benchmarks/validate.py [--seed examples/chair] [--max-params 10000] [--gap 0.005]

It prints the work done; `shapedsl validate` end to end, cold (fresh numba caches: imports,
code generation and compilation included) and warm, with its default policy (an executor is
compiled only when its workload outweighs compiling it); the in-process fast run with every
supported implementation compiled (warm) and the reference run on the same inputs; and ends
with the line ``speedup N.Nx (reference A s, fast B s)`` comparing those two.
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


def run(seed: str, max_params: int, gap: float, fast: bool, compile_threshold: int = 0):
    from shapedsl.validate.pipeline import Options, validate
    start = time.perf_counter()
    res = validate(seed, Options(max_params=max_params, gap=gap, fast=fast, compile_threshold=compile_threshold))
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
    args = ap.parse_args()

    shapedsl_cli = str(Path(sys.executable).with_name("shapedsl"))
    cmd = [shapedsl_cli, "validate", "--seed", args.seed, "--max-params", str(args.max_params),
           "--gap", str(args.gap), "--force"]
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, SHAPEDSL_CACHE=cache, NUMBA_CACHE_DIR=os.path.join(cache, "numba-rt"))
        timings = []
        for _ in range(2):      # cold (empty caches), then warm: `shapedsl validate` end to end
            start = time.perf_counter()
            subprocess.run(cmd + ["--out", os.path.join(cache, "out")], check=True, env=env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            timings.append(time.perf_counter() - start)
    cold, warm_cli = timings
    run(args.seed, args.max_params, args.gap, True)            # compile (or load from cache)
    fast_s, fast = run(args.seed, args.max_params, args.gap, True)
    execs, n_fast = work(fast)
    n_impls = sum(len(f.impls) for f in fast.functions.values())
    print(f"seed {args.seed}: {len(fast.functions)} functions, {n_impls} implementations "
          f"({n_fast} on the fast path), {execs} executions + matchings")
    print(f"`shapedsl validate` end to end ({os.cpu_count()} CPUs): cold {cold:.1f} s (empty caches), "
          f"warm {warm_cli:.1f} s")
    print(f"fast path in process, every supported implementation compiled (warm): {fast_s:.2f} s")
    ref_s, ref = run(args.seed, args.max_params, args.gap, False)
    same = all(a.best_errors == b.best_errors or all(
        (x is None and y is None) or (x is not None and y is not None and abs(x - y) < 1e-12)
        for x, y in zip(a.best_errors, b.best_errors))
        for f in fast.functions for a, b in zip(fast.functions[f].impls, ref.functions[f].impls))
    print(f"reference path: {ref_s:.1f} s; same best errors as the fast path: {same}")
    print(f"speedup {ref_s / fast_s:.1f}x (reference {ref_s:.1f} s, fast {fast_s:.2f} s)")


if __name__ == "__main__":
    main()
