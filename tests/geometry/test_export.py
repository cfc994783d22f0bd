"""Export to every format, reloading, GLB names and colours, restore-scale and atomic writes."""
from __future__ import annotations

import json
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from shapedsl.geometry import GeometryError, export, union_mesh
from shapedsl.geometry.io import Normalization
from shapedsl.geometry.mesh import FORMATS, edges_closed, node_names
from shapedsl.geometry.palette import GREY, palette_for
from shapedsl.values import Part

trimesh = pytest.importorskip("trimesh")
pytest.importorskip("manifold3d")

NS = {"m": "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"}


def read_3mf(path):
    """Objects of a 3MF file as ``{name: (vertices, triangles, displaycolors)}`` (a colour per
    triangle: its own p1, else its object's pindex), parsed with the standard library only
    (independent of the writer)."""
    with zipfile.ZipFile(path) as z:
        assert "[Content_Types].xml" in z.namelist() and "_rels/.rels" in z.namelist()
        root = ET.fromstring(z.read("3D/3dmodel.model"))
    bases = root.findall("m:resources/m:basematerials/m:base", NS)
    out = {}
    for obj in root.findall("m:resources/m:object", NS):
        assert obj.get("type") == "model"
        v = np.array([[float(e.get(k)) for k in "xyz"] for e in obj.findall("m:mesh/m:vertices/m:vertex", NS)])
        tris = obj.findall("m:mesh/m:triangles/m:triangle", NS)
        f = np.array([[int(e.get(k)) for k in ("v1", "v2", "v3")] for e in tris])
        colours = [bases[int(e.get("p1", obj.get("pindex")))].get("displaycolor") for e in tris]
        out[obj.get("name")] = (v, f, colours)
    items = root.findall("m:build/m:item", NS)
    assert len(items) == len(out)
    return out


def total_volume(meshes):
    return sum(trimesh.Trimesh(v, f, process=False).volume for v, f in meshes)


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("union", [True, False])
def test_every_format_writes_and_reloads(fmt, union, chair_parts, tmp_path):
    path = export(chair_parts, tmp_path / f"chair.{fmt}", union=union)
    assert path.is_file() and path.stat().st_size > 0
    expected = union_mesh(chair_parts).volume if union else sum(p.width * p.height * p.depth for p in chair_parts)
    if fmt == "3mf":                    # closed objects, z up, in millimetres
        objs = read_3mf(path)
        assert len(objs) == (1 if union else len(chair_parts))
        assert all(edges_closed(f) for _, f, _ in objs.values())
        vol = total_volume([(v, f) for v, f, _ in objs.values()]) / 1e9
    else:
        loaded = trimesh.load(path, process=False)
        meshes = list(loaded.dump()) if isinstance(loaded, trimesh.Scene) else [loaded]
        if fmt in ("glb", "gltf"):
            assert len(meshes) == len(chair_parts)
        vol = total_volume([(m.vertices, m.faces) for m in meshes])
        bounds = np.array([m.bounds for m in meshes])
        assert np.allclose(bounds[:, 0].min(axis=0), [-0.4, -0.63, -0.4], atol=1e-6)
        assert np.allclose(bounds[:, 1].max(axis=0), [0.4, 0.75, 0.4], atol=1e-6)
    assert vol == pytest.approx(expected, rel=1e-5)


@pytest.mark.parametrize("fmt", ["obj", "stl", "ply"])
def test_single_mesh_formats_hold_the_watertight_union(fmt, chair_parts, tmp_path):
    path = export(chair_parts, tmp_path / f"u.{fmt}")
    m = trimesh.load(path)          # merged by position: the chair has no edge-only contacts
    assert isinstance(m, trimesh.Trimesh)
    assert m.is_watertight and m.is_winding_consistent
    assert m.volume == pytest.approx(union_mesh(chair_parts).volume, rel=1e-5)


def test_glb_node_names_and_colours_round_trip(chair_parts, tmp_path):
    parts = chair_parts + [Part(0.1, 0.1, 0.1, 0.0, 0.9, 0.0)]       # bare make_part: no label, no origin
    path = export(parts, tmp_path / "chair.glb")
    scene = trimesh.load(path)
    names = node_names(parts)
    assert names == ["seat", "leg", "leg.1", "leg.2", "leg.3", "back_surface", "part_6"]
    assert set(scene.graph.nodes_geometry) == set(names)
    palette = palette_for(p.origin for p in parts)
    for name, part in zip(names, parts):
        _, geom_name = scene.graph[name]
        geom = scene.geometry[geom_name]
        rgba = np.asarray(geom.visual.material.baseColorFactor)
        assert tuple(rgba[:3]) == palette[part.origin]
        assert geom.metadata["label"] == part.name and geom.metadata["function"] == part.origin
    grey = scene.geometry[scene.graph["part_6"][1]].visual.material.baseColorFactor
    assert tuple(np.asarray(grey)[:3]) == GREY
    legs = {tuple(np.asarray(scene.geometry[scene.graph[n][1]].visual.material.baseColorFactor)[:3])
            for n in names[1:5]}
    assert len(legs) == 1 and legs != {tuple(palette["seat"])}


def test_gltf_is_one_self_contained_file(chair_parts, tmp_path):
    path = export(chair_parts, tmp_path / "chair.gltf")
    doc = json.loads(path.read_text())
    assert all(b["uri"].startswith("data:") for b in doc["buffers"])
    assert {n["name"] for n in doc["nodes"] if "mesh" in n} == set(node_names(chair_parts))
    assert list(tmp_path.iterdir()) == [path]


def test_3mf_names_and_colours(chair_parts, tmp_path):
    palette = palette_for(p.name for p in chair_parts)
    hexa = {name: "#%02X%02X%02XFF" % rgb for name, rgb in palette.items()}
    objs = read_3mf(export(chair_parts, tmp_path / "chair.3mf", by="label", union=False))
    for name, part in zip(node_names(chair_parts), chair_parts):
        assert set(objs[name][2]) == {hexa[part.name]}
    (union,) = read_3mf(export(chair_parts, tmp_path / "u.3mf", by="label")).items()
    um = union_mesh(chair_parts)
    assert union[0] == "union"
    assert union[1][2] == [hexa[chair_parts[i].name] for i in um.face_part]    # a colour per triangle


def test_hidden_part_keeps_an_empty_node(tmp_path):
    parts = [Part(2, 2, 2, 0, 0, 0, name="outer"), Part(0.5, 0.5, 0.5, 0, 0, 0, name="inner")]
    doc = json.loads(export(parts, tmp_path / "n.gltf").read_text())
    assert {n["name"] for n in doc["nodes"]} >= {"outer", "inner"}
    assert [n["name"] for n in doc["nodes"] if "mesh" in n] == ["outer"]
    assert set(read_3mf(export(parts, tmp_path / "n.3mf"))) == {"union"}
    assert set(read_3mf(export(parts, tmp_path / "n2.3mf", union=False))) == {"outer", "inner"}


def test_obj_no_union_has_one_object_per_part(chair_parts, tmp_path):
    text = export(chair_parts, tmp_path / "c.obj", union=False).read_text()
    assert [line[2:] for line in text.splitlines() if line.startswith("o ")] == node_names(chair_parts)
    assert sum(line.startswith("f ") for line in text.splitlines()) == 12 * len(chair_parts)


def test_ply_has_face_colours(chair_parts, tmp_path):
    m = trimesh.load(export(chair_parts, tmp_path / "c.ply", union=False), process=False)
    colours = {tuple(c[:3]) for c in m.visual.face_colors}
    assert colours == {palette_for(p.origin for p in chair_parts)[p.origin] for p in chair_parts}


def test_restore_scale(chair_parts, tmp_path):
    norm = Normalization((10.0, 20.0, -5.0), 0.5)
    m = trimesh.load(export(chair_parts, tmp_path / "r.stl", restore=norm))
    # original = stored / scale + center
    assert np.allclose(m.bounds[0], np.array([-0.4, -0.63, -0.4]) / 0.5 + [10, 20, -5], atol=1e-5)
    assert np.allclose(m.bounds[1], np.array([0.4, 0.75, 0.4]) / 0.5 + [10, 20, -5], atol=1e-5)


def test_atomic_write_replaces_and_leaves_no_temp(chair_parts, tmp_path):
    target = tmp_path / "c.stl"
    target.write_bytes(b"old")
    export(chair_parts, target)
    assert target.read_bytes() != b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["c.stl"]


def test_bad_format_and_directory(chair_parts, tmp_path):
    with pytest.raises(GeometryError, match="unknown mesh format"):
        export(chair_parts, tmp_path / "c.fbx")
    with pytest.raises(GeometryError, match="does not exist"):
        export(chair_parts, tmp_path / "missing" / "c.stl")


def test_glb_bytes_are_deterministic(chair_parts, tmp_path):
    a = export(chair_parts, tmp_path / "a.glb").read_bytes()
    b = export(chair_parts, tmp_path / "b.glb").read_bytes()
    assert a == b
