"""`shapedsl import`: seed shapes from PartNet box records or PartNet's hierarchical JSON."""
from __future__ import annotations

import sys
from pathlib import Path
from typing import Sequence

import click

from shapedsl.seeds.importers import load_partnet_hierarchy, select_partnet_boxes, write_shape


@click.group("import")
def import_group():
    """Import seed shapes (normalised, one JSON per shape) into a seed directory."""


#: ``import partnet``'s exit code when selected records were skipped for having too many parts
#: (the others were imported).
EXIT_SKIPPED = 1


def _id_args(values: Sequence[str]) -> tuple[list[str], list[str]]:
    """``--ids`` values: comma-separated ids, or ``@FILE`` (ids one a line or comma-separated)."""
    ids, files = [], []
    for value in values:
        if value.startswith("@"):
            if not Path(value[1:]).is_file():
                raise click.BadParameter(f"{value[1:]!r} is not a file", param_hint="--ids")
            files.append(value[1:])
        else:
            ids += [i.strip() for i in value.split(",") if i.strip()]
    return ids, files


def _unknown(what: str, asked: Sequence[str], known: Sequence[str], records: str) -> None:
    missing = [a for a in asked if a not in known]
    if missing:
        shown = ", ".join(known[:60]) + (f", ... ({len(known)} in all)" if len(known) > 60 else "")
        raise click.UsageError(f"{what} {', '.join(map(repr, missing))} not in {records} "
                               f"(it has: {shown or 'none'})")


@import_group.command("partnet")
@click.argument("records", type=click.Path(exists=True, dir_okay=False))
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False),
              help="Seed directory; shapes go to OUT/shapes/<id>.json.")
@click.option("--ids", "--id", "ids", multiple=True, metavar="IDS|@FILE",
              help="Record ids, comma-separated (e.g. chair_2759,chair_41), or @FILE with one id a "
                   "line; repeatable; imported in this order.")
@click.option("--label", "labels", multiple=True, help="Keep shapes having all these labels (repeatable).")
@click.option("--category", default=None, help="Keep one category (chair, table, storage).")
@click.option("--max-parts", default=20, show_default=True, type=click.IntRange(1, 10_000),
              help="Skip (and count) selected records with more parts.")
@click.option("--limit", default=None, type=click.IntRange(1), help="Import at most this many shapes.")
def import_partnet(records, out_dir, ids, labels, category, max_parts, limit):
    """PartNet part-box records (labelled.json / unlabelled.jsonl).

    Exit status: 0 all selected records imported; 1 some were skipped for having more than
    --max-parts parts (the rest were imported) or the records are malformed; 2 usage errors,
    including a --category or --label the records do not have."""
    id_list, id_files = _id_args(ids)
    sel = select_partnet_boxes(records, ids=id_list or None, label_query=set(labels) or None,
                               list_files=id_files, max_parts=max_parts, category=category)
    _unknown("category", [category] if category else [], sel.categories, records)
    _unknown("label", labels, sel.labels, records)
    shapes = sel.shapes if limit is None else sel.shapes[:limit]
    for shape in shapes:
        write_shape(shape, Path(out_dir) / "shapes" / f"{shape.id}.json")
    click.echo(f"imported {len(shapes)} shape(s) into {Path(out_dir) / 'shapes'}")
    if sel.too_large:
        named = ", ".join(f"{rid} ({n})" for rid, n in sel.too_large[:10])
        more = f", ... and {len(sel.too_large) - 10} more" if len(sel.too_large) > 10 else ""
        click.echo(f"skipped {len(sel.too_large)} record(s) with more than --max-parts={max_parts} "
                   f"parts: {named}{more}", err=True)
        sys.exit(EXIT_SKIPPED)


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
