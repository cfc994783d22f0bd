"""Stage 1: reading and parsing source.  Positions of tokens and syntax errors, the accepted
encodings (BOM, CRLF, tabs), the rejected characters (NUL, lone CR, bidi controls) and hostile
inputs that must fail fast with a CompileError instead of a RecursionError."""
from __future__ import annotations

import ast
import re
import time

import pytest
from lark import Token

import shapedsl
from shapedsl import CompileError, compile_library
from shapedsl.check import check_source
from shapedsl.frontend.parse import _parser, parse_source, read_source

TERMINALS = {t.name for t in _parser().terminals} | {"$END"}


def tokens(tree):
    return [t for t in tree.scan_values(lambda v: isinstance(v, Token))]


def token(tree, value):
    found = [t for t in tokens(tree) if str(t) == value]
    assert found, value
    return found[0]


def compile_error(src, filename="t.py"):
    with pytest.raises(CompileError) as info:
        compile_library(src, filename)
    return info.value


def errors_of(src, filename="t.py"):
    """The errors check reports for a snippet (most are helper-only: SD407 is not the point here)."""
    report = check_source(src, filename, probes=0)
    return [(d.code, d.span.line, d.span.col) for d in report.diagnostics if d.is_error and d.code != "SD407"]


SIMPLE = "def f(x: int) -> int:\n    y = x * 2\n    return y + foo\n"


# ------------------------------------------------------------------ token positions
def test_token_positions_are_one_based_line_and_column():
    text, tree = parse_source("X = 1\nYY = X + 23\n", "t.py")
    t = token(tree, "23")
    assert (t.line, t.column, t.end_column) == (2, 10, 12)
    t = token(tree, "YY")
    assert (t.line, t.column) == (2, 1)


def test_token_positions_inside_a_function():
    _, tree = parse_source(SIMPLE, "t.py")
    assert (token(tree, "foo").line, token(tree, "foo").column) == (3, 16)
    assert (token(tree, "y").line, token(tree, "y").column) == (2, 5)


def test_diagnostic_positions_match_cpython_ast_positions():
    # the undefined name 'foo' is located exactly where CPython's ast puts it
    node = [n for n in ast.walk(ast.parse(SIMPLE)) if isinstance(n, ast.Name) and n.id == "foo"][0]
    assert errors_of(SIMPLE) == [("SD301", node.lineno, node.col_offset + 1)]


def test_positions_after_a_multiline_string():
    src = 'X = """a\nb\nc"""\nY = zz\n'
    # the check error, and the NameError that CPython raises there when the module is imported
    assert errors_of(src) == [("SD301", 4, 5), ("SD506", 4, 5)]


def test_positions_inside_fstring_fields():
    src = 'def f(x: int) -> str:\n    return f"a{x}b{ nope }"\n'
    assert errors_of(src) == [("SD301", 2, 21)]


# ------------------------------------------------------------------ syntax error positions
SYNTAX = [
    # (source, code, line, col) — lines agree with CPython's SyntaxError.lineno
    ("def f(x: int) -> int\n    return x\n", "SD101", 1, 21),
    ("while True\n    pass\n", "SD101", 1, 11),
    ("X = [1, 2)\n", "SD101", 1, 10),
    ("X = )\n", "SD101", 1, 5),
    ("X = 1 if\n", "SD101", 1, 9),
    ("def f(x: int, y: int) -> int:\n    return x y\n", "SD101", 2, 14),
    ("def f():\nreturn 1\n", "SD101", 2, 1),
    ("def f():\n    pass\n\n  X = 1\n", "SD103", 4, 1),
    ("X = $\n", "SD101", 1, 5),
    ("X = (1,\n     2,\n     3\n", "SD101", 1, 5),  # as CPython: "'(' was never closed" at the bracket
]


@pytest.mark.parametrize("src,code,line,col", SYNTAX)
def test_syntax_error_positions(src, code, line, col):
    with pytest.raises(SyntaxError) as cp:
        ast.parse(src)
    err = compile_error(src)
    assert [(d.code, d.span.line, d.span.col) for d in err.diagnostics] == [(code, line, col)]
    if code != "SD102":
        assert cp.value.lineno == line


BROKEN = [
    "def f(:\n    pass\n", "X = [1 2]\n", "X = f(a=)\n", "X = {'a': }\n", "class\n", "import\n",
    "X = 1;;\n", "X = (]\n", "def f()\n", "X = not\n", "X = 'a' f'b{'\n", "X = f'{}'\n",
    "X = f'{x!z}'\n", "for x in:\n    pass\n", "X = 1 +\n", "if True:\npass\n", "X = (1, 2\n",
    "def f(x: int) -> int:\n    return (x +\n", "X = [\n", "X = 1 2\n", "assert\n", "X = 3 ** \n",
]


@pytest.mark.parametrize("src", BROKEN)
def test_syntax_errors_speak_plain_words(src):
    err = compile_error(src)
    assert err.diagnostics
    for d in err.diagnostics:
        assert d.code.startswith("SD1")
        words = set(re.findall(r"[A-Za-z_$][A-Za-z0-9_$]*", d.message + " " + (d.hint or "")))
        assert not words & TERMINALS, (d.message, d.hint)
        assert "__ANON" not in d.message + (d.hint or "")
        rendered = d.render(src)
        assert "^" in rendered


# ------------------------------------------------------------------ numeric literals agree with CPython
LITERALS = ["0x", "0b", "0o", "1_", "1__0", "0x_1", "00", "0_0", "1_000.5", "1.e5", "1e400", "0b2",
            "09", "0777", "1e", "0o17", "1_000", "0xFF", ".5", "5.", "1E-3"]


@pytest.mark.parametrize("lit", LITERALS)
def test_number_literals_agree_with_cpython(lit):
    src = f"def f() -> float:\n    return {lit}\n"
    try:
        ns: dict = {}
        exec(compile(src, "t.py", "exec"), ns)
        expected = ("ok", repr(ns["f"]()))
    except SyntaxError:
        expected = ("CompileError",)
    try:
        got = ("ok", repr(compile_library(src, "t.py").call_raw("f")))
    except CompileError as exc:
        assert all(d.code.startswith("SD") for d in exc.diagnostics)
        got = ("CompileError",)
    assert got == expected


def test_string_literal_errors_are_located():
    err = compile_error("X = '\\x'\n")
    assert [(d.code, d.span.line, d.span.col) for d in err.diagnostics] == [("SD101", 1, 5)]


# ------------------------------------------------------------------ encodings and line ends
LIB = (
    "from typing import List\n\n"
    "def f(x: int) -> int:\n"
    "\ty = x + 1\n"
    "\tif y > 2:\n"
    "\t\treturn y * 2\n"
    "\treturn y\n"
)


def test_bom_crlf_and_tabs_are_accepted():
    variants = [LIB, "\ufeff" + LIB, LIB.replace("\n", "\r\n"), "\ufeff" + LIB.replace("\n", "\r\n")]
    for v in variants:
        lib = compile_library(v, "t.py")
        assert [lib.call_raw("f", i) for i in range(4)] == [1, 2, 6, 8]
        lib = compile_library(v.encode("utf-8"), "t.py")
        assert lib.call_raw("f", 3) == 8


def test_bom_and_crlf_do_not_shift_positions():
    src = "X = 1\ndef f() -> int:\n    return nope\n"
    expected = [("SD301", 3, 12)]
    assert errors_of(src) == expected
    assert errors_of("\ufeff" + src) == expected
    assert errors_of(src.replace("\n", "\r\n")) == expected
    assert errors_of(("\ufeff" + src.replace("\n", "\r\n")).encode("utf-8")) == expected


def test_tab_counts_as_one_column():
    src = "def f() -> int:\n\treturn nope\n"
    assert errors_of(src) == [("SD301", 2, 9)]
    d = check_source(src, "t.py", probes=0).diagnostics[0]
    rendered = d.render(src).split("\n")
    bar = rendered[1].index("| ") + 2
    assert rendered[2][bar + 8] == "^"


def test_no_trailing_newline_is_fine():
    lib = compile_library("def f() -> int:\n    return 3", "t.py")
    assert lib.call_raw("f") == 3


def test_inconsistent_tabs_and_spaces_are_rejected_like_cpython():
    src = "def f() -> int:\n\tx = 1\n        return x\n"
    with pytest.raises(TabError):
        ast.parse(src)
    err = compile_error(src)
    assert [(d.code, d.span.line) for d in err.diagnostics] == [("SD103", 3)]


# ------------------------------------------------------------------ forbidden characters
@pytest.mark.parametrize("src,line,col", [
    ("X = 1\x00\n", 1, 6),
    ("X = 1\nY = 'a\x00b'\n", 2, 7),
    ("X = 1\rY = 2\n", 1, 6),
    ("X = 1\r\nY = 2\rZ = 3\n", 2, 6),
    ("X = 1\r", 1, 6),
    ("X = 'abc\u202e'\n", 1, 9),
    ("X = 1\n# \u2066 comment\n", 2, 3),
    ("def f() -> str:\n    return 'a\u200fb'\n", 2, 14),
    ("X = 1\u200b\n", 1, 6),
    ("X = 1\x1b\n", 1, 6),
])
def test_forbidden_characters_are_sd002_with_position(src, line, col):
    for data in (src, src.encode("utf-8")):
        err = compile_error(data)
        assert [(d.code, d.span.line, d.span.col) for d in err.diagnostics] == [("SD002", line, col)]
        report = check_source(data, "t.py", probes=0)
        assert [(d.code, d.span.line, d.span.col) for d in report.diagnostics] == [("SD002", line, col)]


def test_bidi_message_names_the_character():
    err = compile_error("X = '\u202e'\n")
    assert "U+202E" in err.diagnostics[0].message


def test_invalid_utf8_is_sd001_with_position():
    err = compile_error(b"X = 1\nY = '\xff'\n")
    assert [(d.code, d.span.line, d.span.col) for d in err.diagnostics] == [("SD001", 2, 6)]


def test_read_source_normalises():
    assert read_source(b"\xef\xbb\xbfX = 1\r\n", "t.py") == "X = 1\n"
    assert read_source("X = 1", "t.py") == "X = 1\n"


# ------------------------------------------------------------------ hostile sizes
def _fails_fast(src: str, codes=("SD004", "SD005", "SD006")):
    t0 = time.process_time()     # CPU seconds: the bound is on work done, not on the machine's load
    try:
        compile_library(src, "deep.py")
    except CompileError as exc:
        elapsed = time.process_time() - t0
        assert elapsed < 5.0, elapsed
        assert exc.diagnostics and exc.diagnostics[0].code in codes, exc.diagnostics
        return exc
    except RecursionError:  # pragma: no cover - the failure this test is about
        pytest.fail("RecursionError escaped")
    pytest.fail(f"compiled without error in {time.process_time() - t0:.2f} CPU s")


def test_10000_nested_parentheses_one_line():
    n = 10_000
    _fails_fast("X = " + "(" * n + "1" + ")" * n + "\n")


def test_10000_nested_parentheses_over_many_lines():
    # inside brackets newlines are free, so the line-length limit does not help here
    n = 10_000
    exc = _fails_fast("X = " + "(\n" * n + "1" + "\n)" * n + "\n", codes=("SD005",))
    assert exc.diagnostics[0].code == "SD005"


def test_10000_nested_brackets_in_a_function():
    n = 10_000
    _fails_fast("def f() -> list:\n    return " + "[\n" * n + "1" + "\n]" * n + "\n", codes=("SD005",))


def test_30000_term_expression_one_line():
    _fails_fast("X = " + " + ".join(["1"] * 30_000) + "\n")


def test_30000_term_expression_over_many_lines():
    exc = _fails_fast("def f(a: int) -> int:\n    return (" + " +\n".join(["a"] * 30_000) + ")\n",
                      codes=("SD006",))
    assert exc.diagnostics[0].span.line == 2


def test_30000_term_power_chain():
    # '**' is right-associative: a flat chain becomes 30,000 levels of nesting
    _fails_fast("X = (" + " **\n".join(["1"] * 30_000) + ")\n", codes=("SD005", "SD006"))


def test_deep_unary_chain():
    _fails_fast("X = " + "not " * 2_400 + "1\n", codes=("SD004", "SD005"))


def test_150_indent_levels():
    src = "def f(x: int) -> int:\n"
    for i in range(150):
        src += "    " * (i + 1) + "if x:\n"
    src += "    " * 151 + "x = 1\n    return x\n"
    exc = _fails_fast(src, codes=("SD005",))
    assert exc.diagnostics[0].code == "SD005"


def test_150_indent_levels_of_one_space():
    src = "def f(x: int) -> int:\n"
    for i in range(150):
        src += " " * (i + 1) + "while x:\n"
    src += " " * 151 + "x = 0\n return x\n"
    _fails_fast(src, codes=("SD005",))


def test_hostile_inputs_through_check_do_not_raise():
    for src in ["X = " + "[\n" * 5_000 + "1" + "\n]" * 5_000 + "\n",
                "X = (" + " +\n".join(["1"] * 30_000) + ")\n"]:
        t0 = time.process_time()
        report = check_source(src, "deep.py", probes=0)
        assert time.process_time() - t0 < 5.0
        assert report.errors >= 1


def test_source_too_large_and_line_too_long():
    err = compile_error("X = 1\n" + "# " + "a" * 20_000 + "\n")
    assert [(d.code, d.span.line) for d in err.diagnostics] == [("SD004", 2)]
    err = compile_error("X = 1\n" * 200_000)
    assert err.diagnostics[0].code == "SD003"
    limits = shapedsl.Limits(max_source_bytes=100)
    with pytest.raises(CompileError) as info:
        compile_library("X = 1\n" * 50, "t.py", limits=limits)
    assert info.value.diagnostics[0].code == "SD003"
