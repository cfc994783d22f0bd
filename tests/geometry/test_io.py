"""Loading programs, parts JSON and seed shapes; the normalisation transform."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.geometry import GeometryInputError, load_parts, load_shape, normalise, restore_scale
from shapedsl.geometry.io import Normalization, parts_to_json
from shapedsl.library import load_program

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_program_and_its_seed_normalisation():
    path = EXAMPLES / "lamp" / "programs" / "lamp_a02.py"
    shape = load_shape(path)
    assert shape.kind == "program"
    expect = load_program(path).execute()
    assert [p.as_tuple() for p in shape.parts] == [p.as_tuple() for p in expect]
    assert [p.origin for p in shape.parts] == [p.origin for p in expect]
    seed = json.loads((EXAMPLES / "lamp" / "shapes" / "lamp_a02.json").read_text())
    assert shape.normalization == Normalization(tuple(seed["normalization"]["center"]), seed["normalization"]["scale"])


def test_parts_json_round_trip(tmp_path):
    parts = load_parts(EXAMPLES / "lamp" / "programs" / "lamp_a02.py")
    f = tmp_path / "parts.json"
    f.write_text(json.dumps(parts_to_json(parts)))
    shape = load_shape(f)
    assert shape.kind == "parts" and shape.normalization is None
    assert [(p.as_tuple(), p.name, p.origin) for p in shape.parts] == [(p.as_tuple(), p.name, p.origin) for p in parts]
    f.write_text(json.dumps([p.to_json() for p in parts]))       # a bare list works too
    assert len(load_parts(f)) == len(parts)


def test_seed_shape_and_restore():
    path = EXAMPLES / "chair" / "shapes" / "chair_182.json"
    raw = json.loads(path.read_text())
    shape = load_shape(path)
    assert shape.kind == "seed" and shape.id == "chair_182"
    assert [p.name for p in shape.parts] == [p["label"] for p in raw["parts"]]
    assert all(p.origin is None for p in shape.parts)
    restored = load_parts(path, restore=True)
    s, c = raw["normalization"]["scale"], raw["normalization"]["center"]
    first = raw["parts"][0]
    assert restored[0].position == pytest.approx(tuple(v / s + o for v, o in zip(first["center"], c)))
    assert restored[0].dimensions == pytest.approx(tuple(v / s for v in first["size"]))
    again, norm = normalise(restored)
    assert norm.scale == pytest.approx(s, rel=1e-4)
    back = [v for p in restore_scale(again, norm) for v in p.as_tuple()]
    assert back == pytest.approx([v for p in restored for v in p.as_tuple()])


def test_restore_without_normalisation(tmp_path):
    f = tmp_path / "p.json"
    f.write_text('{"parts": [{"label": "a", "center": [0, 0, 0], "size": [1, 1, 1]}]}')
    with pytest.raises(GeometryInputError, match="no normalization"):
        load_parts(f, restore=True)


@pytest.mark.parametrize("text, match", [
    ("{", "malformed JSON"),
    ('{"shapes": []}', "'parts' list"),
    ('{"parts": {}}', "must be a list"),
    ('{"parts": [{"center": [0, 0, 0]}]}', "has no 'size'"),
    ('{"parts": [{"center": [0, 0], "size": [1, 1, 1]}]}', "3 numbers"),
    ('{"parts": [{"center": [0, 0, "x"], "size": [1, 1, 1]}]}', "3 finite numbers"),
    ('{"parts": [{"label": 3, "center": [0, 0, 0], "size": [1, 1, 1]}]}', "'label' must be a string"),
    ('{"parts": [], "normalization": {"center": [0, 0, 0], "scale": 0}}', "scale must be"),
])
def test_malformed_json(tmp_path, text, match):
    f = tmp_path / "bad.json"
    f.write_text(text)
    with pytest.raises(GeometryInputError, match=match) as exc:
        load_shape(f)
    assert isinstance(exc.value, ShapeDSLError)


def test_bad_paths(tmp_path):
    with pytest.raises(GeometryInputError, match="no such file"):
        load_shape(tmp_path / "missing.json")
    with pytest.raises(GeometryInputError, match="directory"):
        load_shape(tmp_path)
    (tmp_path / "m.stl").write_bytes(b"solid")
    with pytest.raises(GeometryInputError, match="expected a program"):
        load_shape(tmp_path / "m.stl")
