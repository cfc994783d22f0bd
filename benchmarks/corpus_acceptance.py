"""Measurement (not a test): how much of the LLM-style corpus shapedsl accepts, and on how many
cases its result equals CPython's.

    python benchmarks/corpus_acceptance.py

For each file in tests/corpus/: does ``compile_library`` accept it; then every library function
and sampler runs on the differential test's parameter sets and frames (tests/differential.py),
under CPython and under the reference interpreter.  The last line reads
``corpus: A/N files accepted, E/C cases equal to CPython``.
"""
from __future__ import annotations

import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

import shapedsl  # noqa: E402
from differential import cpython_namespace, outcomes  # noqa: E402


def main() -> None:
    files = sorted((ROOT / "tests" / "corpus").glob("*.py"))
    accepted = equal = cases = 0
    for path in files:
        source = path.read_text(encoding="utf-8")
        try:
            lib = shapedsl.compile_library(source, filename=str(path))
        except shapedsl.ShapeDSLError as exc:
            print(f"{path.name}: not accepted: {str(exc).splitlines()[0]}")
            continue
        accepted += 1
        ns = cpython_namespace(source, str(path))
        for *_, expected, got in outcomes(lib, ns, random.Random(path.name)):
            cases += 1
            equal += expected == got
    print(f"corpus: {accepted}/{len(files)} files accepted, {equal}/{cases} cases equal to CPython")


if __name__ == "__main__":
    main()
