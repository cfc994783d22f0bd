"""``shapedsl train`` and ``shapedsl infer`` (loaded lazily by shapedsl.cli; need torch)."""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import click

from shapedsl.atomic import write_atomic
from shapedsl.diagnostics import ShapeDSLError


def _fail(message: str, code: int = 2):
    click.echo(f"shapedsl: {message}", err=True)
    sys.exit(code)


@click.command()
@click.argument("library_dir", type=click.Path(exists=True))
@click.option("--input", "modality", type=click.Choice(["cuboids", "voxels", "points"]), required=True,
              help="Input modality of the network.")
@click.option("--preset", type=click.Choice(["cpu", "paper"]), default="cpu", show_default=True,
              help="Settings: 'paper' (ShapeLib's) or 'cpu' (trains on two cores in under 30 minutes).")
@click.option("--steps", type=click.IntRange(1), default=None, help="Stop at this many optimiser steps in all.")
@click.option("--minutes", type=click.FloatRange(min=0.05), default=None, help="Stop after this many minutes of this run.")
@click.option("--out", "out", type=click.Path(dir_okay=False), required=True, help="Checkpoint (MODEL.pt).")
@click.option("--workers", type=click.IntRange(0, 64), default=None, help="Data worker processes (default: the preset's).")
@click.option("--fresh", is_flag=True, help="Start over instead of resuming from --out.")
def train(library_dir, modality, preset, steps, minutes, out, workers, fresh):
    """Train a recognition network on programs sampled from LIBRARY_DIR's sample_shape functions.

    Prints loss, programs/s and an ETA; writes MODEL.pt (resumable: run again to continue) and
    MODEL.loss.png (train and validation loss)."""
    from shapedsl.trainer.config import preset as make_preset
    from shapedsl.trainer.train import train as run
    if steps is None and minutes is None:
        _fail("give --steps N or --minutes M (or both)")
    cfg = make_preset(preset, modality)
    if workers is not None:
        cfg = cfg.replace(workers=workers)
    try:
        run(library_dir, cfg, out, steps=steps, minutes=minutes, resume=not fresh,
            log=lambda s: click.echo(s, err=True))
    except ShapeDSLError as exc:
        _fail(str(exc), 1)


@click.command()
@click.argument("model", type=click.Path(exists=True, dir_okay=False))
@click.argument("shapes", nargs=-1, required=True, type=click.Path(exists=True))
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True, help="Folder for programs and PNGs.")
@click.option("--time-budget", type=click.FloatRange(min=0.0), default=4.0, show_default=True,
              help="Seconds of sampling per shape.")
@click.option("--samples", type=click.IntRange(1), default=None,
              help="Programs to sample per shape (default: until the time budget for cuboids, 1000 otherwise).")
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--library", type=click.Path(exists=True), default=None,
              help="The library the model was trained on (default: found from the model's location).")
@click.option("--no-png", is_flag=True, help="Do not write the input-beside-program PNGs.")
def infer(model, shapes, out_dir, time_budget, samples, seed, library, no_png):
    """Infer a program for each SHAPE (a seed-format shape JSON, PartNet box records as .json or
    .jsonl, a mesh for voxel and point models, or a folder of them) with MODEL.

    Writes OUT/<id>.py (runs with `shapedsl run`; OUT/library.py is a copy of the model's library),
    OUT/<id>.png (input beside program, coloured by function) and OUT/results.jsonl."""
    from shapedsl.trainer.infer import load_model
    from shapedsl.trainer.inputs import read_inputs
    try:
        rec = load_model(model, library)
        items = read_inputs(shapes, seed)
    except ShapeDSLError as exc:
        _fail(str(exc), 1 if "library" in str(exc) else 2)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "library.py", rec.library.source, error=ShapeDSLError)
    failed = 0
    rows = []
    t0 = time.perf_counter()
    for i, item in enumerate(items, 1):
        if item.error is None and item.parts is None and rec.modality == "cuboids":
            item.error = f"{item.id}: a cuboid model needs a shape JSON, not a mesh"
        if item.error is not None:
            failed += 1
            click.echo(f"[{i}/{len(items)}] {item.id}: {item.error}", err=True)
            continue
        try:
            res = rec.infer(item.parts, time_budget=time_budget, max_samples=samples, seed=seed,
                            shape_id=item.id, target_points=item.points)
            write_atomic(out / f"{item.id}.py", res.source, error=ShapeDSLError)
            from shapedsl.library import load_program
            load_program(out / f"{item.id}.py").execute()       # the written file runs
            if not no_png:
                _picture(item, res, out / f"{item.id}.png")
        except ShapeDSLError as exc:
            failed += 1
            click.echo(f"[{i}/{len(items)}] {item.id}: {exc}", err=True)
            continue
        row = {"id": item.id, "objective": round(res.objective, 6), "samples": res.samples, "valid": res.valid,
               "seconds": round(res.seconds, 3), "calls": len(res.calls),
               "functions": sorted({c.function for c in res.calls}), **res.extra}
        rows.append(row)
        click.echo(f"[{i}/{len(items)}] {item.id}: objective {res.objective:.3f}, {len(res.calls)} calls, "
                   f"{res.samples} samples in {res.seconds:.1f} s -> {out / (item.id + '.py')}", err=True)
    write_atomic(out / "results.jsonl", "".join(json.dumps(r) + "\n" for r in rows), error=ShapeDSLError)
    click.echo(f"{len(rows)} programs in {time.perf_counter() - t0:.1f} s; {failed} failed", err=True)
    sys.exit(1 if failed else 0)


def _picture(item, res, path: Path) -> None:
    from shapedsl.geometry.render import render
    if item.parts is None:       # a mesh: the program alone
        render(res.parts, path, by="function", titles=("program",))
        return
    render(item.parts, path, by="function", compare=res.parts, titles=(f"input {item.id}", "program"))
