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
- ``LLM105`` warning: the preamble (``Part``, ``CoordFrame``, ``make_part``, ``group_parts``)
  redefined: dropped, the built-in ones are used;
- ``LLM106`` warning: a function defined twice: the last definition is kept;
- ``LLM107`` warning: top-level code besides definitions (example calls, ``__main__`` blocks,
  other imports): dropped;
- ``LLM108`` warning: a definition that was not asked for (another library function): dropped;
- ``LLM109`` error: a requested function is missing.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from typing import Optional

from shapedsl.diagnostics import CODES, Diagnostic, Severity, Span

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

PREAMBLE_NAMES = frozenset({"Part", "CoordFrame", "make_part", "group_parts"})
_FENCE = re.compile(r"^[ \t]*```[ \t]*([A-Za-z0-9_+-]*)[ \t]*$")
_ALLOWED_IMPORTS = re.compile(r"^(from\s+(typing|interface|library)\s+import\s+.+|import\s+(math|random)\s*)$")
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


def extract_code(text: str, where: str, finish_reason: str = "stop", want: Optional[set[str]] = None,
                 forbid: frozenset[str] = frozenset()) -> Extracted:
    """Python code from a response.  ``want``: functions that must be defined; ``forbid``:
    names that must not be (other library functions), dropped with LLM108."""
    res = Extracted()
    found, prose = blocks(text)
    res.blocks = found
    code_blocks = [b for b in found if b.lang in ("python", "py", "python3", "")]
    if not found and _looks_like_code(text):
        code_blocks = [Block("python", text, 1, True)]
        prose = False
    loose = [b for b in code_blocks if not _looks_like_code(b.text) and b.text.strip()]
    code_blocks = [b for b in code_blocks if _looks_like_code(b.text)]
    if not code_blocks:
        res.diagnostics.append(_diag("LLM101", Severity.ERROR, where, 1, "no code in the response",
                                     "answer with one ```python block"))
        return res
    for b in loose:                      # usage examples: calls and prints, no definition
        res.diagnostics.append(_diag("LLM107", Severity.WARNING, where, b.line,
                                     f"a code block without definitions dropped: {b.text.strip().splitlines()[0][:60]}"))
    if prose:
        res.diagnostics.append(_diag("LLM103", Severity.NOTE, where, 1, "prose around the code (dropped)"))
    if len(code_blocks) > 1:
        res.diagnostics.append(_diag("LLM104", Severity.NOTE, where, code_blocks[1].line,
                                     f"{len(code_blocks)} code blocks, joined in order"))
    truncated = finish_reason == "length" or not code_blocks[-1].closed
    kept: dict[str, list[str]] = {}      # name -> lines, in first-seen order
    order: list[str] = []
    header: list[str] = []
    for b in code_blocks:
        lines = b.text.splitlines()
        segs = _segments(lines)
        for n, (s, e) in enumerate(segs):
            seg = lines[s:e]
            while seg and not seg[-1].strip():
                seg.pop()
            line_no = b.line + s
            first = seg[0] if seg else ""
            last_seg = b is code_blocks[-1] and n == len(segs) - 1
            if truncated and last_seg and not _complete(seg):
                res.diagnostics.append(_diag("LLM102", Severity.WARNING, where, line_no,
                                             "output truncated: the last definition is incomplete and was dropped",
                                             "ask for shorter output or raise max_tokens"))
                truncated = False
                continue
            m = _DEF.match(first.lstrip("@") if not first.startswith("@") else
                           next((x for x in seg if _DEF.match(x)), ""))
            if m:
                name = m.group(3)
                if name in PREAMBLE_NAMES:
                    res.diagnostics.append(_diag("LLM105", Severity.WARNING, where, line_no,
                                                 f"the response redefines the preamble's {name}: dropped, "
                                                 "the built-in one is used"))
                    continue
                if m.group(2) == "class":
                    res.diagnostics.append(_diag("LLM107", Severity.WARNING, where, line_no,
                                                 f"class {name} dropped (libraries are functions)"))
                    continue
                if name in forbid:
                    res.diagnostics.append(_diag("LLM108", Severity.WARNING, where, line_no,
                                                 f"{name}() was not asked for here: dropped"))
                    continue
                if name in kept:
                    res.diagnostics.append(_diag("LLM106", Severity.WARNING, where, line_no,
                                                 f"{name}() is defined twice: the last definition is kept"))
                else:
                    order.append(name)
                kept[name] = seg
                continue
            stripped = first.strip()
            if _ALLOWED_IMPORTS.match(stripped):
                if stripped not in header and not stripped.startswith(("from interface", "from library")):
                    header.append(stripped)
                continue
            if re.match(r"^[A-Z_][A-Z0-9_]*\s*(:[^=]+)?=", first):     # a module constant table
                key = "=" + first.split("=", 1)[0].split(":")[0].strip()
                if key not in kept:
                    order.append(key)
                kept[key] = seg
                continue
            if stripped.startswith(('"""', "'''")) and not order:
                continue          # a module doc-string
            res.diagnostics.append(_diag("LLM107", Severity.WARNING, where, line_no,
                                         f"top-level code dropped: {stripped[:60]}"))
    if truncated:
        res.diagnostics.append(_diag("LLM102", Severity.WARNING, where, code_blocks[-1].line,
                                     "output truncated (finish_reason length or an unclosed fence)"))
    res.functions = [n for n in order if not n.startswith("=")]
    for name in sorted(want or ()):
        if name not in kept:
            res.diagnostics.append(_diag("LLM109", Severity.ERROR, where, 1, f"the response does not define {name}()"))
    body = "\n\n\n".join("\n".join(kept[n]) for n in order)
    res.code = ("\n".join(header) + "\n\n\n" if header else "") + body + ("\n" if body else "")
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
