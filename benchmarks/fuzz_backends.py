"""The long run of the three-way differential fuzzer: random LLM-style library functions
(``tests/fuzzgen.py``) under CPython, the reference interpreter and every registered grid
backend.  Prints functions and executions compared, mismatches (with the seed to shrink into a
regression test), and how many functions each backend declined, with the top reasons.

    nice .venv/bin/python benchmarks/fuzz_backends.py [--seeds 0:200] [--budget-s 120]
"""
from __future__ import annotations

import argparse
import collections
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import fuzzgen  # noqa: E402
from threeway import compare  # noqa: E402

from shapedsl import CompileError, Limits, compile_library  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0:200", help="start:stop")
    ap.add_argument("--budget-s", type=float, default=120.0, help="stop starting new functions after this")
    args = ap.parse_args(argv)
    lo, hi = (int(x) for x in args.seeds.split(":"))
    t0 = time.perf_counter()
    functions = calls = rejected = 0
    mismatches, declined = [], collections.Counter()
    for seed in range(lo, hi):
        if time.perf_counter() - t0 > args.budget_s:
            break
        src = fuzzgen.program(seed)
        try:
            compile_library(src, "<fuzz>")
        except CompileError:
            rejected += 1
            continue
        rep = compare(src, "f", fuzzgen.paramsets(seed), limits=Limits(steps=20_000))
        functions += 1
        calls += rep.calls
        for be, reason in rep.declined.items():
            declined[(be, reason.split(" (line")[0][:90])] += 1
        for where, what in rep.mismatches:
            mismatches.append(seed)
            print(f"MISMATCH seed {seed}: {where}: {what}")
    took = time.perf_counter() - t0
    print(f"functions {functions} (rejected by the language: {rejected}), executions compared per path {calls}, "
          f"mismatches {len(mismatches)} {sorted(set(mismatches))}, {took:.0f} s")
    by_backend = collections.Counter()
    for (be, _), k in declined.items():
        by_backend[be] += k
    for be, k in by_backend.items():
        print(f"{be}: declined {k}/{functions} functions ({100 * k / max(functions, 1):.0f}%)")
    for (be, reason), k in declined.most_common(10):
        print(f"  {k:4d}  {be}: {reason}")
    return 1 if mismatches else 0


if __name__ == "__main__":
    raise SystemExit(main())
