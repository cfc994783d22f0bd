"""Benchmark (not a test): load and check a 10-function library, cold and warm.

    python benchmarks/check.py

The library is the chair example's 8 functions plus two corpus functions.  "cold" is a new
process (grammar load included); "warm" repeats in the same process.  The last line reads
``check of a 10-function library: cold A s, warm B s (N probes per function)``.
"""
from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def library_source() -> str:
    parts = [(ROOT / "examples/chair/library.py").read_text()]
    for name in ("15_table_aprons.py", "25_open_shelves.py"):
        src = (ROOT / "tests/corpus" / name).read_text()
        parts.append("\n".join(l for l in src.splitlines() if not l.startswith(("from typing", "import ", "#"))))
    return "\n\n".join(parts)


def once(probes: int) -> float:
    from shapedsl.check import check_source
    src = library_source()
    start = time.perf_counter()
    report = check_source(src, "ten.py", probes=probes)
    elapsed = time.perf_counter() - start
    n = sum(f.kind == "library" for f in report.functions)
    assert n >= 10, n
    assert report.errors == 0, report.render()
    return elapsed


def main() -> None:
    probes = 8
    if sys.argv[1:] == ["--once"]:
        start = time.perf_counter()
        once(probes)
        print(f"{time.perf_counter() - start:.3f}")
        return
    start = time.perf_counter()
    subprocess.run([sys.executable, __file__, "--once"], check=True, stdout=subprocess.DEVNULL)
    cold = time.perf_counter() - start
    once(probes)
    warm = min(once(probes) for _ in range(3))
    print(f"check of a 10-function library: cold {cold:.2f} s (new process, imports included), "
          f"warm {warm:.2f} s ({probes} probes per function)")


if __name__ == "__main__":
    main()
