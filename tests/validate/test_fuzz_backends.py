"""A small seeded slice of the three-way differential fuzzer (``tests/fuzzgen.py``): random
LLM-style library functions under CPython, the reference interpreter and every registered grid
backend, which must agree exactly; the long run is ``benchmarks/fuzz_backends.py``."""
import pytest

import fuzzgen
from shapedsl import Limits
from threeway import compare

SEEDS = (3, 11, 17)


@pytest.mark.parametrize("seed", SEEDS)
def test_fuzzed_function_agrees_on_every_path(seed):
    src = fuzzgen.program(seed)
    rep = compare(src, "f", fuzzgen.paramsets(seed), limits=Limits(steps=20_000))
    assert not rep.mismatches, (src, rep.mismatches)
    assert rep.calls > 0


def test_fuzzed_functions_mostly_run_jitted():
    # the generator writes what LLMs write; the numba generator must translate most of it
    from shapedsl import compile_library
    from shapedsl.backends.numba.executor import generate_source
    from shapedsl.backends.numba.codegen import Unsupported
    ok = 0
    for seed in range(40):
        lib = compile_library(fuzzgen.program(seed), "<fuzz>")
        try:
            generate_source(lib, "f", ("f", "i", "b", "E"), lib.limits, ("a", "b", "c"))
            ok += 1
        except Unsupported:
            pass
    assert ok >= 32, f"{ok}/40 translated"
