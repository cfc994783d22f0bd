"""A small 3MF reader and writer (3MF Core Specification 1.x), standard library only, because
trimesh's own 3MF support needs networkx and lxml.

A 3MF file is a zip (OPC package) of ``[Content_Types].xml``, ``_rels/.rels`` and the model
``3D/3dmodel.model``.  :func:`export_3mf` writes one ``type="model"`` object per
:class:`Object3MF`, each a closed, consistently oriented mesh (the 3MF requirement for model
objects), coloured through one ``<basematerials>`` group with a colour per triangle where an
object has several; the model declares its ``unit`` and records the shapedsl file frame
(:mod:`shapedsl.geometry.frames`) in ``shapedsl:up`` and ``shapedsl:scale`` metadata.

:func:`read_3mf` reads the meshes of a core-specification 3MF (mesh objects, components and
build items with their transforms) and maps them back into shapedsl's frame: the declared unit
to metres, and z up to y up unless the file records another shapedsl frame.
"""
from __future__ import annotations

import io
import math
import zipfile
from dataclasses import dataclass
from typing import Sequence
from xml.etree import ElementTree as ET
from xml.sax.saxutils import quoteattr

import numpy as np

from shapedsl.geometry.frames import UNITS, FileFrame

CONTENT_TYPES = """<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
 <Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
 <Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>
</Types>
"""

RELS = """<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
 <Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>
</Relationships>
"""

NS = "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"
SHAPEDSL_NS = "urn:shapedsl:3mf-frame:1"
MODEL_TYPE = "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"
#: Reading limits for untrusted files: uncompressed model size, vertices + triangles, nesting,
#: object placements.
MAX_MODEL_BYTES = 512 * 2 ** 20
MAX_ELEMENTS = 20_000_000
MAX_DEPTH = 32
MAX_PLACEMENTS = 100_000

RGB = tuple[int, int, int]


@dataclass(frozen=True)
class Object3MF:
    """One object: ``vertices`` (V, 3) in file coordinates, ``faces`` (F, 3) counter-clockwise
    seen from outside, ``colours`` (F, 3) uint8 per triangle (or one RGB for all)."""

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    colours: np.ndarray | RGB


class ThreeMFError(ValueError):
    """A 3MF file that cannot be read; the message says what is wrong."""


def _rows(fmt: str, arr: np.ndarray) -> str:
    return "".join(fmt % tuple(r) for r in arr.tolist())


def _face_colours(obj: Object3MF) -> np.ndarray:
    c = np.asarray(obj.colours, dtype=np.int64)
    return np.broadcast_to(c.reshape(-1, 3), (len(obj.faces), 3)) if c.ndim == 1 else c


def model_xml(objects: Sequence[Object3MF], frame: FileFrame = FileFrame("z", "millimeter")) -> str:
    """The ``3dmodel.model`` document for ``objects`` (already in ``frame``'s coordinates)."""
    per_face = [_face_colours(o) for o in objects]
    codes = [c[:, 0] << 16 | c[:, 1] << 8 | c[:, 2] for c in per_face]
    palette = list(dict.fromkeys(int(x) for c in codes for x in c))
    index = {code: k for k, code in enumerate(palette)}
    out = [f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="{frame.units}" xml:lang="en-US" '
           f'xmlns="{NS}" xmlns:shapedsl="{SHAPEDSL_NS}">\n',
           ' <metadata name="Application">shapedsl</metadata>\n',
           f' <metadata name="shapedsl:up">{frame.up}</metadata>\n',
           f' <metadata name="shapedsl:scale">{frame.scale!r}</metadata>\n <resources>\n',
           '  <basematerials id="1">\n']
    for code in palette:
        hexa = f"{code >> 16 & 255:02X}{code >> 8 & 255:02X}{code & 255:02X}"
        out.append(f'   <base name="#{hexa}" displaycolor="#{hexa}FF"/>\n')
    out.append("  </basematerials>\n")
    for k, (obj, code) in enumerate(zip(objects, codes)):
        pi = np.array([index[int(x)] for x in code], dtype=np.int64)
        first = int(pi[0]) if len(pi) else 0
        out.append(f'  <object id="{k + 2}" name={quoteattr(obj.name)} type="model" pid="1" '
                   f'pindex="{first}">\n   <mesh>\n    <vertices>\n')
        out.append(_rows('     <vertex x="%.9g" y="%.9g" z="%.9g"/>\n', np.asarray(obj.vertices, dtype=np.float64)))
        out.append("    </vertices>\n    <triangles>\n")
        faces = np.asarray(obj.faces, dtype=np.int64)
        if np.all(pi == first):
            out.append(_rows('     <triangle v1="%d" v2="%d" v3="%d"/>\n', faces))
        else:
            out.append(_rows('     <triangle v1="%d" v2="%d" v3="%d" pid="1" p1="%d"/>\n',
                             np.column_stack([faces, pi])))
        out.append("    </triangles>\n   </mesh>\n  </object>\n")
    out.append(" </resources>\n <build>\n")
    for k in range(len(objects)):
        out.append(f'  <item objectid="{k + 2}"/>\n')
    out.append(" </build>\n</model>\n")
    return "".join(out)


def export_3mf(objects: Sequence[Object3MF], frame: FileFrame = FileFrame("z", "millimeter")) -> bytes:
    """A 3MF package (bytes) holding ``objects``, whose coordinates are in ``frame``."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr("[Content_Types].xml", CONTENT_TYPES)
        z.writestr("_rels/.rels", RELS)
        z.writestr("3D/3dmodel.model", model_xml(objects, frame))
    return buf.getvalue()


# ---------------------------------------------------------------- reading

def _member(z: zipfile.ZipFile, name: str) -> bytes:
    name = name.lstrip("/")
    try:
        info = z.getinfo(name)
    except KeyError:
        raise ThreeMFError(f"the package has no part {name!r}") from None
    if info.file_size > MAX_MODEL_BYTES:
        raise ThreeMFError(f"{name} is {info.file_size} bytes uncompressed (limit {MAX_MODEL_BYTES})")
    with z.open(info) as fh:
        return fh.read(MAX_MODEL_BYTES + 1)


def _model_part(z: zipfile.ZipFile) -> str:
    try:
        rels = ET.fromstring(_member(z, "_rels/.rels"))
    except ThreeMFError:
        return "3D/3dmodel.model"
    for rel in rels:
        if rel.get("Type") == MODEL_TYPE and rel.get("Target"):
            return rel.get("Target")
    raise ThreeMFError("_rels/.rels names no 3D model part")


def _transform(text: str | None) -> np.ndarray:
    """A 3MF ``transform`` (12 numbers, row vectors: ``[x y z 1] @ M``) as a 4x4 matrix."""
    m = np.eye(4)
    if text:
        try:
            values = [float(t) for t in text.split()]
        except ValueError:
            raise ThreeMFError(f"bad transform {text[:80]!r}") from None
        if len(values) != 12 or not all(math.isfinite(v) for v in values):
            raise ThreeMFError(f"bad transform {text[:80]!r}")
        m[:, :3] = np.array(values).reshape(4, 3)
    return m


GREY = (160, 160, 160)


def _colour(text: str | None) -> RGB:
    """``#RRGGBB`` or ``#RRGGBBAA`` as RGB; grey when absent or malformed."""
    try:
        if text and text.startswith("#") and len(text) in (7, 9):
            return int(text[1:3], 16), int(text[3:5], 16), int(text[5:7], 16)
    except ValueError:
        pass
    return GREY


def _face_rgb(obj: ET.Element, tris: list, materials: dict[str, list[RGB]]) -> np.ndarray:
    """Per-triangle colours from base material groups (object pid/pindex, triangle pid/p1)."""
    def pick(pid: str | None, index: str | None) -> RGB:
        group = materials.get(pid or "")
        try:
            return group[int(index)] if group is not None and index is not None else GREY
        except (ValueError, IndexError):
            return GREY
    default = pick(obj.get("pid"), obj.get("pindex"))
    out = np.empty((len(tris), 3), dtype=np.uint8)
    for k, t in enumerate(tris):
        p1 = t.get("p1")
        out[k] = default if p1 is None else pick(t.get("pid") or obj.get("pid"), p1)
    return out


def _mesh(obj: ET.Element, q: dict, materials: dict[str, list[RGB]]
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    verts = obj.findall("m:mesh/m:vertices/m:vertex", q)
    tris = obj.findall("m:mesh/m:triangles/m:triangle", q)
    try:
        v = np.array([[float(e.get(k)) for k in "xyz"] for e in verts], dtype=np.float64).reshape(-1, 3)
        f = np.array([[int(e.get(k)) for k in ("v1", "v2", "v3")] for e in tris], dtype=np.int64).reshape(-1, 3)
    except (TypeError, ValueError):
        raise ThreeMFError(f"object {obj.get('id')}: a vertex or triangle has a missing or bad value") from None
    if not np.isfinite(v).all():
        raise ThreeMFError(f"object {obj.get('id')}: a vertex is not finite")
    if len(f) and (f.min() < 0 or f.max() >= len(v)):
        raise ThreeMFError(f"object {obj.get('id')}: a triangle refers to a missing vertex")
    return v, f, _face_rgb(obj, tris, materials)


def _model_root(data: bytes) -> ET.Element:
    """The root element of the package's 3D model part, checked to be a 3MF core model."""
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            root = ET.fromstring(_member(z, _model_part(z)))
    except (zipfile.BadZipFile, ET.ParseError, OSError, EOFError) as exc:
        raise ThreeMFError(f"not a readable 3MF package ({exc})") from None
    if root.tag != f"{{{NS}}}model":
        raise ThreeMFError(f"the model part is not a 3MF core model (root {root.tag[:80]!r})")
    return root


def _file_frame(root: ET.Element, q: dict) -> FileFrame:
    """The file's frame: its unit and the ``shapedsl:up`` / ``shapedsl:scale`` metadata."""
    meta = {m.get("name"): (m.text or "").strip() for m in root.findall("m:metadata", q)}
    unit = root.get("unit", "millimeter")
    if unit not in UNITS:
        raise ThreeMFError(f"unknown unit {unit!r}")
    try:
        scale = float(meta.get("shapedsl:scale", "1"))
    except ValueError:
        scale = 0.0
    up = meta.get("shapedsl:up", "z")
    if up not in ("y", "z") or not (math.isfinite(scale) and scale > 0):
        raise ThreeMFError("bad shapedsl:up / shapedsl:scale metadata")
    return FileFrame(up, unit, scale)


class _Build:
    """The build's meshes, placed with every transform applied, within the reading limits."""

    def __init__(self, root: ET.Element, q: dict) -> None:
        self.q = q
        self.frame = _file_frame(root, q)
        self.objects = {o.get("id"): o for o in root.findall("m:resources/m:object", q)}
        self.materials = {g.get("id", ""): [_colour(b.get("displaycolor")) for b in g.findall("m:base", q)]
                          for g in root.findall("m:resources/m:basematerials", q)}
        self.meshes: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        self.out: list[tuple[str, np.ndarray, np.ndarray, np.ndarray]] = []
        self.count = self.placed = 0

    def place(self, oid: str | None, m: np.ndarray, depth: int) -> None:
        obj = self.objects.get(oid)
        if obj is None:
            raise ThreeMFError(f"the build refers to a missing object {oid!r}")
        if depth > MAX_DEPTH:
            raise ThreeMFError(f"components nest deeper than {MAX_DEPTH} (a cycle?)")
        self.placed += 1                            # bounded fan-out: no component bomb
        if self.placed > MAX_PLACEMENTS:
            raise ThreeMFError(f"more than {MAX_PLACEMENTS} object placements")
        if obj.find("m:mesh", self.q) is None:
            for c in obj.findall("m:components/m:component", self.q):
                self.place(c.get("objectid"), _transform(c.get("transform")) @ m, depth + 1)
            return
        if oid not in self.meshes:
            self.meshes[oid] = _mesh(obj, self.q, self.materials)
        v, f, rgb = self.meshes[oid]
        self.count += len(v) + len(f)
        if self.count > MAX_ELEMENTS:
            raise ThreeMFError(f"more than {MAX_ELEMENTS} vertices, triangles and placements")
        world = np.c_[v, np.ones(len(v))] @ m
        self.out.append((obj.get("name") or f"object_{oid}", self.frame.from_file(world[:, :3]), f, rgb))


def _unique_names(meshes: list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]
                  ) -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
    """A repeated name gets ``.1``, ``.2``, ... from its second use on."""
    names: dict[str, int] = {}
    unique = []
    for name, v, f, rgb in meshes:
        k = names.get(name, 0)
        names[name] = k + 1
        unique.append((name if k == 0 else f"{name}.{k}", v, f, rgb))
    return unique


def read_3mf(data: bytes) -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
    """The build of a 3MF package as ``(name, vertices, faces, colours)`` meshes in shapedsl's
    frame (y up, metres, the recorded shapedsl scale undone), every transform applied;
    ``colours`` is (F, 3) uint8 from the base materials (grey without).  Names are made
    unique (``name.1``...).  Raises :class:`ThreeMFError`."""
    q = {"m": NS}
    root = _model_root(data)
    build = _Build(root, q)
    for item in root.findall("m:build/m:item", q):
        build.place(item.get("objectid"), _transform(item.get("transform")), 0)
    if not build.out:
        raise ThreeMFError("the build holds no mesh")
    return _unique_names(build.out)


__all__ = ["Object3MF", "ThreeMFError", "export_3mf", "model_xml", "read_3mf"]
