"""Stage 1: bytes → checked text → lark parse tree.

The grammar lives in ``grammar/shapedsl.lark``.  Before lark sees the text, :func:`read_source`
decodes it and enforces the loader limits that keep hostile input cheap (size, line length,
forbidden control characters); after parsing, :func:`check_tree_shape` bounds nesting depth and
flat operator chains with an explicit stack, so no later recursive pass can overflow.  Every
problem becomes a :class:`~shapedsl.diagnostics.Diagnostic` whose message names tokens in plain
words ("')'", "end of line"), never lark's internal terminal names.
"""
from __future__ import annotations

import functools
import keyword
import os
import threading
import unicodedata
from typing import Iterator

from lark import Lark, Token, Tree
from lark.exceptions import LarkError, UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.indenter import DedentError, PythonIndenter

from shapedsl.diagnostics import CompileError, Diagnostic, Span, error
from shapedsl.frontend.grammar import grammar_source
from shapedsl.limits import DEFAULT_LIMITS, Limits

# Characters that make source text lie about itself (Trojan Source) or break tokenising.
_BIDI = set("\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069\u200e\u200f\u061c")
_ZERO_WIDTH = set("\u200b\u200c\u200d\u2060\ufeff")


class _Scan:
    """One pass over the text outside strings and comments: brackets and indentation."""

    def __init__(self, text: str):
        self.unclosed: list[tuple[str, int, int]] = []      # brackets open at the end
        self.too_deep: tuple[int, int] | None = None        # first bracket past the limit
        self.max_depth = 0
        self.tab_error: int | None = None                   # line of inconsistent tabs/spaces
        self.indent_levels = 0
        self.deep_indent_line: int | None = None
        self.first_indented: int | None = None             # the first statement is indented
        self._run(text)

    def _run(self, text: str, limit: int = 10 ** 9) -> None:
        stack: list[tuple[str, int, int]] = []
        indents = [(0, 0)]
        line, col, i, n = 1, 1, 0, len(text)
        at_line_start, continued = True, False
        line_no_statement_yet = True
        while i < n:
            ch = text[i]
            if at_line_start:
                at_line_start = False
                j = i
                while j < n and text[j] in " \t\f":
                    j += 1
                blank = j >= n or text[j] in "#\n"
                if not stack and not continued and not blank:
                    self._indentation(text[i:j], line, indents, line_no_statement_yet)
                    line_no_statement_yet = False
                continued = False
                col += j - i
                i = j
                continue
            if ch == "#":
                while i < n and text[i] != "\n":
                    i += 1
                continue
            if ch == "\\" and i + 1 < n and text[i + 1] == "\n":
                continued = True
                i += 2
                line, col, at_line_start = line + 1, 1, True
                continue
            if ch in "'\"":
                i, line, col = self._skip_string(text, i, line, col)
                continue
            if ch in "([{":
                stack.append((ch, line, col))
                if len(stack) > self.max_depth:
                    self.max_depth = len(stack)
                    if self.too_deep is None and len(stack) > 100:
                        self.too_deep = (line, col)
            elif ch in ")]}" and stack:
                stack.pop()
            if ch == "\n":
                line, col, i, at_line_start = line + 1, 1, i + 1, True
                continue
            i += 1
            col += 1
        self.unclosed = stack

    def _indentation(self, ws: str, line: int, indents: list, first_statement: bool) -> None:
        """A logical line's leading white space ``ws``: push or pop the indentation stack
        (columns with tabs as 8 and as 1, as CPython compares them), noting inconsistent tabs,
        an indented first statement and indentation past 100 levels."""
        ws = ws.rsplit("\f", 1)[-1]     # a form feed resets the column (CPython)
        c8, c1 = len(ws.expandtabs(8)), len(ws)
        top8, top1 = indents[-1]
        if c8 > 0 and first_statement and self.first_indented is None:
            self.first_indented = line      # CPython: unexpected indent
        if c8 > top8:
            if c1 <= top1 and self.tab_error is None:
                self.tab_error = line
            indents.append((c8, c1))
            if len(indents) - 1 > self.indent_levels:
                self.indent_levels = len(indents) - 1
                if self.indent_levels > 100 and self.deep_indent_line is None:
                    self.deep_indent_line = line
            return
        while len(indents) > 1 and c8 < indents[-1][0]:
            indents.pop()
        if c8 == indents[-1][0] and c1 != indents[-1][1] and self.tab_error is None:
            self.tab_error = line

    @staticmethod
    def _skip_string(text: str, i: int, line: int, col: int):
        q = text[i:i + 3] if text[i:i + 3] in ('"""', "'''") else text[i]
        # a prefix like r/f/b was consumed as part of a name before; look back for 'r'
        raw = i > 0 and text[i - 1] in "rR" or i > 1 and text[i - 2] in "rR" and text[i - 1] in "bBfFuU"
        i += len(q)
        col += len(q)
        n = len(text)
        while i < n:
            if text.startswith(q, i):
                return i + len(q), line, col + len(q)
            ch = text[i]
            if ch == "\\" and not raw and i + 1 < n:
                if text[i + 1] == "\n":
                    line, col = line + 1, 1
                else:
                    col += 2
                i += 2
                continue
            if ch == "\n":
                if len(q) == 1:
                    return i, line, col          # unterminated: let the parser report it
                line, col = line + 1, 1
            else:
                col += 1
            i += 1
        return i, line, col


def read_source(data: bytes | str, filename: str, limits: Limits = DEFAULT_LIMITS) -> str:
    """Decode and sanity-check source.  Accepts a BOM, CRLF line ends and tabs."""
    def fail(code: str, line: int, col: int, msg: str, hint: str | None = None):
        raise CompileError.from_diagnostics([error(code, Span(filename, line, col, line, col + 1), msg, hint)])

    if isinstance(data, str):
        text = data
        if len(text.encode("utf-8", "surrogatepass")) > limits.max_source_bytes:
            fail("SD003", 1, 1, f"source is larger than {limits.max_source_bytes} bytes")
    else:
        if len(data) > limits.max_source_bytes:
            fail("SD003", 1, 1, f"source is larger than {limits.max_source_bytes} bytes")
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as exc:
            line = data.count(b"\n", 0, exc.start) + 1
            col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
            fail("SD001", line, col, f"invalid UTF-8 byte 0x{data[exc.start]:02x}", "save the file as UTF-8")
    if text.startswith("\ufeff"):
        text = text[1:]
    text = text.replace("\r\n", "\n")
    for lineno, line in enumerate(text.split("\n"), 1):
        if len(line) > limits.max_line_length:
            fail("SD004", lineno, limits.max_line_length + 1,
                 f"line is longer than {limits.max_line_length} characters")
        for col, ch in enumerate(line, 1):
            if ch == "\r":
                fail("SD002", lineno, col, "lone carriage return (CR) in source", "use LF or CRLF line ends")
            if ch == "\x00":
                fail("SD002", lineno, col, "NUL character in source")
            if ch in _BIDI:
                fail("SD002", lineno, col, f"bidirectional control character U+{ord(ch):04X} in source",
                     "it can make code display differently from how it runs")
            if ch in _ZERO_WIDTH:
                fail("SD002", lineno, col, f"invisible character U+{ord(ch):04X} in source")
            if unicodedata.category(ch) == "Cc" and ch not in "\t\f":
                fail("SD002", lineno, col, f"control character U+{ord(ch):04X} in source")
    if not text.endswith("\n"):
        text += "\n"
    scan = _Scan(text)
    if scan.too_deep is not None and scan.max_depth > limits.max_nesting:
        line, col = scan.too_deep
        fail("SD005", line, col, f"brackets nested more than {limits.max_nesting} deep")
    if scan.deep_indent_line is not None:
        fail("SD005", scan.deep_indent_line, 1, "too many levels of indentation (more than 100)")
    if scan.tab_error is not None:
        fail("SD103", scan.tab_error, 1, "inconsistent use of tabs and spaces in indentation")
    if scan.first_indented is not None:
        fail("SD103", scan.first_indented, 1, "unexpected indentation", "the first statement starts at column 1")
    return text


class _Indenter(PythonIndenter):
    """Indentation measured as CPython's tokenizer does: a tab advances to the next multiple of
    8, and a form feed resets the column to 0 (lark's own indenter counts a tab as 8 and
    ignores form feeds, which puts some lines in a different block than CPython)."""

    def handle_NL(self, token: Token) -> Iterator[Token]:
        if self.paren_level > 0:
            return
        yield token
        indent_str = token.rsplit("\n", 1)[1]
        indent = len(indent_str.rsplit("\f", 1)[-1].expandtabs(self.tab_len))
        if indent > self.indent_level[-1]:
            self.indent_level.append(indent)
            yield Token.new_borrow_pos(self.INDENT_type, indent_str, token)
        else:
            while indent < self.indent_level[-1]:
                self.indent_level.pop()
                yield Token.new_borrow_pos(self.DEDENT_type, indent_str, token)
            if indent != self.indent_level[-1]:
                raise DedentError(f"Unexpected dedent to column {indent}. Expected dedent to {self.indent_level[-1]}")


@functools.lru_cache(maxsize=1)
def _parser() -> Lark:
    # the parse table is cached in a temporary file, except where no file may be written
    # (the sandbox worker runs with RLIMIT_FSIZE = 0)
    cache = os.environ.get("SHAPEDSL_NO_FILE_CACHE") != "1"
    return Lark(grammar_source(), parser="lalr", postlex=_Indenter(),
                start=["file_input", "eval_input"], propagate_positions=True,
                maybe_placeholders=True, cache=cache)


_PLAIN = {
    "NAME": "a name", "_NEWLINE": "end of line", "_INDENT": "an indented block",
    "_DEDENT": "the end of the block", "$END": "end of input", "STRING": "a string",
    "LONG_STRING": "a string", "DEC_NUMBER": "a number", "FLOAT_NUMBER": "a number",
    "HEX_NUMBER": "a number", "OCT_NUMBER": "a number", "BIN_NUMBER": "a number",
    "IMAG_NUMBER": "a number", "AWAIT": "'await'",
}


@functools.lru_cache(maxsize=1)
def _terminal_words() -> dict[str, str]:
    words = dict(_PLAIN)
    for term in _parser().terminals:
        if term.name not in words and term.pattern.type == "str":
            words[term.name] = repr(term.pattern.value)
    return words


def plain_token(name: str) -> str:
    return _terminal_words().get(name, name.lower())


def _describe(tok: Token) -> str:
    if tok.type == "_NEWLINE":
        return "end of line"
    if tok.type in ("_INDENT", "_DEDENT", "$END"):
        return plain_token(tok.type)
    text = str(tok)
    return repr(text if len(text) <= 30 else text[:27] + "...")


def _syntax_error(exc: UnexpectedInput, filename: str, text: str) -> Diagnostic:
    line = getattr(exc, "line", 1) or 1
    col = getattr(exc, "column", 1) or 1
    if isinstance(exc, UnexpectedCharacters):
        ch = text[exc.pos_in_stream] if 0 <= exc.pos_in_stream < len(text) else "?"
        return error("SD101", Span(filename, line, col, line, col + 1),
                     f"invalid character {ch!r} (U+{ord(ch):04X})")
    if isinstance(exc, UnexpectedEOF):
        last = text.rstrip("\n").split("\n")
        return error("SD102", Span(filename, len(last), len(last[-1]) + 1), "unexpected end of input")
    assert isinstance(exc, UnexpectedToken)
    tok = exc.token
    if tok.type == "$END":
        last = text.rstrip("\n").split("\n")
        return error("SD102", Span(filename, len(last), len(last[-1]) + 1),
                     "unexpected end of input", _expected_hint(exc.expected))
    if tok.type in ("_INDENT", "_DEDENT"):
        # the indenter's tokens carry the position of the newline before the indented line
        line = (tok.end_line or tok.line or line) if tok.type == "_INDENT" else (tok.line or line)
        return error("SD103", Span(filename, line, 1, line, 2),
                     "unexpected indentation" if tok.type == "_INDENT" else "unexpected end of block")
    line, col = tok.line or line, tok.column or col
    src_line = text.split("\n")[line - 1] if 0 < line <= text.count("\n") + 1 else ""
    stripped = src_line.lstrip()
    if stripped.startswith("match ") and stripped.rstrip().endswith(":"):
        mcol = len(src_line) - len(stripped) + 1
        return error("SD200", Span(filename, line, mcol, line, mcol + 5), "unsupported: match statement",
                     "use if/elif/else")
    if tok.type in ("NAME", "DEC_NUMBER", "FLOAT_NUMBER") and col > 1 and (src_line[col - 2].isdigit() or src_line[col - 2] == "_"):
        start = col - 1
        while start > 0 and (src_line[start - 1].isalnum() or src_line[start - 1] in "_."):
            start -= 1
        if src_line[start].isdigit() or src_line[start] == ".":
            word = src_line[start: col - 1 + len(str(tok))]
            return error("SD101", Span(filename, line, start + 1, line, col + len(str(tok))),
                         f"invalid number literal {word!r}")
    end = col + max(1, len(str(tok))) if tok.type != "_NEWLINE" else col + 1
    return error("SD101", Span(filename, line, col, line, end),
                 f"unexpected {_describe(tok)}", _expected_hint(exc.expected))


def _expected_hint(expected) -> str | None:
    words = sorted({plain_token(e) for e in expected if not e.startswith("__")})
    if not words:
        return None
    if len(words) > 8:
        words = words[:8] + ["..."]
    return "expected " + ", ".join(words)


_PARSE_LOCK = threading.Lock()


def parse_text(text: str, filename: str, start: str = "file_input") -> Tree:
    """Parse checked text; raise CompileError with a located SD1xx diagnostic on failure."""
    try:
        with _PARSE_LOCK:      # the parser's indenter keeps state per parse: one parse at a time
            return _parser().parse(text, start=start)
    except UnexpectedInput as exc:
        diag = _syntax_error(exc, filename, text)
        unclosed = _Scan(text).unclosed
        if unclosed and start == "file_input":
            ch, line, col = unclosed[0]
            if (line, col) < (diag.span.line, diag.span.col):
                diag = error("SD101", Span(filename, line, col, line, col + 1), f"'{ch}' was never closed")
    except DedentError as exc:
        diag = error("SD103", _dedent_span(str(exc), filename, text), "unindent does not match any outer indentation level")
    except (LarkError, RecursionError) as exc:  # pragma: no cover - defensive
        diag = error("SD101", Span.unknown(filename), f"cannot parse: {type(exc).__name__}")
    raise CompileError.from_diagnostics([diag])


def _dedent_span(msg: str, filename: str, text: str) -> Span:
    # lark's DedentError carries no position; find the first line whose indent matches no level.
    levels = [0]
    for lineno, line in enumerate(text.split("\n"), 1):
        stripped = line.lstrip(" \t")
        if not stripped or stripped.startswith("#"):
            continue
        width = len(line[: len(line) - len(stripped)].expandtabs(8))
        if width > levels[-1]:
            levels.append(width)
        else:
            while levels and width < levels[-1]:
                levels.pop()
            if not levels or width != levels[-1]:
                return Span(filename, lineno, 1, lineno, width + 1)
    return Span.unknown(filename)


_STATEMENT_RULES = frozenset({"file_input", "suite", "funcdef", "if_stmt", "elif_clause", "while_stmt",
                              "for_stmt", "try_stmt", "except_clause", "with_stmt", "classdef",
                              "decorated", "async_stmt", "simple_stmt", "parameters", "paramvalue",
                              # wrappers that add a tree level but no nesting of their own
                              "arguments", "subscriptlist", "testlist", "testlist_star_expr", "exprlist",
                              "expr_stmt", "assign", "annassign", "augassign", "return_stmt", "kwarg",
                              "key_value", "strings", "string", "number"})


def check_tree_shape(tree: Tree, filename: str, limits: Limits = DEFAULT_LIMITS) -> None:
    """Bound expression nesting and flat operator chains, iteratively (no recursion).
    Block nesting is bounded by the indentation check in :func:`read_source`."""
    stack: list[tuple[Tree, int]] = [(tree, 0)]
    while stack:
        node, depth = stack.pop()
        if depth > limits.max_nesting:
            raise CompileError.from_diagnostics([error(
                "SD005", _span_of(node, filename),
                f"nesting too deep (more than {limits.max_nesting} levels)",
                "split the expression or block into helper variables or functions")])
        if len(node.children) > limits.max_expr_terms and node.data not in ("file_input", "suite"):
            raise CompileError.from_diagnostics([error(
                "SD006", _span_of(node, filename),
                f"expression too large ({len(node.children)} terms; the limit is {limits.max_expr_terms})")])
        for child in node.children:
            if isinstance(child, Tree):
                stack.append((child, depth + (child.data not in _STATEMENT_RULES)))
            elif isinstance(child, Token):
                if len(child) > limits.max_literal_chars:
                    raise CompileError.from_diagnostics([error(
                        "SD209", Span(filename, child.line, child.column),
                        f"literal longer than {limits.max_literal_chars} characters")])
                if child.type == "NAME" and keyword.iskeyword(str(child)):
                    raise CompileError.from_diagnostics([error(
                        "SD101", Span(filename, child.line, child.column, child.line, child.column + len(child)),
                        f"'{child}' is a keyword and cannot be used as a name")])


def _span_of(node: Tree, filename: str) -> Span:
    meta = node.meta
    if getattr(meta, "empty", True):
        return Span.unknown(filename)
    return Span(filename, meta.line, meta.column, meta.end_line, meta.end_column)


def parse_source(data: bytes | str, filename: str, limits: Limits = DEFAULT_LIMITS) -> tuple[str, Tree]:
    """read_source + parse_text + check_tree_shape: returns (text, tree)."""
    text = read_source(data, filename, limits)
    tree = parse_text(text, filename)
    check_tree_shape(tree, filename, limits)
    return text, tree


def normalize_name(name: str) -> str:
    """Identifiers are NFKC-normalised, as CPython does (PEP 3131)."""
    return unicodedata.normalize("NFKC", name)
