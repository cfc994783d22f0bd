"""Importers for seed shapes, and the seed shape file (``shapes/<id>.json``, docs/seed-format.md).

A seed shape is a list of labelled axis-aligned boxes in the frame y up, +z front, x left-right,
``size`` = (width, height, depth).  Stored coordinates are *normalised*: the bounding box of all
parts is centred at the origin and scaled so that the part-box corner farthest from the origin
lies at radius 1; ``normalization`` gives the way back, ``original = stored / scale + center``.

Two sources of real data are read:

- :func:`load_partnet_boxes`: the flat part-box records of ``partnet-boxes/labelled.json`` (a
  JSON list) and ``unlabelled.jsonl`` (one record a line);
- :func:`load_partnet_hierarchy`: one PartNet/StructureNet hierarchy (a tree of oriented boxes),
  whose leaves (or the nodes at a chosen depth) become parts that keep their full label path and
  the tilt that was dropped to make them axis-aligned.

Readers check their whole input and raise :class:`SeedFormatError`, whose message names the file
and the record: ``data.jsonl:7: record 'chair_3': part 2: size[1] is 0.0 (must be > 0)``.
"""
from __future__ import annotations

import itertools
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence, Union

import numpy as np

from shapedsl import boxes
from shapedsl.atomic import write_atomic
from shapedsl.boxes import normalisation
from shapedsl.diagnostics import ShapeDSLError
from shapedsl.values import Part

Vec3 = tuple[float, float, float]
LabelQuery = Union[str, Iterable[str], Mapping[str, int], None]

#: The notice every shape imported from ``partnet-boxes`` carries (see ``examples/LICENSE-data``).
PARTNET_BOXES_LICENSE = (
    "PartNet via TemplatePrograms (Brown University, non-commercial; see LICENSE-data)")
#: The default notice for shapes imported from a PartNet/StructureNet hierarchy file.
PARTNET_HIERARCHY_LICENSE = (
    "PartNet (Mo et al. 2019) hierarchy as released by StructureNet; "
    "PartNet and ShapeNet terms of use apply")
DEFAULT_MAX_PARTS = 20
#: Stored coordinates are rounded to this many decimals (about 1e-6 of the shape's radius).
NDIGITS = 6


class SeedFormatError(ShapeDSLError):
    """A seed data file is malformed.  ``file``, ``line`` (or None) and ``record`` say where."""

    def __init__(self, file: str | os.PathLike[str], record: str, problem: str,
                 line: int | None = None):
        self.file = str(file)
        self.record = record
        self.problem = problem
        self.line = line
        where = f"{self.file}:{line}" if line is not None else self.file
        super().__init__(f"{where}: {record}: {problem}" if record else f"{where}: {problem}")


@dataclass(frozen=True)
class SeedPart:
    """One axis-aligned box.  ``label`` is None for unlabelled data; ``label_path`` is the full
    hierarchy path (``chair/chair_back/back_surface/back_single_surface``) and ``tilt_deg`` the
    rotation dropped to make the box axis-aligned, both only for hierarchy imports."""

    label: str | None
    center: Vec3
    size: Vec3
    label_path: str | None = None
    tilt_deg: float | None = None

    def part(self) -> Part:
        """The :class:`~shapedsl.values.Part` of this box, named by its label."""
        return Part(*self.size, *self.center, name=self.label)

    @classmethod
    def of(cls, part: Any) -> "SeedPart":
        """The box of a :class:`~shapedsl.values.Part`, labelled by its name."""
        return cls(part.name, part.position, part.dimensions)


@dataclass(frozen=True)
class Normalization:
    """The transform from stored to original coordinates: ``original = stored / scale + center``."""

    center: Vec3
    scale: float

    def to_original(self, part: SeedPart) -> tuple[Vec3, Vec3]:
        """The part's ``(center, size)`` in the original coordinates."""
        c = tuple(v / self.scale + o for v, o in zip(part.center, self.center))
        s = tuple(v / self.scale for v in part.size)
        return c, s  # type: ignore[return-value]


@dataclass(frozen=True)
class Shape:
    """A seed shape: normalised parts and where they came from."""

    id: str
    category: str
    source: str
    license: str
    parts: tuple[SeedPart, ...]
    normalization: Normalization
    description: str = ""


# ---------------------------------------------------------------- normalisation

def _round(v: float, ndigits: int | None) -> float:
    return v + 0.0 if ndigits is None else round(v, ndigits) + 0.0  # + 0.0 turns -0.0 into 0.0


def bounds(parts: Sequence[SeedPart]) -> tuple[Vec3, Vec3]:
    """The (min corner, max corner) of the bounding box of all parts."""
    lo = tuple(min(p.center[k] - p.size[k] / 2 for p in parts) for k in range(3))
    hi = tuple(max(p.center[k] + p.size[k] / 2 for p in parts) for k in range(3))
    return lo, hi  # type: ignore[return-value]


def box_array(parts: Sequence[SeedPart]) -> np.ndarray:
    """The parts as an ``(n, 6)`` box array (:mod:`shapedsl.boxes`: size, then centre)."""
    return boxes.make([p.center for p in parts], [p.size for p in parts]) if parts else np.empty((0, 6))


def normalise(parts: Sequence[SeedPart], ndigits: int | None = NDIGITS
              ) -> tuple[tuple[SeedPart, ...], Vec3, float]:
    """Normalise by the one rule of :func:`shapedsl.boxes.normalisation` (bounding box centred
    at the origin, the farthest corner of any part box at radius 1).  Returns
    ``(parts, center, scale)`` with ``original = stored / scale + center``.  Stored values are
    rounded to ``ndigits`` decimals (None: not rounded); a size that would round to 0 is kept
    unrounded.  Order and every other field are kept."""
    center, scale = normalisation(box_array(parts))
    out = []
    for p in parts:
        c = tuple(_round((v - o) * scale, ndigits) for v, o in zip(p.center, center))
        s = tuple(r if (r := _round(v * scale, ndigits)) > 0 else v * scale for v in p.size)
        out.append(SeedPart(p.label, c, s, p.label_path, p.tilt_deg))  # type: ignore[arg-type]
    return tuple(out), center, scale


def make_shape(id: str, category: str, parts: Sequence[SeedPart], *, source: str = "authored",
               license: str = "", description: str = "") -> Shape:
    """A :class:`Shape` from parts in any coordinates (normalised here), e.g. a hand-made one."""
    stored, center, scale = normalise(parts)
    return Shape(id, category, source, license, stored, Normalization(center, scale), description)


# ---------------------------------------------------------------- field checks

@dataclass(frozen=True)
class _Where:
    file: str
    record: str
    line: int | None = None

    def error(self, problem: str) -> SeedFormatError:
        return SeedFormatError(self.file, self.record, problem, self.line)


def _fields(obj: Any, keys: Sequence[str], where: _Where, what: str = "record") -> dict:
    if not isinstance(obj, dict):
        raise where.error(f"{what} is not a JSON object (got {type(obj).__name__})")
    missing = [k for k in keys if k not in obj]
    if missing:
        raise where.error(f"{what} is missing field(s) " + ", ".join(repr(k) for k in missing))
    return obj


def _number(value: Any, what: str, where: _Where) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise where.error(f"{what} is not a number: {value!r}")
    x = float(value) if isinstance(value, float) or abs(value) < 10 ** 308 else math.inf
    if not math.isfinite(x):
        raise where.error(f"{what} is not finite: {value!r}")
    return x


def _numbers(value: Any, n: int, what: str, where: _Where) -> tuple[float, ...]:
    if not isinstance(value, list) or len(value) != n:
        raise where.error(f"{what} must be a list of {n} numbers, got {value!r}")
    return tuple(_number(v, f"{what}[{k}]", where) for k, v in enumerate(value))


def _text(value: Any, what: str, where: _Where, optional: bool = False) -> str | None:
    if value is None and optional:
        return None
    if not isinstance(value, str) or not value:
        raise where.error(f"{what} must be a non-empty string, got {value!r}")
    return value


def _sizes(size: Sequence[float], what: str, where: _Where) -> Vec3:
    for k, v in enumerate(size):
        if v <= 0:
            raise where.error(f"{what}: size[{k}] is {v} (must be > 0)")
    return tuple(size)  # type: ignore[return-value]


def _part(obj: Any, i: int, where: _Where) -> SeedPart:
    what = f"part {i}"
    obj = _fields(obj, ("label", "center", "size"), where, what)
    label = _text(obj["label"], f"{what}: label", where, optional=True)
    center = _numbers(obj["center"], 3, f"{what}: center", where)
    size = _sizes(_numbers(obj["size"], 3, f"{what}: size", where), what, where)
    path = _text(obj.get("label_path"), f"{what}: label_path", where, optional=True)
    tilt = obj.get("tilt_deg")
    tilt = None if tilt is None else _number(tilt, f"{what}: tilt_deg", where)
    return SeedPart(label, center, size, path, tilt)  # type: ignore[arg-type]


def _parts(value: Any, where: _Where, max_parts: int | None) -> tuple[SeedPart, ...]:
    """The parts of a record; ``max_parts`` None: any number (the caller decides)."""
    if not isinstance(value, list):
        raise where.error(f"'parts' must be a list, got {type(value).__name__}")
    if not value:
        raise where.error("shape has no parts")
    if max_parts is not None and len(value) > max_parts:
        raise where.error(_too_many(len(value), max_parts))
    return tuple(_part(p, i, where) for i, p in enumerate(value))


def _too_many(n: int, max_parts: int) -> str:
    return f"shape has {n} parts (more than max_parts={max_parts})"


# ---------------------------------------------------------------- reading files

def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise SeedFormatError(path, "", f"cannot be read: {e}") from None


def _load_json(path: Path, text: str, line_offset: int = 0, record: str = "") -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise SeedFormatError(path, record, f"malformed JSON: {e.msg} (column {e.colno})",
                              line_offset + e.lineno) from None
    except RecursionError:
        raise SeedFormatError(path, record, "malformed JSON: nested too deeply",
                              line_offset + 1) from None


def _records(path: Path) -> list[tuple[Any, _Where]]:
    """Every record of a ``.jsonl`` file (one a line, blank lines skipped) or of a ``.json`` file
    (a list of records, or one record), each with where it is for error messages."""
    text = _read_text(path)
    if path.suffix == ".jsonl":
        out = []
        for n, line in enumerate(text.splitlines(), 1):
            if line.strip():
                obj = _load_json(path, line, n - 1, "record")
                rid = obj.get("id") if isinstance(obj, dict) else None
                name = f"record {rid!r}" if isinstance(rid, str) else "record"
                out.append((obj, _Where(str(path), name, n)))
        return out
    data = _load_json(path, text)
    items = [data] if isinstance(data, dict) else data
    if not isinstance(items, list):
        raise SeedFormatError(path, "", "expected a JSON list of shape records")
    out = []
    for i, obj in enumerate(items):
        rid = obj.get("id") if isinstance(obj, dict) else None
        out.append((obj, _Where(str(path), f"record {i}" + (
            f" (id {rid!r})" if isinstance(rid, str) else ""))))
    return out


def _id_list(list_file: str | os.PathLike[str]) -> list[tuple[str, _Where]]:
    """Ids from a text file, one a line (or several, comma-separated); blank lines and ``#``
    comments are skipped."""
    path = Path(list_file)
    out = []
    for n, line in enumerate(_read_text(path).splitlines(), 1):
        for rid in line.split("#", 1)[0].split(","):
            if rid.strip():
                out.append((rid.strip(), _Where(str(path), f"id {rid.strip()!r}", n)))
    return out


def _matches(parts: Sequence[SeedPart], query: LabelQuery) -> bool:
    if query is None:
        return True
    labels = [p.label for p in parts]
    if isinstance(query, str):
        return query in labels
    if isinstance(query, Mapping):
        return all(labels.count(lab) == n for lab, n in query.items())
    return all(lab in labels for lab in query)


@dataclass(frozen=True)
class PartnetSelection:
    """What :func:`select_partnet_boxes` chose from a record file: the ``shapes``, the selected
    records ``too_large`` to import as ``(id, number of parts)``, and every ``categories`` and
    part ``labels`` the file holds (to tell a query that cannot match from one that did not)."""

    shapes: list[Shape]
    too_large: list[tuple[str, int]]
    categories: tuple[str, ...]
    labels: tuple[str, ...]


def load_partnet_boxes(path: str | os.PathLike[str], ids: Iterable[str] | None = None,
                       label_query: LabelQuery = None,
                       list_file: str | os.PathLike[str] | None = None,
                       max_parts: int = DEFAULT_MAX_PARTS, category: str | None = None
                       ) -> list[Shape]:
    """Read PartNet part-box records and return the selected ones as normalised Shapes; a
    record with more than ``max_parts`` parts is an error (:func:`select_partnet_boxes`
    skips them instead).  Selection, all optional and combined:

    - ``ids`` and ``list_file`` (one id a line, ``#`` comments): these records, in this order;
    - ``label_query``: a label (shapes having it), a collection of labels (having all of them)
      or a mapping ``{label: count}`` (having exactly that many of each, e.g. ``{"leg": 4}``);
    - ``category``: only shapes of this category.

    Without ``ids``/``list_file`` shapes come in file order.  Each shape's ``description``
    records its PartNet annotation id and ``groups`` (near-duplicate families).
    """
    return select_partnet_boxes(path, ids, label_query, [] if list_file is None else [list_file],
                                max_parts, category, skip_large=False).shapes


def select_partnet_boxes(path: str | os.PathLike[str], ids: Iterable[str] | None = None,
                         label_query: LabelQuery = None,
                         list_files: Sequence[str | os.PathLike[str]] = (),
                         max_parts: int = DEFAULT_MAX_PARTS, category: str | None = None,
                         skip_large: bool = True) -> PartnetSelection:
    """:func:`load_partnet_boxes` with any number of id ``list_files``; a selected record with
    more than ``max_parts`` parts is left out and listed in ``too_large`` (``skip_large``) or
    raises.  Every record of ``path`` is checked either way."""
    path = Path(path)
    records: dict[str, tuple[str, tuple[SeedPart, ...], str, _Where]] = {}
    first_seen: dict[str, str] = {}
    for obj, where in _records(path):
        obj = _fields(obj, ("id", "category", "parts"), where)
        rid = _text(obj["id"], "'id'", where)
        cat = _text(obj["category"], "'category'", where)
        parts = _parts(obj["parts"], where, None)
        groups = obj.get("groups", [])
        if not isinstance(groups, list) or not all(isinstance(g, str) for g in groups):
            raise where.error(f"'groups' must be a list of strings, got {groups!r}")
        if rid in first_seen:
            raise where.error(f"duplicate id {rid!r} (first at {first_seen[rid]})")
        first_seen[rid] = where.record if where.line is None else f"line {where.line}"
        desc = f"PartNet shape {obj.get('partnet_anno_id', rid)} ({cat})"
        if groups:
            desc += "; groups: " + ", ".join(groups)
        records[rid] = (cat, parts, desc, where)  # type: ignore[index]
    wanted = [(i, _Where(str(path), f"id {i!r}")) for i in (ids or ())]
    for list_file in list_files:
        wanted += _id_list(list_file)
    for rid, where in wanted:
        if rid not in records:
            raise where.error("no such record" if where.file == str(path)
                              else f"no such record in {path}")
    chosen = list(dict.fromkeys(r for r, _ in wanted)) if wanted else list(records)
    shapes, too_large = [], []
    for rid in chosen:
        cat, parts, desc, where = records[rid]
        if not _matches(parts, label_query) or (category is not None and cat != category):
            continue
        if len(parts) > max_parts:
            if not skip_large:
                raise where.error(_too_many(len(parts), max_parts))
            too_large.append((rid, len(parts)))
            continue
        shapes.append(make_shape(rid, cat, parts, source="partnet",
                                 license=PARTNET_BOXES_LICENSE, description=desc))
    labels = {p.label for _, parts, _, _ in records.values() for p in parts if p.label is not None}
    return PartnetSelection(shapes, too_large, tuple(sorted({r[0] for r in records.values()})),
                            tuple(sorted(labels)))


# ---------------------------------------------------------------- hierarchies

def _axes(box: Sequence[float], where: _Where) -> list[tuple[float, float, float]]:
    """Orthonormal local (x, y, z) axes from a box's x and y axes; z = x cross y."""
    def unit(v: Sequence[float], name: str) -> tuple[float, float, float]:
        n = math.hypot(*v)
        if n < 1e-9:
            raise where.error(f"box {name} axis has zero length")
        return tuple(c / n for c in v)  # type: ignore[return-value]

    x = unit(box[6:9], "x")
    y0 = box[9:12]
    d = sum(a * b for a, b in zip(x, y0))
    y = unit([b - d * a for a, b in zip(x, y0)], "y (after removing its x component)")
    z = (x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0])
    return [x, y, z]


def axis_align(box: Sequence[float], where: _Where | None = None) -> tuple[Vec3, Vec3, float]:
    """Drop the rotation of a 12-float oriented box (centre, size, local x axis, local y axis).

    Each local axis is matched to a distinct world axis (the assignment with the largest total
    alignment), so a box turned by 90 degrees keeps its true extents; the centre is kept and the
    sizes follow their axes.  Returns ``(center, size, tilt_deg)`` where ``tilt_deg`` is the
    largest angle between a local axis and its world axis (0 for an axis-aligned box)."""
    where = where or _Where("<box>", "")
    axes = _axes(box, where)
    perm = max(itertools.permutations(range(3)),
               key=lambda p: sum(abs(axes[i][p[i]]) for i in range(3)))
    size = [0.0, 0.0, 0.0]
    for i in range(3):
        size[perm[i]] = box[3 + i]
    tilt = max(math.degrees(math.acos(min(1.0, abs(axes[i][perm[i]])))) for i in range(3))
    return tuple(box[0:3]), tuple(size), tilt  # type: ignore[return-value]


def load_partnet_hierarchy(path: str | os.PathLike[str], depth: int | None = None, *,
                           shape_id: str | None = None, max_parts: int = DEFAULT_MAX_PARTS,
                           license: str = PARTNET_HIERARCHY_LICENSE) -> Shape:
    """Read one PartNet/StructureNet hierarchy (nodes ``{id, label, box, children}``) as a Shape.

    The parts are the leaves, or with ``depth`` the nodes at that depth (0 is the root) plus
    the leaves above it.  Each part keeps its node label as ``label`` and the labels from the
    root down as ``label_path``; its box is made axis-aligned by :func:`axis_align` and the
    dropped rotation is reported in ``tilt_deg``.  The root's label is the category and the id
    is ``shape_id`` or ``<category>_<file stem>``.  Parts come in depth-first order.
    """
    path = Path(path)
    root = _load_json(path, _read_text(path))
    if depth is not None and depth < 0:
        raise ValueError("depth must be >= 0")
    parts: list[SeedPart] = []
    stack: list[tuple[Any, tuple[str, ...], str, int]] = [(root, (), "root", 0)]
    category = None
    while stack:
        node, labels, at, level = stack.pop()
        under = f" under {'/'.join(labels)}" if labels else ""
        where = _Where(str(path), f"node at {at}{under}")
        node = _fields(node, ("label", "box"), where, "node")
        label = _text(node["label"], "'label'", where)
        labels = labels + (label,)  # type: ignore[operator]
        where = _Where(str(path), f"node {'/'.join(labels)} at {at}")
        category = category or label
        box = _numbers(node["box"], 12, "'box'", where)
        _sizes(box[3:6], "'box'", where)
        children = node.get("children") or []
        if not isinstance(children, list):
            raise where.error(f"'children' must be a list, got {type(children).__name__}")
        if children and (depth is None or level < depth):
            stack += [(c, labels, f"{at}.children[{i}]", level + 1)
                      for i, c in reversed(list(enumerate(children)))]
            continue
        center, size, tilt = axis_align(box, where)
        parts.append(SeedPart(label, center, size, "/".join(labels), round(tilt, 3)))
        if len(parts) > max_parts:
            sid = shape_id or f"{category}_{path.stem}"
            raise SeedFormatError(path, f"shape {sid!r}", f"has over max_parts={max_parts} parts")
    sid = shape_id or f"{category}_{path.stem}"
    what = "leaves" if depth is None else f"nodes at depth {depth}"
    worst = max(p.tilt_deg or 0.0 for p in parts)
    desc = (f"PartNet hierarchy {path.name}: {what}, boxes made axis-aligned "
            f"(largest tilt dropped: {worst:.1f} degrees)")
    return make_shape(sid, category, parts, source="partnet",  # type: ignore[arg-type]
                      license=license, description=desc)


# ---------------------------------------------------------------- shape files

def _part_json(p: SeedPart) -> dict[str, Any]:
    d: dict[str, Any] = {"label": p.label, "center": list(p.center), "size": list(p.size)}
    if p.label_path is not None:
        d["label_path"] = p.label_path
    if p.tilt_deg is not None:
        d["tilt_deg"] = p.tilt_deg
    return d


def dumps_shape(shape: Shape) -> str:
    """The shape file text: top-level fields one a line, each part on one line."""
    j = json.dumps
    parts = ",\n".join("    " + j(_part_json(p)) for p in shape.parts)
    norm = {"center": list(shape.normalization.center), "scale": shape.normalization.scale}
    lines = [f'  "id": {j(shape.id)},', f'  "category": {j(shape.category)},',
             f'  "source": {j(shape.source)},', f'  "license": {j(shape.license)},',
             f'  "parts": [\n{parts}\n  ],', f'  "normalization": {j(norm)},',
             f'  "description": {j(shape.description)}']
    return "{\n" + "\n".join(lines) + "\n}\n"


def write_shape(shape: Shape, path: str | os.PathLike[str]) -> None:
    """Write ``shape`` to ``path`` atomically: a temporary file in the same folder, then
    ``os.replace``, so readers never see half a file.  The folder is created if needed."""
    write_atomic(path, dumps_shape(shape), make_dirs=True)


def read_shape(path: str | os.PathLike[str], max_parts: int = DEFAULT_MAX_PARTS,
               check_normalised: bool = True, tolerance: float = 1e-2) -> Shape:
    """Read and check a shape file.  With ``check_normalised`` the parts' bounding box must be
    centred at the origin and the farthest part corner at radius 1, both within ``tolerance``."""
    path = Path(path)
    where = _Where(str(path), "shape")
    obj = _fields(_load_json(path, _read_text(path)), ("id", "category", "source", "license",
                                                     "parts", "normalization"), where, "shape")
    sid = _text(obj["id"], "'id'", where)
    where = _Where(str(path), f"shape {sid!r}")
    cat = _text(obj["category"], "'category'", where)
    source = _text(obj["source"], "'source'", where)
    lic = obj["license"]
    if not isinstance(lic, str):
        raise where.error(f"'license' must be a string, got {lic!r}")
    desc = obj.get("description", "")
    if not isinstance(desc, str):
        raise where.error(f"'description' must be a string, got {desc!r}")
    parts = _parts(obj["parts"], where, max_parts)
    norm = _fields(obj["normalization"], ("center", "scale"), where, "'normalization'")
    center = _numbers(norm["center"], 3, "normalization: center", where)
    scale = _number(norm["scale"], "normalization: scale", where)
    if scale <= 0:
        raise where.error(f"normalization: scale is {scale} (must be > 0)")
    if check_normalised:
        centre, inverse = normalisation(box_array(parts))
        mid, radius = max(abs(v) for v in centre), 1.0 / inverse
        if mid > tolerance or abs(radius - 1) > tolerance:
            raise where.error(
                f"parts are not normalised: bounding box centred {mid:.4g} from the origin, "
                f"farthest corner at radius {radius:.4g} (expected 0 and 1; see normalise())")
    return Shape(sid, cat, source, lic, parts,  # type: ignore[arg-type]
                 Normalization(center, scale), desc)  # type: ignore[arg-type]
