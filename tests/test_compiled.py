"""The compiled path (shapedsl.backends.compiled.compiler) equals the interpreter, outcome by outcome:
every part field (repr, so int vs float and float bits count), the error type, message and
span, and which limit fires, on the corpus, every example library and proposal, and
hypothesis-generated programs."""
from __future__ import annotations

import random
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import shapedsl
from differential import FRAMES, parameter_sets
from shapedsl.backends.compiled.runtime import fallback_reason
from test_differential_hypothesis import programs

ROOT = Path(__file__).resolve().parent.parent
FILES = sorted((ROOT / "tests" / "corpus").glob("*.py")) + sorted((ROOT / "examples").glob("*/library.py")) \
    + sorted((ROOT / "examples").glob("*/implementations/*/*.py"))


def outcome(lib, engine, name, *args, raw=False, **kwargs):
    lib.engine = engine
    try:
        if raw:
            return ("ok", repr(lib.call_raw(name, *args, **kwargs)))
        return ("ok", tuple(repr(p._state()) for p in lib.call(name, *args, **kwargs)))
    except shapedsl.UserCodeError as exc:
        return ("raise", exc.error_type, exc.user_message, str(exc.span))
    except shapedsl.ResourceLimitError as exc:
        return ("limit", exc.resource, str(exc))
    except shapedsl.ShapeDSLError as exc:
        return (type(exc).__name__, str(exc))
    finally:
        lib.engine = "compiled"


def both(lib, name, *args, **kwargs):
    a = outcome(lib, "interpreter", name, *args, **kwargs)
    b = outcome(lib, "compiled", name, *args, **kwargs)
    assert a == b, f"{name}{args} {kwargs}"
    return a


@pytest.mark.parametrize("path", FILES, ids=[str(p.relative_to(ROOT)) for p in FILES])
def test_compiled_equals_interpreter(path: Path):
    lib = shapedsl.compile_library(path.read_text(encoding="utf-8"), filename=str(path))
    rng = random.Random(path.name)
    compared = 0
    for name, info in lib.functions.items():
        if info.kind not in ("library", "sampler"):
            continue
        sets = parameter_sets(info, rng) if info.kind == "library" else [{}]
        for kwargs in sets:
            for frame in FRAMES:
                for seed in ((0,) if info.kind == "library" else (0, 1, 7)):
                    both(lib, name, shapedsl.CoordFrame(*frame), seed=seed, **kwargs)
                    compared += 1
        # the same limit fires at the same statement: a budget that stops the first call midway
        frame = shapedsl.CoordFrame(*FRAMES[0])
        for steps in (3, 17, 60):
            both(lib, name, frame, limits=shapedsl.Limits(steps=steps))
        both(lib, name, frame, limits=shapedsl.Limits(parts=2))
        both(lib, name, frame, limits=shapedsl.Limits(memory_cells=12))
        assert fallback_reason(lib.state.globals[name], lib.limits) is None, name
    assert compared > 0


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(programs(), st.sampled_from([(0.5, 2, True), (-1.5, 0, False), (2.5, -3, True), (0.0, 1, False)]),
       st.sampled_from([None, 5, 40]))
def test_generated_programs_compiled_equals_interpreter(src, args, steps):
    lib = shapedsl.compile_library(src, filename="<gen>")
    limits = shapedsl.Limits(steps=steps) if steps else None
    both(lib, "compute", *args, raw=True, limits=limits)
    assert fallback_reason(lib.state.globals["compute"], lib.limits) is None


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(programs(), st.sampled_from([(0.5, 2, True), (-1.5, 0, False), (2, -3, True), (1e308, 1, False)]),
       st.sampled_from([None, 5, 40]))
def test_specialised_entry_equals_interpreter(src, args, steps):
    # a float parameter gives the function a specialised entry (FunctionCompiler.specialise:
    # float locals unguarded), which a float argument takes and an int one does not
    from shapedsl.backends.compiled.runtime import compiled_entry
    lib = shapedsl.compile_library(src.replace("def compute(a, b, c):", "def compute(a: float, b, c):"),
                                   filename="<gen>")
    limits = shapedsl.Limits(steps=steps) if steps else None
    both(lib, "compute", *args, raw=True, limits=limits)
    assert compiled_entry(lib.state.globals["compute"], lib.limits).spec is not None


TRICKY = '''
import math
from typing import List

def helper(x, scale=2, acc=[]):
    acc.append(x)
    return x * scale

def tricky(CF: CoordFrame, n: int = 3, mode: str = "a") -> List[Part]:
    parts = []
    table = {"a": 1, "b": 2.5}
    k = table[mode] if mode in table else 0
    vals = [i * 0.5 for i in range(n) if i % 2 == 0]
    pairs = {i: j for i, j in zip(range(n), vals)}
    total = sum(v for v in vals) + len(pairs)
    a, (b, c) = 1, [2, 3]
    s = f"{mode}-{n:03d}-{total!r}"
    while n > 0:
        n -= 1
        if n == 1:
            continue
        parts.append(Part(CF.width / (n + 1), CF.height, CF.depth, CF.x_pos + helper(k), CF.y_pos, CF.z_pos, name=s))
    else:
        parts += [make_part("end", 0.1, 0.1, 0.1, a, b, c)]
    assert len(parts) > 0, "no parts"
    if mode == "zero":
        return [Part(1 / (n - n), 1, 1, 0, 0, 0)]
    if mode == "unbound":
        if n > 100:
            late = 1
        return [Part(late, 1, 1, 0, 0, 0)]
    if mode == "raise":
        raise ValueError("bad mode", mode)
    if mode == "big":
        return [Part(1, 1, 1, 2 ** 62 * 4, 0, 0)]
    if mode == "sorted":
        return sorted(parts, key=width_of)
    return parts

def width_of(p):
    return -p.width
'''


@pytest.mark.parametrize("mode", ["a", "b", "c", "zero", "unbound", "raise", "big", "sorted"])
def test_tricky_constructs(mode):
    lib = shapedsl.compile_library(TRICKY, filename="tricky.py")
    cf = shapedsl.CoordFrame(1, 1, 1, 0, 0, 0)
    for n in (0, 1, 3, 6):
        got = both(lib, "tricky", cf, n=n, mode=mode)
        if mode == "zero":
            assert got[:2] == ("raise", "ZeroDivisionError")
        if mode == "unbound":
            assert got[:2] == ("raise", "UnboundLocalError")
    assert both(lib, "tricky", cf, mode=mode, limits=shapedsl.Limits(call_depth=1))[:2] == ("limit", "call_depth")
    assert fallback_reason(lib.state.globals["tricky"], lib.limits) is None


def test_nested_functions_and_unknown_nodes():
    src = ("def f(CF: CoordFrame, k: int = 2) -> list:\n    def g(x, y=k):\n        return x * y + k\n"
           "    def h(F: CoordFrame):\n        return [Part(g(F.width), 1, 1, 0, 0, 0)]\n"
           "    return h(CF) + sorted([Part(g(1), 1, 1, 0, 0, 0)], key=g2)\n"
           "def g2(p):\n    return p.width\n")
    lib = shapedsl.compile_library(src)
    assert fallback_reason(lib.state.globals["f"], lib.limits) is None
    assert both(lib, "f", shapedsl.CoordFrame(1, 1, 1, 0, 0, 0))[0] == "ok"
    # Library.call refuses k=None at the boundary (issue 10 §6); call_raw lets the code raise
    assert both(lib, "f", shapedsl.CoordFrame(1, 1, 1, 0, 0, 0), k=None)[0] == "ArgumentError"
    assert both(lib, "f", shapedsl.CoordFrame(1, 1, 1, 0, 0, 0), k=None, raw=True)[0] == "raise"
    # a node kind the generator does not know: that function runs on the interpreter
    from dataclasses import dataclass
    from shapedsl.backends.compiled import runtime as compiled_rt
    from shapedsl import ir
    @dataclass(frozen=True)
    class Mystery:
        span: object
    fn = lib.state.globals["g2"]
    fake = compiled_rt.UserFunction(ir.FunctionDef("m", (), None, (ir.ExprStmt(Mystery(fn.defn.span), fn.defn.span),),
                                                   None, frozenset(), fn.defn.span, fn.defn.span), fn.module, None, ())
    assert "Mystery" in fallback_reason(fake, lib.limits)


def test_generated_code_has_no_user_text():
    from shapedsl.backends.compiled.runtime import compile_function
    src = "def evil_name__(CF: CoordFrame) -> list:\n    __x = 'import os'\n    return [Part(1, 1, 1, 0, 0, 0, name=__x)]\n"
    lib = shapedsl.compile_library(src.replace("__x", "xx"))
    entry, reason, code = compile_function(lib.state.globals["evil_name__"], lib.limits)
    assert entry is not None, reason
    assert "import os" not in code and "xx" not in code and "evil" not in code
    assert entry.__globals__["__builtins__"] == {}


def test_every_step_limit_fires_at_the_same_statement():
    # straight-line runs are charged at once when no charge in them can reach a check
    # (shapedsl.backends.compiled.segments): at every budget the same limit fires at the same statement
    lib = shapedsl.load_library(ROOT / "examples" / "chair" / "library.py")
    frame = shapedsl.CoordFrame(*FRAMES[0])
    for name in ("four_leg_base", "ladder_back", "pedestal_base", "sample_shape"):
        outcomes = {both(lib, name, frame, limits=shapedsl.Limits(steps=steps))[0] for steps in range(1, 260)}
        assert outcomes == {"limit", "ok"}, name


PROGRAMS = sorted((ROOT / "examples").glob("*/programs/*.py"))


@pytest.mark.parametrize("path", PROGRAMS, ids=[str(p.relative_to(ROOT)) for p in PROGRAMS])
def test_example_programs_compiled_equals_interpreter(path: Path):
    lib = shapedsl.load_program(path).library      # program() calls the category's library
    assert both(lib, "program", raw=True)[0] == "ok"
    for steps in (5, 40, 150):
        both(lib, "program", raw=True, limits=shapedsl.Limits(steps=steps))
    both(lib, "program", raw=True, limits=shapedsl.Limits(parts=3))


def test_direct_calls_are_the_builtins_table():
    # compiled_calls._DIRECT is read off shapedsl.runtime.builtins (one definition): every entry is the
    # table's own `direct`, and the built-in's impl computes exactly that function
    from shapedsl.runtime import builtins as B
    from shapedsl.backends.compiled.calls import _DIRECT
    from shapedsl.ops import LimitExceeded, check_int
    table = {b.name: b for b in list(B.FUNCTIONS.values()) + list(B.MATH.attrs.values()) if isinstance(b, B.Builtin)}
    assert {"len", "abs", "round", "int", "float", "range", "zip", "enumerate", "math.sqrt"} <= set(_DIRECT)
    rt = shapedsl.runtime.interp.Interpreter()
    samples = [(0.5,), (-2,), (2.5,), (3, 2), (1e300, 1e300), (-0.0,), ("7",), ([1, 2],), ([1, 2], (3, 4)), (2 ** 70,), ()]

    def run(f):
        try:
            v = f()
            return ("ok", repr(list(v)) if isinstance(v, (zip, enumerate)) else repr(v))
        except (Exception, LimitExceeded) as exc:
            return ("raise", type(exc).__name__)
    for name, (pyfn, checked) in _DIRECT.items():
        assert table[name].direct == (pyfn, checked), name
        for args in samples:
            want = run(lambda: check_int(pyfn(*args), rt.limits) if checked else pyfn(*args))
            assert run(lambda: table[name].impl(rt, list(args), {})) == want, (name, args)


def test_fast_lane_reuse_keeps_calls_apart():
    # the fast lane (shapedsl.backends.compiled.callplan) keeps a runtime whose run ended for the next call, the
    # bound defaults of the last frame and one entry per limits: interleaved calls with other
    # frames, arguments, seeds and limits (some stopped by a limit) each equal the interpreter
    lib = shapedsl.load_library(ROOT / "examples" / "chair" / "library.py")
    frames = [shapedsl.CoordFrame(*f) for f in FRAMES]
    tight = shapedsl.Limits(steps=40)
    first = both(lib, "four_leg_base", frames[0])
    for i in range(12):
        frame = frames[i % 3]
        both(lib, "four_leg_base", frame, limits=tight if i % 4 == 1 else None)
        both(lib, "four_leg_base", frame, leg_width=0.1 + 0.01 * i, stretcher_style=["h", "box", "none"][i % 3])
        both(lib, "four_leg_base", frame, leg_width=1 if i % 2 else 0.1)          # an int: the generic entry
        both(lib, "sample_shape", frame, seed=i % 5, limits=shapedsl.Limits(parts=3) if i % 3 == 2 else None)
    assert both(lib, "four_leg_base", frames[0]) == first
