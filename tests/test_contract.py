"""Issue 10 §4: one type-inference pass over the IR (shapedsl.analysis.typeinfer) and the interface contract
it states (shapedsl.analysis.contract): a library function that breaks it is rejected with a code, a
position and a hint; the rest of the file loads, runs and validates.  §8: the worker and the
in-process path return the same parts (ints stay ints, origin kept)."""
from __future__ import annotations

import pytest

import shapedsl
from shapedsl import CoordFrame, Limits, compile_library
from shapedsl.check import check_source
from shapedsl.diagnostics import CompileError
from shapedsl.analysis.typeinfer import FLOAT, INT, NUMBER, PART, STR, Type, infer_module, join, list_of
from shapedsl.library import build_module

CF = CoordFrame(1, 1, 1, 0, 0, 0)
ISOLATED = Limits(isolate=True, timeout_s=60)   # a worker process (its start is slow on a busy machine)


def _types(src: str):
    return infer_module(build_module(src, "t.py").module)


def test_join_is_a_least_upper_bound():
    assert join(INT, INT) == INT
    assert join(INT, FLOAT) == NUMBER == join(FLOAT, INT)
    assert join(list_of(Type("never")), list_of(PART)) == list_of(PART)
    assert join(list_of(PART), list_of(list_of(PART))) == list_of(Type("union", (PART, list_of(PART))))
    assert join(Type("unknown"), PART) == Type("unknown")


def test_inference_follows_appends_loops_helpers_and_comprehensions():
    mt = _types('''import math
SIZES = {"a": 1.0, "b": 2.0}

def _leg(cf: CoordFrame, w: float) -> Part:
    return make_part("leg", w, cf.height, w, cf.x_pos, cf.y_pos, cf.z_pos)

def legs(CF: CoordFrame, n: int = 4, style: str = "a") -> List[Part]:
    parts = []
    w = CF.width * SIZES[style]
    for i in range(n):
        parts.append(_leg(CF, w))
    xs = [i * 0.5 for i in range(n)]
    k = math.floor(w)
    pairs = [(i, p) for i, p in enumerate(parts)]
    parts += [_leg(CF, x) for x in xs]
    return parts
''')
    ft = mt.functions["legs"]
    v = ft.variables
    assert (v["parts"], v["w"], v["xs"], v["k"], v["i"]) == (list_of(PART), FLOAT, list_of(FLOAT), INT, INT)
    assert v["pairs"] == list_of(Type("tuple", (INT, PART)))
    assert [str(t) for _, t in ft.returns] == ["list[Part]"]
    assert mt.functions["_leg"].return_type == PART
    assert mt.constants["SIZES"] == Type("dict", (STR, FLOAT))
    ret = ft.returns[0][0]
    assert ft.of(ret.value) == list_of(PART)                 # any expression node has a type


def test_infer_types_of_one_function_and_the_loaders_types():
    from shapedsl.analysis.typeinfer import infer_types
    src = 'def f(CF: CoordFrame, n: int = 2) -> list:\n    return [make_part("a", CF.width, 1, 1, 0, 0, 0) for i in range(n)]\n'
    fn = build_module(src, "x.py").module.functions["f"]
    assert infer_types(fn).return_type == list_of(PART)     # without the module: globals unknown
    assert compile_library(src).types.functions["f"].return_type == list_of(PART)


_DOC = '''    """
    Description: a slab.
    Parts:
        slab: the slab.
        Valid options: [2]
    """
'''
_GOOD = _DOC + '''    return [make_part("a", CF.width, CF.height / 2, CF.depth, CF.x_pos, CF.y_pos - CF.height / 4, CF.z_pos),
            make_part("b", CF.width, CF.height / 2, CF.depth, CF.x_pos, CF.y_pos + CF.height / 4, CF.z_pos)]
'''

BROKEN = [
    ("SD701", "def f(CF: CoordFrame) -> List[Part]:\n" + _DOC
     + "    return make_part('a', 1, 1, 1, 0, 0, 0)\n"),
    ("SD702", "def f(CF: CoordFrame, n: int = 2) -> List[Part]:\n" + _DOC
     + "    out = []\n    for i in range(n):\n        out.append(g(CF))\n    return out\n"),
    ("SD702", "def f(CF: CoordFrame) -> List[Part]:\n" + _DOC + "    return [make_part('a', 1, 1, 1, 0, 0, 0), 1.5]\n"),
    ("SD703", "def f(CF: CoordFrame, b: bool = False) -> List[Part]:\n" + _DOC
     + "    if b:\n        return g(CF)\n"),
    ("SD703", "def f(CF: CoordFrame) -> List[Part]:\n" + _DOC + "    return\n"),
    ("SD704", "def f(width: float) -> List[Part]:\n" + _DOC + "    return [make_part('a', width, 1, 1, 0, 0, 0)]\n"),
    ("SD705", "def f(CF: CoordFrame, n=2) -> List[Part]:\n" + _DOC + "    return g(CF)\n"),
    ("SD705", "def f(CF: CoordFrame, ws: List[float] = [0.5]) -> List[Part]:\n" + _DOC + "    return g(CF)\n"),
    ("SD706", "def f(CF: CoordFrame) -> List[Part]:\n" + _DOC
     + "    return [make_part('a', 1, 1, 1, 0, 0, 0, color='red')]\n"),
    ("SD706", "def f(CF: CoordFrame) -> List[Part]:\n" + _DOC
     + "    return [make_part('a', CF, 1, 1, 0, 0, 0)]\n"),
    ("SD707", "def f(CF: CoordFrame) -> List[Part]:\n" + _DOC + "    return g\n"),
    ("SD708", "def f(CF: CoordFrame) -> List[Part]:\n" + _DOC + "    return [make_part('a', -1, 1, 1, 0, 0, 0)]\n"),
    ("SD708", "def f(CF: CoordFrame) -> List[Part]:\n" + _DOC
     + "    return [make_part('a', 1, float('inf'), 1, 0, 0, 0)]\n"),
    ("SD709", "def f(CF: CoordFrame) -> List[Part]:\n" + _DOC + "    g = 2\n    return g(CF)\n"),
]


@pytest.mark.parametrize("code,body", BROKEN, ids=[f"{c}-{i}" for i, (c, _) in enumerate(BROKEN)])
def test_a_broken_library_function_is_rejected_and_the_rest_loads(code, body):
    src = "import math\nfrom typing import List\n\n\ndef g(CF: CoordFrame) -> List[Part]:\n" + _GOOD + "\n\n" + body
    lib = compile_library(src, "c.py")                     # the file loads
    assert lib.functions["f"].kind == "rejected" and "f" not in lib.library_functions
    (d,) = [d for d in lib.functions["f"].rejected if d.code == code][:1]
    assert d.span.line >= src[:src.index("def f")].count("\n") + 1 and d.hint   # located in f, with a hint
    with pytest.raises(CompileError) as info:
        lib.call("f", CF)
    assert code in str(info.value)
    assert len(lib.call("g", CF)) == 2                     # the rest runs
    report = check_source(src, "c.py", probes=1)
    assert report.errors and code in {x.code for x in report.diagnostics if x.is_error}
    fr = {f.name: f for f in report.functions}
    assert "contract" in fr["f"].skipped and fr["g"].probes_run > 0


def test_stubs_helpers_and_good_libraries_are_not_rejected():
    src = ("from typing import List\n\n\ndef g(CF: CoordFrame) -> List[Part]:\n" + _GOOD
           + "\n\ndef stub(CF: CoordFrame, n: int = 2) -> List[Part]:\n" + _DOC + "    ...\n"
           + "\n\ndef _one(cf: CoordFrame) -> Part:\n    return make_part('x', 1, 1, 1, 0, 0, 0)\n")
    # what a flow-insensitive pass cannot decide is left to the run: a list pre-filled with None,
    # a variable that is None before it becomes the list
    src += ("\n\ndef slots(CF: CoordFrame, b: bool = True) -> List[Part]:\n" + _DOC
            + "    out = [None] * 2\n    for i in range(2):\n        out[i] = make_part('s', 1, 1, 1, i, 0, 0)\n"
            + "    res = None\n    if b:\n        res = out\n    else:\n        res = list(out)\n    return res\n")
    lib = compile_library(src, "ok.py")
    assert {n: f.kind for n, f in lib.functions.items()} == {"g": "library", "stub": "library", "_one": "helper",
                                                             "slots": "library"}
    assert len(lib.call("slots", CF)) == 2
    assert not [d for d in lib.diagnostics if d.code.startswith("SD7")]


def test_module_level_mutation_is_a_check_warning_naming_the_difference():
    src = "from typing import List\nSEEN = []\n\n\ndef g(CF: CoordFrame) -> List[Part]:\n" + _DOC \
        + "    SEEN.append(1)\n" + _GOOD.split('"""\n', 2)[2]
    report = check_source(src, "m.py", probes=0)
    (d,) = [d for d in report.diagnostics if d.code == "SD710"]
    assert not d.is_error and d.span.line == 12 and "restores module state after every call" in d.hint
    assert "CPython keeps" in d.hint


def test_worker_and_in_process_calls_return_the_same_parts():
    src = '''from typing import List


def legs(CF: CoordFrame, n: int = 2) -> List[Part]:
    return [make_part("leg", 1, 2, 0.5, i, 0, 0) for i in range(n)]


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    return legs(G_CF) + [make_part("loose", 1, 1, 1, 0, 0, 0)]
'''
    lib = compile_library(src, "w.py")
    for name in ("legs", "sample_shape"):
        here = [p._state() for p in lib.call(name, CF)]
        there = [p._state() for p in lib.call(name, CF, limits=ISOLATED)]
        assert here == there and all(type(a) is type(b) for x, y in zip(here, there) for a, b in zip(x, y))
    assert lib.call("sample_shape", CF, limits=ISOLATED)[-1].origin is None
    assert type(lib.call("legs", CF, limits=ISOLATED)[0].width) is int


def test_restricted_tier_has_the_subsets_math_and_random():
    from shapedsl.runtime import builtins as B
    from shapedsl.sandbox import restricted
    g = restricted.make_globals(0, set())
    assert set(vars(g["math"])) == set(B.MATH.attrs) and set(vars(g["random"])) == set(B.RANDOM.attrs)
    src = ("import math\nfrom typing import List\n\n\nclass H:\n    pass\n\n\n"
           "def f(CF: CoordFrame) -> List[Part]:\n"
           "    return [make_part('a', math.log1p(1.0), math.expm1(1.0), 1, 0, 0, 0)]\n")
    lib = compile_library(src, "r.py", allow_python=True)
    (p,) = lib.call("f", CF)
    import math
    assert (p.width, p.height) == (math.log1p(1.0), math.expm1(1.0))
    assert shapedsl.compile_library(src.replace("class H:\n    pass\n", "")).call("f", CF)[0].width == p.width
