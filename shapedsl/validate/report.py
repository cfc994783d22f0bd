"""Validation outputs: ``report.json``, the validated ``library.py``, seed programs, the terminal
table.  Every file is written atomically (temporary file in the same directory, then
``os.replace``), so an interrupted run never leaves a half-written result behind."""
from __future__ import annotations

import hashlib
import io
import json
import tokenize
from pathlib import Path
from typing import Any

from shapedsl import __version__
from shapedsl import atomic
from shapedsl.validate.pipeline import MAKE_PART_TOKENS, ValidationResult

REPORT_VERSION = 1




def inputs_digest(seed_root: Path, options: Any) -> str:
    """Hash of everything a validation run reads: reuse the result when it is unchanged."""
    h = hashlib.sha256(f"shapedsl {__version__} report {REPORT_VERSION} {options!r}".encode())
    for p in sorted(seed_root.rglob("*")):
        if p.is_file() and p.suffix in (".py", ".json", ".md") and "__pycache__" not in p.parts:
            h.update(str(p.relative_to(seed_root)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()


def _r(v: float | None, nd: int = 6):
    return None if v is None else round(float(v), nd)


def report_json(res: ValidationResult) -> dict:
    functions = {}
    for name, fr in res.functions.items():
        impls = {}
        for i in fr.impls:
            impls[i.name] = {
                "path": i.path, "compiled": i.compiled, "backend": i.backend, "note": i.reason,
                "groups_valid": i.groups_valid, "shapes_valid": i.shapes_valid(fr.groups),
                "best_errors": [_r(e) for e in i.best_errors], "error": _r(i.error),
                "seconds": _r(i.seconds, 3),
            }
        functions[name] = {"validated": fr.validated, "chosen": fr.chosen, "groups": len(fr.groups),
                           "parameter_sets": fr.n_paramsets, "implementations": impls}
    shapes = {}
    for sid, prog in res.programs.items():
        shapes[sid] = {"objective": _r(prog.objective, 4), "valid_fn_apps": len(prog.calls),
                       "uncovered_parts": len(prog.leftovers),
                       "functions": [c[0] for c in prog.calls]}
    n = max(1, len(shapes))
    summary = {
        "obj": _r(sum(s["objective"] for s in shapes.values()) / n, 4),
        "valid_fn_apps_per_shape": _r(sum(s["valid_fn_apps"] for s in shapes.values()) / n, 4),
        "uncovered_parts_per_shape": _r(sum(s["uncovered_parts"] for s in shapes.values()) / n, 4),
        "functions_validated": sum(f["validated"] for f in functions.values()),
        "functions": len(functions),
        "triplets": len(res.extraction.triplets),
        "triplets_dropped": len(res.extraction.dropped),
        "shape_files_skipped": len(res.seed.skipped),
        "seconds": _r(res.seconds, 3),
    }
    return {"shapedsl_validate": REPORT_VERSION, "seed": str(res.seed.root),
            "options": {k: getattr(res.options, k) for k in res.options.__dataclass_fields__},
            "functions": functions, "shapes": shapes, "summary": summary,
            "skipped": res.seed.skipped[:200],
            "notes": res.extraction.notes[:200],
            "dropped": [{"function": t.function, "shape": t.shape_id, "group": list(t.group),
                         "file": t.source, "line": t.line, "why": why} for t, why in res.extraction.dropped[:500]]}


#: ``shapedsl validate``'s exit code when a seed shape file could not be read and was skipped
#: (the other shapes were validated).
EXIT_SKIPPED = 1


def exit_code(report: dict) -> int:
    """0, or :data:`EXIT_SKIPPED` when the run skipped a seed shape file."""
    return EXIT_SKIPPED if report.get("skipped") else 0


def console_notes(report: dict, limit: int = 20) -> list[str]:
    """The lines to show on the console besides the table: skipped shape files, then notes
    (applications that do not compile, with the reason; calls skipped, with why), at most
    ``limit`` of each kind and a pointer to report.json for the rest."""
    lines = []
    for what, items in (("skipped", report.get("skipped", [])), ("note", report.get("notes", []))):
        for item in items[:limit]:
            lines.append(f"{what}: {item}")
        if len(items) > limit:
            lines.append(f"{what}: ... and {len(items) - limit} more in report.json")
    return lines


def table(report: dict) -> str:
    rows = [("function", "validated", "chosen", "groups", "params", "impl: valid groups/shapes, error, backend")]
    for name, f in report["functions"].items():
        cells = []
        for k, i in f["implementations"].items():
            if not i["compiled"]:
                cells.append(f"{k}: does not compile")
            else:
                err = "-" if i["error"] is None else f"{i['error']:.3f}"
                cells.append(f"{k}: {i['groups_valid']}/{i['shapes_valid']} {err} {i['backend'] or '-'}")
        rows.append((name, "yes" if f["validated"] else "no", f["chosen"] or "-", str(f["groups"]),
                     str(f["parameter_sets"]), "; ".join(cells)))
    widths = [max(len(r[c]) for r in rows) for c in range(5)]
    lines = ["  ".join(r[c].ljust(widths[c]) for c in range(5)) + "  " + r[5] for r in rows]
    lines.insert(1, "-" * min(120, len(lines[0])))
    s = report["summary"]
    lines.append("")
    lines.append(f"{s['functions_validated']}/{s['functions']} functions validated; per shape: objective "
                 f"{s['obj']}, {s['valid_fn_apps_per_shape']} function applications, "
                 f"{s['uncovered_parts_per_shape']} uncovered parts; {s['triplets']} triplets "
                 f"({s['triplets_dropped']} dropped); {s['seconds']} s")
    return "\n".join(lines)


# ----------------------------------------------------------------- the validated library
_HEADER = '"""Validated library written by `shapedsl validate` from {seed}.\n\nEach function is the implementation proposal that reproduced the most seed groups.\n"""\nfrom typing import List\nimport math\nimport random\n'


def _rename(source: str, mapping: dict[str, str]) -> str:
    """Rename identifiers token by token (never inside strings or comments)."""
    out = []
    for tok in tokenize.generate_tokens(io.StringIO(source).readline):
        if tok.type == tokenize.NAME and tok.string in mapping:
            tok = tok._replace(string=mapping[tok.string])
        out.append(tok)
    return tokenize.untokenize(out)


def library_source(res: ValidationResult) -> str:
    from shapedsl.library import compile_library, read_file
    chunks = [_HEADER.format(seed=res.seed.root)]
    for name, fr in res.functions.items():
        if not fr.validated or fr.chosen is None:
            continue
        impl = fr.impl(fr.chosen)
        src = read_file(impl.path).decode("utf-8")
        lib = compile_library(src, impl.path)
        # helpers and constants get a per-function prefix so proposals cannot collide
        others = [n for n in list(lib.functions) + [c.targets[0].id for c in lib.module.constants
                                                     if hasattr(c.targets[0], "id")] if n != name]
        mapping = {n: f"_{name}__{n.lstrip('_')}" for n in others}
        body = _rename(src, mapping)
        kept = [line for line in body.splitlines()
                if not line.startswith(("from typing import", "import math", "import random"))]
        chunks.append(f"\n# --- {name}: implementation {fr.chosen} ({Path(impl.path).name})\n" + "\n".join(kept).strip() + "\n")
    return "\n".join(chunks)


def program_source(res: ValidationResult, shape_id: str) -> str:
    prog = res.programs[shape_id]
    shape = res.seed.shapes[shape_id]
    lines = ['"""Seed program for {} written by `shapedsl validate` (objective {:.3f})."""'.format(shape_id, prog.objective),
             "from library import *", "", "", "def program() -> List[Part]:", "    parts = []"]
    for fname, params, group, frame, err in prog.calls:
        args = ", ".join(f"{k}={_lit(v)}" for k, v in params.items())
        cf = ", ".join(_lit(round(v, 6)) for v in frame)
        lines.append(f"    # parts {list(group)}, corner error {err:.4f}")
        lines.append(f"    parts += {fname}(CoordFrame({cf}){', ' + args if args else ''})")
    for i in prog.leftovers:
        p = shape.parts[i]
        vals = ", ".join(_lit(round(v, 6)) for v in p.as_tuple())
        lines.append(f"    parts.append(make_part({p.name!r}, {vals}))")
    lines.append("    return parts")
    return "\n".join(lines) + "\n"


def _lit(v) -> str:
    if isinstance(v, float):          # numpy floats too: print the plain value
        return repr(round(float(v), 6))
    return repr(v)


def picture(sid: str, seed_parts: list, out: Path) -> str | None:
    """``out/pictures/<sid>.png``: the seed shape's parts beside what its written seed program
    returns, by function; a note when it cannot be drawn, else None."""
    from shapedsl.diagnostics import ShapeDSLError
    from shapedsl.geometry.render import render
    from shapedsl.library import load_program
    try:
        parts = load_program(out / "programs" / f"{sid}.py").execute()
        render(list(seed_parts), out / "pictures" / f"{sid}.png", by="function",
               compare=parts, titles=(f"seed {sid}", "seed program"), size=320)
    except (ShapeDSLError, ImportError) as exc:
        return f"no picture for {sid}: {exc}"
    return None


def _picture(args) -> str | None:
    return picture(*args)


def write_pictures(res: ValidationResult, out: Path, map_=map) -> list[str]:
    """One PNG per seed shape (:func:`picture`); ``map_``: a pool's map to draw them in parallel."""
    try:
        import shapedsl.geometry.render  # noqa: F401
    except ImportError as exc:      # the geometry extra is not installed
        return [f"no pictures: {exc}"]
    (out / "pictures").mkdir(parents=True, exist_ok=True)
    jobs = [(sid, list(res.seed.shapes[sid].parts), out) for sid in res.programs]
    return [note for note in map_(_picture, jobs) if note]


def write_outputs(res: ValidationResult, out: Path, digest: str, pictures: bool = True, map_=map) -> dict:
    rep = report_json(res)
    rep["inputs_digest"] = digest
    atomic.write_atomic(out / "library.py", library_source(res), make_dirs=True)
    for sid in res.programs:
        atomic.write_atomic(out / "programs" / f"{sid}.py", program_source(res, sid), make_dirs=True)
    if pictures:
        rep["notes"] += write_pictures(res, out, map_)
    atomic.write_atomic(out / "report.json", json.dumps(rep, indent=1) + "\n", make_dirs=True)
    return rep


__all__ = ["EXIT_SKIPPED", "MAKE_PART_TOKENS", "console_notes", "exit_code", "inputs_digest", "library_source", "program_source", "report_json",
           "table", "write_outputs"]
