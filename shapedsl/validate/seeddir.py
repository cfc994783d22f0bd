"""Loading a seed directory (docs/seed-format.md): shapes, interface, applications,
implementation proposals.  Every problem names the file and what is wrong."""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.seeds.importers import Shape, box_array, read_shape
from shapedsl.values import Part

_K = re.compile(r"^\d+$")


class SeedDirError(ShapeDSLError):
    """A malformed seed directory: the message names the file."""


@dataclass(frozen=True)
class SeedShape:
    id: str
    shape: Shape
    parts: tuple[Part, ...]          # as shapedsl Parts (label = name), in file order
    boxes: np.ndarray                # (n, 6) box array (shapedsl.boxes layout)
    path: Path


@dataclass
class SeedDir:
    root: Path
    design: str
    shapes: dict[str, SeedShape]
    interface_path: Path
    applications: dict[str, list[Path]] = field(default_factory=dict)      # shape id -> files
    implementations: dict[str, list[Path]] = field(default_factory=dict)   # function -> files
    skipped: list[str] = field(default_factory=list)   # shape files that cannot be read, and why


def _numbered(folder: Path) -> list[Path]:
    files = [p for p in folder.glob("*.py") if _K.match(p.stem)]
    return sorted(files, key=lambda p: int(p.stem))


def load_seed_dir(root: str | Path) -> SeedDir:
    root = Path(root)
    if not root.is_dir():
        raise SeedDirError(f"{root}: not a directory")
    interface = root / "interface.py"
    if not interface.is_file():
        raise SeedDirError(f"{root}: no interface.py (the library interface: signatures and doc-strings)")
    design = root / "design.md"
    design_text = design.read_text(encoding="utf-8", errors="replace") if design.is_file() else ""
    shapes_dir = root / "shapes"
    if not shapes_dir.is_dir():
        raise SeedDirError(f"{root}: no shapes/ directory")
    shapes: dict[str, SeedShape] = {}
    skipped: list[str] = []
    files = sorted(shapes_dir.glob("*.json"))
    for path in files:
        try:
            shape = read_shape(path)
            if shape.id != path.stem:
                raise SeedDirError(f"{path}: shape id {shape.id!r} does not match the file name")
        except ShapeDSLError as exc:            # one corrupt file: reported, the others go on
            skipped.append(f"skipped shape file {exc}")
            continue
        parts = tuple(p.part() for p in shape.parts)
        boxes = box_array(shape.parts)
        shapes[shape.id] = SeedShape(shape.id, shape, parts, boxes, path)
    if not shapes:
        raise SeedDirError(f"{shapes_dir}: no shape files (*.json)" if not files else
                           f"{shapes_dir}: no readable shape file ({skipped[0]})")
    seed = SeedDir(root, design_text, shapes, interface, skipped=skipped)
    unreadable = {p.stem for p in files} - set(shapes)
    apps_dir = root / "applications"
    if apps_dir.is_dir():
        for sub in sorted(p for p in apps_dir.iterdir() if p.is_dir()):
            if sub.name in unreadable:
                continue                        # its shape file was skipped (reported above)
            if sub.name not in shapes:
                raise SeedDirError(f"{sub}: applications for unknown shape {sub.name!r}")
            seed.applications[sub.name] = _numbered(sub)
    impl_dir = root / "implementations"
    if impl_dir.is_dir():
        for sub in sorted(p for p in impl_dir.iterdir() if p.is_dir()):
            seed.implementations[sub.name] = _numbered(sub)
    return seed
