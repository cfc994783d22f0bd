"""Benchmark (not a test): a paper-scale chair validation on the fast path and on the
reference path (interpreter + scipy assignment), on the same inputs, in the same process.

    python benchmarks/validate.py [--seed examples/chair] [--max-params 10000] [--gap 0.005]
    python benchmarks/validate.py --cold        # where a cold default run spends its CPU
    python benchmarks/validate.py --constants   # measure the cost model's constants again

It prints the work done; `shapedsl validate` end to end, cold (fresh numba caches: imports,
code generation and compilation included) and warm, with its default policy (an executor is
compiled only when its workload outweighs compiling it); the in-process fast run with every
supported implementation compiled (warm) and the reference run on the same inputs; and ends
with the line ``speedup N.Nx (reference A s, fast B s)`` comparing those two.

``--cold`` runs the default ``shapedsl validate`` policy in this process on empty caches and
prints CPU seconds per phase (executions per path, matching, outputs), then the same inputs
with the earlier policy (compile every grid of 1,500 executions or more), and the ratio.  ``--constants`` measures what
``shapedsl.backends.cost`` assumes, on the seed's functions (implementation 0 of each).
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


def _fresh_caches() -> None:
    """Empty caches for this process (before numba is imported: it reads NUMBA_CACHE_DIR then)."""
    cache = tempfile.mkdtemp(prefix="shapedsl-bench-")
    os.environ["SHAPEDSL_CACHE"] = cache
    os.environ["NUMBA_CACHE_DIR"] = os.path.join(cache, "numba-rt")


def cold_phases(seed: str) -> None:
    """CPU seconds per phase of the default policy, cold, then of the jitted path everywhere."""
    import collections
    _fresh_caches()
    from shapedsl.backends import grid
    from shapedsl.backends.numba import executor as numba_exec
    from shapedsl.validate import pipeline, runner
    spent: dict = collections.defaultdict(float)

    def timed(key, f):
        def w(*a, **k):
            t = time.process_time()
            try:
                return f(*a, **k)
            finally:
                spent[key] += time.process_time() - t
        return w
    numba_exec.compile_batch = timed("numba: generate + compile", numba_exec.compile_batch)
    numba_exec.BatchExecutor.run = timed("numba: run grids", numba_exec.BatchExecutor.run)
    grid.run_reference = timed("reference path: run grids", grid.run_reference)
    pipeline._match = timed("matching", pipeline._match)
    pipeline.compile_library = timed("load proposals", pipeline.compile_library)
    runner.extract = timed("extract applications", runner.extract)
    runner.write_outputs = timed("outputs (library, programs, pictures)", runner.write_outputs)
    totals = []
    for label, opts in (("default (cost model)", {}), ("the earlier fixed threshold, 1500 executions",
                                                       {"compile_threshold": 1500})):
        spent.clear()
        t, w = time.process_time(), time.perf_counter()
        with tempfile.TemporaryDirectory() as out:
            runner.run_validate(seed, out, jobs=1, progress=False, force=True, **opts)
        totals.append(time.process_time() - t)
        print(f"{label}: {totals[-1]:.2f} s CPU, {time.perf_counter() - w:.2f} s wall, one process "
              f"(load {os.getloadavg()[0]:.2f})")
        for k, v in sorted(spent.items(), key=lambda kv: -kv[1]):
            print(f"  {k:40s} {v:7.2f} s")
    print(f"default policy {totals[1] / totals[0]:.1f}x less CPU than the fixed threshold, cold "
          f"(default {totals[0]:.1f} s, fixed threshold {totals[1]:.1f} s)")


def measure_constants(seed: str) -> None:
    """The cost model's constants, measured: CPU seconds per reference execution, per numba
    compilation and numba execution, per Python assignment, and the kernel's compilation."""
    import statistics
    import numpy as np
    _fresh_caches()
    from shapedsl.backends import cost
    from shapedsl.backends.base import get_backend, grid_strings, group_by_kinds
    from shapedsl.backends.per_call import run_reference
    from shapedsl.library import compile_library, load_library, read_file
    from shapedsl.validate import metric
    from shapedsl.validate.applications import extract
    from shapedsl.validate.pipeline import Options, plan_function
    from shapedsl.validate.seeddir import load_seed_dir
    sd = load_seed_dir(seed)
    interface = load_library(sd.interface_path)
    extraction = extract(sd, interface)
    be = get_backend("numba")
    ref, comp, jit = [], [], []
    for name in interface.library_functions:
        plan = plan_function(interface, name, sd, [t for t in extraction.triplets if t.function == name], Options())
        if not plan.paths or not plan.paramsets:
            continue
        lib = compile_library(read_file(plan.paths[0]), str(plan.paths[0]))
        sets = (plan.paramsets * (2000 // len(plan.paramsets) + 1))[:2000]
        run_reference(lib, name, plan.frames[:1], sets[:1])      # one-time costs of the first call
        t = time.process_time()
        run_reference(lib, name, plan.frames[:1], sets)
        ref.append((time.process_time() - t) / len(sets))
        names = [p.name for p in lib.functions[name].signature.shape_params]
        kinds = next(iter(group_by_kinds(names, sets)))
        t = time.process_time()
        try:
            ex = be.compile(lib, name, kinds, lib.limits, grid_strings(lib.functions[name], sets))
        except Exception as exc:      # declined: not part of the compile constant
            print(f"  {name}: {exc}")
            continue
        comp.append(time.process_time() - t)
        big = sets * max(1, 20_000 // len(sets))
        t = time.process_time()
        ex.run(plan.frames[:1], big)
        jit.append((time.process_time() - t) / len(big))
        print(f"  {name}: reference {ref[-1] * 1e6:.1f} us/execution, numba compile {comp[-1]:.2f} s, "
              f"numba {jit[-1] * 1e6:.2f} us/execution")
    rng = np.random.default_rng(0)
    hung = {}
    for n in (2, 4, 8, 16):
        costs = rng.random((500, n, n)).tolist()
        t = time.process_time()
        for c in costs:
            metric.hungarian(c)
        hung[n] = (time.process_time() - t) / len(costs)
    t = time.process_time()
    metric.match_batch(np.zeros((1, 6)) + 1, np.array([0, 1]), np.array([True]), np.zeros((1, 6)) + 1)
    kernel_s = time.process_time() - t
    print(f"measured: reference {statistics.median(ref) * 1e6:.1f} us/execution "
          f"(model {cost.EXECUTION_SECONDS['reference'] * 1e6:.1f}), numba compile {statistics.median(comp):.2f} s "
          f"(model {cost.COMPILE_SECONDS['numba']:.2f}; first in the process {comp[0]:.2f}), numba "
          f"{statistics.median(jit) * 1e6:.2f} us/execution (model {cost.EXECUTION_SECONDS['numba'] * 1e6:.2f})")
    print("Python assignment: " + ", ".join(f"n={n} {s * 1e6:.1f} us (model {cost.hungarian_seconds(n) * 1e6:.1f})"
                                           for n, s in hung.items())
          + f"; matching kernel compile {kernel_s:.2f} s (model {cost.MATCH_KERNEL_COMPILE_SECONDS:.2f})")
    saved = statistics.median(ref) - statistics.median(jit)
    print(f"break-even from the measurements {statistics.median(comp) / saved:.0f} executions "
          f"(the model's: {cost.break_even()}) (load {os.getloadavg()[0]:.2f})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", default=str(ROOT / "examples" / "chair"))
    ap.add_argument("--max-params", type=int, default=10_000)
    ap.add_argument("--gap", type=float, default=0.005, help="smaller than the default 0.025: more parameter sets")
    ap.add_argument("--cold", action="store_true", help="CPU per phase of a cold default run, vs --compile-all")
    ap.add_argument("--constants", action="store_true", help="measure the cost model's constants")
    args = ap.parse_args()
    if args.cold:
        return cold_phases(args.seed)
    if args.constants:
        return measure_constants(args.seed)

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
