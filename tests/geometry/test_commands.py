"""The click commands, run as the main group runs them: outputs, and errors as one message
with exit status 1 (no traceback)."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from shapedsl.geometry.io import parts_to_json

pytest.importorskip("manifold3d")
trimesh = pytest.importorskip("trimesh")

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
PROGRAM = EXAMPLES / "lamp" / "programs" / "lamp_a02.py"
SEED = EXAMPLES / "lamp" / "shapes" / "lamp_a02.json"


def test_export_and_restore_scale(cli, tmp_path):
    r = cli("export", PROGRAM, "-o", tmp_path / "l.glb")
    assert r.exit_code == 0, r.output
    assert "14 parts" in r.output
    r = cli("export", PROGRAM, "-o", tmp_path / "big.stl", "--restore-scale")
    assert r.exit_code == 0, r.output
    small = trimesh.load(tmp_path / "l.glb").bounds
    big = trimesh.load(tmp_path / "big.stl").bounds
    scale = json.loads(SEED.read_text())["normalization"]["scale"]
    assert (big[1] - big[0]) == pytest.approx((small[1] - small[0]) / scale, rel=1e-5)
    r = cli("export", PROGRAM, "-o", tmp_path / "boxes.obj", "--no-union")
    assert r.exit_code == 0 and (tmp_path / "boxes.obj").read_text().count("\no ") == 14


def test_render_and_seed_dir(cli, tmp_path):
    r = cli("render", PROGRAM, "-o", tmp_path / "a.png", "--compare", SEED, "--size", "128")
    assert r.exit_code == 0, r.output
    r = cli("render", EXAMPLES / "lamp", "-o", tmp_path / "s.png")
    assert r.exit_code == 0, r.output
    assert (tmp_path / "a.png").stat().st_size > 1000 and (tmp_path / "s.png").stat().st_size > 1000


def test_metrics(cli):
    r = cli("metrics", PROGRAM, PROGRAM, "--json", "--points", "500")
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert d["chamfer"] == 0.0 and d["fscore"] == 1.0 and d["iou"] == 1.0
    r = cli("metrics", PROGRAM, SEED, "--points", "500")
    assert r.exit_code == 0 and "chamfer" in r.output and "voxel iou" in r.output


def test_deform(cli, tmp_path):
    mesh = tmp_path / "l.ply"
    assert cli("export", PROGRAM, "-o", mesh).exit_code == 0
    r = cli("deform", mesh, "--from", PROGRAM, "--to", PROGRAM, "-o", tmp_path / "d.ply")
    assert r.exit_code == 0, r.output
    assert trimesh.load(tmp_path / "d.ply").bounds == pytest.approx(trimesh.load(mesh).bounds)


def test_errors_exit_1_without_traceback(cli, tmp_path):
    empty, flat, plain = tmp_path / "e.json", tmp_path / "f.json", tmp_path / "p.json"
    empty.write_text('{"parts": []}')
    flat.write_text('{"parts": [{"label": "x", "center": [0, 0, 0], "size": [1, 0, 1]}]}')
    plain.write_text(json.dumps(parts_to_json([])).replace("[]", '[{"center": [0,0,0], "size": [1,1,1]}]'))
    cases = [
        (("export", empty, "-o", tmp_path / "x.glb"), "no parts"),
        (("export", flat, "-o", tmp_path / "x.stl"), "degenerate"),
        (("export", plain, "-o", tmp_path / "x.fbx"), "unknown mesh format"),
        (("export", plain, "-o", tmp_path / "x.stl", "--restore-scale"), "no normalization"),
        (("render", flat, "-o", tmp_path / "x.png"), "degenerate"),
        (("metrics", plain, empty), "no parts"),
        (("deform", PROGRAM, "--from", PROGRAM, "--to", EXAMPLES / "chair" / "shapes" / "chair_182.json",
          "-o", tmp_path / "x.stl"), "different part counts"),
        (("deform", plain, "--from", PROGRAM, "--to", PROGRAM, "-o", tmp_path / "x.stl"), "cannot read the mesh"),
    ]
    for args, message in cases:
        r = cli(*args)
        assert r.exit_code == 1, (args, r.output)
        assert message in r.output and "Traceback" not in r.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["e.json", "f.json", "p.json"]
    r = cli("export", plain)                                           # usage error: click's exit 2
    assert r.exit_code == 2
