"""The watertight union: volume against an exact independent computation, robustness cases,
per-part face ownership, subprocess isolation and 10,000 parts."""
from __future__ import annotations

import itertools
import math
import time

import numpy as np
import pytest

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.geometry import DegeneratePartError, EmptyShapeError, export, part_meshes, union_mesh
from shapedsl.values import Part

trimesh = pytest.importorskip("trimesh")
pytest.importorskip("manifold3d")


def exact_union_volume(parts) -> float:
    """Union volume by coordinate compression: split space at every box face, add up the cells
    whose centre lies in some box.  Exact, and independent of any mesh code."""
    lo = np.array([[p.x_pos - p.width / 2, p.y_pos - p.height / 2, p.z_pos - p.depth / 2] for p in parts])
    hi = np.array([[p.x_pos + p.width / 2, p.y_pos + p.height / 2, p.z_pos + p.depth / 2] for p in parts])
    axes = [np.unique(np.concatenate([lo[:, a], hi[:, a]])) for a in range(3)]
    mids = [(ax[1:] + ax[:-1]) / 2 for ax in axes]
    gx, gy, gz = np.meshgrid(*mids, indexing="ij")
    c = np.stack([gx, gy, gz], axis=-1)[..., None, :]
    inside = ((c > lo) & (c < hi)).all(axis=-1).any(axis=-1)
    w = [np.diff(ax) for ax in axes]
    vol = w[0][:, None, None] * w[1][None, :, None] * w[2][None, None, :]
    return float((vol * inside).sum())


def inclusion_exclusion(parts) -> float:
    """Union volume of boxes by inclusion-exclusion over all subsets."""
    total = 0.0
    boxes = [((p.x_pos - p.width / 2, p.y_pos - p.height / 2, p.z_pos - p.depth / 2),
              (p.x_pos + p.width / 2, p.y_pos + p.height / 2, p.z_pos + p.depth / 2)) for p in parts]
    for r in range(1, len(boxes) + 1):
        for subset in itertools.combinations(boxes, r):
            ext = [max(0.0, min(b[1][a] for b in subset) - max(b[0][a] for b in subset)) for a in range(3)]
            total += (-1) ** (r + 1) * math.prod(ext)
    return total


def assert_watertight(um):
    assert um.is_watertight()
    tm = trimesh.Trimesh(um.vertices, um.faces, process=False)
    assert tm.is_watertight and tm.is_winding_consistent
    assert tm.volume == pytest.approx(um.volume, rel=1e-9)


def test_overlapping_boxes_volume_matches_inclusion_exclusion():
    parts = [Part(1.0, 1.0, 1.0, 0, 0, 0), Part(1.0, 0.5, 2.0, 0.5, 0.25, 0.3), Part(0.3, 2.0, 0.3, -0.2, 0.4, 0.1)]
    um = union_mesh(parts)
    assert_watertight(um)
    assert um.volume == pytest.approx(inclusion_exclusion(parts), rel=1e-9)
    assert um.volume == pytest.approx(exact_union_volume(parts), rel=1e-9)


def welded_parts(parts):
    """The parts after the documented weld (planes within WELD * r are made one)."""
    from shapedsl.boxes import bounds, from_bounds
    from shapedsl.geometry._boolean import WELD, shape_radius, weld
    from shapedsl.geometry._common import part_boxes
    lo, hi = bounds(part_boxes(parts))
    lo, hi = weld(lo, hi, WELD * shape_radius(lo, hi))
    return [Part(*row) for row in from_bounds(lo, hi)]


def test_random_overlaps_match_exact_volume():
    rng = np.random.default_rng(7)
    for _ in range(5):
        parts = [Part(*rng.uniform(0.1, 0.8, 3), *rng.uniform(-0.5, 0.5, 3)) for _ in range(8)]
        um = union_mesh(parts)
        assert_watertight(um)
        # exact for the welded boxes; within the weld tolerance of the boxes as given
        assert um.volume == pytest.approx(exact_union_volume(welded_parts(parts)), rel=1e-9)
        assert um.volume == pytest.approx(exact_union_volume(parts), rel=1e-3)


def test_chair_union(chair_parts):
    um = union_mesh(chair_parts)
    assert_watertight(um)
    assert um.volume == pytest.approx(exact_union_volume(chair_parts), rel=1e-9)
    # the overlap of legs and seat is counted once
    assert um.volume < sum(p.width * p.height * p.depth for p in chair_parts)


@pytest.mark.parametrize("parts, volume", [
    ([Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1, 0, 0)], 2.0),                      # face-touching
    ([Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1, 1, 0)], 2.0),                      # edge-touching
    ([Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1, 1, 1)], 2.0),                      # corner-touching
    ([Part(2, 2, 2, 0, 0, 0), Part(0.5, 0.5, 0.5, 0.1, 0.2, 0.3)], 8.0),          # nested
    ([Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 0, 0, 0)], 1.0),                      # identical
    ([Part(1, 1, 1, 0, 0, 0), Part(1, 0.5, 1, 0, 0.25, 0)], 1.0),                 # flush inside
    ([Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 3, 0, 0)], 2.0),                      # disjoint
])
def test_touching_nested_identical(parts, volume):
    um = union_mesh(parts)
    assert_watertight(um)
    # edge- and corner-only contacts are joined by a neck: those two boxes are enlarged by
    # NECK * r (r = half the bounding-box diagonal), which bounds the volume they add
    from shapedsl.geometry._boolean import NECK
    assert um.volume == pytest.approx(volume, rel=2 * 6 * NECK * 1.5)


def test_touching_faces_merge_without_interior_faces():
    """A back standing flush on a seat (face contact sharing edges) is one shell whose
    surface has no face at the contact, and its coordinates are exact."""
    parts = [Part(0.8, 0.1, 0.8, 0.0, 0.0, 0.0), Part(0.8, 0.7, 0.06, 0.0, 0.4, -0.37)]
    um = union_mesh(parts)
    tm = trimesh.Trimesh(um.vertices, um.faces)          # merged by position
    assert tm.is_watertight and len(tm.split(only_watertight=False)) == 1
    assert um.area == pytest.approx(2 * (0.8 * 0.1 + 0.8 * 0.8 + 0.1 * 0.8) + 2 * (0.8 * 0.7 + 0.7 * 0.06 + 0.8 * 0.06)
                                    - 2 * 0.8 * 0.06, rel=1e-12)
    assert set(np.round(um.vertices[:, 1], 15)) == {-0.05, 0.05, 0.75}


def test_face_ownership(chair_parts):
    um = union_mesh(chair_parts)
    assert um.face_part.shape == (len(um.faces),)
    assert set(np.unique(um.face_part)) == set(range(len(chair_parts)))
    areas = [trimesh.Trimesh(*um.piece(i), process=False).area for i in range(len(chair_parts))]
    assert sum(areas) == pytest.approx(um.area, rel=1e-9)
    # a leg's exposed area: 4 sides of 0.58 (0.02 inside the seat) plus the bottom
    assert areas[1] == pytest.approx(4 * 0.08 * 0.58 + 0.08 * 0.08, rel=1e-6)
    nested = union_mesh([Part(2, 2, 2, 0, 0, 0), Part(0.5, 0.5, 0.5, 0, 0, 0)])
    assert len(nested.piece(1)[1]) == 0


def test_part_meshes_closed(chair_parts):
    meshes = part_meshes(chair_parts)
    assert len(meshes) == len(chair_parts)
    for (v, f), p in zip(meshes, chair_parts):
        tm = trimesh.Trimesh(v, f, process=False)
        assert tm.is_watertight and tm.is_winding_consistent
        assert tm.volume == pytest.approx(p.width * p.height * p.depth)


def test_isolated_union_matches(chair_parts):
    a, b = union_mesh(chair_parts), union_mesh(chair_parts, isolate=True)
    assert np.array_equal(a.faces, b.faces) and np.allclose(a.vertices, b.vertices)
    assert np.array_equal(a.face_part, b.face_part)


@pytest.mark.parametrize("parts, error", [
    ([], EmptyShapeError),
    ([Part(0, 1, 1, 0, 0, 0, name="flat")], DegeneratePartError),
    ([Part(1, 1, 1, 0, 0, 0), Part(1, -1, 1, 0, 0, 0)], DegeneratePartError),
    ([Part(1, float("nan"), 1, 0, 0, 0)], DegeneratePartError),
    ([Part(1, 1, 1, float("inf"), 0, 0)], DegeneratePartError),
])
def test_empty_and_degenerate(parts, error, tmp_path):
    with pytest.raises(error) as exc:
        union_mesh(parts)
    assert isinstance(exc.value, ShapeDSLError)
    with pytest.raises(error):
        export(parts, tmp_path / "x.glb")
    assert not list(tmp_path.iterdir())


def test_degenerate_message_names_the_part():
    with pytest.raises(DegeneratePartError, match=r"part 1 \('flat'\).*\(1, 0, 1\)"):
        union_mesh([Part(1, 1, 1, 0, 0, 0), Part(1, 0, 1, 0, 0, 0, name="flat")])


def test_ten_thousand_parts(tmp_path):
    rng = np.random.default_rng(0)
    g = np.stack(np.meshgrid(np.arange(100), np.arange(100), indexing="ij"), -1).reshape(-1, 2)
    heights = rng.uniform(0.05, 0.5, len(g))
    parts = [Part(0.021, float(h), 0.021, -1 + 0.02 * i, 0.0, -1 + 0.02 * k, name=f"p{i % 3}", origin=f"f{k % 4}")
             for (i, k), h in zip(g.tolist(), heights)]
    t0 = time.process_time()     # CPU seconds (every thread's): the bound is on work done, not on the machine's load
    path = export(parts, tmp_path / "big.ply")   # PLY keeps vertex indices (STL would merge by position)
    elapsed = time.process_time() - t0
    assert elapsed < 60, f"10,000-part export used {elapsed:.1f} CPU s"
    tm = trimesh.load(path, process=False)
    assert len(tm.faces) > 10_000
    assert tm.is_watertight and tm.is_winding_consistent
    lo, hi = tm.bounds
    assert np.allclose(lo, [-1.0105, -0.25, -1.0105], atol=1e-3)
    assert np.allclose(hi[[0, 2]], [0.9905, 0.9905], atol=1e-3)


def test_missing_dependency_gives_an_install_hint(monkeypatch, chair_parts):
    import sys

    from shapedsl.geometry import MissingDependencyError
    monkeypatch.setitem(sys.modules, "manifold3d", None)           # makes `import manifold3d` fail
    with pytest.raises(MissingDependencyError, match=r'pip install "shapedsl\[geometry\]"') as exc:
        union_mesh(chair_parts)
    assert isinstance(exc.value, ShapeDSLError)
    with pytest.raises(MissingDependencyError):
        union_mesh(chair_parts, isolate=True)
