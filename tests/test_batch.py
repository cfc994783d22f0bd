"""Library.batch equals Library.call execution by execution (which fail, every part's floats),
on every example library function, on the reference path and the numba grid backend."""
from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pytest

import shapedsl
from differential import FRAMES, parameter_sets

ROOT = Path(__file__).resolve().parent.parent
LIBS = sorted((ROOT / "examples").glob("*/library.py"))


def per_call(lib, name, frames, paramsets):
    ok, rows = [], []
    for f in frames:
        for ps in paramsets:
            try:
                parts = lib.call(name, shapedsl.CoordFrame(*(float(v) for v in f)), **ps)
            except shapedsl.ShapeDSLError:
                ok.append(False)
                rows.append([])
                continue
            ok.append(True)
            rows.append([[float(v) for v in p.as_tuple()] for p in parts])
    return ok, rows


def assert_same(b, ok, rows):
    assert list(b.ok) == ok
    assert len(b.offsets) == len(ok) + 1
    for e, want in enumerate(rows):
        assert b.execution(e).tolist() == want, f"execution {e}"


@pytest.mark.parametrize("path", LIBS, ids=[p.parent.name for p in LIBS])
def test_batch_equals_call(path):
    lib = shapedsl.load_library(path)
    frames = np.array(FRAMES)
    for name, info in lib.library_functions.items():
        sets = parameter_sets(info, random.Random(name), n=4)
        sets += [{"no_such_parameter": 1}, {}]          # the first fails every execution, as call does
        ok, rows = per_call(lib, name, frames, sets)
        assert_same(lib.batch(name, frames, sets), ok, rows)
        assert_same(lib.batch(name, frames, sets, backend="reference"), ok, rows)


def test_batch_on_numba_and_arguments():
    pytest.importorskip("numba")
    lib = shapedsl.load_library(ROOT / "examples" / "chair" / "library.py")
    frames = np.array(FRAMES)
    sets = [{}, {"stretcher_style": "box", "leg_width": 0.1}, {"stretcher_style": "nope"}, {"leg_width": 2}]
    b = lib.batch("four_leg_base", frames, sets, backend="numba")
    assert b.backend == "numba", b.reason
    assert_same(b, *per_call(lib, "four_leg_base", frames, sets))
    one = lib.batch("four_leg_base", FRAMES[0])           # one frame, the defaults
    assert len(one) == 1 and one.ok[0] and one.execution(0).shape == (7, 6)
    for bad in ([[1, 2, 3]], [[1, 1, 1, 0, 0, float("nan")]], "frames"):
        with pytest.raises(shapedsl.ShapeDSLError):
            lib.batch("four_leg_base", bad)
    with pytest.raises(shapedsl.ShapeDSLError):
        lib.batch("sample_shape", frames)                 # a sampler, not a library function
    with pytest.raises(shapedsl.ShapeDSLError):
        lib.batch("no_such_function", frames)


# found by the security suite's numba path: what the grid backends must decline or pass through
def _one_fn(body: str, params: str = "") -> shapedsl.Library:
    return shapedsl.compile_library(f"from typing import List\n\ndef f(CF: CoordFrame{params}) -> List[Part]:\n{body}",
                                    filename="edge.py")


def test_parameters_named_like_call_arguments():
    lib = _one_fn("    return [Part(CF.width * name, 1.0, seed, 0.0, 0.0, 0.0)]\n", ", name: float = 0.5, seed: float = 2.0")
    want = lib.call("f", shapedsl.CoordFrame(1.0, 1.0, 1.0, 0.0, 0.0, 0.0), 0.25, 3.0)
    for backend in ("reference", "numba"):
        b = lib.batch("f", [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0]], [{"name": 0.25, "seed": 3.0}], backend=backend)
        assert b.ok[0] and b.execution(0).tolist() == [[p.width, p.height, p.depth, p.x_pos, p.y_pos, p.z_pos]
                                                       for p in want]


@pytest.mark.parametrize("body,reason", [
    ("    x = " + " + ".join(["CF.width"] * 900) + "\n    return [Part(x, 1.0, 1.0, 0.0, 0.0, 0.0)]\n", "too deeply"),
    ("    x = 0.0\n" + "".join(f"    for i in range(2):\n        x += {k}.0\n" for k in range(300)) +
     "    return [Part(x, 1.0, 1.0, 0.0, 0.0, 0.0)]\n", "too large"),
])
def test_numba_declines_what_it_cannot_translate_or_compile_quickly(body, reason):
    lib = _one_fn(body)
    b = lib.batch("f", [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0]], [{}], backend="numba")
    assert b.ok[0] and b.backend == "reference" and reason in b.reason
