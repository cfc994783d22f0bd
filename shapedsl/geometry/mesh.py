"""Meshes of shapes: the watertight union of the cuboids, one box mesh per part, and export to
.glb / .gltf / .obj / .stl / .ply / .3mf.

* :func:`union_mesh` is one manifold: the boolean union (manifold3d) of every part's cube.
  Touching, overlapping and nested parts merge; parts that only touch along an edge or at a
  corner stay separate shells (manifold3d keeps every edge 2-manifold), so the union is closed
  and consistently oriented in all cases.  Each triangle remembers the part it came from.
* :func:`part_meshes` is a closed 8-vertex, 12-triangle box per part.
* :func:`export` writes a file atomically (:func:`shapedsl.atomic.write_atomic`).  GLB and glTF get one
  node per part, named by its label (``leg``, ``leg.1``, ... when labels repeat; ``part_<i>``
  when unlabelled) and coloured by its producing function (the palette of
  :mod:`shapedsl.geometry.palette`, as in renders).  With ``union=True`` (the default) each
  part's node holds that part's share of the union surface (together a watertight surface
  without interior faces; a part hidden inside others keeps an empty node), with
  ``union=False`` each node is the part's full box.  3MF objects must be closed solids, so with
  ``union=True`` the 3MF holds the union as one object named ``union`` with each triangle
  coloured by its part, and with ``union=False`` one object per part (its box, named as
  above).  OBJ, STL and PLY get the union as one mesh; with ``union=False`` they get every box
  (OBJ one ``o <name>`` object per part; STL and PLY one mesh of all boxes; PLY carries
  per-face colours in both modes).  ``up``, ``units`` and ``scale`` choose the file frame
  (:mod:`shapedsl.geometry.frames`: 3MF z up in millimetres, the others y up in metres).
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

from shapedsl.atomic import write_atomic
from shapedsl.boxes import CENTER, SIZE
from shapedsl.geometry._boolean import run_union
from shapedsl.geometry._common import GeometryError, part_boxes, require
from shapedsl.geometry.frames import FileFrame, output_frame
from shapedsl.geometry.io import Normalization, restore_scale
from shapedsl.geometry.palette import RGB, part_colours
from shapedsl.geometry.triangles import compact, edges_closed, face_areas
from shapedsl.values import Part

FORMATS = ("glb", "gltf", "obj", "stl", "ply", "3mf")

# Unit-cube corners (offsets from the min corner) and 12 outward-facing (counter-clockwise seen
# from outside) triangles.
_CORNERS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                     [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=np.float64)
_TRIS = np.array([[0, 3, 2], [0, 2, 1], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                  [3, 7, 6], [3, 6, 2], [0, 4, 7], [0, 7, 3], [1, 2, 6], [1, 6, 5]], dtype=np.int64)


@dataclass(frozen=True)
class UnionMesh:
    """A triangle mesh: ``vertices`` (V, 3) float64, ``faces`` (F, 3) int64 counter-clockwise
    seen from outside, and ``face_part`` (F,) the index of the part each triangle came from."""

    vertices: np.ndarray
    faces: np.ndarray
    face_part: np.ndarray

    @property
    def volume(self) -> float:
        """Enclosed volume (divergence theorem; exact for a closed, outward-oriented mesh)."""
        a, b, c = (self.vertices[self.faces[:, k]] for k in range(3))
        return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)

    @property
    def area(self) -> float:
        return float(face_areas(self.vertices, self.faces).sum())

    def is_watertight(self) -> bool:
        """Every directed edge appears once and its reverse once: closed and consistently
        oriented (what trimesh calls watertight and winding-consistent, without merging)."""
        return edges_closed(self.faces)

    def piece(self, index: int) -> tuple[np.ndarray, np.ndarray]:
        """The triangles of part ``index`` with their vertices (compacted)."""
        return compact(self.vertices, self.faces[self.face_part == index])


def box_mesh(center: Sequence[float], size: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """A closed box: 8 vertices, 12 outward-facing triangles."""
    c, s = np.asarray(center, dtype=np.float64), np.asarray(size, dtype=np.float64)
    return c - s / 2 + _CORNERS * s, _TRIS.copy()


def part_meshes(parts: Sequence[Part]) -> list[tuple[np.ndarray, np.ndarray]]:
    """One closed box mesh ``(vertices (8, 3), faces (12, 3))`` per part."""
    boxes = part_boxes(parts)
    return [box_mesh(b[CENTER], b[SIZE]) for b in boxes]


def union_mesh(parts: Sequence[Part], isolate: bool = False, timeout: Optional[float] = None) -> UnionMesh:
    """The watertight union of the parts' cuboids (manifold3d ``batch_boolean``).

    ``isolate`` runs the boolean in a child process, so that a native crash becomes a
    :class:`~shapedsl.geometry._common.MeshBooleanError` instead of killing the caller.
    """
    boxes = part_boxes(parts)
    verts, faces, face_part = run_union(boxes, isolate=isolate, timeout=timeout)
    return UnionMesh(verts, faces, face_part)


def node_names(parts: Sequence[Part]) -> list[str]:
    """Unique node names from labels: ``leg``, ``leg.1``, ``leg.2``; ``part_<i>`` if unlabelled."""
    taken: set[str] = set()
    base = [p.name if p.name else f"part_{i}" for i, p in enumerate(parts)]
    wanted = set(base)
    next_suffix: dict[str, int] = {}
    out = []
    for name in base:
        k = next_suffix.get(name, 0)
        candidate = name if k == 0 else f"{name}.{k}"
        while candidate in taken or (k and candidate in wanted):
            k += 1
            candidate = f"{name}.{k}"
        next_suffix[name] = k + 1
        taken.add(candidate)
        out.append(candidate)
    return out


def _pieces(parts: Sequence[Part], union: bool, isolate: bool) -> list[tuple[np.ndarray, np.ndarray]]:
    if not union:
        return part_meshes(parts)
    um = union_mesh(parts, isolate=isolate)
    order = np.argsort(um.face_part, kind="stable")
    bounds = np.searchsorted(um.face_part[order], np.arange(len(parts) + 1))
    return [compact(um.vertices, um.faces[order[bounds[i]:bounds[i + 1]]]) for i in range(len(parts))]


def _objects_3mf(parts: Sequence[Part], union: bool, by: str, isolate: bool, frame: FileFrame) -> list:
    """3MF objects, each a closed solid: the union (a colour per triangle), or one box per part."""
    from shapedsl.geometry.threemf import Object3MF
    colours = np.array(part_colours(parts, by), dtype=np.uint8)
    if union:
        um = union_mesh(parts, isolate=isolate)
        return [Object3MF("union", frame.to_file(um.vertices), um.faces, colours[um.face_part])]
    return [Object3MF(name, frame.to_file(v), f, tuple(rgb))
            for (v, f), name, rgb in zip(part_meshes(parts), node_names(parts), colours.tolist())]


def scene(parts: Sequence[Part], union: bool = True, by: str = "function", isolate: bool = False,
          frame: FileFrame = FileFrame()) -> Any:
    """A ``trimesh.Scene`` with one node per part (named, coloured, label/function/center/size
    in the mesh's glTF ``extras``, in shapedsl's coordinates); a part with no surface of its own
    is an empty node.  Vertices are in ``frame``."""
    trimesh = require("trimesh", "mesh export")
    from trimesh.visual import TextureVisuals
    from trimesh.visual.material import PBRMaterial
    parts = list(parts)
    names = node_names(parts)
    colours = part_colours(parts, by)
    materials: dict[RGB, Any] = {}
    sc = trimesh.Scene()
    for i, ((verts, faces), name, rgb) in enumerate(zip(_pieces(parts, union, isolate), names, colours)):
        if len(faces) == 0:
            sc.graph.update(frame_to=name, frame_from=sc.graph.base_frame)
            continue
        if rgb not in materials:
            materials[rgb] = PBRMaterial(name="rgb_%02x%02x%02x" % rgb, baseColorFactor=(*rgb, 255),
                                         metallicFactor=0.0, roughnessFactor=0.8)
        m = trimesh.Trimesh(frame.to_file(verts), faces, process=False)
        m.visual = TextureVisuals(material=materials[rgb])
        m.metadata.update({"label": parts[i].name, "function": parts[i].origin, "index": i,
                           **{k: v for k, v in parts[i].to_json().items() if k in ("center", "size")}})
        sc.add_geometry(m, node_name=name, geom_name=name)
    return sc


def _single(parts: Sequence[Part], union: bool, by: str, isolate: bool, colours: bool,
            frame: FileFrame) -> Any:
    trimesh = require("trimesh", "mesh export")
    rgb = np.array(part_colours(parts, by), dtype=np.uint8)
    if union:
        um = union_mesh(parts, isolate=isolate)
        verts, faces, owner = um.vertices, um.faces, um.face_part
    else:
        meshes = part_meshes(parts)
        verts = np.concatenate([v for v, _ in meshes])
        faces = np.concatenate([f + 8 * i for i, (_, f) in enumerate(meshes)])
        owner = np.repeat(np.arange(len(meshes)), 12)
    m = trimesh.Trimesh(frame.to_file(verts), faces, process=False)
    if colours:
        fc = np.full((len(faces), 4), 255, dtype=np.uint8)
        fc[:, :3] = rgb[owner]
        m.visual.face_colors = fc
    return m


def export(parts: Sequence[Part], path: str | os.PathLike, union: bool = True,
           restore: Optional[Normalization] = None, by: str = "function", isolate: bool = False,
           up: Optional[str] = None, units: Optional[str] = None, scale: float = 1.0) -> Path:
    """Write the parts as a mesh file; the format comes from the suffix (see :data:`FORMATS`).

    ``restore`` (a seed's :class:`~shapedsl.geometry.io.Normalization`) maps normalised parts
    back to original coordinates first.  ``up`` ("y" or "z"), ``units`` (a 3MF unit name or
    alias, e.g. "mm") and ``scale`` give the file frame; None takes the format's default
    (:func:`shapedsl.geometry.frames.output_frame`).  Returns the path written.
    """
    path = Path(path)
    fmt = path.suffix.lower().lstrip(".")
    if fmt not in FORMATS:
        raise GeometryError(f"{path}: unknown mesh format '{path.suffix}' "
                            f"(use one of: {', '.join('.' + f for f in FORMATS)})")
    try:
        frame = output_frame(fmt, up, units, scale)
    except ValueError as exc:
        raise GeometryError(f"{path}: {exc}") from None
    parts = list(parts)
    part_boxes(parts)  # empty / degenerate inputs fail before anything is built
    if restore is not None:
        parts = restore_scale(parts, restore)
    trimesh = require("trimesh", "mesh export")
    if fmt == "3mf":
        from shapedsl.geometry.threemf import export_3mf
        data: bytes | str = export_3mf(_objects_3mf(parts, union, by, isolate, frame), frame)
    elif fmt in ("glb", "gltf"):
        sc = scene(parts, union=union, by=by, isolate=isolate, frame=frame)
        if fmt == "glb":
            data = sc.export(file_type="glb")
        else:
            from trimesh.exchange.gltf import export_gltf
            files = export_gltf(sc, embed_buffers=True)
            data = files["model.gltf"]
    elif fmt == "obj" and not union:
        sc = trimesh.Scene()
        for (v, f), name in zip(part_meshes(parts), node_names(parts)):
            sc.add_geometry(trimesh.Trimesh(frame.to_file(v), f, process=False), node_name=name, geom_name=name)
        data = sc.export(file_type="obj", include_normals=False)
    else:
        mesh = _single(parts, union, by, isolate, colours=(fmt == "ply"), frame=frame)
        data = mesh.export(file_type=fmt) if fmt != "obj" else mesh.export(file_type="obj", include_normals=False)
    return write_atomic(path, data, error=GeometryError)
