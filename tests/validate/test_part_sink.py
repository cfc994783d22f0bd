"""Issue 11: the part sink (shapedsl/backends/numba_sink.py).  A library function whose result
is a plain accumulator writes its parts straight into the grid's CSR output; every other list,
and an accumulator the sink cannot take, goes through numba typed lists.  Both paths must give
the interpreter's results bit for bit, the sink included where a list outgrows its head-room."""
import numpy as np
import pytest

import shapedsl
from shapedsl.backends.numba.executor import compile_batch
from shapedsl.backends.numba.sink import accumulator

from threeway import compare, library

PART = 'make_part("p", {}, 1.0, 1.0, 0.0, 0.0, 0.0)'


def _fn(body, params="n: int = 2", prelude=""):
    lib = shapedsl.compile_library(library(body, params, prelude), "<sink>")
    return lib, lib.module.functions["f"]


@pytest.mark.parametrize("body,name", [
    (f"parts = []\nfor i in range(n):\n    parts.append({PART.format('1.0 + i')})\nreturn parts", "parts"),
    (f"out = []\nif n > 1:\n    out = []\n    out.extend([{PART.format('2.0')}])\n    return out\nreturn out", "out"),
    (f"parts = [{PART.format('1.0')}]\nparts += [{PART.format('2.0')}]\nparts = parts + []\n"
     f"return parts + [{PART.format('3.0')}]", "parts"),
    # read, aliased, returned under another name, closed over, or maybe unbound: not a sink
    (f"parts = []\nparts.append({PART.format('1.0')})\nk = len(parts)\nreturn parts", None),
    (f"parts = []\nother = parts\nother.append({PART.format('1.0')})\nreturn parts", None),
    (f"parts = []\nif n > 1:\n    return [{PART.format('1.0')}]\nreturn parts", None),
    (f"parts = []\ndef add():\n    parts.append({PART.format('1.0')})\nadd()\nreturn parts", None),
    (f"if n > 1:\n    parts = []\nparts.append({PART.format('1.0')})\nreturn parts", None),
    (f"parts = []\nparts.append(parts)\nreturn parts", None),
    (f"parts = [{PART.format('1.0')}]\nparts = parts + parts\nreturn parts", None),
    (f"parts = [{PART.format('1.0')}]\nreturn [{PART.format('1.0')}] + parts", None),
])
def test_accumulator_is_a_list_nothing_else_observes(body, name):
    _, fn = _fn(body)
    assert accumulator(fn) == name


def test_sink_and_typed_list_paths_agree_bit_for_bit():
    lib = shapedsl.load_library(str(__import__("pathlib").Path(__file__).resolve().parents[2]
                                    / "examples/chair/library.py"))
    frames = np.array([[1.0, 0.8, 0.6, 0.1, -0.2, 0.05], [0.5, 1.2, 0.9, -0.3, 0.4, 0.0]])
    for name in ("four_leg_base",):
        info = lib.functions[name]
        assert accumulator(lib.module.functions[name]) == "parts"
        sets = [{p.name: p.default for p in info.signature.shape_params}]
        sets += [{p.name: (o if p.options else p.default) for p in info.signature.shape_params}
                 for p0 in info.signature.shape_params for o in p0.options]
        kinds = tuple("E" if isinstance(v, str) else ("b" if type(v) is bool else ("i" if type(v) is int else "f"))
                      for v in sets[0].values())
        strings = tuple(sorted({o for p in info.signature.shape_params for o in p.options}))
        a = compile_batch(lib, name, kinds, lib.limits, strings, sink=True).run(frames, sets)
        b = compile_batch(lib, name, kinds, lib.limits, strings, sink=False).run(frames, sets)
        assert a.ok.any() and np.array_equal(a.ok, b.ok) and np.array_equal(a.offsets, b.offsets)
        assert np.array_equal(a.parts.view(np.int64), b.parts.view(np.int64))


def test_a_list_past_the_head_room_is_redone_exactly():
    # the same part appended n times: one part made, n in the list; with Limits(parts=3) the
    # grid keeps 3 free rows, so n > 3 is redone on the interpreter (which returns all n)
    body = f"p = {PART.format('1.0')}\nparts = []\nfor i in range(n):\n    parts.append(p)\nparts.extend([p])\nreturn parts"
    limits = shapedsl.Limits(parts=3)
    sets = [{"n": 1}, {"n": 2}, {"n": 6}]
    rep = compare(library(body, "n: int = 2"), "f", sets, limits=limits)
    assert not rep.mismatches, rep.mismatches
    lib = shapedsl.compile_library(library(body, "n: int = 2"), "<sink>", limits=limits)
    res = compile_batch(lib, "f", ("i",), limits).run(np.array([[1.0, 1.0, 1.0, 0.0, 0.0, 0.0]]), sets)
    assert res.redo.tolist() == [2] and res.ok[:2].all()
    assert res.offsets[:3].tolist() == [0, 2, 5]


def test_displays_concatenations_and_extends_of_the_sink_run_exactly():
    body = f"""def two(w):
    return [{PART.format('w')}, {PART.format('w * 2.0')}]

parts = [{PART.format('1.0')}, {PART.format('CF.width')}]
for i in range(n):
    parts += two(0.5 + i)
    parts = parts + [{PART.format('0.25 * i')}]
if n > 2:
    parts = [{PART.format('3.0')}]
parts.extend(two(-1.0 if n == 1 else 1.0))
return parts + two(2.0)"""
    sets = [{"n": n} for n in (0, 1, 2, 3, 4)]
    for limits in (shapedsl.Limits(), shapedsl.Limits(parts=9)):
        rep = compare(library(body, "n: int = 2"), "f", sets, limits=limits)
        assert not rep.mismatches and rep.fast["numba"] > 0, (rep.mismatches, rep.declined)
