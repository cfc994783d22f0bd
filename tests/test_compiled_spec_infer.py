"""The compiled path's specialised entry ``_spec`` takes the kinds of its locals from
shapedsl.analysis.typeinfer (compiled_spec.spec_kinds), not from an analysis of its own: what infer does not
know comes back guarded, an int-or-float or a bool local is no "f" or "i", and a kind the
emitter cannot carry (an item of a local list) is dropped without losing the rest."""
from __future__ import annotations

import shapedsl
from shapedsl.backends.compiled import specialise as compiled_spec
from shapedsl import ir
from shapedsl.backends.compiled.runtime import compile_function
from shapedsl.analysis.typeinfer import UNKNOWN, infer_specialised

SRC = '''
def f(a: float, flag: bool):
    x = a * 2.0
    n = 1
    if flag:
        n = 0.5
    b = a > 0.0
    k = len("ab")
    s = "w" + str(k)
    y = x + n
    return y
'''

GUARD = "_type(_l2) is _float or"        # the generic `x + n`, x = _l2 (the first local after a, flag)


def spec_source(lib, name="f") -> str:
    entry, reason, src = compile_function(lib.state.globals[name], lib.limits)
    assert entry is not None, reason
    assert entry.spec is not None
    return src.split("def _entry")[0]


def test_kinds_are_infers():
    lib = shapedsl.compile_library(SRC, filename="<t>")
    fn = lib.state.globals["f"]
    kinds, hoist = compiled_spec.spec_kinds(fn, compiled_spec.spec_types(fn))
    # x and y = x + n floats, k int, s str; n is int-or-float, b a bool, flag unknown (a bool parameter is not
    # checked by the dispatch): none of them has a kind
    assert kinds == {"a": "f", "x": "f", "k": "i", "s": "s", "y": "f"}
    assert not hoist
    assert GUARD not in spec_source(lib)        # x is known: `x + n` is CPython's + unguarded


def test_unknown_in_infer_brings_the_guard_back(monkeypatch):
    def knows_nothing_of_x(fn, types, params, enclosing=None):
        ft = infer_specialised(fn, types, params, enclosing)
        ft.variables["x"] = UNKNOWN
        for node in ir.walk(fn.body):
            if isinstance(node, ir.Name) and node.id == "x":
                ft._exprs[id(node)] = UNKNOWN
        return ft
    monkeypatch.setattr(compiled_spec, "infer_specialised", knows_nothing_of_x)
    lib = shapedsl.compile_library(SRC, filename="<t>")
    fn = lib.state.globals["f"]
    assert "x" not in compiled_spec.spec_kinds(fn, compiled_spec.spec_types(fn))[0]
    assert GUARD in spec_source(lib)
    lib.engine = "interpreter"
    want = lib.call_raw("f", 1.5, True)
    lib.engine = "compiled"
    assert lib.call_raw("f", 1.5, True) == want == 3.5


LIST_ITEMS = '''
from typing import List

def g(CF: CoordFrame, d: float = 0.5) -> List[Part]:
    zs = [CF.z_pos, CF.z_pos + d]
    seen = [zs]
    parts = []
    for z in zs:
        w = CF.width * d
        parts.append(make_part("p", w, 0.1, 0.1, CF.x_pos, CF.y_pos, z))
    return parts
'''


def test_a_kind_the_emitter_cannot_carry_is_dropped_alone():
    # infer knows z is a float (an item of a list of floats); zs is not sealed (another list
    # holds it: compiled_spec.sealed_lists), so the emitter does not trust its items, z loses
    # its kind and _spec keeps the others (and the hoisted frame)
    lib = shapedsl.compile_library(LIST_ITEMS, filename="<t>")
    fn = lib.state.globals["g"]
    kinds, hoist = compiled_spec.spec_kinds(fn, compiled_spec.spec_types(fn))
    assert kinds["z"] == "f" and kinds["w"] == "f" and hoist
    assert "zs" not in kinds
    src = spec_source(lib, "g")
    assert "_hf_width" in src
    assert "rt.origin, True)" not in src        # z: the one field not known to be a float
    sealed = shapedsl.compile_library(LIST_ITEMS.replace("    seen = [zs]\n", ""), filename="<t>")
    assert "rt.origin, True)" in spec_source(sealed, "g")
    frame = shapedsl.CoordFrame(1.0, 0.8, 0.9, 0.0, 0.1, 0.0)
    lib.engine = "interpreter"
    want = [p._state() for p in lib.call("g", frame)]
    lib.engine = "compiled"
    assert [p._state() for p in lib.call("g", frame)] == want


ALIASED = '''
def f(a: float):
    xs = [a]
    ys = xs
    ys.append(1)
    m = max(xs)
    return m * 1
'''


def test_the_soundness_check_catches_what_infer_gets_wrong():
    # infer is flow-insensitive and does not follow aliases: xs stays list[float] though the
    # int 1 was appended through ys, so it calls m a float; the emitter cannot show m's binding
    # is a float, so m loses the kind, and _spec returns CPython's int 1
    lib = shapedsl.compile_library(ALIASED, filename="<t>")
    fn = lib.state.globals["f"]
    assert compiled_spec.spec_kinds(fn, compiled_spec.spec_types(fn))[0]["m"] == "f"
    spec_source(lib)
    assert repr(lib.call_raw("f", 0.5)) == "1"
