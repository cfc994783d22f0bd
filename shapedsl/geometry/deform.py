"""Cage deformation of a mesh by two executions of a program (ShapeLib's use of programs as
editing handles): the source execution's cuboids are the cage around the mesh, the target
execution's cuboids say where each cage cell goes.

For each vertex ``v`` and source cuboid ``i`` (centre ``c_i``, size ``s_i``):

* local coordinates ``u_i = (v - c_i) / s_i`` (``[-1/2, 1/2]^3`` inside the cuboid, extended
  linearly outside it), re-expressed in the matching target cuboid: ``v_i' = c_i' + u_i * s_i'``;
* weights ``w_i``: a vertex inside exactly one source cuboid follows that cuboid alone
  (``w = 1`` there, 0 elsewhere).  A vertex inside several cuboids blends those cuboids, each
  weighted by how deep inside it the vertex lies (its distance to that cuboid's surface), so
  the weight of a cuboid fades to 0 as the vertex reaches its surface and the map stays
  continuous where cuboids overlap.  A vertex outside every cuboid blends all of them by
  inverse distance to each cuboid's surface (Shepard weights ``1 / dist^power``, power 2 by
  default), which tends to the nearest cuboid's own map as the vertex approaches it;
* the new vertex is ``sum_i w_i v_i' / sum_i w_i``.  Faces are unchanged.

"Inside" is closed (a vertex on a cuboid's surface is inside it), up to ``tol``.  When the two
executions are equal every ``v_i' = v``, so the mesh is returned unchanged (up to rounding).
Parts correspond by position in the two part lists; different part counts are an error.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

from shapedsl.atomic import write_atomic
from shapedsl.boxes import CENTER, SIZE
from shapedsl.geometry._common import (GeometryError, GeometryInputError, PartCountMismatchError,
                                       part_boxes, require)
from shapedsl.values import Part

DEFAULT_POWER = 2.0
#: Vertices per chunk (memory is about chunk x parts x 3 doubles, a few times over).
CHUNK = 65_536


def _weights(v: np.ndarray, centre: np.ndarray, half: np.ndarray, power: float, tol: float) -> np.ndarray:
    """``(V, P)`` normalised weights of vertices ``v`` over boxes (centres, half sizes)."""
    q = np.abs(v[:, None, :] - centre[None]) - half[None]             # > 0 outside along an axis
    inside = (q <= tol).all(axis=2)                                   # (V, P)
    depth = np.clip(-q.max(axis=2), 0.0, None)                        # distance to surface, inside
    outside = np.linalg.norm(np.clip(q, 0.0, None), axis=2)           # distance to box, outside
    n_in = inside.sum(axis=1)
    w = np.zeros(inside.shape, dtype=np.float64)
    one = n_in == 1
    w[one] = inside[one]
    many = n_in > 1
    if many.any():
        wm = np.where(inside[many], depth[many], 0.0)
        flat = wm.sum(axis=1) <= 0                                    # on all their surfaces
        wm[flat] = inside[many][flat]
        w[many] = wm
    none = n_in == 0
    if none.any():
        w[none] = 1.0 / np.maximum(outside[none], 1e-300) ** power
    return w / w.sum(axis=1, keepdims=True)


def deform_vertices(vertices: np.ndarray, src: np.ndarray, dst: np.ndarray,
                    power: float = DEFAULT_POWER, tol: Optional[float] = None) -> np.ndarray:
    """:func:`deform_mesh` on ``(P, 6)`` box arrays (:mod:`shapedsl.boxes`)."""
    v = np.asarray(vertices, dtype=np.float64)
    if v.ndim != 2 or v.shape[1] != 3:
        raise GeometryError(f"vertices must be an (n, 3) array, got shape {v.shape}")
    if not np.isfinite(v).all():
        raise GeometryError("vertices must be finite")
    if tol is None:
        tol = 1e-9 * max(1.0, float(np.abs(src).max()))
    c, s = src[:, CENTER], src[:, SIZE]
    c2, s2 = dst[:, CENTER], dst[:, SIZE]
    out = np.empty_like(v)
    for start in range(0, len(v), CHUNK):
        chunk = v[start:start + CHUNK]
        w = _weights(chunk, c, s / 2, power, tol)                     # (V, P)
        u = (chunk[:, None, :] - c[None]) / s[None]                   # (V, P, 3)
        moved = c2[None] + u * s2[None]
        out[start:start + CHUNK] = np.einsum("vp,vpk->vk", w, moved)
    return out


def deform_mesh(vertices: np.ndarray, src_parts: Sequence[Part], dst_parts: Sequence[Part],
                power: float = DEFAULT_POWER) -> np.ndarray:
    """New ``(n, 3)`` vertex positions: ``vertices`` carried from the source parts' cuboids to
    the target parts' (matched by position in the lists)."""
    src = part_boxes(src_parts, "the source execution")
    dst = part_boxes(dst_parts, "the target execution")
    if len(src) != len(dst):
        raise PartCountMismatchError(
            f"the two executions have different part counts ({len(src)} vs {len(dst)}): parts are "
            "matched by position, so the deformation needs the same number of parts in both")
    if not power > 0:
        raise GeometryError(f"the inverse-distance power must be > 0, got {power!r}")
    return deform_vertices(vertices, src, dst, power)


def _deform_geometry(geom: Any, transform: np.ndarray, src: Sequence[Part], dst: Sequence[Part],
                     power: float) -> Any:
    trimesh = require("trimesh", "mesh deformation")
    g = geom.copy()
    world = trimesh.transformations.transform_points(np.asarray(g.vertices, dtype=np.float64), transform)
    moved = deform_mesh(world, src, dst, power)
    g.vertices = trimesh.transformations.transform_points(moved, np.linalg.inv(transform))
    return g


def _rgb_of(geom: Any) -> Any:
    """A mesh's colour for 3MF: its face colours ((F, 3) uint8), else its material's base
    colour, else grey."""
    visual = getattr(geom, "visual", None)
    try:
        if visual is not None and getattr(visual, "kind", None) == "face":
            return np.asarray(visual.face_colors)[:, :3].astype(np.uint8)
        base = getattr(getattr(visual, "material", None), "baseColorFactor", None)
        if base is not None:
            b = np.asarray(base)
            return int(b[0]), int(b[1]), int(b[2])
    except (AttributeError, IndexError, TypeError, ValueError):
        pass
    return (160, 160, 160)


def _load_scene(mesh_path: Path) -> Any:
    """The mesh file as a ``trimesh.Scene``: 3MF through :func:`shapedsl.geometry.threemf.read_3mf`
    (into shapedsl's frame, no extra packages), everything else through ``trimesh.load``."""
    trimesh = require("trimesh", "mesh deformation")
    if mesh_path.suffix.lower() == ".3mf":
        from shapedsl.geometry.threemf import ThreeMFError, read_3mf
        try:
            meshes = read_3mf(mesh_path.read_bytes())
        except (ThreeMFError, OSError) as exc:
            raise GeometryInputError(f"{mesh_path}: cannot read the 3MF: {exc}") from None
        sc = trimesh.Scene()
        for name, v, f, rgb in meshes:
            m = trimesh.Trimesh(v, f, process=False)
            m.visual.face_colors = np.c_[rgb, np.full(len(f), 255, dtype=np.uint8)]
            sc.add_geometry(m, node_name=name, geom_name=name)
        return sc
    try:
        return trimesh.load(str(mesh_path), process=False, force="scene")
    except ImportError as exc:  # a format whose trimesh reader needs another package
        raise GeometryInputError(f"{mesh_path}: reading '{mesh_path.suffix}' needs the Python package "
                                 f"'{exc.name or exc}': pip install {exc.name or '<it>'}") from None
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise GeometryInputError(f"{mesh_path}: cannot read the mesh: {exc}") from None


def deform_file(mesh_path: str | os.PathLike, from_program: str | os.PathLike,
                to_program: str | os.PathLike, out_path: str | os.PathLike,
                power: float = DEFAULT_POWER, seed: Optional[int] = 0) -> Path:
    """Deform a mesh file by two executions (programs or parts JSON files) and write the result
    (format from ``out_path``'s suffix, as trimesh writes it; written atomically).

    The mesh must be in the frame of the programs (the normalised frame for programs made from
    seed shapes); a 3MF is read back into that frame from its own (its unit, z up, and the
    shapedsl frame it records), and a 3MF is written in the default 3MF frame of ``export``.  Scenes keep their nodes, names and transforms: every node's vertices are
    deformed in world coordinates and mapped back into the node's frame.
    """
    from shapedsl.geometry.io import load_parts
    trimesh = require("trimesh", "mesh deformation")
    src, dst = load_parts(from_program, seed), load_parts(to_program, seed)
    if len(src) != len(dst):
        raise PartCountMismatchError(
            f"{from_program} and {to_program} have different part counts ({len(src)} vs {len(dst)}): "
            "parts are matched by position, so the deformation needs the same number of parts in both")
    mesh_path, out_path = Path(mesh_path), Path(out_path)
    if not mesh_path.is_file():
        raise GeometryInputError(f"{mesh_path}: no such mesh file")
    loaded = _load_scene(mesh_path)
    nodes = list(loaded.graph.nodes_geometry)
    if not nodes:
        raise GeometryInputError(f"{mesh_path}: holds no mesh geometry")
    out = trimesh.Scene()
    for node in nodes:
        transform, gname = loaded.graph[node]
        geom = loaded.geometry[gname]
        if not hasattr(geom, "faces"):
            raise GeometryInputError(f"{mesh_path}: node {node!r} is not a triangle mesh")
        moved = _deform_geometry(geom, np.asarray(transform, dtype=np.float64), src, dst, power)
        out.add_geometry(moved, node_name=node, geom_name=node, transform=transform)
    fmt = out_path.suffix.lower().lstrip(".")
    single = len(nodes) == 1 and fmt in ("stl", "ply", "obj", "off")
    try:
        if single:
            g = out.geometry[nodes[0]].copy()
            g.apply_transform(out.graph[nodes[0]][0])
            data = g.export(file_type=fmt)
        elif fmt == "3mf":
            from shapedsl.geometry.frames import output_frame
            from shapedsl.geometry.threemf import Object3MF, export_3mf
            frame = output_frame("3mf")
            objects = []
            for node in nodes:
                g = out.geometry[node].copy()
                g.apply_transform(out.graph[node][0])
                objects.append(Object3MF(node, frame.to_file(np.asarray(g.vertices)), np.asarray(g.faces),
                                         _rgb_of(g)))
            data = export_3mf(objects, frame)
        elif fmt == "gltf":
            from trimesh.exchange.gltf import export_gltf
            data = export_gltf(out, embed_buffers=True)["model.gltf"]
        else:
            data = out.export(file_type=fmt)
    except (ValueError, KeyError, NotImplementedError, ImportError) as exc:
        raise GeometryError(f"{out_path}: cannot write a '{out_path.suffix}' mesh: {exc}") from None
    return write_atomic(out_path, data, error=GeometryError)
