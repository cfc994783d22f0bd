"""`shapedsl import`: seed shapes from PartNet box records or PartNet's hierarchical JSON."""
from __future__ import annotations

from pathlib import Path

import click

from shapedsl.seeds.importers import load_partnet_boxes, load_partnet_hierarchy, write_shape


@click.group("import")
def import_group():
    """Import seed shapes (normalised, one JSON per shape) into a seed directory."""


@import_group.command("partnet")
@click.argument("records", type=click.Path(exists=True, dir_okay=False))
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False),
              help="Seed directory; shapes go to OUT/shapes/<id>.json.")
@click.option("--id", "ids", multiple=True, help="A record id (repeatable), e.g. chair_2759.")
@click.option("--ids-file", type=click.Path(dir_okay=False), help="A file of ids, one a line.")
@click.option("--label", "labels", multiple=True, help="Keep shapes having all these labels (repeatable).")
@click.option("--category", default=None, help="Keep one category (chair, table, storage).")
@click.option("--max-parts", default=20, show_default=True, type=click.IntRange(1, 10_000))
@click.option("--limit", default=None, type=click.IntRange(1), help="Import at most this many shapes.")
def import_partnet(records, out_dir, ids, ids_file, labels, category, max_parts, limit):
    """PartNet part-box records (labelled.json / unlabelled.jsonl)."""
    query = set(labels) if labels else None
    shapes = load_partnet_boxes(records, ids=list(ids) or None, label_query=query, list_file=ids_file,
                                max_parts=max_parts, category=category)
    if limit is not None:
        shapes = shapes[:limit]
    for shape in shapes:
        write_shape(shape, Path(out_dir) / "shapes" / f"{shape.id}.json")
    click.echo(f"imported {len(shapes)} shape(s) into {Path(out_dir) / 'shapes'}")


@import_group.command("hierarchy")
@click.argument("files", nargs=-1, required=True, type=click.Path(exists=True, dir_okay=False))
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False))
@click.option("--depth", default=None, type=click.IntRange(0), help="Take the nodes at this depth (default: the leaves).")
@click.option("--max-parts", default=20, show_default=True, type=click.IntRange(1, 10_000))
def import_hierarchy(files, out_dir, depth, max_parts):
    """PartNet / StructureNet hierarchies: boxes made axis-aligned, tilt reported per part."""
    for f in files:
        shape = load_partnet_hierarchy(f, depth=depth, max_parts=max_parts)
        write_shape(shape, Path(out_dir) / "shapes" / f"{shape.id}.json")
        worst = max((p.tilt_deg or 0.0) for p in shape.parts)
        click.echo(f"{f}: {shape.id}, {len(shape.parts)} parts, largest dropped tilt {worst:.1f} deg")
        for p in shape.parts:
            if (p.tilt_deg or 0.0) > 1.0:
                click.echo(f"  {p.label_path or p.label}: tilt {p.tilt_deg:.1f} deg dropped")
