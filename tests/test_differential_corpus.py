"""Differential tests: the reference interpreter equals CPython on the LLM-style corpus and on
every example library, implementation proposal and program, outcome by outcome."""
from __future__ import annotations

import random
from pathlib import Path

import pytest

import shapedsl
from differential import cpython_namespace, outcomes

ROOT = Path(__file__).resolve().parent.parent
CORPUS = sorted((ROOT / "tests" / "corpus").glob("*.py"))
EXAMPLE_LIBS = sorted((ROOT / "examples").glob("*/library.py")) + \
    sorted((ROOT / "examples").glob("*/implementations/*/*.py"))


def _ids(paths):
    return [str(p.relative_to(ROOT)) for p in paths]


@pytest.mark.parametrize("path", CORPUS + EXAMPLE_LIBS, ids=_ids(CORPUS + EXAMPLE_LIBS))
def test_interpreter_equals_cpython(path: Path):
    source = path.read_text(encoding="utf-8")
    lib = shapedsl.compile_library(source, filename=str(path))
    ns = cpython_namespace(source, str(path))
    rng = random.Random(path.name)
    compared = 0
    for name, kwargs, frame, seed, expected, got in outcomes(lib, ns, rng):
        assert got == expected, f"{name}({kwargs}) on {frame} seed {seed}"
        compared += 1
    assert compared > 0, "no library function was compared"


def test_corpus_is_big_enough():
    assert len(CORPUS) >= 40
