"""The click commands ``shapedsl design`` and ``shapedsl sampler-report`` (loaded lazily by
shapedsl.cli): options in, :mod:`shapedsl.llm.pipeline` and :mod:`shapedsl.llm.coverage` out."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import compile_library, read_file
from shapedsl.llm import coverage
from shapedsl.llm.cassette import Cassette, CassetteError
from shapedsl.llm.client import ClientConfig, LLMClient, LLMError
from shapedsl.llm.options import DESIGN, ConfigError
from shapedsl.llm.pipeline import BASELINE_STAGES, run_design
from shapedsl.llm.run import STAGES, Run

def _fail(message: str, code: int, command: str = "design") -> None:
    click.echo(f"shapedsl {command}: {message}", err=True)
    sys.exit(code)


def _stages(stages: str, baseline: bool) -> tuple[str, ...]:
    if baseline:
        return BASELINE_STAGES
    if stages.strip() == "all":
        return STAGES
    chosen = tuple(s.strip() for s in stages.split(",") if s.strip())
    bad = [s for s in chosen if s not in STAGES]
    if bad:
        _fail(f"--stages: unknown stage(s) {', '.join(bad)} (known: {', '.join(STAGES)})", 2)
    return chosen


def _settings(ctx: click.Context, config_path: str | None, replay_dir: str | None) -> dict:
    """Models, client configuration and pipeline settings: options > --config > defaults."""
    if config_path is None and replay_dir and (Path(replay_dir) / "config.toml").is_file():
        config_path = str(Path(replay_dir) / "config.toml")     # the models the cassette answers
    try:
        built = DESIGN.build(ctx, DESIGN.read(config_path))
    except ConfigError as exc:
        _fail(f"--config {config_path}: {exc}", 2)
    models = built["models"]
    if not models.default and not all(getattr(models, s) for s in ("describe", "interface", "apps_first", "apps_extra",
                                                                     "implementations", "sampler")):
        _fail("no model: pass --model (or [models] default in --config, or $SHAPEDSL_MODEL)", 2)
    return built


def _client(config: ClientConfig, record_dir: str | None, replay_dir: str | None) -> LLMClient:
    try:
        cassette = Cassette(replay_dir, "replay") if replay_dir else Cassette(record_dir, "record") if record_dir else None
    except CassetteError as exc:
        _fail(str(exc), 2)
    return LLMClient(config, cassette)


def _summary_line(summary: dict, out: str) -> str:
    fv = summary.get("functions_validated")
    return (f"done: {summary['calls']} calls ({summary['replayed']} from the cassette, {summary['retries']} retries), "
            f"{summary['prompt_tokens'] + summary['completion_tokens']} tokens, {summary['seconds_total']:.1f} s"
            + (f", {fv}/{summary['functions']} functions validated" if fv is not None else "") + f"; wrote {out}/")


def _option(name: str, *decls: str, **kwargs):
    """An option that a --config file can also set: its default is the one in DESIGN's tables."""
    return click.option(*decls, name, default=DESIGN.default(name), **kwargs)


@click.command("design")
@click.option("--intent", required=True, type=click.Path(exists=True, dir_okay=False), help="The design intent (design.md).")
@click.option("--shapes", "shapes_dir", type=click.Path(exists=True, file_okay=False),
              help="Folder of seed shape files (shapes/*.json, docs/seed-format.md).")
@click.option("--out", required=True, type=click.Path(file_okay=False), help="Output seed directory (the state: rerun to resume).")
@_option("model", "--model", help="Model for every stage without its own [default: $SHAPEDSL_MODEL].")
@_option("vlm_model", "--vlm-model", help="Vision model for the shape descriptions [default: --model].")
@_option("model_apps_extra", "--model-apps-extra",
         help="Model for the applications after the first per shape (the paper's cheaper model) [default: --model].")
@click.option("--config", "config_path", default=None, type=click.Path(dir_okay=False),
              help="TOML file: [models] per stage, [client], [pipeline] (docs/llm.md); options given here win over it.")
@_option("base_url", "--base-url", help="OpenAI-compatible endpoint, e.g. http://localhost:8000/v1. Key: $OPENAI_API_KEY.")
@click.option("--record", "record_dir", default=None, type=click.Path(file_okay=False), help="Write every request and response to this cassette.")
@click.option("--replay", "replay_dir", default=None, type=click.Path(file_okay=False),
              help="Answer every request from this cassette, fully offline; a missing request is an error.")
@click.option("--stages", default="all", show_default=True,
              help="Comma-separated: describe,interface,applications,implementations,validate,sampler (or all).")
@click.option("--baseline", is_flag=True, help="LLM-only baseline: the interface, then implementations from the descriptions alone.")
@_option("k_apps", "--k-apps", show_default=True, type=click.IntRange(1, 50), help="Applications per seed shape (K_A).")
@_option("k_impls", "--k-impls", show_default=True, type=click.IntRange(1, 20), help="Implementations per function (K_I).")
@_option("repair_rounds", "--repair-rounds", show_default=True, type=click.IntRange(0, 10), help="Check-and-repair rounds per answer.")
@_option("sampler_rounds", "--sampler-rounds", show_default=True, type=click.IntRange(0, 10), help="Coverage feedback rounds.")
@_option("max_calls", "--max-calls", type=click.IntRange(1), help="Budget: chat calls in this run.")
@_option("max_total_tokens", "--max-tokens", type=click.IntRange(1), help="Budget: prompt + completion tokens in this run.")
@_option("concurrency", "--concurrency", show_default=True, type=click.IntRange(1, 64), help="Requests in flight at once.")
@_option("timeout", "--timeout", show_default=True, type=click.FloatRange(0.1), help="Seconds per request.")
@_option("retries", "--retries", show_default=True, type=click.IntRange(0, 20), help="Retries on 429, 5xx, timeouts, connection errors.")
@click.option("--json", "as_json", is_flag=True, help="Print the summary as JSON on stdout.")
@click.pass_context
def design(ctx, intent, shapes_dir, out, config_path, record_dir, replay_dir, stages, baseline, as_json, **_layered):
    """Run ShapeLib's LLM stages (a)-(c), validation and the sampler against a model endpoint."""
    if record_dir and replay_dir:
        _fail("--record and --replay exclude each other", 2)
    built = _settings(ctx, config_path, replay_dir)
    chosen = _stages(stages, baseline)
    if shapes_dir is None and not baseline and set(chosen) - {"interface"}:
        _fail("--shapes is needed for every stage but the interface (or use --baseline)", 2)
    client = _client(built["client"], record_dir, replay_dir)
    r = Run(Path(out), client, built["models"], built["pipeline"], progress=lambda s: click.echo(s, err=True))
    try:
        summary = run_design(r, Path(intent), Path(shapes_dir) if shapes_dir else None, chosen,
                             echo=lambda s: click.echo(s, err=True))
    except LLMError as exc:
        _fail(f"{exc} (finished steps are kept in {out}; rerun to resume)", 1)
    except ShapeDSLError as exc:
        _fail(f"{exc.render() if exc.diagnostics else exc}", 1)
    except KeyboardInterrupt:
        _fail(f"interrupted (finished steps are kept in {out}; rerun to resume)", 130)
    click.echo(json.dumps(summary, indent=1, sort_keys=True) if as_json else _summary_line(summary, out))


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
