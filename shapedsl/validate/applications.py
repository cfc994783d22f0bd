"""ShapeLib stage (d), step 1: application programs → (function, arguments, group) triplets.

An application calls library functions on ``group_parts(parts_in_shape, [i, j, ...])`` frames
(directly, or through a variable assigned once from such a call) with literal arguments.  Each
such call is one triplet.  Triplets whose group size is not among the function's Valid options
for those arguments are dropped, as in ShapeLib.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from shapedsl import ir
from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import NO_DEFAULT, Library, compile_library, read_file
from shapedsl.validate.seeddir import SeedDir


@dataclass(frozen=True)
class Triplet:
    function: str
    kwargs: tuple[tuple[str, Any], ...]     # every shape parameter, defaults filled in
    group: tuple[int, ...]                  # part indices into the seed shape
    shape_id: str
    source: str                             # application file
    line: int

    @property
    def params(self) -> dict:
        return dict(self.kwargs)


@dataclass
class Extraction:
    triplets: list[Triplet] = field(default_factory=list)
    dropped: list[tuple[Triplet, str]] = field(default_factory=list)    # (triplet, why)
    notes: list[str] = field(default_factory=list)                      # skipped files and calls


def _const(node) -> tuple[bool, Any]:
    if isinstance(node, ir.Const):
        return True, node.value
    if isinstance(node, (ir.TupleExpr, ir.ListExpr)):
        vals = [_const(e) for e in node.elts]
        if all(ok for ok, _ in vals):
            seq = [v for _, v in vals]
            return True, tuple(seq) if isinstance(node, ir.TupleExpr) else seq
    return False, None


def _group_of(node, parts_param: str, bound: dict[str, tuple[int, ...]]) -> Optional[tuple[int, ...]]:
    if isinstance(node, ir.Name) and node.id in bound:
        return bound[node.id]
    if isinstance(node, ir.Call) and isinstance(node.func, ir.Name) and node.func.id == "group_parts" \
            and len(node.args) == 2 and isinstance(node.args[0], ir.Name) and node.args[0].id == parts_param:
        ok, idx = _const(node.args[1])
        if ok and isinstance(idx, (list, tuple)) and all(type(i) is int for i in idx):
            return tuple(idx)
    return None


def extract(seed: SeedDir, interface: Library) -> Extraction:
    out = Extraction()
    functions = interface.library_functions
    for shape_id, files in seed.applications.items():
        n_parts = len(seed.shapes[shape_id].parts)
        for path in files:
            try:
                app = compile_library(read_file(path), str(path), search_dirs=(seed.root,))
            except ShapeDSLError as exc:
                out.notes.append(f"{path}: does not compile: {exc}")
                continue
            prog = app.module.functions.get("program")
            if prog is None or not prog.params:
                out.notes.append(f"{path}: no program(parts_in_shape) function")
                continue
            parts_param = prog.params[0].name
            bound: dict[str, tuple[int, ...]] = {}
            for node in ir.walk(prog.body):
                if isinstance(node, ir.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ir.Name):
                    g = _group_of(node.value, parts_param, {})
                    if g is not None:
                        bound[node.targets[0].id] = g
            for node in ir.walk(prog.body):
                if not (isinstance(node, ir.Call) and isinstance(node.func, ir.Name) and node.func.id in functions):
                    continue
                t = _triplet(node, functions[node.func.id], parts_param, bound, shape_id, path, n_parts, out)
                if t is None:
                    continue
                try:
                    valid = interface.valid_options(t.function, **t.params)
                except ShapeDSLError as exc:
                    out.dropped.append((t, f"Valid options cannot be evaluated: {exc}"))
                    continue
                if valid is not None and len(t.group) not in valid:
                    out.dropped.append((t, f"group of {len(t.group)} parts; Valid options are {valid}"))
                else:
                    out.triplets.append(t)
    return out


def _triplet(call: ir.Call, info, parts_param, bound, shape_id, path: Path, n_parts: int, out: Extraction):
    where = f"{path}:{call.span.line}"
    params = info.signature.params
    frame_name = params[0].name
    frame_node = call.args[0] if call.args else next((k.value for k in call.keywords if k.name == frame_name), None)
    group = _group_of(frame_node, parts_param, bound) if frame_node is not None else None
    if group is None:
        out.notes.append(f"{where}: {info.name}() is not called on a group_parts(...) frame; skipped")
        return None
    if not group or any(not 0 <= i < n_parts for i in group) or len(set(group)) != len(group):
        out.notes.append(f"{where}: {info.name}() group {list(group)} is not a set of valid part indices; skipped")
        return None
    values = {p.name: p.default for p in info.signature.shape_params}
    shape_names = [p.name for p in info.signature.shape_params]
    for i, arg in enumerate(call.args[1:]):
        if i >= len(shape_names):
            out.notes.append(f"{where}: {info.name}() has too many arguments; skipped")
            return None
        ok, v = _const(arg)
        if not ok:
            out.notes.append(f"{where}: {info.name}() argument {shape_names[i]} is not a literal; skipped")
            return None
        values[shape_names[i]] = v
    for k in call.keywords:
        if k.name == frame_name:
            continue
        if k.name not in values:
            out.notes.append(f"{where}: {info.name}() has no parameter {k.name!r}; skipped")
            return None
        ok, v = _const(k.value)
        if not ok:
            out.notes.append(f"{where}: {info.name}() argument {k.name} is not a literal; skipped")
            return None
        values[k.name] = v
    missing = [n for n in shape_names if values[n] is NO_DEFAULT]
    if missing:
        out.notes.append(f"{where}: {info.name}() is missing {', '.join(missing)}; skipped")
        return None
    return Triplet(info.name, tuple((n, values[n]) for n in shape_names), tuple(group), shape_id,
                   str(path), call.span.line)
