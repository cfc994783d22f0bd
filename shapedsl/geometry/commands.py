"""The geometry commands of the ``shapedsl`` CLI, as plain ``click.Command`` objects in
:data:`COMMANDS` for the main group to add (``for c in COMMANDS: main.add_command(c)``).

    shapedsl export PROGRAM|PARTS.json -o OUT.{glb,gltf,obj,stl,ply,3mf} [--no-union] [--restore-scale]
                    [--up y|z] [--units UNIT] [--scale S]
    shapedsl render PROGRAM|PARTS.json|SEED_DIR -o OUT.png [--by function|label] [--compare OTHER]
                    [--title T ...] [--size PX] [--limit N]
    shapedsl metrics A B [--json]
    shapedsl deform MESH --from A.py --to B.py -o OUT

Problems with the input raise :class:`~shapedsl.diagnostics.ShapeDSLError` subclasses, which the
main group prints as one message (exit 1); usage errors are click's (exit 2).
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import click

from shapedsl.geometry.palette import BY_CHOICES

_SOURCE = click.Path(exists=True, dir_okay=False)


def _export(source: str, output: str, no_union: bool, restore_scale: bool, by: str, seed: int,
            up: str | None, units: str | None, scale: float) -> None:
    """Write a program's (or parts file's) parts as a mesh: .glb .gltf .obj .stl .ply .3mf.

    GLB and glTF hold one node per part, named by its label and coloured by its function;
    3MF, OBJ, STL and PLY hold the watertight union (every part's box with --no-union; 3MF
    colours the union's triangles by part).  One coordinate unit is one metre: 3MF is written
    z up in millimetres, the others y up in metres, unless --up / --units say otherwise."""
    from shapedsl.geometry.frames import output_frame
    from shapedsl.geometry.io import load_shape
    from shapedsl.geometry.mesh import export
    try:
        output_frame(Path(output).suffix.lower().lstrip("."), up, units, scale)
    except ValueError as exc:
        raise click.UsageError(str(exc)) from None
    t0 = time.perf_counter()
    shape = load_shape(source, seed)
    restore = None
    if restore_scale:
        if shape.normalization is None:
            from shapedsl.geometry._common import GeometryInputError
            raise GeometryInputError(f"{source}: --restore-scale: this file carries no normalization "
                                     "(seed shapes, and programs/<id>.py beside shapes/<id>.json, do)")
        restore = shape.normalization
    path = export(shape.parts, output, union=not no_union, restore=restore, by=by, isolate=True,
                  up=up, units=units, scale=scale)
    click.echo(f"wrote {path} ({len(shape.parts)} parts, {time.perf_counter() - t0:.2f} s)")


def _render(source: str, output: str, by: str, compare: str | None, titles: tuple[str, ...],
            size: int | None, limit: int, seed: int) -> None:
    """Render a shape as a PNG (three-quarter view, shaded cuboids, legend).

    --compare draws a second shape beside it at the same scale (titles: target, prediction).
    SOURCE may be a seed directory: its shapes/*.json in a grid (the first --limit, by file
    name), coloured by label, --size pixels a cell, --title over the sheet, progress on
    stderr."""
    from shapedsl.geometry.io import load_parts
    from shapedsl.geometry.render import render, render_seed_dir, seed_shape_files
    if Path(source).is_dir():
        if compare:
            raise click.UsageError("--compare does not apply to a seed directory")
        if len(titles) > 1:
            raise click.UsageError("a seed directory sheet takes one --title")
        n = min(len(seed_shape_files(source)), limit or 10 ** 9)
        with click.progressbar(length=2 * n, label=f"{n} shapes", file=sys.stderr) as bar:
            path = render_seed_dir(source, output, by="label" if by is None else by, cell=size or 256,
                                   title=titles[0] if titles else None, limit=limit or None,
                                   progress=bar.update)
        click.echo(f"wrote {path} ({n} shapes)")
        return
    size = size or 512
    parts = load_parts(source, seed)
    other = load_parts(compare, seed) if compare else None
    path = render(parts, output, by=by or "function", compare=other, titles=list(titles) or None, size=size)
    click.echo(f"wrote {path}")


def _metrics(a: str, b: str, as_json: bool, points: int, tau: float, resolution: int, seed: int,
             squared: bool) -> None:
    """Compare target A with prediction B: Chamfer distance, F-score at tau, voxel IoU.

    Chamfer = mean nearest distance from A's surface points to B plus from B's to A
    (unsquared unless --squared), in the normalised frame."""
    from shapedsl.geometry.io import load_parts
    from shapedsl.geometry.metrics import compare
    m = compare(load_parts(a, seed), load_parts(b, seed), n_points=points, tau=tau,
                resolution=resolution, seed=seed, squared=squared)
    if as_json:
        click.echo(json.dumps({"version": 1, "a": a, "b": b, **m.to_json()}, indent=2))
        return
    kind = "squared" if squared else "unsquared"
    click.echo(f"chamfer   {m.chamfer:.6f}  ({kind}; A->B {m.chamfer_a_to_b:.6f}, B->A {m.chamfer_b_to_a:.6f})")
    click.echo(f"f-score   {m.fscore:.4f}  (tau {m.tau:g}; precision {m.precision:.4f}, recall {m.recall:.4f})")
    click.echo(f"voxel iou {m.iou:.4f}  ({m.resolution}^3 over [-1, 1]^3)")


def _deform(mesh: str, from_: str, to: str, output: str, power: float, seed: int) -> None:
    """Deform MESH by two executions of a program: the --from parts are the cage, the --to
    parts (matched by position) say where each cuboid goes."""
    from shapedsl.geometry.deform import deform_file
    path = deform_file(mesh, from_, to, output, power=power, seed=seed)
    click.echo(f"wrote {path}")


_seed = click.Option(["--seed"], default=0, show_default=True, type=int,
                     help="Seed of the program run (and of the point sampling for metrics).")

export_command = click.Command(
    "export", callback=_export, help=_export.__doc__, params=[
        click.Argument(["source"], type=_SOURCE),
        click.Option(["-o", "--output"], required=True, type=click.Path(dir_okay=False),
                     help="Output mesh: .glb .gltf .obj .stl .ply or .3mf."),
        click.Option(["--no-union"], is_flag=True, help="One box per part instead of the union."),
        click.Option(["--restore-scale"], is_flag=True,
                     help="Map normalised coordinates back to the seed shape's original ones."),
        click.Option(["--by"], type=click.Choice(BY_CHOICES), default="function", show_default=True,
                     help="Colour parts by producing function or by label."),
        click.Option(["--up"], type=click.Choice(["y", "z"]), default=None,
                     help="The up axis in the file [default: z for .3mf, y otherwise]; z turns "
                          "shapedsl's y up into z up, the front facing -y."),
        click.Option(["--units"], default=None, metavar="UNIT",
                     help="Length unit of the written numbers, one coordinate unit being a metre: "
                          "micron, millimeter (mm), centimeter (cm), inch, foot, meter (m) "
                          "[default: millimeter for .3mf, which declares it; meter otherwise]."),
        click.Option(["--scale"], type=click.FloatRange(min=0, min_open=True), default=1.0, show_default=True,
                     help="Multiply the coordinates first (after --restore-scale)."),
        _seed])

render_command = click.Command(
    "render", callback=_render, help=_render.__doc__, params=[
        click.Argument(["source"], type=click.Path(exists=True)),
        click.Option(["-o", "--output"], required=True, type=click.Path(dir_okay=False), help="Output .png."),
        click.Option(["--by"], type=click.Choice(BY_CHOICES), default=None,
                     help="Colour by function (default) or label (default for a seed directory)."),
        click.Option(["--compare"], type=_SOURCE, default=None, help="A second shape, drawn beside the first."),
        click.Option(["--title", "titles"], multiple=True, help="Panel title (repeat once per panel)."),
        click.Option(["--size"], type=click.IntRange(64, 4096), default=None,
                     help="Panel size in pixels [default: 512; 256 a cell of a seed directory sheet]."),
        click.Option(["--limit"], type=click.IntRange(0), default=100, show_default=True,
                     help="Seed directory: draw the first N shapes (0: all)."),
        _seed])

metrics_command = click.Command(
    "metrics", callback=_metrics, help=_metrics.__doc__, params=[
        click.Argument(["a"], type=_SOURCE), click.Argument(["b"], type=_SOURCE),
        click.Option(["--json", "as_json"], is_flag=True, help="Print one JSON document."),
        click.Option(["--points"], type=click.IntRange(1, 1_000_000), default=10_000, show_default=True,
                     help="Surface points sampled per shape."),
        click.Option(["--tau"], type=click.FloatRange(min=0, min_open=True), default=0.03, show_default=True,
                     help="F-score distance threshold (normalised units)."),
        click.Option(["--resolution"], type=click.IntRange(1, 512), default=64, show_default=True,
                     help="Voxel grid resolution for IoU."),
        click.Option(["--squared"], is_flag=True, help="Chamfer of squared distances."),
        _seed])

deform_command = click.Command(
    "deform", callback=_deform, help=_deform.__doc__, params=[
        click.Argument(["mesh"], type=_SOURCE),
        click.Option(["--from", "from_"], required=True, type=_SOURCE,
                     help="Source execution (program or parts JSON)."),
        click.Option(["--to"], required=True, type=_SOURCE, help="Target execution (same part count)."),
        click.Option(["-o", "--output"], required=True, type=click.Path(dir_okay=False), help="Output mesh."),
        click.Option(["--power"], type=click.FloatRange(min=0, min_open=True), default=2.0, show_default=True,
                     help="Inverse-distance power for vertices outside every cuboid."),
        _seed])

#: The commands to add to the ``shapedsl`` group.
COMMANDS: list[click.Command] = [export_command, render_command, metrics_command, deform_command]
