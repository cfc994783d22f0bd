"""Robust extraction of code from model responses.

Models wrap code in prose, split it over several fences, add usage examples, copy the preamble
(``class Part``, ``make_part``), define more than was asked, or stop mid-function.  Every such
case becomes a diagnostic with a stable code (``LLM1xx``) located in the response text; the
extraction itself never raises.  Only the text is analysed: nothing is executed, and the
compiler stays the judge of what is left.

- ``LLM101`` error: no code in the response;
- ``LLM102`` warning: output truncated (an unclosed fence, or ``finish_reason`` "length"); an
  incomplete last definition is dropped;
- ``LLM103`` note: prose around the code (dropped);
- ``LLM104`` note: several code blocks, joined in order;
- ``LLM105`` warning: the preamble (the definitions :mod:`shapedsl.frontend.preamble` documents)
  redefined: dropped, the built-in ones are used;
- ``LLM106`` warning: a function defined twice: the last definition is kept;
- ``LLM107`` warning: top-level code besides definitions (example calls, ``__main__`` blocks):
  dropped;
- an import the language rejects keeps the language's code (``SD201``, ``SD203``, ``SD204``) as a
  warning and is dropped: :func:`judge_import` asks the front end, so the parser accepts exactly
  the imports the compiler does (``from library``/``interface`` imports are dropped silently: the
  pipeline writes its own);
- ``LLM108`` warning: a definition that was not asked for (another library function): dropped;
- ``LLM109`` error: a requested function is missing.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from typing import Optional

from shapedsl.diagnostics import CODES, CompileError, Diagnostic, Severity, Span
from shapedsl.frontend import preamble
from shapedsl.frontend.lower import lower_module
from shapedsl.frontend.parse import parse_source

# The pipeline's own stable codes, registered beside shapedsl's SDxxx ones.
LLM_CODES = {
    "LLM101": "no code in the response",
    "LLM102": "output truncated",
    "LLM103": "prose around the code",
    "LLM104": "several code blocks",
    "LLM105": "the preamble redefined",
    "LLM106": "a function defined twice",
    "LLM107": "top-level code besides definitions",
    "LLM108": "a definition that was not asked for",
    "LLM109": "a requested function is missing",
    "LLM110": "no usable JSON block",
    "LLM120": "Valid options entries must be part counts of at least 2",
    "LLM121": "Valid options cannot be evaluated on the defaults",
}
CODES.update(LLM_CODES)

# The definitions a response may copy from the prompt's preamble: the language's documented ones.
PREAMBLE_NAMES = frozenset(preamble.documented())
_FENCE = re.compile(r"^[ \t]*```[ \t]*([A-Za-z0-9_+-]*)[ \t]*$")
_DEF = re.compile(r"^(async\s+)?(def|class)\s+([A-Za-z_][A-Za-z0-9_]*)")


@dataclass
class Block:
    lang: str
    text: str
    line: int            # 1-based line of the block's first text line in the response
    closed: bool


@dataclass
class Extracted:
    code: str = ""
    functions: list[str] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    blocks: list[Block] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return bool(self.code.strip()) and not any(d.severity is Severity.ERROR for d in self.diagnostics)


def blocks(text: str) -> tuple[list[Block], bool]:
    """The fenced blocks of ``text`` (and whether there was prose outside them)."""
    lines = text.splitlines()
    out: list[Block] = []
    prose = False
    i = 0
    while i < len(lines):
        m = _FENCE.match(lines[i])
        if m is None:
            prose = prose or bool(lines[i].strip())
            i += 1
            continue
        lang, start, body = m.group(1).lower(), i + 2, []
        i += 1
        while i < len(lines) and not _FENCE.match(lines[i]):
            body.append(lines[i])
            i += 1
        # a fence with a language inside a block opens the next block (the model forgot to close)
        closed = i < len(lines) and not _FENCE.match(lines[i]).group(1)
        out.append(Block(lang, "\n".join(body), start, closed))
        if closed:
            i += 1
    return out, prose


def _looks_like_code(text: str) -> bool:
    return bool(re.search(r"^(def |from |import |class )", text, re.M))


def _segments(lines: list[str]) -> list[tuple[int, int]]:
    """Top-level statements as [start, end) line ranges (a statement starts at column 0)."""
    starts = []
    in_str: Optional[str] = None
    for k, line in enumerate(lines):
        if in_str is None and line and not line[0].isspace() and not line.startswith("#") \
                and not line.startswith((")", "]", "}")):
            starts.append(k)
        for q in re.findall(r'"""|\'\'\'', line):
            in_str = q if in_str is None else (None if q == in_str else in_str)
    ranges = []
    for n, s in enumerate(starts):
        if n and lines[s].startswith("@"):
            continue
        e = starts[n + 1] if n + 1 < len(starts) else len(lines)
        ranges.append((s, e))
    # decorators belong to the next definition
    merged = []
    for s, e in ranges:
        if merged and lines[merged[-1][0]].startswith("@"):
            merged[-1] = (merged[-1][0], e)
        else:
            merged.append((s, e))
    return merged


def _statement(seg: list[str]) -> list[str]:
    """A segment without the blank and comment lines that follow its statement (they lead into the next one)."""
    end = len(seg)
    while end > 1 and (not seg[end - 1].strip() or seg[end - 1].lstrip().startswith("#")):
        end -= 1
    return seg[:end]


def _diag(code: str, sev: Severity, where: str, line: int, message: str, hint: Optional[str] = None) -> Diagnostic:
    return Diagnostic(code, sev, Span(where, max(1, line), 1), message, hint)


def _complete(seg: list[str]) -> bool:
    """A truncated definition: brackets or triple quotes left open, or a body that stops at a colon."""
    text = "\n".join(seg)
    if text.count('"""') % 2 or text.count("'''") % 2:
        return False
    depth = 0
    for ch in re.sub(r"(\"[^\"\n]*\"|'[^'\n]*')", "", text):
        depth += ch in "([{"
        depth -= ch in ")]}"
    last = [ln for ln in seg if ln.strip()]
    return depth == 0 and bool(last) and not last[-1].rstrip().endswith((":", ",", "\\", "+", "-", "*", "/", "="))


def _code_blocks(text: str, where: str, diags: list[Diagnostic]) -> list[Block]:
    """The fenced (or bare) Python blocks that hold definitions; notes on the rest."""
    found, prose = blocks(text)
    code_blocks = [b for b in found if b.lang in ("python", "py", "python3", "")]
    if not found and _looks_like_code(text):
        code_blocks = [Block("python", text, 1, True)]
        prose = False
    loose = [b for b in code_blocks if not _looks_like_code(b.text) and b.text.strip()]
    code_blocks = [b for b in code_blocks if _looks_like_code(b.text)]
    if not code_blocks:
        diags.append(_diag("LLM101", Severity.ERROR, where, 1, "no code in the response",
                           "answer with one ```python block"))
        return []
    for b in loose:                      # usage examples: calls and prints, no definition
        diags.append(_diag("LLM107", Severity.WARNING, where, b.line,
                           f"a code block without definitions dropped: {b.text.strip().splitlines()[0][:60]}"))
    if prose:
        diags.append(_diag("LLM103", Severity.NOTE, where, 1, "prose around the code (dropped)"))
    if len(code_blocks) > 1:
        diags.append(_diag("LLM104", Severity.NOTE, where, code_blocks[1].line,
                           f"{len(code_blocks)} code blocks, joined in order"))
    return code_blocks


@dataclass(frozen=True)
class ImportVerdict:
    """What the language says of one top-level import statement."""
    library: bool                         # ``from library|interface import ...``: the pipeline writes its own
    errors: tuple[Diagnostic, ...]        # the language's errors: the import is not allowed

    @property
    def allowed(self) -> bool:
        return not self.errors


def judge_import(source: str, where: str = "<import>") -> Optional[ImportVerdict]:
    """The front end's verdict on ``source`` if it is one top-level import statement (None if it
    is not one): parsed and lowered as the compiler does, with ``library`` and ``interface``
    resolvable as in a program file (the names they export are checked when the library loads)."""
    try:
        text, tree = parse_source(source.rstrip("\n") + "\n", where)
    except CompileError:
        return None
    if len(tree.children) != 1 or tree.children[0].data not in ("import_name", "import_from"):
        return None
    resolved: list[str] = []

    def resolve(module: str, span: Span) -> None:
        resolved.append(module)          # no names to check here: the lowerer stops at this import
        return None

    try:
        _, diags = lower_module(tree, where, text, resolve_import=resolve)
    except CompileError as exc:
        diags = list(exc.diagnostics)
    return ImportVerdict(bool(resolved), tuple(d for d in diags if d.is_error))


class _Kept:
    """The definitions, constants and imports kept from the segments of a response, in order."""

    def __init__(self, where: str, forbid: frozenset[str], diags: list[Diagnostic]):
        self.where, self.forbid, self.diags = where, forbid, diags
        self.kept: dict[str, list[str]] = {}      # name (a constant's with "=") -> lines, in first-seen order
        self.order: list[str] = []
        self.header: list[str] = []

    def warn(self, code: str, line: int, message: str) -> None:
        self.diags.append(_diag(code, Severity.WARNING, self.where, line, message))

    def segment(self, seg: list[str], line: int) -> None:
        first = seg[0] if seg else ""
        m = _DEF.match(first if not first.startswith("@") else next((x for x in seg if _DEF.match(x)), ""))
        if m:
            self.definition(m.group(2), m.group(3), seg, line)
        elif (verdict := judge_import("\n".join(_statement(seg)), self.where)) is not None:
            self.import_(verdict, _statement(seg), line)
        elif re.match(r"^[A-Z_][A-Z0-9_]*\s*(:[^=]+)?=", first):     # a module constant table
            self.keep("=" + first.split("=", 1)[0].split(":")[0].strip(), seg)
        elif not (first.strip().startswith(('"""', "'''")) and not self.order):      # a module doc-string
            self.warn("LLM107", line, f"top-level code dropped: {first.strip()[:60]}")

    def definition(self, kind: str, name: str, seg: list[str], line: int) -> None:
        if name in PREAMBLE_NAMES:
            self.warn("LLM105", line, f"the response redefines the preamble's {name}: dropped, the built-in one is used")
        elif kind == "class":
            self.warn("LLM107", line, f"class {name} dropped (libraries are functions)")
        elif name in self.forbid:
            self.warn("LLM108", line, f"{name}() was not asked for here: dropped")
        else:
            if name in self.kept:
                self.warn("LLM106", line, f"{name}() is defined twice: the last definition is kept")
            self.keep(name, seg)

    def import_(self, verdict: ImportVerdict, seg: list[str], line: int) -> None:
        for d in verdict.errors:         # the language's own code, located in the response
            self.diags.append(Diagnostic(d.code, Severity.WARNING, Span(self.where, line + d.span.line - 1, d.span.col),
                                         f"{d.message}: dropped", d.hint))
        text = "\n".join(seg)
        if verdict.allowed and not verdict.library and text not in self.header:
            self.header.append(text)

    def keep(self, key: str, seg: list[str]) -> None:
        if key not in self.kept:
            self.order.append(key)
        self.kept[key] = seg

    def code(self) -> str:
        body = "\n\n\n".join("\n".join(self.kept[n]) for n in self.order)
        return ("\n".join(self.header) + "\n\n\n" if self.header else "") + body + ("\n" if body else "")


def extract_code(text: str, where: str, finish_reason: str = "stop", want: Optional[set[str]] = None,
                 forbid: frozenset[str] = frozenset()) -> Extracted:
    """Python code from a response.  ``want``: functions that must be defined; ``forbid``:
    names that must not be (other library functions), dropped with LLM108."""
    res = Extracted()
    res.blocks = blocks(text)[0]
    code_blocks = _code_blocks(text, where, res.diagnostics)
    if not code_blocks:
        return res
    truncated = finish_reason == "length" or not code_blocks[-1].closed
    kept = _Kept(where, forbid, res.diagnostics)
    for b in code_blocks:
        lines = b.text.splitlines()
        segs = _segments(lines)
        for n, (s, e) in enumerate(segs):
            seg = lines[s:e]
            while seg and not seg[-1].strip():
                seg.pop()
            if truncated and b is code_blocks[-1] and n == len(segs) - 1 and not _complete(seg):
                res.diagnostics.append(_diag("LLM102", Severity.WARNING, where, b.line + s,
                                             "output truncated: the last definition is incomplete and was dropped",
                                             "ask for shorter output or raise max_tokens"))
                truncated = False
                continue
            kept.segment(seg, b.line + s)
    if truncated:
        res.diagnostics.append(_diag("LLM102", Severity.WARNING, where, code_blocks[-1].line,
                                     "output truncated (finish_reason length or an unclosed fence)"))
    res.functions = [n for n in kept.order if not n.startswith("=")]
    for name in sorted(want or ()):
        if name not in kept.kept:
            res.diagnostics.append(_diag("LLM109", Severity.ERROR, where, 1, f"the response does not define {name}()"))
    res.code = kept.code()
    return res


def extract_json(text: str, where: str) -> tuple[Optional[object], list[Diagnostic]]:
    """The first ```json block (or bare JSON list/object) of a response; LLM110 when absent or invalid."""
    found, _ = blocks(text)
    for b in found:
        if b.lang == "json":
            try:
                return json.loads(b.text), []
            except ValueError as exc:
                return None, [_diag("LLM110", Severity.WARNING, where, b.line, f"invalid JSON block: {exc}")]
    return None, [_diag("LLM110", Severity.WARNING, where, 1, "no ```json block in the response")]


def render(diags: list[Diagnostic]) -> str:
    return "\n".join(d.header() + (f"\n    hint: {d.hint}" if d.hint else "") for d in diags)
