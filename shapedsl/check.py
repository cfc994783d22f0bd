"""``shapedsl check``: static checks and dynamic probes of library files.

Static: everything the loader reports (syntax, subset, names, arity) plus the doc-string
schema.  Dynamic: each library function runs on its defaults and on N seeded parameter sets
drawn inside the documented (or implied) ranges, and its output is held to the ShapeLib
contract: the union of the parts bounds the frame exactly, no part leaves the frame, the part
count is one of the Valid options, sizes are positive and finite, the same input gives the same
output, and every parameter changes the output for some value.  The result is a
:class:`CheckReport`, which owns the exit code.
"""
from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from shapedsl.diagnostics import (Diagnostic, InvalidOutputError, ResourceLimitError, Severity,
                                  ShapeDSLError, Span, UserCodeError, error, warning)
from shapedsl.ir import T
from shapedsl.library import (FunctionInfo, Library, ParamInfo, apply_python_tier, build_module, read_file,
                              search_dirs_for)
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.values import CoordFrame, Part, bounding_frame

REPORT_VERSION = 1
PROBE_FRAMES = (CoordFrame(1.0, 0.8, 0.6, 0.1, -0.2, 0.05), CoordFrame(0.5, 1.2, 0.9, -0.3, 0.4, 0.0))
TOL = 1e-6


@dataclass
class FunctionReport:
    name: str
    kind: str
    tier: str = "subset"
    probes_run: int = 0
    probes_failed: int = 0

    def to_json(self) -> dict:
        return {"name": self.name, "kind": self.kind, "tier": self.tier,
                "probes_run": self.probes_run, "probes_failed": self.probes_failed}


@dataclass
class FileReport:
    path: str
    source: Optional[str]
    diagnostics: list[Diagnostic] = field(default_factory=list)
    functions: list[FunctionReport] = field(default_factory=list)
    io_error: bool = False

    @property
    def errors(self) -> int:
        return sum(d.severity is Severity.ERROR for d in self.diagnostics)

    @property
    def warnings(self) -> int:
        return sum(d.severity is Severity.WARNING for d in self.diagnostics)

    def to_json(self) -> dict:
        return {"path": self.path, "errors": self.errors, "warnings": self.warnings,
                "diagnostics": [d.to_json() for d in self.diagnostics],
                "functions": [f.to_json() for f in self.functions]}


@dataclass
class CheckReport:
    files: list[FileReport] = field(default_factory=list)

    @property
    def exit_code(self) -> int:
        if any(f.io_error for f in self.files):
            return 2
        return 1 if any(f.errors for f in self.files) else 0

    def to_json(self) -> dict:
        return {"shapedsl_check": REPORT_VERSION, "exit_code": self.exit_code,
                "summary": {"files": len(self.files), "errors": sum(f.errors for f in self.files),
                            "warnings": sum(f.warnings for f in self.files)},
                "files": [f.to_json() for f in self.files]}

    def render(self, color: bool = False) -> str:
        out = []
        for f in self.files:
            for d in sorted(f.diagnostics, key=lambda d: (d.span.line, d.span.col, d.code)):
                out.append(d.render(f.source))
            funcs = ", ".join(f"{fr.name} [{fr.kind}, {fr.tier}]" for fr in f.functions)
            status = "ok" if not f.errors else f"{f.errors} error(s)"
            out.append(f"{f.path}: {status}, {f.warnings} warning(s)" + (f"; functions: {funcs}" if funcs else ""))
        return "\n".join(out)


def check_files(paths: list[str], probes: int = 8, limits: Limits = DEFAULT_LIMITS, seed: int = 0,
                allow_python: bool = False) -> CheckReport:
    return CheckReport([check_file(p, probes, limits, seed, allow_python) for p in paths])


def check_file(path: str, probes: int = 8, limits: Limits = DEFAULT_LIMITS, seed: int = 0,
               allow_python: bool = False) -> FileReport:
    p = Path(path)
    try:
        data = read_file(p, limits)
    except ShapeDSLError as exc:
        return FileReport(str(path), None, list(exc.diagnostics), io_error=True)
    return check_source(data, str(path), probes, limits, seed, search_dirs=search_dirs_for(p),
                        allow_python=allow_python)


def check_source(data: bytes | str, filename: str, probes: int = 8, limits: Limits = DEFAULT_LIMITS,
                 seed: int = 0, search_dirs: tuple = (), allow_python: bool = False) -> FileReport:
    built = build_module(data, filename, limits, tuple(Path(d) for d in search_dirs))
    if allow_python:
        built = apply_python_tier(built)
    shown = built.source or (data if isinstance(data, str) else data.decode("utf-8", "replace"))
    shown = shown.lstrip("\ufeff").replace("\r\n", "\n")
    report = FileReport(filename, shown, list(built.diagnostics))
    if built.module is None or report.errors:
        return report
    try:
        lib = Library(built, filename, limits)
    except ShapeDSLError as exc:           # a module-level constant raised while loading
        report.diagnostics.extend(exc.diagnostics or [error("SD506", Span(filename, 1, 1), str(exc))])
        return report
    report.diagnostics.extend(d for d in lib.diagnostics if d not in built.diagnostics)
    for name, info in lib.functions.items():
        fr = FunctionReport(name, info.kind, info.tier)
        report.functions.append(fr)
        if info.kind == "program" and not info.signature.params:
            report.diagnostics.extend(_run_program(lib, info, fr))
        if info.kind == "library":
            report.diagnostics.extend(_doc_checks(info, lib.source))
            if info.is_stub and info.tier == "subset":
                fr.kind = "interface"
                continue
            if not any(d.is_error and d.code in ("SD405",) and d.span.file == filename for d in report.diagnostics):
                report.diagnostics.extend(_Prober(lib, info, fr, probes, seed).run())
    return report


def _run_program(lib: Library, info: FunctionInfo, fr: FunctionReport) -> list[Diagnostic]:
    """A shape program takes no arguments: run it once and report what goes wrong."""
    from shapedsl.library import validate_parts
    fr.probes_run = 1
    try:
        validate_parts(lib.call_raw("program"), "program()", info.span)
        return []
    except UserCodeError as exc:
        fr.probes_failed = 1
        return [error("SD506", exc.span or info.span, f"program() raised {exc.error_type}: {exc.user_message}")]
    except ResourceLimitError as exc:
        fr.probes_failed = 1
        return [error("SD509", info.span, f"program() hit the {exc.resource} limit")]
    except InvalidOutputError as exc:
        fr.probes_failed = 1
        return [error("SD505" if "size" in str(exc) or "finite" in str(exc) else "SD510", info.span, str(exc))]


# ----------------------------------------------------------------- doc-string schema
def _line_span(source: str, file: str, line: int) -> Span:
    """A span on the first non-blank character of a source line."""
    lines = source.split("\n")
    text = lines[line - 1] if 0 < line <= len(lines) else ""
    col = len(text) - len(text.lstrip()) + 1
    return Span(file, line, col, line, max(col + 1, len(text.rstrip()) + 1))


def _doc_checks(info: FunctionInfo, source: str = "") -> list[Diagnostic]:
    out: list[Diagnostic] = []
    sp = info.span
    doc = info.doc
    if doc is None:
        return [error("SD401", sp, f"library function '{info.name}' has no doc-string",
                      "add Description:, Parts: (with Valid options:) and Parameters: fields")]
    doc_span = _line_span(source, sp.file, info.defn.doc_line or sp.line)
    for fld in ("description", "parts", "parameters"):
        if fld not in doc.fields and not (fld == "parameters" and not info.signature.shape_params):
            out.append(error("SD402", doc_span, f"doc-string of '{info.name}' has no '{fld.capitalize()}:' field"))
    if doc.valid_options is None:
        out.append(error("SD405", doc_span, f"doc-string of '{info.name}' has no 'Valid options:' line",
                         "list the part counts the function can produce, e.g. Valid options: [4]"))
    names = {p.name for p in info.signature.params}
    for p in info.signature.shape_params:
        pdoc = doc.params.get(p.name)
        if pdoc is None:
            out.append(error("SD403", doc_span, f"parameter '{p.name}' of '{info.name}' is not documented"))
            continue
        if p.type is T.STR:
            if not pdoc.options:
                out.append(error("SD404", _line_span(source, sp.file, pdoc.line),
                                 f"str parameter '{p.name}' does not list its options",
                                 'write them as quoted strings: one of "a", "b"'))
            elif p.has_default and p.default not in pdoc.options:
                out.append(error("SD404", _line_span(source, sp.file, pdoc.line),
                                 f"default {p.default!r} of '{p.name}' is not one of its options {list(pdoc.options)}"))
        if not p.has_default:
            out.append(warning("SD306", p_span(info, p), f"parameter '{p.name}' has no default value"))
        if p.type is T.ANY:
            out.append(warning("SD306", p_span(info, p), f"parameter '{p.name}' has no float/int/bool/str annotation"))
    for dname, pdoc in doc.params.items():
        if dname not in names and dname not in ("CF", "G_CF"):
            out.append(warning("SD406", _line_span(source, sp.file, pdoc.line),
                               f"documented parameter '{dname}' is not a parameter of '{info.name}'"))
    return out


def p_span(info: FunctionInfo, p: ParamInfo) -> Span:
    for param in info.defn.params:
        if param.name == p.name:
            return param.span
    return info.span


# ----------------------------------------------------------------- dynamic probes
class _Prober:
    def __init__(self, lib: Library, info: FunctionInfo, fr: FunctionReport, n: int, seed: int):
        self.lib, self.info, self.fr, self.n = lib, info, fr, n
        self.rng = random.Random(f"{seed}:{info.name}")
        self.found: dict[str, Diagnostic] = {}

    def report(self, code: str, message: str, severity=Severity.ERROR) -> None:
        if code not in self.found:
            self.found[code] = Diagnostic(code, severity, self.info.span, message)

    def run(self) -> list[Diagnostic]:
        params = self.info.signature.shape_params
        defaults = {p.name: p.default for p in params if p.has_default}
        if len(defaults) != len(params):
            return []
        sets = [defaults] + [self.sample(params) for _ in range(self.n)]
        outputs: list[Optional[tuple]] = []
        for i, kwargs in enumerate(sets):
            for cf in PROBE_FRAMES[: 1 if i else 2]:
                out = self.probe(cf, kwargs)
                if cf is PROBE_FRAMES[0]:
                    outputs.append(out)
        if outputs[0] is not None:
            again = self.probe(PROBE_FRAMES[0], defaults, count=False)
            if again is not None and again != outputs[0]:
                self.report("SD507", f"{self.info.name}: two runs with the same arguments give different output")
        self.no_op_params(params, defaults, outputs[0])
        return list(self.found.values())

    def sample(self, params) -> dict:
        out = {}
        for p in params:
            d = p.default
            if p.type is T.BOOL or type(d) is bool:
                out[p.name] = self.rng.random() < 0.5
            elif p.options:
                out[p.name] = self.rng.choice(p.options)
            elif p.type is T.INT or type(d) is int:
                lo, hi = _int_range(p)
                out[p.name] = self.rng.randint(lo, max(lo, hi))
            elif p.type is T.FLOAT or type(d) is float:
                lo, hi = _float_range(p)
                out[p.name] = self.rng.uniform(min(lo, hi), max(lo, hi))
            else:
                out[p.name] = d
        return out

    def variations(self, p: ParamInfo) -> list:
        d = p.default
        if type(d) is bool:
            return [not d]
        if p.options:
            return [o for o in p.options if o != d]
        if type(d) is int:
            lo, hi = _int_range(p)
            return [v for v in sorted({lo, hi, d + 1, d - 1}) if lo <= v <= hi and v != d]
        if type(d) is float:
            lo, hi = _float_range(p)
            return [v for v in (lo + (hi - lo) * 0.25, lo + (hi - lo) * 0.75) if v != d]
        return []

    def probe(self, cf: CoordFrame, kwargs: dict, count: bool = True) -> Optional[tuple]:
        name = self.info.name
        args = ", ".join(f"{k}={v!r}" for k, v in kwargs.items())
        if count:
            self.fr.probes_run += 1
        try:
            parts = self.lib.call(name, cf, **kwargs)
        except UserCodeError as exc:
            self.fr.probes_failed += count
            self.report("SD506", f"{name}({args}) raised {exc.error_type}: {exc.user_message}"
                        + (f" (line {exc.line})" if exc.line else ""))
            return None
        except ResourceLimitError as exc:
            self.fr.probes_failed += count
            self.report("SD509", f"{name}({args}) hit the {exc.resource} limit")
            return None
        except InvalidOutputError as exc:
            self.fr.probes_failed += count
            code = "SD505" if "size" in str(exc) or "finite" in str(exc) else "SD510"
            self.report(code, f"{name}({args}): {exc}")
            return None
        self.geometry(cf, parts, kwargs, args)
        return tuple(p.as_tuple() for p in parts)

    def geometry(self, cf: CoordFrame, parts: list[Part], kwargs: dict, args: str) -> None:
        name = self.info.name
        try:
            valid = self.lib.valid_options(name, **kwargs)
        except ShapeDSLError as exc:
            self.report("SD405", f"Valid options of {name} cannot be evaluated for ({args}): {exc}")
            valid = None
        if valid is not None:
            bad = [v for v in valid if type(v) is not int or v <= 1]
            if bad:
                self.report("SD405", f"Valid options of {name} must be integers > 1, got {bad} for ({args})")
            elif len(parts) not in valid:
                self.report("SD503", f"{name}({args}) made {len(parts)} parts; Valid options are {valid}")
        if not parts:
            self.report("SD510", f"{name}({args}) returned no parts")
            return
        bb = bounding_frame(parts)
        scale = max(cf.width, cf.height, cf.depth)
        lo, hi = cf.min_corner, cf.max_corner
        blo, bhi = bb.min_corner, bb.max_corner
        if any(abs(a - b) > TOL * scale for a, b in zip(lo + hi, blo + bhi)):
            self.report("SD501", f"{name}({args}): the parts' bounding box {_fmt(bb)} differs from the frame {_fmt(cf)}",
                        )
        for i, p in enumerate(parts):
            plo, phi = _corners(p)
            if any(a < b - TOL * scale for a, b in zip(plo, lo)) or any(a > b + TOL * scale for a, b in zip(phi, hi)):
                self.report("SD502", f"{name}({args}): part {i}{' (' + p.name + ')' if p.name else ''} lies outside the frame")
                break
        if _components(parts, TOL * scale) > 1:
            self.report("SD508", f"{name}({args}): some parts touch no other part (disconnected or floating)",
                        Severity.WARNING)

    def no_op_params(self, params, defaults: dict, base: Optional[tuple]) -> None:
        if base is None:
            return
        for p in params:
            changed = False
            for v in self.variations(p):
                out = self.probe(PROBE_FRAMES[0], dict(defaults, **{p.name: v}), count=False)
                if out is None or out != base:
                    changed = True
                    break
            if not changed and self.variations(p):
                d = Diagnostic("SD504", Severity.WARNING, self.info.span,
                               f"{self.info.name}: parameter '{p.name}' never changes the output")
                self.found[f"SD504:{p.name}"] = d


def _int_range(p: ParamInfo) -> tuple[int, int]:
    """The documented range of an int parameter, or a small one around its default."""
    if p.range:
        return int(math.ceil(p.range[0])), int(math.floor(p.range[1]))
    return max(1, p.default - 2), p.default + 2


def _float_range(p: ParamInfo) -> tuple[float, float]:
    """The documented range of a float parameter, or half to one and a half times its default."""
    if p.range:
        return p.range
    return (p.default * 0.5, p.default * 1.5) if p.default else (0.0, 1.0)


def _corners(p: Part) -> tuple[tuple, tuple]:
    lo = tuple(c - s / 2 for c, s in zip(p.position, p.dimensions))
    hi = tuple(c + s / 2 for c, s in zip(p.position, p.dimensions))
    return lo, hi


def _fmt(cf: CoordFrame) -> str:
    return "(" + ", ".join(f"{v:.4g}" for v in cf.as_tuple()) + ")"


def _components(parts: list[Part], tol: float) -> int:
    n = len(parts)
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    boxes = [_corners(p) for p in parts]
    for i in range(n):
        for j in range(i + 1, n):
            (alo, ahi), (blo, bhi) = boxes[i], boxes[j]
            if all(alo[k] <= bhi[k] + tol and blo[k] <= ahi[k] + tol for k in range(3)):
                parent[find(i)] = find(j)
    return len({find(i) for i in range(n)})
