"""The resumable driver of ``shapedsl eval``.

Every (system, shape) result is one JSON line appended to ``OUT/progress.jsonl`` (flushed and
synced) as soon as it is scored, so an interrupted run loses at most the shape in flight: the
same command again skips what is done.  ``OUT/run.json`` fingerprints what the results depend on
(library, model file, shape source, selection, time budget, seed); a different run into the same
folder is refused unless ``restart`` is asked for.  The final outputs (report.json, table.md,
shapes.csv, sheets/) are rebuilt from all the lines and written atomically.
"""
from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import asdict
from pathlib import Path
from typing import Callable, Optional

from shapedsl import __version__
from shapedsl.atomic import write_atomic
from shapedsl.diagnostics import ShapeDSLError
from shapedsl.evaluate import metrics
from shapedsl.evaluate.data import EvalInputError, HeldOut, exclude_seeds, read_source
from shapedsl.evaluate.libdir import LibraryDir, load_library_dir
from shapedsl.evaluate.llm_only import LLMOnlySystem, check_inputs
from shapedsl.evaluate.records import EvalConfig, EvalRun, pred_parts
from shapedsl.evaluate.report import write_outputs
from shapedsl.evaluate.systems import (BASELINES, LLM_ONLY, MAKE_PART_BASELINE, ModelSystem, Prediction,
                                       make_part_program, system_names)

RUN_VERSION = 1


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def fingerprint(cfg: EvalConfig, lib: LibraryDir) -> dict:
    """What the per-shape results depend on (the choice of baselines is left out: adding one to
    a finished run scores only the new system; the inputs of a baseline are under
    ``baseline_inputs``, see :func:`fingerprint_conflicts`)."""
    src = Path(cfg.shapes)
    return {
        "shapedsl_eval": RUN_VERSION, "shapedsl": __version__,
        "library": str(lib.root.resolve()), "library_sha256": _sha256(lib.library_path),
        "model": None if cfg.model is None else str(Path(cfg.model).resolve()),
        "model_sha256": None if cfg.model is None else _sha256(Path(cfg.model)),
        "shapes": str(src.resolve()), "shapes_size": src.stat().st_size if src.is_file() else None,
        "category": cfg.category, "limit": cfg.limit, "time_budget": cfg.time_budget,
        "max_samples": cfg.max_samples, "seed": cfg.seed, "n_points": cfg.n_points,
        "exclude_groups": cfg.exclude_groups,
        "baseline_inputs": baseline_inputs(cfg),
    }


def baseline_inputs(cfg: EvalConfig) -> dict:
    if LLM_ONLY not in cfg.baselines:
        return {}
    root, model = check_inputs(cfg.baseline_library, cfg.baseline_model)
    return {LLM_ONLY: {"library": str(root.resolve()), "library_sha256": _sha256(root / "library.py"),
                       "model": str(model.resolve()), "model_sha256": _sha256(model)}}


def fingerprint_conflicts(old: Optional[dict], new: dict) -> list[str]:
    """The fingerprint keys whose change makes the stored results stale.  A baseline's inputs
    count only when both runs name that baseline (adding or leaving one out is fine)."""
    if not isinstance(old, dict):
        return sorted(new)
    changed = sorted(k for k in new if k != "baseline_inputs" and old.get(k) != new[k])
    old_b = old.get("baseline_inputs") if isinstance(old.get("baseline_inputs"), dict) else {}
    changed += [f"baseline_inputs.{name}" for name, v in sorted(new["baseline_inputs"].items())
                if name in old_b and old_b[name] != v]
    return changed


def merged_fingerprint(old: Optional[dict], new: dict) -> dict:
    """``new``, keeping the inputs of baselines scored before but not named now (their results
    stay in progress.jsonl, so a later run naming them again is checked against them)."""
    old_b = old.get("baseline_inputs") if isinstance(old, dict) and isinstance(old.get("baseline_inputs"), dict) else {}
    return dict(new, baseline_inputs={**old_b, **new["baseline_inputs"]})


# ----------------------------------------------------------------- progress lines
def read_progress(path: Path) -> list[dict]:
    """The complete lines of a progress file (a line cut short by an interruption is dropped,
    and the file rewritten without it so later appends start on a fresh line)."""
    if not path.is_file():
        return []
    text = path.read_text(encoding="utf-8", errors="replace")
    rows, bad = [], False
    for line in text.splitlines():
        try:
            row = json.loads(line)
        except ValueError:
            bad = True
            continue
        if isinstance(row, dict) and isinstance(row.get("system"), str) and isinstance(row.get("id"), str):
            rows.append(row)
        else:
            bad = True
    if bad or (text and not text.endswith("\n")):
        write_atomic(path, "".join(json.dumps(r) + "\n" for r in rows), make_dirs=True)
    return rows


def append_progress(path: Path, row: dict) -> None:
    with open(path, "a", encoding="utf-8") as fh:
        fh.write(json.dumps(row) + "\n")
        fh.flush()
        os.fsync(fh.fileno())


# ----------------------------------------------------------------- scoring one shape
def _pct(x: Optional[float]) -> Optional[float]:
    return None if x is None else round(100.0 * x, 4)


def score(shape: HeldOut, pred: Prediction, votes: metrics.Votes, n_points: Optional[int] = None) -> dict:
    """The per-shape row of a prediction (P/R/F1, F-score and IoU in percent)."""
    stats = metrics.program_stats(pred.calls, pred.make_parts)
    sem = metrics.semantic(pred.parts, shape.parts, votes)
    rec = metrics.reconstruction(shape.parts, pred.parts, n_points=n_points)
    return {"fns": stats.functions, "fns_no_make_part": stats.functions_no_make_part, "dof": stats.dof,
            "precision": _pct(sem.precision), "recall": _pct(sem.recall), "f1": _pct(sem.f1),
            "labelled_parts": sem.labelled, "correct_parts": sem.correct,
            "fscore": _pct(rec.fscore), "chamfer": round(rec.chamfer, 6), "voxel_iou": _pct(rec.voxel_iou),
            "objective": None if pred.objective is None else round(pred.objective, 4)}


FAILED = {"fns": None, "fns_no_make_part": None, "dof": None, "precision": None, "recall": 0.0, "f1": 0.0,
          "labelled_parts": 0, "correct_parts": 0, "fscore": 0.0, "chamfer": None, "voxel_iou": 0.0,
          "objective": None}


def _fmt_s(s: float) -> str:
    s = int(round(s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


# ----------------------------------------------------------------- the driver
def check_config(cfg: EvalConfig) -> None:
    """The checks that need no file read beyond existence."""
    unknown = [b for b in cfg.baselines if b not in BASELINES]
    if unknown:
        raise EvalInputError(f"unknown baseline {unknown[0]!r} (known: {', '.join(BASELINES)})")
    if cfg.model is None and not cfg.baselines:
        raise EvalInputError("nothing to evaluate: give --model MODEL.pt and/or --baseline make-part")
    if LLM_ONLY in cfg.baselines:
        check_inputs(cfg.baseline_library, cfg.baseline_model)
    else:
        for flag, value in (("--baseline-library", cfg.baseline_library), ("--baseline-model", cfg.baseline_model)):
            if value is not None:
                raise EvalInputError(f"{flag} is for --baseline llm-only, which is not asked for")
    if cfg.limit is not None and cfg.limit < 1:
        raise EvalInputError(f"--limit must be at least 1, got {cfg.limit}")
    if not cfg.time_budget > 0:
        raise EvalInputError(f"--time-budget must be > 0 seconds, got {cfg.time_budget}")
    if cfg.model is not None and not Path(cfg.model).is_file():
        raise EvalInputError(f"{cfg.model}: no such model file (train one with `shapedsl train`)")
    out = Path(cfg.out)
    if out.exists() and not out.is_dir():
        raise EvalInputError(f"{out}: exists and is not a directory")


def prepare(cfg: EvalConfig, progress: Optional[Callable[[str], None]] = None) -> EvalRun:
    """Check the inputs, load the library and the shapes, and choose the systems."""
    check_config(cfg)
    out = Path(cfg.out)
    lib = load_library_dir(cfg.library_dir, out / "validate", progress=progress is not None)
    category = cfg.category or lib.category
    shapes = read_source(cfg.shapes, category)
    shapes, excluded = exclude_seeds(shapes, lib.seed_shapes, cfg.exclude_groups)
    if not shapes:
        raise EvalInputError(f"{cfg.shapes}: no {category} shapes left once the {len(lib.seed_shapes)} "
                             f"seed shapes of {cfg.library_dir}" + (" and their PartNet groups" if cfg.exclude_groups
                                                                     else "") + " are excluded")
    if cfg.limit is not None:
        shapes = shapes[:cfg.limit]
    return EvalRun(cfg, lib, shapes, excluded, system_names(cfg.model is not None, cfg.baselines))


def _load_systems(cfg: EvalConfig, model_factory: Optional[Callable[[EvalConfig], object]]):
    """The model system and the LLM-only baseline (each None when not asked for), loaded first:
    a model that does not load fails before validation runs."""
    model = llm_only = None
    if cfg.model is not None:
        model = model_factory(cfg) if model_factory else ModelSystem(cfg.model, cfg.time_budget, cfg.max_samples,
                                                                      cfg.seed)
    if LLM_ONLY in cfg.baselines:
        llm_only = LLMOnlySystem(cfg.baseline_library, cfg.baseline_model, cfg.time_budget, cfg.max_samples,
                                 cfg.seed)
    return model, llm_only


def _system_table(run: EvalRun, model, llm_only) -> dict:
    """system name -> (predict, votes), recording what each system is in ``run``."""
    systems = {MAKE_PART_BASELINE: (make_part_program, run.library.votes)}
    if model is not None:
        run.model_info = {"path": run.config.model, "modality": getattr(model, "modality", None),
                          "library_dir": getattr(model, "library_dir", None)}
        systems["shapedsl"] = (model.predict, run.library.votes)
    if llm_only is not None:
        llm_only.attach(run.library.seed_programs)
        systems[LLM_ONLY] = (llm_only.predict, llm_only.votes)
        run.baseline_info[LLM_ONLY] = llm_only.info()
    return systems


def _open_out(run: EvalRun) -> tuple[Path, Path]:
    """Create ``OUT``, refuse results of a different evaluation there (unless ``restart``),
    and write ``OUT/run.json``; returns ``OUT`` and its progress file."""
    cfg = run.config
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    fp = fingerprint(cfg, run.library)
    run_file, prog_file = out / "run.json", out / "progress.jsonl"
    old = None
    if run_file.is_file() and not cfg.restart:
        try:
            old = json.loads(run_file.read_text(encoding="utf-8")).get("fingerprint")
        except (OSError, ValueError, AttributeError):
            old = None
        changed = fingerprint_conflicts(old, fp)
        if changed:
            raise EvalInputError(f"{out}: holds results of a different evaluation (changed: "
                                 f"{', '.join(changed)}); use another --out or --restart")
    if cfg.restart and prog_file.exists():
        prog_file.unlink()
    write_atomic(run_file, json.dumps({"fingerprint": merged_fingerprint(old, fp), "config": asdict(cfg)},
                                      indent=1) + "\n")
    return out, prog_file


def _score_one(name: str, shape: HeldOut, systems: dict, cfg: EvalConfig, out: Path) -> dict:
    """The progress line of one (system, shape): its scores, or a scored failure (a shape the
    system cannot handle does not end the run)."""
    t = time.perf_counter()
    row = {"system": name, "id": shape.id, "category": shape.category, "parts": len(shape.parts)}
    try:
        predict, votes = systems[name]
        pred = predict(shape)
        row.update(score(shape, pred, votes, cfg.n_points))
        row["pred_parts"] = [p.to_json() for p in pred.parts]
        write_atomic(out / "programs" / name / f"{shape.id}.py", pred.source, make_dirs=True)
        row["error"] = None
    except (KeyboardInterrupt, EvalInputError):
        raise
    except Exception as exc:
        msg = exc.render() if isinstance(exc, ShapeDSLError) else f"{type(exc).__name__}: {exc}"
        row.update(FAILED)
        if all(p.name is None for p in shape.parts):
            row.update(recall=None, f1=None)
        row.update(pred_parts=[], error=msg.splitlines()[0][:500] if msg else type(exc).__name__)
    row["seconds"] = round(time.perf_counter() - t, 3)
    return row


def _row_line(row: dict) -> str:
    if row["error"]:
        return f"error: {row['error']}"
    return f"F1 {row['f1']:.0f}  F-score {row['fscore']:.1f}  IoU {row['voxel_iou']:.1f}  {row['fns']} fns"


def run_eval(cfg: EvalConfig, progress: Optional[Callable[[str], None]] = None,
             model_factory: Optional[Callable[[EvalConfig], object]] = None) -> EvalRun:
    """Score every selected shape with every system, resuming from ``OUT/progress.jsonl``, then
    write the outputs.  ``model_factory`` (tests) builds the model system instead of
    :class:`~shapedsl.evaluate.systems.ModelSystem`."""
    start = time.perf_counter()
    say = progress or (lambda s: None)
    check_config(cfg)
    model, llm_only = _load_systems(cfg, model_factory)
    run = prepare(cfg, progress)
    systems = _system_table(run, model, llm_only)
    out, prog_file = _open_out(run)
    wanted = {s.id for s in run.shapes}
    done = {(r["system"], r["id"]): r for r in read_progress(prog_file) if r["id"] in wanted}
    todo = [(name, s) for s in run.shapes for name in run.systems if (name, s.id) not in done]
    if done:
        say(f"resuming: {len(done)} results already in {prog_file}, {len(todo)} to go")
    t0 = time.perf_counter()
    for k, (name, shape) in enumerate(todo, 1):
        row = _score_one(name, shape, systems, cfg, out)
        append_progress(prog_file, row)
        done[(name, shape.id)] = row
        eta = (time.perf_counter() - t0) / k * (len(todo) - k)
        say(f"[{k}/{len(todo)}] {name} {shape.id}: {_row_line(row)}  ({row['seconds']:.1f} s; ETA {_fmt_s(eta)})")
    run.rows = [done[(name, s.id)] for s in run.shapes for name in run.systems]
    run.seconds = time.perf_counter() - start
    write_outputs(run, out)
    return run


__all__ = ["EvalConfig", "EvalRun", "FAILED", "append_progress", "baseline_inputs", "fingerprint",
           "fingerprint_conflicts", "merged_fingerprint", "pred_parts", "prepare", "read_progress", "run_eval",
           "score"]
