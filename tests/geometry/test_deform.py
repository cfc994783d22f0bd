"""Cage deformation: identity, a stretched leg, continuity, mismatches and files."""
from __future__ import annotations

import numpy as np
import pytest

from shapedsl.geometry import PartCountMismatchError
from shapedsl.geometry import deform_file, deform_mesh, export, union_mesh
from shapedsl.geometry.io import parts_to_json
from shapedsl.values import Part


def stretched(parts, index, extra):
    """The same parts with leg ``index`` longer by ``extra`` at the bottom (top fixed)."""
    p = parts[index]
    return parts[:index] + [Part(p.width, p.height + extra, p.depth, p.x_pos, p.y_pos - extra / 2, p.z_pos,
                                 name=p.name, origin=p.origin)] + parts[index + 1:]


def test_identity(chair_parts):
    rng = np.random.default_rng(0)
    v = rng.uniform(-1.2, 1.2, (5000, 3))                  # inside, overlapping and outside
    assert np.allclose(deform_mesh(v, chair_parts, chair_parts), v, atol=1e-12)


def test_stretched_leg(chair_parts):
    pytest.importorskip("manifold3d")
    um = union_mesh(chair_parts)
    dst = stretched(chair_parts, 1, 0.3)
    out = deform_mesh(um.vertices, chair_parts, dst)
    assert out.shape == um.vertices.shape
    leg = chair_parts[1]
    v = um.vertices
    in_leg = np.all(np.abs(v - leg.position) <= np.array(leg.dimensions) / 2 + 1e-9, axis=1)
    in_seat = np.all(np.abs(v - chair_parts[0].position) <= np.array(chair_parts[0].dimensions) / 2 + 1e-9, axis=1)
    leg_only = in_leg & ~in_seat
    bottom = leg_only & np.isclose(v[:, 1], -0.63)
    assert bottom.sum() == 4
    assert np.allclose(out[bottom, 1], -0.93)                    # the foot moved down by 0.3
    assert np.allclose(out[bottom][:, [0, 2]], v[bottom][:, [0, 2]])
    # vertices on the leg scale linearly: local coordinate kept
    u_src = (v[leg_only, 1] - leg.y_pos) / leg.height
    u_dst = (out[leg_only, 1] - dst[1].y_pos) / dst[1].height
    assert np.allclose(u_src, u_dst)
    others = ~in_leg
    assert np.allclose(out[others], v[others])                   # seat, back, other legs stay
    # vertices shared by leg and seat blend: they stay within the seat's slab
    shared = in_leg & in_seat
    assert shared.any() and np.all(out[shared, 1] >= -0.05 - 0.3 * 0.02 / 0.6 - 1e-9)


def test_blend_is_continuous_across_part_boundaries(chair_parts):
    dst = stretched(chair_parts, 1, 0.3)
    leg = chair_parts[1]
    # a vertical line through the leg, crossing from leg-only into leg-and-seat at y = -0.05
    ys = np.linspace(-0.2, 0.04, 2001)
    line = np.stack([np.full_like(ys, leg.x_pos + 0.01), ys, np.full_like(ys, leg.z_pos)], axis=1)
    out = deform_mesh(line, chair_parts, dst)
    steps = np.abs(np.diff(out[:, 1]))
    assert steps.max() < 10 * np.median(steps)
    # and from outside every part into the leg
    xs = np.linspace(leg.x_pos - 0.2, leg.x_pos, 2001)
    line = np.stack([xs, np.full_like(xs, -0.5), np.full_like(xs, leg.z_pos)], axis=1)
    out = deform_mesh(line, chair_parts, dst)
    assert np.abs(np.diff(out, axis=0)).max() < 0.01


def test_outside_vertex_follows_nearest_part(chair_parts):
    dst = [Part(*p.dimensions, p.x_pos + 1.0, p.y_pos, p.z_pos, name=p.name) for p in chair_parts]
    v = np.array([[0.0, 0.0, 0.5]])                               # just in front of the seat
    assert np.allclose(deform_mesh(v, chair_parts, dst), v + [1.0, 0, 0], atol=1e-9)


def test_part_count_mismatch(chair_parts):
    with pytest.raises(PartCountMismatchError, match=r"different part counts \(6 vs 5\)"):
        deform_mesh(np.zeros((1, 3)), chair_parts, chair_parts[:5])


def test_deform_files(chair_parts, tmp_path):
    trimesh = pytest.importorskip("trimesh")
    pytest.importorskip("manifold3d")
    import json
    src, dst = tmp_path / "a.json", tmp_path / "b.json"
    src.write_text(json.dumps(parts_to_json(chair_parts)))
    dst.write_text(json.dumps(parts_to_json(stretched(chair_parts, 1, 0.3))))
    glb = export(chair_parts, tmp_path / "chair.glb")
    out = deform_file(glb, src, dst, tmp_path / "out.glb")
    before, after = trimesh.load(glb), trimesh.load(out)
    assert set(after.graph.nodes_geometry) == set(before.graph.nodes_geometry)
    leg = after.geometry[after.graph["leg"][1]]
    assert leg.bounds[0][1] == pytest.approx(-0.93)
    seat_before = before.geometry[before.graph["seat"][1]]
    seat_after = after.geometry[after.graph["seat"][1]]
    assert np.array_equal(seat_before.faces, seat_after.faces)
    stl = export(chair_parts, tmp_path / "chair.stl")
    m = trimesh.load(deform_file(stl, src, src, tmp_path / "same.stl"))
    assert np.allclose(m.bounds, trimesh.load(stl).bounds)
    with pytest.raises(PartCountMismatchError):
        dst.write_text(json.dumps(parts_to_json(chair_parts[:2])))
        deform_file(stl, src, dst, tmp_path / "x.stl")
    assert not (tmp_path / "x.stl").exists()
