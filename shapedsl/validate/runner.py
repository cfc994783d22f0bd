"""`shapedsl validate` as a function: options, reuse of unchanged results, worker processes,
progress on stderr, atomic outputs."""
from __future__ import annotations

import json
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Optional

from shapedsl.limits import DEFAULT_LIMITS
from shapedsl.library import load_library
from shapedsl.validate import pipeline
from shapedsl.validate.applications import extract
from shapedsl.validate.pipeline import Options, ValidationResult, seed_programs, validate_function
from shapedsl.validate.report import inputs_digest, write_outputs
from shapedsl.validate.seeddir import load_seed_dir


def _one(args):
    seed_root, name, options = args
    seed = load_seed_dir(seed_root)
    interface = load_library(seed.interface_path)
    triplets = [t for t in extract(seed, interface).triplets if t.function == name]
    return name, validate_function(interface, name, seed, triplets, options)


def run_validate(seed_dir: str, out_dir: Optional[str] = None, jobs: Optional[int] = 1, progress: bool = True,
                 force: bool = False, **opts) -> tuple[dict, bool]:
    """Validate ``seed_dir`` into ``out_dir``; returns (report, reused)."""
    import time
    import click
    seed_root = Path(seed_dir)
    out = Path(out_dir) if out_dir else Path("out") / seed_root.resolve().name
    options = Options(**opts)
    if jobs is None:
        jobs = os.cpu_count() or 1
    seed = load_seed_dir(seed_root)
    digest = inputs_digest(seed_root, options)
    previous = out / "report.json"
    if not force and previous.is_file():
        try:
            old = json.loads(previous.read_text(encoding="utf-8"))
            if old.get("inputs_digest") == digest:
                return old, True
        except (OSError, ValueError):
            pass
    start = time.perf_counter()
    interface = load_library(seed.interface_path, DEFAULT_LIMITS)
    extraction = extract(seed, interface)
    names = list(interface.library_functions)
    functions: dict = {}
    bar = click.progressbar(length=len(names), label="validating", file=sys.stderr) if progress \
        else None
    if jobs > 1 and len(names) > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for name, fr in pool.map(_one, [(str(seed_root), n, options) for n in names]):
                functions[name] = fr
                if bar:
                    bar.update(1)
    else:
        for name in names:
            triplets = [t for t in extraction.triplets if t.function == name]
            functions[name] = validate_function(interface, name, seed, triplets, options)
            if bar:
                bar.update(1)
    if bar:
        bar.render_finish()
    functions = {n: functions[n] for n in names}
    programs = seed_programs(seed, functions, options)
    res = ValidationResult(seed, options, extraction, functions, programs, time.perf_counter() - start)
    return write_outputs(res, out, digest), False


__all__ = ["run_validate", "pipeline"]
