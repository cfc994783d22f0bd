"""Benchmark (not a test): calls/s of every example library function on every path, against
plain CPython ``exec`` of the same source, measured in the same process.

    python benchmarks/exec.py [--lib examples/chair/library.py ...] [--number 300] [--repeat 5]
    python benchmarks/exec.py --lib examples/chair/library.py --dump pedestal_base

For each library function, with its default parameters on one frame: CPython (the source
exec'd in ``shapedsl.runtime.pyref.namespace()``, what a user would otherwise run), ``Library.call`` on
the compiled path (the default) and on the reference interpreter (``lib.engine =
"interpreter"``), and the numba grid backend through ``Library.batch`` (one call per batch,
and per execution in a batch of 64 frames x 16 parameter sets; executors compiled before
timing, so compiling is not counted).  Every path's parts are checked equal to CPython's
before timing.  Times are process CPU time (best of ``--repeat``), so other load on the
machine counts less.  Ends with the geometric mean of compiled / CPython.  ``--dump NAME``
prints the Python source the compiled path generates for function NAME (its ``_spec`` and
``_entry``; ``shapedsl.backends.compiled.runtime.compile_function``) instead, or why it has none.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
import timeit
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
FRAME = (1.0, 0.8, 0.9, 0.0, 0.1, 0.0)


def rate(fns, number: int, repeat: int) -> list[float]:
    """calls/s of each function: best of ``repeat`` runs of ``number`` calls, interleaved."""
    best = [math.inf] * len(fns)
    for _ in range(repeat):
        for i, f in enumerate(fns):
            best[i] = min(best[i], timeit.Timer(f, timer=time.process_time).timeit(number=number) / number)
    return [1 / b if b > 0 else math.inf for b in best]


def rows(parts) -> list[tuple]:
    return [tuple(float(v) for v in (p.width, p.height, p.depth, p.x_pos, p.y_pos, p.z_pos)) for p in parts]


def bench_library(path: Path, number: int, repeat: int, numba: bool) -> list[float]:
    import shapedsl
    from shapedsl.runtime import pyref
    lib = shapedsl.load_library(path)
    ns = pyref.namespace()
    exec(compile(lib.source, str(path), "exec"), ns)       # the user's plain-CPython alternative
    cf, pcf = shapedsl.CoordFrame(*FRAME), ns["CoordFrame"](*FRAME)
    frames = np.array([FRAME])
    grid = np.array([(1.0 + 0.01 * i, 0.8, 0.9, 0.1 * i, 0.1, 0.0) for i in range(64)])
    ratios = []
    print(f"\n{path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}")
    print(f"  {'function':26s} {'CPython':>9s} {'compiled':>9s} {'ratio':>6s} {'interp':>8s} {'ratio':>6s}"
          + (f" {'numba 1':>8s} {'numba/ex':>9s} {'ratio':>6s}" if numba else ""))
    for name in lib.library_functions:
        fn = ns[name]
        want = rows(fn(pcf))

        def compiled(name=name):
            return lib.call(name, cf)

        def interpreted(name=name):
            lib.engine = "interpreter"
            try:
                return lib.call(name, cf)
            finally:
                lib.engine = "compiled"
        assert rows(compiled()) == want and rows(interpreted()) == want, f"{name}: results differ from CPython"
        fns = [lambda fn=fn: fn(pcf), compiled]
        py, comp = rate(fns, number, repeat)
        (interp,) = rate([interpreted], max(10, number // 20), max(2, repeat // 2))
        line = f"  {name:26s} {py:9.0f} {comp:9.0f} {comp / py:5.2f}x {interp:8.0f} {interp / py:5.3f}x"
        ratios.append(comp / py)
        if numba:
            b = lib.batch(name, frames, [{}], backend="numba")
            if b.backend == "numba":
                assert [tuple(r) for r in b.parts.tolist()] == want, f"{name}: numba differs from CPython"
                sets = [{}] * 16
                lib.batch(name, grid, sets, backend="numba")
                (one,) = rate([lambda name=name: lib.batch(name, frames, [{}], backend="numba")],
                              max(10, number // 10), repeat)
                (per,) = rate([lambda name=name: lib.batch(name, grid, sets, backend="numba")],
                              max(3, number // 100), repeat)
                per *= len(grid) * len(sets)
                line += f" {one:8.0f} {per:9.0f} {per / py:5.1f}x"
            else:
                line += f"  declined: {b.reason}"
        print(line, flush=True)
    return ratios


def dump(paths: list[str], name: str) -> None:
    """The generated source of function ``name`` in each library of ``paths`` that has it."""
    import shapedsl
    from shapedsl.backends.compiled.runtime import compile_function
    for path in paths:
        lib = shapedsl.load_library(path)
        if name in lib.functions:
            entry, reason, src = compile_function(lib.state.globals[name], lib.limits)
            print(f"# {path}: {name}" + ("" if entry is not None else f" (runs on the interpreter: {reason})"))
            print(src)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lib", nargs="*", default=sorted(str(p) for p in (ROOT / "examples").glob("*/library.py")))
    ap.add_argument("--number", type=int, default=300, help="calls per timing run")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--no-numba", action="store_true", help="skip the numba grid columns")
    ap.add_argument("--dump", metavar="NAME", help="print the compiled path's generated source of NAME")
    args = ap.parse_args()
    sys.setrecursionlimit(10_000)
    if args.dump:
        dump(args.lib, args.dump)
        return
    ratios = []
    for lib in args.lib:
        ratios += bench_library(Path(lib).resolve(), args.number, args.repeat, not args.no_numba)
    gmean = math.exp(sum(math.log(r) for r in ratios) / len(ratios))
    print(f"\ncompiled / CPython: geometric mean {gmean:.2f}x over {len(ratios)} functions "
          f"(min {min(ratios):.2f}x, max {max(ratios):.2f}x)")


if __name__ == "__main__":
    main()
