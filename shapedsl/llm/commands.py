"""The click commands ``shapedsl design`` and ``shapedsl sampler-report`` (loaded lazily by
shapedsl.cli): options in, :mod:`shapedsl.llm.pipeline` and :mod:`shapedsl.llm.coverage` out."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from shapedsl.diagnostics import ShapeDSLError

_STAGE_CHOICES = ("describe", "interface", "applications", "implementations", "validate", "sampler", "all")


def _fail(message: str, code: int, command: str = "design") -> None:
    click.echo(f"shapedsl {command}: {message}", err=True)
    sys.exit(code)


def _load_config(path: str | None) -> dict:
    if path is None:
        return {}
    import tomllib
    try:
        with open(path, "rb") as fh:
            cfg = tomllib.load(fh)
    except (OSError, tomllib.TOMLDecodeError) as exc:
        _fail(f"--config {path}: {exc}", 2)
    known = {"models", "client", "pipeline"}
    unknown = sorted(set(cfg) - known)
    if unknown:
        _fail(f"--config {path}: unknown table(s) {', '.join(unknown)} (known: {', '.join(sorted(known))})", 2)
    return cfg


@click.command("design")
@click.option("--intent", required=True, type=click.Path(exists=True, dir_okay=False), help="The design intent (design.md).")
@click.option("--shapes", "shapes_dir", type=click.Path(exists=True, file_okay=False),
              help="Folder of seed shape files (shapes/*.json, docs/seed-format.md).")
@click.option("--out", required=True, type=click.Path(file_okay=False), help="Output seed directory (the state: rerun to resume).")
@click.option("--model", default=None, help="Model for every stage without its own [default: $SHAPEDSL_MODEL].")
@click.option("--vlm-model", default=None, help="Vision model for the shape descriptions [default: --model].")
@click.option("--model-apps-extra", default=None,
              help="Model for the applications after the first per shape (the paper's cheaper model) [default: --model].")
@click.option("--config", "config_path", default=None, type=click.Path(dir_okay=False),
              help="TOML file: [models] per stage, [client], [pipeline] (docs/llm.md).")
@click.option("--base-url", default=None, help="OpenAI-compatible endpoint, e.g. http://localhost:8000/v1. Key: $OPENAI_API_KEY.")
@click.option("--record", "record_dir", default=None, type=click.Path(file_okay=False), help="Write every request and response to this cassette.")
@click.option("--replay", "replay_dir", default=None, type=click.Path(file_okay=False),
              help="Answer every request from this cassette, fully offline; a missing request is an error.")
@click.option("--stages", default="all", show_default=True,
              help="Comma-separated: describe,interface,applications,implementations,validate,sampler (or all).")
@click.option("--baseline", is_flag=True, help="LLM-only baseline: the interface, then implementations from the descriptions alone.")
@click.option("--k-apps", default=5, show_default=True, type=click.IntRange(1, 50), help="Applications per seed shape (K_A).")
@click.option("--k-impls", default=4, show_default=True, type=click.IntRange(1, 20), help="Implementations per function (K_I).")
@click.option("--repair-rounds", default=2, show_default=True, type=click.IntRange(0, 10), help="Check-and-repair rounds per answer.")
@click.option("--sampler-rounds", default=2, show_default=True, type=click.IntRange(0, 10), help="Coverage feedback rounds.")
@click.option("--max-calls", default=None, type=click.IntRange(1), help="Budget: chat calls in this run.")
@click.option("--max-tokens", "max_total_tokens", default=None, type=click.IntRange(1), help="Budget: prompt + completion tokens in this run.")
@click.option("--concurrency", default=4, show_default=True, type=click.IntRange(1, 64), help="Requests in flight at once.")
@click.option("--timeout", default=120.0, show_default=True, type=click.FloatRange(0.1), help="Seconds per request.")
@click.option("--retries", default=4, show_default=True, type=click.IntRange(0, 20), help="Retries on 429, 5xx, timeouts, connection errors.")
@click.option("--json", "as_json", is_flag=True, help="Print the summary as JSON on stdout.")
def design(intent, shapes_dir, out, model, vlm_model, model_apps_extra, config_path, base_url, record_dir,
           replay_dir, stages, baseline, k_apps, k_impls, repair_rounds, sampler_rounds, max_calls,
           max_total_tokens, concurrency, timeout, retries, as_json):
    """Run ShapeLib's LLM stages (a)-(c), validation and the sampler against a model endpoint."""
    import os

    from shapedsl.llm.cassette import Cassette, CassetteError
    from shapedsl.llm.client import ClientConfig, LLMClient, LLMError
    from shapedsl.llm.pipeline import BASELINE_STAGES, run_design
    from shapedsl.llm.run import STAGES, Models, Run, Settings

    if record_dir and replay_dir:
        _fail("--record and --replay exclude each other", 2)
    if config_path is None and replay_dir and (Path(replay_dir) / "config.toml").is_file():
        config_path = str(Path(replay_dir) / "config.toml")     # the models the cassette answers
    cfg = _load_config(config_path)
    models_cfg = cfg.get("models", {})
    default = model or models_cfg.get("default") or os.environ.get("SHAPEDSL_MODEL", "")
    try:
        models = Models(default=default, describe=vlm_model or models_cfg.get("describe", ""),
                        interface=models_cfg.get("interface", ""), apps_first=models_cfg.get("apps_first", ""),
                        apps_extra=model_apps_extra or models_cfg.get("apps_extra", ""),
                        implementations=models_cfg.get("implementations", ""), sampler=models_cfg.get("sampler", ""))
        ccfg = dict(cfg.get("client", {}))
        client_config = ClientConfig(base_url=base_url or ccfg.pop("base_url", None), timeout=ccfg.pop("timeout", timeout),
                                     retries=ccfg.pop("retries", retries), concurrency=ccfg.pop("concurrency", concurrency),
                                     max_calls=max_calls, max_tokens=max_total_tokens, **ccfg)
        pcfg = dict(cfg.get("pipeline", {}))
        settings = Settings(k_apps=k_apps, k_impls=k_impls, repair_rounds=repair_rounds, sampler_rounds=sampler_rounds,
                            **pcfg)
    except TypeError as exc:
        _fail(f"--config {config_path}: {exc}", 2)
    if not default and not all(getattr(models, s) for s in ("describe", "interface", "apps_first", "apps_extra",
                                                              "implementations", "sampler")):
        _fail("no model: pass --model (or [models] default in --config, or $SHAPEDSL_MODEL)", 2)
    if baseline:
        chosen = BASELINE_STAGES
    elif stages.strip() == "all":
        chosen = STAGES
    else:
        chosen = tuple(s.strip() for s in stages.split(",") if s.strip())
        bad = [s for s in chosen if s not in STAGES]
        if bad:
            _fail(f"--stages: unknown stage(s) {', '.join(bad)} (known: {', '.join(STAGES)})", 2)
    if shapes_dir is None and not baseline and set(chosen) - {"interface"}:
        _fail("--shapes is needed for every stage but the interface (or use --baseline)", 2)
    try:
        cassette = Cassette(replay_dir, "replay") if replay_dir else Cassette(record_dir, "record") if record_dir else None
    except CassetteError as exc:
        _fail(str(exc), 2)
    client = LLMClient(client_config, cassette)
    r = Run(Path(out), client, models, settings, progress=lambda s: click.echo(s, err=True))
    try:
        summary = run_design(r, Path(intent), Path(shapes_dir) if shapes_dir else None, chosen,
                             echo=lambda s: click.echo(s, err=True))
    except LLMError as exc:
        _fail(f"{exc} (finished steps are kept in {out}; rerun to resume)", 1)
    except ShapeDSLError as exc:
        _fail(f"{exc.render() if exc.diagnostics else exc}", 1)
    except KeyboardInterrupt:
        _fail(f"interrupted (finished steps are kept in {out}; rerun to resume)", 130)
    if as_json:
        click.echo(json.dumps(summary, indent=1, sort_keys=True))
    else:
        fv = summary.get("functions_validated")
        click.echo(f"done: {summary['calls']} calls ({summary['replayed']} from the cassette, {summary['retries']} retries), "
                   f"{summary['prompt_tokens'] + summary['completion_tokens']} tokens, {summary['seconds_total']:.1f} s"
                   + (f", {fv}/{summary['functions']} functions validated" if fv is not None else "")
                   + f"; wrote {out}/")


@click.command("sampler-report")
@click.argument("library", type=click.Path(exists=True, dir_okay=False))
@click.argument("sampler_file", metavar="SAMPLER", type=click.Path(exists=True, dir_okay=False))
@click.option("--samples", default=200, show_default=True, type=click.IntRange(1, 100_000), help="Programs to sample.")
@click.option("--seed", default=0, show_default=True, type=int, help="First seed.")
@click.option("--programs", "programs_dir", default=None, type=click.Path(exists=True, file_okay=False),
              help="Seed programs to measure the distance to [default: programs/ beside LIBRARY, if any].")
@click.option("--json", "as_json", is_flag=True, help="Print the report as JSON.")
def sampler_report(library, sampler_file, samples, seed, programs_dir, as_json):
    """Print the coverage report of a sampler (sample_shape) over a library."""
    from shapedsl.library import compile_library, read_file
    from shapedsl.llm import coverage
    lib_src = read_file(library).decode("utf-8", "replace")
    sam_src = read_file(sampler_file).decode("utf-8", "replace")
    if "sample_shape" not in coverage.defined(sam_src):
        _fail(f"{sampler_file}: no sample_shape() function", 1, "sampler-report")
    try:
        lib = compile_library(coverage.compose(lib_src, sam_src), str(sampler_file))
    except ShapeDSLError as exc:
        _fail(exc.render() if exc.diagnostics else str(exc), 1, "sampler-report")
    folder = Path(programs_dir) if programs_dir else Path(library).parent / "programs"
    programs = {p.stem: p.read_text(encoding="utf-8") for p in sorted(folder.glob("*.py"))} if folder.is_dir() else {}
    seeds = coverage.seed_structures(lib_src, programs) if programs else None
    report = coverage.coverage(lib, samples, seed=seed, seeds=seeds)
    click.echo(json.dumps(report, indent=1, sort_keys=True) if as_json else coverage.render(report))
    sys.exit(1 if report["samples"] == 0 else 0)
