"""The doc-string schema of library functions.

::

    Description: <free text>
    Parts:
        <free text>
        Valid options: [4, num_slats + 2]
    Parameters:
        leg_width (float): leg side as a fraction of the frame width, range [0.02, 0.4].
        style (str): one of "square", "round".

Parsing is tolerant of how LLMs format the fields (bullets, indentation, capitalisation);
what it extracts is exact: the Valid-options expressions (their source text and line, to be
lowered like any expression), and per parameter its documented type, range and enum options.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Optional

_FIELD = re.compile(r"^\s*[-*]?\s*(description|parts|parameters|params|args|arguments|returns?)\s*:\s*(.*)$", re.I)
_VALID = re.compile(r"valid\s+options\s*:\s*(.*)$", re.I)
_PARAM = re.compile(r"^\s*[-*]?\s*`?([A-Za-z_]\w*)`?\s*(?:\(([^)]*)\))?\s*[:\-–]\s*(.*)$")
_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_RANGES = [
    re.compile(rf"(?:range|in|within)\s*[\[(]\s*({_NUM})\s*,\s*({_NUM})\s*[\])]", re.I),
    re.compile(rf"between\s+({_NUM})\s+and\s+({_NUM})", re.I),
    re.compile(rf"from\s+({_NUM})\s+to\s+({_NUM})", re.I),
    re.compile(rf"[\[(]\s*({_NUM})\s*,\s*({_NUM})\s*[\])]"),
    re.compile(rf"(?<![\w.])({_NUM})\s*(?:-|–|to|\.\.)\s*({_NUM})(?!\w)(?!\.\d)"),
]
# double-quoted, or single-quoted where the quote is not an apostrophe ("the leg's width")
_QUOTED = re.compile(r"\"([^\"\n]*)\"|(?<![A-Za-z0-9])'([^'\n]*)'(?![A-Za-z0-9])")


@dataclass(frozen=True)
class ParamDoc:
    name: str
    type_text: str
    text: str
    line: int                                  # absolute source line
    range: Optional[tuple[float, float]] = None
    options: tuple[str, ...] = ()


@dataclass(frozen=True)
class DocString:
    description: Optional[str]
    parts: Optional[str]
    valid_options: Optional[tuple[tuple[str, int], ...]]   # (expression text, absolute line)
    valid_options_line: int
    params: dict[str, ParamDoc] = field(default_factory=dict)
    fields: frozenset[str] = frozenset()
    field_lines: dict[str, int] = field(default_factory=dict)


def split_top_level(text: str) -> list[str]:
    """Split on commas that are not inside brackets or quotes."""
    out, depth, cur, quote = [], 0, [], None
    for ch in text:
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == "," and depth == 0:
            out.append("".join(cur))
            cur = []
            continue
        cur.append(ch)
    out.append("".join(cur))
    return [s.strip() for s in out if s.strip()]


def parse_docstring(doc: str, first_line: int) -> DocString:
    """Parse ``doc`` (the decoded doc-string whose opening quote is on ``first_line``)."""
    lines = doc.split("\n")
    section = None
    texts: dict[str, list[str]] = {"description": [], "parts": [], "parameters": []}
    field_lines: dict[str, int] = {}
    valid: Optional[list[tuple[str, int]]] = None
    valid_line = 0
    params: dict[str, ParamDoc] = {}
    last_param: Optional[str] = None
    for i, raw in enumerate(lines):
        lineno = first_line + i
        m = _FIELD.match(raw)
        if m:
            name = m.group(1).lower()
            name = {"params": "parameters", "args": "parameters", "arguments": "parameters",
                    "return": "returns"}.get(name, name)
            section, last_param = name, None
            field_lines.setdefault(name, lineno)
            rest = m.group(2).strip()
            if name in texts and rest:
                texts[name].append(rest)
            continue
        vm = _VALID.search(raw)
        if vm:
            body = vm.group(1).strip().rstrip(".")
            if body.startswith("[") and body.endswith("]"):
                body = body[1:-1]
            valid = [(s, lineno) for s in split_top_level(body)]
            valid_line = lineno
            continue
        if section == "parameters":
            pm = _PARAM.match(raw)
            if pm and (pm.group(2) is not None or raw.strip().startswith(("-", "*")) or
                       len(raw) - len(raw.lstrip()) <= _param_indent(lines)):
                pname = pm.group(1)
                params[pname] = ParamDoc(pname, (pm.group(2) or "").strip(), pm.group(3).strip(), lineno)
                last_param = pname
            elif raw.strip() and last_param is not None:
                p = params[last_param]
                params[last_param] = ParamDoc(p.name, p.type_text, (p.text + " " + raw.strip()).strip(), p.line)
        elif section in texts and raw.strip():
            texts[section].append(raw.strip())
    params = {n: _analyse(p) for n, p in params.items()}
    return DocString(
        description=" ".join(texts["description"]) or None if "description" in field_lines else None,
        parts=" ".join(texts["parts"]) if "parts" in field_lines else None,
        valid_options=tuple(valid) if valid is not None else None,
        valid_options_line=valid_line,
        params=params,
        fields=frozenset(field_lines),
        field_lines=field_lines,
    )


def _param_indent(lines: list[str]) -> int:
    """Indentation of parameter lines: the smallest indent after the Parameters: header."""
    seen = False
    best = 10 ** 6
    for raw in lines:
        if _FIELD.match(raw):
            seen = _FIELD.match(raw).group(1).lower() in ("parameters", "params", "args", "arguments")
            continue
        if seen and raw.strip():
            best = min(best, len(raw) - len(raw.lstrip()))
    return best


def _analyse(p: ParamDoc) -> ParamDoc:
    rng = None
    for pat in _RANGES:
        m = pat.search(p.text)
        if m:
            lo, hi = float(m.group(1)), float(m.group(2))
            if lo <= hi:
                rng = (lo, hi)
                break
    options = tuple(dict.fromkeys(m.group(1) if m.group(1) is not None else m.group(2)
                                  for m in _QUOTED.finditer(p.text)))
    return ParamDoc(p.name, p.type_text, p.text, p.line, rng, options)
