"""The boolean union of boxes with manifold3d, in this process or in a child process.

:func:`union_boxes` takes an ``(n, 6)`` box array (centres, sizes) and returns the union's
vertices, triangles and, per triangle, the index of the box it came from (manifold3d keeps
each input's ``original_id`` through the boolean).  The union is one ``batch_boolean(Add)`` call,
which manifold3d evaluates as a balanced tree of unions, so 10,000 boxes take seconds.

manifold3d is native code: a crash there would take the caller down with it.  With
``isolate=True`` :func:`run_union` runs the boolean in ``python -m shapedsl.geometry._boolean``,
sending the boxes on stdin and reading the result on stdout (``.npy`` / ``.npz`` bytes), and
turns a crash (a signal, a non-zero exit) into :class:`MeshBooleanError`.

The rule for parts that touch (docs/geometry.md, "Meshes"): parts closer than a tolerance are
one solid, so that every consumer's default load (which merges vertices closer than its own
tolerance, e.g. trimesh's 1e-8) reads a closed, 2-manifold mesh.  With ``r`` the half diagonal
of the shape's bounding box (1 or a little more for a normalised shape):

1. **Weld.** Per axis, box face planes within ``WELD * r`` (2e-4 r) of each other are moved onto
   one plane (the smallest value of the group).  Gaps and overlaps smaller than that, such
   as those left by frames rounded to 4 decimals, become exact contact.  A box thinner than the
   tolerance keeps its own planes on that axis.
2. **Union with exact coordinates.** manifold3d resolves exactly coincident faces by symbolic
   perturbation, which may keep two face-to-face touching boxes as two shells with coincident
   faces.  So every box is grown by ``eps = GROW * extent`` (``extent`` the largest coordinate
   magnitude), which turns contact into a sliver of overlap that the union merges; every vertex
   of the result is snapped back onto its original plane, vertices that land on the same point
   are merged and the triangles that collapse are dropped.  When that leaves a closed,
   consistently oriented mesh, it is the result, with exact (welded) coordinates.
3. **Necks.** That fails where parts touch only along an edge or at a corner: a closed mesh
   cannot share that edge between four faces, nor that vertex between two solids.  So, before
   step 2, each box in such a contact (found by :func:`edge_contacts`) is enlarged by
   ``NECK * r`` (1e-5 r) on every side, and the contact becomes a neck ``2 * NECK * r`` wide:
   far wider than any reader's merge tolerance, so it survives every reader.
4. If even that is not closed, the union of the boxes grown by ``NECK * r`` is returned as
   manifold3d gives it (a true manifold, coordinates within ``NECK * r`` of exact).
"""
from __future__ import annotations

import io
import signal
import subprocess
import sys
from typing import Optional

import numpy as np

from shapedsl.boxes import SIZE, bounds
from shapedsl.geometry._common import MeshBooleanError, require
from shapedsl.geometry.triangles import edges_closed


#: Relative amount by which boxes are grown before the boolean (step 2 of the module doc-string).
GROW = 1e-9
#: Face planes closer than this times the shape's radius are welded into one (step 1).
WELD = 2e-4
#: Boxes touching only along an edge or at a corner are enlarged by this times the radius (step 3).
NECK = 1e-5


def shape_radius(lo: np.ndarray, hi: np.ndarray) -> float:
    """Half the diagonal of the bounding box of all boxes (the unit the tolerances scale with)."""
    return float(np.linalg.norm(hi.max(axis=0) - lo.min(axis=0))) / 2


def weld(lo: np.ndarray, hi: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Step 1: per axis, group the sorted face coordinates (a group holds the values within
    ``tol`` of its smallest one) and move each onto the smallest value of its group, so planes
    that stay distinct are more than ``tol`` apart.  A box whose two planes would become one
    keeps its own on that axis."""
    lo, hi = lo.copy(), hi.copy()
    n = len(lo)
    for a in range(3):
        values = np.concatenate([lo[:, a], hi[:, a]])
        order = np.argsort(values, kind="stable")
        v = values[order]
        rep = np.empty_like(v)
        start = v[0]
        for k, x in enumerate(v.tolist()):
            if x - start > tol:
                start = x
            rep[k] = start
        welded = np.empty_like(values)
        welded[order] = rep
        new_lo, new_hi = welded[:n], welded[n:]
        ok = new_hi > new_lo
        lo[ok, a], hi[ok, a] = new_lo[ok], new_hi[ok]
    return lo, hi


def edge_contacts(lo: np.ndarray, hi: np.ndarray, chunk: int = 1 << 22) -> np.ndarray:
    """Boolean mask of the boxes that touch another box only along an edge or at a corner
    (closed intervals meet on every axis, with zero overlap on two or three of them).  A sweep
    along x: only pairs whose x intervals meet are compared."""
    n = len(lo)
    mask = np.zeros(n, dtype=bool)
    order = np.argsort(lo[:, 0], kind="stable")
    slo, shi = lo[order], hi[order]
    end = np.searchsorted(slo[:, 0], shi[:, 0], side="right")
    counts = np.maximum(end - np.arange(1, n + 1), 0)
    first = np.cumsum(counts) - counts
    total = int(counts.sum())
    for s in range(0, total, chunk):
        k = np.arange(s, min(total, s + chunk))
        i = np.searchsorted(first, k, side="right") - 1
        i = np.where(counts[i] > 0, i, np.searchsorted(first + counts, k, side="right"))
        j = i + 1 + (k - first[i])
        ov = np.minimum(shi[i], shi[j]) - np.maximum(slo[i], slo[j])
        touch = (ov >= 0).all(axis=1) & ((ov == 0).sum(axis=1) >= 2)
        mask[order[i[touch]]] = True
        mask[order[j[touch]]] = True
    return mask


#: A coordinate within ``SNAP * eps`` of an original plane is snapped onto it.  manifold3d
#: moves vertices of the slivers it creates by up to some ``10 * eps``; the planes are at least
#: ``NECK * r`` apart (welded planes ``WELD * r``), so the window is also kept below a quarter of
#: that and the nearest plane is never ambiguous.
SNAP = 1000.0


def _snap(verts: np.ndarray, lo: np.ndarray, hi: np.ndarray, window: float) -> tuple[np.ndarray, np.ndarray]:
    """Move each vertex coordinate within ``window`` of an original box plane onto it.
    Returns the vertices and, per vertex, how many of its coordinates lie on a plane."""
    out = verts.copy()
    on_plane = np.zeros(len(verts), dtype=np.int64)
    for a in range(3):
        planes = np.unique(np.concatenate([lo[:, a], hi[:, a]]))
        x = verts[:, a]
        i = np.clip(np.searchsorted(planes, x), 1, max(1, len(planes) - 1))
        if len(planes) == 1:
            nearer = np.zeros(len(x), dtype=np.int64)
        else:
            nearer = np.where(np.abs(planes[i - 1] - x) <= np.abs(planes[i] - x), i - 1, i)
        hit = np.abs(planes[nearer] - x) <= window
        out[hit, a] = planes[nearer[hit]]
        on_plane += hit
    return out, on_plane


def _merge_collapsed(verts: np.ndarray, on_plane: np.ndarray, faces: np.ndarray, face_box: np.ndarray,
                     window: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Merge vertices closer than ``window`` (manifold3d leaves some off the planes, along an
    edge, a fraction of ``eps`` from one that is on them); each group keeps the position of the
    member with the most coordinates on a plane.  Drop triangles that lose a corner."""
    spatial = require("scipy.spatial", "the mesh union")
    csgraph = require("scipy.sparse.csgraph", "the mesh union")
    sparse = require("scipy.sparse", "the mesh union")
    pairs = spatial.cKDTree(verts).query_pairs(window, output_type="ndarray")
    n = len(verts)
    graph = sparse.coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, label = csgraph.connected_components(graph, directed=False)
    best = np.lexsort((np.arange(n), -on_plane, label))       # per group: most on-plane, then first
    first = best[np.concatenate([[True], np.diff(label[best]) != 0])]
    rep = np.empty(label.max() + 1, dtype=np.int64)
    rep[label[first]] = first
    uniq, inverse = np.unique(verts[rep[label]], axis=0, return_inverse=True)
    f = inverse.reshape(-1)[faces]
    keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 2] != f[:, 0])
    return uniq, f[keep], face_box[keep]


def _manifold_union(lo: np.ndarray, hi: np.ndarray, grow: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The manifold3d union of the boxes ``[lo - grow, hi + grow]``, with each face's box index."""
    m3d = require("manifold3d", "the mesh union")
    Manifold = m3d.Manifold
    size = hi - lo + 2 * grow
    center = (lo + hi) / 2
    cubes = []
    ids = np.empty(len(lo), dtype=np.int64)
    for i, ((w, h, d), (cx, cy, cz)) in enumerate(zip(size.tolist(), center.tolist())):
        cube = Manifold.cube((w, h, d), True).translate((cx, cy, cz)).as_original()
        ids[i] = cube.original_id()
        cubes.append(cube)
    union = Manifold.batch_boolean(cubes, m3d.OpType.Add) if len(cubes) > 1 else cubes[0]
    status = union.status()
    if status != m3d.Error.NoError:
        raise MeshBooleanError(f"the mesh union failed: manifold3d reports {status}")
    mesh = union.to_mesh64() if hasattr(union, "to_mesh64") else union.to_mesh()
    verts = np.asarray(mesh.vert_properties, dtype=np.float64)[:, :3].copy()
    faces = np.asarray(mesh.tri_verts, dtype=np.int64).reshape(-1, 3).copy()
    run_index = np.asarray(mesh.run_index, dtype=np.int64) // 3
    run_ids = np.asarray(mesh.run_original_id, dtype=np.int64)
    order = np.argsort(ids)
    pos = np.searchsorted(ids[order], run_ids)
    if np.any(pos >= len(ids)) or np.any(ids[order][np.minimum(pos, len(ids) - 1)] != run_ids):
        raise MeshBooleanError("the mesh union lost track of which part a face came from")
    run_box = order[pos]
    face_box = np.repeat(run_box, np.diff(run_index)) if len(run_ids) else np.empty(0, np.int64)
    if len(face_box) != len(faces):
        raise MeshBooleanError("the mesh union returned inconsistent face runs")
    return verts, faces, face_box.astype(np.int64)


def _exact_union(lo: np.ndarray, hi: np.ndarray, eps: float,
                 r: float) -> Optional[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Step 2: grow by ``eps``, unite, snap back; None when the snapped mesh is not closed."""
    verts, faces, face_box = _manifold_union(lo, hi, eps)
    window = min(SNAP * eps, NECK * r / 4)
    snapped_verts, on_plane = _snap(verts, lo, hi, window)
    snapped = _merge_collapsed(snapped_verts, on_plane, faces, face_box, window)
    return snapped if len(snapped[1]) and edges_closed(snapped[1]) else None


def union_boxes(boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Union of validated boxes (:mod:`shapedsl.boxes` layout), by the rule of the module
    doc-string: ``(vertices (V, 3) float64, faces (F, 3) int64, face_box (F,))``."""
    lo, hi = bounds(boxes)
    r = shape_radius(lo, hi)
    eps = GROW * max(float(np.abs(lo).max()), float(np.abs(hi).max()), float(boxes[:, SIZE].max()))
    lo, hi = weld(lo, hi, WELD * r)
    neck = edge_contacts(lo, hi)
    if neck.any():
        lo, hi = lo.copy(), hi.copy()
        lo[neck] -= NECK * r
        hi[neck] += NECK * r
    result = _exact_union(lo, hi, eps, r)
    if result is not None:
        return result
    return _manifold_union(lo, hi, NECK * r)


def run_union(boxes: np.ndarray, isolate: bool = False,
              timeout: Optional[float] = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`union_boxes` here, or (``isolate``) in a child process that may crash safely."""
    if not isolate:
        return union_boxes(boxes)
    require("manifold3d", "the mesh union")  # fail here, with the install hint, not in the child
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(boxes, dtype=np.float64), allow_pickle=False)
    try:
        proc = subprocess.run([sys.executable, "-m", "shapedsl.geometry._boolean"], input=buf.getvalue(),
                              capture_output=True, timeout=timeout, check=False)
    except subprocess.TimeoutExpired:
        raise MeshBooleanError(f"the mesh union of {len(boxes)} parts took longer than {timeout} s") from None
    except OSError as exc:
        raise MeshBooleanError(f"cannot start the mesh union process: {exc}") from None
    if proc.returncode != 0:
        if proc.returncode < 0:
            try:
                why = f"crashed ({signal.Signals(-proc.returncode).name})"
            except ValueError:
                why = f"crashed (signal {-proc.returncode})"
        else:
            why = f"failed (exit {proc.returncode})"
        err = proc.stderr.decode("utf-8", "replace").strip().splitlines()
        raise MeshBooleanError(f"the mesh union of {len(boxes)} parts {why}"
                               + (f": {err[-1]}" if err else ""))
    try:
        data = np.load(io.BytesIO(proc.stdout), allow_pickle=False)
        return data["vertices"], data["faces"], data["face_box"]
    except Exception as exc:  # a garbled reply is a failed boolean, whatever numpy raised
        raise MeshBooleanError(f"the mesh union process returned no readable mesh ({exc})") from None


def _main() -> int:
    boxes = np.load(io.BytesIO(sys.stdin.buffer.read()), allow_pickle=False)
    try:
        verts, faces, face_box = union_boxes(boxes)
    except MeshBooleanError as exc:
        print(str(exc), file=sys.stderr)
        return 1
    out = io.BytesIO()
    np.savez(out, vertices=verts, faces=faces, face_box=face_box)
    sys.stdout.buffer.write(out.getvalue())
    sys.stdout.buffer.flush()
    return 0


if __name__ == "__main__":
    sys.exit(_main())
