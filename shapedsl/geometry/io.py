"""Loading shapes for the geometry stage: from a program, a parts JSON or a seed shape file.

Three inputs give a list of :class:`~shapedsl.values.Part`:

* a shape program (``.py``): ``load_program(path).execute()``;
* a parts JSON as ``shapedsl run`` prints it: ``{"parts": [{"label", "function", "center",
  "size"}, ...]}`` (a bare JSON list of such parts is accepted too);
* a seed shape (docs/seed-format.md): ``{"id", "parts": [{"label", "center", "size"}],
  "normalization": {"center", "scale"}}``.

Seed coordinates are normalised; ``normalization`` maps them back: ``original = stored / scale +
center``.  :func:`load_shape` keeps that transform (a program ``<dir>/programs/<id>.py`` takes it
from ``<dir>/shapes/<id>.json`` when that file exists, since its frames are in that shape's
normalised coordinates) and :func:`restore_scale` applies it.
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional, Sequence

from shapedsl.boxes import from_parts, normalisation, to_parts, transform, untransform
from shapedsl.geometry._common import GeometryInputError, part_boxes
from shapedsl.values import Part

#: Largest JSON input read (bytes); a parts file of 10,000 parts is about 1.5 MB.
MAX_JSON_BYTES = 256 * 1024 * 1024


@dataclass(frozen=True)
class Normalization:
    """The seed-format transform from stored (normalised) to original coordinates:
    ``original = stored / scale + center``."""

    center: tuple[float, float, float]
    scale: float

    def to_json(self) -> dict:
        return {"center": list(self.center), "scale": self.scale}


@dataclass(frozen=True)
class LoadedShape:
    """Parts loaded from a file, with the normalisation transform when the file has one."""

    parts: list[Part]
    normalization: Optional[Normalization]
    source: str
    kind: str  # "program" | "parts" | "seed"
    id: Optional[str] = None


def restore_scale(parts: Sequence[Part], normalization: Optional[Normalization]) -> list[Part]:
    """Map normalised parts back to original coordinates (labels and origins kept).
    ``None`` returns the parts unchanged."""
    if normalization is None:
        return list(parts)
    parts = list(parts)
    return to_parts(untransform(from_parts(parts), normalization.center, normalization.scale), like=parts)


def normalise(parts: Sequence[Part]) -> tuple[list[Part], Normalization]:
    """Normalise as the seed format does (:func:`shapedsl.boxes.normalisation`: bounding box
    centred at the origin, farthest part corner at radius 1).  Returns the parts and the
    transform that restores them."""
    parts = list(parts)
    rows = part_boxes(parts)
    try:
        center, scale = normalisation(rows)
    except ValueError as exc:
        raise GeometryInputError(str(exc)) from None
    return to_parts(transform(rows, center, scale), like=parts), Normalization(center, scale)


# ------------------------------------------------------------------ JSON

def _vec3(value: Any, what: str, where: str) -> tuple[float, float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise GeometryInputError(f"{where}: {what} must be a list of 3 numbers, got {value!r}")
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise GeometryInputError(f"{where}: {what} must be a list of 3 finite numbers, got {value!r}")
        out.append(float(v))
    return out[0], out[1], out[2]


def part_from_json(obj: Any, index: int, where: str = "<json>") -> Part:
    """One part from ``{"label", "function"?, "center", "size"}``."""
    if not isinstance(obj, dict):
        raise GeometryInputError(f"{where}: part {index} must be an object, got {type(obj).__name__}")
    for key in ("center", "size"):
        if key not in obj:
            raise GeometryInputError(f"{where}: part {index} has no '{key}'")
    label, function = obj.get("label"), obj.get("function")
    for key, v in (("label", label), ("function", function)):
        if v is not None and not isinstance(v, str):
            raise GeometryInputError(f"{where}: part {index}: '{key}' must be a string or null, got {v!r}")
    c = _vec3(obj["center"], f"part {index}: center", where)
    s = _vec3(obj["size"], f"part {index}: size", where)
    return Part(s[0], s[1], s[2], c[0], c[1], c[2], name=label, origin=function)


def parts_from_json(obj: Any, where: str = "<json>") -> LoadedShape:
    """Parts (and normalisation, when present) from a decoded parts JSON or seed shape."""
    if isinstance(obj, list):
        obj = {"parts": obj}
    if not isinstance(obj, dict) or "parts" not in obj:
        raise GeometryInputError(f"{where}: expected a JSON object with a 'parts' list "
                                 "(a parts JSON from `shapedsl run` or a seed shape)")
    items = obj["parts"]
    if not isinstance(items, list):
        raise GeometryInputError(f"{where}: 'parts' must be a list, got {type(items).__name__}")
    parts = [part_from_json(p, i, where) for i, p in enumerate(items)]
    norm = None
    if obj.get("normalization") is not None:
        n = obj["normalization"]
        if not isinstance(n, dict) or "center" not in n or "scale" not in n:
            raise GeometryInputError(f"{where}: 'normalization' must be {{\"center\": [x, y, z], \"scale\": s}}")
        scale = n["scale"]
        if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not math.isfinite(scale) or scale <= 0:
            raise GeometryInputError(f"{where}: normalization scale must be a finite number > 0, got {scale!r}")
        norm = Normalization(_vec3(n["center"], "normalization center", where), float(scale))
    sid = obj.get("id") if isinstance(obj.get("id"), str) else None
    return LoadedShape(parts, norm, where, "seed" if norm is not None else "parts", sid)


def read_json(path: str | os.PathLike) -> Any:
    p = Path(path)
    try:
        size = p.stat().st_size
        if size > MAX_JSON_BYTES:
            raise GeometryInputError(f"{p}: file is {size} bytes (more than {MAX_JSON_BYTES})")
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise GeometryInputError(f"{p}: cannot read: {getattr(exc, 'strerror', None) or exc}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise GeometryInputError(f"{p}:{exc.lineno}:{exc.colno}: malformed JSON: {exc.msg}") from None
    except RecursionError:
        raise GeometryInputError(f"{p}: malformed JSON: nested too deeply") from None


# ------------------------------------------------------------------ files

def _sibling_seed(program: Path) -> Optional[Path]:
    """``<dir>/programs/<id>.py`` -> ``<dir>/shapes/<id>.json`` when that exists."""
    if program.parent.name != "programs":
        return None
    candidate = program.parent.parent / "shapes" / f"{program.stem}.json"
    return candidate if candidate.is_file() else None


def load_shape(path: str | os.PathLike, seed: Optional[int] = 0) -> LoadedShape:
    """Load parts from a program (``.py``, run with ``seed``), a parts JSON or a seed shape.

    A program's parts are validated by the interpreter; JSON parts are checked only for shape
    (numbers, 3-vectors): degenerate sizes are reported by the geometry functions that use them.
    """
    p = Path(path)
    if not p.exists():
        raise GeometryInputError(f"{p}: no such file")
    if p.is_dir():
        raise GeometryInputError(f"{p}: is a directory, not a program or parts file")
    if p.suffix == ".py":
        from shapedsl.library import load_program
        parts = load_program(p).execute(seed=seed)
        norm = None
        seed_file = _sibling_seed(p)
        if seed_file is not None:
            norm = parts_from_json(read_json(seed_file), str(seed_file)).normalization
        return LoadedShape(list(parts), norm, str(p), "program", p.stem)
    if p.suffix.lower() in (".json", ".jsonc") or p.suffix == "":
        shape = parts_from_json(read_json(p), str(p))
        return LoadedShape(shape.parts, shape.normalization, str(p), shape.kind, shape.id or p.stem)
    raise GeometryInputError(f"{p}: expected a program (.py) or a parts / seed shape file (.json)")


def load_parts(path: str | os.PathLike, seed: Optional[int] = 0, restore: bool = False) -> list[Part]:
    """The parts of :func:`load_shape`; with ``restore`` in original coordinates (an error when
    the file carries no normalisation)."""
    shape = load_shape(path, seed)
    if restore:
        if shape.normalization is None:
            raise GeometryInputError(f"{path}: has no normalization transform to restore (only seed "
                                     "shapes, and programs/<id>.py beside shapes/<id>.json, carry one)")
        return restore_scale(shape.parts, shape.normalization)
    return shape.parts


def parts_to_json(parts: Sequence[Part]) -> dict:
    """The parts JSON document ``shapedsl run`` prints."""
    return {"parts": [p.to_json() for p in parts]}
