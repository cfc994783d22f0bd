"""Issue 10 §4: the numba generator reads shapedsl.analysis.typeinfer's types (infer_specialised, seeded with
the argument kinds it compiles for) instead of inferring its own.  Each case is decided by what
infer says: change infer's answer and the generator's choice follows; a type that only infer
tracks (a part's field keeps the int it was given, as in CPython) makes the jitted result exact
where the generator's own lattice said "float"."""
import pytest

import shapedsl
import shapedsl.backends.numba.codegen as codegen
from shapedsl.backends.numba.executor import generate_source
from shapedsl.backends.numba.types import Unsupported
from shapedsl.analysis.typeinfer import (
    FLOAT, FLOAT_FRAME, INT, NUMBER, Type, UNKNOWN, infer_specialised, list_of)

from threeway import compare, library

BODY = """
k = n * 2
parts = []
for i in range(k):
    parts.append(make_part("p", 0.1 + i, 1.0, 1.0, 0.0, 0.0, 0.0))
return parts
"""


def _lib(body=BODY, params="n: int = 1"):
    return shapedsl.compile_library(library(body, params), "<infer-case>")


def _with_infer_saying(monkeypatch, name, t):
    """Make infer_specialised (as the generator calls it) report type t for variable name."""
    def patched(fn, types, params, enclosing=None):
        ft = infer_specialised(fn, types, params, enclosing)
        if name in ft.variables:
            ft.variables[name] = t
        return ft
    monkeypatch.setattr(codegen, "infer_specialised", patched)


def test_an_unknown_type_in_infer_declines_with_the_reason(monkeypatch):
    lib = _lib()
    generate_source(lib, "f", ("i",), lib.limits)          # infer: k is an int, so it translates
    _with_infer_saying(monkeypatch, "k", UNKNOWN)
    with pytest.raises(Unsupported, match="shapedsl.analysis.typeinfer cannot tell the type of 'k'"):
        generate_source(lib, "f", ("i",), lib.limits)


def test_the_representation_follows_infers_type(monkeypatch):
    # infer says int: range(k) is translated; infer says int-or-float: range() of it declines
    lib = _lib()
    _with_infer_saying(monkeypatch, "k", NUMBER)
    with pytest.raises(Unsupported, match="range\\(\\) of a value that may be a float"):
        generate_source(lib, "f", ("i",), lib.limits)


def test_specialised_inference_seeds_parameters_and_follows_calls():
    src = library("return [make_part('a', half(w), CF.width, 1.0, 0.0, 0.0, 0.0)]", "w: float = 0.5",
                  prelude="def half(x):\n    h = x / 2\n    return x // 2\n")
    lib = shapedsl.compile_library(src, "<t>")
    helper = lib.module.functions["half"]
    assert lib.types.functions["half"].variables["x"] == UNKNOWN           # unannotated
    assert infer_specialised(helper, lib.types, {"x": INT}).return_type == INT
    assert infer_specialised(helper, lib.types, {"x": FLOAT}).variables["h"] == FLOAT
    top = infer_specialised(lib.module.functions["f"], lib.types, {"CF": FLOAT_FRAME, "w": FLOAT})
    assert top.return_type == list_of(Type("Part"))


def test_comprehension_clauses_share_one_scope():
    lib = _lib("pairs = [(a, b) for a in (0, 1) for b in (0.5, w)]\nreturn [make_part('p', 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]",
               "w: float = 0.5")
    assert lib.types.functions["f"].variables["pairs"] == list_of(Type("tuple", (INT, FLOAT)))


def test_a_part_field_keeps_the_int_it_was_given():
    # CPython: p.width is the int n, so ys[p.width - 1] indexes; the generator's own lattice typed
    # every part field as a float, and its jitted executions raised TypeError (a float index)
    # where CPython's succeed.  infer types the field int-or-float: the generator declines
    body = """
p = make_part("a", n, 1.0, 1.0, 0.0, 0.0, 0.0)
ys = [1.5, 2.5, 3.5]
return [make_part("b", ys[p.width - 1], 1.0, 1.0, 0.0, 0.0, 0.0)]
"""
    rep = compare(library(body, "n: int = 2"), "f", [{"n": 1}, {"n": 2}, {"n": 3}])
    assert rep.calls > 0 and not rep.mismatches, rep.mismatches
    assert "numba" in rep.declined


def test_int_to_a_constant_power_is_an_int_for_infer_and_the_generator():
    # CPython: n ** 2 is an int, so round(c, 2) is that int; infer typed it int-or-float (an int
    # to a negative power is a float) and the generator declined round() to digits of it
    lib = _lib("c = n ** 2\nk = n ** -1\nreturn [make_part('p', 1.0 + round(c, 2), 1.0, 1.0, 0.0, 0.0, k)]")
    types = lib.types.functions["f"].variables
    assert types["c"] == INT and types["k"] == NUMBER
    generate_source(lib, "f", ("i",), lib.limits)
