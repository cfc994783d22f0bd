"""ShapeLib stage (d): geometric validation of proposed implementations against seed shapes.

1. applications → (function, arguments, group) triplets, filtered by Valid options;
2. per function, the expanded parameter set;
3. every implementation × every group frame × every parameter set, matched against the
   group's parts by corner distance (``metric``);
4. per group the best error of each implementation; per function the implementation that is
   best on the most groups; the function is validated when that implementation is valid on at
   least ``min_shapes`` distinct seed shapes;
5. seed programs: validated applications chosen greedily by objective cost per explained part,
   leftover parts as ``make_part`` calls.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from shapedsl.boxes import envelope, from_bounds
from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import Library, compile_library, load_library, read_file
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.validate import executors, metric
from shapedsl.validate.applications import Extraction, Triplet, extract
from shapedsl.validate.paramsets import expand
from shapedsl.validate.seeddir import SeedDir, load_seed_dir


@dataclass(frozen=True)
class Options:
    max_params: int = 10_000        # cap on the expanded parameter set per function
    gap: float = 0.025              # minimum gap when merging proposed float values
    threshold: float = 0.25         # largest corner distance of a valid match (unit-sphere frame)
    min_shapes: int = 2             # a function validates on at least this many seed shapes
    fast: bool = True               # jitted executors where the IR allows and compiling pays
    compile_threshold: Optional[int] = None   # compile an uncached executor only for this many
                                    # executions (None: the cost model, shapedsl.backends.cost; 0: always)
    allow_python: bool = False      # proposals outside the subset run under RestrictedPython
    seed: int = 0                   # for subsampling parameter sets
    token_weight: float = 1.0       # objective = tokens * token_weight + error_weight * error
    error_weight: float = 10.0


@dataclass
class Group:
    shape_id: str
    indices: tuple[int, ...]
    frame: tuple[float, ...]        # (w, h, d, x, y, z)
    target: np.ndarray              # (n, 6) box array (shapedsl.boxes layout)


@dataclass
class ImplResult:
    name: str                       # "0", "1", ...
    path: str
    compiled: bool
    reason: Optional[str] = None    # compile error, or why the fast path was not taken
    backend: Optional[str] = None   # "fast" | "reference"
    best_errors: list[Optional[float]] = field(default_factory=list)    # per group (None: no valid match)
    best_params: list[Optional[dict]] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def groups_valid(self) -> int:
        return sum(e is not None for e in self.best_errors)

    def shapes_valid(self, groups: list[Group]) -> int:
        return len({g.shape_id for g, e in zip(groups, self.best_errors) if e is not None})

    @property
    def error(self) -> Optional[float]:
        valid = [e for e in self.best_errors if e is not None]
        return sum(valid) / len(valid) if valid else None


@dataclass
class FunctionResult:
    name: str
    groups: list[Group]
    n_paramsets: int
    impls: list[ImplResult]
    chosen: Optional[str] = None
    validated: bool = False
    triplets: list[Triplet] = field(default_factory=list)

    def impl(self, name: str) -> ImplResult:
        return next(i for i in self.impls if i.name == name)


@dataclass
class ShapeProgram:
    shape_id: str
    calls: list[tuple[str, dict, tuple[int, ...], tuple[float, ...], float]]   # fn, params, group, frame, error
    leftovers: list[int]
    objective: float


@dataclass
class ValidationResult:
    seed: SeedDir
    options: Options
    extraction: Extraction
    functions: dict[str, FunctionResult]
    programs: dict[str, ShapeProgram]
    seconds: float = 0.0


def _group_frame(rows: np.ndarray) -> tuple[float, ...]:
    """The bounding frame of a group's boxes, as one row."""
    return tuple(from_bounds(*envelope(rows))[0].tolist())


@dataclass
class FunctionPlan:
    """What every implementation of one function runs on: its groups' frames and the expanded
    parameter sets (made once per function; :func:`validate_impl` runs one implementation)."""
    result: FunctionResult          # groups and counts; impls filled in by validate_impl
    frames: np.ndarray              # (groups, 6)
    paramsets: list[dict]
    paths: list[Path]

    @property
    def executions(self) -> int:
        return len(self.frames) * len(self.paramsets)


def plan_function(interface: Library, name: str, seed: SeedDir, triplets: list[Triplet],
                  options: Options) -> FunctionPlan:
    info = interface.functions[name]
    groups: list[Group] = []
    index: dict[tuple, int] = {}
    for t in triplets:
        key = (t.shape_id, t.group)
        if key not in index:
            index[key] = len(groups)
            boxes = seed.shapes[t.shape_id].boxes[list(t.group)]
            groups.append(Group(t.shape_id, t.group, _group_frame(boxes), boxes))
    paramsets = expand(info, [t.params for t in triplets], options.gap, options.max_params, options.seed)
    result = FunctionResult(name, groups, len(paramsets), [], triplets=list(triplets))
    frames = np.array([g.frame for g in groups], dtype=np.float64).reshape(-1, 6)
    return FunctionPlan(result, frames, paramsets, list(seed.implementations.get(name, [])))


def validate_impl(plan: FunctionPlan, path: Path, options: Options, limits: Limits = DEFAULT_LIMITS) -> ImplResult:
    """One implementation on every group frame x every parameter set, matched per group."""
    name, groups, paramsets = plan.result.name, plan.result.groups, plan.paramsets
    start = time.perf_counter()
    ir_ = ImplResult(path.stem, str(path), False)
    try:
        lib = compile_library(read_file(path), str(path), limits, allow_python=options.allow_python)
    except ShapeDSLError as exc:
        ir_.reason = f"does not compile: {exc}"
        return ir_
    if name not in lib.functions or lib.functions[name].kind != "library":
        ir_.reason = f"does not define library function {name}()"
        return ir_
    ir_.compiled = True
    if not groups or not paramsets:
        return ir_
    ex = executors.run(lib, name, plan.frames, paramsets, options.fast, limits, options.compile_threshold)
    ir_.backend, ir_.reason = ex.path, ex.reason
    n = len(paramsets)
    for g_i, g in enumerate(groups):
        lo, hi = g_i * n, (g_i + 1) * n
        offs = ex.offsets[lo:hi + 1]
        errors = _match(ex.parts, offs, ex.ok[lo:hi], g.target, options)
        k = int(np.argmin(errors))
        if math.isfinite(errors[k]):
            ir_.best_errors.append(float(errors[k]))
            ir_.best_params.append(paramsets[k])
        else:
            ir_.best_errors.append(None)
            ir_.best_params.append(None)
    ir_.seconds = time.perf_counter() - start
    return ir_


def finish_function(plan: FunctionPlan, impls: list[ImplResult], options: Options) -> FunctionResult:
    """The function's result from its implementations' (in the order of ``plan.paths``)."""
    plan.result.impls = list(impls)
    _choose(plan.result, options)
    return plan.result


def validate_function(interface: Library, name: str, seed: SeedDir, triplets: list[Triplet],
                      options: Options, limits: Limits = DEFAULT_LIMITS) -> FunctionResult:
    plan = plan_function(interface, name, seed, triplets, options)
    return finish_function(plan, [validate_impl(plan, p, options, limits) for p in plan.paths], options)


def _match(parts, offsets, ok, target, options: Options) -> np.ndarray:
    """Errors of executions ``parts[offsets[k]:offsets[k+1]]`` against one target group."""
    if options.fast:
        if options.compile_threshold != 0:       # the cost model picks kernel or Python floats
            return metric.match_batch_auto(parts, offsets, ok, target, options.threshold)
        try:
            return metric.match_batch(parts, offsets, ok, target, options.threshold)
        except ImportError:
            return metric.match_batch_python(parts, offsets, ok, target, options.threshold)
    out = np.full(len(ok), np.inf)
    for k in range(len(ok)):
        if ok[k]:
            out[k] = metric.match_reference(parts[offsets[k]:offsets[k + 1]], target, options.threshold)
    return out


def _choose(result: FunctionResult, options: Options) -> None:
    wins = {i.name: 0 for i in result.impls}
    for g in range(len(result.groups)):
        best, who = math.inf, None
        for impl in result.impls:
            if impl.compiled and g < len(impl.best_errors) and impl.best_errors[g] is not None \
                    and impl.best_errors[g] < best:
                best, who = impl.best_errors[g], impl.name
        if who is not None:
            wins[who] += 1
    candidates = [i for i in result.impls if i.compiled and i.groups_valid]
    if not candidates:
        return
    chosen = min(candidates, key=lambda i: (-wins[i.name], -i.groups_valid, i.error or 0.0, int(i.name)))
    result.chosen = chosen.name
    result.validated = chosen.shapes_valid(result.groups) >= options.min_shapes


def call_tokens(params: dict) -> int:
    """Program tokens of one call: the function, its frame, and one per argument."""
    return 2 + len(params)


MAKE_PART_TOKENS = 8   # make_part(label, w, h, d, x, y, z)


def seed_programs(seed: SeedDir, functions: dict[str, FunctionResult], options: Options) -> dict[str, ShapeProgram]:
    out = {}
    for shape_id, shape in seed.shapes.items():
        cands = []
        for fr in functions.values():
            if not fr.validated or fr.chosen is None:
                continue
            impl = fr.impl(fr.chosen)
            for g_i, g in enumerate(fr.groups):
                err = impl.best_errors[g_i]
                if g.shape_id != shape_id or err is None:
                    continue
                params = impl.best_params[g_i]
                cost = options.token_weight * call_tokens(params) + options.error_weight * err
                cands.append((cost / len(g.indices), fr.name, params, g, err, cost))
        cands.sort(key=lambda c: (c[0], c[1], c[3].indices))
        covered: set[int] = set()
        calls, objective = [], 0.0
        for _, fname, params, g, err, cost in cands:
            if covered.isdisjoint(g.indices):
                covered.update(g.indices)
                calls.append((fname, params, g.indices, g.frame, err))
                objective += cost
        leftovers = [i for i in range(len(shape.parts)) if i not in covered]
        objective += options.token_weight * MAKE_PART_TOKENS * len(leftovers)
        out[shape_id] = ShapeProgram(shape_id, calls, leftovers, objective)
    return out


def validate(seed_dir: str | Path, options: Options = Options(), limits: Limits = DEFAULT_LIMITS,
             progress: Optional[Callable[[str], None]] = None) -> ValidationResult:
    start = time.perf_counter()
    seed = load_seed_dir(seed_dir)
    interface = load_library(seed.interface_path, limits)
    extraction = extract(seed, interface)
    functions = {}
    for name in interface.library_functions:
        if progress:
            progress(name)
        triplets = [t for t in extraction.triplets if t.function == name]
        functions[name] = validate_function(interface, name, seed, triplets, options, limits)
    programs = seed_programs(seed, functions, options)
    return ValidationResult(seed, options, extraction, functions, programs, time.perf_counter() - start)
