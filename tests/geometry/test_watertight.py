"""Exports load watertight in a consumer's default reader (trimesh.load with its default
processing, which merges vertices closer than 1e-8), by the weld / neck rule of
shapedsl.geometry._boolean: parts closer than the tolerance are one solid."""
from __future__ import annotations

from pathlib import Path

import pytest

from shapedsl.geometry import export, load_parts, union_mesh
from shapedsl.values import Part

trimesh = pytest.importorskip("trimesh")
pytest.importorskip("manifold3d")

ROOT = Path(__file__).resolve().parents[2]
PROGRAMS = sorted((ROOT / "examples").glob("*/programs/*.py"))


def _load(parts, path):
    return trimesh.load(export(parts, path))            # trimesh's defaults: process=True


def test_every_example_program_loads_watertight_in_obj_stl_ply(tmp_path):
    assert len(PROGRAMS) >= 15
    for program in PROGRAMS:
        parts = load_parts(program)
        for fmt in ("obj", "stl", "ply"):
            mesh = _load(parts, tmp_path / f"{program.stem}.{fmt}")
            assert mesh.is_watertight and mesh.is_winding_consistent, (program.name, fmt)
            assert mesh.volume > 0, (program.name, fmt)


def test_faucet_a01_gap_below_tolerance_is_one_shell(tmp_path):
    # the tube stands 5e-5 above the deck plate (frames rounded to 4 decimals): one solid
    parts = load_parts(ROOT / "examples/faucet/programs/faucet_a01.py")
    for fmt in ("obj", "stl", "ply"):
        mesh = _load(parts, tmp_path / f"f.{fmt}")
        assert mesh.is_watertight and mesh.body_count == 1, fmt


@pytest.mark.parametrize("name, parts, bodies", [
    ("edge", [Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1, 1, 0)], 1),
    ("corner", [Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1, 1, 1)], 1),
    ("edge inside an L", [Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1, 1, 0), Part(1, 1, 1, 1, 0, 0)], 1),
    ("gap 1e-5", [Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1 + 1e-5, 0, 0)], 1),
    ("overlap 1e-5", [Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1 - 1e-5, 0, 0)], 1),
    ("gap 1e-9 off the origin", [Part(1, 1, 1, 100, 0, 0), Part(1, 1, 1, 101 + 1e-9, 0, 0)], 1),
    ("gap 1e-2", [Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1.01, 0, 0)], 2),
])
def test_contacts_within_tolerance_union_and_load_watertight(tmp_path, name, parts, bodies):
    assert union_mesh(parts).is_watertight()
    for fmt in ("obj", "stl", "ply"):
        mesh = _load(parts, tmp_path / f"c.{fmt}")
        assert mesh.is_watertight and mesh.is_winding_consistent, (name, fmt)
        assert mesh.body_count == bodies, (name, fmt)


def test_corner_contact_is_joined_by_a_neck_not_a_shared_vertex():
    # two cubes meeting at one corner: a closed mesh whose shells share a vertex is not a
    # 2-manifold; the rule joins them by a neck 2 * NECK * r wide instead
    import numpy as np
    um = union_mesh([Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 1, 1, 1)])
    corner = np.array([0.5, 0.5, 0.5])
    near = np.linalg.norm(um.vertices - corner, axis=1) < 1e-3
    assert near.sum() > 1 and not (np.linalg.norm(um.vertices - corner, axis=1) == 0).any()
