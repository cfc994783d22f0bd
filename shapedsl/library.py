"""The embedding API: load libraries and programs, inspect signatures, call functions.

>>> lib = compile_library(source, filename="lib.py")
>>> lib.functions["sled_base"].signature
>>> parts = lib.call("sled_base", CoordFrame(0.5, 0.4, 0.5, 0, -0.3, 0), leg_size=0.08)

Every call runs in a fresh :class:`~shapedsl.runtime.interp.Interpreter` under :class:`Limits`;
arguments are copied in and results validated on the way out, so nothing a library does can
reach the caller's objects, and every failure is a :class:`ShapeDSLError` subclass.
"""
from __future__ import annotations

import functools
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

import dataclasses

from shapedsl.runtime import builtins as B
from shapedsl.analysis import contract
from shapedsl import ir
from shapedsl.sandbox import client, tiers
from shapedsl.diagnostics import (CompileError, Diagnostic, ShapeDSLError, Span,
                                  error)
from shapedsl.frontend.docstring import DocString, parse_docstring
from shapedsl.backends.compiled.runtime import CompiledRuntime
from shapedsl.backends.compiled.callplan import DECLINED, make_plan
from shapedsl.runtime.interp import Interpreter, ModuleState, UserFunction
from shapedsl.analysis.typeinfer import infer_module
from shapedsl.ir import T
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.frontend.lower import Lowerer, _Fatal, _Scope, blocks_loading, lower_module
from shapedsl.frontend.parse import check_tree_shape, parse_source, parse_text
from shapedsl.runtime.boundary import copy_in, copy_out, plain_parts, to_frame, validate_parts
from shapedsl.runtime.programs import calls_from_trace
from shapedsl.runtime.state import ModuleSnapshot
from shapedsl.stdlib import prelude_source
from shapedsl.values import Part
from shapedsl.sampling import sample

NO_DEFAULT = object()
_NO_PLAN = object()


@dataclass(frozen=True)
class ParamInfo:
    name: str
    type: T
    annotation: Optional[str]
    default: Any = NO_DEFAULT
    options: tuple[str, ...] = ()                 # enum options (str parameters)
    range: Optional[tuple[float, float]] = None   # documented range
    doc: Optional[str] = None
    # a default the subset cannot evaluate (the RestrictedPython tier has the real one): the
    # parameter shows no default, yet a call may leave it out
    default_outside_subset: bool = False

    @property
    def has_default(self) -> bool:
        return self.default is not NO_DEFAULT


@dataclass(frozen=True)
class Signature:
    params: tuple[ParamInfo, ...]
    returns: Optional[str]

    @property
    def frame_param(self) -> Optional[ParamInfo]:
        return self.params[0] if self.params and self.params[0].type is T.FRAME else None

    @property
    def shape_params(self) -> tuple[ParamInfo, ...]:
        """The parameters after the frame: what programs set and probes vary."""
        return self.params[1:] if self.frame_param else self.params

    def __str__(self) -> str:
        def one(p: ParamInfo) -> str:
            s = p.name + (f": {p.annotation}" if p.annotation else "")
            return s + (f" = {p.default!r}" if p.has_default else "")
        return "(" + ", ".join(one(p) for p in self.params) + ")" + (f" -> {self.returns}" if self.returns else "")


@dataclass(frozen=True)
class FunctionInfo:
    name: str
    kind: str                      # "library" | "sampler" | "helper" | "program" | "rejected"
    signature: Signature
    doc: Optional[DocString]
    span: Span
    defn: ir.FunctionDef
    valid_options_ir: Optional[tuple] = None   # lowered Valid-options expressions
    tier: str = "subset"
    rejected: tuple = ()           # for kind "rejected": the contract errors (shapedsl.analysis.contract)

    @property
    def is_stub(self) -> bool:
        """An interface declaration: the body is only `...` or `pass`."""
        return ir.is_stub(self.defn)


# ----------------------------------------------------------------- building modules
@functools.lru_cache(maxsize=1)
def _prelude() -> ModuleState:
    text, tree = parse_source(prelude_source(), "<prelude>")
    low = Lowerer("<prelude>", text)
    low.prelude = True
    module = low.module(tree)
    if any(d.is_error for d in low.diags):  # pragma: no cover - the prelude is ours
        raise CompileError.from_diagnostics(low.diags)
    return Interpreter().init_module(module, {})


def _base_globals(module: ir.Module) -> dict:
    prelude = _prelude()
    g = {"make_part": prelude.globals["make_part"], "group_parts": prelude.globals["group_parts"]}
    for bound, mod, attr in module.imports:
        facade = B.MODULES[mod]
        g[bound] = facade if attr is None else facade.attrs[attr]
    return g


@dataclass
class BuildResult:
    module: Optional[ir.Module]
    diagnostics: list[Diagnostic]
    source: str = ""
    imported: dict[str, "Library"] = field(default_factory=dict)
    defs: dict[str, tuple[int, int]] = field(default_factory=dict)   # top-level def -> line range
    python: Optional[set[str]] = None      # functions in the RestrictedPython tier (see tiers.py)
    search_dirs: tuple = ()                 # where its `from library import ...` was resolved


def build_module(data: bytes | str, filename: str, limits: Limits = DEFAULT_LIMITS,
                 search_dirs: tuple[Path, ...] = ()) -> BuildResult:
    """Parse and lower, collecting every diagnostic (used by ``check`` and the loaders)."""
    imported: dict[str, Library] = {}

    def resolve(name: str, span: Span):
        lib = _find_import(name, search_dirs, limits, span, diags)
        if lib is None:
            return None
        imported[name] = lib
        sigs = {}
        for n in lib.state.globals:
            info = lib.functions.get(n)
            sigs[n] = None
            if info is not None:
                names = [p.name for p in info.signature.params]
                sigs[n] = (names, sum(not p.has_default for p in info.signature.params))
        return sigs

    diags: list[Diagnostic] = []
    try:
        text, tree = parse_source(data, filename, limits)
        module, low_diags = lower_module(tree, filename, text, limits, resolve if search_dirs else None)
    except CompileError as exc:
        return BuildResult(None, diags + list(exc.diagnostics))
    return BuildResult(module, diags + low_diags, text, imported, tiers.top_level_defs(tree),
                       search_dirs=tuple(search_dirs))


def apply_python_tier(built: BuildResult) -> BuildResult:
    """With allow_python: move the functions that fail the subset to the RestrictedPython
    tier (they run in the worker process), if RestrictedPython accepts the file."""
    if built.module is None or not any(blocks_loading(d) for d in built.diagnostics):
        return built
    if any(blocks_loading(d) and d.code < "SD200" for d in built.diagnostics):
        return built           # bytes, loader limits and syntax: refused in every tier
    names = tiers.python_functions([d for d in built.diagnostics if blocks_loading(d)], built.defs, built.module)
    if names is None:      # an error outside every function (a class, say): all of it runs there
        names = set(built.defs)
    rp = tiers.restricted_errors(built.source, built.module.filename)
    if rp:
        built.diagnostics = built.diagnostics + rp
        return built
    built.diagnostics = [tiers.soften([d])[0] if blocks_loading(d) else d for d in built.diagnostics]
    built.python = names
    return built


def _find_import(name: str, search_dirs, limits, span: Span, diags: list) -> Optional["Library"]:
    for d in search_dirs:
        candidate = Path(d) / f"{name}.py"
        if candidate.is_file():
            try:
                return load_library(candidate, limits=limits)
            except ShapeDSLError as exc:
                diags.append(error("SD601", span, f"{candidate} does not load: {exc}"))
                return None
    diags.append(error("SD601", span, f"cannot find {name}.py (looked in "
                       + ", ".join(str(d) for d in search_dirs) + ")"))
    return None


class Library:
    """A loaded library (or program): functions with signatures and doc-strings, callable."""

    def __init__(self, built: BuildResult, filename: str, limits: Limits):
        self.filename = filename
        self.source = built.source
        self.module = built.module
        self.limits = limits
        self.diagnostics: tuple[Diagnostic, ...] = tuple(built.diagnostics)
        g = _base_globals(self.module)
        for name, lib in built.imported.items():
            for mod, names, _ in self.module.library_imports:
                if mod == name:
                    for n in names:
                        g[n] = lib.state.globals[n]
        self.python = built.python or set()
        self.engine = "compiled"      # or "interpreter": the reference path (differential tests)
        self._loaded: Optional[ModuleSnapshot] = None   # see _snapshot
        self._plans: dict = {}        # function name -> shapedsl.backends.compiled.callplan.CallPlan or None
        self._trace_names: dict = {}  # function name -> (frame name, parameter names): sampling.py
        self.search_dirs = built.search_dirs
        self.state = Interpreter(limits).init_module(self.module, g)
        self.functions: dict[str, FunctionInfo] = {}
        self.types = infer_module(self.module)   # one type inference pass (shapedsl.analysis.typeinfer)
        self.state.types = self.types
        extra: list[Diagnostic] = []
        for name, defn in self.module.functions.items():
            fn = self.state.globals[name]
            info = _function_info(defn, fn, self.module, extra)
            if name in self.python:
                info = dataclasses.replace(info, tier=tiers.PYTHON)
            else:                              # the interface contract, on the typed IR
                found = contract.function_diagnostics(defn, self.types)
                rejected = tuple(d for d in found if d.code in contract.REJECTING_CODES)
                if rejected:
                    info = dataclasses.replace(info, kind="rejected", rejected=rejected)
                extra += found
            self.functions[name] = info
        self.diagnostics += tuple(extra)
        self._snapshot()          # the state every call (and Valid options entry) starts from

    def __repr__(self) -> str:
        return f"<shapedsl.Library {self.filename}: {', '.join(self.functions)}>"

    @property
    def library_functions(self) -> dict[str, FunctionInfo]:
        return {n: f for n, f in self.functions.items() if f.kind == "library"}

    def call_raw(self, name: str, *args, seed: Optional[int] = 0, limits: Optional[Limits] = None, **kwargs):
        """Call any function; returns whatever it returns (copied in, not validated)."""
        if name not in self.functions:
            raise ShapeDSLError(f"{self.filename} has no function '{name}'"
                                + (f" (it has: {', '.join(self.functions)})" if self.functions else ""))
        if self.functions[name].rejected:
            raise CompileError.from_diagnostics(list(self.functions[name].rejected))
        limits = limits or self.limits
        if name in self.python or limits.isolate:
            if self.functions[name].kind not in ("library", "sampler", "program"):
                raise ShapeDSLError(f"{name}() runs in the worker process, which returns parts only")
            return client.call(tiers.PYTHON if name in self.python else tiers.SUBSET, self.source,
                               self.filename, name, [copy_in(a) for a in args],
                               {k: copy_in(v) for k, v in kwargs.items()}, 0 if seed is None else seed,
                               limits, self.search_dirs)
        return copy_out(self._run(name, args, kwargs, seed, limits, None), f"{name}()")

    def _run(self, name: str, args, kwargs, seed, limits: Limits, trace: Optional[list]):
        fn = self.state.globals[name]
        interp = (CompiledRuntime if self.engine == "compiled" else Interpreter)(limits, seed=seed)
        interp.trace = trace
        saved = self._snapshot()
        try:
            return interp.run(fn, [copy_in(a) for a in args], {k: copy_in(v) for k, v in kwargs.items()}, name)
        finally:
            self._restore(saved)       # every call starts from the module as it was loaded

    def call_traced(self, name: str, cf=None, *args, seed: Optional[int] = 0, limits: Optional[Limits] = None,
                    **kwargs):
        """Like :meth:`call`, and also the library calls it made: ``(parts, calls)``, where
        ``calls`` is a tuple of :class:`shapedsl.sampling.Call` (outermost library calls only)."""
        info = self.functions.get(name)
        if info is None or info.rejected:
            return self.call_raw(name)  # raises the "no function" or the contract error
        limits = limits or self.limits
        if name in self.python or limits.isolate:
            raise ShapeDSLError(f"{name}() runs in the worker process, which cannot trace its calls")
        trace: list = []
        result = self._run_fast(name, cf, args, kwargs, seed, limits, trace)
        if result is DECLINED:
            call_args = [to_frame(cf)] + list(args) if cf is not None else list(args)
            result = self._run(name, call_args, kwargs, seed, limits, trace)
        if not plain_parts(result, limits.parts):
            result = validate_parts(copy_out(result, f"{name}()"), f"{name}()", info.span, limits)
        return result, calls_from_trace(self, trace)

    def _plan(self, name: str):
        plan = self._plans.get(name, _NO_PLAN)
        if plan is _NO_PLAN:
            info = self.functions.get(name)    # a rejected function has no fast lane: its call raises
            plan = self._plans[name] = make_plan(self, name) if info is not None and not info.rejected else None
        return plan

    def _run_fast(self, name: str, cf, args, kwargs, seed, limits: Limits, trace=None):
        """The result from the fast lane (:mod:`shapedsl.backends.compiled.callplan`), or ``DECLINED`` when this
        call takes the general path."""
        plan = self._plans.get(name, _NO_PLAN)
        if plan is _NO_PLAN:
            plan = self._plan(name)
        if plan is None or self.engine != "compiled" or limits.isolate:
            return DECLINED
        return plan.call(cf, args, kwargs, seed, limits, trace)

    def batch(self, name: str, frames, paramsets: Optional[list] = None, limits: Optional[Limits] = None,
              backend: str = "auto"):
        """Run library function ``name`` on every frame (an (n, 6) array: width, height, depth,
        x, y, z) with every parameter set (dicts; missing parameters take their defaults):
        a :class:`shapedsl.batch.Batch` of NumPy arrays (parts, offsets, ok) in frame-major
        order, equal to calling :meth:`call` on each, on the best available backend."""
        # shapedsl.batch imports numpy: loaded on first use, so `import shapedsl` (the CLI, every
        # sandbox worker start) stays without it
        from shapedsl.batch import run_batch
        return run_batch(self, name, frames, paramsets, limits, backend)

    def sample(self, n: int, seed: int = 0, sampler: str = "sample_shape", frame=None, backend: str = "auto"):
        """Yield ``n`` executed programs of ``sampler`` (:class:`shapedsl.sampling.SampledProgram`):
        seeds ``seed, seed + 1, ...``; seeds whose run raises are skipped.  ``backend``: "auto",
        "numba" (the sampler jitted, CPython's random bit for bit) or "reference"; every backend
        yields the same programs (:class:`shapedsl.sampling.Samples`)."""
        return sample(self, n, seed=seed, sampler=sampler, frame=None if frame is None else to_frame(frame),
                      backend=backend)

    def _snapshot(self) -> ModuleSnapshot:
        """The module state as loaded (taken before the first call can change it): this
        module's globals, those of the modules its functions come from (imports, the prelude),
        and every function's defaults, the whole value graph of each."""
        if self._loaded is None:
            fns = [f for f in self.state.globals.values() if isinstance(f, UserFunction)]
            spaces = {id(g): g for g in [self.state.globals] + [f.module.globals for f in fns]}
            self._loaded = ModuleSnapshot(list(spaces.values()), fns, self.limits.value_depth)
        return self._loaded

    def _restore(self, saved: ModuleSnapshot) -> None:
        saved.restore()

    def call(self, name: str, cf=None, *args, seed: Optional[int] = 0, limits: Optional[Limits] = None,
             **kwargs) -> list[Part]:
        """Call a library function or sampler on a frame; returns validated parts.

        ``seed`` seeds this call's own ``random`` generator: ``random`` then behaves exactly as
        after ``random.seed(seed)`` in CPython.  Host ``random`` state is never touched.
        """
        if limits is None:
            limits = self.limits
        plan = self._plans.get(name, _NO_PLAN)     # _run_fast, inlined: this is the hot path
        if plan is _NO_PLAN:
            plan = self._plan(name)
        if plan is not None and self.engine == "compiled" and not limits.isolate:
            result = plan.call(cf, args, kwargs, seed, limits)
        else:
            result = DECLINED
        if result is not DECLINED:
            if plain_parts(result, limits.parts):
                return result     # a fresh list of immutable parts: nothing to copy
            return validate_parts(copy_out(result, f"{name}()"), f"{name}()", self.functions[name].span, limits)
        info = self.functions.get(name)
        if info is None or info.rejected:
            return self.call_raw(name)  # raises the "no function" or the contract error
        call_args = list(args)
        if cf is not None:
            call_args.insert(0, to_frame(cf))
        if info.kind == "library":        # the typed signature, before any library code runs
            from shapedsl.runtime.arguments import check_arguments
            check_arguments(info, call_args[1:], kwargs)
        if name in self.python or limits.isolate:
            result = self.call_raw(name, *call_args, seed=seed, limits=limits, **kwargs)
        else:
            result = self._run(name, call_args, kwargs, seed, limits, None)
            if plain_parts(result, limits.parts):
                return list(result)       # parts are immutable: nothing to copy, nothing else to check
            result = copy_out(result, f"{name}()")
        return validate_parts(result, f"{name}()", info.span, limits)

    def valid_options(self, name: str, **params) -> Optional[list[int]]:
        """Evaluate a function's documented Valid options for these parameter values."""
        info = self.functions[name]
        if info.valid_options_ir is None:
            return None
        values = {p.name: p.default for p in info.signature.params if p.has_default}
        values.update(params)
        # like a call: under the limits, and the module as loaded afterwards (an entry that
        # appends to a module list must not change later calls)
        saved = self._snapshot()
        interp = Interpreter(self.limits)
        try:
            return [interp.evaluate(e, values, self.state.globals, f"{name} Valid options")
                    for e in info.valid_options_ir]
        finally:
            self._restore(saved)


def _function_info(defn: ir.FunctionDef, fn: UserFunction, module: ir.Module, diags: list) -> FunctionInfo:
    doc = parse_docstring(defn.docstring, defn.doc_line) if defn.docstring else None
    defaults = iter(fn.defaults)
    n_required = len(defn.params) - len(fn.defaults)
    params = []
    for i, p in enumerate(defn.params):
        default = next(defaults) if i >= n_required else NO_DEFAULT
        outside = default is ir.UNKNOWN_DEFAULT
        if outside:
            default = NO_DEFAULT
        pdoc = doc.params.get(p.name) if doc else None
        params.append(ParamInfo(p.name, p.type, p.annotation, default,
                                pdoc.options if pdoc and p.type is T.STR else (),
                                pdoc.range if pdoc else None, pdoc.text if pdoc else None, outside))
    vo_ir = None
    if doc is not None and doc.valid_options is not None:
        vo_ir = _lower_valid_options(doc, defn, module, diags)
    return FunctionInfo(defn.name, defn.kind, Signature(tuple(params), defn.returns), doc,
                        defn.name_span, defn, vo_ir)


def _lower_valid_options(doc: DocString, defn: ir.FunctionDef, module: ir.Module, diags: list):
    out = []
    for text, line in doc.valid_options:
        src_line = module.source.split("\n")[line - 1] if 0 < line <= module.source.count("\n") + 1 else ""
        col = max(1, src_line.find(text) + 1) if text in src_line else len(src_line) - len(src_line.lstrip()) + 1
        span = Span(module.filename, line, col, line, col + len(text))
        try:
            tree = parse_text(text + "\n", module.filename, start="eval_input")
            check_tree_shape(tree, module.filename)
            low = Lowerer(module.filename, text)
            low.globals = set(module.functions) | {c.targets[0].id for c in module.constants
                                                   if isinstance(c.targets[0], ir.Name)}
            low.scopes.append(_Scope({p.name for p in defn.params}, True, qualname=defn.name))
            low.offset = (line, col)
            expr = low.testlist(tree.children[0])
            if any(d.is_error for d in low.diags):       # e.g. a name that is not defined
                raise _Fatal()
        except (CompileError, _Fatal, RecursionError) as exc:
            msgs = [d.message for d in getattr(exc, "diagnostics", ())] + [d.message for d in low.diags] \
                if isinstance(exc, _Fatal) else [d.message for d in exc.diagnostics]
            diags.append(error("SD405", span, f"Valid options entry {text!r} of {defn.name} is not an expression"
                               + (f": {msgs[0]}" if msgs else "")))
            return None
        out.append(expr)
    return tuple(out)


def compile_library(source: bytes | str, filename: str = "<library>", limits: Limits = DEFAULT_LIMITS,
                    search_dirs: tuple = (), allow_python: bool = False) -> Library:
    """Compile library source; raises CompileError if it has errors (warnings are kept).

    With ``allow_python``, functions outside the subset run in the RestrictedPython tier."""
    built = build_module(source, filename, limits, tuple(Path(d) for d in search_dirs))
    if allow_python:
        built = apply_python_tier(built)
    if built.module is None or any(blocks_loading(d) for d in built.diagnostics):
        raise CompileError.from_diagnostics([d for d in built.diagnostics if blocks_loading(d)] or built.diagnostics)
    lib = Library(built, filename, limits)
    if any(blocks_loading(d) for d in lib.diagnostics):
        raise CompileError.from_diagnostics([d for d in lib.diagnostics if blocks_loading(d)])
    return lib


def read_file(path: str | os.PathLike, limits: Limits = DEFAULT_LIMITS) -> bytes:
    p = Path(path)
    try:
        with open(p, "rb") as fh:
            data = fh.read(limits.max_source_bytes + 1)
    except OSError as exc:
        raise ShapeDSLError(f"{p}: cannot read: {exc.strerror or exc}",
                            [error("SD007", Span(str(p), 1, 1), f"cannot read: {exc.strerror or exc}")]) from None
    return data


_LIB_CACHE: dict[tuple[str, float, int, Limits], Library] = {}


def load_library(path: str | os.PathLike, limits: Limits = DEFAULT_LIMITS, allow_python: bool = False) -> Library:
    """Load a library file (cached by path and modification time)."""
    p = Path(path)
    try:
        st = p.stat()
        key = (str(p.resolve()), st.st_mtime, st.st_size, limits, allow_python)
    except OSError:
        key = None
    if key is not None and key in _LIB_CACHE:
        return _LIB_CACHE[key]
    lib = compile_library(read_file(p, limits), str(path), limits, search_dirs=search_dirs_for(p),
                          allow_python=allow_python)
    if key is not None:
        _LIB_CACHE[key] = lib
    return lib


def search_dirs_for(path: Path) -> tuple[Path, ...]:
    """Where `from library import ...` looks: beside the file, then up to two parents
    (applications live in applications/<shape>/<k>.py below their interface.py)."""
    return (path.parent, path.parent.parent, path.parent.parent.parent)


class Program:
    """A shape program: ``program()`` calling library functions; ``execute()`` runs it."""

    def __init__(self, lib: Library):
        self.library = lib
        if "program" not in lib.functions:
            raise CompileError.from_diagnostics([error("SD603", Span(lib.filename, 1, 1),
                                                       "no program() function in this file")])
        self.filename = lib.filename

    def execute(self, *args, seed: Optional[int] = 0, limits: Optional[Limits] = None) -> list[Part]:
        result = self.library.call_raw("program", *args, seed=seed, limits=limits)
        return validate_parts(result, "program()", self.library.functions["program"].span)


def load_program(path: str | os.PathLike, limits: Limits = DEFAULT_LIMITS) -> Program:
    p = Path(path)
    return Program(compile_library(read_file(p, limits), str(path), limits, search_dirs=search_dirs_for(p)))


def compile_program(source: bytes | str, filename: str = "<program>", search_dirs: tuple = (),
                    limits: Limits = DEFAULT_LIMITS) -> Program:
    return Program(compile_library(source, filename, limits, search_dirs=search_dirs))
