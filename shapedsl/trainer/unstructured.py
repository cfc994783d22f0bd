"""Unstructured input (voxels, points): the target as the network and the selection see it, and
the choice among nucleus samples by Chamfer distance (points) or IoU (voxels).

Shapes are compared in the network's normalised frame: the input's bounding box centred, its
longest side 2.  A mesh gives surface points directly; its voxels are the cells its surface
points touch, with enclosed cavities filled (``scipy.ndimage.binary_fill_holes``), which matches
the solid occupancy of cuboid shapes the network was trained on.
"""
from __future__ import annotations

import time
from typing import Optional

import numpy as np

from shapedsl import boxes
from shapedsl.values import CoordFrame, Part

from shapedsl.trainer.config import Config
from shapedsl.trainer.data import NETWORK_SIDE
from shapedsl.trainer.tokenizer import make_part_call

UNSTRUCTURED_SAMPLES = 1000     # nucleus samples per shape when no max_samples is given
TOP_P = 0.9                     # their nucleus (top-p) mass
SELECT_POINTS = 1024            # points per candidate for the Chamfer choice
MESH_POINTS = 20_000            # surface points read from a mesh


def _norm_parts(parts, centre, scale) -> list[Part]:
    return boxes.to_parts(boxes.transform(boxes.from_parts(parts), centre, scale))


def voxels_from_points(points: np.ndarray, resolution: int) -> np.ndarray:
    from scipy import ndimage
    idx = np.clip(((points + 1.0) / 2.0 * resolution).astype(int), 0, resolution - 1)
    grid = np.zeros((resolution,) * 3, dtype=bool)
    grid[idx[:, 0], idx[:, 1], idx[:, 2]] = True
    return ndimage.binary_fill_holes(grid)


def points_input(points: np.ndarray, cfg: Config, seed: int = 0):
    """``(bbox, network input, target)`` for a surface point sample in any coordinates."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, scale = boxes.unit_box(lo, hi, NETWORK_SIDE)
    norm = (points - centre) * scale
    ext = hi - lo
    bbox = CoordFrame(*(float(v) for v in ext), *(float(v) for v in centre))
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(norm), size=cfg.points, replace=len(norm) < cfg.points)
    out = {"aspect": (ext / ext.max()).astype(np.float32)}
    vox = voxels_from_points(norm, cfg.voxel_resolution)
    if cfg.modality == "points":
        out["points"] = norm[pick].astype(np.float32)
    else:
        out["voxels"] = vox
    return bbox, out, {"points": norm, "voxels": vox, "centre": centre, "scale": scale}


def parts_target(parts, cfg: Config, seed: int = 0) -> dict:
    from shapedsl.geometry import sample_surface, voxelize
    centre, scale = boxes.unit_box(*boxes.envelope(boxes.from_parts(parts)), NETWORK_SIDE)
    norm = _norm_parts(parts, centre, scale)
    return {"points": sample_surface(norm, 4096, seed=seed), "voxels": voxelize(norm, cfg.voxel_resolution),
            "centre": centre, "scale": scale}


def mesh_points(path, seed: int = 0) -> np.ndarray:
    """Surface points of a mesh file (trimesh)."""
    from shapedsl.geometry._common import require
    from shapedsl.geometry.points import sample_mesh_surface
    trimesh = require("trimesh", "reading meshes")
    mesh = trimesh.load(str(path), force="mesh")
    return sample_mesh_surface(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces), MESH_POINTS, seed)


def score(parts, target: dict, cfg: Config, seed: int = 0) -> float:
    """Lower is better: Chamfer distance (points models) or 1 - IoU (voxel models)."""
    from shapedsl.geometry import chamfer_distance, sample_surface, voxel_iou, voxelize
    norm = _norm_parts(parts, target["centre"], target["scale"])
    if cfg.modality == "points":
        return float(chamfer_distance(sample_surface(norm, SELECT_POINTS, seed=seed), target["points"]))
    return 1.0 - float(voxel_iou(voxelize(norm, cfg.voxel_resolution), target["voxels"]))


def choose(rec, parts, target: Optional[dict], bbox: CoordFrame, batch_in, gen, budget: float, n_samples: int,
           batch: int, start: float):
    """The best of ``n_samples`` top-p samples (within ``budget`` seconds)."""
    from shapedsl.geometry import GeometryError
    cfg = rec.cfg
    if target is None:
        target = parts_target(parts, cfg)
    seen: dict = {}
    scores: dict = {}
    best, best_score, n, valid = None, np.inf, 0, 0
    while n < n_samples:
        seqs = rec._sample(batch_in, min(batch, n_samples - n), gen, TOP_P)
        for s, calls in zip(seqs, rec._programs(seqs, bbox, seen)):
            n += 1
            if calls is None:
                continue
            valid += 1
            key = tuple(s)
            if key not in scores:
                try:
                    scores[key] = score([p for c in calls for p in c.parts], target, cfg)
                except GeometryError:
                    scores[key] = np.inf
            if scores[key] < best_score:
                best, best_score = calls, scores[key]
        if time.perf_counter() - start >= budget:
            break
    if best is None:            # nothing valid: the bounding box as one part
        box = Part(*bbox.as_tuple(), name="part")
        best = [make_part_call(box, "part")]
        best_score = score([box], target, cfg)
    return rec._result(best, best_score, n, valid, {"selection": "chamfer" if cfg.modality == "points" else "1-iou"})
