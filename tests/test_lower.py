"""Stage 2: lowering to IR.  Name resolution, constant folding, and the located rejection of
everything outside the subset (beyond the golden files), including program files that import
a library."""
from __future__ import annotations

from pathlib import Path

import pytest

from shapedsl import CompileError, UserCodeError, compile_library, compile_program, ir
from shapedsl.check import check_source
from shapedsl.ir import Scope
from shapedsl.library import build_module
from shapedsl.ops import Op

ROOT = Path(__file__).resolve().parent.parent
CHAIR = ROOT / "examples" / "chair"


def module_of(src: str) -> ir.Module:
    built = build_module(src, "t.py")
    assert built.module is not None and not [d for d in built.diagnostics if d.is_error], built.diagnostics
    return built.module


def walk(node):
    """Every IR node below ``node`` (dataclass fields, tuples)."""
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, (tuple, list)):
            stack.extend(n)
            continue
        if not hasattr(n, "__dataclass_fields__"):
            continue
        yield n
        for name in n.__dataclass_fields__:
            if name != "span":
                stack.append(getattr(n, name))


def names(fn: ir.FunctionDef, ident: str) -> list[ir.Name]:
    return [n for n in walk(fn.body) if isinstance(n, ir.Name) and n.id == ident]


def diags(src: str):
    """The errors check reports for a snippet (most are helper-only: SD407 is not the point here)."""
    report = check_source(src, "t.py", probes=0)
    return [(d.code, d.span.line, d.span.col) for d in report.diagnostics if d.is_error and d.code != "SD407"]


# ------------------------------------------------------------------ scopes
def test_names_resolve_to_their_scopes():
    m = module_of(
        "X = 2\n\n"
        "def f(a: int) -> int:\n"
        "    b = a\n"
        "    def g(c: int) -> int:\n"
        "        return a + b + c + X + len([])\n"
        "    return g(1)\n"
    )
    f = m.functions["f"]
    g = [s for s in f.body if isinstance(s, ir.FunctionDef)][0]
    (a,) = names(g, "a")
    (c,) = names(g, "c")
    (x,) = names(g, "X")
    (ln,) = names(g, "len")
    assert (a.scope, a.depth) == (Scope.LOCAL, 1)
    assert (c.scope, c.depth) == (Scope.LOCAL, 0)
    assert x.scope is Scope.GLOBAL
    assert ln.scope is Scope.BUILTIN
    assert "b" in f.locals and "g" in f.locals


def test_comprehension_opens_a_scope_level():
    m = module_of("def f(n: int) -> list:\n    return [i * n for i in range(n)]\n")
    comp = [x for x in walk(m.functions["f"].body) if isinstance(x, ir.Comprehension)][0]
    i_uses = [x for x in walk(comp.elt) if isinstance(x, ir.Name) and x.id == "i"]
    n_uses = [x for x in walk(comp.elt) if isinstance(x, ir.Name) and x.id == "n"]
    assert (i_uses[0].scope, i_uses[0].depth) == (Scope.LOCAL, 0)
    assert (n_uses[0].scope, n_uses[0].depth) == (Scope.LOCAL, 1)
    # the first iterable is evaluated in the enclosing scope
    first = [x for x in walk(comp.generators[0].iter) if isinstance(x, ir.Name) and x.id == "n"]
    assert first[0].depth == 0


def test_local_assignment_anywhere_makes_a_name_local():
    m = module_of("X = 1\n\ndef f() -> int:\n    y = X\n    X = 2\n    return y\n")
    uses = names(m.functions["f"], "X")
    assert {u.scope for u in uses} == {Scope.LOCAL}


def test_function_metadata():
    m = module_of('def f(a: int, b: float = 1.5) -> float:\n    """doc"""\n    return a * b\n')
    f = m.functions["f"]
    assert [p.name for p in f.params] == ["a", "b"]
    assert [p.annotation for p in f.params] == ["int", "float"]
    assert f.params[1].default is not None
    assert f.returns == "float"
    assert f.docstring == "doc"
    assert f.doc_line == 2
    assert (f.name_span.line, f.name_span.col) == (1, 5)


# ------------------------------------------------------------------ constant folding
def _return_value(src: str):
    m = module_of(src)
    ret = [s for s in m.functions["f"].body if isinstance(s, ir.Return)][0]
    return ret.value


@pytest.mark.parametrize("expr,value", [
    ("2 * 3 + 1", 7), ("7 / 2", 3.5), ("-7 // 2", -4), ("-0.0", -0.0), ("2 ** 0.5", 2 ** 0.5),
    ("0.1 + 0.2 + 0.3", 0.1 + 0.2 + 0.3), ("-(3)", -3), ("2.0 * 3", 6.0),
])
def test_constant_folding_uses_cpython_semantics(expr, value):
    node = _return_value(f"def f():\n    return {expr}\n")
    assert isinstance(node, ir.Const)
    assert type(node.value) is type(value) and repr(node.value) == repr(value)


@pytest.mark.parametrize("expr,error", [("1 / 0", "ZeroDivisionError"), ("(-8.0) ** 0.5", "ValueError"),
                                         ("2 ** 64", None)])
def test_folding_leaves_what_raises_for_run_time(expr, error):
    src = f"def f():\n    x = 1\n    return {expr}\n"
    node = _return_value(src)
    assert isinstance(node, ir.BinOp)
    lib = compile_library(src, "t.py")
    if error:
        with pytest.raises(UserCodeError) as info:
            lib.call_raw("f")
        assert info.value.error_type == error
        assert info.value.line == 3


def test_binop_span_covers_both_operands():
    node = _return_value("def f(a: int, b: int) -> int:\n    return a + b * 2\n")
    assert isinstance(node, ir.BinOp) and node.op is Op.ADD
    assert (node.span.line, node.span.col, node.span.end_col) == (2, 12, 21)


# ------------------------------------------------------------------ rejections and their positions
REJECTED = [
    # (source, code, line, col)
    ("def f():\n    raise\n", "SD200", 2, 5),
    ("def f():\n    raise MyError('a')\n", "SD200", 2, 11),
    ("def f():\n    e = ValueError('x')\n    return 1\n", "SD200", 2, 9),
    ("def f():\n    break\n", "SD101", 2, 5),
    ("def f():\n    continue\n", "SD101", 2, 5),
    ("def f():\n    for i in range(3):\n        def g():\n            break\n    return 1\n", "SD101", 4, 13),
    ("def g(a=1):\n    return a\n\ndef f():\n    return g(a=1, a=2)\n", "SD101", 5, 19),
    ("def g(a=1, b=2):\n    return a\n\ndef f():\n    return g(a=1, 2)\n", "SD101", 5, 19),
    ("def f(a, a):\n    return a\n", "SD306", 1, 10),
    ("def f(a=1, b):\n    return a\n", "SD101", 1, 12),
    ("def f():\n    True = 1\n    return 1\n", "SD101", 2, 5),
    ("X = 99999999999999999999\n", "SD209", 1, 5),
    ("def f(" + ", ".join(f"a{i}=0" for i in range(70)) + "):\n    return 0\n", "SD209", 1, 7),
    ("from math import *\n", "SD201", 1, 1),
    ("from math import nothing\n", "SD204", 1, 18),
    ("from random import seed\n", "SD203", 1, 20),
    ("def f(xs: list):\n    g = xs.append\n    return g\n", "SD200", 2, 9),
    ("def f():\n    return '{}'.format(1)\n", "SD204", 2, 17),
    ("def f(a, *, b=1):\n    return a\n", "SD200", 1, 10),
    ("def f(a, /, b=1):\n    return a\n", "SD200", 1, 10),
    ("def f():\n    a, *b = [1, 2, 3]\n    return b\n", "SD200", 2, 8),
    ("def f(xs: list):\n    return [*xs]\n", "SD200", 2, 13),
    ("def f(d: dict):\n    return {**d}\n", "SD200", 2, 13),
    ("def g(a=1):\n    return a\n\ndef f(d: dict):\n    return g(**d)\n", "SD200", 5, 14),
    ("def f():\n    return await g()\n", "SD200", 2, 12),
    ("def f():\n    yield from [1]\n", "SD200", 2, 5),
    ("def f():\n    x = ...\n    return x\n", "SD200", 2, 9),
    ("return 1\n", "SD200", 1, 1),
    ("def __init__():\n    return 1\n", "SD202", 1, 5),
    ("def f(__x=1):\n    return __x\n", "SD202", 1, 7),
    ("def f(x):\n    return x.mro\n", "SD204", 2, 14),
    ("def f(x):\n    return x.gi_frame\n", "SD204", 2, 14),
    ("import math\n\ndef f():\n    return math.__dict__\n", "SD202", 4, 17),
    ("import random\n\ndef f():\n    return random.Random(1)\n", "SD203", 4, 19),
    ("def f():\n    return __import__('os')\n", "SD202", 2, 12),
    ("def f():\n    return globals()\n", "SD203", 2, 12),
    ("def f():\n    return vars()\n", "SD203", 2, 12),
    ("def f():\n    return compile('1', 'a', 'eval')\n", "SD203", 2, 12),
    ("def f():\n    breakpoint()\n", "SD203", 2, 5),
    ("def f(p):\n    setattr(p, 'width', 1)\n", "SD203", 2, 5),
    ("def f():\n    return list(map(abs, [1]))\n", "SD203", 2, 17),
    ("def f(parts: list):\n    parts[0].width = 1\n    return parts\n", "SD205", 2, 5),
    ("def f(p):\n    p.width += 1\n    return p\n", "SD205", 2, 5),
    ("def f(p):\n    a, p.width = 1, 2\n    return p\n", "SD205", 2, 8),
    ("def f(p, xs):\n    for p.x_pos in xs:\n        pass\n", "SD205", 2, 9),
    ("def f(p):\n    return p.label\n", "SD204", 2, 14),
    ("import math as m\n\ndef f():\n    return m.tau2\n", "SD204", 4, 14),
]


@pytest.mark.parametrize("src,code,line,col", REJECTED)
def test_rejected_constructs(src, code, line, col):
    assert diags(src) == [(code, line, col)]
    with pytest.raises(CompileError) as info:
        compile_library(src, "t.py")
    assert info.value.diagnostics[0].code == code


def test_match_statement_is_rejected_at_match():
    errs = diags("def f(x: int) -> int:\n    match x:\n        case 1:\n            return 1\n    return 0\n")
    assert len(errs) == 1
    code, line, col = errs[0]
    assert code in ("SD101", "SD200") and (line, col) == (2, 5)


@pytest.mark.parametrize("src", [
    "from math import sqrt, pi as PI\n\ndef f():\n    return sqrt(PI)\n",
    "import math as m\n\ndef f():\n    return m.sqrt(4)\n",
    "def f():\n    import math\n    return math.sqrt(4)\n",
    "def f():\n    import random\n    return random.random()\n",
    "import math\n\ndef f():\n    g = math.sqrt\n    return g(4)\n",
    "def f(_x=1):\n    _y = _x\n    return _y\n",
    "from typing import List, Dict, Optional, Tuple\nimport typing\n\ndef f(x: Optional[int] = None) -> Dict[str, List[int]]:\n    return {}\n",
    "X = max(1, 2)\nY = [i * 2 for i in range(3)]\n\ndef f():\n    return X, Y\n",
])
def test_accepted_forms(src):
    assert diags(src) == []
    compile_library(src, "t.py").call_raw("f")


def test_every_bad_statement_is_reported_in_one_pass():
    src = ("import os\n"
           "def f() -> int:\n"
           "    a = eval('1')\n"
           "    b = lambda: 1\n"
           "    c = {1, 2}\n"
           "    return undefined_name\n")
    codes = [c for c, _, _ in diags(src)]
    assert codes == ["SD201", "SD203", "SD200", "SD200", "SD301"]


def test_duplicate_definition_is_a_warning_and_the_later_wins():
    src = "def f():\n    return 1\n\ndef f():\n    return 2\n"
    report = check_source(src, "t.py", probes=0)
    assert [(d.code, d.severity.value, d.span.line) for d in report.diagnostics if d.code != "SD407"] == \
        [("SD305", "warning", 4)]
    assert compile_library(src, "t.py").call_raw("f") == 2


def test_module_constant_error_is_reported():
    report = check_source("X = 1 / 0\n\ndef f():\n    return X\n", "t.py", probes=0)
    assert [(d.code, d.span.line) for d in report.diagnostics] == [("SD506", 1)]


# ------------------------------------------------------------------ programs importing a library
def _program(tmp_path: Path, body: str, names: str = "*"):
    (tmp_path / "library.py").write_text((CHAIR / "library.py").read_text())
    src = f"from library import {names}\n\n\ndef program() -> List[Part]:\n    cf = CoordFrame(0.6, 0.45, 0.6, 0.0, -0.27, 0.0)\n{body}"
    path = tmp_path / "prog.py"
    path.write_text(src)
    return src, path


def test_program_imports_resolve_beside_the_file(tmp_path):
    src, path = _program(tmp_path, "    return four_leg_base(cf, leg_width=0.07)\n")
    parts = compile_program(src, str(path), search_dirs=(tmp_path,)).execute()
    assert len(parts) == 7 and all(p.origin == "four_leg_base" for p in parts)


def test_program_unknown_keyword_on_library_function(tmp_path):
    # the library's signatures are known when the program is compiled: SD303 at the keyword, a
    # check error; CPython raises the TypeError only when the call runs, and so does shapedsl
    src, path = _program(tmp_path, "    return four_leg_base(cf, leg_size=0.07)\n")
    built = build_module(src, str(path), search_dirs=(tmp_path,))
    assert [(d.code, d.span.line, d.span.col) for d in built.diagnostics if d.is_error] == [("SD303", 6, 30)]
    prog = compile_program(src, str(path), search_dirs=(tmp_path,))
    with pytest.raises(UserCodeError) as info:
        prog.execute()
    assert info.value.error_type == "TypeError" and "unexpected keyword argument 'leg_size'" in info.value.user_message
    assert info.value.line == 6


def test_program_too_many_arguments_to_library_function(tmp_path):
    src, path = _program(tmp_path, "    return four_leg_base(cf, 0.1, 0.1, 'h', 0.3, 0.05, 7)\n")
    built = build_module(src, str(path), search_dirs=(tmp_path,))
    assert [(d.code, d.span.line, d.span.col) for d in built.diagnostics if d.is_error] == [("SD302", 6, 12)]
    with pytest.raises(UserCodeError) as info:
        compile_program(src, str(path), search_dirs=(tmp_path,)).execute()
    assert info.value.error_type == "TypeError" and "positional argument" in info.value.user_message


def test_program_name_not_in_library(tmp_path):
    src, path = _program(tmp_path, "    return []\n", names="four_leg_base, nothing_here")
    with pytest.raises(CompileError) as info:
        compile_program(src, str(path), search_dirs=(tmp_path,))
    assert [d.code for d in info.value.diagnostics] == ["SD602"]
    assert "nothing_here" in info.value.diagnostics[0].message


def test_program_library_not_found(tmp_path):
    src = "from library import *\n\n\ndef program() -> List[Part]:\n    return []\n"
    with pytest.raises(CompileError) as info:
        compile_program(src, str(tmp_path / "prog.py"), search_dirs=(tmp_path,))
    assert [(d.code, d.span.line) for d in info.value.diagnostics] == [("SD601", 1)]


def test_program_without_program_function(tmp_path):
    (tmp_path / "library.py").write_text((CHAIR / "library.py").read_text())
    with pytest.raises(CompileError) as info:
        compile_program("from library import *\n\nX = 1\n", str(tmp_path / "p.py"), search_dirs=(tmp_path,))
    assert [d.code for d in info.value.diagnostics] == ["SD603"]


def test_library_import_without_search_dirs_is_rejected():
    assert diags("from library import *\n") == [("SD201", 1, 1)]
