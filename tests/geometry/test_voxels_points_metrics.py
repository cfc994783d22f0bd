"""Voxels, surface points and the three metrics."""
from __future__ import annotations

import numpy as np
import pytest

from shapedsl.geometry import (EmptyShapeError, GeometryError, chamfer_distance, compare, fscore,
                               sample_surface, voxel_iou, voxelize)
from shapedsl.geometry.voxels import occupied_volume
from shapedsl.values import Part

pytest.importorskip("manifold3d")
pytest.importorskip("scipy")


def moved(parts, index, dx):
    p = parts[index]
    return parts[:index] + [Part(*p.dimensions, p.x_pos + dx, p.y_pos, p.z_pos, name=p.name, origin=p.origin)] \
        + parts[index + 1:]


# ------------------------------------------------------------------ voxels

def test_voxel_grid_basics():
    full = voxelize([Part(2, 2, 2, 0, 0, 0)])
    assert full.shape == (64, 64, 64) and full.all()
    half = voxelize([Part(1, 2, 2, -0.5, 0, 0)], 8)          # x in [-1, 0]: faces on voxel boundaries
    assert half[:4].all() and not half[4:].any()
    assert occupied_volume(half) == pytest.approx(4.0)
    assert not voxelize([Part(1, 1, 1, 5, 0, 0)], 8).any()  # outside the cube: clipped away


def test_thin_part_occupies_one_layer():
    g = voxelize([Part(2, 0.001, 2, 0, 0.1, 0)], 8)          # h = 0.25; y = 0.1 is in voxel 4
    assert g.sum() == 64 and g[:, 4, :].all()
    g = voxelize([Part(2, 0.001, 2, 0, 0.0, 0)], 8)          # straddles a voxel boundary: two layers
    assert g.sum() == 128 and g[:, 3, :].all() and g[:, 4, :].all()


def test_voxels_match_a_brute_force_definition():
    rng = np.random.default_rng(3)
    parts = [Part(*rng.uniform(0.01, 0.9, 3), *rng.uniform(-1, 1, 3)) for _ in range(12)]
    n = 16
    h = 2 / n
    c = -1 + (np.arange(n) + 0.5) * h
    X, Y, Z = np.meshgrid(c, c, c, indexing="ij")
    expect = np.zeros((n, n, n), dtype=bool)
    for p in parts:
        ok = np.ones_like(expect)
        for grid, centre, size in ((X, p.x_pos, p.width), (Y, p.y_pos, p.height), (Z, p.z_pos, p.depth)):
            ok &= np.abs(grid - centre) < size / 2 + h / 2
        expect |= ok
    assert np.array_equal(voxelize(parts, n), expect)


def test_voxel_errors():
    with pytest.raises(EmptyShapeError):
        voxelize([])
    with pytest.raises(GeometryError):
        voxelize([Part(1, 1, 1, 0, 0, 0)], 0)


# ------------------------------------------------------------------ points

def test_points_are_seeded_and_on_the_union_surface(chair_parts):
    a = sample_surface(chair_parts, seed=1)
    assert a.shape == (2048, 3)
    assert np.array_equal(a, sample_surface(chair_parts, seed=1))
    assert not np.array_equal(a, sample_surface(chair_parts, seed=2))
    pts = sample_surface(chair_parts, 10_000, seed=0)
    lo = np.array([[p.x_pos - p.width / 2, p.y_pos - p.height / 2, p.z_pos - p.depth / 2] for p in chair_parts])
    hi = np.array([[p.x_pos + p.width / 2, p.y_pos + p.height / 2, p.z_pos + p.depth / 2] for p in chair_parts])
    tol = 1e-9
    in_closed = ((pts[:, None] >= lo - tol) & (pts[:, None] <= hi + tol)).all(axis=2)
    in_open = ((pts[:, None] > lo + tol) & (pts[:, None] < hi - tol)).all(axis=2)
    assert in_closed.any(axis=1).all()          # every point is on some part ...
    assert not in_open.any()                    # ... and inside none: interior faces carry no points
    # the contact between a leg top and the seat bottom (y = -0.05 inside a leg) gets no points
    leg = chair_parts[1]
    under_seat = (np.abs(pts[:, 1] + 0.05) < 1e-9) & (np.abs(pts[:, 0] - leg.x_pos) < 0.039) \
        & (np.abs(pts[:, 2] - leg.z_pos) < 0.039)
    assert not under_seat.any()


def test_points_are_area_weighted():
    # a 2 x 2 x 0.02 plate: almost all area is on the two big faces, split evenly
    pts = sample_surface([Part(2, 0.02, 2, 0, 0, 0)], 20_000, seed=0)
    top = (pts[:, 1] > 0.0099).mean()
    assert top == pytest.approx(0.5 * 8 / (8 + 0.16), abs=0.02)


# ------------------------------------------------------------------ metrics

def test_chamfer_of_known_sets():
    a = np.array([[0.0, 0, 0], [1, 0, 0]])
    assert chamfer_distance(a, a) == 0.0
    b = a + [0, 0.1, 0]
    assert chamfer_distance(a, b) == pytest.approx(0.2)          # 0.1 each way, summed
    assert chamfer_distance(a, b, squared=True) == pytest.approx(0.02)
    assert fscore(a, b, tau=0.2) == (1.0, 1.0, 1.0)
    assert fscore(a, b, tau=0.05) == (0.0, 0.0, 0.0)
    f, p, r = fscore(a, np.array([[0.0, 0, 0]]), tau=0.05)       # prediction covers half the target
    assert (p, r) == (1.0, 0.5) and f == pytest.approx(2 / 3)


def test_identical_shapes_score_perfectly(chair_parts):
    m = compare(chair_parts, chair_parts, n_points=2000)
    assert m.chamfer == 0.0 and m.fscore == 1.0 and m.iou == 1.0
    assert voxel_iou(voxelize(chair_parts), voxelize(list(chair_parts))) == 1.0


def test_scores_fall_as_a_part_moves(chair_parts):
    results = [compare(chair_parts, moved(chair_parts, 5, dx), n_points=3000, resolution=48)
               for dx in (0.0, 0.05, 0.2, 0.5)]
    ious = [m.iou for m in results]
    fs = [m.fscore for m in results]
    cds = [m.chamfer for m in results]
    assert ious[0] == 1.0 and fs[0] == 1.0 and cds[0] == 0.0
    assert ious == sorted(ious, reverse=True) and ious[1] < 1.0 and ious[-1] < 0.9
    assert fs == sorted(fs, reverse=True) and fs[1] < 1.0
    assert cds == sorted(cds) and cds[-1] > 0.01
    assert results[2].chamfer == pytest.approx(results[2].chamfer_a_to_b + results[2].chamfer_b_to_a)


def test_metrics_json(chair_parts):
    d = compare(chair_parts, chair_parts, n_points=100).to_json()
    assert {"chamfer", "fscore", "iou", "tau", "n_points", "squared"} <= set(d)
    assert d["tau"] == 0.03 and d["squared"] is False


def test_metric_errors(chair_parts):
    with pytest.raises(EmptyShapeError):
        compare(chair_parts, [])
    with pytest.raises(GeometryError):
        fscore(np.zeros((1, 3)), np.zeros((1, 3)), tau=0)
    with pytest.raises(GeometryError):
        chamfer_distance(np.zeros((0, 3)), np.zeros((1, 3)))
