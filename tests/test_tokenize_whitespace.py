"""Issue 10 §5: shapedsl's layout (which lines open and close blocks) is CPython's, on generated
leading whitespace: spaces, tabs, form feeds (CPython resets the column there), CRLF line ends,
blank and comment lines, bracket and backslash continuations.  CPython's ``compile`` says
whether the text is accepted (its tokenizer raises IndentationError/TabError) and ``tokenize``
gives its INDENT/DEDENT/NEWLINE tokens; shapedsl's ``parse_source`` and its lexer must agree."""
from __future__ import annotations

import io
import tokenize

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import shapedsl
from shapedsl.runtime import pyref
from shapedsl.diagnostics import CompileError
from shapedsl.frontend.parse import _parser, parse_source

WS = st.text(alphabet=" \t\f", max_size=5)
STMTS = st.sampled_from(["if a:", "while a:", "b = 1", "pass", "c = (1 +\n{ws}2)", "d = 1 + \\\n{ws}2",
                         "# note", "", "e = [\n{ws}1,\n{ws}]"])
LINES = st.lists(st.tuples(st.one_of(WS, st.sampled_from(["", "    ", "        ", "\t", "\t\t"])), STMTS, WS,
                           st.sampled_from(["\n", "\r\n"])), min_size=1, max_size=8)


def _source(lines) -> str:
    return "".join(ws + stmt.replace("{ws}", cont) + end for ws, stmt, cont, end in lines)


def cpython_layout(src: str):
    try:
        compile(src, "g.py", "exec")
    except SyntaxError:                       # IndentationError and TabError are SyntaxErrors
        return "error"
    out = []
    for tok in tokenize.generate_tokens(io.StringIO(src.replace("\r\n", "\n")).readline):
        if tok.type == tokenize.INDENT:
            out.append("INDENT")
        elif tok.type == tokenize.DEDENT:
            out.append("DEDENT")
        elif tok.type == tokenize.NEWLINE:
            out.append("NEWLINE")
        elif tok.type in (tokenize.NAME, tokenize.OP, tokenize.NUMBER):
            out.append(tok.string)
    return out


def shapedsl_layout(src: str):
    try:
        text, _ = parse_source(src, "g.py")
    except CompileError:
        return "error"
    names = {"_INDENT": "INDENT", "_DEDENT": "DEDENT", "_NEWLINE": "NEWLINE"}
    out = [names.get(t.type, str(t)) for t in _parser().lex(text)]
    while out and out[0] == "NEWLINE":        # leading blank lines: CPython's NL tokens
        out.pop(0)
    return out


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(LINES)
def test_layout_equals_cpython_tokenizer(lines):
    src = _source(lines)
    assert shapedsl_layout(src) == cpython_layout(src), repr(src)


def test_form_feed_resets_the_column():
    # the `return` is at column 4 after the form feed: the function's block, as in CPython
    src = ("def f(CF: CoordFrame) -> list:\n    x = 1\n    if x > 5:\n        x = 2\n"
           "  \f    return [make_part('a', x, 1, 1, 0, 0, 0)]\n")
    lib = shapedsl.compile_library(src)
    assert lib.call_raw("f", shapedsl.CoordFrame(1, 1, 1, 0, 0, 0))[0].width == 1
    ns = pyref.namespace()
    exec(compile(src, "ff.py", "exec"), ns)
    assert ns["f"](ns["CoordFrame"](1, 1, 1, 0, 0, 0))[0].width == 1
