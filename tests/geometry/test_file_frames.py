"""The file frame of exports (--up / --units / --scale, per-format defaults), 3MF objects that
are closed solids (checked with lib3mf, the 3MF Consortium's library, where installed), and
shapedsl reading its own 3MF back (deform) without trimesh's lxml/networkx reader."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from shapedsl.geometry import GeometryError, deform_file, export, load_parts, union_mesh
from shapedsl.geometry.frames import FileFrame, output_frame
from shapedsl.geometry.io import parts_to_json
from shapedsl.geometry.mesh import edges_closed
from shapedsl.geometry.threemf import ThreeMFError, read_3mf

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

trimesh = pytest.importorskip("trimesh")
pytest.importorskip("manifold3d")

Z_UP = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], dtype=float)     # (x, y, z) -> (x, -z, y)


def test_defaults_per_format_and_bad_values():
    assert output_frame("3mf") == FileFrame("z", "millimeter", 1.0)
    for fmt in ("stl", "obj", "ply", "glb", "gltf"):
        assert output_frame(fmt) == FileFrame("y", "meter", 1.0) and output_frame(fmt).is_identity
    assert output_frame("stl", up="z", units="mm", scale=2) == FileFrame("z", "millimeter", 2.0)
    assert output_frame("glb", scale=3).scale == 3.0
    for kwargs in ({"up": "x"}, {"units": "parsec"}, {"scale": 0}, {"scale": float("nan")}):
        with pytest.raises(ValueError):
            output_frame("stl", **kwargs)
    with pytest.raises(ValueError, match="glTF"):
        output_frame("gltf", up="z")
    f = FileFrame("z", "inch", 3.0)
    v = np.random.default_rng(0).normal(size=(20, 3))
    assert np.allclose(f.from_file(f.to_file(v)), v)
    assert np.linalg.det(f.matrix) > 0                                  # windings are kept


def test_stl_up_z_units_and_scale(chair_parts, tmp_path):
    um = union_mesh(chair_parts)
    m = trimesh.load(export(chair_parts, tmp_path / "c.stl", up="z", units="mm", scale=0.5))
    assert m.is_watertight and m.is_winding_consistent and m.volume > 0
    expected = um.vertices @ Z_UP.T * 500.0
    assert np.allclose(m.bounds, [expected.min(axis=0), expected.max(axis=0)], atol=1e-6)
    assert m.bounds[1][2] == pytest.approx(0.75 * 500)                  # the chair's top is +z
    plain = trimesh.load(export(chair_parts, tmp_path / "p.stl"))      # default: numbers unchanged
    assert np.allclose(plain.bounds, [um.vertices.min(axis=0), um.vertices.max(axis=0)], atol=1e-7)
    with pytest.raises(GeometryError, match="glTF"):
        export(chair_parts, tmp_path / "c.glb", up="z")


@pytest.mark.parametrize("union", [True, False])
def test_3mf_is_z_up_millimetres_and_reads_back(chair_parts, tmp_path, union):
    path = export(chair_parts, tmp_path / "c.3mf", union=union)
    meshes = read_3mf(path.read_bytes())
    assert len(meshes) == (1 if union else len(chair_parts))
    for _, v, f, rgb in meshes:
        assert edges_closed(f) and rgb.shape == (len(f), 3)
    if union:
        um = union_mesh(chair_parts)
        (_, v, f, _), = meshes
        assert np.allclose(v, um.vertices, atol=1e-8) and np.array_equal(f, um.faces)
    import zipfile
    model = zipfile.ZipFile(path).read("3D/3dmodel.model").decode()
    assert 'unit="millimeter"' in model and "shapedsl:up\">z<" in model
    raw = [float(x) for x in model.split('z="')[1:50:7] for x in [x.split('"')[0]]]
    assert max(abs(x) for x in raw) > 10                               # numbers are millimetres


def _lib3mf_objects(path):
    lib3mf = pytest.importorskip("lib3mf")
    wrapper = lib3mf.get_wrapper()
    model = wrapper.CreateModel()
    reader = model.QueryReader("3mf")
    reader.ReadFromFile(str(path))
    assert reader.GetWarningCount() == 0, [reader.GetWarning(i) for i in range(reader.GetWarningCount())]
    objects = []
    it = model.GetMeshObjects()
    while it.MoveNext():
        o = it.GetCurrentMeshObject()
        objects.append((o.GetName(), o.GetType(), o.IsManifoldAndOriented(), o.GetTriangleCount()))
    return model.GetUnit(), objects, lib3mf


@pytest.mark.parametrize("program", ["lamp/programs/lamp_a02.py", "chair/programs/chair_2759.py",
                                     "faucet/programs/faucet_a01.py"])
@pytest.mark.parametrize("union", [True, False])
def test_lib3mf_reads_manifold_oriented_model_objects(tmp_path, program, union):
    parts = load_parts(EXAMPLES / program)
    unit, objects, lib3mf = _lib3mf_objects(export(parts, tmp_path / "x.3mf", union=union, units="cm"))
    assert unit == lib3mf.ModelUnit.CentiMeter
    assert len(objects) == (1 if union else len(parts))
    for name, kind, manifold, triangles in objects:
        assert kind == lib3mf.ObjectType.Model and manifold and triangles > 0, name


def test_deform_reads_its_own_3mf_without_trimesh_3mf_reader(chair_parts, tmp_path):
    src = tmp_path / "a.json"
    src.write_text(json.dumps(parts_to_json(chair_parts)))
    moved = [p for p in chair_parts]
    leg = moved[1]
    moved[1] = type(leg)(leg.width, leg.height + 0.3, leg.depth, leg.x_pos, leg.y_pos - 0.15, leg.z_pos,
                         name=leg.name, origin=leg.origin)
    dst = tmp_path / "b.json"
    dst.write_text(json.dumps(parts_to_json(moved)))
    mesh = export(chair_parts, tmp_path / "c.3mf")
    same = read_3mf(deform_file(mesh, src, src, tmp_path / "same.3mf").read_bytes())
    (_, v0, f0, c0), = read_3mf(mesh.read_bytes())
    assert np.allclose(same[0][1], v0, atol=1e-8) and np.array_equal(same[0][3], c0)   # colours kept
    out = read_3mf(deform_file(mesh, src, dst, tmp_path / "d.3mf").read_bytes())
    assert out[0][1][:, 1].min() == pytest.approx(-0.93, abs=1e-6)      # the leg's foot moved down
    glb = trimesh.load(deform_file(mesh, src, dst, tmp_path / "d.glb"), force="mesh", process=False)
    assert glb.bounds[0][1] == pytest.approx(-0.93, abs=1e-6)


def test_bad_3mf_is_a_clear_error(tmp_path):
    for data in (b"not a zip", b"PK\x05\x06" + b"\0" * 18):
        with pytest.raises(ThreeMFError, match="package"):
            read_3mf(data)


def test_export_command_frame_options(cli, tmp_path):
    program = EXAMPLES / "lamp" / "programs" / "lamp_a02.py"
    r = cli("export", program, "-o", tmp_path / "l.stl", "--up", "z", "--units", "cm", "--scale", "2")
    assert r.exit_code == 0, r.output
    plain = trimesh.load(export(load_parts(program), tmp_path / "p.stl"))
    turned = trimesh.load(tmp_path / "l.stl")
    assert np.allclose(turned.extents, plain.extents[[0, 2, 1]] * 200, rtol=1e-6)
    for args, message in ((("--units", "parsec"), "unknown unit"), (("--up", "z"), "glTF"),
                          (("--scale", "0"), "scale")):
        out = tmp_path / ("x.glb" if message == "glTF" else "x.3mf")
        r = cli("export", program, "-o", out, *args)
        assert r.exit_code == 2 and message in r.output and not out.exists(), (args, r.output)
