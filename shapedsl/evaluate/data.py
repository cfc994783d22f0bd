"""Held-out shapes for evaluation: read from PartNet box records or a seed-format folder, with
the library's own seed shapes left out by id and by PartNet group (near-duplicate families).

Every shape comes normalised as the seed format stores it (bounding box centred at the origin,
farthest part corner at radius 1), the frame the library, its seed programs and the recognition
networks work in.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Optional, Sequence

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.seeds.importers import Shape, load_partnet_boxes, read_shape
from shapedsl.values import Part

_GROUPS = re.compile(r"groups: ([\w-]+(?:, [\w-]+)*)")


class EvalInputError(ShapeDSLError):
    """A bad input to ``shapedsl eval`` (missing file, empty selection, ...): a usage error."""


@dataclass(frozen=True)
class HeldOut:
    """One evaluation shape: its id, category, labelled parts and PartNet groups."""
    id: str
    category: str
    parts: tuple[Part, ...]          # normalised; ``name`` is the PartNet label
    groups: frozenset[str]


def groups_of(shape: Shape) -> frozenset[str]:
    """The PartNet groups a shape belongs to, as the importer records them in its description
    (``...; groups: group_3_cat_chair_diff_amg, ...``); empty when it names none."""
    m = _GROUPS.search(shape.description or "")
    return frozenset(m.group(1).split(", ")) if m else frozenset()


def _held_out(shape: Shape) -> HeldOut:
    parts = tuple(p.part() for p in shape.parts)
    return HeldOut(shape.id, shape.category, parts, groups_of(shape))


def read_source(source: str | Path, category: Optional[str] = None) -> list[HeldOut]:
    """Shapes from ``labelled.json`` (a JSON list of records), a ``.jsonl`` of records, or a
    seed-format ``shapes/`` folder (``*.json`` shape files), in file order."""
    path = Path(source)
    if not path.exists():
        raise EvalInputError(f"{path}: no such file or folder (expected PartNet box records "
                             "(.json / .jsonl) or a seed-format shapes/ folder)")
    if path.is_dir():
        folder = path / "shapes" if (path / "shapes").is_dir() else path
        files = sorted(folder.glob("*.json"))
        if not files:
            raise EvalInputError(f"{folder}: no shape files (*.json)")
        shapes = [read_shape(f) for f in files]
        if category is not None:
            shapes = [s for s in shapes if s.category == category]
    elif path.suffix in (".json", ".jsonl"):
        shapes = load_partnet_boxes(path, category=category)
    else:
        raise EvalInputError(f"{path}: expected a .json or .jsonl file of PartNet box records, "
                             "or a seed-format shapes/ folder")
    return [_held_out(s) for s in shapes]


def exclude_seeds(shapes: Iterable[HeldOut], seeds: Sequence[Shape], by_group: bool = True
                  ) -> tuple[list[HeldOut], int]:
    """Drop every shape that is a seed shape (same id) or, with ``by_group``, shares a PartNet
    group with one.  Returns the kept shapes and how many were dropped."""
    ids = {s.id for s in seeds}
    groups = set().union(*(groups_of(s) for s in seeds)) if seeds and by_group else set()
    kept, dropped = [], 0
    for s in shapes:
        if s.id in ids or (s.groups & groups):
            dropped += 1
        else:
            kept.append(s)
    return kept, dropped


__all__ = ["EvalInputError", "HeldOut", "exclude_seeds", "groups_of", "read_source"]
