"""The compiled path's sealed lists and bound free variables: a local list no other code can
hold (compiled_spec.sealed_lists) whose items infer types float, int or str gives its items'
kind to ``xs[i]``, ``for x in xs`` and ``min(xs)`` in ``_spec``, only while every binding and
append the emitter sees puts such items there; a name an enclosing scope has bound when a
comprehension or nested function is made is read without the unbound check.  Each case runs
on the interpreter and the compiled path with the same outcome, limits included."""
from __future__ import annotations

import re

import pytest

import shapedsl
from shapedsl.backends.compiled import specialise as compiled_spec
from shapedsl.backends.compiled.runtime import compile_function
from shapedsl.backends.compiled.specialise import ListOf, sealed_lists
from shapedsl.analysis.typeinfer import FLOAT, infer_specialised, list_of
from test_compiled import both

FRAME = shapedsl.CoordFrame(1.0, 0.8, 0.9, 0.0, 0.1, 0.0)

SEALED = '''
import math
from typing import List

def arms(CF: CoordFrame, n: int = 4, w: float = 0.1) -> List[Part]:
    us = [math.sin(2 * math.pi * i / n) for i in range(n)]
    vs = []
    for i in range(n):
        vs.append(math.cos(2 * math.pi * i / n))
    lo = min(us)
    span = max(vs) - min(vs)
    parts = []
    for i in range(n):
        x = (us[i] - lo) * CF.width + w
        z = vs[i] / span - lo
        parts.append(make_part("arm", w, 0.1, w, x, CF.y_pos, z))
    for u in us:
        parts.append(make_part("u", w, 0.1, w, u + 1.0, CF.y_pos, CF.z_pos))
    return parts
'''


def spec_source(lib, name) -> str:
    entry, reason, src = compile_function(lib.state.globals[name], lib.limits)
    assert entry is not None, reason
    assert entry.spec is not None
    return src.split("def _entry")[0]


def kinds_of(lib, name) -> dict:
    fn = lib.state.globals[name]
    return compiled_spec.spec_kinds(fn, compiled_spec.spec_types(fn))[0]


def test_sealed_list_items_have_their_kind():
    lib = shapedsl.compile_library(SEALED, filename="<t>")
    kinds = kinds_of(lib, "arms")
    assert kinds["us"] == kinds["vs"] == ListOf("f")
    src = spec_source(lib, "arms")
    assert ".impl(rt" not in src                 # min(us), max(vs): CPython's min and max, charged
    assert "_INDEXABLE" not in src               # us[i] with an int i: the list's item
    assert "_check_int" not in src               # us[i] - lo, u + 1.0: floats, no int64 check
    for n in (0, 1, 3, 6):                       # n = 0: min() of an empty list, at its span
        both(lib, "arms", FRAME, n=n)
    for steps in range(2, 80):                   # the same limit at the same statement
        both(lib, "arms", FRAME, limits=shapedsl.Limits(steps=steps))
    both(lib, "arms", FRAME, limits=shapedsl.Limits(memory_cells=12))


ESCAPES = '''
def keep(xs):
    return xs

def f(a: float):
    ok = [a, a]
    returned = [a]
    passed = [a]
    aliased = [a]
    stored = [a]
    added = [a]
    nested = [a]
    other = aliased
    stored[0] = 1
    keep(passed)
    b = added + [a]
    def g(nested):
        return nested
    return ok[0] + len(ok) + min(ok) + sum(ok), returned
'''


def test_a_list_other_code_can_hold_is_not_sealed():
    lib = shapedsl.compile_library(ESCAPES, filename="<t>")
    sealed = sealed_lists(lib.state.globals["f"].defn)
    assert "ok" in sealed
    for name in ("returned", "passed", "aliased", "stored", "added"):
        assert name not in sealed, name
    kinds = kinds_of(lib, "f")
    assert kinds["ok"] == ListOf("f")
    assert "nested" not in kinds                 # a nested function's parameter shares the name
    both(lib, "f", 0.5, raw=True)


APPENDS = '''
def f(a: float, k: int):
    xs = [a]
    xs.append(k)
    return max(xs) * 1
'''


def test_an_append_the_emitter_cannot_show_drops_the_kind(monkeypatch):
    # infer joins float and int items (no ListOf); told it is a list[float], the soundness check
    # still sees the int appended, drops the kind, and _spec returns CPython's int
    def wrong(fn, types, params, enclosing=None):
        ft = infer_specialised(fn, types, params, enclosing)
        ft.variables["xs"] = list_of(FLOAT)
        return ft
    lib = shapedsl.compile_library(APPENDS, filename="<t>")
    assert "xs" not in kinds_of(lib, "f")
    monkeypatch.setattr(compiled_spec, "infer_specialised", wrong)
    lib = shapedsl.compile_library(APPENDS, filename="<t>")
    assert kinds_of(lib, "f")["xs"] == ListOf("f")
    assert ".impl(rt" in spec_source(lib, "f")  # max(xs) of an unknown list: the built-in's own
    assert both(lib, "f", 0.5, 3, raw=True) == ("ok", "3")


FREE = '''
def f(a: float, late: bool):
    b = a * 2.0
    def g(u: float):
        return u + b + c
    if late:
        r = g(a)
    c = a + 1.0
    ys = [b + v for v in [a, c]]
    return g(a) + ys[1]
'''


@pytest.mark.parametrize("late", [False, True])
def test_free_names_bound_before_are_not_checked(late):
    lib = shapedsl.compile_library(FREE, filename="<t>")
    src = spec_source(lib, "f")
    # g reads b (bound before the def: no check) and c (bound after: checked when read, in g
    # and in its copy for a float u, and where the call under `if late` inlines it; not in the
    # last call's, c is bound there); the comprehension reads b and c, both bound by then
    assert src.count(" is _U: raise _unbound(") == 3
    out = both(lib, "f", 0.5, late, raw=True)
    assert out[0] == ("raise" if late else "ok")


TUPLES = '''
import math
from typing import List

def star(CF: CoordFrame, n: int = 5, w: float = 0.1) -> List[Part]:
    dirs = [(math.sin(2 * math.pi * i / n), math.cos(2 * math.pi * i / n)) for i in range(n)]
    lo = min(0.0, min(d[0] for d in dirs))
    parts = []
    for i, (ux, uz) in enumerate(dirs):
        parts.append(make_part(f"leg_{i}", w, 0.1, w, (ux - lo) * CF.width, CF.y_pos, uz + d[1] * 0.0))
    return parts
'''


def test_tuple_items_of_a_sealed_list_have_their_kinds():
    # d is a tuple of two floats, dirs a sealed list of them: d[0], the unpacked ux and uz, and
    # the min of the collected generator are floats; d read after the comprehension is unbound
    lib = shapedsl.compile_library(TUPLES.replace("uz + d[1] * 0.0", "uz"), filename="<t>")
    kinds = kinds_of(lib, "star")
    assert kinds["dirs"] == ListOf(("f", "f")) and kinds["d"] == ("f", "f")
    assert kinds["ux"] == kinds["uz"] == kinds["lo"] == "f"
    src = spec_source(lib, "star")
    assert "_check_int" not in src and ".impl(rt" not in src and "deep_check" not in src
    for n in (0, 1, 5):
        both(lib, "star", FRAME, n=n)
    for steps in (4, 9, 20, 21, 40):
        both(lib, "star", FRAME, limits=shapedsl.Limits(steps=steps))
    unbound = shapedsl.compile_library(TUPLES, filename="<t>")
    assert both(unbound, "star", FRAME)[0] == "raise"


HELPERS = '''
from typing import List

def legs(CF: CoordFrame, n: int = 4, w: float = 0.1) -> List[Part]:
    lo = CF.x_pos - CF.width / 2

    def to_x(u):
        a = u * (CF.width - w)
        return lo + a

    def half(v):
        return v / 2 if v > 0.0 else -v

    def label(k):
        return k * 2

    def scale(k):
        return k * 3

    parts = []
    for i in range(n):
        x = half(to_x(i / n))
        parts.append(make_part("leg", w, 0.1, w, x, CF.y_pos, CF.z_pos + label(i) * 0.0))
    extra = to_x(float(n)) + label(w) + scale(n) * 0.0 + scale(w) * 0.0
    ranked = sorted([w, 0.5], key=label)
    return parts + [make_part("end", w, 0.1, w, extra, CF.y_pos, CF.z_pos)]
'''


def test_nested_helpers_get_a_copy_for_their_callers_kinds():
    # to_x and half are called with floats, label and scale with an int and with a float:
    # to_x's copy knows u is a float, and both calls take it (its result a float: x keeps its
    # kind); half is one returned expression, inlined where it is called; label and scale have
    # no copy: scale is only ever called, so its local holds the generated function and its
    # calls call that; label is also a sort key, so it is a closure its calls go through
    lib = shapedsl.compile_library(HELPERS, filename="<t>")
    fn = lib.state.globals["legs"]
    sigs = compiled_spec.spec_analysis(fn, compiled_spec.spec_types(fn))[2]
    assert sorted(sigs.values()) == [("f",), ("f",)]
    src = spec_source(lib, "legs")
    assert len(re.findall(r"= _d\d+s\(rt, ", src)) == 2     # both calls of to_x call the copy
    assert len(re.findall(r"= _d\d+\(rt, ", src)) == 2      # scale's calls
    assert src.count(".entry(rt, ") == 2                       # label's; half's are inline
    assert src.count("_closure(") == 1                         # label's
    assert kinds_of(lib, "legs")["x"] == "f"
    for n in (0, 1, 3):
        both(lib, "legs", FRAME, n=n)
    for steps in range(2, 60):                   # every statement the limit can stop at
        both(lib, "legs", FRAME, limits=shapedsl.Limits(steps=steps))
    for depth in (1, 2):
        both(lib, "legs", FRAME, limits=shapedsl.Limits(call_depth=depth))


LATE = '''
def f(a: float, early: bool):
    def h(x):
        return g(x) + 1.0
    if early:
        r = h(a)
    def g(y):
        return y * 2.0
    return h(a) + g(-a)
'''


@pytest.mark.parametrize("early", [False, True])
def test_helpers_called_directly_keep_their_unbound_semantics(early):
    # h and g are only ever called: their locals hold the generated functions; h calls g
    # before g's def runs when early (the free-variable NameError, as the interpreter raises)
    lib = shapedsl.compile_library(LATE, filename="<t>")
    assert "_closure(" not in spec_source(lib, "f")
    out = both(lib, "f", 0.5, early, raw=True)
    assert out[0] == ("raise" if early else "ok")
    for depth in (1, 2, 3, 4):
        both(lib, "f", 0.5, False, raw=True, limits=shapedsl.Limits(call_depth=depth))
