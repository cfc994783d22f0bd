"""Shapes to infer programs for, from files: seed-format shape JSON (or ``shapedsl run`` parts
JSON), PartNet part-box records (``.json`` list or ``.jsonl``, normalised as seed shapes are),
meshes (unstructured models only), or a folder of any of these."""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Optional

import numpy as np

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.values import Part

MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")
SHAPE_SUFFIXES = (".json", ".jsonl")


@dataclass
class ShapeItem:
    id: str
    parts: Optional[list] = None          # cuboid shapes
    points: Optional[np.ndarray] = None   # meshes (surface points)
    error: Optional[str] = None           # why this item could not be read


def _record_parts(obj: dict, where: str) -> list[Part]:
    """Parts of one JSON object: a seed shape / parts JSON as stored, a PartNet record (with
    ``category`` and no ``normalization``) normalised as the seed importer does."""
    from shapedsl.geometry.io import parts_from_json
    if "normalization" not in obj and "category" in obj and isinstance(obj.get("parts"), list):
        from shapedsl.seeds.importers import SeedPart, normalise
        raw = parts_from_json(obj, where).parts
        stored, _, _ = normalise([SeedPart.of(p) for p in raw])
        return [s.part() for s in stored]
    return parts_from_json(obj, where).parts


def _items_of_json(path: Path) -> Iterator[ShapeItem]:
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".jsonl":
        objs = []
        for n, line in enumerate(text.splitlines(), 1):
            if line.strip():
                try:
                    objs.append((json.loads(line), f"{path}:{n}"))
                except ValueError as exc:
                    yield ShapeItem(f"{path.stem}_{n}", error=f"{path}:{n}: malformed JSON: {exc}")
    else:
        try:
            data = json.loads(text)
        except ValueError as exc:
            yield ShapeItem(path.stem, error=f"{path}: malformed JSON: {exc}")
            return
        if isinstance(data, list) and data and all(isinstance(d, dict) and "parts" in d for d in data):
            objs = [(d, f"{path}: record {i}") for i, d in enumerate(data)]
        else:
            objs = [(data, str(path))]
    for k, (obj, where) in enumerate(objs):
        rid = obj.get("id") if isinstance(obj, dict) and isinstance(obj.get("id"), str) else None
        rid = rid or (path.stem if len(objs) == 1 else f"{path.stem}_{k}")
        try:
            yield ShapeItem(_safe_id(rid), parts=_record_parts(obj, where))
        except (ShapeDSLError, ValueError, TypeError) as exc:
            yield ShapeItem(_safe_id(rid), error=str(exc))


def _safe_id(rid: str) -> str:
    keep = "".join(c if c.isalnum() or c in "-_." else "_" for c in rid)[:100].lstrip(".")
    return keep or "shape"


def read_inputs(paths, seed: int = 0) -> list[ShapeItem]:
    """Every shape named by ``paths`` (files or folders), in order."""
    files: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            files += sorted(f for f in p.iterdir() if f.suffix.lower() in SHAPE_SUFFIXES + MESH_SUFFIXES)
        elif p.exists():
            files.append(p)
        else:
            raise ShapeDSLError(f"{p}: no such file or folder")
    items: list[ShapeItem] = []
    for f in files:
        if f.suffix.lower() in MESH_SUFFIXES:
            from shapedsl.trainer.unstructured import mesh_points
            try:
                items.append(ShapeItem(_safe_id(f.stem), points=mesh_points(f, seed)))
            except Exception as exc:     # trimesh raises many types for unreadable meshes
                items.append(ShapeItem(_safe_id(f.stem), error=f"{f}: cannot read mesh: {exc}"))
        elif f.suffix.lower() in SHAPE_SUFFIXES:
            try:
                items += list(_items_of_json(f))
            except (OSError, UnicodeDecodeError) as exc:
                items.append(ShapeItem(_safe_id(f.stem), error=f"{f}: cannot read: {exc}"))
        else:
            items.append(ShapeItem(_safe_id(f.stem), error=f"{f}: expected a shape JSON, JSONL or a mesh file"))
    seen: dict[str, int] = {}
    for it in items:                      # unique output names
        if it.id in seen:
            seen[it.id] += 1
            it.id = f"{it.id}_{seen[it.id]}"
        else:
            seen[it.id] = 0
    return items
