"""The boolean union of boxes with manifold3d, in this process or in a child process.

:func:`union_boxes` takes an ``(n, 6)`` box array (centres, sizes) and returns the union's
vertices, triangles and, per triangle, the index of the box it came from (manifold3d keeps
each input's ``original_id`` through the boolean).  The union is one ``batch_boolean(Add)`` call,
which manifold3d evaluates as a balanced tree of unions, so 10,000 boxes take seconds.

manifold3d is native code: a crash there would take the caller down with it.  With
``isolate=True`` :func:`run_union` runs the boolean in ``python -m shapedsl.geometry._boolean``,
sending the boxes on stdin and reading the result on stdout (``.npy`` / ``.npz`` bytes), and
turns a crash (a signal, a non-zero exit) into :class:`MeshBooleanError`.

Touching parts: manifold3d resolves exactly coincident faces by symbolic perturbation, which
may keep two face-to-face touching boxes as two shells with coincident faces (seen for a chair
back standing flush on its seat), leaving interior faces in the "union".  So every box is first
grown by ``eps = GROW * extent`` on every side (``extent`` the largest coordinate magnitude),
which turns touching into a sliver of overlap that the union merges.  Every vertex of the
result lies on grown box planes and is snapped back onto the original plane; vertices that
land on the same point are merged and the triangles that collapse are dropped.  When that
leaves a closed, consistently oriented mesh (always, unless parts touch only along an edge
or at a corner, where a closed mesh cannot have merged vertices), it is the result, with exact
coordinates; otherwise the grown union itself is (a true manifold, parts touching along an
edge joined by a neck ``2 * eps`` wide, coordinates within ``eps`` of exact).
"""
from __future__ import annotations

import io
import signal
import subprocess
import sys
from typing import Optional

import numpy as np

from shapedsl.geometry._common import MeshBooleanError, require


#: Relative amount by which boxes are grown before the boolean (see the module doc-string).
GROW = 1e-9


def _snap(verts: np.ndarray, lo: np.ndarray, hi: np.ndarray, eps: float) -> np.ndarray:
    """Move each vertex coordinate lying on a grown box plane back onto the original plane.
    Original planes closer than ``eps / 1000`` (the same plane, computed two ways: 0.0 + 0.1/2
    and 0.4 - 0.7/2) are given one coordinate, so coincident vertices become equal."""
    out = verts.copy()
    for a in range(3):
        grown = np.concatenate([lo[:, a] - eps, hi[:, a] + eps])
        orig = np.concatenate([lo[:, a], hi[:, a]])
        values = np.sort(orig)
        starts = np.concatenate([[True], np.diff(values) > eps / 1000])
        rep = values[starts][np.cumsum(starts) - 1]
        orig = rep[np.searchsorted(values, orig)]
        order = np.argsort(grown, kind="stable")
        grown, orig = grown[order], orig[order]
        x = verts[:, a]
        i = np.clip(np.searchsorted(grown, x), 1, len(grown) - 1)
        nearer = np.where(np.abs(grown[i - 1] - x) <= np.abs(grown[i] - x), i - 1, i)
        hit = np.abs(grown[nearer] - x) <= eps / 2
        out[hit, a] = orig[nearer[hit]]
    return out


def _merge_collapsed(verts: np.ndarray, faces: np.ndarray,
                     face_box: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Merge vertices at identical positions; drop triangles that lose a corner."""
    uniq, inverse = np.unique(verts, axis=0, return_inverse=True)
    f = inverse.reshape(-1)[faces]
    keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 2] != f[:, 0])
    return uniq, f[keep], face_box[keep]


def _closed(faces: np.ndarray) -> bool:
    from shapedsl.geometry.mesh import edges_closed
    return edges_closed(faces)


def union_boxes(boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Union of validated boxes: ``(vertices (V, 3) float64, faces (F, 3) int64, face_box (F,))``."""
    m3d = require("manifold3d", "the mesh union")
    Manifold = m3d.Manifold
    lo, hi = boxes[:, :3] - boxes[:, 3:] / 2, boxes[:, :3] + boxes[:, 3:] / 2
    eps = GROW * max(float(np.abs(lo).max()), float(np.abs(hi).max()), float(boxes[:, 3:].max()))
    grown = boxes.copy()
    grown[:, 3:] += 2 * eps
    cubes = []
    ids = np.empty(len(boxes), dtype=np.int64)
    for i, (cx, cy, cz, w, h, d) in enumerate(grown.tolist()):
        cube = Manifold.cube((w, h, d), True).translate((cx, cy, cz)).as_original()
        ids[i] = cube.original_id()
        cubes.append(cube)
    union = Manifold.batch_boolean(cubes, m3d.OpType.Add) if len(cubes) > 1 else cubes[0]
    status = union.status()
    if status != m3d.Error.NoError:
        raise MeshBooleanError(f"the mesh union failed: manifold3d reports {status}")
    mesh = union.to_mesh64() if hasattr(union, "to_mesh64") else union.to_mesh()
    grown_verts = np.asarray(mesh.vert_properties, dtype=np.float64)[:, :3].copy()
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
    face_box = face_box.astype(np.int64)
    snapped = _merge_collapsed(_snap(grown_verts, lo, hi, eps), faces, face_box)
    if len(snapped[1]) and _closed(snapped[1]):
        return snapped
    return grown_verts, faces, face_box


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
