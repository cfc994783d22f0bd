"""The outputs of ``shapedsl eval``: ``report.json`` (per category means with 95% bootstrap
intervals, for the model and each baseline, beside the paper's published numbers),
``table.md`` (the paper's Table 1 layout, and Table 3's voxel row), ``shapes.csv`` (one row per
system and shape) and the contact sheets.  Every file is written atomically."""
from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import TYPE_CHECKING, Optional, Sequence

import numpy as np

from shapedsl.atomic import write_atomic
from shapedsl.evaluate.sheets import write_sheets

if TYPE_CHECKING:  # pragma: no cover
    from shapedsl.evaluate.records import EvalRun

REPORT_VERSION = 1
BOOTSTRAP = 1000

#: report key -> per-shape row field, in the paper's column order.
METRICS = {
    "fns_per_shape": "fns", "fns_per_shape_no_make_part": "fns_no_make_part", "prog_dof": "dof",
    "precision": "precision", "recall": "recall", "f1": "f1",
    "fscore": "fscore", "chamfer": "chamfer", "voxel_iou": "voxel_iou",
}

#: The ShapeLib paper's published numbers (Jones et al. 2025): Table 1, ShapeLib row (PartNet
#: validation shapes), and Table 3, voxel input -> program IoU on chairs.
PAPER = {
    "table1": {"fns_per_shape": 9.6, "fns_per_lib": 5.6, "prog_dof": 47.8, "precision": 50.0,
               "recall": 30.0, "f1": 36.0, "fscore": 54.0, "voxel_iou": 50.0},
    "table3": {"chair": {"voxels": {"voxel_iou": 62.2}}},
}

CSV_FIELDS = ("system", "category", "id", "parts", "fns", "fns_no_make_part", "dof", "precision", "recall", "f1",
              "labelled_parts", "correct_parts", "fscore", "chamfer", "voxel_iou", "objective", "seconds", "error")


def bootstrap_ci(values: Sequence[float], n: int = BOOTSTRAP, seed: int = 0) -> Optional[list[float]]:
    """The 95% percentile bootstrap interval of the mean (``n`` resamples of the shapes, seeded);
    None for no values."""
    v = np.asarray([x for x in values if x is not None], dtype=np.float64)
    if not len(v):
        return None
    rng = np.random.default_rng(seed)
    means = v[rng.integers(0, len(v), size=(n, len(v)))].mean(axis=1)
    lo, hi = np.percentile(means, [2.5, 97.5])
    return [round(float(lo), 4), round(float(hi), 4)]


def _mean(values: Sequence[Optional[float]]) -> Optional[float]:
    v = [x for x in values if x is not None]
    return round(float(np.mean(v)), 4) if v else None


def summarise(rows: Sequence[dict], fns_per_lib: int) -> dict:
    """One category of one system: the mean of each metric over its shapes (a metric a shape
    has no value for, such as precision with no labelled part, is left out for that shape),
    its 95% interval, and counts."""
    out: dict = {"shapes": len(rows), "fns_per_lib": fns_per_lib}
    ci: dict = {}
    for key, col in METRICS.items():
        vals = [r.get(col) for r in rows]
        out[key] = _mean(vals)
        ci[key] = bootstrap_ci(vals)
    out["ci95"] = ci
    out["failures"] = sum(1 for r in rows if r.get("error"))
    out["shapes_with_precision"] = sum(1 for r in rows if r.get("precision") is not None)
    out["seconds_per_shape"] = _mean([r.get("seconds") for r in rows])
    return out


def _by_category(rows: Sequence[dict], system: str) -> dict[str, list[dict]]:
    out: dict[str, list[dict]] = {}
    for r in rows:
        if r["system"] == system:
            out.setdefault(r["category"], []).append(r)
    return out


def build_report(run: "EvalRun") -> dict:
    cfg = run.config
    systems = {}
    for name in run.systems:
        lib_fns = len(run.library.validated) if name == "shapedsl" else run.baseline_info.get(name, {}).get(
            "fns_per_lib", 0)
        systems[name] = {cat: summarise(rows, lib_fns) for cat, rows in _by_category(run.rows, name).items()}
    return {
        "shapedsl_eval": REPORT_VERSION,
        "library": str(run.library.root), "library_file": str(run.library.library_path),
        "validated_functions": run.library.validated,
        "model": dict(run.model_info, time_budget=cfg.time_budget, max_samples=cfg.max_samples, seed=cfg.seed)
        if cfg.model else None,
        "shapes_source": cfg.shapes, "category": cfg.category or run.library.category,
        "shapes": len(run.shapes), "excluded_seed_shapes": run.excluded, "limit": cfg.limit,
        "excluded_by": "id and PartNet group" if cfg.exclude_groups else "id",
        "categories": systems.get("shapedsl", {}),
        "baselines": {name: dict(run.baseline_info.get(name, {}), categories=systems[name])
                      for name in run.systems if name != "shapedsl"},
        "paper": PAPER,
        "votes": run.library.votes.to_json(),
        "notes": run.library.notes[:100],
        "seconds": round(run.seconds, 2),
    }


# ----------------------------------------------------------------- the markdown table
def _cell(summary: dict, key: str, nd: int = 1) -> str:
    v = summary.get(key)
    if v is None:
        return "n/a"
    ci = summary.get("ci95", {}).get(key)
    fmt = f"{{:.{nd}f}}"
    return fmt.format(v) + (f" [{fmt.format(ci[0])}, {fmt.format(ci[1])}]" if ci and ci[0] != ci[1] else "")


_COLUMNS = [("Fns/Shape", "fns_per_shape", 1), ("Fns/Shape (no make_part)", "fns_per_shape_no_make_part", 1),
            ("Fns/Lib", "fns_per_lib", 0), ("Prog DOF", "prog_dof", 1), ("Sem. P", "precision", 0),
            ("Sem. R", "recall", 0), ("Sem. F1", "f1", 0), ("F-score", "fscore", 1),
            ("Chamfer", "chamfer", 4), ("Voxel IoU", "voxel_iou", 1)]


def _baseline_label(name: str, b: dict) -> str:
    """``make-part baseline``; a baseline with its own model says which (``llm-only baseline
    (cuboids, examples/chair/llm-only/models/cuboids.pt)``)."""
    if not b.get("model"):
        return f"{name} baseline"
    return f"{name} baseline ({b.get('modality') or 'model'}, {b['model']})"


def markdown(report: dict) -> str:
    model = report.get("model") or {}
    who = (f"shapedsl ({model.get('modality') or 'model'}, {Path(str(model.get('path'))).name}, "
           f"{model.get('time_budget')} s)") if model else None
    lines = ["# shapedsl eval", "",
             f"Library `{report['library']}` ({len(report['validated_functions'])} validated functions); "
             f"{report['shapes']} held-out shapes from `{report['shapes_source']}` "
             f"({report['excluded_seed_shapes']} left out as seed shapes, by {report['excluded_by']}). "
             "Means over shapes with 95% bootstrap intervals; P/R/F1, F-score and IoU in percent; "
             "Chamfer in unit-bounding-box units. Definitions: docs/evaluation.md.", "",
             "## Table 1 layout", "",
             "| Method | Category | Shapes | " + " | ".join(c[0] for c in _COLUMNS) + " |",
             "|" + " --- |" * (len(_COLUMNS) + 3)]
    paper = report["paper"]["table1"]
    lines.append("| ShapeLib (paper, Table 1) | PartNet val | - | " + " | ".join(
        "n/a" if paper.get(k) is None else (f"{paper[k]:.{nd}f}" if k != "fns_per_lib" else f"{paper[k]:.1f}")
        for _, k, nd in _COLUMNS) + " |")
    groups = ([(who, report["categories"])] if who else []) + [
        (_baseline_label(name, b), b["categories"]) for name, b in report["baselines"].items()]
    for label, cats in groups:
        for cat, s in cats.items():
            lines.append(f"| {label} | {cat} | {s['shapes']}"
                         + (f" ({s['failures']} failed)" if s.get("failures") else "") + " | "
                         + " | ".join(_cell(s, k, nd) for _, k, nd in _COLUMNS) + " |")
    lines += ["", "## Table 3 layout (input -> program IoU)", "",
              "| Method | Input | Category | Voxel IoU | paper |", "| --- | --- | --- | --- | --- |"]
    for cat, s in (report["categories"] or {}).items():
        modality = model.get("modality") or "?"
        ref = report["paper"]["table3"].get(cat, {}).get(modality, {}).get("voxel_iou")
        lines.append(f"| {who} | {modality} | {cat} | {_cell(s, 'voxel_iou')} | {'n/a' if ref is None else ref} |")
    for name, b in report["baselines"].items():
        for cat, s in b["categories"].items():
            lines.append(f"| {_baseline_label(name, b)} | {b.get('modality') or 'cuboids'} | {cat} | "
                         f"{_cell(s, 'voxel_iou')} | n/a |")
    return "\n".join(lines) + "\n"


def shapes_csv(rows: Sequence[dict]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=CSV_FIELDS, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in CSV_FIELDS})
    return buf.getvalue()


def write_outputs(run: "EvalRun", out: Path) -> dict:
    rep = build_report(run)
    rep["sheets"] = write_sheets(run, out / "sheets")
    write_atomic(out / "shapes.csv", shapes_csv(run.rows), make_dirs=True)
    write_atomic(out / "table.md", markdown(rep), make_dirs=True)
    write_atomic(out / "report.json", json.dumps(rep, indent=1, allow_nan=False) + "\n", make_dirs=True)
    return rep


__all__ = ["BOOTSTRAP", "CSV_FIELDS", "METRICS", "PAPER", "bootstrap_ci", "build_report", "markdown",
           "shapes_csv", "summarise", "write_outputs"]
