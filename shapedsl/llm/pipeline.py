"""``shapedsl design`` as a function: set up the seed directory, run the stages in order (each
skips what an earlier run finished), and summarise (calls, tokens, seconds, functions
validated).  The summary written to ``pipeline/summary.json`` has no timings, so a replayed
run writes the same bytes every time; seconds go to the progress output only."""
from __future__ import annotations

import json
import re
import time
from pathlib import Path
from typing import Callable, Optional

from shapedsl.llm import applications, baseline, describe, implementations, interface_stage, sampler
from shapedsl.llm.interface_stage import StageError
from shapedsl.llm.run import STAGES, Run
from shapedsl.llm.shapes import load_shapes
from shapedsl.seeds.importers import write_shape

BASELINE_STAGES = ("interface", "baseline")


def category_of(design: str, shapes: dict) -> str:
    cats = sorted({s.category for s in shapes.values()})
    if len(cats) == 1:
        return cats[0]
    m = re.search(r"^#\s+(\w+)", design, re.M)
    return m.group(1).lower() if m else "shape"


def setup(r: Run, intent: Path, shapes_dir: Optional[Path]) -> dict:
    """Copy the design intent and the seed shapes into the output (once: they are the state)."""
    design = intent.read_text(encoding="utf-8")
    if r.out.is_dir():               # temporary files of a killed run (every write is atomic)
        for tmp in r.out.rglob(".*.tmp"):
            tmp.unlink(missing_ok=True)
    if not interface_stage.design_functions(design):
        raise StageError(f"{intent}: no '## function_name' sections (docs/seed-format.md)")
    dest = r.out / "design.md"
    if dest.is_file() and dest.read_text(encoding="utf-8") != design:
        raise StageError(f"{dest} differs from {intent}: this output directory belongs to another design "
                         "intent (use a new --out)")
    r.write("design.md", design)
    shapes = {}
    if shapes_dir is not None:
        shapes = load_shapes(shapes_dir)
        if not shapes:
            raise StageError(f"{shapes_dir}: no shape files (*.json)")
        for sid, shape in shapes.items():
            if not (r.out / "shapes" / f"{sid}.json").is_file():
                write_shape(shape, r.out / "shapes" / f"{sid}.json")
    r.category = category_of(design, shapes)
    return {"design": design, "shapes": len(shapes)}


def readme(r: Run, replayed: bool) -> str:
    m = r.models
    rows = "\n".join(f"| {s} | {m.of(s)} |" for s in ("describe", "interface", "apps_first", "apps_extra",
                                                      "implementations", "sampler"))
    origin = ("replayed from a cassette (see that cassette's README for whether its responses were recorded "
              "from a model or authored)") if replayed else "recorded from the models below"
    return (f"# {r.category} seed directory written by `shapedsl design`\n\n"
            f"The shapes come from the `--shapes` folder; the interface, applications, implementations and "
            f"samplers were proposed by language models ({origin}). Models per stage:\n\n"
            f"| stage | model |\n| --- | --- |\n{rows}\n\n"
            "`pipeline/` records every step (diagnostics, pruned applications, repair rounds); `rejected/` "
            "holds applications that had no valid function application; `validated/` is the output of "
            "`shapedsl validate` with `samplers/` (every sampler version and its coverage report).\n")


def _validate(r: Run) -> dict:
    if r.done("validate", "validate") and (r.out / "validated" / "library.py").is_file():
        return r.done("validate", "validate")
    from shapedsl.validate.runner import run_validate
    report, _ = run_validate(str(r.out), str(r.out / "validated"), jobs=1, progress=False, force=True,
                             **r.settings.validate)
    s = report["summary"]
    rec = {"functions_validated": s["functions_validated"], "functions": s["functions"],
           "triplets": s["triplets"], "triplets_dropped": s["triplets_dropped"],
           "validated": sorted(n for n, f in report["functions"].items() if f["validated"])}
    r.record("validate", "validate", rec)
    return rec


def run_design(r: Run, intent: Path, shapes_dir: Optional[Path], stages: tuple[str, ...],
               echo: Callable[[str], None] = print) -> dict:
    info = setup(r, intent, shapes_dir)
    if any(s in stages for s in STAGES if s not in ("interface",)) and not info["shapes"] and "baseline" not in stages:
        raise StageError("--shapes is needed for the stages after the interface")
    r.write("README.md", readme(r, r.client.replay))
    results: dict = {}
    seconds: dict = {}
    order = [s for s in STAGES + ("baseline",) if s in stages]
    for stage in order:
        echo(f"[{stage}] ...")
        start = time.perf_counter()
        before = r.client.usage.calls
        if stage == "describe":
            res = describe.run(r)
        elif stage == "interface":
            res = interface_stage.run(r, info["design"])
        elif stage == "applications":
            res = applications.run(r)
        elif stage == "implementations":
            res = implementations.run(r)
        elif stage == "validate":
            res = _validate(r)
        elif stage == "sampler":
            res = sampler.run(r)
        else:
            res = baseline.run(r)
        seconds[stage] = time.perf_counter() - start
        results[stage] = res
        echo(f"[{stage}] {r.client.usage.calls - before} calls, {seconds[stage]:.1f} s: "
             + ", ".join(f"{k} {v}" for k, v in res.items() if not isinstance(v, (list, dict))))
    u = r.client.usage
    summary = {"stages": results, "calls": u.calls, "replayed": u.replayed, "retries": u.retries,
               "prompt_tokens": u.prompt_tokens, "completion_tokens": u.completion_tokens,
               "calls_by_stage": {k: v[0] for k, v in sorted(u.by_stage.items())}}
    if "validate" in results:
        summary["functions_validated"] = results["validate"]["functions_validated"]
        summary["functions"] = results["validate"]["functions"]
    r.write("pipeline/summary.json", json.dumps(summary, indent=1, sort_keys=True) + "\n")
    summary["seconds"] = {k: round(v, 2) for k, v in seconds.items()}
    summary["seconds_total"] = round(time.perf_counter() - r.started, 2)
    return summary

