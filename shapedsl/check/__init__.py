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

import dataclasses
import random
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from shapedsl.diagnostics import (Diagnostic, InvalidOutputError, ResourceLimitError, Severity,
                                  ShapeDSLError, Span, UserCodeError, error, warning)
from shapedsl import ir
from shapedsl.sandbox import tiers
from shapedsl.check import probes as PV
from shapedsl.ir import T
from shapedsl.library import (FunctionInfo, Library, ParamInfo, apply_python_tier, build_module, read_file,
                              search_dirs_for)
from shapedsl.frontend.lower import blocks_loading
from shapedsl.runtime.boundary import validate_parts
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.values import CoordFrame, Part, bounding_frame

REPORT_VERSION = 1
PROBE_FRAMES = (CoordFrame(1.0, 0.8, 0.6, 0.1, -0.2, 0.05), CoordFrame(0.5, 1.2, 0.9, -0.3, 0.4, 0.0))
TOL = 1e-6
# Each probe's budget: the corpus and example functions take at most a few hundred steps per
# call, so a probe that needs more than this is stuck (a `while True`); after the first such
# probe no more are run, and `check` of the file stays within about a second.
PROBE_STEPS, PROBE_SECONDS = 250_000, 1.0


@dataclass
class FunctionReport:
    name: str
    kind: str
    tier: str = "subset"
    probes_run: int = 0
    probes_failed: int = 0
    sources: dict[str, str] = field(default_factory=dict)   # parameter -> where its probe values came from
    skipped: Optional[str] = None                           # why it was not run, if it was not

    def to_json(self) -> dict:
        return {"name": self.name, "kind": self.kind, "tier": self.tier,
                "probes_run": self.probes_run, "probes_failed": self.probes_failed,
                "value_sources": dict(self.sources), "skipped": self.skipped}

    def describe(self) -> str:
        text = f"{self.name} [{self.kind}, {self.tier}"
        if self.probes_run:
            text += f", {self.probes_run} probes"
        if self.sources:
            text += "; values: " + ", ".join(f"{n} from {s}" for n, s in self.sources.items())
        if self.skipped:
            text += f"; {self.skipped}"
        return text + "]"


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
            funcs = ", ".join(fr.describe() for fr in f.functions)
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
    """Every problem of every function in one run: one function's static or doc-string error
    never hides another function's diagnostics or switches off its probes."""
    built = build_module(data, filename, limits, tuple(Path(d) for d in search_dirs))
    if allow_python:
        built = apply_python_tier(built)
    shown = built.source or (data if isinstance(data, str) else data.decode("utf-8", "replace"))
    shown = shown.lstrip("\ufeff").replace("\r\n", "\n")
    report = FileReport(filename, shown, list(built.diagnostics))
    if built.module is None:
        return report
    blocking = [d for d in built.diagnostics if blocks_loading(d)]
    broken = tiers.python_functions(blocking, built.defs, built.module) if blocking else set()
    if broken is None:                     # an error outside every function: the file does not load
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
        if info.kind in ("library", "rejected"):
            report.diagnostics.extend(_doc_checks(info, lib.source))
        if info.rejected:
            fr.skipped = "not run: it breaks the library interface contract"
            continue
        if name in broken:
            fr.skipped = "not run: it (or a function it calls) has errors"
            continue
        if info.kind == "program" and not info.signature.params:
            report.diagnostics.extend(_run_program(lib, info, fr))
        if info.kind == "library":
            if info.is_stub and info.tier == "subset":
                fr.kind = "interface"
                continue
            report.diagnostics.extend(_Prober(lib, info, fr, probes, seed).run())
    if not report.errors and not any(f.kind in ("library", "interface", "sampler", "program", "rejected")
                                     for f in report.functions):
        # a file given to check is meant to be a library (or a program): one with nothing to
        # check is an error, unless it already has errors (which may be why nothing is there)
        report.diagnostics.append(error(
            "SD407", Span(filename, 1, 1, 1, 2), "no library function in this file",
            "a library function is a public top-level def whose first parameter is annotated CoordFrame "
            "and which returns List[Part]"))
    return report


def _run_program(lib: Library, info: FunctionInfo, fr: FunctionReport) -> list[Diagnostic]:
    """A shape program takes no arguments: run it once and report what goes wrong."""
    fr.probes_run = 1
    try:
        validate_parts(lib.call_raw("program"), "program()", info.span)
        return []
    except UserCodeError as exc:
        fr.probes_failed = 1
        return [error("SD506", exc.span if exc.span is not None and exc.span.file == info.span.file else info.span,
                      f"program() raised {exc.error_type}: {exc.user_message}")]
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
    for line, problem in doc.problems:
        out.append(error("SD405", _line_span(source, sp.file, line), f"doc-string of '{info.name}': {problem}",
                         "write the part counts as a list of integer expressions, e.g. Valid options: [4, 6]; "
                         "until then the function validates without pruning by part count"))
    if doc.valid_options is None and not doc.problems:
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
        self.exhausted = False            # one probe ran out of steps or time: run no more
        self.limits = dataclasses.replace(lib.limits, steps=min(lib.limits.steps, PROBE_STEPS),
                                          timeout_s=min(lib.limits.timeout_s, PROBE_SECONDS))

    def report(self, code: str, message: str, severity=Severity.ERROR, span: Optional[Span] = None) -> None:
        if code not in self.found:
            self.found[code] = Diagnostic(code, severity, span or self.info.span, message)

    def run(self) -> list[Diagnostic]:
        doms, missing = PV.domains(self.info.signature.shape_params)
        self.fr.sources = {n: d.source for n, d in doms.items()}
        if missing:
            self.fr.skipped = "not probed: no value can be chosen for " + ", ".join(missing)
            self.found["SD306:probe"] = warning(
                "SD306", self.info.span, f"{self.info.name} is not probed: no value can be chosen for "
                + ", ".join(f"'{m}'" for m in missing), "give it a default, or document its options")
            return list(self.found.values())
        base = PV.typical(doms)
        sets = [base] + [PV.draw(doms, self.rng) for _ in range(self.n)]
        outputs: list[Optional[tuple]] = []
        for i, kwargs in enumerate(sets):
            for cf in PROBE_FRAMES[: 1 if i else 2]:
                if self.exhausted:
                    return list(self.found.values())
                out = self.probe(cf, kwargs)
                if cf is PROBE_FRAMES[0]:
                    outputs.append(out)
        if outputs[0] is not None:
            again = self.probe(PROBE_FRAMES[0], base, count=False)
            if again is not None and again != outputs[0]:
                self.report("SD507", f"{self.info.name}: two runs with the same arguments give different output")
        self.no_op_params(doms, base, outputs[0])
        return list(self.found.values())

    def probe(self, cf: CoordFrame, kwargs: dict, count: bool = True) -> Optional[tuple]:
        name = self.info.name
        args = ", ".join(f"{k}={v!r}" for k, v in kwargs.items())
        if count:
            self.fr.probes_run += 1
        try:
            parts = self.lib.call(name, cf, limits=self.limits, **kwargs)
        except UserCodeError as exc:
            self.fr.probes_failed += count
            self.report("SD506", f"{name}({args}) raised {exc.error_type}: {exc.user_message}",
                        span=exc.span if exc.span is not None and exc.span.file == self.info.span.file else None)
            return None
        except ResourceLimitError as exc:
            self.fr.probes_failed += count
            if exc.resource in ("steps", "timeout_s"):
                self.exhausted = True
                loop = _enclosing_loop(self.info.defn, exc.span)
                self.report("SD509", f"{name}({args}) hit the {exc.resource} limit"
                            + (" in this loop (no further probes run)" if loop else " (no further probes run)"),
                            span=loop or exc.span)
            else:
                self.report("SD509", f"{name}({args}) hit the {exc.resource} limit", span=exc.span)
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
        groups = components(parts, TOL * scale)
        if len(groups) > 1:
            self.report("SD508", f"{name}({args}): the parts form {len(groups)} separate groups that do not "
                        f"touch each other: {_name_groups(parts, groups)}", Severity.WARNING)

    def no_op_params(self, doms: dict, base: dict, out0: Optional[tuple]) -> None:
        if out0 is None:
            return
        for pname, dom in doms.items():
            variations = dom.variations()
            changed = False
            for v in variations:
                out = self.probe(PROBE_FRAMES[0], dict(base, **{pname: v}), count=False)
                if self.exhausted or out is None or out != out0:
                    changed = True
                    break
            if not changed and variations:
                d = Diagnostic("SD504", Severity.WARNING, self.info.span,
                               f"{self.info.name}: parameter '{pname}' never changes the output")
                self.found[f"SD504:{pname}"] = d


def _enclosing_loop(defn, span: Optional[Span]) -> Optional[Span]:
    """The innermost ``while``/``for`` of ``defn`` whose body holds the statement at ``span``."""
    if span is None:
        return None
    best = None
    for node in ir.walk(defn.body):
        if isinstance(node, (ir.While, ir.For)) and node.span.file == span.file and \
                node.span.line <= span.line <= (node.span.end_line or node.span.line):
            if best is None or node.span.line >= best.line:
                best = node.span
    return None if best is None else Span(best.file, best.line, best.col, best.line, best.col + (
        5 if isinstance(best, ir.While) else 3))


def _corners(p: Part) -> tuple[tuple, tuple]:
    lo = tuple(c - s / 2 for c, s in zip(p.position, p.dimensions))
    hi = tuple(c + s / 2 for c, s in zip(p.position, p.dimensions))
    return lo, hi


def _fmt(cf: CoordFrame) -> str:
    return "(" + ", ".join(f"{v:.4g}" for v in cf.as_tuple()) + ")"


def components(parts: list[Part], tol: float) -> list[list[int]]:
    """The groups of parts that touch (within ``tol``), each a sorted list of part indices."""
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
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(i)
    return sorted(groups.values())


def _name_groups(parts: list[Part], groups: list[list[int]], shown: int = 4) -> str:
    def one(g: list[int]) -> str:
        items = [f"{i}" + (f" ({parts[i].name})" if parts[i].name else "") for i in g[:6]]
        return "{parts " + ", ".join(items) + (f", ... {len(g) - 6} more" if len(g) > 6 else "") + "}"
    text = "; ".join(one(g) for g in groups[:shown])
    return text + (f"; and {len(groups) - shown} more groups" if len(groups) > shown else "")
