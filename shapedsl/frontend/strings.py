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
    return _FStringSplitter(token, line, col).split()


class _FStringSplitter:
    """One f-string token split into literal text and fields, left to right."""

    def __init__(self, token: str, line: int, col: int):
        self.prefix, self.quote, self.body = split_prefix(token)
        self.line, self.col = _advance(line, col, token[: len(self.prefix) + len(self.quote)])
        self.raw = "r" in self.prefix

    def at(self, i: int):
        """The (line, column) of body offset ``i``."""
        return _advance(self.line, self.col, self.body[:i])

    def split(self) -> list:
        body, n = self.body, len(self.body)
        i, literal, out = 0, [], []
        while i < n:
            ch = body[i]
            if ch == "\\" and not self.raw and i + 1 < n:
                i = self._escape(i, literal)
            elif ch in "{}" and body[i + 1: i + 2] == ch:
                literal.append(ch * 2)
                i += 2
            elif ch == "}":
                raise LiteralError("single '}' is not allowed in an f-string", *self.at(i))
            elif ch != "{":
                literal.append(ch)
                i += 1
            else:
                if literal:
                    out.append(self._text(literal))
                    literal = []
                field, i = self._field(i + 1)
                out.append(field)
        if literal:
            out.append(self._text(literal))
        return out

    def _text(self, literal: list) -> str:
        return decode_segment(self.prefix, self.quote, "".join(literal).replace("{{", "{").replace("}}", "}"))

    def _escape(self, i: int, literal: list) -> int:
        """Copy the escape at ``i`` whole (\\N{NAME}'s braces are not a field); the offset after it."""
        body = self.body
        if body[i + 1] == "N" and body[i + 2: i + 3] == "{":
            end = body.find("}", i + 3)
            if end < 0:
                raise LiteralError("malformed \\N character escape", *self.at(i))
            literal.append(body[i: end + 1])
            return end + 1
        literal.append(body[i: i + 2])
        return i + 2

    def _expression_end(self, start: int) -> int:
        """Where the field's expression starting at ``start`` ends (at ``!``, ``:`` or ``}``)."""
        body, n = self.body, len(self.body)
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
        return j

    def _field(self, start: int):
        """The field whose expression starts at ``start``, and the offset after its ``}``."""
        body, n = self.body, len(self.body)
        where = self.at(start)
        j = self._expression_end(start)
        if j >= n:
            raise LiteralError("f-string: expecting '}'", *where)
        expr = body[start:j]
        conversion, spec = "", ""
        if body[j] == "!":
            conversion = body[j + 1: j + 2]
            j += 2
            if conversion not in ("r", "s", "a"):
                raise LiteralError("f-string: invalid conversion character", *where)
        if j < n and body[j] == ":":
            spec, j = self._spec(j + 1)
        if j >= n or body[j] != "}":
            raise LiteralError("f-string: expecting '}'", *where)
        if not expr.strip():
            raise LiteralError("f-string: empty expression not allowed", *where)
        if expr.rstrip().endswith("="):
            raise LiteralError("unsupported: self-documenting '=' in an f-string", *where)
        return Field(expr, *where, conversion, spec), j + 1

    def _spec(self, k: int):
        """The format spec starting at ``k`` (constant: a nested field is refused), and its end."""
        body, n, start = self.body, len(self.body), k
        while k < n and body[k] != "}":
            if body[k] == "{":
                raise LiteralError("unsupported: computed format spec (nested '{...}') in an f-string", *self.at(k))
            k += 1
        return body[start:k], k
