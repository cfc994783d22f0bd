"""Differential test of the numba backend against the reference interpreter: every example
implementation and every corpus library function, over a grid of parameter sets and frames,
must give the same outcome for every execution (which ones fail, and the exact floats of every
part).  Functions the fast path declines are reported, and must be few."""
import glob
import random
from pathlib import Path

import numpy as np
import pytest

import shapedsl
from differential import FRAMES, in_default_slice, parameter_sets
from shapedsl.validate.executors import run_fast, run_reference

ROOT = Path(__file__).resolve().parents[2]
PATHS = sorted(glob.glob(str(ROOT / "examples/*/implementations/*/*.py"))) + \
    sorted(glob.glob(str(ROOT / "examples/*/library.py"))) + sorted(glob.glob(str(ROOT / "tests/corpus/*.py")))
DECLINED: list = []

# Each function compiles a numba module (seconds, cold): the suite runs the chair library and
# 1 in SLICE of the rest (differential.in_default_slice; SHAPEDSL_FULL_DIFFERENTIAL=1: all).
SLICE = 5


def _selected(case_id: str) -> bool:
    return in_default_slice(case_id, SLICE)


def _cases():
    for path in PATHS:
        lib = shapedsl.load_library(path)
        for name, info in lib.functions.items():
            case_id = f"{Path(path).relative_to(ROOT)}::{name}"
            if info.kind == "library" and _selected(case_id):
                yield pytest.param(path, name, id=case_id)


@pytest.mark.parametrize("path,name", list(_cases()))
def test_fast_equals_reference(path, name):
    lib = shapedsl.load_library(path)
    info = lib.functions[name]
    sets = parameter_sets(info, random.Random(path + name), n=10)
    frames = np.array(FRAMES)
    ref = run_reference(lib, name, frames, sets)
    fast = run_fast(lib, name, frames, sets, min_executions=0)
    if fast.path == "reference":
        DECLINED.append((path, name, fast.reason))
        pytest.skip(f"fast path declined: {fast.reason}")
    assert np.array_equal(ref.ok, fast.ok), "which executions fail differs"
    assert np.array_equal(ref.offsets, fast.offsets), "part counts differ"
    assert np.array_equal(ref.parts, fast.parts), "part values differ"


def test_every_example_implementation_family_is_mostly_fast():
    # at least 85% of example implementations take the fast path
    examples, fast = [], 0
    for path in (p for p in PATHS if "/implementations/" in p):
        lib = shapedsl.load_library(path)
        name = next(n for n, f in lib.functions.items() if f.kind == "library")
        if not _selected(f"{Path(path).relative_to(ROOT)}::{name}"):
            continue
        examples.append(path)
        info = lib.functions[name]
        sets = [{p.name: p.default for p in info.signature.shape_params}]
        fast += run_fast(lib, name, np.array(FRAMES[:1]), sets, min_executions=0).path == "fast"
    assert fast >= 0.85 * len(examples), f"{fast}/{len(examples)} on the fast path"
