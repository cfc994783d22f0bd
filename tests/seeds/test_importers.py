"""Tests of shapedsl.seeds.importers: normalisation, PartNet box and hierarchy import, shape files
and the errors for malformed input (each must name the file and the record)."""
from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.seeds.importers import (PARTNET_BOXES_LICENSE, Normalization, SeedFormatError,
                                      SeedPart, Shape, axis_align, bounds, dumps_shape,
                                      load_partnet_boxes, load_partnet_hierarchy, make_shape,
                                      normalise, read_shape, write_shape)

DATA = Path(__file__).resolve().parents[1] / "data"
HIER = DATA / "partnet_hier_example.json"
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def part(label, center, size):
    return {"label": label, "coarse_label": None, "center": list(center), "size": list(size)}


def chair(rid, legs=4, extra=()):
    parts = [part("seat_surface", (0, 0, 0), (0.5, 0.1, 0.5)),
             part("back_surface", (0, 0.3, -0.22), (0.5, 0.5, 0.06))]
    for i in range(legs):
        parts.append(part("leg", ((-0.2, 0.2)[i % 2], -0.25, (-0.2, 0.2)[i // 2 % 2]),
                          (0.05, 0.4, 0.05)))
    parts += list(extra)
    return {"id": rid, "partnet_anno_id": int(rid.split("_")[1]), "category": "chair",
            "parts": parts, "groups": [f"group_{rid}"]}


def write_json(tmp_path, records, name="labelled.json"):
    path = tmp_path / name
    path.write_text(json.dumps(records, indent=1))
    return path


def write_jsonl(tmp_path, records, name="unlabelled.jsonl"):
    path = tmp_path / name
    path.write_text("".join((r if isinstance(r, str) else json.dumps(r)) + "\n" for r in records))
    return path


def corners(p):
    return [tuple(c + s * (k - 0.5) for c, s, k in zip(p.center, p.size, bits))
            for bits in [(i >> 2 & 1, i >> 1 & 1, i & 1) for i in range(8)]]


def assert_normalised(parts, tol=1e-5):
    lo, hi = bounds(parts)
    assert max(abs(a + b) / 2 for a, b in zip(lo, hi)) < tol
    radius = max(math.dist(c, (0, 0, 0)) for p in parts for c in corners(p))
    assert radius == pytest.approx(1.0, abs=tol)


# ------------------------------------------------------------------ normalisation

def test_normalise_puts_farthest_corner_at_radius_one_and_round_trips():
    # Three crossed bars and a small box: no corner of the bounding box is a part corner.
    parts = [SeedPart("a", (3.0, 5.0, -2.0), (2.0, 0.2, 0.2)),
             SeedPart("b", (3.0, 5.5, -2.0), (0.2, 3.0, 0.2)),
             SeedPart("c", (3.0, 5.0, -2.5), (0.3, 0.2, 1.0)),
             SeedPart("d", (3.5, 4.5, -2.2), (0.1, 0.1, 0.1))]
    stored, center, scale = normalise(parts)
    assert [p.label for p in stored] == ["a", "b", "c", "d"]
    assert_normalised(stored)
    lo, hi = bounds(parts)
    assert center == pytest.approx(tuple((a + b) / 2 for a, b in zip(lo, hi)))
    far = max(math.dist(c, center) for p in parts for c in corners(p))
    assert far < math.dist(lo, hi) / 2
    assert scale == pytest.approx(1 / far)
    norm = Normalization(center, scale)
    for orig, p in zip(parts, stored):
        c, s = norm.to_original(p)
        assert c == pytest.approx(orig.center, abs=1e-5)
        assert s == pytest.approx(orig.size, abs=1e-5)


def test_normalise_keeps_fields_and_rejects_empty():
    p = SeedPart("leg", (1, 1, 1), (1, 2, 3), label_path="chair/leg", tilt_deg=4.5)
    (q,), _, _ = normalise([p], ndigits=None)
    assert (q.label, q.label_path, q.tilt_deg) == ("leg", "chair/leg", 4.5)
    assert q.center == (0.0, 0.0, 0.0)
    assert math.dist((0, 0, 0), tuple(s / 2 for s in q.size)) == pytest.approx(1.0)
    with pytest.raises(ValueError):
        normalise([])


# ------------------------------------------------------------------ PartNet boxes

def test_load_boxes_json_list_selection(tmp_path):
    runner = part("runner", (-0.2, -0.45, 0), (0.03, 0.03, 0.4))
    path = write_json(tmp_path, [chair("chair_1"), chair("chair_2", extra=[runner, runner]),
                                 chair("chair_3", legs=3)])
    shapes = load_partnet_boxes(path)
    assert [s.id for s in shapes] == ["chair_1", "chair_2", "chair_3"]
    for s in shapes:
        assert (s.source, s.license, s.category) == ("partnet", PARTNET_BOXES_LICENSE, "chair")
        assert "group_" + s.id in s.description
        assert_normalised(s.parts)
        for p, raw in zip(s.parts, json.loads(path.read_text())[int(s.id[-1]) - 1]["parts"]):
            c, size = s.normalization.to_original(p)
            assert c == pytest.approx(raw["center"], abs=1e-5)
            assert size == pytest.approx(raw["size"], abs=1e-5)
    assert [s.id for s in load_partnet_boxes(path, ids=["chair_3", "chair_1"])] == [
        "chair_3", "chair_1"]
    assert [s.id for s in load_partnet_boxes(path, label_query="runner")] == ["chair_2"]
    assert [s.id for s in load_partnet_boxes(path, label_query=["runner", "leg"])] == ["chair_2"]
    assert [s.id for s in load_partnet_boxes(path, label_query={"leg": 3})] == ["chair_3"]
    assert load_partnet_boxes(path, category="table") == []
    ids = tmp_path / "ids.txt"
    ids.write_text("# chosen\nchair_2\n\nchair_1  # ladder\n")
    assert [s.id for s in load_partnet_boxes(path, list_file=ids)] == ["chair_2", "chair_1"]


def test_load_boxes_jsonl_unlabelled(tmp_path):
    rec = chair("chair_7")
    for p in rec["parts"]:
        p["label"] = None
    del rec["groups"]
    path = write_jsonl(tmp_path, ["", rec])
    (shape,) = load_partnet_boxes(path)
    assert shape.id == "chair_7" and all(p.label is None for p in shape.parts)
    assert_normalised(shape.parts)


# ------------------------------------------------------------------ hierarchies

def test_hierarchy_leaves_have_label_paths_and_tilts():
    shape = load_partnet_hierarchy(HIER)
    assert shape.id == "chair_partnet_hier_example" and shape.category == "chair"
    assert shape.source == "partnet"
    paths = [p.label_path for p in shape.parts]
    assert paths == ["chair/chair_back/back_surface/back_single_surface",
                     "chair/chair_seat/seat_surface/seat_single_surface"] + [
                     "chair/chair_base/regular_leg_base/leg"] * 4
    assert [p.label for p in shape.parts] == [
        "back_single_surface", "seat_single_surface", "leg", "leg", "leg", "leg"]
    assert_normalised(shape.parts)
    tilts = [p.tilt_deg for p in shape.parts]
    assert all(0 < t < 5 for t in tilts) and max(tilts) > 2
    # The first leg's tilt, worked out from its local axes directly.
    leaf = json.loads(HIER.read_text())["children"][2]["children"][0]["children"][0]
    x, y = leaf["box"][6:9], leaf["box"][9:12]
    ax = [a / math.hypot(*x) for a in x]
    ay = [a / math.hypot(*y) for a in y]
    worst = max(math.degrees(math.acos(min(1.0, max(abs(c) for c in v)))) for v in (ax, ay))
    assert shape.parts[2].tilt_deg == pytest.approx(worst, abs=0.05)
    # Dropping the rotation keeps the centre and size (in original units).
    c, s = shape.normalization.to_original(shape.parts[2])
    assert c == pytest.approx(leaf["box"][0:3], abs=1e-5)
    assert s == pytest.approx(leaf["box"][3:6], abs=1e-5)
    assert "largest tilt dropped" in shape.description


def test_hierarchy_depth():
    assert [p.label_path for p in load_partnet_hierarchy(HIER, depth=1).parts] == [
        "chair/chair_back", "chair/chair_seat", "chair/chair_base"]
    assert [p.label for p in load_partnet_hierarchy(HIER, depth=0).parts] == ["chair"]
    assert len(load_partnet_hierarchy(HIER, depth=9).parts) == 6


def test_axis_align_turned_and_tilted_boxes():
    center, size, tilt = axis_align([1, 2, 3, 0.1, 0.2, 0.3, 0, 0, 1, 0, 1, 0])
    assert (center, size, tilt) == ((1, 2, 3), (0.3, 0.2, 0.1), 0.0)
    a = math.radians(10)
    _, size, tilt = axis_align([0, 0, 0, 1, 2, 3, math.cos(a), 0, math.sin(a), 0, 1, 0])
    assert size == (1, 2, 3) and tilt == pytest.approx(10)


# ------------------------------------------------------------------ shape files

def test_write_read_round_trip_is_atomic(tmp_path):
    shape = load_partnet_hierarchy(HIER)
    path = tmp_path / "shapes" / f"{shape.id}.json"
    write_shape(shape, path)
    assert read_shape(path) == shape
    assert json.loads(path.read_text())["parts"][0]["label_path"].startswith("chair/")
    other = make_shape("chair_x", "chair", [SeedPart("seat", (0, 0, 0), (1, 1, 1))],
                       description="authored")
    write_shape(other, path)
    assert read_shape(path) == other and other.source == "authored"
    assert sorted(os.listdir(path.parent)) == [path.name]


def test_failed_write_keeps_old_file_and_leaves_no_temp(tmp_path, monkeypatch):
    shape = make_shape("chair_x", "chair", [SeedPart("seat", (0, 0, 0), (1, 1, 1))])
    path = tmp_path / "chair_x.json"
    write_shape(shape, path)
    before = path.read_text()

    def boom(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError):
        write_shape(make_shape("chair_y", "chair", [SeedPart("s", (0, 0, 0), (2, 1, 1))]), path)
    assert path.read_text() == before
    assert os.listdir(tmp_path) == ["chair_x.json"]


def test_dumps_shape_one_part_a_line():
    shape = make_shape("t_1", "table", [SeedPart("top", (0, 1, 0), (1, 0.1, 1)),
                                        SeedPart("leg", (0, 0, 0), (0.1, 1, 0.1))])
    text = dumps_shape(shape)
    assert json.loads(text)["parts"][1]["label"] == "leg"
    assert sum(line.strip().startswith('{"label"') for line in text.splitlines()) == 2


# ------------------------------------------------------------------ errors name file and record

def bad_json(tmp_path, mutate, index=1):
    recs = [chair("chair_1"), chair("chair_2"), chair("chair_3")]
    mutate(recs[index])
    return write_json(tmp_path, recs)


def bad_jsonl(tmp_path, mutate, index=1):
    recs = [chair("chair_1"), chair("chair_2"), chair("chair_3")]
    mutate(recs[index])
    return write_jsonl(tmp_path, recs)


def set_size(v):
    def f(r):
        r["parts"][2]["size"][1] = v
    return f


CASES = {
    "missing field": (lambda r: r.pop("parts"), "missing field(s) 'parts'"),
    "missing part field": (lambda r: r["parts"][1].pop("center"), "part 1 is missing"),
    "non-numeric": (lambda r: r["parts"][0]["center"].__setitem__(0, "0.5"), "not a number"),
    "boolean": (lambda r: r["parts"][0]["size"].__setitem__(2, True), "not a number"),
    "non-finite": (set_size(float("nan")), "not finite"),
    "infinite": (set_size(float("inf")), "not finite"),
    "huge integer": (set_size(10 ** 400), "not finite"),
    "short vector": (lambda r: r["parts"][0]["size"].pop(), "list of 3 numbers"),
    "empty shape": (lambda r: r.__setitem__("parts", []), "no parts"),
    "zero size": (set_size(0), "size[1] is 0"),
    "negative size": (set_size(-0.2), "size[1] is -0.2"),
    "too many parts": (lambda r: r["parts"].extend([r["parts"][0]] * 15), "more than max_parts=20"),
    "no fields": (lambda r: r.clear() or r.update({"x": 1}), "missing field(s) 'id'"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_errors_in_jsonl_name_file_and_line(tmp_path, case):
    mutate, words = CASES[case]
    path = bad_jsonl(tmp_path, mutate)
    with pytest.raises(SeedFormatError) as e:
        load_partnet_boxes(path)
    msg = str(e.value)
    assert msg.startswith(f"{path}:2: record") and words in msg
    assert e.value.line == 2 and e.value.file == str(path)
    assert isinstance(e.value, ShapeDSLError)
    if case != "no fields":
        assert "'chair_2'" in msg


@pytest.mark.parametrize("case", sorted(CASES))
def test_errors_in_json_list_name_file_and_record(tmp_path, case):
    mutate, words = CASES[case]
    path = bad_json(tmp_path, mutate)
    with pytest.raises(SeedFormatError) as e:
        load_partnet_boxes(path)
    msg = str(e.value)
    assert msg.startswith(f"{path}: record 1") and words in msg
    if case != "no fields":
        assert "(id 'chair_2')" in msg


def test_record_that_is_not_an_object(tmp_path):
    path = write_jsonl(tmp_path, [chair("chair_1"), "[1, 2]"])
    with pytest.raises(SeedFormatError, match=rf"^{path}:2: record: record is not a JSON object"):
        load_partnet_boxes(path)
    path = write_json(tmp_path, [chair("chair_1"), "chair_2"])
    with pytest.raises(SeedFormatError, match=r": record 1: record is not a JSON object"):
        load_partnet_boxes(path)


def test_max_parts_is_configurable(tmp_path):
    path = write_json(tmp_path, [chair("chair_1")])
    with pytest.raises(SeedFormatError, match=r"record 0 \(id 'chair_1'\).*max_parts=5"):
        load_partnet_boxes(path, max_parts=5)
    assert len(load_partnet_boxes(path, max_parts=6)[0].parts) == 6


def test_malformed_json(tmp_path):
    path = write_jsonl(tmp_path, [chair("chair_1"), '{"id": "chair_2", "parts": [}'])
    with pytest.raises(SeedFormatError, match=rf"^{path}:2: record: malformed JSON"):
        load_partnet_boxes(path)
    path = tmp_path / "labelled.json"
    path.write_text('[\n{"id": "chair_1",\n "parts": [1, 2,,]}\n]')
    with pytest.raises(SeedFormatError, match=rf"^{path}:3: malformed JSON"):
        load_partnet_boxes(path)
    path.write_text('{"not": "a list"}')
    with pytest.raises(SeedFormatError, match=r"record 0: record is missing field"):
        load_partnet_boxes(path)
    with pytest.raises(SeedFormatError, match="cannot be read"):
        load_partnet_boxes(tmp_path / "missing.json")


def test_duplicate_ids(tmp_path):
    path = write_jsonl(tmp_path, [chair("chair_1"), chair("chair_2"), chair("chair_1")])
    with pytest.raises(SeedFormatError) as e:
        load_partnet_boxes(path)
    assert str(e.value) == (f"{path}:3: record 'chair_1': duplicate id 'chair_1' "
                            "(first at line 1)")
    path = write_json(tmp_path, [chair("chair_1"), chair("chair_1")])
    with pytest.raises(SeedFormatError, match=r"record 1 \(id 'chair_1'\): duplicate id "
                                              r"'chair_1' \(first at record 0"):
        load_partnet_boxes(path)


def test_unknown_ids_name_where_they_were_asked_for(tmp_path):
    path = write_json(tmp_path, [chair("chair_1")])
    with pytest.raises(SeedFormatError, match=rf"^{path}: id 'chair_9': no such record"):
        load_partnet_boxes(path, ids=["chair_9"])
    ids = tmp_path / "ids.txt"
    ids.write_text("chair_1\nchair_9\n")
    with pytest.raises(SeedFormatError, match=rf"^{ids}:2: id 'chair_9': no such record in"):
        load_partnet_boxes(path, list_file=ids)


def test_hierarchy_errors_name_file_and_node(tmp_path):
    tree = json.loads(HIER.read_text())
    leg = tree["children"][2]["children"][0]["children"][1]
    leg["box"][4] = 0.0
    path = tmp_path / "h.json"
    path.write_text(json.dumps(tree))
    with pytest.raises(SeedFormatError) as e:
        load_partnet_hierarchy(path)
    assert str(e.value).startswith(f"{path}: node chair/chair_base/regular_leg_base/leg at "
                                   "root.children[2].children[0].children[1]")
    assert "size[1] is 0.0" in str(e.value)
    leg["box"] = leg["box"][:11]
    path.write_text(json.dumps(tree))
    with pytest.raises(SeedFormatError, match="list of 12 numbers"):
        load_partnet_hierarchy(path)
    del leg["box"]
    path.write_text(json.dumps(tree))
    with pytest.raises(SeedFormatError, match=r"children\[1\].*missing field\(s\) 'box'"):
        load_partnet_hierarchy(path)
    with pytest.raises(SeedFormatError, match=r"shape 'chair_partnet_hier_example': has over "
                                              r"max_parts=3 parts"):
        load_partnet_hierarchy(HIER, max_parts=3)


def test_read_shape_errors(tmp_path):
    shape = load_partnet_hierarchy(HIER)
    path = tmp_path / "s.json"
    obj = json.loads(dumps_shape(shape))
    obj["parts"][0]["center"][1] += 0.5
    path.write_text(json.dumps(obj))
    with pytest.raises(SeedFormatError, match=rf"^{path}: shape 'chair_partnet_hier_example': "
                                              "parts are not normalised"):
        read_shape(path)
    loose = read_shape(path, check_normalised=False)
    assert loose.parts[0].center[1] == obj["parts"][0]["center"][1]
    del obj["normalization"]
    path.write_text(json.dumps(obj))
    with pytest.raises(SeedFormatError, match="missing field.*'normalization'"):
        read_shape(path)


# ------------------------------------------------------------------ the example seed sets

@pytest.mark.parametrize("category", ["chair", "table", "storage"])
def test_example_seed_shapes_read_back(category):
    files = sorted((EXAMPLES / category / "shapes").glob("*.json"))
    assert len(files) == 20
    for f in files:
        s = read_shape(f, tolerance=1e-4)
        assert s.id == f.stem and s.id.startswith(category + "_") and s.category == category
        assert s.source == "partnet" and s.license == PARTNET_BOXES_LICENSE
        assert all(p.label for p in s.parts)
    assert (EXAMPLES / "LICENSE-data").read_text() == (DATA / "LICENSE-partnet-boxes").read_text()
    assert (EXAMPLES / category / "seeds.png").stat().st_size < 400_000
    text = (EXAMPLES / category / "selection.md").read_text()
    assert all(f"`{f.stem}`" in text for f in files)


SHARED = Path(__file__).resolve().parents[2] / ".." / "shared" / "data" / "partnet-boxes"


@pytest.mark.skipif(not SHARED.is_dir(), reason="shared PartNet data not present")
def test_shared_partnet_boxes_load_whole():
    shapes = load_partnet_boxes(SHARED / "labelled.json")
    assert len(shapes) == 295
    assert sum(s.category == "chair" for s in shapes) == 121
    for s in shapes:
        assert_normalised(s.parts, tol=1e-4)
    assert len(load_partnet_boxes(SHARED / "labelled.json", label_query="runner")) == 5
