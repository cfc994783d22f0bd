"""Golden diagnostics: every file in tests/golden/diagnostics/ declares the diagnostics it must
produce in its header (see tests/golden/README.md) and is run through ``shapedsl check``."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from shapedsl.check import check_source
from shapedsl.diagnostics import Severity
from shapedsl.frontend.parse import _parser

GOLDEN = Path(__file__).resolve().parent / "golden" / "diagnostics"
FILES = sorted(GOLDEN.glob("*.py"))
_EXPECT = re.compile(r"^#\s*expect(-warning)?:\s*(SD\d{3})\s+(\d+):(\d+)\s*$")


def parse_header(text: str) -> tuple[set, set]:
    errors, warnings = set(), set()
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        m = _EXPECT.match(line)
        if m:
            (warnings if m.group(1) else errors).add((m.group(2), int(m.group(3)), int(m.group(4))))
        else:
            assert "expect" not in line, f"malformed expectation line: {line!r}"
    return errors, warnings


def _lark_terminal_names() -> set[str]:
    return {t.name for t in _parser().terminals} | {"$END"}


def test_golden_set_is_large_enough():
    assert len(FILES) >= 45
    for f in FILES:
        errors, warnings = parse_header(f.read_text())
        assert errors or warnings or "valid" in f.name or "isolated" in f.name, f"{f.name} declares no expectation"


@pytest.mark.parametrize("path", FILES, ids=[f.stem for f in FILES])
def test_golden(path: Path):
    text = path.read_text()
    expected_errors, expected_warnings = parse_header(text)
    report = check_source(text, path.name, probes=4)
    diags = report.diagnostics
    got_errors = {(d.code, d.span.line, d.span.col) for d in diags if d.severity is Severity.ERROR}
    got_warnings = {(d.code, d.span.line, d.span.col) for d in diags if d.severity is Severity.WARNING}
    listing = "\n".join(d.header() for d in diags)
    assert got_errors == expected_errors, f"diagnostics were:\n{listing}"
    assert expected_warnings <= got_warnings, f"diagnostics were:\n{listing}"

    terminals = _lark_terminal_names()
    lines = text.splitlines()
    for d in diags:
        # messages speak in plain words, never lark's terminal names (RPAR, __ANON_3, _NEWLINE)
        words = set(re.findall(r"[A-Za-z_$][A-Za-z0-9_$]*", d.message + " " + (d.hint or "")))
        assert not words & terminals, (d.header(), d.hint, words & terminals)
        assert d.span.file == path.name
        # rendering with the source shows the line and a caret under the column
        rendered = d.render(text).split("\n")
        assert rendered[0] == d.header()
        assert 1 <= d.span.line <= len(lines)
        src_line = lines[d.span.line - 1]
        assert rendered[1].endswith(" | " + src_line) or rendered[1].endswith(" |" + src_line), rendered
        assert rendered[1].lstrip().startswith(f"{d.span.line} |")
        caret_row = rendered[2]
        bar = rendered[1].index("| ") + 2
        assert caret_row[:bar].strip() == "|"
        assert caret_row[bar + d.span.col - 1] == "^", rendered
        assert set(caret_row[bar: bar + d.span.col - 1]) <= {" "}, rendered

