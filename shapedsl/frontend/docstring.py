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

_FIELD_NAMES = r"description|parts|parameters|params|args|arguments|inputs|returns?"
# "Parameters:", "- Args:", "**Parts:**", "## Parameters", or a bare "Parameters" (numpy style)
_FIELD = re.compile(rf"^\s*(?:[-*#]+\s*)?\**({_FIELD_NAMES})\**\s*(?::\**\s*(.*)|\**\s*$)", re.I)
_UNDERLINE = re.compile(r"^\s*[-=~]{3,}\s*$")
_VALID = re.compile(r"valid\s+options\s*:?\**\s*:?\s*(.*)$", re.I)
_BULLET = r"(?:[-*•+]|\d+[.)]|\(\d+\))?"
_PARAM = re.compile(rf"^\s*{_BULLET}\s*[`*]*([A-Za-z_]\w*)[`*]*\s*(?:\(([^)]*)\))?\s*[:\-–—]\s*(.*)$")
_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_RANGES = [
    re.compile(rf"(?:range|in|within)\s*:?\s*[\[(]\s*({_NUM})\s*,\s*({_NUM})\s*[\])]", re.I),
    re.compile(rf"between\s+({_NUM})\s+and\s+({_NUM})", re.I),
    re.compile(rf"from\s+({_NUM})\s+(?:up\s+)?(?:to|through)\s+({_NUM})", re.I),
    re.compile(rf"(?:at\s+least|min(?:imum)?\.?)\s*:?\s*({_NUM})\s*(?:,|and|;)?\s*(?:at\s+most|max(?:imum)?\.?)\s*:?\s*({_NUM})", re.I),
    re.compile(rf"[\[(]\s*({_NUM})\s*,\s*({_NUM})\s*[\])]"),
    re.compile(rf"(?<![\w.])({_NUM})\s*(?:-|–|—|to|through|\.\.)\s*({_NUM})(?!\w)(?!\.\d)"),
]
# double-quoted, or single-quoted where the quote is not an apostrophe ("the leg's width")
_QUOTED = re.compile(r"\"([^\"\n]*)\"|(?<![A-Za-z0-9])'([^'\n]*)'(?![A-Za-z0-9])")
_OPTIONS_MARK = re.compile(r"valid\s+options\s*:?|options\s*:|one\s+of\s*:?|either\b|choices?\s*:", re.I)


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
    problems: tuple[tuple[int, str], ...] = ()     # (absolute line, what could not be read)


def _depths(text: str):
    """Each character with the bracket depth after it, or None inside a quoted string."""
    depth, quote = 0, None
    for ch in text:
        if quote:
            quote = None if ch == quote else quote
            yield ch, None
            continue
        if ch in "'\"":
            quote = ch
            yield ch, None
            continue
        depth += (ch in "([{") - (ch in ")]}")
        yield ch, depth


def split_top_level(text: str) -> list[str]:
    """Split on commas that are not inside brackets or quotes."""
    out, cur = [], []
    for ch, depth in _depths(text):
        if ch == "," and depth == 0:
            out.append("".join(cur))
            cur = []
            continue
        cur.append(ch)
    out.append("".join(cur))
    return [s.strip() for s in out if s.strip()]


def _parameter_line(raw: str, lineno: int, indent: int, params: dict, last_param: Optional[str]) -> Optional[str]:
    """A line of the Parameters section: a new parameter (``name (type): text``, a bullet, or
    a line at the parameters' indentation), or more text of the last one.  The parameter the
    next line continues."""
    pm = _PARAM.match(raw)
    if pm and not _VALID.match(raw.strip()) and (
            pm.group(2) is not None or re.match(rf"^\s*{_BULLET}\S", raw) and raw.strip()[:1] in "-*•+0123456789("
            or len(raw) - len(raw.lstrip()) <= indent):
        pname = pm.group(1)
        params[pname] = ParamDoc(pname, (pm.group(2) or "").strip(), pm.group(3).strip(), lineno)
        return pname
    if raw.strip() and last_param is not None:
        p = params[last_param]
        params[last_param] = ParamDoc(p.name, p.type_text, (p.text + " " + raw.strip()).strip(), p.line)
    return last_param


def parse_docstring(doc: str, first_line: int) -> DocString:
    """Parse ``doc`` (the decoded doc-string whose opening quote is on ``first_line``).

    Never raises: what cannot be read is left out and named in ``problems``."""
    lines = doc.split("\n")
    section = None
    texts: dict[str, list[str]] = {"description": [], "parts": [], "parameters": []}
    field_lines: dict[str, int] = {}
    valid: Optional[list[tuple[str, int]]] = None
    valid_line = 0
    params: dict[str, ParamDoc] = {}
    problems: list[tuple[int, str]] = []
    last_param: Optional[str] = None
    indent = _param_indent(lines)
    for i, raw in enumerate(lines):
        lineno = first_line + i
        if _UNDERLINE.match(raw):
            continue
        m = _FIELD.match(raw)
        if m:
            name = m.group(1).lower()
            name = {"params": "parameters", "args": "parameters", "arguments": "parameters", "inputs": "parameters",
                    "return": "returns"}.get(name, name)
            section, last_param = name, None
            field_lines.setdefault(name, lineno)
            rest = (m.group(2) or "").strip()
            if name in texts and rest:
                texts[name].append(rest)
            continue
        vm = _VALID.search(raw)
        if vm and not (section == "parameters" and last_param is not None and _QUOTED.search(vm.group(1))):
            # the part counts (a Valid options line under a parameter, with quoted strings, is
            # that parameter's enum options and is read below)
            valid_line = lineno
            valid = read_valid_options(vm.group(1))
            if valid is None:
                problems.append((lineno, f"cannot read the part counts in {vm.group(0).strip()!r}"))
            else:
                valid = [(t, lineno) for t in valid]
            continue
        if section == "parameters":
            last_param = _parameter_line(raw, lineno, indent, params, last_param)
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
        problems=tuple(problems),
    )


def _bracketed(text: str) -> Optional[int]:
    """Index just past the bracket that closes the one at ``text[0]`` (quotes respected)."""
    for j, (ch, depth) in enumerate(_depths(text)):
        if depth == 0 and ch in ")]}":
            return j + 1
    return None


def read_valid_options(body: str) -> Optional[list[str]]:
    """The part-count expressions of a ``Valid options:`` line: ``[4, 6]``, ``[num + 2]``,
    ``4, 6``, ``4 or 6``, each possibly followed by a remark (``[4, 6] (6 with a stretcher)``,
    ``[4] - always four``) or a full stop.  None when nothing readable is there."""
    body = body.strip().strip("*`").strip()
    if body.startswith(("[", "(")):
        end = _bracketed(body)
        if end is None:
            return None
        body = body[1:end - 1]
    else:
        cut = len(body)
        for mark in (" (", "(", " - ", " – ", " — ", ";", ": "):
            k = body.find(mark)
            if k > 0:
                cut = min(cut, k)
        body = body[:cut].strip()
        if body.endswith(".") and not body[:-1].rstrip().endswith("."):
            body = body[:-1]
        if re.fullmatch(r"\d+(?:\s*(?:,|or|and|,\s*or)\s*\d+)*", body):
            body = ",".join(re.findall(r"\d+", body))
    items = split_top_level(body.strip())
    return items or None


def _param_indent(lines: list[str]) -> int:
    """Indentation of parameter lines: the smallest indent after the Parameters: header."""
    seen = False
    best = 10 ** 6
    for raw in lines:
        if _FIELD.match(raw):
            seen = _FIELD.match(raw).group(1).lower() in ("parameters", "params", "args", "arguments", "inputs")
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
    return ParamDoc(p.name, p.type_text, p.text, p.line, rng, enum_options(p.text))


def enum_options(text: str) -> tuple[str, ...]:
    """The quoted literals that list a str parameter's options: after an options marker
    (``Valid options:``, ``one of``, ``options:``) if there is one, the bracketed list right
    after it or the literals before a trailing remark in parentheses; else every quoted literal
    outside parentheses (or inside them, if there are none outside)."""
    def quoted(t: str) -> list[str]:
        return [m.group(1) if m.group(1) is not None else m.group(2) for m in _QUOTED.finditer(t)]
    m = _OPTIONS_MARK.search(text)
    if m:
        rest = text[m.end():].lstrip()
        if rest[:1] in "[({":
            end = _bracketed(rest)
            found = quoted(rest[:end] if end else rest)
        else:
            found = quoted(_outside_parentheses(rest)) or quoted(rest)
        if found:
            return tuple(dict.fromkeys(found))
    return tuple(dict.fromkeys(quoted(_outside_parentheses(text)) or quoted(text)))


def _outside_parentheses(text: str) -> str:
    out, depth = [], 0
    for ch in text:
        if ch == "(":
            depth += 1
            continue
        elif ch == ")" and depth:
            depth -= 1
            continue
        if depth == 0:
            out.append(ch)
    return "".join(out)
