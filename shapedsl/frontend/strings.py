"""String and f-string literals: decoding, and splitting f-strings into literal text and
``{expression!conversion:spec}`` fields with the exact source position of each expression."""
from __future__ import annotations

import ast
import re
from dataclasses import dataclass

_PREFIX = re.compile(r"^([a-zA-Z]*)")


@dataclass(frozen=True)
class Field:
    text: str          # the expression's source
    line: int          # absolute position of the expression's first character
    col: int
    conversion: str
    spec: str


class LiteralError(ValueError):
    def __init__(self, message: str, line: int, col: int):
        super().__init__(message)
        self.line, self.col = line, col


def split_prefix(token: str) -> tuple[str, str, str]:
    """'rf"abc"' -> ('rf', '"', 'abc')."""
    prefix = _PREFIX.match(token).group(1).lower()
    rest = token[len(prefix):]
    quote = rest[:3] if rest[:3] in ('"""', "'''") else rest[0]
    return prefix, quote, rest[len(quote):-len(quote)]


def decode_plain(token: str) -> str:
    """Decode a non-f string literal exactly as CPython does (no code is evaluated)."""
    return ast.literal_eval(token)


def decode_segment(prefix: str, quote: str, segment: str) -> str:
    plain = prefix.replace("f", "")
    # the sentinel keeps a raw segment that ends in a backslash (rf"\{x}") a valid literal
    return ast.literal_eval(f"{plain}{quote}{segment}a{quote}")[:-1]


def _advance(line: int, col: int, text: str) -> tuple[int, int]:
    nl = text.count("\n")
    if nl:
        return line + nl, len(text) - text.rfind("\n")
    return line, col + len(text)


def split_fstring(token: str, line: int, col: int):
    """Yield str (decoded literal text) and :class:`Field` items of an f-string token."""
    prefix, quote, body = split_prefix(token)
    pos_line, pos_col = _advance(line, col, token[: len(prefix) + len(quote)])
    i, n, literal = 0, len(body), []
    out: list = []
    raw = "r" in prefix
    while i < n:
        ch = body[i]
        if ch == "\\" and not raw and i + 1 < n:
            # an escape: copy it whole; \N{NAME} braces are not a field
            if body[i + 1] == "N" and body[i + 2: i + 3] == "{":
                end = body.find("}", i + 3)
                if end < 0:
                    l, c = _advance(pos_line, pos_col, body[:i])
                    raise LiteralError("malformed \\N character escape", l, c)
                literal.append(body[i: end + 1])
                i = end + 1
            else:
                literal.append(body[i: i + 2])
                i += 2
            continue
        if ch == "{" and body[i + 1: i + 2] == "{":
            literal.append("{{")
            i += 2
            continue
        if ch == "}" and body[i + 1: i + 2] == "}":
            literal.append("}}")
            i += 2
            continue
        if ch == "}":
            l, c = _advance(pos_line, pos_col, body[:i])
            raise LiteralError("single '}' is not allowed in an f-string", l, c)
        if ch != "{":
            literal.append(ch)
            i += 1
            continue
        if literal:
            out.append(decode_segment(prefix, quote, "".join(literal).replace("{{", "{").replace("}}", "}")))
            literal = []
        start = i + 1
        depth, j, in_str = 0, start, None
        while j < n:
            c = body[j]
            if in_str:
                if c == in_str:
                    in_str = None
            elif c in "'\"":
                in_str = c
            elif c in "([{":
                depth += 1
            elif c in ")]}":
                if depth == 0:
                    break
                depth -= 1
            elif depth == 0 and (c == ":" or (c == "!" and body[j + 1: j + 2] != "=")):
                break
            j += 1
        expr_line, expr_col = _advance(pos_line, pos_col, body[:start])
        if j >= n:
            raise LiteralError("f-string: expecting '}'", expr_line, expr_col)
        expr = body[start:j]
        conversion, spec = "", ""
        if body[j] == "!":
            conversion = body[j + 1: j + 2]
            j += 2
            if conversion not in ("r", "s", "a"):
                raise LiteralError("f-string: invalid conversion character", expr_line, expr_col)
        if j < n and body[j] == ":":
            k = j + 1
            while k < n and body[k] != "}":
                if body[k] == "{":
                    l, c = _advance(pos_line, pos_col, body[:k])
                    raise LiteralError("unsupported: computed format spec (nested '{...}') in an f-string", l, c)
                k += 1
            spec = body[j + 1: k]
            j = k
        if j >= n or body[j] != "}":
            raise LiteralError("f-string: expecting '}'", expr_line, expr_col)
        if not expr.strip():
            raise LiteralError("f-string: empty expression not allowed", expr_line, expr_col)
        if expr.rstrip().endswith("="):
            raise LiteralError("unsupported: self-documenting '=' in an f-string", expr_line, expr_col)
        out.append(Field(expr, expr_line, expr_col, conversion, spec))
        i = j + 1
    if literal:
        out.append(decode_segment(prefix, quote, "".join(literal).replace("{{", "{").replace("}}", "}")))
    return out
