"""The embedding API: loading libraries and programs, signatures and doc-strings, calling,
the Part/CoordFrame values, the error classes, and isolation (caller objects never change,
nothing but ShapeDSLError subclasses escapes)."""
from __future__ import annotations

import math
import os
import random
from pathlib import Path

import pytest

import shapedsl
from shapedsl import (
    CompileError, CoordFrame, InvalidOutputError, Limits, Part, ResourceLimitError, ShapeDSLError,
    UserCodeError, compile_library, load_library, load_program)
from shapedsl.runtime import pyref
from shapedsl.ir import T
from shapedsl.library import NO_DEFAULT

ROOT = Path(__file__).resolve().parent.parent
CHAIR = ROOT / "examples" / "chair"
PROGRAMS = sorted((ROOT / "examples").glob("*/programs/*.py"))
CF = CoordFrame(0.6, 0.45, 0.6, 0.0, -0.27, 0.0)

LIB = '''"""A small test library."""
from typing import List
import math
import random

SCALE = 1.0


def slats(CF: CoordFrame, num_slats: int = 3, gap: float = 0.1, style: str = "flat",
          has_rail: bool = False) -> List[Part]:
    """
    Description: Vertical slats across the frame, with an optional rail on top.
    Parts:
        slats: num_slats vertical slats.
        rail: an optional top rail.
        Valid options: [num_slats + (1 if has_rail else 0)]
    Parameters:
        num_slats (int): number of slats, range [2, 6].
        gap (float): gap between slats as a fraction of the frame width, range [0.0, 0.2].
        style (str): slat profile, one of "flat", "thin".
        has_rail (bool): adds a top rail.
    """
    rail_h = CF.height * 0.1 if has_rail else 0.0
    h = CF.height - rail_h
    pitch = CF.width / num_slats
    w = pitch * (1 - gap) * (0.5 if style == "thin" else 1.0) * SCALE
    left = CF.x_pos - CF.width / 2
    bottom = CF.y_pos - CF.height / 2
    parts = [make_part(f"slat_{i}", w, h, CF.depth, left + pitch * (i + 0.5), bottom + h / 2, CF.z_pos)
             for i in range(num_slats)]
    if has_rail:
        parts.append(make_part("rail", CF.width, rail_h, CF.depth, CF.x_pos, bottom + h + rail_h / 2, CF.z_pos))
    return parts


def twice(CF: CoordFrame) -> List[Part]:
    """
    Description: Two slat sets side by side.
    Parts:
        slats: six slats.
        Valid options: [6]
    """
    half = CF.width / 2
    a = CoordFrame(half, CF.height, CF.depth, CF.x_pos - half / 2, CF.y_pos, CF.z_pos)
    b = CoordFrame(half, CF.height, CF.depth, CF.x_pos + half / 2, CF.y_pos, CF.z_pos)
    return slats(a) + slats(b)


def total(xs: list, d: dict) -> float:
    xs.append(100)
    xs[0] = -1
    xs[1].append("inner")
    d["added"] = True
    d["k"].append(1)
    return len(xs) + len(d)


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    n = random.randint(2, 6)
    return slats(G_CF, num_slats=n, gap=random.uniform(0.0, 0.2), style=random.choice(["flat", "thin"]))
'''


@pytest.fixture(scope="module")
def lib():
    return compile_library(LIB, filename="slats.py")


# ------------------------------------------------------------------ loading
def test_load_library_from_a_path():
    lib = load_library(CHAIR / "library.py")
    assert lib.filename == str(CHAIR / "library.py")
    assert {"four_leg_base", "sled_base", "seat"} <= set(lib.functions)
    assert set(lib.library_functions) == set(lib.functions) - {"sample_shape"}
    assert lib.functions["sample_shape"].kind == "sampler"
    assert load_library(str(CHAIR / "library.py")) is not None


def test_load_library_is_cached_and_reloads_after_a_change(tmp_path):
    p = tmp_path / "lib.py"
    p.write_text("def f() -> int:\n    return 1\n")
    a = load_library(p)
    assert load_library(p) is a
    p.write_text("def f() -> int:\n    return 22\n")
    os.utime(p, (1_000_000_000, 1_000_000_000))
    assert load_library(p).call_raw("f") == 22


def test_load_library_errors_are_shapedsl_errors(tmp_path):
    with pytest.raises(ShapeDSLError) as info:
        load_library(tmp_path / "missing.py")
    assert [d.code for d in info.value.diagnostics] == ["SD007"]
    bad = tmp_path / "bad.py"
    bad.write_text("def f() -> int:\n    import os\n    return 1\n")
    with pytest.raises(CompileError) as info:
        load_library(bad)
    (d,) = info.value.diagnostics
    assert (d.code, d.span.file, d.span.line, d.span.col) == ("SD201", str(bad), 2, 5)


def test_compile_library_filename_is_used_in_diagnostics():
    with pytest.raises(CompileError) as info:
        compile_library("X = (\n", filename="my/lib.py")
    assert info.value.diagnostics[0].span.file == "my/lib.py"
    assert str(info.value).startswith("my/lib.py:")


def test_compile_library_keeps_warnings(lib):
    lib2 = compile_library("def f() -> int:\n    return 1\n\n\nprint(f())\n", filename="w.py")
    assert [d.code for d in lib2.diagnostics] == ["SD208"]
    assert lib.diagnostics == ()


# ------------------------------------------------------------------ signatures and doc-strings
def test_signature_params_types_defaults_and_options(lib):
    info = lib.functions["slats"]
    assert info.kind == "library"
    sig = info.signature
    assert [p.name for p in sig.params] == ["CF", "num_slats", "gap", "style", "has_rail"]
    assert [p.type for p in sig.params] == [T.FRAME, T.INT, T.FLOAT, T.STR, T.BOOL]
    assert [p.annotation for p in sig.params] == ["CoordFrame", "int", "float", "str", "bool"]
    cf, num, gap, style, rail = sig.params
    assert cf.default is NO_DEFAULT and not cf.has_default
    assert (type(num.default), num.default) == (int, 3)
    assert (type(gap.default), gap.default) == (float, 0.1)
    assert style.default == "flat" and style.options == ("flat", "thin")
    assert rail.default is False
    assert num.range == (2.0, 6.0) and gap.range == (0.0, 0.2)
    assert sig.frame_param is cf
    assert sig.shape_params == (num, gap, style, rail)
    assert sig.returns == "List[Part]"
    assert str(sig) == ("(CF: CoordFrame, num_slats: int = 3, gap: float = 0.1, style: str = 'flat', "
                        "has_rail: bool = False) -> List[Part]")


def test_doc(lib):
    doc = lib.functions["slats"].doc
    assert doc.description.startswith("Vertical slats across the frame")
    assert doc.valid_options == (("num_slats + (1 if has_rail else 0)", 16),)
    assert doc.params["style"].options == ("flat", "thin")
    assert lib.functions["total"].doc is None


def test_function_kinds(lib):
    kinds = {n: f.kind for n, f in lib.functions.items()}
    assert kinds == {"slats": "library", "twice": "library", "total": "helper", "sample_shape": "sampler"}
    assert set(lib.library_functions) == {"slats", "twice"}
    assert (lib.functions["slats"].span.line, lib.functions["slats"].span.col) == (9, 5)


# ------------------------------------------------------------------ calling
def test_call_returns_parts(lib):
    parts = lib.call("slats", CoordFrame(1.0, 0.5, 0.2, 0.0, 0.25, 0.0), num_slats=4, has_rail=True)
    assert len(parts) == 5
    assert all(isinstance(p, Part) for p in parts)
    p = parts[0]
    assert p.name == "slat_0"
    assert p.dimensions == (p.width, p.height, p.depth)
    assert p.position == (p.x_pos, p.y_pos, p.z_pos) == (-0.375, 0.225, 0.0)
    assert p.origin == "slats"
    assert parts[-1].name == "rail"


def test_call_accepts_frame_like_values(lib):
    a = lib.call("slats", CoordFrame(1, 1, 1, 0, 0, 0))
    b = lib.call("slats", (1, 1, 1, 0, 0, 0))
    c = lib.call("slats", pyref.namespace()["CoordFrame"](1, 1, 1, 0, 0, 0))
    assert [p.as_tuple() for p in a] == [p.as_tuple() for p in b] == [p.as_tuple() for p in c]


def test_numbers_keep_their_types(lib):
    parts = lib.call("slats", CoordFrame(1, 2, 3, 0, 0, 0), num_slats=2, gap=0.0)
    assert type(parts[0].depth) is int and parts[0].depth == 3
    assert type(parts[0].z_pos) is int


def test_origin_is_the_outermost_library_function(lib):
    parts = lib.call("twice", CF)
    assert len(parts) == 6 and {p.origin for p in parts} == {"twice"}


def test_valid_options(lib):
    assert lib.valid_options("slats") == [3]
    assert lib.valid_options("slats", num_slats=5, has_rail=True) == [6]
    assert lib.valid_options("total") is None


def test_sampler_with_seed(lib):
    a = lib.call("sample_shape", CF, seed=3)
    b = lib.call("sample_shape", CF, seed=3)
    assert [(p.as_tuple(), p.name) for p in a] == [(p.as_tuple(), p.name) for p in b]
    outs = {tuple(p.as_tuple() for p in lib.call("sample_shape", CF, seed=s)) for s in range(6)}
    assert len(outs) > 1


def test_sampler_equals_cpython_after_random_seed(lib):
    state = random.getstate()
    try:
        ns = pyref.namespace()
        exec(compile(LIB, "slats.py", "exec"), ns)
        random.seed(3)
        expected = [tuple(getattr(p, k) for k in ("width", "height", "depth", "x_pos", "y_pos", "z_pos")) + (p.name,)
                    for p in ns["sample_shape"](ns["CoordFrame"](*CF.as_tuple()))]
    finally:
        random.setstate(state)
    got = [p.as_tuple() + (p.name,) for p in lib.call("sample_shape", CF, seed=3)]
    assert got == expected
    assert random.getstate() == state


def test_load_program_execute_chair():
    path = CHAIR / "programs" / "chair_2248.py"
    if not path.exists():
        pytest.skip("examples/chair/programs not present")
    prog = load_program(path)
    parts = prog.execute()
    lib = load_library(CHAIR / "library.py")
    assert parts and all(isinstance(p, Part) for p in parts)
    assert {p.origin for p in parts} <= set(lib.library_functions) | {None}
    assert any(p.origin is None for p in parts)          # the make_part in program() itself
    assert any(p.origin == "sled_base" for p in parts)


@pytest.mark.parametrize("path", PROGRAMS, ids=[f"{p.parent.parent.name}/{p.name}" for p in PROGRAMS])
def test_every_example_program_executes(path):
    parts = load_program(path).execute()
    assert parts
    for p in parts:
        assert all(math.isfinite(v) for v in p.as_tuple()) and min(p.dimensions) > 0
        j = p.to_json()
        assert set(j) == {"label", "function", "center", "size"}


def test_compile_program_from_source(tmp_path):
    (tmp_path / "library.py").write_text(LIB)
    src = ("from library import slats\n\n\ndef program() -> List[Part]:\n"
           "    return slats(CoordFrame(1, 1, 1, 0, 0, 0), num_slats=2) + [make_part('top', 1, 0.1, 1, 0, 0.55, 0)]\n")
    prog = shapedsl.compile_program(src, str(tmp_path / "p.py"), search_dirs=(tmp_path,))
    parts = prog.execute()
    assert [p.origin for p in parts] == ["slats", "slats", None]
    assert [p.name for p in parts] == ["slat_0", "slat_1", "top"]


# ------------------------------------------------------------------ values
def test_values_are_immutable():
    p = Part(1, 2, 3, 0, 0, 0, name="x")
    with pytest.raises(AttributeError):
        p.width = 5
    with pytest.raises(AttributeError):
        CF.x_pos = 1.0
    with pytest.raises(AttributeError):
        del p.name
    assert p.as_tuple() == (1, 2, 3, 0, 0, 0)


def test_part_and_frame_repr():
    assert repr(Part(1, 2.0, 3, 0, 0, 0, name="a")) == "Part(1, 2.0, 3, 0, 0, 0, name='a')"
    assert repr(CoordFrame(1, 2, 3, 0.5, 0, 0)) == "CoordFrame(1, 2, 3, 0.5, 0, 0)"


# ------------------------------------------------------------------ errors
def test_error_classes():
    for cls in (CompileError, UserCodeError, ResourceLimitError, InvalidOutputError):
        assert issubclass(cls, ShapeDSLError)
    assert issubclass(ShapeDSLError, Exception)


def test_user_code_error(lib):
    src = "def f(xs: list) -> int:\n    total = 0\n    return xs[len(xs)]\n"
    with pytest.raises(UserCodeError) as info:
        compile_library(src, "u.py").call_raw("f", [1, 2])
    exc = info.value
    assert exc.error_type == "IndexError"
    assert exc.line == 3
    assert exc.span.file == "u.py"
    assert [d.code for d in exc.diagnostics] == ["SD506"]
    assert "IndexError" in str(exc)


def test_user_raise_keeps_class_and_message():
    src = "def f(x: int) -> int:\n    if x < 0:\n        raise ValueError(f'negative: {x}')\n    return x\n"
    with pytest.raises(UserCodeError) as info:
        compile_library(src, "u.py").call_raw("f", -2)
    assert (info.value.error_type, info.value.user_message, info.value.line) == ("ValueError", "negative: -2", 3)


def test_argument_errors_at_the_api_boundary(lib):
    from shapedsl.runtime.arguments import ArgumentError
    with pytest.raises(ArgumentError) as info:
        lib.call("slats", CF, bogus=1)
    assert "has no parameter 'bogus' (its parameters are: num_slats, gap, style, has_rail)" in str(info.value)
    # the error points at the function's definition in its own file
    assert {d.span.file for d in info.value.diagnostics} == {"slats.py"}
    with pytest.raises(ShapeDSLError):
        lib.call("no_such_function", CF)
    # a helper is not held to a library signature: CPython's TypeError from the interpreter
    with pytest.raises(UserCodeError) as uinfo:
        compile_library("def f(x: int) -> int:\n    return x\n", "h.py").call_raw("f", bogus=1)
    assert uinfo.value.error_type == "TypeError"


@pytest.mark.parametrize("kwargs, message", [
    ({"num_slats": "four"}, "parameter 'num_slats' expects int, got str 'four'"),
    ({"num_slats": 4.0}, "parameter 'num_slats' expects int, got float 4.0"),
    ({"num_slats": True}, "parameter 'num_slats' expects int, got bool True"),
    ({"gap": "0.1"}, "parameter 'gap' expects float, got str '0.1'"),
    ({"gap": float("nan")}, "parameter 'gap' must be a finite number, got nan"),
    ({"gap": float("inf")}, "parameter 'gap' must be a finite number, got inf"),
    ({"style": "wavy"}, "parameter 'style' must be one of 'flat', 'thin', got 'wavy'"),
    ({"has_rail": 1}, "parameter 'has_rail' expects bool, got int 1"),
])
def test_arguments_are_checked_against_the_typed_signature(lib, kwargs, message):
    from shapedsl.runtime.arguments import ArgumentError
    with pytest.raises(ArgumentError) as info:
        lib.call("slats", CF, **kwargs)
    assert message in str(info.value)
    (d,) = info.value.diagnostics
    assert d.code == "SD304" and d.span.line == next(p.span.line for p in lib.functions["slats"].defn.params
                                                       if p.name == next(iter(kwargs)))


def test_out_of_range_numbers_pass_through_the_api(lib):
    from shapedsl.runtime.arguments import check_arguments
    info = lib.functions["slats"]
    lo, hi = info.signature.params[1].range
    assert check_arguments(info, (), {"num_slats": int(hi) + 3}) == \
        [f"slats(): num_slats={int(hi) + 3} is outside its documented range [{lo:g}, {hi:g}]"]
    assert check_arguments(info, (), {"gap": 0.15}) == []
    assert len(lib.call("slats", CF, num_slats=int(hi) + 3)) == int(hi) + 3     # allowed through


def test_resource_limit_errors():
    src = ('def spin() -> int:\n    n = 0\n    while True:\n        n += 1\n    return n\n\n\n'
           'def many() -> list:\n    return [Part(1, 1, 1, 0, 0, 0) for i in range(100)]\n\n\n'
           'def big() -> list:\n    return [0] * 2000\n\n\n'
           'def long() -> str:\n    return "ab" * 2000\n\n\n'
           'def bounce(g, k: int) -> int:\n    return g(g, k + 1)\n\n\n'
           'def deep() -> int:\n    return bounce(bounce, 0)\n')
    lib = compile_library(src, "r.py")
    small = Limits(steps=10_000, parts=10, list_length=1_000, string_length=1_000, call_depth=20)
    for name, resource in [("spin", "steps"), ("many", "parts"), ("big", "list_length"), ("long", "string_length")]:
        with pytest.raises(ResourceLimitError) as info:
            lib.call_raw(name, limits=small)
        assert info.value.resource == resource, name
        assert [d.code for d in info.value.diagnostics] == ["SD509"]
    with pytest.raises(ResourceLimitError) as info:
        lib.call_raw("deep", limits=small)
    assert info.value.resource == "call_depth"
    with pytest.raises(ResourceLimitError) as info:
        lib.call_raw("spin", limits=Limits(timeout_s=0.05))
    assert info.value.resource in ("timeout_s", "steps")


def test_invalid_output_errors():
    src = ("from typing import List\nimport math\n\n\n"
           "def nan(CF: CoordFrame) -> List[Part]:\n    return [Part(math.nan, 1, 1, 0, 0, 0)]\n\n\n"
           "def zero(CF: CoordFrame) -> List[Part]:\n    return [Part(0, 1, 1, 0, 0, 0)]\n\n\n"
           "def notlist(CF: CoordFrame) -> List[Part]:\n    return Part(1, 1, 1, 0, 0, 0)\n\n\n"
           "def mixed(CF: CoordFrame) -> List[Part]:\n    return [Part(1, 1, 1, 0, 0, 0), 3]\n\n\n"
           "def strsize(CF: CoordFrame) -> List[Part]:\n    return [Part('1', 1, 1, 0, 0, 0)]\n")
    lib = compile_library(src, "o.py")
    # what the type inference sees is rejected at load time (issue 10 §4) ...
    for name, code in (("nan", "SD708"), ("zero", "SD708"), ("notlist", "SD701"), ("mixed", "SD702"),
                       ("strsize", "SD706")):
        assert lib.functions[name].kind == "rejected" and lib.functions[name].rejected[0].code == code
        with pytest.raises(CompileError, match=code):
            lib.call(name, CF)
    # ... and what only a run shows is an InvalidOutputError
    src = ("from typing import List\nimport math\n\n\n"
           "def nan(CF: CoordFrame) -> List[Part]:\n    return [Part(CF.width * math.inf, 1, 1, 0, 0, 0)]\n\n\n"
           "def zero(CF: CoordFrame) -> List[Part]:\n    return [Part(CF.width - CF.width, 1, 1, 0, 0, 0)]\n\n\n"
           "def _same(x):\n    return x\n\n\n"
           "def notlist(CF: CoordFrame) -> List[Part]:\n    return _same(Part(1, 1, 1, 0, 0, 0))\n\n\n"
           "def strsize(CF: CoordFrame) -> List[Part]:\n    return [Part(_same('1'), 1, 1, 0, 0, 0)]\n")
    lib = compile_library(src, "o.py")
    for name in ("nan", "zero", "notlist", "strsize"):
        with pytest.raises(InvalidOutputError):
            lib.call(name, CF)


# ------------------------------------------------------------------ isolation
def test_caller_objects_are_unchanged(lib):
    xs = [1, ["nested"], 3]
    d = {"k": [], "j": (1, [2])}
    result = lib.call_raw("total", xs, d)
    assert result == 4 + 3
    assert xs == [1, ["nested"], 3]
    assert d == {"k": [], "j": (1, [2])}


def test_caller_frame_is_unchanged(lib):
    cf = CoordFrame(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
    lib.call("twice", cf)
    assert cf.as_tuple() == (1.0, 1.0, 1.0, 0.0, 0.0, 0.0)


@pytest.mark.parametrize("arg", [{1, 2}, lambda: 1, object(), b"x", range(3), math.nan, math.inf, [math.nan],
                                 {"k": object()}, Path("/etc/passwd")])
def test_hostile_arguments_are_refused(lib, arg):
    with pytest.raises(ShapeDSLError):
        lib.call_raw("total", arg, {})


@pytest.mark.parametrize("cf", [(math.nan, 1, 1, 0, 0, 0), (1, 1, 1, 0, 0, math.inf), ("1", 1, 1, 0, 0, 0),
                                (1, 1), None, "frame", object()])
def test_bad_frames_are_refused(lib, cf):
    with pytest.raises(ShapeDSLError):
        lib.call("slats", cf)


HOSTILE = [
    # each must fail with a ShapeDSLError (at compile or run time), nothing else
    "def f():\n    return ().__class__.__bases__[0].__subclasses__()\n",
    "def f():\n    return [x for x in ().__class__.__mro__]\n",
    "def f():\n    g = print\n    return g.__self__\n",
    "def f():\n    return math.sys\n",
    "import math\n\ndef f():\n    return math.__loader__\n",
    "import random\n\ndef f():\n    return random._inst\n",
    "def f():\n    return f.__globals__\n",
    "def f(x=1):\n    return x.real\n",
    "def f():\n    return 'a'.format_map({})\n",
    "def f():\n    return (1).bit_length()\n",
    "def f():\n    return [].copy.__self__\n",
    "def f():\n    return Part(1, 1, 1, 0, 0, 0).__reduce__()\n",
    "def f():\n    return Part(1, 1, 1, 0, 0, 0).origin\n",
    "def f():\n    return Part(1, 1, 1, 0, 0, 0).with_origin('x')\n",
    "def f():\n    return CoordFrame(1, 1, 1, 0, 0, 0).min_corner\n",
    "def f():\n    s = 'x'\n    for i in range(40):\n        s = s + s\n    return len(s)\n",
    "def f():\n    xs = [0]\n    for i in range(40):\n        xs = xs * 2\n    return len(xs)\n",
    "def f():\n    return 10 ** 10 ** 10\n",
    "def f():\n    return f'{1:>99999999999}'\n",
    "def g(h):\n    return h(h)\n\ndef f():\n    return g(g)\n",
    "def f():\n    return sorted([3, 1], key=f)\n",
    "def f():\n    xs = []\n    for i in range(100000):\n        xs = [xs]\n    return str(xs)\n",
    "def f():\n    xs = []\n    ys = []\n    for i in range(100000):\n        xs = [xs]\n        ys = [ys]\n    return xs == ys\n",
    "def f():\n    d = {}\n    for i in range(100000):\n        d = {'k': d}\n    return f'{d}'\n",
]


@pytest.mark.parametrize("src", HOSTILE)
def test_hostile_sources_only_raise_shapedsl_errors(src):
    try:
        lib = compile_library(src, "h.py")
        lib.call_raw("f", limits=Limits(timeout_s=1.0, steps=200_000))
    except ShapeDSLError:
        return
    except BaseException as exc:  # pragma: no cover - what this test is about
        pytest.fail(f"{type(exc).__name__} escaped: {exc}")
    pytest.fail("hostile source ran without an error")


# ------------------------------------------------------------------ run-time NameError (issue 10 §3)
_TYPO = '''import math

def base(CF: CoordFrame, fancy: bool = False) -> List[Part]:
    """
    Description: a slab.
    Parts:
        slab: the slab.
        Valid options: [1]
    Parameters:
        fancy (bool): the rarely taken branch, with a typo.
    """
    if fancy:
        return [make_part("slab", CF.width * scal, CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]
    return [make_part("slab", CF.width, CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]


def other(CF: CoordFrame) -> List[Part]:
    return [make_part("a", mathh.sqrt(CF.width), CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]
'''


def test_undefined_name_raises_name_error_where_cpython_does():
    lib = compile_library(_TYPO, filename="typo.py")           # loads: SD301 is a check error only
    assert [d.code for d in lib.diagnostics if d.is_error] == ["SD301", "SD301"]
    cf = CoordFrame(1, 1, 1, 0, 0, 0)
    assert len(lib.call("base", cf)) == 1                       # the branch not taken: CPython's result
    with pytest.raises(UserCodeError) as info:
        lib.call("base", cf, fancy=True)
    assert (info.value.error_type, info.value.user_message, info.value.line) == \
        ("NameError", "name 'scal' is not defined", 13)
    with pytest.raises(UserCodeError) as info:                  # a module that is not defined either
        lib.call("other", cf)
    assert (info.value.error_type, info.value.user_message) == ("NameError", "name 'mathh' is not defined")
    ns = {}
    from shapedsl.runtime import pyref
    ns = pyref.namespace()
    exec(compile(_TYPO, "typo.py", "exec"), ns)
    with pytest.raises(NameError, match="name 'scal' is not defined"):
        ns["base"](ns["CoordFrame"](1, 1, 1, 0, 0, 0), fancy=True)


def test_undefined_name_is_still_a_check_error():
    from shapedsl.check import check_source
    report = check_source(_TYPO, "typo.py", probes=2)
    codes = [(d.code, d.span.line) for d in report.diagnostics if d.is_error]
    assert ("SD301", 13) in codes and ("SD301", 18) in codes
    assert report.errors and any(d.code == "SD506" and "NameError" in d.message for d in report.diagnostics)


def test_library_function_is_decided_once_at_lowering():
    # a private helper that takes a frame and returns parts is a helper: the sampler's parts
    # are attributed to the public library function, and the loader calls it a helper too
    src = '''from typing import List

def _slab(cf: CoordFrame, name: str) -> List[Part]:
    return [make_part(name, cf.width, cf.height, cf.depth, cf.x_pos, cf.y_pos, cf.z_pos)]


def slab(CF: CoordFrame) -> List[Part]:
    return _slab(CF, "slab")


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    return slab(G_CF) + _slab(G_CF, "loose")
'''
    lib = compile_library(src, "k.py")
    assert {n: f.kind for n, f in lib.functions.items()} == {"_slab": "helper", "slab": "library",
                                                             "sample_shape": "sampler"}
    assert {n: f.defn.kind for n, f in lib.functions.items()} == {n: f.kind for n, f in lib.functions.items()}
    parts = lib.call("sample_shape", CoordFrame(1, 1, 1, 0, 0, 0))
    assert [(p.name, p.origin) for p in parts] == [("slab", "slab"), ("loose", None)]
