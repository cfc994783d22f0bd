"""The shipped examples as a user meets them: every library checks clean, every program runs,
and the chair sampler draws valid, reproducible chairs inside its frame."""
from pathlib import Path

import pytest

import shapedsl
from shapedsl.check import check_file
from shapedsl.values import bounding_frame

ROOT = Path(__file__).resolve().parent.parent
LIBS = sorted((ROOT / "examples").glob("*/library.py"))
PROGRAMS = sorted((ROOT / "examples").glob("*/programs/*.py"))


@pytest.mark.parametrize("path", LIBS, ids=[p.parent.name for p in LIBS])
def test_example_library_checks_clean(path):
    report = check_file(str(path), probes=4)
    assert report.errors == 0, report.to_json()
    assert sum(f.kind == "library" for f in report.functions) >= 4


@pytest.mark.parametrize("path", PROGRAMS, ids=[f"{p.parts[-3]}/{p.stem}" for p in PROGRAMS])
def test_example_program_runs(path):
    parts = shapedsl.load_program(path).execute()
    assert len(parts) >= 3 and all(p.name for p in parts)


def test_chair_sampler():
    lib = shapedsl.load_library(ROOT / "examples/chair/library.py")
    cf = shapedsl.CoordFrame(0.6, 1.0, 0.6, 0.1, 0.0, -0.05)
    kinds = set()
    for seed in range(20):
        parts = lib.call("sample_shape", cf, seed=seed)
        again = lib.call("sample_shape", cf, seed=seed)
        assert [p.as_tuple() for p in parts] == [p.as_tuple() for p in again]
        bb = bounding_frame(parts)
        assert all(abs(a - b) < 1e-9 for a, b in zip(bb.as_tuple(), cf.as_tuple()))
        kinds |= {p.origin for p in parts}
    assert {"four_leg_base", "sled_base", "pedestal_base", "seat"} <= kinds
