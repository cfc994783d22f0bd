"""The ``shapedsl`` command: a thin layer over the library.  Reports own the exit codes:
0 success, 1 the input has errors, 2 usage or I/O errors.  No command prints a traceback for
bad input; an unexpected internal error prints one line and exits 3."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from shapedsl.diagnostics import ShapeDSLError, read_source


def _fail(message: str, code: int = 2):
    click.echo(f"shapedsl: {message}", err=True)
    sys.exit(code)


def _sources(exc: ShapeDSLError) -> dict[str, str]:
    """The text of every file a diagnostic points into, for source lines and carets."""
    out = {}
    for d in exc.diagnostics:
        if d.span.file not in out and (text := read_source(d.span.file)) is not None:
            out[d.span.file] = text
    return out


# Commands whose modules import heavy optional dependencies (openai, torch) are loaded only
# when they run, so `shapedsl check` starts fast and a missing extra fails with a hint.
_LAZY_COMMANDS = {
    "design": ("shapedsl.llm.commands", "design", "llm",
               "Run ShapeLib's LLM stages (a)-(c) and the sampler against a model endpoint."),
    "sampler-report": ("shapedsl.llm.commands", "sampler_report", "llm",
                       "Print the coverage report of a sampler over a library."),
    "train": ("shapedsl.trainer.commands", "train", "trainer", "Train a recognition network on sampled programs."),
    "infer": ("shapedsl.trainer.commands", "infer", "trainer", "Infer programs for shapes with a trained network."),
    "eval": ("shapedsl.evaluate.commands", "eval_command", "trainer",
             "Score a library and network on held-out shapes (the paper's Tables 1 and 3)."),
    "llm-only-library": ("shapedsl.evaluate.commands", "llm_only_library", "trainer",
                         "Make a `design --baseline` output a library directory for train and eval."),
}


class _Group(click.Group):
    def list_commands(self, ctx):
        return sorted(set(super().list_commands(ctx)) | set(_LAZY_COMMANDS))

    def get_command(self, ctx, name):
        command = super().get_command(ctx, name)
        if command is not None or name not in _LAZY_COMMANDS:
            return command
        module, attr, extra, _ = _LAZY_COMMANDS[name]
        import importlib
        try:
            command = getattr(importlib.import_module(module), attr)
        except ImportError as exc:
            _fail(f"'{name}' needs the '{extra}' extra ({exc}); install it with: pip install 'shapedsl[{extra}]'")
        self.add_command(command, name)
        return command

    def format_commands(self, ctx, formatter):
        """The listing in --help names the lazy commands without importing them."""
        rows = []
        for name in self.list_commands(ctx):
            if name in _LAZY_COMMANDS and name not in self.commands:
                rows.append((name, _LAZY_COMMANDS[name][3]))
            else:
                command = self.get_command(ctx, name)
                if command is not None and not command.hidden:
                    rows.append((name, command.get_short_help_str(formatter.width - 6 - max(map(len, self.list_commands(ctx))))))
        if rows:
            with formatter.section("Commands"):
                formatter.write_dl(rows)

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except (click.exceptions.Exit, click.exceptions.Abort, click.ClickException, SystemExit):
            raise
        except ShapeDSLError as exc:
            click.echo(exc.render(_sources(exc)), err=True)
            sys.exit(2 if any(d.code == "SD007" for d in exc.diagnostics) else 1)
        except KeyboardInterrupt:
            _fail("interrupted", 130)
        except Exception as exc:  # pragma: no cover - a bug in shapedsl, not in the input
            _fail(f"internal error: {type(exc).__name__}: {exc} (please report this)", 3)


@click.group(cls=_Group)
@click.version_option(package_name="shapedsl")
def main():
    """shapedsl: compile, check and run LLM-authored shape libraries."""


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--json", "as_json", is_flag=True, help="Print one versioned JSON document on stdout.")
@click.option("--probes", default=8, show_default=True, type=click.IntRange(0, 1000),
              help="Seeded random parameter sets per function (besides the defaults).")
@click.option("--seed", default=0, show_default=True, type=int, help="Seed for the probe parameter sets.")
@click.option("--allow-python", is_flag=True,
              help="Run functions outside the subset under RestrictedPython in a worker process.")
def check(files, as_json, probes, seed, allow_python):
    """Check library files: syntax, subset, names, doc-strings, and dynamic probes."""
    from shapedsl.check import check_files
    report = check_files(list(files), probes=probes, seed=seed, allow_python=allow_python)
    if as_json:
        click.echo(json.dumps(report.to_json(), indent=2))
    else:
        click.echo(report.render())
    sys.exit(report.exit_code)


@main.command()
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("--function", "-f", "function", default=None, help="Library function to call (default: program()).")
@click.option("--frame", default="1,1,1,0,0,0", show_default=True,
              help="CoordFrame for --function: width,height,depth,x,y,z.")
@click.option("--param", "-p", multiple=True, help="name=value (a Python literal), repeatable.")
@click.option("--seed", default=0, show_default=True, type=int, help="Seed of this run's random generator.")
def run(file, function, frame, param, seed):
    """Run a program (or one library function) and print its parts as JSON."""
    from shapedsl.runtime.arguments import check_arguments, frame_from_cli, parse_cli_value
    from shapedsl.library import load_library, load_program
    kwargs = {}
    for item in param:
        if "=" not in item:
            _fail(f"--param expects name=value, got {item[:60]!r}")
        k, v = item.split("=", 1)
        k = k.strip()
        if k in kwargs:
            _fail(f"--param {k} is given twice")
        try:
            kwargs[k] = parse_cli_value(v)
        except ValueError as exc:
            _fail(f"--param {k}: {exc}")
    if function is None:
        if kwargs:
            _fail("--param needs --function (a program takes no parameters)")
        parts = load_program(file).execute(seed=seed)
    else:
        try:
            cf = frame_from_cli(frame)
        except ValueError as exc:
            _fail(f"--frame {frame!r}: {exc}")
        lib = load_library(file)
        info = lib.functions.get(function)
        if info is not None and info.kind == "library":
            try:
                for w in check_arguments(info, (), kwargs):
                    click.echo(f"shapedsl: warning: {w}", err=True)
            except ShapeDSLError as exc:
                _fail(f"--param: {exc}")
        parts = lib.call(function, cf, seed=seed, **kwargs)
    click.echo(json.dumps({"parts": [p.to_json() for p in parts]}, indent=1))


@main.command()
@click.option("--seed", "seed_dir", required=True, type=click.Path(file_okay=False),
              help="Seed directory (docs/seed-format.md).")
@click.option("--out", "out_dir", default=None, type=click.Path(file_okay=False),
              help="Output directory [default: out/<seed directory name>].")
@click.option("--jobs", default=None, type=click.IntRange(1, 64),
              help="Worker processes, one implementation at a time each, then the pictures "
                   "[default: the number of CPUs].")
@click.option("--max-params", default=10_000, show_default=True, type=click.IntRange(1, 1_000_000),
              help="Cap on the expanded parameter set per function.")
@click.option("--gap", default=0.025, show_default=True, type=click.FloatRange(0, 10),
              help="Minimum gap when merging proposed float values.")
@click.option("--threshold", default=0.25, show_default=True, type=click.FloatRange(0, 10),
              help="Largest corner distance of a valid match (unit-sphere frame).")
@click.option("--reference", is_flag=True,
              help="Run every implementation on the reference path and match with scipy (no numba).")
@click.option("--compile-all", is_flag=True,
              help="Run every implementation the numba backend accepts on the jitted path, with no compile "
                   "threshold (the rest are reported with the reason) [default: compile only where a grid "
                   "is big enough to pay for it; see docs/validate-speed.md].")
@click.option("--allow-python", is_flag=True,
              help="Keep proposals outside the subset: run them under RestrictedPython in a worker process.")
@click.option("--force", is_flag=True, help="Recompute even if the inputs are unchanged.")
@click.option("--json", "as_json", is_flag=True, help="Print the report summary as JSON on stdout.")
def validate(seed_dir, out_dir, jobs, max_params, gap, threshold, reference, compile_all, allow_python, force,
             as_json):
    """Validate proposed implementations against seed shapes (ShapeLib stage d).

    Skipped shape files and notes (applications that do not compile, calls skipped) are printed
    on stderr.  Exit status: 0 done; 1 done, but a seed shape file could not be read and was
    skipped; 2 usage errors or an unusable seed directory."""
    from shapedsl.validate.runner import run_validate
    report, reused = run_validate(seed_dir, out_dir, jobs=jobs, max_params=max_params, gap=gap,
                                  threshold=threshold, fast=not reference, force=force, allow_python=allow_python,
                                  **({"compile_threshold": 0} if compile_all else {}))
    from shapedsl.validate.report import console_notes, exit_code, table
    if as_json:
        click.echo(json.dumps(report["summary"], indent=2))
    else:
        click.echo(table(report))
        out = out_dir or str(Path("out") / Path(seed_dir).resolve().name)
        click.echo(("reused the results in " if reused else "wrote ") + f"{out}/ (report.json, library.py, programs/)")
    for line in console_notes(report):
        click.echo(line, err=True)
    sys.exit(exit_code(report))


from shapedsl.geometry.commands import COMMANDS as _GEOMETRY_COMMANDS  # noqa: E402

from shapedsl.seeds.commands import import_group as _import_group  # noqa: E402

for _command in _GEOMETRY_COMMANDS:
    main.add_command(_command)
main.add_command(_import_group)


if __name__ == "__main__":  # pragma: no cover
    main()
