"""Diagnostics as data, and the exceptions that carry them.

Every problem shapedsl finds in user input is a :class:`Diagnostic`: a stable code, a severity,
a source span and a message (plus an optional hint).  Diagnostics print like a compiler::

    lib.py:12:9: SD201 error: 'import os' is not allowed inside a function
       12 |         import os
          |         ^^^^^^^^^

Nothing else leaves the public API: :class:`ShapeDSLError` is the base of every exception
shapedsl raises, :class:`UserCodeError` means the user's code raised (``error_type`` is the
CPython exception class name) and :class:`ResourceLimitError` means a limit stopped the run.
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Iterable, Sequence


class Severity(str, Enum):
    ERROR = "error"
    WARNING = "warning"
    NOTE = "note"


@dataclass(frozen=True)
class Span:
    """A 1-based source range; ``end_line``/``end_col`` are exclusive-column, inclusive-line."""

    file: str
    line: int
    col: int
    end_line: int = 0
    end_col: int = 0

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}"

    @staticmethod
    def unknown(file: str = "<input>") -> "Span":
        return Span(file, 1, 1, 1, 1)


# Stable diagnostic codes.  Tests and users rely on them; never renumber.
CODES: dict[str, str] = {
    # SD0xx input bytes and loader limits
    "SD001": "source is not valid UTF-8",
    "SD002": "forbidden control character in source",
    "SD003": "source too large",
    "SD004": "line too long",
    "SD005": "nesting too deep",
    "SD006": "expression too large",
    "SD007": "file cannot be read",
    # SD1xx syntax
    "SD101": "syntax error",
    "SD102": "unexpected end of input",
    "SD103": "bad indentation",
    # SD2xx subset
    "SD200": "unsupported construct",
    "SD201": "import not allowed",
    "SD202": "dunder name or attribute",
    "SD203": "forbidden built-in",
    "SD204": "attribute not allowed",
    "SD205": "assignment to a read-only value",
    "SD206": "recursion",
    "SD207": "tolerated LLM habit (ignored)",
    "SD208": "module-level statement not run",
    "SD209": "limit on parameters or literals",
    "SD210": "outside the subset: runs in the RestrictedPython tier",
    "SD211": "refused by RestrictedPython",
    "SD212": "copied default op differs from the documented one",
    # SD3xx names and types
    "SD301": "undefined name",
    "SD302": "wrong number of arguments",
    "SD303": "unknown keyword argument",
    "SD304": "type mismatch",
    "SD305": "duplicate definition",
    "SD306": "bad signature",
    # SD4xx doc-string schema
    "SD401": "missing doc-string",
    "SD402": "missing doc-string field",
    "SD403": "parameter not documented",
    "SD404": "enum options not listed",
    "SD405": "bad Valid options",
    "SD406": "documented parameter does not exist",
    "SD407": "no library function in the file",
    # SD5xx dynamic probes
    "SD501": "union bounding box differs from the frame",
    "SD502": "part outside the frame",
    "SD503": "part count outside Valid options",
    "SD504": "parameter never changes the output",
    "SD505": "invalid part size",
    "SD506": "run-time error",
    "SD507": "non-deterministic output",
    "SD508": "disconnected part",
    "SD509": "resource limit",
    "SD510": "bad return value",
    # SD6xx program loading
    "SD601": "library not found",
    "SD602": "imported name not in library",
    "SD603": "no program() function",
    # SD7xx the library interface contract (shapedsl.analysis.contract): rejects that function only
    "SD701": "library function does not return a list",
    "SD702": "library function returns a mixed or nested list",
    "SD703": "library function returns None on some path",
    "SD704": "library function does not take the frame first",
    "SD705": "library parameter not float, int, bool or str",
    "SD706": "make_part argument of the wrong type or unknown keyword",
    "SD707": "library function returns a function or module",
    "SD708": "literal part size not a finite number > 0",
    "SD709": "call of a name bound to a value",
    "SD710": "module-level list or dict mutated (state restored after each call)",
}


@dataclass(frozen=True)
class Diagnostic:
    code: str
    severity: Severity
    span: Span
    message: str
    hint: str | None = None

    def __post_init__(self) -> None:
        if self.code not in CODES:
            raise ValueError(f"unknown diagnostic code {self.code}")

    @property
    def is_error(self) -> bool:
        return self.severity is Severity.ERROR

    def header(self) -> str:
        return f"{self.span}: {self.code} {self.severity.value}: {self.message}"

    def render(self, source: str | None = None) -> str:
        """The header, then the source line with a caret under the span, then the hint."""
        out = [self.header()]
        if source is not None:
            lines = source.splitlines()
            if 1 <= self.span.line <= len(lines):
                text = lines[self.span.line - 1].expandtabs(1)
                if len(text) > 200:
                    text = text[:200] + "..."
                gutter = f"{self.span.line:>5} | "
                out.append(gutter + text)
                width = 1
                if self.span.end_line == self.span.line and self.span.end_col > self.span.col:
                    width = self.span.end_col - self.span.col
                width = max(1, min(width, max(1, len(text) - self.span.col + 1)))
                out.append(" " * (len(gutter) - 2) + "| " + " " * (self.span.col - 1) + "^" * width)
        if self.hint:
            out.append(f"      = hint: {self.hint}")
        return "\n".join(out)

    def __str__(self) -> str:
        """The rendered diagnostic, with its source line when the file can be read."""
        return self.render(read_source(self.span.file))

    def to_json(self) -> dict:
        return {
            "code": self.code,
            "severity": self.severity.value,
            "file": self.span.file,
            "line": self.span.line,
            "col": self.span.col,
            "end_line": self.span.end_line,
            "end_col": self.span.end_col,
            "message": self.message,
            "hint": self.hint,
        }


#: At most this much of a file is read to show a diagnostic's source line.
MAX_SOURCE_BYTES = 2_000_000


def read_source(file: str) -> str | None:
    """The text of ``file`` as diagnostics show it (BOM dropped, CRLF as LF, undecodable bytes
    replaced, at most :data:`MAX_SOURCE_BYTES`), or None when it cannot be read."""
    try:
        with open(file, "rb") as fh:
            raw = fh.read(MAX_SOURCE_BYTES)
    except (OSError, ValueError):
        return None
    return raw.decode("utf-8", "replace").lstrip("\ufeff").replace("\r\n", "\n")


def error(code: str, span: Span, message: str, hint: str | None = None) -> Diagnostic:
    return Diagnostic(code, Severity.ERROR, span, message, hint)


def warning(code: str, span: Span, message: str, hint: str | None = None) -> Diagnostic:
    return Diagnostic(code, Severity.WARNING, span, message, hint)


class ShapeDSLError(Exception):
    """Base of everything shapedsl raises.  ``diagnostics`` says what went wrong and where."""

    def __init__(self, message: str, diagnostics: Sequence[Diagnostic] = ()):
        super().__init__(message)
        self.diagnostics: tuple[Diagnostic, ...] = tuple(diagnostics)

    def render(self, sources: dict[str, str] | None = None) -> str:
        if not self.diagnostics:
            return str(self)
        sources = sources or {}
        return "\n".join(d.render(sources.get(d.span.file)) for d in self.diagnostics)


class CompileError(ShapeDSLError):
    """The source could not be loaded: syntax, subset, names or loader limits."""

    @classmethod
    def from_diagnostics(cls, diags: Iterable[Diagnostic]) -> "CompileError":
        diags = [d for d in diags if d.is_error]
        first = diags[0].header() if diags else "compile error"
        more = f" (and {len(diags) - 1} more)" if len(diags) > 1 else ""
        return cls(first + more, diags)


class UserCodeError(ShapeDSLError):
    """User code raised.  ``error_type`` is the CPython class name, e.g. ``"ZeroDivisionError"``."""

    def __init__(self, error_type: str, message: str, span: Span | None = None,
                 call: str | None = None):
        self.error_type = error_type
        self.user_message = message
        self.span = span
        self.call = call
        where = f"{span}: " if span else ""
        super().__init__(f"{where}{error_type}: {message}",
                         [error("SD506", span, f"{error_type}: {message}")] if span else [])

    @property
    def line(self) -> int | None:
        return self.span.line if self.span else None


class ResourceLimitError(ShapeDSLError):
    """A configured limit (``shapedsl.Limits``) stopped the run; ``resource`` names which."""

    def __init__(self, resource: str, message: str, span: Span | None = None):
        self.resource = resource
        self.span = span
        where = f"{span}: " if span else ""
        super().__init__(f"{where}resource limit '{resource}': {message}",
                         [error("SD509", span, f"resource limit '{resource}': {message}")] if span else [])


class InvalidOutputError(ShapeDSLError):
    """A function returned something that is not a valid list of parts (NaN, size <= 0, ...)."""

    def __init__(self, message: str, span: Span | None = None):
        self.span = span
        where = f"{span}: " if span else ""
        super().__init__(f"{where}{message}",
                         [error("SD505", span, message)] if span else [])
